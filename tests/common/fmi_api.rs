//! The FMI 2.0 C functions of a TailBoom binary, loaded with libloading:
//! shared by the child-process probes (tests/robustness.rs) and the
//! valgrind driver (examples/memcheck_driver.rs).
#![allow(dead_code)]

use libloading::Library;
use std::ffi::c_int;
use tailboom::fmi::abi::*;

pub type Instantiate = unsafe extern "C" fn(
    fmi2String,
    c_int,
    fmi2String,
    fmi2String,
    *const fmi2CallbackFunctions,
    fmi2Boolean,
    fmi2Boolean,
) -> fmi2Component;
pub type Vrs = *const fmi2ValueReference;

macro_rules! api {
    ($($name:ident : $ty:ty),* $(,)?) => {
        /// The packed library's fmi2 functions.
        #[allow(non_snake_case)]
        pub struct Api { $(pub $name: $ty),* }

        impl Api {
            pub fn load(lib: &Library) -> Api {
                // SAFETY: the symbols have these C signatures (fmi2Functions.h).
                unsafe {
                    Api { $($name: *lib.get::<$ty>(concat!(stringify!($name), "\0").as_bytes())
                        .unwrap_or_else(|e| panic!("{}: {e}", stringify!($name)))),* }
                }
            }
        }
    };
}

api! {
    fmi2Instantiate: Instantiate,
    fmi2FreeInstance: unsafe extern "C" fn(fmi2Component),
    fmi2SetDebugLogging: unsafe extern "C" fn(fmi2Component, fmi2Boolean, usize, *const fmi2String) -> fmi2Status,
    fmi2SetupExperiment: unsafe extern "C" fn(fmi2Component, fmi2Boolean, fmi2Real, fmi2Real, fmi2Boolean, fmi2Real) -> fmi2Status,
    fmi2EnterInitializationMode: unsafe extern "C" fn(fmi2Component) -> fmi2Status,
    fmi2ExitInitializationMode: unsafe extern "C" fn(fmi2Component) -> fmi2Status,
    fmi2Terminate: unsafe extern "C" fn(fmi2Component) -> fmi2Status,
    fmi2Reset: unsafe extern "C" fn(fmi2Component) -> fmi2Status,
    fmi2GetReal: unsafe extern "C" fn(fmi2Component, Vrs, usize, *mut fmi2Real) -> fmi2Status,
    fmi2GetInteger: unsafe extern "C" fn(fmi2Component, Vrs, usize, *mut fmi2Integer) -> fmi2Status,
    fmi2GetBoolean: unsafe extern "C" fn(fmi2Component, Vrs, usize, *mut fmi2Boolean) -> fmi2Status,
    fmi2GetString: unsafe extern "C" fn(fmi2Component, Vrs, usize, *mut fmi2String) -> fmi2Status,
    fmi2SetReal: unsafe extern "C" fn(fmi2Component, Vrs, usize, *const fmi2Real) -> fmi2Status,
    fmi2SetInteger: unsafe extern "C" fn(fmi2Component, Vrs, usize, *const fmi2Integer) -> fmi2Status,
    fmi2SetBoolean: unsafe extern "C" fn(fmi2Component, Vrs, usize, *const fmi2Boolean) -> fmi2Status,
    fmi2SetString: unsafe extern "C" fn(fmi2Component, Vrs, usize, *const fmi2String) -> fmi2Status,
    fmi2GetFMUstate: unsafe extern "C" fn(fmi2Component, *mut fmi2FMUstate) -> fmi2Status,
    fmi2SetFMUstate: unsafe extern "C" fn(fmi2Component, fmi2FMUstate) -> fmi2Status,
    fmi2FreeFMUstate: unsafe extern "C" fn(fmi2Component, *mut fmi2FMUstate) -> fmi2Status,
    fmi2SerializedFMUstateSize: unsafe extern "C" fn(fmi2Component, fmi2FMUstate, *mut usize) -> fmi2Status,
    fmi2SerializeFMUstate: unsafe extern "C" fn(fmi2Component, fmi2FMUstate, *mut fmi2Byte, usize) -> fmi2Status,
    fmi2DeSerializeFMUstate: unsafe extern "C" fn(fmi2Component, *const fmi2Byte, usize, *mut fmi2FMUstate) -> fmi2Status,
    fmi2GetDirectionalDerivative:
        unsafe extern "C" fn(fmi2Component, Vrs, usize, Vrs, usize, *const fmi2Real, *mut fmi2Real) -> fmi2Status,
    fmi2SetRealInputDerivatives:
        unsafe extern "C" fn(fmi2Component, Vrs, usize, *const fmi2Integer, *const fmi2Real) -> fmi2Status,
    fmi2GetRealOutputDerivatives:
        unsafe extern "C" fn(fmi2Component, Vrs, usize, *const fmi2Integer, *mut fmi2Real) -> fmi2Status,
    fmi2DoStep: unsafe extern "C" fn(fmi2Component, fmi2Real, fmi2Real, fmi2Boolean) -> fmi2Status,
    fmi2CancelStep: unsafe extern "C" fn(fmi2Component) -> fmi2Status,
    fmi2GetStatus: unsafe extern "C" fn(fmi2Component, c_int, *mut fmi2Status) -> fmi2Status,
    fmi2GetRealStatus: unsafe extern "C" fn(fmi2Component, c_int, *mut fmi2Real) -> fmi2Status,
    fmi2GetIntegerStatus: unsafe extern "C" fn(fmi2Component, c_int, *mut fmi2Integer) -> fmi2Status,
    fmi2GetBooleanStatus: unsafe extern "C" fn(fmi2Component, c_int, *mut fmi2Boolean) -> fmi2Status,
    fmi2GetStringStatus: unsafe extern "C" fn(fmi2Component, c_int, *mut fmi2String) -> fmi2Status,
    fmi2EnterEventMode: unsafe extern "C" fn(fmi2Component) -> fmi2Status,
    fmi2NewDiscreteStates: unsafe extern "C" fn(fmi2Component, *mut tailboom::fmi::abi::fmi2EventInfo) -> fmi2Status,
    fmi2EnterContinuousTimeMode: unsafe extern "C" fn(fmi2Component) -> fmi2Status,
    fmi2CompletedIntegratorStep:
        unsafe extern "C" fn(fmi2Component, fmi2Boolean, *mut fmi2Boolean, *mut fmi2Boolean) -> fmi2Status,
    fmi2SetTime: unsafe extern "C" fn(fmi2Component, fmi2Real) -> fmi2Status,
    fmi2SetContinuousStates: unsafe extern "C" fn(fmi2Component, *const fmi2Real, usize) -> fmi2Status,
    fmi2GetDerivatives: unsafe extern "C" fn(fmi2Component, *mut fmi2Real, usize) -> fmi2Status,
    fmi2GetEventIndicators: unsafe extern "C" fn(fmi2Component, *mut fmi2Real, usize) -> fmi2Status,
    fmi2GetContinuousStates: unsafe extern "C" fn(fmi2Component, *mut fmi2Real, usize) -> fmi2Status,
    fmi2GetNominalsOfContinuousStates: unsafe extern "C" fn(fmi2Component, *mut fmi2Real, usize) -> fmi2Status,
}
