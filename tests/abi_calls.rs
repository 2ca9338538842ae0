//! In-process tests of the FMI 2.0 C ABI (`tailboom::fmi::abi`, through the
//! rlib): instantiation refusals, the state machine, argument checks,
//! parameter validation at fmi2ExitInitializationMode, FMU states and their
//! byte form, and independent instances. Every refusal is checked twice: the
//! status returned, and a log line (through the `fmi` crate's C logger and
//! the `log` crate) naming the function or the variable.

use fmi::fmi2::CallbackFunctions;
use log::Level;
use std::ffi::{c_char, c_int, CStr, CString};
use std::ptr::{null, null_mut};
use tailboom::fmi::abi::*;
use tailboom::fmi::variables::by_name;
use tailboom::fmi::xml::guid;

const OK: fmi2Status = 0;
const ERROR: fmi2Status = 3;
const CO_SIMULATION: c_int = 1;
const MODEL_EXCHANGE: c_int = 0;

// ---------------------------------------------------------------- logging

mod common;
use common::log_lines::{init_logging, lines};

/// Asserts that `name` logged an error line containing every one of `needles`.
#[track_caller]
fn assert_logged(name: &str, needles: &[&str]) {
    let found = lines(name);
    assert!(
        found.iter().any(|(level, m)| *level == Level::Error && needles.iter().all(|n| m.contains(n))),
        "instance {name:?}: no error line containing {needles:?}; logged: {found:#?}"
    );
}

/// Callbacks with the `fmi` crate's C logger (forwarding to `log`). Leaked:
/// the FMU may keep them for the instance's life.
fn callbacks() -> *const fmi2CallbackFunctions {
    init_logging();
    let cb: &'static CallbackFunctions = Box::leak(Box::new(CallbackFunctions::default()));
    cb as *const CallbackFunctions as *const fmi2CallbackFunctions
}

fn vr(name: &str) -> u32 {
    by_name(name).unwrap_or_else(|| panic!("no variable {name}")).vr
}

fn guid_c() -> CString {
    CString::new(guid()).unwrap()
}

// ---------------------------------------------------------------- instance

/// One instance, freed on drop.
struct Fmu {
    c: fmi2Component,
    name: String,
}

impl Fmu {
    fn with_logging(name: &str, logging_on: bool) -> Fmu {
        let cname = CString::new(name).unwrap();
        let c = unsafe {
            fmi2Instantiate(
                cname.as_ptr(),
                CO_SIMULATION,
                guid_c().as_ptr(),
                c"file:///tmp".as_ptr(),
                callbacks(),
                0,
                c_int::from(logging_on),
            )
        };
        assert!(!c.is_null(), "fmi2Instantiate({name}) failed: {:?}", lines(name));
        Fmu { c, name: name.to_string() }
    }

    fn new(name: &str) -> Fmu {
        Fmu::with_logging(name, false)
    }

    #[track_caller]
    fn logged(&self, needles: &[&str]) {
        assert_logged(&self.name, needles);
    }

    fn log_count(&self) -> usize {
        lines(&self.name).len()
    }

    fn setup(&self, start: f64) -> fmi2Status {
        unsafe { fmi2SetupExperiment(self.c, 0, 0.0, start, 0, 0.0) }
    }

    fn enter(&self) -> fmi2Status {
        unsafe { fmi2EnterInitializationMode(self.c) }
    }

    fn exit(&self) -> fmi2Status {
        unsafe { fmi2ExitInitializationMode(self.c) }
    }

    fn terminate(&self) -> fmi2Status {
        unsafe { fmi2Terminate(self.c) }
    }

    fn reset(&self) -> fmi2Status {
        unsafe { fmi2Reset(self.c) }
    }

    fn step(&self, t: f64, h: f64) -> fmi2Status {
        unsafe { fmi2DoStep(self.c, t, h, 1) }
    }

    /// setup(0), enter, exit: all must succeed.
    #[track_caller]
    fn init(&self) {
        assert_eq!(self.setup(0.0), OK);
        assert_eq!(self.enter(), OK);
        assert_eq!(self.exit(), OK, "{:?}", lines(&self.name));
    }

    fn set_real(&self, values: &[(&str, f64)]) -> fmi2Status {
        let vrs: Vec<u32> = values.iter().map(|(n, _)| vr(n)).collect();
        let xs: Vec<f64> = values.iter().map(|(_, x)| *x).collect();
        unsafe { fmi2SetReal(self.c, vrs.as_ptr(), vrs.len(), xs.as_ptr()) }
    }

    fn set_int(&self, name: &str, value: i32) -> fmi2Status {
        unsafe { fmi2SetInteger(self.c, &vr(name), 1, &value) }
    }

    fn set_bool(&self, name: &str, value: bool) -> fmi2Status {
        unsafe { fmi2SetBoolean(self.c, &vr(name), 1, &c_int::from(value)) }
    }

    fn get_real(&self, names: &[&str]) -> (fmi2Status, Vec<f64>) {
        let vrs: Vec<u32> = names.iter().map(|n| vr(n)).collect();
        let mut out = vec![f64::NAN; names.len()];
        let status = unsafe { fmi2GetReal(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) };
        (status, out)
    }

    #[track_caller]
    fn reals(&self, names: &[&str]) -> Vec<f64> {
        let (status, out) = self.get_real(names);
        assert_eq!(status, OK, "fmi2GetReal({names:?}): {:?}", lines(&self.name));
        out
    }

    fn time(&self) -> f64 {
        let mut t = f64::NAN;
        assert_eq!(unsafe { fmi2GetRealStatus(self.c, 2, &mut t) }, OK);
        t
    }

    fn get_state(&self) -> fmi2FMUstate {
        let mut s: fmi2FMUstate = null_mut();
        assert_eq!(unsafe { fmi2GetFMUstate(self.c, &mut s) }, OK);
        assert!(!s.is_null());
        s
    }

    fn free_state(&self, mut s: fmi2FMUstate) {
        assert_eq!(unsafe { fmi2FreeFMUstate(self.c, &mut s) }, OK);
        assert!(s.is_null(), "fmi2FreeFMUstate sets the pointer to NULL");
    }

    fn serialize(&self, s: fmi2FMUstate) -> Vec<u8> {
        let mut size = 0usize;
        assert_eq!(unsafe { fmi2SerializedFMUstateSize(self.c, s, &mut size) }, OK);
        assert!(size > 0);
        let mut bytes = vec![0u8; size];
        assert_eq!(unsafe { fmi2SerializeFMUstate(self.c, s, bytes.as_mut_ptr() as *mut fmi2Byte, size) }, OK);
        bytes
    }

    /// The instance's current FMU state in byte form.
    fn state_bytes(&self) -> Vec<u8> {
        let s = self.get_state();
        let bytes = self.serialize(s);
        self.free_state(s);
        bytes
    }

    fn deserialize(&self, bytes: *const u8, size: usize, state: &mut fmi2FMUstate) -> fmi2Status {
        unsafe { fmi2DeSerializeFMUstate(self.c, bytes as *const fmi2Byte, size, state) }
    }
}

impl Drop for Fmu {
    fn drop(&mut self) {
        unsafe { fmi2FreeInstance(self.c) }
    }
}

const OUTPUTS: &[&str] =
    &["tip.w", "tip.w_dot", "tip.w_ddot", "root.M", "root.Q", "root.strain", "q[1]", "q[2]", "q[4]", "w[7]", "w[20]"];

/// Steps `n` times with a varying F_z, returning the output bits after each step.
fn run(fmu: &Fmu, n: usize, h: f64, seed: f64) -> Vec<Vec<u64>> {
    let mut trace = Vec::with_capacity(n);
    for k in 0..n {
        let t = fmu.time();
        assert_eq!(fmu.set_real(&[("F_z", 800.0 * (0.37 * k as f64 + seed).sin())]), OK);
        assert_eq!(fmu.step(t, h), OK, "{:?}", lines(&fmu.name));
        trace.push(fmu.reals(OUTPUTS).iter().map(|x| x.to_bits()).collect());
    }
    trace
}

/// Asserts two traces are bit-identical, reporting the first difference.
#[track_caller]
fn assert_same_trace(got: &[Vec<u64>], expected: &[Vec<u64>], what: &str) {
    assert_eq!(got.len(), expected.len(), "{what}: trace lengths");
    if let Some(k) = (0..got.len()).find(|&k| got[k] != expected[k]) {
        let i = (0..OUTPUTS.len()).find(|&i| got[k][i] != expected[k][i]).expect("a differing output");
        let (g, e) = (f64::from_bits(got[k][i]), f64::from_bits(expected[k][i]));
        panic!(
            "{what}: first difference after step {}: {} = {g:e}, expected {e:e} (diff {:e})",
            k + 1,
            OUTPUTS[i],
            g - e
        );
    }
}

// ------------------------------------------------------------ instantiate

fn instantiate_raw(
    name: *const c_char,
    fmu_type: c_int,
    guid: *const c_char,
    cb: *const fmi2CallbackFunctions,
) -> fmi2Component {
    unsafe { fmi2Instantiate(name, fmu_type, guid, null(), cb, 0, 0) }
}

#[test]
fn types_platform_and_version() {
    assert_eq!(unsafe { CStr::from_ptr(fmi2GetTypesPlatform()) }.to_str().unwrap(), "default");
    assert_eq!(unsafe { CStr::from_ptr(fmi2GetVersion()) }.to_str().unwrap(), "2.0");
}

#[test]
fn instantiate_logs_creation_when_logging_is_on() {
    let fmu = Fmu::with_logging("created-logging", true);
    assert!(lines(&fmu.name)
        .iter()
        .any(|(l, m)| *l == Level::Info && m.contains("fmi2Instantiate") && m.contains("created")));
    let quiet = Fmu::new("created-quiet");
    assert_eq!(quiet.log_count(), 0, "with loggingOn = false, OK messages are not sent");
}

#[test]
fn wrong_guid_is_refused_with_a_log_line() {
    let bad = "{00000000-0000-0000-0000-000000000000}";
    let guid = CString::new(bad).unwrap();
    let c = instantiate_raw(c"wrong-guid".as_ptr(), CO_SIMULATION, guid.as_ptr(), callbacks());
    assert!(c.is_null());
    assert_logged("wrong-guid", &["fmi2Instantiate", "fmuGUID", bad]);

    let c = instantiate_raw(c"null-guid".as_ptr(), CO_SIMULATION, null(), callbacks());
    assert!(c.is_null());
    assert_logged("null-guid", &["fmi2Instantiate", "fmuGUID is NULL"]);
}

/// A packed variant (`fmu-build --defaults`) is found by its GUID in the
/// resources folder the master names, starts from its own values, and a
/// broken defaults file is refused with a line naming the file and field.
#[test]
fn a_variant_is_found_by_its_resources_and_a_broken_one_refused() {
    use tailboom::fmi::defaults::{Defaults, FILE};
    let dir = std::env::temp_dir().join(format!("tailboom-variant-{} dir", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let text = r#"{"format": "tailboom-defaults", "version": 1, "model": "TailBoom", "name": "Stiff",
                   "description": "a stiffer boom", "start": {"E": 1.1e11, "rotor.enabled": true}}"#;
    let variant = serde_json::from_str::<Defaults>(text).unwrap().variant().unwrap();
    std::fs::write(dir.join(FILE), text).unwrap();
    // the URI of a folder whose name needs percent-encoding
    let uri = CString::new(format!("file://{}", dir.display().to_string().replace(' ', "%20"))).unwrap();
    let instantiate = |name: &std::ffi::CStr, guid: &str| unsafe {
        let guid = CString::new(guid).unwrap();
        fmi2Instantiate(name.as_ptr(), CO_SIMULATION, guid.as_ptr(), uri.as_ptr(), callbacks(), 0, 0)
    };
    let c = instantiate(c"variant", variant.guid());
    assert!(!c.is_null(), "{:?}", lines("variant"));
    let fmu = Fmu { c, name: "variant".into() };
    assert_eq!(fmu.setup(0.0), OK);
    assert_eq!(fmu.enter(), OK);
    assert_eq!(fmu.reals(&["E"]), [1.1e11], "the variant's start value");
    let c = instantiate(c"variant-base", guid());
    assert!(!c.is_null(), "the base model's GUID still names the base model");
    drop(Fmu { c, name: "variant-base".into() });

    std::fs::write(dir.join(FILE), text.replace("1.1e11", "-1")).unwrap();
    let c = instantiate(c"variant-broken", "{11111111-0000-0000-0000-000000000000}");
    assert!(c.is_null());
    assert_logged("variant-broken", &["fmi2Instantiate", FILE, "E = -1"]);
    std::fs::write(dir.join(FILE), "{ not json").unwrap();
    let c = instantiate(c"variant-garbled", "{11111111-0000-0000-0000-000000000000}");
    assert!(c.is_null());
    assert_logged("variant-garbled", &["fmi2Instantiate", FILE, "line 1"]);
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn null_callbacks_pointer_is_refused() {
    let guid = guid_c();
    let c = instantiate_raw(c"null-callbacks".as_ptr(), CO_SIMULATION, guid.as_ptr(), null());
    assert!(c.is_null());
    assert!(lines("null-callbacks").is_empty(), "there is no logger to log to");
}

#[test]
fn null_logger_is_refused_without_crash() {
    init_logging();
    let guid = guid_c();
    let cb = CallbackFunctions { logger: None, ..CallbackFunctions::default() };
    let c = instantiate_raw(c"null-logger".as_ptr(), CO_SIMULATION, guid.as_ptr(), &cb as *const _ as *const _);
    assert!(c.is_null());
    // Even when every other argument is wrong too.
    let c = instantiate_raw(null(), MODEL_EXCHANGE, null(), &cb as *const _ as *const _);
    assert!(c.is_null());
}

#[test]
fn null_instance_name_is_refused_with_a_log_line() {
    let guid = guid_c();
    let c = instantiate_raw(null(), CO_SIMULATION, guid.as_ptr(), callbacks());
    assert!(c.is_null());
    // The logger gets "" for the instance name.
    assert_logged("", &["fmi2Instantiate", "instanceName is NULL"]);
}

#[test]
fn model_exchange_is_refused_by_rotor_load_and_another_type_by_both() {
    let guid = guid_c();
    let c = instantiate_raw(c"as-model-exchange".as_ptr(), MODEL_EXCHANGE, guid.as_ptr(), callbacks());
    assert!(!c.is_null(), "TailBoom serves Model Exchange too");
    unsafe { fmi2FreeInstance(c) };
    let rotor = std::ffi::CString::new(tailboom::fmi::model::ROTOR_LOAD.guid()).unwrap();
    let c = instantiate_raw(c"rotor-as-model-exchange".as_ptr(), MODEL_EXCHANGE, rotor.as_ptr(), callbacks());
    assert!(c.is_null());
    assert_logged("rotor-as-model-exchange", &["fmi2Instantiate", "fmuType 0", "RotorLoad", "Co-Simulation"]);
    let c = instantiate_raw(c"as-type-7".as_ptr(), 7, guid.as_ptr(), callbacks());
    assert!(c.is_null());
    assert_logged("as-type-7", &["fmuType 7"]);
}

#[test]
fn format_string_instance_name_is_passed_as_data() {
    let fmu = Fmu::new("%s%n%x%p");
    assert_eq!(fmu.step(0.0, 0.1), ERROR);
    fmu.logged(&["fmi2DoStep is not allowed in instantiated"]);
}

#[test]
fn null_component_is_refused_and_free_of_null_is_harmless() {
    unsafe {
        fmi2FreeInstance(null_mut());
        assert_eq!(fmi2DoStep(null_mut(), 0.0, 0.1, 1), ERROR);
        assert_eq!(fmi2Reset(null_mut()), ERROR);
        assert_eq!(fmi2GetReal(null_mut(), null(), 0, null_mut()), ERROR);
        let mut s: fmi2FMUstate = null_mut();
        assert_eq!(fmi2GetFMUstate(null_mut(), &mut s), ERROR);
        assert!(s.is_null());
    }
}

// ---------------------------------------------------------- state machine

#[test]
fn do_step_before_initialization_is_refused() {
    let fmu = Fmu::new("step-early");
    assert_eq!(fmu.step(0.0, 1e-3), ERROR);
    fmu.logged(&["fmi2DoStep is not allowed in instantiated"]);
    assert_eq!(fmu.setup(0.0), OK);
    assert_eq!(fmu.enter(), OK);
    assert_eq!(fmu.step(0.0, 1e-3), ERROR);
    fmu.logged(&["fmi2DoStep is not allowed in initialization mode"]);
    assert_eq!(fmu.exit(), OK, "the refusals changed nothing");
    assert_eq!(fmu.step(0.0, 1e-3), OK);
}

#[test]
fn setup_experiment_after_entering_initialization_is_refused() {
    let fmu = Fmu::new("setup-late");
    assert_eq!(fmu.setup(2.0), OK);
    assert_eq!(fmu.enter(), OK);
    assert_eq!(fmu.setup(5.0), ERROR);
    fmu.logged(&["fmi2SetupExperiment is not allowed in initialization mode"]);
    assert_eq!(fmu.exit(), OK);
    assert_eq!(fmu.setup(5.0), ERROR);
    fmu.logged(&["fmi2SetupExperiment is not allowed in step mode"]);
    assert_eq!(fmu.time(), 2.0, "the refused setups did not move the start time");
    assert_eq!(fmu.step(2.0, 0.01), OK);
}

#[test]
fn invalid_experiment_is_refused() {
    let fmu = Fmu::new("bad-experiment");
    assert_eq!(unsafe { fmi2SetupExperiment(fmu.c, 0, 0.0, f64::NAN, 0, 0.0) }, ERROR);
    fmu.logged(&["fmi2SetupExperiment", "start time NaN"]);
    assert_eq!(unsafe { fmi2SetupExperiment(fmu.c, 0, 0.0, 1.0, 1, 0.5) }, ERROR);
    fmu.logged(&["fmi2SetupExperiment", "stop time"]);
    assert_eq!(unsafe { fmi2SetupExperiment(fmu.c, 1, 1e-6, 1.0, 1, 3.0) }, OK);
    assert_eq!(fmu.enter(), OK);
    assert_eq!(fmu.exit(), OK);
    assert_eq!(fmu.time(), 1.0);
}

#[test]
fn exit_and_enter_initialization_twice_are_refused() {
    let fmu = Fmu::new("exit-twice");
    assert_eq!(fmu.exit(), ERROR);
    fmu.logged(&["fmi2ExitInitializationMode is not allowed in instantiated"]);
    assert_eq!(fmu.enter(), OK);
    assert_eq!(fmu.enter(), ERROR);
    fmu.logged(&["fmi2EnterInitializationMode is not allowed in initialization mode"]);
    assert_eq!(fmu.exit(), OK);
    assert_eq!(fmu.exit(), ERROR);
    fmu.logged(&["fmi2ExitInitializationMode is not allowed in step mode"]);
    assert_eq!(fmu.step(0.0, 1e-3), OK, "still in step mode");
}

#[test]
fn get_real_while_instantiated_is_refused() {
    let fmu = Fmu::new("get-early");
    let (status, out) = fmu.get_real(&["tip.w", "E"]);
    assert_eq!(status, ERROR);
    assert!(out.iter().all(|x| x.is_nan()), "nothing was written");
    fmu.logged(&["fmi2GetReal is not allowed in instantiated"]);
    let mut i = 0;
    assert_eq!(unsafe { fmi2GetInteger(fmu.c, &vr("nModes"), 1, &mut i) }, ERROR);
    fmu.logged(&["fmi2GetInteger is not allowed in instantiated"]);
    assert_eq!(unsafe { fmi2GetBoolean(fmu.c, &vr("rotor.enabled"), 1, &mut i) }, ERROR);
    fmu.logged(&["fmi2GetBoolean is not allowed in instantiated"]);
    let mut d = 0.0;
    assert_eq!(unsafe { fmi2GetDirectionalDerivative(fmu.c, &vr("root.M"), 1, &vr("F_z"), 1, &1.0, &mut d) }, ERROR);
    fmu.logged(&["fmi2GetDirectionalDerivative is not allowed in instantiated"]);
    assert_eq!(fmu.enter(), OK);
    // In initialization mode the same reads are fine.
    assert_eq!(fmu.reals(&["E"]), [72e9]);
    assert!(fmu.reals(&["tip.w"])[0] == 0.0);
}

#[test]
fn terminate_twice_and_calls_after_terminate() {
    let fmu = Fmu::new("terminate-twice");
    assert_eq!(fmu.terminate(), ERROR);
    fmu.logged(&["fmi2Terminate is not allowed in instantiated"]);
    fmu.init();
    assert_eq!(fmu.set_real(&[("F_z", 1000.0)]), OK);
    assert_eq!(fmu.step(0.0, 0.01), OK);
    let before = fmu.reals(OUTPUTS);
    assert_eq!(fmu.terminate(), OK);
    assert_eq!(fmu.terminate(), ERROR);
    fmu.logged(&["fmi2Terminate is not allowed in terminated"]);
    assert_eq!(fmu.step(0.01, 0.01), ERROR);
    fmu.logged(&["fmi2DoStep is not allowed in terminated"]);
    assert_eq!(fmu.set_real(&[("F_z", 5.0)]), ERROR);
    fmu.logged(&["fmi2SetReal is not allowed in terminated"]);
    assert_eq!(fmu.set_int("nModes", 3), ERROR);
    fmu.logged(&["fmi2SetInteger is not allowed in terminated"]);
    assert_eq!(unsafe { fmi2SetRealInputDerivatives(fmu.c, &vr("F_z"), 1, &1, &1.0) }, ERROR);
    fmu.logged(&["fmi2SetRealInputDerivatives is not allowed in terminated"]);
    assert_eq!(fmu.enter(), ERROR);
    fmu.logged(&["fmi2EnterInitializationMode is not allowed in terminated"]);
    // Outputs stay readable, and are those of the last step.
    assert_eq!(fmu.reals(OUTPUTS), before);
    assert_eq!(fmu.reals(&["F_z"]), [1000.0]);
    let mut terminated = 0;
    assert_eq!(unsafe { fmi2GetBooleanStatus(fmu.c, 3, &mut terminated) }, OK);
    assert_eq!(terminated, 1);
    // Reset brings it back to instantiated with start values.
    assert_eq!(fmu.reset(), OK);
    assert_eq!(fmu.step(0.01, 0.01), ERROR);
    fmu.logged(&["fmi2DoStep is not allowed in instantiated"]);
    fmu.init();
    assert_eq!(fmu.reals(&["F_z", "tip.w"]), [0.0, 0.0]);
    assert_eq!(fmu.step(0.0, 0.01), OK);
}

#[test]
fn cancel_step_and_status_queries() {
    let fmu = Fmu::new("cancel");
    let mut s = 0;
    assert_eq!(unsafe { fmi2GetStatus(fmu.c, 0, &mut s) }, ERROR);
    fmu.logged(&["fmi2GetStatus is not allowed in instantiated"]);
    fmu.init();
    assert_eq!(unsafe { fmi2CancelStep(fmu.c) }, ERROR);
    fmu.logged(&["fmi2CancelStep is not allowed in step mode"]);
    assert_eq!(unsafe { fmi2GetStatus(fmu.c, 0, &mut s) }, OK);
    assert_eq!(s, OK);
    assert_eq!(unsafe { fmi2GetStatus(fmu.c, 1, &mut s) }, ERROR);
    fmu.logged(&["fmi2GetStatus", "status kind 1"]);
    let mut i = 0;
    assert_eq!(unsafe { fmi2GetIntegerStatus(fmu.c, 0, &mut i) }, ERROR);
    let mut text: fmi2String = null();
    assert_eq!(unsafe { fmi2GetStringStatus(fmu.c, 1, &mut text) }, ERROR);
    assert_eq!(unsafe { fmi2GetRealStatus(fmu.c, 2, null_mut()) }, ERROR);
    fmu.logged(&["value is NULL"]);
    let mut t = 0.0;
    assert_eq!(unsafe { fmi2GetRealStatus(fmu.c, 0, &mut t) }, ERROR);
    assert_eq!(fmu.step(0.0, 0.25), OK);
    assert_eq!(fmu.time(), 0.25);
    // The first derivative of tip.w is tip.w_dot; order 3 and inputs are refused by name.
    let mut out = 0.0;
    assert_eq!(unsafe { fmi2GetRealOutputDerivatives(fmu.c, &vr("tip.w"), 1, &1, &mut out) }, OK);
    assert_eq!(out, fmu.reals(&["tip.w_dot"])[0]);
    assert_eq!(unsafe { fmi2GetRealOutputDerivatives(fmu.c, &vr("tip.w"), 1, &3, &mut out) }, ERROR);
    fmu.logged(&["fmi2GetRealOutputDerivatives", "derivative order 3 of tip.w"]);
    assert_eq!(unsafe { fmi2GetRealOutputDerivatives(fmu.c, &vr("F_z"), 1, &1, &mut out) }, ERROR);
    fmu.logged(&["fmi2GetRealOutputDerivatives", "F_z is not an output"]);
}

#[test]
fn unknown_log_category_is_refused() {
    let fmu = Fmu::new("categories");
    let cats = [c"logEvents".as_ptr(), c"logNoSuchThing".as_ptr()];
    assert_eq!(unsafe { fmi2SetDebugLogging(fmu.c, 1, 2, cats.as_ptr()) }, ERROR);
    fmu.logged(&["fmi2SetDebugLogging", "logNoSuchThing"]);
    let nul = [null()];
    assert_eq!(unsafe { fmi2SetDebugLogging(fmu.c, 1, 1, nul.as_ptr()) }, ERROR);
    fmu.logged(&["fmi2SetDebugLogging", "category is NULL"]);
    assert_eq!(unsafe { fmi2SetDebugLogging(fmu.c, 1, 1, null()) }, ERROR);
    fmu.logged(&["fmi2SetDebugLogging", "categories is NULL"]);
    assert_eq!(unsafe { fmi2SetDebugLogging(fmu.c, 1, 1, cats.as_ptr()) }, OK);
    // logEvents is on: initialization reports the beam.
    fmu.init();
    assert!(lines(&fmu.name).iter().any(|(l, m)| *l == Level::Info && m.contains("initialized at t = 0")));
}

// --------------------------------------------------------------- arguments

#[test]
fn unknown_value_references_are_refused() {
    let fmu = Fmu::new("unknown-vr");
    fmu.init();
    let vrs = [vr("tip.w"), 99_999];
    let mut out = [f64::NAN; 2];
    assert_eq!(unsafe { fmi2GetReal(fmu.c, vrs.as_ptr(), 2, out.as_mut_ptr()) }, ERROR);
    fmu.logged(&["fmi2GetReal", "unknown value reference 99999"]);
    assert_eq!(unsafe { fmi2SetReal(fmu.c, &u32::MAX, 1, &1.0) }, ERROR);
    fmu.logged(&["fmi2SetReal", &format!("unknown value reference {}", u32::MAX)]);
    let mut i = 0;
    assert_eq!(unsafe { fmi2GetInteger(fmu.c, &vr("E"), 1, &mut i) }, ERROR);
    fmu.logged(&["fmi2GetInteger", "is E, of type Real, not Integer"]);
    assert_eq!(unsafe { fmi2GetBoolean(fmu.c, &vr("nModes"), 1, &mut i) }, ERROR);
    fmu.logged(&["fmi2GetBoolean", "nModes"]);
    let mut s: fmi2String = null();
    assert_eq!(unsafe { fmi2GetString(fmu.c, &vr("E"), 1, &mut s) }, ERROR);
    fmu.logged(&["fmi2GetString", "is E, of type Real, not String"]);
    assert_eq!(unsafe { fmi2SetString(fmu.c, &0, 1, &c"x".as_ptr()) }, ERROR);
    fmu.logged(&["fmi2SetString", "is L, of type Real, not String"]);
    assert_eq!(unsafe { fmi2GetBoolean(fmu.c, &vr("modes.file"), 1, &mut i) }, ERROR);
    fmu.logged(&["fmi2GetBoolean", "is modes.file, of type String, not Boolean"]);

    // A set that fails on any element changes none of them.
    let vrs = [vr("F_z"), 123_456];
    assert_eq!(unsafe { fmi2SetReal(fmu.c, vrs.as_ptr(), 2, [500.0, 1.0].as_ptr()) }, ERROR);
    fmu.logged(&["fmi2SetReal", "unknown value reference 123456"]);
    assert_eq!(fmu.reals(&["F_z"]), [0.0]);

    // Outputs, calculated and fixed parameters cannot be set in step mode.
    assert_eq!(fmu.set_real(&[("tip.w", 1.0)]), ERROR);
    fmu.logged(&["fmi2SetReal", "tip.w has causality output and cannot be set"]);
    assert_eq!(fmu.set_real(&[("f[1]", 1.0)]), ERROR);
    fmu.logged(&["fmi2SetReal", "f[1] has causality calculatedParameter"]);
    assert_eq!(fmu.set_real(&[("E", 70e9)]), ERROR);
    fmu.logged(&["fmi2SetReal", "E is a fixed parameter"]);
    assert_eq!(fmu.set_int("nModes", 2), ERROR);
    fmu.logged(&["fmi2SetInteger", "nModes is a fixed parameter"]);
    assert_eq!(fmu.reals(&["E"]), [72e9]);
    assert_eq!(fmu.step(0.0, 1e-3), OK);
}

#[test]
fn null_arrays_with_elements_are_refused() {
    let fmu = Fmu::new("null-arrays");
    fmu.init();
    let v = vr("F_z");
    let mut x = 0.0;
    let mut i: c_int = 0;
    unsafe {
        assert_eq!(fmi2GetReal(fmu.c, null(), 1, &mut x), ERROR);
        fmu.logged(&["fmi2GetReal", "vr is NULL with 1 elements"]);
        assert_eq!(fmi2GetReal(fmu.c, &v, 1, null_mut()), ERROR);
        fmu.logged(&["fmi2GetReal", "value is NULL with 1 elements"]);
        assert_eq!(fmi2SetReal(fmu.c, null(), 3, &x), ERROR);
        fmu.logged(&["fmi2SetReal", "vr is NULL with 3 elements"]);
        assert_eq!(fmi2SetReal(fmu.c, &v, 1, null()), ERROR);
        fmu.logged(&["fmi2SetReal", "value is NULL with 1 elements"]);
        assert_eq!(fmi2GetInteger(fmu.c, &vr("nModes"), 1, null_mut()), ERROR);
        fmu.logged(&["fmi2GetInteger", "value is NULL"]);
        assert_eq!(fmi2SetInteger(fmu.c, null(), 1, &i), ERROR);
        fmu.logged(&["fmi2SetInteger", "vr is NULL"]);
        assert_eq!(fmi2GetBoolean(fmu.c, null(), 2, &mut i), ERROR);
        fmu.logged(&["fmi2GetBoolean", "vr is NULL with 2 elements"]);
        assert_eq!(fmi2SetBoolean(fmu.c, &vr("rotor.enabled"), 1, null()), ERROR);
        fmu.logged(&["fmi2SetBoolean", "value is NULL"]);
        assert_eq!(fmi2GetString(fmu.c, null(), 1, null_mut()), ERROR);
        fmu.logged(&["fmi2GetString", "vr is NULL"]);
        assert_eq!(fmi2SetString(fmu.c, null(), 1, null()), ERROR);
        fmu.logged(&["fmi2SetString", "vr is NULL"]);
        assert_eq!(fmi2GetDirectionalDerivative(fmu.c, &vr("root.M"), 1, &v, 1, null(), &mut x), ERROR);
        fmu.logged(&["fmi2GetDirectionalDerivative", "dvKnown is NULL"]);
        assert_eq!(fmi2GetDirectionalDerivative(fmu.c, &vr("root.M"), 1, &v, 1, &1.0, null_mut()), ERROR);
        fmu.logged(&["fmi2GetDirectionalDerivative", "dvUnknown is NULL"]);
        assert_eq!(fmi2SetRealInputDerivatives(fmu.c, &v, 1, null(), &1.0), ERROR);
        fmu.logged(&["fmi2SetRealInputDerivatives", "order is NULL"]);
        let mut s: fmi2FMUstate = null_mut();
        assert_eq!(fmi2GetFMUstate(fmu.c, null_mut()), ERROR);
        fmu.logged(&["fmi2GetFMUstate", "FMUstate argument is NULL"]);
        assert_eq!(fmi2SetFMUstate(fmu.c, null_mut()), ERROR);
        fmu.logged(&["fmi2SetFMUstate", "FMU state is NULL"]);
        assert_eq!(fmi2SerializedFMUstateSize(fmu.c, null_mut(), &mut 0), ERROR);
        fmu.logged(&["fmi2SerializedFMUstateSize", "FMU state is NULL"]);
        assert_eq!(fmi2GetFMUstate(fmu.c, &mut s), OK);
        assert_eq!(fmi2SerializedFMUstateSize(fmu.c, s, null_mut()), ERROR);
        fmu.logged(&["fmi2SerializedFMUstateSize", "size is NULL"]);
        assert_eq!(fmi2SerializeFMUstate(fmu.c, s, null_mut(), 1 << 16), ERROR);
        fmu.logged(&["fmi2SerializeFMUstate", "serializedState is NULL"]);
        assert_eq!(fmi2DeSerializeFMUstate(fmu.c, null(), 10, &mut s), ERROR);
        fmu.logged(&["fmi2DeSerializeFMUstate", "serializedState is NULL"]);
        let bytes = fmu.serialize(s);
        assert_eq!(fmi2DeSerializeFMUstate(fmu.c, bytes.as_ptr() as _, bytes.len(), null_mut()), ERROR);
        fmu.logged(&["fmi2DeSerializeFMUstate", "FMUstate argument is NULL"]);
        fmu.free_state(s);
    }
    assert_eq!(fmu.step(0.0, 1e-3), OK);
}

#[test]
fn zero_elements_with_null_arrays_are_fine() {
    let fmu = Fmu::new("zero-elements");
    unsafe {
        assert_eq!(fmi2SetReal(fmu.c, null(), 0, null()), OK);
        assert_eq!(fmi2SetInteger(fmu.c, null(), 0, null()), OK);
        assert_eq!(fmi2SetBoolean(fmu.c, null(), 0, null()), OK);
        assert_eq!(fmi2SetString(fmu.c, null(), 0, null()), OK);
        assert_eq!(fmi2SetRealInputDerivatives(fmu.c, null(), 0, null(), null()), OK);
        assert_eq!(fmi2SetDebugLogging(fmu.c, 1, 0, null()), OK);
    }
    fmu.init();
    unsafe {
        assert_eq!(fmi2GetReal(fmu.c, null(), 0, null_mut()), OK);
        assert_eq!(fmi2GetInteger(fmu.c, null(), 0, null_mut()), OK);
        assert_eq!(fmi2GetBoolean(fmu.c, null(), 0, null_mut()), OK);
        assert_eq!(fmi2GetString(fmu.c, null(), 0, null_mut()), OK);
        assert_eq!(fmi2SetReal(fmu.c, null(), 0, null()), OK);
        assert_eq!(fmi2GetDirectionalDerivative(fmu.c, null(), 0, null(), 0, null(), null_mut()), OK);
        assert_eq!(fmi2SetRealInputDerivatives(fmu.c, null(), 0, null(), null()), OK);
        let mut slot: fmi2FMUstate = null_mut();
        assert_eq!(fmi2FreeFMUstate(fmu.c, &mut slot), OK, "freeing a NULL state is a no-op");
        assert_eq!(fmi2FreeFMUstate(fmu.c, null_mut()), OK);
    }
    assert!(lines(&fmu.name).iter().all(|(l, _)| *l != Level::Error), "{:?}", lines(&fmu.name));
    assert_eq!(fmu.step(0.0, 1e-3), OK);
}

#[test]
fn non_finite_values_are_refused() {
    let fmu = Fmu::new("non-finite");
    for x in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        assert_eq!(fmu.set_real(&[("E", x)]), ERROR);
        fmu.logged(&["fmi2SetReal", &format!("E = {x} rejected")]);
    }
    fmu.init();
    assert_eq!(fmu.set_real(&[("F_z", 250.0)]), OK);
    for name in ["F_z", "F_tip_z", "q_z[3]", "q_z[20]"] {
        for x in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            assert_eq!(fmu.set_real(&[(name, x)]), ERROR);
            fmu.logged(&["fmi2SetReal", &format!("{name} = {x} rejected: values must be finite")]);
        }
    }
    // The tunable zeta is refused too, and a mixed call changes nothing.
    assert_eq!(fmu.set_real(&[("F_z", 1.0), ("zeta", f64::NAN)]), ERROR);
    fmu.logged(&["fmi2SetReal", "zeta = NaN rejected"]);
    assert_eq!(fmu.reals(&["F_z", "F_tip_z", "q_z[3]", "zeta", "E"]), [250.0, 0.0, 0.0, 0.0, 72e9]);
    // Input derivatives must be finite too.
    assert_eq!(unsafe { fmi2SetRealInputDerivatives(fmu.c, &vr("F_z"), 1, &1, &f64::NAN) }, ERROR);
    fmu.logged(&["fmi2SetRealInputDerivatives", "F_z = NaN rejected"]);
    assert_eq!(unsafe { fmi2SetRealInputDerivatives(fmu.c, &vr("F_z"), 1, &2, &1.0) }, ERROR);
    fmu.logged(&["fmi2SetRealInputDerivatives", "order 2"]);
    assert_eq!(unsafe { fmi2SetRealInputDerivatives(fmu.c, &vr("E"), 1, &1, &1.0) }, ERROR);
    fmu.logged(&["fmi2SetRealInputDerivatives", "E is not an input"]);
    assert_eq!(fmu.step(0.0, 1e-3), OK);
    assert!(fmu.reals(OUTPUTS).iter().all(|x| x.is_finite()));
}

#[test]
fn non_positive_step_sizes_are_refused() {
    let fmu = Fmu::new("bad-h");
    fmu.init();
    assert_eq!(fmu.step(0.0, 0.01), OK);
    let before = fmu.state_bytes();
    for h in [0.0, -0.0, -1e-3, f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        assert_eq!(fmu.step(0.01, h), ERROR, "h = {h}");
        fmu.logged(&["fmi2DoStep", &format!("communication step size {h} rejected")]);
    }
    assert_eq!(fmu.state_bytes(), before, "refused steps change nothing");
    assert_eq!(fmu.time(), 0.01);
    assert_eq!(fmu.step(0.01, 0.01), OK);
}

#[test]
fn wrong_communication_points_are_refused() {
    let fmu = Fmu::new("bad-t");
    assert_eq!(fmu.setup(10.0), OK);
    assert_eq!(fmu.enter(), OK);
    assert_eq!(fmu.exit(), OK);
    assert_eq!(fmu.step(0.0, 0.01), ERROR);
    fmu.logged(&["fmi2DoStep", "communication point 0 s is not the FMU's time 10 s"]);
    assert_eq!(fmu.step(10.0, 0.5), OK);
    let before = fmu.state_bytes();
    for t in [10.0, 10.6, 11.0, -10.5, f64::NAN, f64::INFINITY] {
        assert_eq!(fmu.step(t, 0.5), ERROR, "t = {t}");
        fmu.logged(&["fmi2DoStep", &format!("communication point {t} s")]);
    }
    assert_eq!(fmu.state_bytes(), before);
    assert_eq!(fmu.time(), 10.5);
    assert_eq!(fmu.step(10.5, 0.5), OK);
    assert_eq!(fmu.time(), 11.0);
}

// -------------------------------------------------------------- parameters

enum Bad {
    Real(&'static str, f64, f64),
    Int(&'static str, i32, i32),
}

fn check_bad_parameter(case: Bad, instance: &str, set_in_initialization: bool) {
    let fmu = Fmu::new(instance);
    let set = |fmu: &Fmu, correct: bool| match case {
        Bad::Real(name, bad, good) => fmu.set_real(&[(name, if correct { good } else { bad })]),
        Bad::Int(name, bad, good) => fmu.set_int(name, if correct { good } else { bad }),
    };
    let (name, shown) = match case {
        Bad::Real(name, bad, _) => (name, format!("{name} = {bad}")),
        Bad::Int(name, bad, _) => (name, format!("{name} = {bad}")),
    };
    assert_eq!(fmu.setup(0.0), OK);
    if set_in_initialization {
        assert_eq!(fmu.enter(), OK);
        assert_eq!(set(&fmu, false), OK, "accepted when set: checked at fmi2ExitInitializationMode");
    } else {
        assert_eq!(set(&fmu, false), OK, "accepted when set: checked at fmi2ExitInitializationMode");
        assert_eq!(fmu.enter(), OK);
    }
    assert_eq!(fmu.exit(), ERROR, "{instance}");
    fmu.logged(&["fmi2ExitInitializationMode", &format!("parameter {shown} is invalid")]);
    assert!(lines(instance).iter().any(|(_, m)| m.contains(name)));
    // Still in initialization mode: step refused as such, enter refused.
    assert_eq!(fmu.step(0.0, 0.01), ERROR);
    fmu.logged(&["fmi2DoStep is not allowed in initialization mode"]);
    assert_eq!(fmu.enter(), ERROR);
    fmu.logged(&["fmi2EnterInitializationMode is not allowed in initialization mode"]);
    // Outputs need the boom, which the bad value prevents.
    assert_eq!(fmu.get_real(&["tip.w"]).0, ERROR);
    fmu.logged(&["fmi2GetReal", &format!("parameter {shown} is invalid")]);
    // The master corrects the value and goes on.
    assert_eq!(set(&fmu, true), OK);
    assert_eq!(fmu.exit(), OK, "{:?}", lines(instance));
    assert_eq!(fmu.set_real(&[("F_z", 100.0)]), OK);
    assert_eq!(fmu.step(0.0, 0.01), OK);
    assert!(fmu.reals(&["tip.w"])[0] > 0.0);
}

#[test]
fn bad_parameters_are_refused_at_exit_initialization() {
    let cases = [
        ("E", Bad::Real("E", 0.0, 72e9)),
        ("E-neg", Bad::Real("E", -72e9, 70e9)),
        ("L", Bad::Real("L", -4.0, 4.0)),
        ("zeta", Bad::Real("zeta", 1.5, 0.02)),
        ("nModes0", Bad::Int("nModes", 0, 4)),
        ("nModes11", Bad::Int("nModes", 11, 10)),
        ("nModes-3", Bad::Int("nModes", -3, 1)),
        ("loadShape", Bad::Int("loadShape", 3, 2)),
        ("rotorN", Bad::Int("rotor.N", 0, 4)),
    ];
    for (i, (label, case)) in cases.into_iter().enumerate() {
        let in_init = i % 2 == 1;
        check_bad_parameter(case, &format!("bad-param-{label}-{in_init}"), in_init);
    }
}

#[test]
fn tunable_parameter_out_of_range_in_step_mode_rolls_back() {
    let fmu = Fmu::new("retune");
    assert_eq!(fmu.set_bool("rotor.enabled", true), OK);
    fmu.init();
    for k in 0..10 {
        assert_eq!(fmu.step(k as f64 * 0.01, 0.01), OK);
    }
    let before = fmu.state_bytes();
    assert_eq!(fmu.set_real(&[("F_z", 10.0), ("zeta", 1.5)]), ERROR);
    fmu.logged(&["fmi2SetReal", "parameter zeta = 1.5 is invalid"]);
    assert_eq!(fmu.state_bytes(), before, "the whole call was rolled back");
    assert_eq!(fmu.reals(&["zeta", "F_z"]), [0.0, 0.0]);
    assert_eq!(fmu.set_real(&[("zeta", 0.05), ("q_inf", 700.0)]), OK);
    assert_eq!(fmu.reals(&["zeta", "q_inf"]), [0.05, 700.0]);
    assert_eq!(fmu.step(0.1, 0.01), OK);
}

// ---------------------------------------------------------------- FMU state

/// An instance in step mode with the rotor load on, after a few steps.
fn busy(name: &str) -> Fmu {
    let fmu = Fmu::new(name);
    assert_eq!(fmu.set_bool("rotor.enabled", true), OK);
    assert_eq!(fmu.set_int("nModes", 6), OK);
    assert_eq!(fmu.set_real(&[("zeta", 0.01), ("q_z[5]", 40.0)]), OK);
    fmu.init();
    run(&fmu, 50, 1e-3, 0.0);
    fmu
}

#[test]
fn corrupted_serialized_states_are_refused() {
    let fmu = busy("corrupt-state");
    let good = fmu.state_bytes();
    let mut version = good.clone();
    version[8..12].copy_from_slice(&99u32.to_le_bytes());
    let mut model = good.clone();
    model[12] ^= 0x01;
    let mut flipped = good.clone();
    let last = flipped.len() - 9;
    flipped[last] ^= 0x40;
    let mut longer = good.clone();
    longer.push(0);
    let mut random = vec![0u8; good.len()];
    let mut x: u64 = 0x9e37_79b9_7f4a_7c15;
    for b in random.iter_mut() {
        x ^= x << 13;
        x ^= x >> 7;
        x ^= x << 17;
        *b = x as u8;
    }
    let cases: Vec<(&str, Vec<u8>, &str)> = vec![
        ("truncated", good[..good.len() - 1].to_vec(), "header says"),
        ("header only", good[..36].to_vec(), "header says"),
        ("short header", good[..20].to_vec(), "truncated"),
        ("one byte", vec![b'T'], "truncated"),
        ("all 0xff", vec![0xff; good.len()], "bad magic"),
        ("all zero", vec![0; good.len()], "bad magic"),
        ("random", random, "bad magic"),
        ("other version", version, "format version 99"),
        ("other model", model, "another model version"),
        ("flipped payload bit", flipped, "checksum"),
        ("trailing byte", longer, "header says"),
    ];
    // Into a NULL slot and into an existing state: both stay as they were.
    let existing = fmu.get_state();
    for (what, bytes, why) in &cases {
        let mut slot: fmi2FMUstate = null_mut();
        assert_eq!(fmu.deserialize(bytes.as_ptr(), bytes.len(), &mut slot), ERROR, "{what}");
        assert!(slot.is_null(), "{what}: no state allocated");
        fmu.logged(&["fmi2DeSerializeFMUstate", why]);
        let mut slot = existing;
        assert_eq!(fmu.deserialize(bytes.as_ptr(), bytes.len(), &mut slot), ERROR, "{what}");
        assert_eq!(slot, existing);
    }
    // Empty: size 0, with a NULL and a non-NULL pointer.
    let mut slot: fmi2FMUstate = null_mut();
    assert_eq!(fmu.deserialize(null(), 0, &mut slot), ERROR);
    assert!(slot.is_null());
    assert_eq!(fmu.deserialize(good.as_ptr(), 0, &mut slot), ERROR);
    fmu.logged(&["fmi2DeSerializeFMUstate", "truncated"]);
    // The existing state is untouched by all this.
    assert_eq!(fmu.serialize(existing), good);
    // A buffer one byte short is refused.
    let mut short = vec![0u8; good.len() - 1];
    assert_eq!(unsafe { fmi2SerializeFMUstate(fmu.c, existing, short.as_mut_ptr() as _, short.len()) }, ERROR);
    fmu.logged(&["fmi2SerializeFMUstate", "too small"]);
    assert!(short.iter().all(|b| *b == 0));
    fmu.free_state(existing);
    // And the instance itself was not touched either.
    assert_eq!(fmu.state_bytes(), good);
}

#[test]
fn fmu_state_round_trip_is_bit_identical() {
    let fmu = busy("state-round-trip");
    let state = fmu.get_state();
    let t = fmu.time();
    let first = run(&fmu, 300, 1e-3, 1.0);
    let after_first = fmu.state_bytes();
    assert_eq!(unsafe { fmi2SetFMUstate(fmu.c, state) }, OK);
    assert_eq!(fmu.time(), t);
    let second = run(&fmu, 300, 1e-3, 1.0);
    assert_same_trace(&second, &first, "replay from the restored state");
    assert_eq!(fmu.state_bytes(), after_first);
    // A state from step mode brings a terminated instance back to step mode.
    assert_eq!(fmu.terminate(), OK);
    assert_eq!(unsafe { fmi2SetFMUstate(fmu.c, state) }, OK);
    assert_same_trace(&run(&fmu, 300, 1e-3, 1.0), &first, "replay after terminate");
    // Updating a state in place (non-NULL slot) reuses it.
    let mut slot = state;
    assert_eq!(unsafe { fmi2GetFMUstate(fmu.c, &mut slot) }, OK);
    assert_eq!(slot, state);
    assert_eq!(fmu.serialize(state), fmu.state_bytes());
    fmu.free_state(state);
    // Freeing through a slot NULLs it: a second free is a no-op.
    let mut slot = fmu.get_state();
    assert_eq!(unsafe { fmi2FreeFMUstate(fmu.c, &mut slot) }, OK);
    assert!(slot.is_null());
    assert_eq!(unsafe { fmi2FreeFMUstate(fmu.c, &mut slot) }, OK);
}

#[test]
fn state_from_initialization_mode_restores_that_mode() {
    let fmu = Fmu::new("state-init-mode");
    assert_eq!(fmu.setup(3.0), OK);
    assert_eq!(fmu.enter(), OK);
    assert_eq!(fmu.set_int("nModes", 2), OK);
    let state = fmu.get_state();
    assert_eq!(fmu.exit(), OK);
    assert_eq!(fmu.step(3.0, 0.1), OK);
    assert_eq!(unsafe { fmi2SetFMUstate(fmu.c, state) }, OK);
    assert_eq!(fmu.step(3.1, 0.1), ERROR);
    fmu.logged(&["fmi2DoStep is not allowed in initialization mode"]);
    assert_eq!(fmu.set_int("nModes", 3), OK, "parameters are settable again");
    assert_eq!(fmu.exit(), OK);
    assert_eq!(fmu.time(), 3.0);
    assert_eq!(fmu.reals(&["q[3]", "q[4]"]), [0.0, 0.0]);
    fmu.free_state(state);
}

#[test]
fn serialize_deserialize_round_trip() {
    let fmu = busy("serialize-a");
    let state = fmu.get_state();
    let bytes = fmu.serialize(state);
    let expected = run(&fmu, 200, 1e-3, 2.0);

    // Into a fresh instance of the same model: it takes over the phase too.
    let other = Fmu::new("serialize-b");
    let mut copy: fmi2FMUstate = null_mut();
    assert_eq!(other.deserialize(bytes.as_ptr(), bytes.len(), &mut copy), OK);
    assert!(!copy.is_null());
    assert_eq!(other.serialize(copy), bytes, "serialize(deserialize(b)) == b");
    assert_eq!(unsafe { fmi2SetFMUstate(other.c, copy) }, OK);
    assert_same_trace(&run(&other, 200, 1e-3, 2.0), &expected, "run from the deserialized state");

    // Into an existing state, which is overwritten in place.
    let mut slot = copy;
    let later = other.state_bytes();
    assert_eq!(other.deserialize(later.as_ptr(), later.len(), &mut slot), OK);
    assert_eq!(slot, copy);
    assert_eq!(other.serialize(copy), later);
    other.free_state(copy);
    fmu.free_state(state);
}

#[test]
fn states_of_every_phase_serialize_and_restore() {
    let fmu = Fmu::new("phases-bytes");
    let instantiated = fmu.state_bytes();
    assert_eq!(fmu.enter(), OK);
    let init = fmu.state_bytes();
    assert_eq!(fmu.exit(), OK);
    assert_eq!(fmu.step(0.0, 0.5), OK);
    let stepping = fmu.state_bytes();
    assert_eq!(fmu.terminate(), OK);
    let terminated = fmu.state_bytes();
    for (bytes, phase_check) in
        [(&instantiated, "instantiated"), (&init, "initialization mode"), (&terminated, "terminated")]
    {
        let mut s: fmi2FMUstate = null_mut();
        assert_eq!(fmu.deserialize(bytes.as_ptr(), bytes.len(), &mut s), OK);
        assert_eq!(unsafe { fmi2SetFMUstate(fmu.c, s) }, OK);
        assert_eq!(fmu.state_bytes(), *bytes);
        assert_eq!(fmu.step(0.5, 0.5), ERROR);
        fmu.logged(&[&format!("fmi2DoStep is not allowed in {phase_check}")]);
        fmu.free_state(s);
    }
    let mut s: fmi2FMUstate = null_mut();
    assert_eq!(fmu.deserialize(stepping.as_ptr(), stepping.len(), &mut s), OK);
    assert_eq!(unsafe { fmi2SetFMUstate(fmu.c, s) }, OK);
    assert_eq!(fmu.step(0.5, 0.5), OK);
    fmu.free_state(s);
}

// --------------------------------------------------------------- instances

/// Distinct parameters: (nModes, E, zeta, loadShape, rotor on, start time).
type Setup = (i32, f64, f64, i32, bool, f64);

fn configured(name: &str, (modes, e, zeta, shape, rotor, start): Setup) -> Fmu {
    let fmu = Fmu::new(name);
    assert_eq!(fmu.set_int("nModes", modes), OK);
    assert_eq!(fmu.set_int("loadShape", shape), OK);
    assert_eq!(fmu.set_bool("rotor.enabled", rotor), OK);
    assert_eq!(fmu.set_real(&[("E", e), ("zeta", zeta)]), OK);
    assert_eq!(fmu.setup(start), OK);
    assert_eq!(fmu.enter(), OK);
    assert_eq!(fmu.exit(), OK);
    fmu
}

#[test]
fn interleaved_instances_stay_independent() {
    let a_setup: Setup = (4, 72e9, 0.0, 1, true, 0.0);
    let b_setup: Setup = (7, 60e9, 0.01, 2, false, 1.5);
    let (steps, h_a, h_b) = (400, 1e-3, 2.5e-3);
    let solo_a = run(&configured("solo-a", a_setup), steps, h_a, 0.0);
    let solo_b = run(&configured("solo-b", b_setup), steps, h_b, 3.0);
    assert_ne!(solo_a, solo_b);

    let a = configured("mixed-a", a_setup);
    let b = configured("mixed-b", b_setup);
    let (mut mixed_a, mut mixed_b) = (Vec::new(), Vec::new());
    for k in 0..steps {
        // One step of each, in alternating order, with a state save on B
        // and a logging switch on A in between: neither may leak.
        let (first, second) = if k % 2 == 0 { (&a, &b) } else { (&b, &a) };
        for fmu in [first, second] {
            let (trace, seed, h) =
                if std::ptr::eq(fmu, &a) { (&mut mixed_a, 0.0, h_a) } else { (&mut mixed_b, 3.0, h_b) };
            let t = fmu.time();
            assert_eq!(fmu.set_real(&[("F_z", 800.0 * (0.37 * trace.len() as f64 + seed).sin())]), OK);
            assert_eq!(fmu.step(t, h), OK);
            trace.push(fmu.reals(OUTPUTS).iter().map(|x| x.to_bits()).collect::<Vec<_>>());
        }
        if k % 50 == 0 {
            let s = b.get_state();
            b.free_state(s);
            assert_eq!(unsafe { fmi2SetDebugLogging(a.c, c_int::from(k % 100 == 0), 0, null()) }, OK);
        }
    }
    assert_same_trace(&mixed_a, &solo_a, "instance A interleaved");
    assert_same_trace(&mixed_b, &solo_b, "instance B interleaved");
    // A state of B restored into A makes A a copy of B.
    let s = b.get_state();
    assert_eq!(unsafe { fmi2SetFMUstate(a.c, s) }, OK);
    assert_eq!(a.state_bytes(), b.state_bytes());
    b.free_state(s);
}

#[test]
fn input_derivatives_survive_a_parameter_change_in_initialization() {
    // A rate set in initialization mode must ramp the first step whether or
    // not the boom is rebuilt (by a parameter change) before the exit.
    let reference = Fmu::new("rates-ref");
    assert_eq!(reference.enter(), OK);
    assert_eq!(reference.set_int("nModes", 3), OK);
    assert_eq!(unsafe { fmi2SetRealInputDerivatives(reference.c, &vr("F_z"), 1, &1, &2000.0) }, OK);
    assert_eq!(reference.exit(), OK);
    assert_eq!(reference.step(0.0, 0.05), OK);
    let expected = reference.reals(&["F_z", "tip.w", "root.M"]);
    assert_eq!(expected[0], 100.0, "F_z ramps to 2000 N/s * 0.05 s");

    let fmu = Fmu::new("rates-rebuilt");
    assert_eq!(fmu.enter(), OK);
    assert_eq!(fmu.reals(&["tip.w"]), [0.0]); // builds the boom
    assert_eq!(unsafe { fmi2SetRealInputDerivatives(fmu.c, &vr("F_z"), 1, &1, &2000.0) }, OK);
    assert_eq!(fmu.set_int("nModes", 3), OK); // the boom must be rebuilt
    assert_eq!(fmu.exit(), OK);
    assert_eq!(fmu.step(0.0, 0.05), OK);
    assert_eq!(fmu.reals(&["F_z", "tip.w", "root.M"]), expected);
}

#[test]
fn input_derivatives_before_setup_experiment_keep_the_start_time() {
    let fmu = Fmu::new("rates-then-setup");
    assert_eq!(unsafe { fmi2SetRealInputDerivatives(fmu.c, &vr("F_tip_z"), 1, &1, &10.0) }, OK);
    assert_eq!(fmu.setup(5.0), OK);
    assert_eq!(fmu.enter(), OK);
    assert_eq!(fmu.exit(), OK);
    assert_eq!(fmu.time(), 5.0);
    assert_eq!(fmu.step(5.0, 0.1), OK, "{:?}", lines(&fmu.name));
    assert_eq!(fmu.reals(&["F_tip_z"]), [1.0]);
}

#[test]
fn input_derivatives_with_bad_parameters_are_accepted_before_exit() {
    // The rates are inputs; a bad parameter is reported at the exit, not here.
    let fmu = Fmu::new("rates-bad-param");
    assert_eq!(fmu.set_int("nModes", 0), OK);
    assert_eq!(unsafe { fmi2SetRealInputDerivatives(fmu.c, &vr("F_z"), 1, &1, &1.0) }, OK, "{:?}", lines(&fmu.name));
    assert_eq!(fmu.enter(), OK);
    assert_eq!(fmu.exit(), ERROR);
    fmu.logged(&["fmi2ExitInitializationMode", "nModes = 0"]);
}

#[test]
fn directional_derivatives_are_checked() {
    let fmu = Fmu::new("derivatives");
    fmu.init();
    let (unknowns, knowns) = ([vr("root.M"), vr("tip.w")], [vr("F_tip_z")]);
    let mut out = [f64::NAN; 2];
    assert_eq!(
        unsafe {
            fmi2GetDirectionalDerivative(fmu.c, unknowns.as_ptr(), 2, knowns.as_ptr(), 1, &1.0, out.as_mut_ptr())
        },
        OK
    );
    assert_eq!(out[1], 0.0, "tip.w has no feedthrough");
    // The model is linear: the derivative is the change of a unit input.
    let before = fmu.reals(&["root.M", "tip.w"]);
    assert_eq!(fmu.set_real(&[("F_tip_z", 1.0)]), OK);
    let after = fmu.reals(&["root.M", "tip.w"]);
    assert_eq!(after[1], before[1]);
    assert!(
        (after[0] - before[0] - out[0]).abs() <= 1e-9 * out[0].abs().max(1e-12),
        "{out:?} vs {before:?} -> {after:?}"
    );
    assert_eq!(
        unsafe { fmi2GetDirectionalDerivative(fmu.c, &vr("E"), 1, knowns.as_ptr(), 1, &1.0, out.as_mut_ptr()) },
        ERROR
    );
    fmu.logged(&["fmi2GetDirectionalDerivative", "E is not an output"]);
    assert_eq!(
        unsafe { fmi2GetDirectionalDerivative(fmu.c, unknowns.as_ptr(), 1, &vr("tip.w"), 1, &1.0, out.as_mut_ptr()) },
        ERROR
    );
    fmu.logged(&["fmi2GetDirectionalDerivative", "tip.w is not an input"]);
    assert_eq!(
        unsafe { fmi2GetDirectionalDerivative(fmu.c, unknowns.as_ptr(), 1, &77_777, 1, &1.0, out.as_mut_ptr()) },
        ERROR
    );
    fmu.logged(&["fmi2GetDirectionalDerivative", "unknown value reference 77777"]);
}

#[test]
fn consistent_checksum_but_inconsistent_state_is_refused() {
    use tailboom::fmi::instance::Phase;
    use tailboom::fmi::model::TAIL_BOOM;
    use tailboom::fmi::snapshot::Snapshot;
    // A well-formed state whose content does not fit together: step mode
    // without a boom (as a buggy or hostile tool could write it).
    let fmu = Fmu::new("crafted-state");
    let bytes = fmu.state_bytes();
    let mut snap = Snapshot::from_bytes(&bytes, &TAIL_BOOM).expect("our own bytes parse");
    assert!(snap.boom.is_none());
    for phase in [Phase::StepComplete, Phase::Terminated] {
        snap.phase = phase;
        let crafted = snap.to_bytes(&TAIL_BOOM);
        let mut s: fmi2FMUstate = null_mut();
        let deserialized = fmu.deserialize(crafted.as_ptr(), crafted.len(), &mut s);
        let restored = if deserialized == OK { unsafe { fmi2SetFMUstate(fmu.c, s) } } else { deserialized };
        assert_eq!(restored, ERROR, "{phase:?} without a boom state must be refused");
        fmu.logged(&["FMUstate", "no boom state"]);
        if !s.is_null() {
            fmu.free_state(s);
        }
        // Refused: the instance is as it was, and usable.
        assert_eq!(fmu.state_bytes(), bytes);
    }
    fmu.init();
    assert_eq!(fmu.step(0.0, 0.01), OK);
}

#[test]
fn fmu_state_round_trip_after_ramped_inputs_is_bit_identical() {
    // Step sizes that are exact in binary (no rounding carried by the time
    // sum), with first-order-hold input ramps on every other step.
    let fmu = Fmu::new("state-ramps");
    assert_eq!(fmu.set_bool("rotor.enabled", true), OK);
    assert_eq!(fmu.set_int("nModes", 6), OK);
    assert_eq!(fmu.set_real(&[("zeta", 0.01), ("q_z[5]", 40.0)]), OK);
    fmu.init();
    let h = 1.0 / 1024.0;
    let mut slot: fmi2FMUstate = null_mut();
    let ramped = |fmu: &Fmu, n: usize, t0: f64| -> Vec<Vec<u64>> {
        (0..n)
            .map(|k| {
                if k % 2 == 0 {
                    let (vrs, orders, rates) = ([vr("F_z"), vr("q_z[7]"), vr("F_tip_z")], [1, 1, 1], [3e4, -1e3, 77.7]);
                    let status =
                        unsafe { fmi2SetRealInputDerivatives(fmu.c, vrs.as_ptr(), 3, orders.as_ptr(), rates.as_ptr()) };
                    assert_eq!(status, OK);
                }
                assert_eq!(fmu.step(t0 + k as f64 * h, h), OK, "{:?}", lines(&fmu.name));
                fmu.reals(OUTPUTS).iter().map(|x| x.to_bits()).collect()
            })
            .collect()
    };
    ramped(&fmu, 7, 0.0);
    let t1 = 7.0 * h;
    assert_eq!(unsafe { fmi2GetFMUstate(fmu.c, &mut slot) }, OK);
    let first = ramped(&fmu, 40, t1);
    assert_eq!(unsafe { fmi2SetFMUstate(fmu.c, slot) }, OK);
    let second = ramped(&fmu, 40, t1);
    assert_same_trace(&second, &first, "replay with ramps from the restored state");
    fmu.free_state(slot);
}

#[test]
fn extreme_finite_values_never_give_non_finite_outputs() {
    use tailboom::fmi::variables::{table, Kind, Role};
    let outputs: Vec<&str> = table()
        .iter()
        .filter(|v| matches!(v.role, Role::Output(_) | Role::Calculated(_)))
        .map(|v| v.name.as_str())
        .collect();
    let mut refused_at_exit = 0;
    let mut refused_reads = 0;
    let mut refused_steps = 0;
    for var in
        table().iter().filter(|v| v.kind == Kind::Real && matches!(v.role, Role::Parameter { .. } | Role::Input(_)))
    {
        for x in [1e308, -1e308, 1e-308, 5e-324, 1e200] {
            let name = format!("extreme-{}-{x:e}", var.name);
            let fmu = Fmu::new(&name);
            assert_eq!(fmu.set_real(&[(&var.name, x)]), OK, "{name}: finite values are accepted when set");
            assert_eq!(fmu.enter(), OK);
            match fmu.exit() {
                OK => {}
                status => {
                    assert_eq!(status, ERROR, "{name}");
                    fmu.logged(&["fmi2ExitInitializationMode"]);
                    refused_at_exit += 1;
                    continue;
                }
            }
            // An input whose modal weight exceeds 1 (root.alpha: L ∫x̄φ) can
            // overflow the step itself: that is refused, as an overflow.
            let mut overflowed = false;
            for k in 0..3 {
                match fmu.step(fmu.time(), [1e-3, 0.5, 1e3][k]) {
                    OK => {}
                    status => {
                        assert_eq!(status, ERROR, "{name}");
                        fmu.logged(&["fmi2DoStep", "overflowed"]);
                        overflowed = true;
                        break;
                    }
                }
            }
            if overflowed {
                refused_steps += 1;
                continue;
            }
            for out in &outputs {
                match fmu.get_real(&[out]) {
                    (OK, v) => assert!(v[0].is_finite(), "{name}: {out} = {} returned with fmi2OK", v[0]),
                    (status, _) => {
                        assert_eq!(status, ERROR, "{name}: {out}");
                        fmu.logged(&["fmi2GetReal", &format!("{out} = ")]);
                        refused_reads += 1;
                    }
                }
            }
            // Whatever it holds, the instance's own state deserializes.
            let bytes = fmu.state_bytes();
            let mut s: fmi2FMUstate = null_mut();
            assert_eq!(fmu.deserialize(bytes.as_ptr(), bytes.len(), &mut s), OK, "{name}: {:?}", lines(&name));
            fmu.free_state(s);
        }
    }
    assert!(refused_at_exit > 0 && refused_reads > 0, "{refused_at_exit} {refused_reads} {refused_steps}");
    // The specific message for a parameter that overflows the beam data.
    let fmu = Fmu::new("extreme-L");
    assert_eq!(fmu.set_real(&[("L", 1e308)]), OK);
    assert_eq!(fmu.enter(), OK);
    assert_eq!(fmu.exit(), ERROR);
    fmu.logged(&["fmi2ExitInitializationMode", "the parameters give t0 = inf"]);
}

#[test]
fn a_step_that_overflows_is_an_error_and_a_state_restores() {
    let fmu = Fmu::new("overflow-step");
    assert_eq!(fmu.set_bool("rotor.enabled", true), OK);
    assert_eq!(fmu.set_real(&[("q_inf", 1e308)]), OK);
    fmu.init();
    let good = fmu.get_state();
    let mut refused = false;
    let mut t = 0.0;
    for h in [1e-3, 0.5, 1e3] {
        match fmu.step(t, h) {
            OK => t += h,
            status => {
                assert_eq!(status, ERROR);
                fmu.logged(&["fmi2DoStep", "overflowed"]);
                refused = true;
                break;
            }
        }
    }
    assert!(refused, "the rotor load of q_inf = 1e308 Pa overflows the modal state");
    // FMI: after fmi2Error, restore a state taken before (or reset).
    assert_eq!(unsafe { fmi2SetFMUstate(fmu.c, good) }, OK);
    assert_eq!(fmu.set_real(&[("q_inf", 653.7)]), OK, "q_inf is tunable");
    assert_eq!(fmu.step(0.0, 1e-3), OK);
    assert!(fmu.reals(OUTPUTS).iter().all(|x| x.is_finite()));
    fmu.free_state(good);
}
