//! FMI 3.0 functions for what TailBoom does not have: variables of other
//! types and binaries, clocks, configuration mode, discrete
//! states, per-element dependencies and Scheduled Execution. Each checks
//! its instance and the state machine, as every function does, and refuses
//! by name, saying what is missing; a call with no variables is a no-op.
#![allow(non_snake_case, clippy::missing_safety_doc)]

use super::{fmi3Float64, fmi3Instance, fmi3InstanceEnvironment, fmi3LogMessageCallback, fmi3Status, fmi3String};
use super::{fmi3ValueReference, slice, V};
use crate::fmi::abi::{c_text, guarded_as};
use crate::fmi::calls::Call;
use crate::fmi::instance::{refuse, Status};
use std::ffi::c_void;

/// Refuses `function`'s value references: none is of `type_name`.
unsafe fn no_variables(
    c: fmi3Instance,
    call: Call,
    function: &str,
    type_name: &str,
    vrs: *const fmi3ValueReference,
    nvr: usize,
) -> fmi3Status {
    guarded_as(c, V, call, Some(function), |inst| {
        // SAFETY: FMI passes `nvr` value references.
        let Some(&vr) = unsafe { slice(vrs, nvr, "valueReferences") }?.first() else { return Ok(()) };
        let (model, arrays) = (inst.model(), inst.model().arrays());
        match (arrays.len(vr), model.by_vr(vr)) {
            (Some(_), Some(row)) => refuse(format!(
                "value reference {vr} is {}, of type {}: TailBoom has no {type_name} variables",
                arrays.holding(vr).name,
                row.kind.name(V)
            )),
            _ => refuse(format!("unknown value reference {vr}: TailBoom has no {type_name} variables")),
        }
    })
}

/// Getters and setters of the types TailBoom has no variables of.
macro_rules! no_variables_of {
    ($($get:ident, $set:ident, $t:ty, $type_name:literal, $get_call:ident, $set_call:ident;)*) => {$(
        #[no_mangle]
        pub unsafe extern "C" fn $get(
            c: fmi3Instance,
            vrs: *const fmi3ValueReference,
            nvr: usize,
            _values: *mut $t,
            _n: usize,
        ) -> fmi3Status {
            unsafe { no_variables(c, Call::$get_call, stringify!($get), $type_name, vrs, nvr) }
        }

        #[no_mangle]
        pub unsafe extern "C" fn $set(
            c: fmi3Instance,
            vrs: *const fmi3ValueReference,
            nvr: usize,
            _values: *const $t,
            _n: usize,
        ) -> fmi3Status {
            unsafe { no_variables(c, Call::$set_call, stringify!($set), $type_name, vrs, nvr) }
        }
    )*};
}

no_variables_of! {
    fmi3GetFloat32, fmi3SetFloat32, f32, "Float32", GetReal, SetReal;
    fmi3GetInt8, fmi3SetInt8, i8, "Int8", GetInteger, SetInteger;
    fmi3GetUInt8, fmi3SetUInt8, u8, "UInt8", GetInteger, SetInteger;
    fmi3GetInt16, fmi3SetInt16, i16, "Int16", GetInteger, SetInteger;
    fmi3GetUInt16, fmi3SetUInt16, u16, "UInt16", GetInteger, SetInteger;
    fmi3GetUInt32, fmi3SetUInt32, u32, "UInt32", GetInteger, SetInteger;
    fmi3GetInt64, fmi3SetInt64, i64, "Int64", GetInteger, SetInteger;
    fmi3GetUInt64, fmi3SetUInt64, u64, "UInt64", GetInteger, SetInteger;
}

#[no_mangle]
pub unsafe extern "C" fn fmi3GetBinary(
    c: fmi3Instance,
    vrs: *const fmi3ValueReference,
    nvr: usize,
    _sizes: *mut usize,
    _values: *mut *const u8,
    _n: usize,
) -> fmi3Status {
    unsafe { no_variables(c, Call::GetString, "fmi3GetBinary", "Binary", vrs, nvr) }
}

#[no_mangle]
pub unsafe extern "C" fn fmi3SetBinary(
    c: fmi3Instance,
    vrs: *const fmi3ValueReference,
    nvr: usize,
    _sizes: *const usize,
    _values: *const *const u8,
    _n: usize,
) -> fmi3Status {
    unsafe { no_variables(c, Call::SetString, "fmi3SetBinary", "Binary", vrs, nvr) }
}

/// Refuses `function` in any live phase, saying `why`.
fn refused(c: fmi3Instance, call: Call, function: &str, why: &str) -> fmi3Status {
    guarded_as(c, V, call, Some(function), |_| refuse(why))
}

const NO_CLOCKS: &str = "TailBoom has no clocks";

/// Clock, interval and shift functions: TailBoom has no clocks.
macro_rules! no_clocks {
    ($($name:ident($($arg:ident: $t:ty),*);)*) => {$(
        #[no_mangle]
        pub unsafe extern "C" fn $name(c: fmi3Instance, $($arg: $t),*) -> fmi3Status {
            $(let _ = $arg;)*
            refused(c, Call::Clocks, stringify!($name), NO_CLOCKS)
        }
    )*};
}

no_clocks! {
    fmi3GetClock(vrs: *const fmi3ValueReference, nvr: usize, values: *mut u8);
    fmi3SetClock(vrs: *const fmi3ValueReference, nvr: usize, values: *const u8);
    fmi3GetIntervalDecimal(vrs: *const fmi3ValueReference, nvr: usize, intervals: *mut f64, qualifiers: *mut i32);
    fmi3GetIntervalFraction(vrs: *const fmi3ValueReference, nvr: usize, counters: *mut u64, resolutions: *mut u64, qualifiers: *mut i32);
    fmi3GetShiftDecimal(vrs: *const fmi3ValueReference, nvr: usize, shifts: *mut f64);
    fmi3GetShiftFraction(vrs: *const fmi3ValueReference, nvr: usize, counters: *mut u64, resolutions: *mut u64);
    fmi3SetIntervalDecimal(vrs: *const fmi3ValueReference, nvr: usize, intervals: *const f64);
    fmi3SetIntervalFraction(vrs: *const fmi3ValueReference, nvr: usize, counters: *const u64, resolutions: *const u64);
    fmi3SetShiftDecimal(vrs: *const fmi3ValueReference, nvr: usize, shifts: *const f64);
    fmi3SetShiftFraction(vrs: *const fmi3ValueReference, nvr: usize, counters: *const u64, resolutions: *const u64);
    fmi3ActivateModelPartition(clock: fmi3ValueReference, time: fmi3Float64);
}

#[no_mangle]
pub unsafe extern "C" fn fmi3EnterConfigurationMode(c: fmi3Instance) -> fmi3Status {
    let why = "TailBoom has no structural parameters, so no configuration mode";
    refused(c, Call::EnterConfigurationMode, "fmi3EnterConfigurationMode", why)
}

#[no_mangle]
pub unsafe extern "C" fn fmi3ExitConfigurationMode(c: fmi3Instance) -> fmi3Status {
    let why = "TailBoom has no structural parameters, so no configuration mode";
    refused(c, Call::ExitConfigurationMode, "fmi3ExitConfigurationMode", why)
}

#[no_mangle]
pub unsafe extern "C" fn fmi3EvaluateDiscreteStates(c: fmi3Instance) -> fmi3Status {
    let why = "TailBoom has no discrete states (providesEvaluateDiscreteStates = false)";
    refused(c, Call::EvaluateDiscreteStates, "fmi3EvaluateDiscreteStates", why)
}

#[no_mangle]
pub unsafe extern "C" fn fmi3EnterStepMode(c: fmi3Instance) -> fmi3Status {
    super::guarded(c, Call::EnterStepMode, |_| Ok(()))
}

const NO_PER_ELEMENT: &str =
    "per-element dependencies are not provided (providesPerElementDependencies = false): ModelStructure lists them";

#[no_mangle]
pub unsafe extern "C" fn fmi3GetNumberOfVariableDependencies(
    c: fmi3Instance,
    _vr: fmi3ValueReference,
    _n: *mut usize,
) -> fmi3Status {
    refused(c, Call::GetVariableDependencies, "fmi3GetNumberOfVariableDependencies", NO_PER_ELEMENT)
}

#[no_mangle]
pub unsafe extern "C" fn fmi3GetVariableDependencies(
    c: fmi3Instance,
    _dependent: fmi3ValueReference,
    _element_of_dependent: *mut usize,
    _independents: *mut fmi3ValueReference,
    _element_of_independents: *mut usize,
    _kinds: *mut i32,
    _n: usize,
) -> fmi3Status {
    refused(c, Call::GetVariableDependencies, "fmi3GetVariableDependencies", NO_PER_ELEMENT)
}

#[no_mangle]
pub unsafe extern "C" fn fmi3InstantiateScheduledExecution(
    _name: fmi3String,
    _token: fmi3String,
    _resource_path: fmi3String,
    _visible: u8,
    _logging_on: u8,
    env: fmi3InstanceEnvironment,
    logger: Option<fmi3LogMessageCallback>,
    _clock_update: *const c_void,
    _lock_preemption: *const c_void,
    _unlock_preemption: *const c_void,
) -> fmi3Instance {
    if let Some(logger) = logger {
        let message = c_text("fmi3InstantiateScheduledExecution: TailBoom is not a Scheduled Execution FMU");
        // SAFETY: the master's callback, with NUL-terminated strings that outlive the call.
        unsafe { logger(env, Status::Error as fmi3Status, c"logStatusError".as_ptr(), message.as_ptr()) };
    }
    std::ptr::null_mut()
}
