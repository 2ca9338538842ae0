//! A call-sequence fuzzer for the in-process FMI 2.0 ABI: proptest makes
//! random sequences (up to 40 calls) of every fmi2 function with valid and
//! invalid arguments (unknown value references, wrong kinds, NaN and ±Inf,
//! bad step sizes and communication points, bad parameters, FMU states from
//! random or damaged bytes, resets, terminations), and each call is checked
//! against a small model of the documented state machine
//! (`tailboom::fmi::calls::Call::allowed`) and of the argument rules:
//!
//! * every status is fmi2OK or fmi2Error (a Warning, Discard or Fatal, or a
//!   panic escaping through the C ABI — which aborts the test — is a bug);
//! * the status is the one the model predicts;
//! * a refused call logs an error line naming the fmi2 function, and leaves
//!   the instance exactly as it was (its serialized FMU state is unchanged);
//! * a successful call logs no error; values read back equal the model's;
//! * the instance's serialized state agrees with the model (phase, every
//!   parameter and input value, load rates, time).
//!
//! The RNG is seeded: the run is the same every time. `TAILBOOM_FUZZ_CASES`
//! sets the number of sequences (default 10,000) and `TAILBOOM_FUZZ_SEED`
//! (a number) the seed; scripts/fuzz-long.sh runs a long release campaign.

use fmi::fmi2::CallbackFunctions;
use log::{Level, LevelFilter, Log, Metadata, Record};
use proptest::prelude::*;
use proptest::test_runner::{Config, RngAlgorithm, TestCaseError, TestRng, TestRunner};
use std::cell::{Cell, RefCell};
use std::collections::HashMap;
use std::ffi::{c_int, CString};
use std::ptr::{null, null_mut};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Mutex, Once};
use std::time::Instant;
use tailboom::fmi::abi::*;
use tailboom::fmi::calls::{Call, Version};
use tailboom::fmi::instance::Phase;
use tailboom::fmi::model::TAIL_BOOM;
use tailboom::fmi::snapshot::Snapshot;
use tailboom::fmi::variables::{by_name, by_vr, table, Kind, Role, Value};
use tailboom::fmi::xml::guid;
use tailboom::{BoomConfig, Simulation};

const OK: fmi2Status = 0;
const ERROR: fmi2Status = 3;
const NAME: &str = "fuzz";

// ---------------------------------------------------------------- logging

static ERRORS: AtomicUsize = AtomicUsize::new(0);
static LAST_ERROR: Mutex<String> = Mutex::new(String::new());

struct Recorder;

impl Log for Recorder {
    fn enabled(&self, _: &Metadata) -> bool {
        true
    }

    fn log(&self, record: &Record) {
        if record.target() == NAME && record.level() == Level::Error {
            *LAST_ERROR.lock().unwrap_or_else(|e| e.into_inner()) = record.args().to_string();
            ERRORS.fetch_add(1, Ordering::SeqCst);
        }
    }

    fn flush(&self) {}
}

static RECORDER: Recorder = Recorder;

fn callbacks() -> *const fmi2CallbackFunctions {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        log::set_logger(&RECORDER).expect("no other logger");
        log::set_max_level(LevelFilter::Trace);
    });
    let cb: &'static CallbackFunctions = Box::leak(Box::new(CallbackFunctions::default()));
    cb as *const CallbackFunctions as *const fmi2CallbackFunctions
}

// ---------------------------------------------------------------- choices

/// The variables the fuzzer touches: parameters (fixed and tunable) of
/// every kind, inputs, outputs and calculated parameters.
const NAMES: &[&str] = &[
    "E",
    "L",
    "zeta",
    "q_inf",
    "nModes",
    "loadShape",
    "N_s",
    "rotor.N",
    "rotor.enabled",
    "paperRoots",
    "F_z",
    "F_tip_z",
    "q_z[1]",
    "q_z[20]",
    "tip.w",
    "tip.w_ddot",
    "root.M",
    "q[3]",
    "w[10]",
    "f[1]",
    "EI",
];
const REALS: &[f64] =
    &[0.0, 1.0, 0.02, 4.0, 1000.0, -2500.0, 72e9, -1.0, 1.5, f64::NAN, f64::INFINITY, f64::NEG_INFINITY];
const INTS: &[i32] = &[1, 2, 3, 4, 10, 11, 0, -3, 1000, 17];
const STARTS: &[f64] = &[0.0, 1.5, -2.0, 1e9, f64::NAN, f64::INFINITY];
const STEPS: &[f64] = &[1e-3, 0.0137, 0.25, 1e-300, 0.0, -0.0, -1e-3, f64::NAN, f64::INFINITY];

#[derive(Clone, Copy, Debug)]
enum Var {
    Named(usize),
    Unknown(u32),
}

impl Var {
    fn vr(self) -> u32 {
        match self {
            Var::Named(i) => by_name(NAMES[i]).expect("fuzzed names exist").vr,
            Var::Unknown(vr) => vr,
        }
    }
}

#[derive(Clone, Copy, Debug)]
enum Cats {
    All,
    Some,
    Invalid,
}

#[derive(Clone, Copy, Debug)]
enum Time {
    Now,
    Off(f64),
    Bad(f64),
}

#[derive(Clone, Debug)]
enum Blob {
    Saved(usize),
    Truncated(usize, usize),
    Flipped(usize, usize, u8),
    Version(usize),
    Random(Vec<u8>),
    Empty,
    AllFf(usize),
}

#[derive(Clone, Debug)]
enum Op {
    SetDebugLogging(bool, Cats),
    Setup(f64, Option<f64>),
    Enter,
    Exit,
    Terminate,
    Reset,
    GetReal(Vec<Var>, bool),
    GetInteger(Vec<Var>),
    GetBoolean(Vec<Var>),
    GetString(Option<Var>),
    SetString(Option<Var>),
    SetReal(Vec<(Var, f64)>),
    SetInteger(Vec<(Var, i32)>),
    SetBoolean(Vec<(Var, bool)>),
    SetNullValues(Var),
    GetState(usize),
    SetState(usize),
    FreeState(usize),
    Serialize(usize, bool),
    Deserialize(usize, Blob),
    DirectionalDerivative(Vec<Var>, Vec<Var>),
    InputDerivatives(Vec<(Var, i32, f64)>),
    OutputDerivatives,
    DoStep(Time, f64),
    CancelStep,
    Status(u8, c_int),
}

impl Op {
    fn call(&self) -> Call {
        match self {
            Op::SetDebugLogging(..) => Call::SetDebugLogging,
            Op::Setup(..) => Call::SetupExperiment,
            Op::Enter => Call::EnterInitializationMode,
            Op::Exit => Call::ExitInitializationMode,
            Op::Terminate => Call::Terminate,
            Op::Reset => Call::Reset,
            Op::GetReal(..) => Call::GetReal,
            Op::GetInteger(..) => Call::GetInteger,
            Op::GetBoolean(..) => Call::GetBoolean,
            Op::GetString(..) => Call::GetString,
            Op::SetString(..) => Call::SetString,
            Op::SetReal(..) | Op::SetNullValues(..) => Call::SetReal,
            Op::SetInteger(..) => Call::SetInteger,
            Op::SetBoolean(..) => Call::SetBoolean,
            Op::GetState(..) => Call::GetFmuState,
            Op::SetState(..) => Call::SetFmuState,
            Op::FreeState(..) => Call::FreeFmuState,
            Op::Serialize(..) => Call::SerializeFmuState,
            Op::Deserialize(..) => Call::DeserializeFmuState,
            Op::DirectionalDerivative(..) => Call::GetDirectionalDerivative,
            Op::InputDerivatives(..) => Call::SetRealInputDerivatives,
            Op::OutputDerivatives => Call::GetRealOutputDerivatives,
            Op::DoStep(..) => Call::DoStep,
            Op::CancelStep => Call::CancelStep,
            Op::Status(f, _) => match f {
                0 => Call::GetStatus,
                1 => Call::GetRealStatus,
                2 => Call::GetIntegerStatus,
                3 => Call::GetBooleanStatus,
                _ => Call::GetStringStatus,
            },
        }
    }
}

fn var() -> impl Strategy<Value = Var> {
    let unknown = prop::sample::select(vec![u32::MAX, 99_999, table().len() as u32]);
    prop_oneof![12 => (0..NAMES.len()).prop_map(Var::Named), 1 => unknown.prop_map(Var::Unknown)]
}

fn vars() -> impl Strategy<Value = Vec<Var>> {
    prop::collection::vec(var(), 0..4)
}

fn real() -> impl Strategy<Value = f64> {
    prop::sample::select(REALS)
}

fn slot() -> impl Strategy<Value = usize> {
    0..3usize
}

fn blob() -> impl Strategy<Value = Blob> {
    prop_oneof![
        6 => any::<usize>().prop_map(Blob::Saved),
        1 => (any::<usize>(), any::<usize>()).prop_map(|(i, n)| Blob::Truncated(i, n)),
        2 => (any::<usize>(), any::<usize>(), any::<u8>()).prop_map(|(i, p, b)| Blob::Flipped(i, p, b)),
        1 => any::<usize>().prop_map(Blob::Version),
        1 => prop::collection::vec(any::<u8>(), 0..200).prop_map(Blob::Random),
        1 => Just(Blob::Empty),
        1 => (0..3000usize).prop_map(Blob::AllFf),
    ]
}

fn time() -> impl Strategy<Value = Time> {
    prop_oneof![
        10 => Just(Time::Now),
        1 => prop::sample::select(vec![0.5, -0.25, 3.0]).prop_map(Time::Off),
        1 => prop::sample::select(vec![f64::NAN, f64::INFINITY, f64::NEG_INFINITY]).prop_map(Time::Bad),
    ]
}

fn op() -> impl Strategy<Value = Op> {
    let cats = prop::sample::select(vec![Cats::All, Cats::Some, Cats::Invalid]);
    let stop = prop::option::of(prop::sample::select(vec![10.0, -5.0, 1e9, f64::NAN]));
    let ints = prop::collection::vec((var(), prop::sample::select(INTS)), 0..3);
    let rates = prop::collection::vec((var(), prop::sample::select(vec![1, 1, 1, 0, 2]), real()), 0..3);
    prop_oneof![
        1 => (any::<bool>(), cats).prop_map(|(on, c)| Op::SetDebugLogging(on, c)),
        3 => (prop::sample::select(STARTS), stop).prop_map(|(s, e)| Op::Setup(s, e)),
        6 => Just(Op::Enter),
        6 => Just(Op::Exit),
        2 => Just(Op::Terminate),
        1 => Just(Op::Reset),
        4 => (vars(), prop::bool::weighted(0.1)).prop_map(|(v, null)| Op::GetReal(v, null)),
        1 => vars().prop_map(Op::GetInteger),
        1 => vars().prop_map(Op::GetBoolean),
        1 => prop::option::of(var()).prop_map(Op::GetString),
        1 => prop::option::of(var()).prop_map(Op::SetString),
        8 => prop::collection::vec((var(), real()), 0..3).prop_map(Op::SetReal),
        3 => ints.prop_map(Op::SetInteger),
        2 => prop::collection::vec((var(), any::<bool>()), 0..3).prop_map(Op::SetBoolean),
        1 => var().prop_map(Op::SetNullValues),
        3 => slot().prop_map(Op::GetState),
        3 => slot().prop_map(Op::SetState),
        1 => slot().prop_map(Op::FreeState),
        2 => (slot(), prop::bool::weighted(0.15)).prop_map(|(s, short)| Op::Serialize(s, short)),
        3 => (slot(), blob()).prop_map(|(s, b)| Op::Deserialize(s, b)),
        1 => (vars(), vars()).prop_map(|(u, k)| Op::DirectionalDerivative(u, k)),
        2 => rates.prop_map(Op::InputDerivatives),
        1 => Just(Op::OutputDerivatives),
        14 => (time(), prop::sample::select(STEPS)).prop_map(|(t, h)| Op::DoStep(t, h)),
        1 => Just(Op::CancelStep),
        2 => (0..5u8, -1..5 as c_int).prop_map(|(f, k)| Op::Status(f, k)),
    ]
}

// ------------------------------------------------------------------ model

/// What the FMU should be: phase, times, parameter and input values, rates.
#[derive(Clone, Debug, PartialEq)]
struct Model {
    phase: Phase,
    start: f64,
    time: f64,
    values: Vec<Option<Value>>,
    rates: Vec<f64>,
}

impl Model {
    fn fresh() -> Model {
        Model {
            phase: Phase::Instantiated,
            start: 0.0,
            time: 0.0,
            values: table().iter().map(|v| v.start.clone()).collect(),
            rates: vec![0.0; table().len()],
        }
    }
}

fn role(vr: u32) -> Option<Role> {
    by_vr(vr).map(|v| v.role)
}

fn kind_is(vr: u32, kind: Kind) -> bool {
    by_vr(vr).is_some_and(|v| v.kind == kind)
}

fn is_input(vr: u32) -> bool {
    matches!(role(vr), Some(Role::Input(_)))
}

/// A continuous state (Model Exchange): q[n] and the other modal states.
fn is_state(vr: u32) -> bool {
    matches!(role(vr), Some(Role::State(_) | Role::Output(tailboom::fmi::variables::Output::Modal(_))))
}

fn is_output(vr: u32) -> bool {
    matches!(role(vr), Some(Role::Output(_)))
}

fn needs_boom(vr: u32) -> bool {
    matches!(role(vr), Some(Role::Output(_) | Role::Calculated(_)))
}

thread_local! {
    static VALIDITY: RefCell<HashMap<Vec<(u32, u64)>, bool>> = RefCell::new(HashMap::new());
}

/// Whether the parameter values make a boom (the physics decides).
fn params_valid(values: &[Option<Value>]) -> bool {
    let key: Vec<(u32, u64)> = table()
        .iter()
        .filter(|v| matches!(v.role, Role::Parameter { .. }))
        .filter_map(|v| values[v.vr as usize].as_ref().map(|x| (v.vr, x.as_f64().to_bits())))
        .collect();
    if let Some(known) = VALIDITY.with(|c| c.borrow().get(&key).copied()) {
        return known;
    }
    let mut config = BoomConfig::default();
    let mut ok = true;
    for var in table() {
        if let (Role::Parameter { apply, .. }, Some(v)) = (var.role, values[var.vr as usize].clone()) {
            ok &= apply(&mut config, v).is_ok();
        }
    }
    let ok = ok && Simulation::new(config).is_ok();
    VALIDITY.with(|c| c.borrow_mut().insert(key, ok));
    ok
}

/// The FMU's tolerance on the communication point.
fn on_time(t: f64, now: f64) -> bool {
    t.is_finite() && (t - now).abs() <= 1e-9 * now.abs().max(1.0)
}

// ---------------------------------------------------------------- harness

#[derive(Default)]
struct Stats {
    sequences: Cell<u64>,
    calls: Cell<u64>,
    ok: Cell<u64>,
    refused_phase: Cell<u64>,
    refused_args: Cell<u64>,
    steps: Cell<u64>,
    reached_step_mode: Cell<u64>,
}

fn bump(c: &Cell<u64>) {
    c.set(c.get() + 1);
}

struct Harness<'a> {
    c: fmi2Component,
    model: Model,
    slots: [(fmi2FMUstate, Option<Model>); 3],
    blobs: Vec<(Vec<u8>, Model)>,
    stats: &'a Stats,
    check_every_call: bool,
    scratch: fmi2FMUstate,
    buffer: Vec<u8>,
}

macro_rules! ensure {
    ($cond:expr, $($fmt:tt)*) => {
        if !$cond {
            return Err(TestCaseError::fail(format!($($fmt)*)));
        }
    };
}

type Checked<T = ()> = Result<T, TestCaseError>;

impl<'a> Harness<'a> {
    fn new(stats: &'a Stats, check_every_call: bool) -> Harness<'a> {
        let name = CString::new(NAME).unwrap();
        let guid = CString::new(guid()).unwrap();
        let c = unsafe { fmi2Instantiate(name.as_ptr(), 1, guid.as_ptr(), null(), callbacks(), 0, 0) };
        assert!(!c.is_null());
        Harness {
            c,
            model: Model::fresh(),
            slots: [(null_mut(), None), (null_mut(), None), (null_mut(), None)],
            blobs: Vec::new(),
            stats,
            check_every_call,
            scratch: null_mut(),
            buffer: vec![0; 1 << 16],
        }
    }

    /// The instance's FMU state as bytes, through a scratch state and buffer
    /// that are reused (the length is in the header: one serialization).
    fn state_bytes(&mut self) -> Checked<Vec<u8>> {
        ensure!(
            unsafe { fmi2GetFMUstate(self.c, &mut self.scratch) } == OK,
            "fmi2GetFMUstate failed in {:?}",
            self.model.phase
        );
        let (p, n) = (self.buffer.as_mut_ptr() as *mut fmi2Byte, self.buffer.len());
        ensure!(unsafe { fmi2SerializeFMUstate(self.c, self.scratch, p, n) } == OK, "fmi2SerializeFMUstate failed");
        let payload = u64::from_le_bytes(self.buffer[20..28].try_into().unwrap()) as usize;
        Ok(self.buffer[..36 + payload].to_vec())
    }

    /// The instance's state without what is only a cache: before step mode
    /// the boom is built on demand (at rest, from the parameters), so
    /// whether it exists yet is not part of the state.
    fn semantic(bytes: &[u8]) -> Checked<Snapshot> {
        let mut snap = Snapshot::from_bytes(bytes, &TAIL_BOOM).map_err(TestCaseError::fail)?;
        if matches!(snap.phase, Phase::Instantiated | Phase::Initialization) {
            snap.boom = None;
        }
        Ok(snap)
    }

    /// The serialized state agrees with the model.
    fn check_state(&mut self) -> Checked {
        let bytes = self.state_bytes()?;
        let snap = Snapshot::from_bytes(&bytes, &TAIL_BOOM).map_err(TestCaseError::fail)?;
        let m = &self.model;
        ensure!(snap.phase == m.phase, "phase {:?}, model {:?}", snap.phase, m.phase);
        ensure!(snap.values == m.values, "values differ from the model:\n{:?}\n{:?}", snap.values, m.values);
        let rates: Vec<f64> = table()
            .iter()
            .map(|v| match v.role {
                Role::Input(input) => input.load.of(&snap.rates[input.plane as usize]),
                _ => 0.0,
            })
            .collect();
        ensure!(rates == m.rates, "rates {rates:?}, model {:?}", m.rates);
        for v in table() {
            if let Role::Input(input) = v.role {
                let value = snap.values[v.vr as usize].as_ref().map(Value::as_f64);
                let held = input.load.of(&snap.loads[input.plane as usize]);
                ensure!(value == Some(held), "{} value {value:?} is not the held load", v.name);
            }
        }
        match (&snap.boom, m.phase) {
            (Some(boom), _) => {
                let families = [&boom.vertical, &boom.lateral, &boom.torsion];
                let loads = families.map(|f| f.loads);
                ensure!(loads == snap.loads, "the boom's loads are not the inputs: {:?} vs {:?}", loads, snap.loads);
                ensure!(families.map(|f| f.rates) == snap.rates, "the boom's rates are not the inputs' rates");
                if matches!(m.phase, Phase::StepComplete | Phase::Terminated) {
                    ensure!(on_time(boom.time, m.time), "time {} s, model {} s", boom.time, m.time);
                } else {
                    ensure!(boom.time == snap.start_time, "boom at {} before the start {}", boom.time, snap.start_time);
                    let at_rest = families.iter().flat_map(|f| f.q.iter().chain(&f.q_dot)).all(|x| *x == 0.0);
                    ensure!(at_rest, "the boom moves before step mode: {boom:?}");
                }
            }
            (None, Phase::StepComplete | Phase::Terminated) => ensure!(false, "no boom in {:?}", m.phase),
            (None, _) => {}
        }
        ensure!(snap.start_time == m.start, "start {} vs model {}", snap.start_time, m.start);
        Ok(())
    }

    /// Whether the arguments are acceptable (the phase aside).
    fn valid(&self, op: &Op) -> bool {
        let m = &self.model;
        let init = m.phase == Phase::Initialization;
        let reads = |vars: &[Var], kind: Kind| {
            vars.iter().all(|v| kind_is(v.vr(), kind))
                && !(init && vars.iter().any(|v| needs_boom(v.vr())) && !params_valid(&m.values))
        };
        match op {
            Op::SetDebugLogging(_, cats) => !matches!(cats, Cats::Invalid),
            Op::Setup(start, stop) => start.is_finite() && stop.is_none_or(|s| s >= *start),
            Op::Enter | Op::Terminate | Op::Reset => true,
            Op::Exit => params_valid(&m.values),
            Op::GetReal(vars, null) => (!*null || vars.is_empty()) && reads(vars, Kind::Real),
            Op::GetInteger(vars) => reads(vars, Kind::Integer),
            Op::GetBoolean(vars) => reads(vars, Kind::Boolean),
            Op::GetString(v) | Op::SetString(v) => v.is_none(),
            Op::SetReal(pairs) => self.settable(pairs.iter().map(|(v, x)| (v.vr(), Value::Real(*x)))),
            Op::SetInteger(pairs) => self.settable(pairs.iter().map(|(v, x)| (v.vr(), Value::Integer(*x)))),
            Op::SetBoolean(pairs) => self.settable(pairs.iter().map(|(v, x)| (v.vr(), Value::Boolean(*x)))),
            Op::SetNullValues(_) => false,
            Op::GetState(_) | Op::FreeState(_) => true,
            Op::SetState(s) => self.slots[*s].1.is_some(),
            Op::Serialize(s, short) => self.slots[*s].1.is_some() && !short,
            Op::Deserialize(_, blob) => matches!(blob, Blob::Saved(_)) && !self.blobs.is_empty(),
            Op::DirectionalDerivative(unknowns, knowns) => {
                knowns.iter().all(|v| is_input(v.vr()) || is_state(v.vr()))
                    && (!init || params_valid(&m.values))
                    && unknowns.iter().all(|v| is_output(v.vr()))
            }
            Op::InputDerivatives(triples) => {
                triples.iter().all(|(v, order, rate)| is_input(v.vr()) && *order == 1 && rate.is_finite())
            }
            Op::OutputDerivatives => true,
            Op::CancelStep => false,
            Op::DoStep(t, h) => *h > 0.0 && h.is_finite() && on_time(self.time_of(*t), m.time),
            Op::Status(f, kind) => match f {
                0 => *kind == 0,
                1 => *kind == 2,
                3 => *kind == 3,
                _ => false,
            },
        }
    }

    /// fmi2Set*: every value checked, then (tunable parameters in step
    /// mode) the new parameter set must make a boom.
    fn settable(&self, pairs: impl Iterator<Item = (u32, Value)>) -> bool {
        let m = &self.model;
        let mut values = m.values.clone();
        let mut retune = false;
        for (vr, value) in pairs {
            let Some(var) = by_vr(vr) else { return false };
            if var.kind != value.kind() || matches!(value, Value::Real(x) if !x.is_finite()) {
                return false;
            }
            match var.role {
                Role::Output(_) | Role::Calculated(_) => return false,
                Role::Parameter { tunable, .. } if m.phase == Phase::StepComplete => {
                    if !tunable {
                        return false;
                    }
                    retune = true;
                }
                _ => {}
            }
            values[vr as usize] = Some(value);
        }
        !retune || params_valid(&values)
    }

    fn time_of(&self, t: Time) -> f64 {
        match t {
            Time::Now => self.model.time,
            Time::Off(dt) => self.model.time + dt,
            Time::Bad(x) => x,
        }
    }

    fn blob_bytes(&self, blob: &Blob) -> Vec<u8> {
        let pick = |i: usize| self.blobs.get(i % self.blobs.len().max(1)).map(|(b, _)| b.clone());
        match blob {
            Blob::Saved(i) => pick(*i).unwrap_or_default(),
            Blob::Truncated(i, n) => pick(*i).map(|b| b[..n % b.len()].to_vec()).unwrap_or_default(),
            Blob::Flipped(i, p, bit) => pick(*i)
                .map(|mut b| {
                    let at = p % b.len();
                    b[at] ^= 1 << (bit % 8);
                    b
                })
                .unwrap_or_default(),
            Blob::Version(i) => pick(*i)
                .map(|mut b| {
                    b[8..12].copy_from_slice(&99u32.to_le_bytes());
                    b
                })
                .unwrap_or_default(),
            Blob::Random(b) => b.clone(),
            Blob::Empty => Vec::new(),
            Blob::AllFf(n) => vec![0xff; *n],
        }
    }

    fn run(&mut self, op: &Op) -> Checked {
        let call = op.call();
        let legal = call.allowed().contains(&self.model.phase);
        let expect_ok = legal && self.valid(op);
        let before = if expect_ok { None } else { Some(self.state_bytes()?) };
        let slots_before: Vec<fmi2FMUstate> = self.slots.iter().map(|s| s.0).collect();
        let errors = ERRORS.load(Ordering::SeqCst);
        let status = self.execute(op)?;
        bump(&self.stats.calls);
        ensure!(status == OK || status == ERROR, "{op:?} returned status {status} in {:?}", self.model.phase);
        let logged = ERRORS.load(Ordering::SeqCst) - errors;
        if expect_ok {
            ensure!(status == OK, "{op:?} in {:?}: expected fmi2OK, got {status}: {}", self.model.phase, last_error());
            ensure!(logged == 0, "{op:?} succeeded but logged an error: {}", last_error());
            bump(&self.stats.ok);
            self.apply(op)?;
        } else {
            ensure!(status == ERROR, "{op:?} in {:?}: expected fmi2Error, got {status}", self.model.phase);
            ensure!(logged >= 1, "{op:?} was refused without a log line");
            let line = last_error();
            // (Serialize calls fmi2SerializedFMUstateSize, then fmi2SerializeFMUstate.)
            let named = if let Op::Serialize(..) = op { "fmi2Serialize".to_string() } else { call.name(Version::Fmi2) };
            ensure!(line.contains(&named), "{op:?}: the log line does not name {named}: {line}");
            if !legal {
                ensure!(line.contains("is not allowed in"), "{op:?}: {line}");
            }
            bump(if legal { &self.stats.refused_args } else { &self.stats.refused_phase });
            let (before, after) = (before.expect("taken"), self.state_bytes()?);
            if after != before {
                let (before, after) = (Self::semantic(&before)?, Self::semantic(&after)?);
                ensure!(
                    after == before,
                    "{op:?} was refused but changed the instance ({line}):\n{before:?}\n{after:?}"
                );
            }
            let slots_after: Vec<fmi2FMUstate> = self.slots.iter().map(|s| s.0).collect();
            ensure!(slots_after == slots_before, "{op:?} was refused but changed an FMU state pointer");
        }
        if self.check_every_call {
            self.check_state()?;
        }
        Ok(())
    }

    /// Makes the call; reads back what it returned and checks it.
    fn execute(&mut self, op: &Op) -> Checked<fmi2Status> {
        let c = self.c;
        let m = &self.model;
        let status = unsafe {
            match op {
                Op::SetDebugLogging(on, cats) => {
                    let list = match cats {
                        Cats::All => vec![],
                        Cats::Some => vec![c"logEvents".as_ptr(), c"logStatusError".as_ptr()],
                        Cats::Invalid => vec![c"logEvents".as_ptr(), c"logEverything".as_ptr()],
                    };
                    fmi2SetDebugLogging(
                        c,
                        c_int::from(*on),
                        list.len(),
                        if list.is_empty() { null() } else { list.as_ptr() },
                    )
                }
                Op::Setup(start, stop) => {
                    fmi2SetupExperiment(c, 0, 0.0, *start, c_int::from(stop.is_some()), stop.unwrap_or(0.0))
                }
                Op::Enter => fmi2EnterInitializationMode(c),
                Op::Exit => fmi2ExitInitializationMode(c),
                Op::Terminate => fmi2Terminate(c),
                Op::Reset => fmi2Reset(c),
                Op::GetReal(vars, null_values) => {
                    let vrs: Vec<u32> = vars.iter().map(|v| v.vr()).collect();
                    let mut out = vec![f64::NAN; vrs.len()];
                    let p = if *null_values { null_mut() } else { out.as_mut_ptr() };
                    let s = fmi2GetReal(c, vrs.as_ptr(), vrs.len(), p);
                    if s == OK {
                        check_read(m, &vrs, &out.iter().map(|x| Value::Real(*x)).collect::<Vec<_>>())?;
                    }
                    s
                }
                Op::GetInteger(vars) => {
                    let vrs: Vec<u32> = vars.iter().map(|v| v.vr()).collect();
                    let mut out = vec![i32::MIN; vrs.len()];
                    let s = fmi2GetInteger(c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr());
                    if s == OK {
                        check_read(m, &vrs, &out.iter().map(|x| Value::Integer(*x)).collect::<Vec<_>>())?;
                    }
                    s
                }
                Op::GetBoolean(vars) => {
                    let vrs: Vec<u32> = vars.iter().map(|v| v.vr()).collect();
                    let mut out = vec![-1; vrs.len()];
                    let s = fmi2GetBoolean(c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr());
                    if s == OK {
                        ensure!(out.iter().all(|b| *b == 0 || *b == 1), "fmi2GetBoolean wrote {out:?}");
                        check_read(m, &vrs, &out.iter().map(|x| Value::Boolean(*x != 0)).collect::<Vec<_>>())?;
                    }
                    s
                }
                Op::GetString(v) => {
                    let vr = v.map(Var::vr).unwrap_or(0);
                    let mut out: fmi2String = null();
                    fmi2GetString(c, &vr, usize::from(v.is_some()), &mut out)
                }
                Op::SetString(v) => {
                    let vr = v.map(Var::vr).unwrap_or(0);
                    fmi2SetString(c, &vr, usize::from(v.is_some()), &c"text".as_ptr())
                }
                Op::SetReal(pairs) => {
                    let (vrs, xs): (Vec<u32>, Vec<f64>) = pairs.iter().map(|(v, x)| (v.vr(), *x)).unzip();
                    fmi2SetReal(c, vrs.as_ptr(), vrs.len(), xs.as_ptr())
                }
                Op::SetInteger(pairs) => {
                    let (vrs, xs): (Vec<u32>, Vec<i32>) = pairs.iter().map(|(v, x)| (v.vr(), *x)).unzip();
                    fmi2SetInteger(c, vrs.as_ptr(), vrs.len(), xs.as_ptr())
                }
                Op::SetBoolean(pairs) => {
                    let (vrs, xs): (Vec<u32>, Vec<c_int>) =
                        pairs.iter().map(|(v, x)| (v.vr(), c_int::from(*x))).unzip();
                    fmi2SetBoolean(c, vrs.as_ptr(), vrs.len(), xs.as_ptr())
                }
                Op::SetNullValues(v) => fmi2SetReal(c, &v.vr(), 1, null()),
                Op::GetState(s) => fmi2GetFMUstate(c, &mut self.slots[*s].0),
                Op::SetState(s) => fmi2SetFMUstate(c, self.slots[*s].0),
                Op::FreeState(s) => fmi2FreeFMUstate(c, &mut self.slots[*s].0),
                Op::Serialize(s, short) => {
                    let state = self.slots[*s].0;
                    let mut size = 0usize;
                    let sized = fmi2SerializedFMUstateSize(c, state, &mut size);
                    if sized != OK {
                        sized
                    } else {
                        let n = if *short { size - 1 } else { size };
                        let mut bytes = vec![0u8; n];
                        let st = fmi2SerializeFMUstate(c, state, bytes.as_mut_ptr() as *mut fmi2Byte, n);
                        if st == OK {
                            let model = self.slots[*s].1.clone().expect("a valid slot");
                            self.blobs.push((bytes, model));
                            if self.blobs.len() > 6 {
                                self.blobs.remove(0);
                            }
                        }
                        st
                    }
                }
                Op::Deserialize(s, blob) => {
                    let bytes = self.blob_bytes(blob);
                    let p = if bytes.is_empty() { null() } else { bytes.as_ptr() };
                    fmi2DeSerializeFMUstate(c, p as *const fmi2Byte, bytes.len(), &mut self.slots[*s].0)
                }
                Op::DirectionalDerivative(unknowns, knowns) => {
                    let u: Vec<u32> = unknowns.iter().map(|v| v.vr()).collect();
                    let k: Vec<u32> = knowns.iter().map(|v| v.vr()).collect();
                    let seed = vec![1.0; k.len()];
                    let mut out = vec![f64::NAN; u.len()];
                    fmi2GetDirectionalDerivative(
                        c,
                        u.as_ptr(),
                        u.len(),
                        k.as_ptr(),
                        k.len(),
                        seed.as_ptr(),
                        out.as_mut_ptr(),
                    )
                }
                Op::InputDerivatives(triples) => {
                    let vrs: Vec<u32> = triples.iter().map(|(v, _, _)| v.vr()).collect();
                    let orders: Vec<c_int> = triples.iter().map(|(_, o, _)| *o).collect();
                    let rates: Vec<f64> = triples.iter().map(|(_, _, r)| *r).collect();
                    fmi2SetRealInputDerivatives(c, vrs.as_ptr(), vrs.len(), orders.as_ptr(), rates.as_ptr())
                }
                Op::OutputDerivatives => {
                    let (vr, order, mut out) = (by_name("tip.w").unwrap().vr, 1, 0.0);
                    fmi2GetRealOutputDerivatives(c, &vr, 1, &order, &mut out)
                }
                Op::DoStep(t, h) => {
                    bump(&self.stats.steps);
                    fmi2DoStep(c, self.time_of(*t), *h, 1)
                }
                Op::CancelStep => fmi2CancelStep(c),
                Op::Status(f, kind) => match f {
                    0 => {
                        let mut v = -1;
                        let s = fmi2GetStatus(c, *kind, &mut v);
                        ensure!(s != OK || v == OK, "fmi2GetStatus(DoStepStatus) = {v}");
                        s
                    }
                    1 => {
                        let mut t = f64::NAN;
                        let s = fmi2GetRealStatus(c, *kind, &mut t);
                        ensure!(s != OK || on_time(t, m.time), "fmi2LastSuccessfulTime {t}, model {}", m.time);
                        s
                    }
                    2 => fmi2GetIntegerStatus(c, *kind, &mut 0),
                    3 => {
                        let mut b = -1;
                        let s = fmi2GetBooleanStatus(c, *kind, &mut b);
                        let terminated = c_int::from(m.phase == Phase::Terminated);
                        ensure!(s != OK || b == terminated, "fmi2Terminated = {b} in {:?}", m.phase);
                        s
                    }
                    _ => fmi2GetStringStatus(c, *kind, &mut null()),
                },
            }
        };
        Ok(status)
    }

    /// The model after a successful call.
    fn apply(&mut self, op: &Op) -> Checked {
        let m = &mut self.model;
        match op {
            Op::Setup(start, _) => m.start = *start,
            Op::Enter => m.phase = Phase::Initialization,
            Op::Exit => {
                m.phase = Phase::StepComplete;
                m.time = m.start;
                bump(&self.stats.reached_step_mode);
            }
            Op::Terminate => m.phase = Phase::Terminated,
            Op::Reset => *m = Model::fresh(),
            Op::SetReal(pairs) => pairs.iter().for_each(|(v, x)| m.values[v.vr() as usize] = Some(Value::Real(*x))),
            Op::SetInteger(pairs) => {
                pairs.iter().for_each(|(v, x)| m.values[v.vr() as usize] = Some(Value::Integer(*x)))
            }
            Op::SetBoolean(pairs) => {
                pairs.iter().for_each(|(v, x)| m.values[v.vr() as usize] = Some(Value::Boolean(*x)))
            }
            Op::InputDerivatives(triples) => triples.iter().for_each(|(v, _, r)| m.rates[v.vr() as usize] = *r),
            Op::DoStep(t, h) => {
                let t = match t {
                    Time::Now => m.time,
                    Time::Off(dt) => m.time + dt,
                    Time::Bad(x) => *x,
                };
                m.time = t + h;
                if m.rates.iter().any(|r| *r != 0.0) {
                    // First-order hold: the inputs end the step at value + rate h.
                    for (vr, (value, rate)) in m.values.iter_mut().zip(&m.rates).enumerate() {
                        if let (true, Some(Value::Real(x))) = (is_input(vr as u32), value) {
                            *x += rate * h;
                        }
                    }
                    m.rates.iter_mut().for_each(|r| *r = 0.0);
                }
            }
            Op::GetState(s) => {
                ensure!(!self.slots[*s].0.is_null(), "fmi2GetFMUstate returned NULL");
                self.slots[*s].1 = Some(self.model.clone());
            }
            Op::SetState(s) => self.model = self.slots[*s].1.clone().expect("valid slot"),
            Op::FreeState(s) => {
                ensure!(self.slots[*s].0.is_null(), "fmi2FreeFMUstate left the pointer set");
                self.slots[*s].1 = None;
            }
            Op::Deserialize(s, Blob::Saved(i)) => {
                ensure!(!self.slots[*s].0.is_null(), "fmi2DeSerializeFMUstate returned NULL");
                self.slots[*s].1 = Some(self.blobs[i % self.blobs.len()].1.clone());
            }
            _ => {}
        }
        Ok(())
    }

    /// Frees the states and the instance.
    fn finish(mut self) -> Checked {
        self.check_state()?;
        for (state, _) in self.slots.iter_mut() {
            ensure!(unsafe { fmi2FreeFMUstate(self.c, state) } == OK, "freeing a state at the end failed");
        }
        ensure!(unsafe { fmi2FreeFMUstate(self.c, &mut self.scratch) } == OK, "freeing the scratch state failed");
        unsafe { fmi2FreeInstance(self.c) };
        self.c = null_mut();
        Ok(())
    }
}

impl Drop for Harness<'_> {
    fn drop(&mut self) {
        if !self.c.is_null() {
            for (state, _) in self.slots.iter_mut() {
                unsafe { fmi2FreeFMUstate(self.c, state) };
            }
            unsafe { fmi2FreeFMUstate(self.c, &mut self.scratch) };
            unsafe { fmi2FreeInstance(self.c) };
        }
    }
}

fn last_error() -> String {
    LAST_ERROR.lock().unwrap_or_else(|e| e.into_inner()).clone()
}

/// Values read from parameters and inputs are the model's.
fn check_read(m: &Model, vrs: &[u32], got: &[Value]) -> Checked {
    for (vr, value) in vrs.iter().zip(got) {
        match role(*vr) {
            Some(Role::Parameter { .. } | Role::Input(_)) => {
                let expected = &m.values[*vr as usize];
                ensure!(
                    *expected == Some(value.clone()),
                    "{} read {value:?}, model {expected:?}",
                    by_vr(*vr).unwrap().name
                );
            }
            _ => {
                if let Value::Real(x) = value {
                    ensure!(!x.is_nan(), "{} read NaN", by_vr(*vr).unwrap().name);
                }
            }
        }
    }
    Ok(())
}

fn env_number(name: &str, default: u64) -> u64 {
    match std::env::var(name) {
        Ok(v) => v.trim().replace('_', "").parse().unwrap_or_else(|_| panic!("{name}={v:?} is not a number")),
        Err(_) => default,
    }
}

#[test]
fn random_call_sequences_follow_the_state_machine() {
    let cases = env_number("TAILBOOM_FUZZ_CASES", 10_000) as u32;
    let seed = env_number("TAILBOOM_FUZZ_SEED", 0x7a11_b00d);
    // Full-state comparison after every call, or (long runs) only after
    // refusals and at the end of each sequence.
    let check_every_call = env_number("TAILBOOM_FUZZ_CHECK_EVERY_CALL", 1) != 0;
    // XorShift: ChaCha's cost dominates a debug build; this is a fuzzer.
    let mut seed_bytes = [0u8; 16];
    seed_bytes[..8].copy_from_slice(&seed.to_le_bytes());
    seed_bytes[8..].copy_from_slice(&(!seed).to_le_bytes());
    let config = Config {
        cases,
        failure_persistence: None,
        rng_algorithm: RngAlgorithm::XorShift,
        max_shrink_iters: 4096,
        ..Config::default()
    };
    let mut runner = TestRunner::new_with_rng(config, TestRng::from_seed(RngAlgorithm::XorShift, &seed_bytes));
    let stats = Stats::default();
    let started = Instant::now();
    let result = runner.run(&prop::collection::vec(op(), 0..=40), |ops| {
        bump(&stats.sequences);
        let mut harness = Harness::new(&stats, check_every_call);
        for (i, op) in ops.iter().enumerate() {
            harness.run(op).map_err(|e| TestCaseError::fail(format!("call {i}: {e}")))?;
        }
        harness.finish()
    });
    let elapsed = started.elapsed().as_secs_f64();
    eprintln!(
        "fuzz_calls: {cases} sequences (seed {seed:#x}), {} runs incl. shrinking, {} calls ({} OK, {} refused for the phase, \
         {} refused for the arguments), {} fmi2DoStep calls, {} entered step mode, {elapsed:.1} s",
        stats.sequences.get(),
        stats.calls.get(),
        stats.ok.get(),
        stats.refused_phase.get(),
        stats.refused_args.get(),
        stats.steps.get(),
        stats.reached_step_mode.get(),
    );
    if let Err(e) = result {
        panic!("{e}");
    }
    assert!(stats.reached_step_mode.get() > u64::from(cases) / 4, "too few sequences reach step mode to be useful");
    assert!(stats.refused_phase.get() > 0 && stats.refused_args.get() > 0 && stats.ok.get() > 0);
}
