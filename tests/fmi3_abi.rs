//! The FMI 3.0 front end in process, checked against the FMI 2.0 one.
//!
//! * A differential fuzzer drives an fmi2 and an fmi3 instance with the same
//!   seeded random call sequences (parameters, inputs and whole arrays of
//!   every kind with NaN and ±Inf among them, the state machine's moves,
//!   steps good and bad, FMU states, directional and output derivatives):
//!   every status, every value read and every serialized state must be the
//!   same. tests/fuzz_calls.rs checks the FMI 2.0 front end against a model
//!   of the documented state machine; this carries that over to FMI 3.0.
//! * Probes of what only FMI 3.0 has: array value references, instantiation
//!   arguments, the types, clocks and modes TailBoom lacks, NULL output
//!   arguments, adjoint derivatives against finite differences, and an
//!   instance of one version handed to the other's functions.
//!
//! `TAILBOOM_FUZZ3_CASES` sets the number of sequences (default 400).

use fmi::fmi2::CallbackFunctions;
use proptest::prelude::*;
use proptest::test_runner::{Config, RngAlgorithm, TestCaseError, TestRng, TestRunner};
use std::cell::RefCell;
use std::ffi::{c_char, c_void, CStr, CString};
use std::ptr::{null, null_mut};
use std::sync::atomic::{AtomicUsize, Ordering};
use tailboom::fmi::abi::fmi3::*;
use tailboom::fmi::abi::{self as fmi2, fmi2CallbackFunctions, fmi2Component, fmi2FMUstate};
use tailboom::fmi::model::{ROTOR_LOAD, TAIL_BOOM};

const OK: i32 = 0;
const ERROR: i32 = 3;

// ---------------------------------------------------------------- logging

thread_local! {
    /// What the FMI 3.0 instances of this thread logged: (status, message).
    static LOG: RefCell<Vec<(i32, String)>> = const { RefCell::new(Vec::new()) };
}

unsafe extern "C" fn logger(_env: *mut c_void, status: i32, _category: *const c_char, message: *const c_char) {
    // SAFETY: the FMU passes a NUL-terminated message.
    let message = unsafe { CStr::from_ptr(message) }.to_string_lossy().into_owned();
    LOG.with(|log| log.borrow_mut().push((status, message)));
}

fn take_log() -> Vec<(i32, String)> {
    LOG.with(|log| std::mem::take(&mut *log.borrow_mut()))
}

/// Asserts the last line logged is an error containing every needle.
fn logged_error(needles: &[&str]) {
    let log = take_log();
    let (status, line) = log.last().cloned().unwrap_or_default();
    assert_eq!(status, ERROR, "expected an error line with {needles:?}, log: {log:?}");
    for needle in needles {
        assert!(line.contains(needle), "{line:?} lacks {needle:?}");
    }
}

// ---------------------------------------------------------------- instances

fn callbacks2() -> *const fmi2CallbackFunctions {
    let cb: &'static CallbackFunctions = Box::leak(Box::new(CallbackFunctions::default()));
    cb as *const CallbackFunctions as *const fmi2CallbackFunctions
}

fn new2(exchange: bool) -> fmi2Component {
    let (name, guid) = (CString::new("fmi2").unwrap(), CString::new(TAIL_BOOM.guid()).unwrap());
    let kind = if exchange { 0 } else { 1 };
    let c = unsafe { fmi2::fmi2Instantiate(name.as_ptr(), kind, guid.as_ptr(), null(), callbacks2(), 0, 0) };
    assert!(!c.is_null());
    c
}

fn cs3(token: &str) -> fmi3Instance {
    let (name, token) = (CString::new("fmi3").unwrap(), CString::new(token).unwrap());
    let (n, t) = (name.as_ptr(), token.as_ptr());
    unsafe { fmi3InstantiateCoSimulation(n, t, null(), 0, 1, 0, 0, null(), 0, null_mut(), Some(logger), null()) }
}

fn me3() -> fmi3Instance {
    let (name, token) = (CString::new("fmi3").unwrap(), CString::new(TAIL_BOOM.token()).unwrap());
    unsafe { fmi3InstantiateModelExchange(name.as_ptr(), token.as_ptr(), null(), 0, 1, null_mut(), Some(logger)) }
}

/// An FMI 3.0 variable by name: (value reference, elements).
fn var(name: &str) -> (u32, usize) {
    let v = TAIL_BOOM.arrays().variables.iter().find(|v| v.name == name).unwrap_or_else(|| panic!("{name}"));
    (v.vr, v.len as usize)
}

/// The FMI 2.0 rows of FMI 3.0 variables.
fn rows(vrs: &[u32]) -> Vec<u32> {
    let arrays = TAIL_BOOM.arrays();
    vrs.iter().flat_map(|vr| *vr..*vr + arrays.len(*vr).expect("a variable")).collect()
}

fn get3(c: fmi3Instance, names: &[&str]) -> Vec<f64> {
    let vrs: Vec<u32> = names.iter().map(|n| var(n).0).collect();
    let mut out = vec![0.0; rows(&vrs).len()];
    assert_eq!(unsafe { fmi3GetFloat64(c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr(), out.len()) }, OK);
    out
}

fn set3(c: fmi3Instance, name: &str, values: &[f64]) -> i32 {
    let vr = var(name).0;
    unsafe { fmi3SetFloat64(c, &vr, 1, values.as_ptr(), values.len()) }
}

fn start3(c: fmi3Instance) {
    unsafe {
        assert_eq!(fmi3EnterInitializationMode(c, 0, 0.0, 0.0, 0, 0.0), OK);
        assert_eq!(fmi3ExitInitializationMode(c), OK);
    }
}

fn step3(c: fmi3Instance, t: f64, h: f64) -> i32 {
    let (mut event, mut stop, mut early, mut last) = (1u8, 1u8, 1u8, 0.0);
    unsafe { fmi3DoStep(c, t, h, 1, &mut event, &mut stop, &mut early, &mut last) }
}

fn state_bytes3(c: fmi3Instance) -> Vec<u8> {
    let mut s: fmi3FMUState = null_mut();
    let mut size = 0;
    unsafe {
        assert_eq!(fmi3GetFMUState(c, &mut s), OK);
        assert_eq!(fmi3SerializedFMUStateSize(c, s, &mut size), OK);
        let mut bytes = vec![0u8; size];
        assert_eq!(fmi3SerializeFMUState(c, s, bytes.as_mut_ptr(), size), OK);
        assert_eq!(fmi3FreeFMUState(c, &mut s), OK);
        bytes
    }
}

fn state_bytes2(c: fmi2Component) -> Vec<u8> {
    let mut s: fmi2FMUstate = null_mut();
    let mut size = 0;
    unsafe {
        assert_eq!(fmi2::fmi2GetFMUstate(c, &mut s), OK);
        assert_eq!(fmi2::fmi2SerializedFMUstateSize(c, s, &mut size), OK);
        let mut bytes = vec![0u8; size];
        assert_eq!(fmi2::fmi2SerializeFMUstate(c, s, bytes.as_mut_ptr() as *mut c_char, size), OK);
        assert_eq!(fmi2::fmi2FreeFMUstate(c, &mut s), OK);
        bytes
    }
}

// ---------------------------------------------------------------- the differential fuzzer

const REAL_PARAMETERS: &[&str] = &["E", "L", "zeta", "rotor.f", "root.compliance", "mass[1].m"];
const INPUTS: &[&str] = &["F_z", "F_tip_z", "root.a_z", "T_tip"];
const ARRAY_INPUTS: &[&str] = &["q_z", "q_y", "t_x"];
const INTEGERS: &[&str] = &["nModes", "loadShape", "nModesTorsion"];
const READS: &[&str] = &[
    "tip.w",
    "tip.w_dot",
    "root.M",
    "root.strain",
    "q",
    "w",
    "v",
    "f",
    "f_tor",
    "EI",
    "time",
    "F_z",
    "q_z",
    "E",
    "gauge[2].strain_max",
];
const REALS: &[f64] = &[0.0, 1.0, 0.02, 4.0, 1000.0, -2500.0, 72e9, -1.0, 9.0, f64::NAN, f64::INFINITY];
const INTS: &[i32] = &[1, 2, 4, 10, 11, 0, -3];

#[derive(Clone, Debug)]
enum Op {
    EnterInit(f64),
    ExitInit,
    Step(f64, f64),
    Terminate,
    Reset,
    SetParameter(usize, f64),
    SetInput(usize, f64),
    SetArray(usize, f64, Option<usize>),
    SetInteger(usize, i32),
    SetRotor(bool),
    Get(Vec<usize>),
    /// Restore a state taken now after `n` more steps.
    StateRoundTrip(u8),
    Directional,
    OutputDerivatives(i32),
}

fn op() -> impl Strategy<Value = Op> {
    let real = prop::sample::select(REALS);
    prop_oneof![
        1 => prop::sample::select(&[0.0, 1.5, f64::NAN][..]).prop_map(Op::EnterInit),
        1 => Just(Op::ExitInit),
        6 => prop::sample::select(&[4.6e-4, 1e-3, 0.01][..]).prop_map(|h| Op::Step(0.0, h)),
        1 => (prop::sample::select(&[0.0, 1e-3, -1.0][..]), prop::sample::select(&[0.0, -1e-3, f64::NAN, 1e-3][..]))
            .prop_map(|(off, h)| Op::Step(off, h)),
        1 => Just(Op::Terminate),
        1 => Just(Op::Reset),
        1 => (0..REAL_PARAMETERS.len(), real.clone()).prop_map(|(i, x)| Op::SetParameter(i, x)),
        1 => (0..INPUTS.len(), real.clone()).prop_map(|(i, x)| Op::SetInput(i, x)),
        1 => (0..ARRAY_INPUTS.len(), real, prop::option::of(0..20usize)).prop_map(|(i, x, nan)| Op::SetArray(i, x, nan)),
        1 => (0..INTEGERS.len(), prop::sample::select(INTS)).prop_map(|(i, n)| Op::SetInteger(i, n)),
        1 => any::<bool>().prop_map(Op::SetRotor),
        1 => prop::collection::vec(0..READS.len(), 1..4).prop_map(Op::Get),
        1 => (0u8..3).prop_map(Op::StateRoundTrip),
        1 => Just(Op::Directional),
        1 => (0..4i32).prop_map(Op::OutputDerivatives),
    ]
}

/// An fmi2 and an fmi3 instance that must not be told apart.
struct Pair {
    c2: fmi2Component,
    c3: fmi3Instance,
}

impl Drop for Pair {
    fn drop(&mut self) {
        unsafe {
            fmi2::fmi2FreeInstance(self.c2);
            fmi3FreeInstance(self.c3);
        }
    }
}

fn same(what: &str, s2: i32, s3: i32) -> Result<(), TestCaseError> {
    prop_assert_eq!(s2, s3, "{}: fmi2 and fmi3 statuses differ", what);
    Ok(())
}

fn same_values(what: &str, a: &[f64], b: &[f64]) -> Result<(), TestCaseError> {
    let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
    prop_assert_eq!(bits(a), bits(b), "{}: values differ", what);
    Ok(())
}

impl Pair {
    fn time(&self) -> f64 {
        let vr = var("time").0;
        let mut t = 0.0;
        unsafe { fmi3GetFloat64(self.c3, &vr, 1, &mut t, 1) };
        t
    }

    /// Sets FMI 3.0 variable `name` to `values` in both, the fmi2 one row by row.
    fn set_reals(&self, name: &str, values: &[f64]) -> Result<(), TestCaseError> {
        let vr = var(name).0;
        let rows = rows(&[vr]);
        let s2 = unsafe { fmi2::fmi2SetReal(self.c2, rows.as_ptr(), rows.len(), values.as_ptr()) };
        same(name, s2, set3(self.c3, name, values))
    }

    fn get(&self, names: &[&str]) -> Result<(), TestCaseError> {
        let vrs: Vec<u32> = names.iter().map(|n| var(n).0).collect();
        let rows = rows(&vrs);
        let (mut a, mut b) = (vec![0.0; rows.len()], vec![0.0; rows.len()]);
        let s2 = unsafe { fmi2::fmi2GetReal(self.c2, rows.as_ptr(), rows.len(), a.as_mut_ptr()) };
        let s3 = unsafe { fmi3GetFloat64(self.c3, vrs.as_ptr(), vrs.len(), b.as_mut_ptr(), b.len()) };
        same(&format!("get {names:?}"), s2, s3)?;
        if s2 == OK {
            same_values(&format!("get {names:?}"), &a, &b)?;
        }
        Ok(())
    }

    fn apply(&self, op: &Op) -> Result<(), TestCaseError> {
        let (c2, c3) = (self.c2, self.c3);
        unsafe {
            match op {
                Op::EnterInit(start) => {
                    let mut s2 = fmi2::fmi2SetupExperiment(c2, 0, 0.0, *start, 0, 0.0);
                    if s2 == OK {
                        s2 = fmi2::fmi2EnterInitializationMode(c2);
                    }
                    same("enter initialization", s2, fmi3EnterInitializationMode(c3, 0, 0.0, *start, 0, 0.0))
                }
                Op::ExitInit => same("exit", fmi2::fmi2ExitInitializationMode(c2), fmi3ExitInitializationMode(c3)),
                Op::Step(offset, h) => {
                    let t = self.time() + offset;
                    let status = fmi2::fmi2DoStep(c2, t, *h, 1);
                    STEPPED.fetch_add(usize::from(status == OK), Ordering::Relaxed);
                    same("step", status, step3(c3, t, *h))
                }
                Op::Terminate => same("terminate", fmi2::fmi2Terminate(c2), fmi3Terminate(c3)),
                Op::Reset => same("reset", fmi2::fmi2Reset(c2), fmi3Reset(c3)),
                Op::SetParameter(i, x) => self.set_reals(REAL_PARAMETERS[*i], &[*x]),
                Op::SetInput(i, x) => self.set_reals(INPUTS[*i], &[*x]),
                Op::SetArray(i, x, nan) => {
                    let mut values: Vec<f64> = (0..20).map(|k| x * (k as f64 + 1.0) / 20.0).collect();
                    if let Some(k) = nan {
                        values[*k] = f64::NAN;
                    }
                    self.set_reals(ARRAY_INPUTS[*i], &values)
                }
                Op::SetInteger(i, n) => {
                    let vr = var(INTEGERS[*i]).0;
                    same(INTEGERS[*i], fmi2::fmi2SetInteger(c2, &vr, 1, n), fmi3SetInt32(c3, &vr, 1, n, 1))
                }
                Op::SetRotor(on) => {
                    let vr = var("rotor.enabled").0;
                    let (b2, b3) = (i32::from(*on), u8::from(*on));
                    same("rotor.enabled", fmi2::fmi2SetBoolean(c2, &vr, 1, &b2), fmi3SetBoolean(c3, &vr, 1, &b3, 1))
                }
                Op::Get(which) => self.get(&which.iter().map(|i| READS[*i]).collect::<Vec<_>>()),
                Op::StateRoundTrip(steps) => self.state_round_trip(*steps),
                Op::Directional => self.directional(),
                Op::OutputDerivatives(order) => self.output_derivatives(*order),
            }
        }
    }

    /// Takes a state, steps on, restores it; both must end where they began.
    fn state_round_trip(&self, steps: u8) -> Result<(), TestCaseError> {
        let (mut s2, mut s3): (fmi2FMUstate, fmi3FMUState) = (null_mut(), null_mut());
        unsafe {
            same("get state", fmi2::fmi2GetFMUstate(self.c2, &mut s2), fmi3GetFMUState(self.c3, &mut s3))?;
            for _ in 0..steps {
                let t = self.time();
                same("step", fmi2::fmi2DoStep(self.c2, t, 1e-3, 0), step3(self.c3, t, 1e-3))?;
            }
            same("set state", fmi2::fmi2SetFMUstate(self.c2, s2), fmi3SetFMUState(self.c3, s3))?;
            same("free state", fmi2::fmi2FreeFMUstate(self.c2, &mut s2), fmi3FreeFMUState(self.c3, &mut s3))
        }
    }

    fn directional(&self) -> Result<(), TestCaseError> {
        let unknowns: Vec<u32> = ["tip.w", "root.M", "w"].iter().map(|n| var(n).0).collect();
        let knowns: Vec<u32> = ["F_z", "q_z", "F_tip_z"].iter().map(|n| var(n).0).collect();
        let (u2, k2) = (rows(&unknowns), rows(&knowns));
        let seed: Vec<f64> = (0..k2.len()).map(|k| 1.0 + k as f64).collect();
        let (mut a, mut b) = (vec![0.0; u2.len()], vec![0.0; u2.len()]);
        let s2 = unsafe {
            fmi2::fmi2GetDirectionalDerivative(
                self.c2,
                u2.as_ptr(),
                u2.len(),
                k2.as_ptr(),
                k2.len(),
                seed.as_ptr(),
                a.as_mut_ptr(),
            )
        };
        let s3 = unsafe {
            let (u, k) = (unknowns.as_ptr(), knowns.as_ptr());
            fmi3GetDirectionalDerivative(self.c3, u, 3, k, 3, seed.as_ptr(), seed.len(), b.as_mut_ptr(), b.len())
        };
        same("directional derivative", s2, s3)?;
        if s2 == OK {
            same_values("directional derivative", &a, &b)?;
        }
        Ok(())
    }

    fn output_derivatives(&self, order: i32) -> Result<(), TestCaseError> {
        let vrs: Vec<u32> = ["root.M", "w"].iter().map(|n| var(n).0).collect();
        let rows = rows(&vrs);
        let orders2 = vec![order; rows.len()];
        let (mut a, mut b) = (vec![0.0; rows.len()], vec![0.0; rows.len()]);
        let s2 = unsafe {
            fmi2::fmi2GetRealOutputDerivatives(self.c2, rows.as_ptr(), rows.len(), orders2.as_ptr(), a.as_mut_ptr())
        };
        let s3 =
            unsafe { fmi3GetOutputDerivatives(self.c3, vrs.as_ptr(), 2, [order; 2].as_ptr(), b.as_mut_ptr(), b.len()) };
        same("output derivatives", s2, s3)?;
        if s2 == OK {
            same_values("output derivatives", &a, &b)?;
        }
        Ok(())
    }
}

/// Steps taken, to show the sequences reach step mode.
static STEPPED: AtomicUsize = AtomicUsize::new(0);

#[test]
fn fmi3_and_fmi2_cannot_be_told_apart() {
    let cases = std::env::var("TAILBOOM_FUZZ3_CASES").ok().and_then(|n| n.parse().ok()).unwrap_or(400);
    let config = Config { cases, failure_persistence: None, ..Config::default() };
    let rng = TestRng::from_seed(RngAlgorithm::ChaCha, &[3; 32]);
    let mut runner = TestRunner::new_with_rng(config, rng);
    // Most sequences set some values up, initialize, then go on at random.
    let sequence = (prop::collection::vec(op(), 0..6), prop::bool::weighted(0.8), prop::collection::vec(op(), 1..30));
    let result = runner.run(&sequence, |(before, start, after)| {
        let start = if start { vec![Op::EnterInit(0.0), Op::ExitInit] } else { vec![] };
        let ops = [before, start, after].concat();
        let pair = Pair { c2: new2(false), c3: cs3(TAIL_BOOM.token()) };
        for op in &ops {
            pair.apply(op)?;
            prop_assert_eq!(state_bytes2(pair.c2), state_bytes3(pair.c3), "serialized states differ after {:?}", op);
        }
        take_log();
        Ok(())
    });
    if let Err(e) = result {
        panic!("{e}");
    }
    let stepped = STEPPED.load(Ordering::Relaxed);
    eprintln!("{cases} sequences, {stepped} steps taken, fmi2 and fmi3 alike");
    assert!(
        stepped >= cases as usize / 2,
        "only {stepped} steps in {cases} sequences: the fuzzer rarely reaches step mode"
    );
}

// ---------------------------------------------------------------- probes

#[test]
fn array_value_references_read_and_write_whole_arrays() {
    let c = cs3(TAIL_BOOM.token());
    let (q_z, n) = var("q_z");
    assert_eq!(n, 20);
    start3(c);
    let load: Vec<f64> = (0..20).map(|k| 100.0 * k as f64).collect();
    assert_eq!(set3(c, "q_z", &load), OK);
    assert_eq!(get3(c, &["q_z"]), load);
    assert_eq!(step3(c, 0.0, 1e-3), OK);
    let (w, tip) = (get3(c, &["w"]), get3(c, &["tip.w"])[0]);
    assert_eq!(w.len(), 20);
    assert!(w.iter().all(|x| x.is_finite()) && w[19].abs() > 0.0 && tip != 0.0);
    // An element inside an array is not a variable of its own.
    let mut x = 0.0;
    assert_eq!(unsafe { fmi3GetFloat64(c, &(q_z + 1), 1, &mut x, 1) }, ERROR);
    logged_error(&["fmi3GetFloat64", "element 2 of the array q_z"]);
    // nValues must count every element.
    let mut short = [0.0; 19];
    assert_eq!(unsafe { fmi3GetFloat64(c, &q_z, 1, short.as_mut_ptr(), 19) }, ERROR);
    logged_error(&["nValues = 19", "20 elements"]);
    assert_eq!(unsafe { fmi3SetFloat64(c, &q_z, 1, load.as_ptr(), 1) }, ERROR);
    logged_error(&["fmi3SetFloat64", "nValues = 1"]);
    assert_eq!(get3(c, &["q_z"]), load, "a refused set changes nothing");
    unsafe { fmi3FreeInstance(c) };
}

#[test]
fn instantiation_arguments_are_checked() {
    let (name, token) = (CString::new("x").unwrap(), CString::new(TAIL_BOOM.token()).unwrap());
    let guid = CString::new(TAIL_BOOM.guid()).unwrap();
    let cs = |name: *const c_char, token: *const c_char, event_mode: u8, required: usize| unsafe {
        let vr = 0u32;
        fmi3InstantiateCoSimulation(
            name,
            token,
            null(),
            0,
            0,
            event_mode,
            0,
            &vr,
            required,
            null_mut(),
            Some(logger),
            null(),
        )
    };
    assert!(cs(null(), token.as_ptr(), 0, 0).is_null());
    logged_error(&["fmi3InstantiateCoSimulation", "instanceName is NULL"]);
    assert!(cs(name.as_ptr(), null(), 0, 0).is_null());
    logged_error(&["instantiationToken is NULL"]);
    assert!(cs(name.as_ptr(), guid.as_ptr(), 0, 0).is_null(), "the FMI 2.0 GUID is not the FMI 3.0 token");
    logged_error(&["does not match this FMU", TAIL_BOOM.token()]);
    assert!(cs(name.as_ptr(), token.as_ptr(), 1, 0).is_null());
    logged_error(&["eventModeUsed", "hasEventMode = false"]);
    assert!(cs(name.as_ptr(), token.as_ptr(), 0, 1).is_null());
    logged_error(&["intermediate"]);
    let rotor = CString::new(ROTOR_LOAD.token()).unwrap();
    let me =
        unsafe { fmi3InstantiateModelExchange(name.as_ptr(), rotor.as_ptr(), null(), 0, 0, null_mut(), Some(logger)) };
    assert!(me.is_null());
    logged_error(&["fmi3InstantiateModelExchange", "RotorLoad is a Co-Simulation FMU only"]);
    let se = unsafe {
        fmi3InstantiateScheduledExecution(
            name.as_ptr(),
            token.as_ptr(),
            null(),
            0,
            0,
            null_mut(),
            Some(logger),
            null(),
            null(),
            null(),
        )
    };
    assert!(se.is_null());
    logged_error(&["not a Scheduled Execution FMU"]);
    // Without a logger an instance still works, and refusals still refuse.
    let quiet = unsafe {
        fmi3InstantiateCoSimulation(
            name.as_ptr(),
            token.as_ptr(),
            null(),
            0,
            0,
            0,
            0,
            null(),
            0,
            null_mut(),
            None,
            null(),
        )
    };
    assert!(!quiet.is_null());
    assert_eq!(step3(quiet, 0.0, 1e-3), ERROR);
    start3(quiet);
    assert_eq!(step3(quiet, 0.0, 1e-3), OK);
    unsafe { fmi3FreeInstance(quiet) };
}

#[test]
fn what_tailboom_lacks_is_refused_by_name() {
    let c = cs3(TAIL_BOOM.token());
    let n_modes = var("nModes").0;
    let mut bytes = [0i8; 1];
    unsafe {
        assert_eq!(fmi3SetInt8(c, null(), 0, null(), 0), OK, "no variables, nothing to refuse");
        assert_eq!(fmi3GetInt8(c, &n_modes, 1, bytes.as_mut_ptr(), 1), ERROR);
        logged_error(&["fmi3GetInt8 is not allowed in instantiated"]);
        assert_eq!(fmi3EnterInitializationMode(c, 0, 0.0, 0.0, 0, 0.0), OK);
        assert_eq!(fmi3GetInt8(c, &n_modes, 1, bytes.as_mut_ptr(), 1), ERROR);
        logged_error(&["fmi3GetInt8", "nModes, of type Int32", "no Int8 variables"]);
        assert_eq!(fmi3SetFloat32(c, &999_999, 1, &1.0, 1), ERROR);
        logged_error(&["fmi3SetFloat32", "unknown value reference 999999"]);
        let mut s: *const c_char = null();
        assert_eq!(fmi3GetString(c, &n_modes, 1, &mut s, 1), ERROR);
        logged_error(&["fmi3GetString", "is nModes, of type Int32, not String"]);
        let mut clock = 0u8;
        assert_eq!(fmi3GetClock(c, &n_modes, 1, &mut clock), ERROR);
        logged_error(&["fmi3GetClock", "no clocks"]);
        assert_eq!(fmi3ActivateModelPartition(c, 0, 0.0), ERROR);
        logged_error(&["fmi3ActivateModelPartition", "no clocks"]);
        assert_eq!(fmi3EnterConfigurationMode(c), ERROR);
        logged_error(&["fmi3EnterConfigurationMode", "no structural parameters"]);
        assert_eq!(fmi3EvaluateDiscreteStates(c), ERROR);
        logged_error(&["fmi3EvaluateDiscreteStates", "no discrete states"]);
        let mut n = 0;
        assert_eq!(fmi3GetNumberOfVariableDependencies(c, 0, &mut n), ERROR);
        logged_error(&["providesPerElementDependencies = false"]);
        assert_eq!(fmi3GetNumberOfContinuousStates(c, &mut n), ERROR);
        logged_error(&["fmi3GetNumberOfContinuousStates", "Model Exchange"]);
        assert_eq!(fmi3ExitInitializationMode(c), OK);
        assert_eq!(fmi3EnterStepMode(c), ERROR);
        logged_error(&["fmi3EnterStepMode is not allowed in step mode"]);
        assert_eq!(fmi3EnterEventMode(c), ERROR);
        logged_error(&["fmi3EnterEventMode is not allowed in step mode"]);
        fmi3FreeInstance(c);
    }
}

#[test]
fn null_output_arguments_are_refused_and_change_nothing() {
    let c = cs3(TAIL_BOOM.token());
    start3(c);
    let (mut flag, mut last) = (0u8, 0.0);
    unsafe {
        assert_eq!(fmi3DoStep(c, 0.0, 1e-3, 0, null_mut(), &mut flag, &mut flag, &mut last), ERROR);
        logged_error(&["fmi3DoStep", "is NULL"]);
        assert_eq!(fmi3DoStep(c, 0.0, 1e-3, 0, &mut flag, &mut flag, &mut flag, null_mut()), ERROR);
        logged_error(&["lastSuccessfulTime is NULL"]);
        assert_eq!(get3(c, &["time"]), [0.0], "a refused step does not step");
        assert_eq!(fmi3DoStep(c, 0.0, 1e-3, 0, &mut flag, &mut flag, &mut flag, &mut last), OK);
        assert_eq!((flag, last), (0, 1e-3));
        let vr = var("tip.w").0;
        assert_eq!(fmi3GetFloat64(c, &vr, 1, null_mut(), 1), ERROR);
        logged_error(&["values is NULL with 1 elements"]);
        let mut size = 0;
        assert_eq!(fmi3SerializedFMUStateSize(c, 0x1234 as fmi3FMUState, &mut size), ERROR);
        logged_error(&["fmi3SerializedFMUStateSize", "is not a live FMU state"]);
        fmi3FreeInstance(c);
    }
}

#[test]
fn an_instance_of_one_version_is_refused_by_the_other() {
    let (c2, c3) = (new2(false), cs3(TAIL_BOOM.token()));
    let vr = var("tip.w").0;
    let mut x = 0.0;
    unsafe {
        assert_eq!(fmi3GetFloat64(c2, &vr, 1, &mut x, 1), ERROR);
        assert_eq!(fmi2::fmi2GetReal(c3, &vr, 1, &mut x), ERROR);
        logged_error(&["fmi2GetReal", "other FMI version"]);
        fmi2::fmi2FreeInstance(c2);
        fmi3FreeInstance(c3);
    }
}

/// Jᵀ·seed against finite differences of the outputs: the model is linear
/// in its loads, so a difference quotient of a load is the exact column.
#[test]
fn adjoint_derivatives_are_the_transposed_jacobian() {
    let c = cs3(TAIL_BOOM.token());
    let rotor = var("rotor.enabled").0;
    unsafe { assert_eq!(fmi3SetBoolean(c, &rotor, 1, &1, 1), OK) };
    start3(c);
    for _ in 0..40 {
        let t = get3(c, &["time"])[0];
        assert_eq!(step3(c, t, 4.6e-4), OK);
    }
    let outputs = ["root.M", "root.strain", "tip.w_ddot", "gauge[1].M"];
    let inputs = ["F_z", "q_z", "F_tip_z", "root.a_z"];
    let (unknowns, knowns): (Vec<u32>, Vec<u32>) = (outputs.map(|n| var(n).0).into(), inputs.map(|n| var(n).0).into());
    let seed = [1.0, -2e4, 3e-2, 0.5];
    let n_known = rows(&knowns).len();
    let mut adjoint = vec![0.0; n_known];
    let status = unsafe {
        fmi3GetAdjointDerivative(
            c,
            unknowns.as_ptr(),
            4,
            knowns.as_ptr(),
            4,
            seed.as_ptr(),
            4,
            adjoint.as_mut_ptr(),
            n_known,
        )
    };
    assert_eq!(status, OK, "{:?}", take_log());
    let mut j = 0;
    for input in inputs {
        let before = get3(c, &[input]);
        for k in 0..before.len() {
            let base = get3(c, &outputs);
            let delta = 10.0;
            let mut moved = before.clone();
            moved[k] += delta;
            assert_eq!(set3(c, input, &moved), OK);
            let after = get3(c, &outputs);
            assert_eq!(set3(c, input, &before), OK);
            let fd: f64 = (0..4).map(|i| seed[i] * (after[i] - base[i]) / delta).sum();
            let scale = fd.abs().max(adjoint[j].abs()).max(1e-30);
            assert!((fd - adjoint[j]).abs() <= 1e-7 * scale, "{input}[{k}]: adjoint {} vs difference {fd}", adjoint[j]);
            j += 1;
        }
    }
    unsafe { fmi3FreeInstance(c) };
}

#[test]
fn model_exchange_through_fmi3_is_fmi2_model_exchange() {
    let (c2, c3) = (new2(true), me3());
    let f_z = var("F_z").0;
    let mut n = 0;
    unsafe {
        assert_eq!(fmi2::fmi2SetReal(c2, &f_z, 1, &1500.0), OK);
        assert_eq!(fmi3SetFloat64(c3, &f_z, 1, &1500.0, 1), OK);
        assert_eq!(fmi2::fmi2SetupExperiment(c2, 0, 0.0, 0.0, 0, 0.0), OK);
        assert_eq!(fmi2::fmi2EnterInitializationMode(c2), OK);
        assert_eq!(fmi2::fmi2ExitInitializationMode(c2), OK);
        start3(c3);
        assert_eq!(fmi3GetNumberOfContinuousStates(c3, &mut n), OK);
        assert_eq!(n, 60);
        assert_eq!(fmi3GetNumberOfEventIndicators(c3, &mut n), OK);
        assert_eq!(n, 0);
        let flags = &mut [1u8; 5];
        let mut next = 1.0;
        let [a, b, c, d, e] = flags.each_mut().map(|f| f as *mut u8);
        assert_eq!(fmi3UpdateDiscreteStates(c3, a, b, c, d, e, &mut next), OK);
        assert_eq!(*flags, [0; 5]);
        assert_eq!(fmi3EnterContinuousTimeMode(c3), OK);
        let me2 = me2_derivatives(c2);
        let x: Vec<f64> = (0..60).map(|i| 1e-4 * ((i * 7919) % 13) as f64 - 6e-4).collect();
        assert_eq!(fmi3SetTime(c3, 0.25), OK);
        assert_eq!(fmi3SetContinuousStates(c3, x.as_ptr(), 60), OK);
        let (mut d2, mut d3) = ([0.0; 60], [0.0; 60]);
        me2(0.25, &x, &mut d2);
        assert_eq!(fmi3GetContinuousStateDerivatives(c3, d3.as_mut_ptr(), 60), OK);
        assert_eq!(d2.map(f64::to_bits), d3.map(f64::to_bits));
        assert!(d3.iter().any(|d| *d != 0.0));
        assert_eq!(fmi3GetContinuousStateDerivatives(c3, d3.as_mut_ptr(), 59), ERROR);
        logged_error(&["fmi3GetContinuousStateDerivatives", "nx = 59", "60 continuous states"]);
        // The states are arrays too: q holds the first ten, 0 beyond the nModes = 4 kept.
        assert_eq!(get3(c3, &["q"]), [&x[..4], &[0.0; 6][..]].concat());
        fmi2::fmi2FreeInstance(c2);
        fmi3FreeInstance(c3);
    }
}

/// FMI 2.0 Model Exchange's derivatives at (t, x).
fn me2_derivatives(c2: fmi2Component) -> impl Fn(f64, &[f64], &mut [f64; 60]) {
    unsafe { assert_eq!(fmi2::fmi2EnterContinuousTimeMode(c2), OK) };
    move |t, x, dx| unsafe {
        assert_eq!(fmi2::fmi2SetTime(c2, t), OK);
        assert_eq!(fmi2::fmi2SetContinuousStates(c2, x.as_ptr(), 60), OK);
        assert_eq!(fmi2::fmi2GetDerivatives(c2, dx.as_mut_ptr(), 60), OK);
    }
}

// ---------------------------------------------------------------- every call in every phase

use tailboom::fmi::calls::Call;
use tailboom::fmi::instance::Phase;

/// The FMI 3.0 functions that go through `call` and can be illegal somewhere.
fn functions3(call: Call) -> &'static [&'static str] {
    use Call::*;
    match call {
        EnterInitializationMode => &["fmi3EnterInitializationMode"],
        ExitInitializationMode => &["fmi3ExitInitializationMode"],
        Terminate => &["fmi3Terminate"],
        GetReal => &["fmi3GetFloat64", "fmi3GetFloat32"],
        GetInteger => &["fmi3GetInt32", "fmi3GetInt8"],
        GetBoolean => &["fmi3GetBoolean"],
        GetString => &["fmi3GetString", "fmi3GetBinary"],
        SetReal => &["fmi3SetFloat64"],
        SetInteger => &["fmi3SetInt32", "fmi3SetUInt64"],
        SetBoolean => &["fmi3SetBoolean"],
        GetDirectionalDerivative => &["fmi3GetDirectionalDerivative"],
        GetAdjointDerivative => &["fmi3GetAdjointDerivative"],
        GetRealOutputDerivatives => &["fmi3GetOutputDerivatives"],
        DoStep => &["fmi3DoStep"],
        EnterEventMode => &["fmi3EnterEventMode"],
        NewDiscreteStates => &["fmi3UpdateDiscreteStates"],
        EnterContinuousTimeMode => &["fmi3EnterContinuousTimeMode"],
        CompletedIntegratorStep => &["fmi3CompletedIntegratorStep"],
        SetTime => &["fmi3SetTime"],
        SetContinuousStates => &["fmi3SetContinuousStates"],
        GetDerivatives => &["fmi3GetContinuousStateDerivatives"],
        GetEventIndicators => &["fmi3GetEventIndicators"],
        GetContinuousStates => &["fmi3GetContinuousStates"],
        GetNominalsOfContinuousStates => &["fmi3GetNominalsOfContinuousStates"],
        EnterStepMode => &["fmi3EnterStepMode"],
        // legal in every live phase, or FMI 2.0 only
        _ => &[],
    }
}

/// Calls `f` with arguments that would do in a phase where it is legal.
fn invoke3(c: fmi3Instance, f: &str) -> i32 {
    let (tip, f_z, n_modes, rotor) = (var("tip.w").0, var("F_z").0, var("nModes").0, var("rotor.enabled").0);
    let (mut x, mut i, mut b, mut flags, mut ptr) = (0.0, 0i32, 0u8, [0u8; 5], null::<c_char>());
    let mut states = [0.0; 60];
    let [f0, f1, f2, f3, f4] = flags.each_mut().map(|f| f as *mut u8);
    unsafe {
        match f {
            "fmi3EnterInitializationMode" => fmi3EnterInitializationMode(c, 0, 0.0, 0.0, 0, 0.0),
            "fmi3ExitInitializationMode" => fmi3ExitInitializationMode(c),
            "fmi3Terminate" => fmi3Terminate(c),
            "fmi3GetFloat64" => fmi3GetFloat64(c, &tip, 1, &mut x, 1),
            "fmi3GetFloat32" => fmi3GetFloat32(c, &tip, 1, &mut 0.0f32, 1),
            "fmi3GetInt32" => fmi3GetInt32(c, &n_modes, 1, &mut i, 1),
            "fmi3GetInt8" => fmi3GetInt8(c, &n_modes, 1, &mut 0i8, 1),
            "fmi3GetBoolean" => fmi3GetBoolean(c, &rotor, 1, &mut b, 1),
            "fmi3GetString" => fmi3GetString(c, &tip, 1, &mut ptr, 1),
            "fmi3GetBinary" => fmi3GetBinary(c, &tip, 1, &mut 0, &mut (null::<u8>()), 1),
            "fmi3SetFloat64" => fmi3SetFloat64(c, &f_z, 1, &1.0, 1),
            "fmi3SetInt32" => fmi3SetInt32(c, &n_modes, 1, &4, 1),
            "fmi3SetUInt64" => fmi3SetUInt64(c, &n_modes, 1, &4, 1),
            "fmi3SetBoolean" => fmi3SetBoolean(c, &rotor, 1, &0, 1),
            "fmi3GetDirectionalDerivative" => fmi3GetDirectionalDerivative(c, &tip, 1, &f_z, 1, &1.0, 1, &mut x, 1),
            "fmi3GetAdjointDerivative" => fmi3GetAdjointDerivative(c, &tip, 1, &f_z, 1, &1.0, 1, &mut x, 1),
            "fmi3GetOutputDerivatives" => fmi3GetOutputDerivatives(c, &tip, 1, &1, &mut x, 1),
            "fmi3DoStep" => {
                let t = get_time(c);
                fmi3DoStep(c, t, 1e-3, 0, f0, f1, f2, &mut x)
            }
            "fmi3EnterEventMode" => fmi3EnterEventMode(c),
            "fmi3UpdateDiscreteStates" => fmi3UpdateDiscreteStates(c, f0, f1, f2, f3, f4, &mut x),
            "fmi3EnterContinuousTimeMode" => fmi3EnterContinuousTimeMode(c),
            "fmi3CompletedIntegratorStep" => fmi3CompletedIntegratorStep(c, 0, f0, f1),
            "fmi3SetTime" => fmi3SetTime(c, 0.5),
            "fmi3SetContinuousStates" => fmi3SetContinuousStates(c, states.as_ptr(), 60),
            "fmi3GetContinuousStateDerivatives" => fmi3GetContinuousStateDerivatives(c, states.as_mut_ptr(), 60),
            "fmi3GetEventIndicators" => fmi3GetEventIndicators(c, null_mut(), 0),
            "fmi3GetContinuousStates" => fmi3GetContinuousStates(c, states.as_mut_ptr(), 60),
            "fmi3GetNominalsOfContinuousStates" => fmi3GetNominalsOfContinuousStates(c, states.as_mut_ptr(), 60),
            "fmi3EnterStepMode" => fmi3EnterStepMode(c),
            other => panic!("no invocation for {other}"),
        }
    }
}

/// The instance's time, read through `time` (legal in any phase but instantiated).
fn get_time(c: fmi3Instance) -> f64 {
    let (vr, mut t) = (var("time").0, 0.0);
    unsafe { fmi3GetFloat64(c, &vr, 1, &mut t, 1) };
    t
}

/// A fresh instance of the interface that has `phase`, brought to it.
fn in_phase(phase: Phase) -> fmi3Instance {
    let exchange = matches!(phase, Phase::EventMode | Phase::ContinuousTime);
    let c = if exchange { me3() } else { cs3(TAIL_BOOM.token()) };
    unsafe {
        if phase != Phase::Instantiated {
            assert_eq!(fmi3EnterInitializationMode(c, 0, 0.0, 0.0, 0, 0.0), OK);
        }
        if !matches!(phase, Phase::Instantiated | Phase::Initialization) {
            assert_eq!(fmi3ExitInitializationMode(c), OK);
        }
        match phase {
            Phase::Terminated => assert_eq!(fmi3Terminate(c), OK),
            Phase::ContinuousTime => assert_eq!(fmi3EnterContinuousTimeMode(c), OK),
            _ => {}
        }
    }
    take_log();
    c
}

/// Every FMI 3.0 function in every phase where the state machine forbids it
/// is refused with a line naming it and the phase, and changes nothing.
#[test]
fn every_function_is_refused_where_the_state_machine_forbids_it() {
    let phases = [
        Phase::Instantiated,
        Phase::Initialization,
        Phase::StepComplete,
        Phase::Terminated,
        Phase::EventMode,
        Phase::ContinuousTime,
    ];
    let mut probed = 0;
    for call in Call::ALL {
        for phase in phases.into_iter().filter(|p| !call.allows(*p)) {
            for f in functions3(call) {
                let c = in_phase(phase);
                let before = state_bytes3(c);
                assert_eq!(invoke3(c, f), ERROR, "{f} in {}", phase.name());
                logged_error(&[&format!("{f} is not allowed in {}", phase.name())]);
                assert_eq!(state_bytes3(c), before, "{f} in {} changed the instance", phase.name());
                unsafe { fmi3FreeInstance(c) };
                probed += 1;
            }
        }
    }
    assert!(probed >= 70, "only {probed} illegal calls probed");
}

/// An FMU state serialized by an FMI 2.0 instance restores an FMI 3.0 one:
/// one snapshot format, one core.
#[test]
fn a_state_crosses_between_the_versions() {
    let (c2, c3) = (new2(false), cs3(TAIL_BOOM.token()));
    start3(c3);
    let f_z = var("F_z").0;
    unsafe {
        assert_eq!(fmi2::fmi2SetupExperiment(c2, 0, 0.0, 0.0, 0, 0.0), OK);
        assert_eq!(fmi2::fmi2EnterInitializationMode(c2), OK);
        assert_eq!(fmi2::fmi2ExitInitializationMode(c2), OK);
        assert_eq!(fmi2::fmi2SetReal(c2, &f_z, 1, &2000.0), OK);
        for k in 0..30 {
            assert_eq!(fmi2::fmi2DoStep(c2, k as f64 * 1e-3, 1e-3, 1), OK);
        }
        let bytes = state_bytes2(c2);
        let mut s: fmi3FMUState = null_mut();
        assert_eq!(fmi3DeserializeFMUState(c3, bytes.as_ptr(), bytes.len(), &mut s), OK);
        assert_eq!(fmi3SetFMUState(c3, s), OK);
        assert_eq!(fmi3FreeFMUState(c3, &mut s), OK);
        assert_eq!(state_bytes3(c3), bytes);
        let mut w2 = [0.0; 20];
        let rows = rows(&[var("w").0]);
        assert_eq!(fmi2::fmi2GetReal(c2, rows.as_ptr(), 20, w2.as_mut_ptr()), OK);
        assert_eq!(get3(c3, &["w"]), w2);
        assert!(w2[19] > 0.0);
        fmi2::fmi2FreeInstance(c2);
        fmi3FreeInstance(c3);
    }
}
