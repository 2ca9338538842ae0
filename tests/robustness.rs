//! Robustness of the *packed* FMU: `target/fmu/TailBoom.fmu` is unpacked,
//! its `binaries/linux64/TailBoom.so` loaded with libloading, and every probe
//! — hostile or broken calls a master could make — runs in a child process
//! of its own (this test binary, re-executed with `TAILBOOM_PROBE=<name>`),
//! so that a crash, an abort or a hang is a failure that names the probe.
//!
//! Probes: NULL callbacks / logger / instance name / GUID, a format-string
//! instance name, a wrong GUID, Model Exchange; every fmi2 function in every
//! phase where `Call::allowed` says it is illegal; unknown and mistyped value
//! references; NULL arrays with n > 0 (and n == 0); NaN, ±Inf and ±1e308
//! inputs and parameters; h <= 0 and wrong communication points; parameters
//! out of range; FMU state bytes that are random, truncated, empty, all 0xff,
//! of another version, corrupted or inconsistent; freeing a NULL instance;
//! freeing an FMU state twice; calls after fmi2Terminate and after an error;
//! `modes.file` naming garbage, an empty file, deep nesting, a number out of
//! range, another version, a directory and /dev/zero.
//! Each must give the status FMI prescribes and, for a refusal, a log line.

use fmi::fmi2::CallbackFunctions;
use libloading::Library;
use log::{Level, LevelFilter};
use std::collections::HashMap;
use std::ffi::{c_char, c_int, CString};
use std::path::{Path, PathBuf};
use std::ptr::{null, null_mut};
use std::sync::OnceLock;
use std::time::Instant;
use tailboom::fmi::abi::{fmi2Byte, fmi2CallbackFunctions, fmi2Component, fmi2FMUstate, fmi2Status, fmi2String};
use tailboom::fmi::calls::{Call, Version};
use tailboom::fmi::instance::Phase;
use tailboom::physics::simulation::STATES;

const OK: fmi2Status = 0;
const ERROR: fmi2Status = 3;
const TEST_NAME: &str = "packed_fmu_survives_every_probe";

mod common;
use common::children::{self, DIR_ENV, PROBE_ENV};

// =================================================================== parent

#[test]
fn packed_fmu_survives_every_probe() {
    if let Ok(name) = std::env::var(PROBE_ENV) {
        child(&name);
        return;
    }
    let entries = [("binaries/linux64/TailBoom.so", "TailBoom.so"), ("modelDescription.xml", "modelDescription.xml")];
    let dir = common::unpack(&common::packed_fmu(), "robustness", &entries);
    let probes = probes();
    let names: Vec<String> = probes.iter().map(|p| p.name.clone()).collect();
    drop(probes);
    let mut unique = names.clone();
    unique.sort();
    unique.dedup();
    assert_eq!(unique.len(), names.len(), "probe names must be unique");

    let started = Instant::now();
    let failures = children::run(TEST_NAME, &names, &dir);
    let illegal = names.iter().filter(|n| n.starts_with("illegal/")).count();
    println!(
        "robustness: {} probes ({illegal} illegal-phase calls) on {}, {} failed, {:.1} s",
        names.len(),
        dir.join("TailBoom.so").display(),
        failures.len(),
        started.elapsed().as_secs_f64()
    );
    let _ = std::fs::remove_dir_all(&dir);
    assert!(failures.is_empty(), "{} of {} probes failed:\n{}", failures.len(), names.len(), failures.join("\n"));
}

/// The value of `name="..."` in the first element that has it.
fn attribute(text: &str, name: &str) -> Option<String> {
    let key = format!(" {name}=\"");
    let start = text.find(&key)? + key.len();
    let end = text[start..].find('"')? + start;
    Some(text[start..end].to_string())
}

// ==================================================================== child

use common::log_lines::{LINES, RECORDER};

fn child(name: &str) {
    log::set_logger(&RECORDER).expect("one logger");
    log::set_max_level(LevelFilter::Trace);
    let dir = PathBuf::from(std::env::var(DIR_ENV).expect("the unpacked FMU's directory"));
    let ctx = Ctx::load(&dir);
    let probes = probes();
    let probe = probes.iter().find(|p| p.name == name).unwrap_or_else(|| panic!("no probe {name}"));
    match (probe.run)(&ctx) {
        Ok(()) => println!("PROBE PASSED {name}"),
        Err(why) => {
            println!("PROBE FAILED {name}: {why}");
            let lines = LINES.lock().unwrap_or_else(|e| e.into_inner());
            for (target, level, message) in lines.iter().rev().take(5) {
                println!("  logged [{target}] {level}: {message}");
            }
            std::process::exit(1);
        }
    }
}

use common::fmi_api::Api;

/// The loaded FMU: its functions, GUID and value references (from its own
/// modelDescription.xml, not from the sources).
struct Ctx {
    api: Api,
    guid: CString,
    vrs: HashMap<String, u32>,
}

impl Ctx {
    fn load(dir: &Path) -> Ctx {
        static LIB: OnceLock<Library> = OnceLock::new();
        // SAFETY: loading the FMU runs no initialisers that need arguments.
        let lib = LIB.get_or_init(|| unsafe { Library::new(dir.join("TailBoom.so")) }.expect("loading TailBoom.so"));
        let description = std::fs::read_to_string(dir.join("modelDescription.xml")).unwrap();
        let guid = CString::new(attribute(&description, "guid").unwrap()).unwrap();
        let mut vrs = HashMap::new();
        for element in description.split("<ScalarVariable").skip(1) {
            let head = &element[..element.find('>').unwrap()];
            let name = attribute(head, "name").unwrap().replace("&quot;", "\"");
            vrs.insert(name, attribute(head, "valueReference").unwrap().parse().unwrap());
        }
        Ctx { api: Api::load(lib), guid, vrs }
    }

    fn vr(&self, name: &str) -> u32 {
        *self.vrs.get(name).unwrap_or_else(|| panic!("the packed FMU has no variable {name}"))
    }

    /// Callbacks with the fmi crate's C logger (forwarding to `log`), leaked.
    fn callbacks(&self) -> *const fmi2CallbackFunctions {
        let cb: &'static CallbackFunctions = Box::leak(Box::new(CallbackFunctions::default()));
        cb as *const CallbackFunctions as *const fmi2CallbackFunctions
    }

    fn instantiate(
        &self,
        name: *const c_char,
        kind: c_int,
        guid: *const c_char,
        cb: *const fmi2CallbackFunctions,
    ) -> fmi2Component {
        unsafe { (self.api.fmi2Instantiate)(name, kind, guid, c"file:///nowhere".as_ptr(), cb, 0, 0) }
    }

    /// A Co-Simulation instance called `name`.
    fn instance(&self, name: &str) -> Result<Inst<'_>, String> {
        let cname = CString::new(name).unwrap();
        let c = self.instantiate(cname.as_ptr(), 1, self.guid.as_ptr(), self.callbacks());
        check(!c.is_null(), format!("fmi2Instantiate({name}) returned NULL: {:?}", lines(name)))?;
        Ok(Inst { ctx: self, c, name: name.to_string() })
    }
}

fn lines(name: &str) -> Vec<(Level, String)> {
    let all = LINES.lock().unwrap_or_else(|e| e.into_inner());
    all.iter().filter(|(t, _, _)| t == name).map(|(_, l, m)| (*l, m.clone())).collect()
}

type Probed = Result<(), String>;

/// A call on an instance, returning its status.
type CallFn = fn(&Inst) -> fmi2Status;

fn check(ok: bool, why: impl Into<String>) -> Probed {
    if ok {
        Ok(())
    } else {
        Err(why.into())
    }
}

/// An error line from instance `name` containing every needle.
fn logged(name: &str, needles: &[&str]) -> Probed {
    let found = lines(name);
    let hit = found.iter().any(|(l, m)| *l == Level::Error && needles.iter().all(|n| m.contains(n)));
    check(hit, format!("no error line with {needles:?} from {name:?}; logged {found:?}"))
}

fn status_is(what: &str, got: fmi2Status, expected: fmi2Status) -> Probed {
    check(got == expected, format!("{what}: status {got}, expected {expected}"))
}

/// One instance of the packed FMU, freed on drop.
struct Inst<'a> {
    ctx: &'a Ctx,
    c: fmi2Component,
    name: String,
}

impl Drop for Inst<'_> {
    fn drop(&mut self) {
        unsafe { (self.ctx.api.fmi2FreeInstance)(self.c) }
    }
}

impl Inst<'_> {
    fn api(&self) -> &Api {
        &self.ctx.api
    }

    fn vr(&self, name: &str) -> u32 {
        self.ctx.vr(name)
    }

    /// Expects `status` to be fmi2Error with a log line containing `needles`.
    fn refused(&self, what: &str, status: fmi2Status, needles: &[&str]) -> Probed {
        status_is(what, status, ERROR)?;
        logged(&self.name, needles)
    }

    fn ok(&self, what: &str, status: fmi2Status) -> Probed {
        let last: Vec<_> = lines(&self.name).into_iter().rev().take(3).collect();
        check(status == OK, format!("{what}: status {status}, expected fmi2OK; last logged {last:?}"))
    }

    fn setup(&self, start: f64) -> fmi2Status {
        unsafe { (self.api().fmi2SetupExperiment)(self.c, 0, 0.0, start, 0, 0.0) }
    }

    fn enter(&self) -> fmi2Status {
        unsafe { (self.api().fmi2EnterInitializationMode)(self.c) }
    }

    fn exit(&self) -> fmi2Status {
        unsafe { (self.api().fmi2ExitInitializationMode)(self.c) }
    }

    fn terminate(&self) -> fmi2Status {
        unsafe { (self.api().fmi2Terminate)(self.c) }
    }

    fn reset(&self) -> fmi2Status {
        unsafe { (self.api().fmi2Reset)(self.c) }
    }

    fn step(&self, t: f64, h: f64) -> fmi2Status {
        unsafe { (self.api().fmi2DoStep)(self.c, t, h, 1) }
    }

    fn init(&self) -> Probed {
        self.ok("fmi2SetupExperiment", self.setup(0.0))?;
        self.ok("fmi2EnterInitializationMode", self.enter())?;
        self.ok("fmi2ExitInitializationMode", self.exit())
    }

    fn set_real(&self, name: &str, x: f64) -> fmi2Status {
        unsafe { (self.api().fmi2SetReal)(self.c, &self.vr(name), 1, &x) }
    }

    fn set_int(&self, name: &str, x: i32) -> fmi2Status {
        unsafe { (self.api().fmi2SetInteger)(self.c, &self.vr(name), 1, &x) }
    }

    fn get_real(&self, name: &str) -> (fmi2Status, f64) {
        let mut x = f64::NAN;
        let s = unsafe { (self.api().fmi2GetReal)(self.c, &self.vr(name), 1, &mut x) };
        (s, x)
    }

    fn real(&self, name: &str) -> Result<f64, String> {
        let (s, x) = self.get_real(name);
        self.ok(&format!("fmi2GetReal({name})"), s)?;
        Ok(x)
    }

    fn time(&self) -> Result<f64, String> {
        let mut t = f64::NAN;
        self.ok("fmi2GetRealStatus", unsafe { (self.api().fmi2GetRealStatus)(self.c, 2, &mut t) })?;
        Ok(t)
    }

    fn get_state(&self) -> Result<fmi2FMUstate, String> {
        let mut s = null_mut();
        self.ok("fmi2GetFMUstate", unsafe { (self.api().fmi2GetFMUstate)(self.c, &mut s) })?;
        check(!s.is_null(), "fmi2GetFMUstate gave NULL")?;
        Ok(s)
    }

    fn free_state(&self, mut s: fmi2FMUstate) -> Probed {
        self.ok("fmi2FreeFMUstate", unsafe { (self.api().fmi2FreeFMUstate)(self.c, &mut s) })?;
        check(s.is_null(), "fmi2FreeFMUstate left the pointer set")
    }

    fn serialize(&self, s: fmi2FMUstate) -> Result<Vec<u8>, String> {
        let mut size = 0;
        self.ok("fmi2SerializedFMUstateSize", unsafe {
            (self.api().fmi2SerializedFMUstateSize)(self.c, s, &mut size)
        })?;
        let mut bytes = vec![0u8; size];
        let st = unsafe { (self.api().fmi2SerializeFMUstate)(self.c, s, bytes.as_mut_ptr() as *mut fmi2Byte, size) };
        self.ok("fmi2SerializeFMUstate", st)?;
        Ok(bytes)
    }

    /// The instance's state in bytes: equal bytes, same instance.
    fn state_bytes(&self) -> Result<Vec<u8>, String> {
        let s = self.get_state()?;
        let bytes = self.serialize(s)?;
        self.free_state(s)?;
        Ok(bytes)
    }

    fn deserialize(&self, bytes: *const u8, size: usize, slot: &mut fmi2FMUstate) -> fmi2Status {
        unsafe { (self.api().fmi2DeSerializeFMUstate)(self.c, bytes as *const fmi2Byte, size, slot) }
    }

    /// Brings a fresh instance to `phase` (in step mode after one step of 1 ms).
    fn to_phase(&self, phase: Phase) -> Probed {
        if phase == Phase::Instantiated {
            return Ok(());
        }
        self.ok("setup", self.setup(0.0))?;
        self.ok("enter", self.enter())?;
        if phase == Phase::Initialization {
            return Ok(());
        }
        self.ok("exit", self.exit())?;
        self.ok("step", self.step(0.0, 1e-3))?;
        if phase == Phase::StepComplete {
            return Ok(());
        }
        self.ok("terminate", self.terminate())
    }

    /// Outputs are finite with fmi2OK, or refused with a log line.
    fn outputs_finite_or_refused(&self) -> Probed {
        for out in
            ["tip.w", "tip.w_dot", "tip.w_ddot", "root.M", "root.Q", "root.strain", "q[1]", "w[20]", "f[1]", "EI", "t0"]
        {
            match self.get_real(out) {
                (OK, x) => check(x.is_finite(), format!("{out} = {x} with fmi2OK"))?,
                (s, _) => self.refused(&format!("fmi2GetReal({out})"), s, &["fmi2GetReal", out])?,
            }
        }
        Ok(())
    }
}

// =================================================================== probes

struct Probe {
    name: String,
    run: Box<dyn Fn(&Ctx) -> Probed>,
}

fn probe(name: impl Into<String>, run: impl Fn(&Ctx) -> Probed + 'static) -> Probe {
    Probe { name: name.into(), run: Box::new(run) }
}

/// Every Call, with the C functions that go through it. The match makes a
/// new Call variant a compile error here until it is probed.
fn c_functions(call: Call) -> &'static [&'static str] {
    use Call::*;
    match call {
        SetDebugLogging => &["fmi2SetDebugLogging"],
        SetupExperiment => &["fmi2SetupExperiment"],
        EnterInitializationMode => &["fmi2EnterInitializationMode"],
        ExitInitializationMode => &["fmi2ExitInitializationMode"],
        Terminate => &["fmi2Terminate"],
        Reset => &["fmi2Reset"],
        FreeInstance => &["fmi2FreeInstance"],
        GetReal => &["fmi2GetReal"],
        GetInteger => &["fmi2GetInteger"],
        GetBoolean => &["fmi2GetBoolean"],
        GetString => &["fmi2GetString"],
        SetReal => &["fmi2SetReal"],
        SetInteger => &["fmi2SetInteger"],
        SetBoolean => &["fmi2SetBoolean"],
        SetString => &["fmi2SetString"],
        GetFmuState => &["fmi2GetFMUstate"],
        SetFmuState => &["fmi2SetFMUstate"],
        FreeFmuState => &["fmi2FreeFMUstate"],
        SerializedFmuStateSize => &["fmi2SerializedFMUstateSize"],
        SerializeFmuState => &["fmi2SerializeFMUstate"],
        DeserializeFmuState => &["fmi2DeSerializeFMUstate"],
        GetDirectionalDerivative => &["fmi2GetDirectionalDerivative"],
        SetRealInputDerivatives => &["fmi2SetRealInputDerivatives"],
        GetRealOutputDerivatives => &["fmi2GetRealOutputDerivatives"],
        DoStep => &["fmi2DoStep"],
        CancelStep => &["fmi2CancelStep"],
        GetStatus => &["fmi2GetStatus"],
        GetRealStatus => &["fmi2GetRealStatus"],
        GetIntegerStatus => &["fmi2GetIntegerStatus"],
        GetBooleanStatus => &["fmi2GetBooleanStatus"],
        GetStringStatus => &["fmi2GetStringStatus"],
        EnterEventMode => &["fmi2EnterEventMode"],
        NewDiscreteStates => &["fmi2NewDiscreteStates"],
        EnterContinuousTimeMode => &["fmi2EnterContinuousTimeMode"],
        CompletedIntegratorStep => &["fmi2CompletedIntegratorStep"],
        SetTime => &["fmi2SetTime"],
        SetContinuousStates => &["fmi2SetContinuousStates"],
        GetDerivatives => &["fmi2GetDerivatives"],
        GetEventIndicators => &["fmi2GetEventIndicators"],
        GetContinuousStates => &["fmi2GetContinuousStates"],
        GetNominalsOfContinuousStates => &["fmi2GetNominalsOfContinuousStates"],
        // FMI 3.0 only (tests/fmi3_abi.rs probes them)
        GetAdjointDerivative
        | GetNumberOfContinuousStates
        | GetNumberOfEventIndicators
        | EnterStepMode
        | EnterConfigurationMode
        | ExitConfigurationMode
        | EvaluateDiscreteStates
        | GetVariableDependencies
        | Clocks => &[],
    }
}

/// The phases a master can bring an instance to (Fatal needs an internal failure).
const PHASES: [Phase; 4] = [Phase::Instantiated, Phase::Initialization, Phase::StepComplete, Phase::Terminated];

/// Calls C function `f` with arguments that would be fine in a legal phase.
fn invoke(inst: &Inst, f: &str, time: f64) -> fmi2Status {
    let (api, c) = (inst.api(), inst.c);
    let (f_z, tip_w, n_modes, rotor) = (inst.vr("F_z"), inst.vr("tip.w"), inst.vr("nModes"), inst.vr("rotor.enabled"));
    let (mut x, mut i, mut s): (f64, c_int, fmi2String) = (0.0, 0, null());
    let mut state: fmi2FMUstate = null_mut();
    unsafe {
        match f {
            "fmi2SetDebugLogging" => (api.fmi2SetDebugLogging)(c, 1, 0, null()),
            "fmi2SetupExperiment" => (api.fmi2SetupExperiment)(c, 0, 0.0, time, 0, 0.0),
            "fmi2EnterInitializationMode" => (api.fmi2EnterInitializationMode)(c),
            "fmi2ExitInitializationMode" => (api.fmi2ExitInitializationMode)(c),
            "fmi2Terminate" => (api.fmi2Terminate)(c),
            "fmi2Reset" => (api.fmi2Reset)(c),
            "fmi2GetReal" => (api.fmi2GetReal)(c, &f_z, 1, &mut x),
            "fmi2GetInteger" => (api.fmi2GetInteger)(c, &n_modes, 1, &mut i),
            "fmi2GetBoolean" => (api.fmi2GetBoolean)(c, &rotor, 1, &mut i),
            "fmi2GetString" => (api.fmi2GetString)(c, null(), 0, &mut s),
            "fmi2SetReal" => (api.fmi2SetReal)(c, &f_z, 1, &100.0),
            "fmi2SetInteger" => (api.fmi2SetInteger)(c, &n_modes, 1, &4),
            "fmi2SetBoolean" => (api.fmi2SetBoolean)(c, &rotor, 1, &1),
            "fmi2SetString" => (api.fmi2SetString)(c, null(), 0, null()),
            "fmi2GetFMUstate" => (api.fmi2GetFMUstate)(c, &mut state),
            "fmi2SetFMUstate" => (api.fmi2SetFMUstate)(c, null_mut()),
            "fmi2FreeFMUstate" => (api.fmi2FreeFMUstate)(c, &mut state),
            "fmi2SerializedFMUstateSize" => (api.fmi2SerializedFMUstateSize)(c, null_mut(), &mut 0),
            "fmi2SerializeFMUstate" => (api.fmi2SerializeFMUstate)(c, null_mut(), null_mut(), 0),
            "fmi2DeSerializeFMUstate" => (api.fmi2DeSerializeFMUstate)(c, null(), 0, &mut state),
            "fmi2GetDirectionalDerivative" => {
                (api.fmi2GetDirectionalDerivative)(c, &inst.vr("root.M"), 1, &f_z, 1, &1.0, &mut x)
            }
            "fmi2SetRealInputDerivatives" => (api.fmi2SetRealInputDerivatives)(c, &f_z, 1, &1, &1.0),
            "fmi2GetRealOutputDerivatives" => (api.fmi2GetRealOutputDerivatives)(c, &tip_w, 1, &1, &mut x),
            "fmi2DoStep" => (api.fmi2DoStep)(c, time, 1e-3, 1),
            "fmi2CancelStep" => (api.fmi2CancelStep)(c),
            "fmi2GetStatus" => (api.fmi2GetStatus)(c, 0, &mut i),
            "fmi2GetRealStatus" => (api.fmi2GetRealStatus)(c, 2, &mut x),
            "fmi2GetIntegerStatus" => (api.fmi2GetIntegerStatus)(c, 0, &mut i),
            "fmi2GetBooleanStatus" => (api.fmi2GetBooleanStatus)(c, 3, &mut i),
            "fmi2GetStringStatus" => (api.fmi2GetStringStatus)(c, 1, &mut s),
            "fmi2EnterEventMode" => (api.fmi2EnterEventMode)(c),
            "fmi2NewDiscreteStates" => {
                let mut info = std::mem::zeroed();
                (api.fmi2NewDiscreteStates)(c, &mut info)
            }
            "fmi2EnterContinuousTimeMode" => (api.fmi2EnterContinuousTimeMode)(c),
            "fmi2CompletedIntegratorStep" => (api.fmi2CompletedIntegratorStep)(c, 1, &mut i, &mut i),
            "fmi2SetTime" => (api.fmi2SetTime)(c, time),
            "fmi2SetContinuousStates" => (api.fmi2SetContinuousStates)(c, [0.0; STATES].as_ptr(), STATES),
            "fmi2GetDerivatives" => (api.fmi2GetDerivatives)(c, [0.0; STATES].as_mut_ptr(), STATES),
            "fmi2GetEventIndicators" => (api.fmi2GetEventIndicators)(c, null_mut(), 0),
            "fmi2GetContinuousStates" => (api.fmi2GetContinuousStates)(c, [0.0; STATES].as_mut_ptr(), STATES),
            "fmi2GetNominalsOfContinuousStates" => {
                (api.fmi2GetNominalsOfContinuousStates)(c, [0.0; STATES].as_mut_ptr(), STATES)
            }
            other => panic!("no invocation for {other}"),
        }
    }
}

fn illegal_call(ctx: &Ctx, call: Call, f: &'static str, phase: Phase) -> Probed {
    let inst = ctx.instance(&format!("illegal-{f}-{phase:?}"))?;
    inst.to_phase(phase)?;
    let time = if matches!(phase, Phase::StepComplete | Phase::Terminated) { 1e-3 } else { 0.0 };
    let before = inst.state_bytes()?;
    let status = invoke(&inst, f, time);
    inst.refused(f, status, &[&format!("{} is not allowed in {}", call.name(Version::Fmi2), phase.name())])?;
    check(inst.state_bytes()? == before, format!("{f} in {} was refused but changed the instance", phase.name()))?;
    // The instance carries on: to step mode (again) and one more step.
    if phase == Phase::Terminated {
        inst.ok("fmi2Reset", inst.reset())?;
        inst.init()?;
        inst.ok("fmi2DoStep", inst.step(0.0, 1e-3))
    } else {
        inst.to_phase_from(phase)?;
        inst.ok("fmi2DoStep", inst.step(inst.time()?, 1e-3))
    }
}

impl Inst<'_> {
    /// From `phase` on to step mode.
    fn to_phase_from(&self, phase: Phase) -> Probed {
        if phase == Phase::Instantiated {
            self.ok("setup", self.setup(0.0))?;
            self.ok("enter", self.enter())?;
        }
        if phase != Phase::StepComplete {
            self.ok("exit", self.exit())?;
        }
        Ok(())
    }
}

fn probes() -> Vec<Probe> {
    let mut p = Vec::new();
    instantiate_probes(&mut p);
    // Every fmi2 function in every phase where the state machine forbids it.
    for call in Call::ALL {
        for phase in PHASES {
            if !call.allowed().contains(&phase) {
                for f in c_functions(call) {
                    p.push(probe(format!("illegal/{f}/{}", phase.name()), move |ctx| {
                        illegal_call(ctx, call, f, phase)
                    }));
                }
            }
        }
    }
    vr_probes(&mut p);
    null_array_probes(&mut p);
    value_probes(&mut p);
    step_probes(&mut p);
    parameter_probes(&mut p);
    state_probes(&mut p);
    sequence_probes(&mut p);
    p
}

fn instantiate_probes(p: &mut Vec<Probe>) {
    p.push(probe("instantiate/null-callbacks", |ctx| {
        let c = ctx.instantiate(c"null-callbacks".as_ptr(), 1, ctx.guid.as_ptr(), null());
        check(c.is_null(), "instantiated without callbacks")
    }));
    p.push(probe("instantiate/null-logger", |ctx| {
        let cb = CallbackFunctions { logger: None, ..CallbackFunctions::default() };
        let cb = &cb as *const CallbackFunctions as *const fmi2CallbackFunctions;
        check(
            ctx.instantiate(c"null-logger".as_ptr(), 1, ctx.guid.as_ptr(), cb).is_null(),
            "instantiated without a logger",
        )?;
        check(ctx.instantiate(null(), 0, null(), cb).is_null(), "instantiated with nothing valid")
    }));
    p.push(probe("instantiate/null-name", |ctx| {
        let c = ctx.instantiate(null(), 1, ctx.guid.as_ptr(), ctx.callbacks());
        check(c.is_null(), "instantiated without a name")?;
        logged("", &["fmi2Instantiate", "instanceName is NULL"])
    }));
    for name in ["%s%n", "%s%s%s%s%n%n%n%p%x", "%9999999d"] {
        p.push(probe(format!("instantiate/format-string-name/{name}"), move |ctx| {
            let inst = ctx.instance(name)?;
            inst.refused("fmi2DoStep", inst.step(0.0, 1e-3), &["fmi2DoStep is not allowed in instantiated"])?;
            inst.init()?;
            inst.ok("fmi2DoStep", inst.step(0.0, 1e-3))
        }));
    }
    p.push(probe("instantiate/long-name", |ctx| {
        let inst = ctx.instance(&"n".repeat(1 << 16))?;
        inst.refused("fmi2DoStep", inst.step(0.0, 1e-3), &["fmi2DoStep"])
    }));
    p.push(probe("instantiate/invalid-utf8-name", |ctx| {
        let c = ctx.instantiate(c"bad\xff\xfename".as_ptr(), 1, ctx.guid.as_ptr(), ctx.callbacks());
        check(!c.is_null(), "refused a non-UTF-8 name")?;
        let status = unsafe { (ctx.api.fmi2DoStep)(c, 0.0, 1e-3, 1) };
        unsafe { (ctx.api.fmi2FreeInstance)(c) };
        status_is("fmi2DoStep", status, ERROR)?;
        logged("bad\u{fffd}\u{fffd}name", &["fmi2DoStep"])
    }));
    p.push(probe("instantiate/wrong-guid", |ctx| {
        let bad = "{12345678-9abc-def0-1234-56789abcdef0}";
        let guid = CString::new(bad).unwrap();
        check(
            ctx.instantiate(c"wrong-guid".as_ptr(), 1, guid.as_ptr(), ctx.callbacks()).is_null(),
            "wrong GUID accepted",
        )?;
        logged("wrong-guid", &["fmi2Instantiate", "fmuGUID", bad])
    }));
    // A packed variant's resources/defaults.json, hostile: each refused by name, nothing crashes.
    let deep = format!("{}{}", "[".repeat(100_000), "]".repeat(100_000));
    let files: [(&str, Vec<u8>, &str); 7] = [
        ("garbage", vec![0xff, 0xfe, 0x00, 0x80], "defaults.json"),
        ("empty", Vec::new(), "defaults.json"),
        ("deep", deep.into_bytes(), "defaults.json"),
        ("huge-number", br#"{"format": "tailboom-defaults", "version": 1e999}"#.to_vec(), "defaults.json"),
        ("other-version", br#"{"format": "tailboom-defaults", "version": 7, "model": "TailBoom", "name": "x", "description": "", "start": {}}"#.to_vec(), "version 7"),
        ("bad-start", br#"{"format": "tailboom-defaults", "version": 1, "model": "TailBoom", "name": "x", "description": "", "start": {"L": -4.0}}"#.to_vec(), "L"),
        ("unknown-model", br#"{"format": "tailboom-defaults", "version": 1, "model": "Rotor", "name": "x", "description": "", "start": {}}"#.to_vec(), "model \"Rotor\""),
    ];
    for (case, bytes, needle) in files {
        p.push(probe(format!("instantiate/defaults/{case}"), move |ctx| {
            let dir = std::env::temp_dir().join(format!("tailboom-defaults-{case}-{}", std::process::id()));
            std::fs::create_dir_all(&dir).unwrap();
            std::fs::write(dir.join("defaults.json"), &bytes).unwrap();
            let uri = CString::new(format!("file://{}", dir.display())).unwrap();
            let name = CString::new(format!("defaults-{case}")).unwrap();
            let guid = c"{12345678-9abc-def0-1234-56789abcdef0}";
            let c = unsafe {
                (ctx.api.fmi2Instantiate)(name.as_ptr(), 1, guid.as_ptr(), uri.as_ptr(), ctx.callbacks(), 0, 0)
            };
            let _ = std::fs::remove_dir_all(&dir);
            check(c.is_null(), "a broken defaults file accepted")?;
            logged(name.to_str().unwrap(), &["fmi2Instantiate", needle])
        }));
    }
    // modes.file naming hostile files: each refused by name, the instance going on with the parametric boom.
    let deep = format!("{}{}", "[".repeat(100_000), "]".repeat(100_000));
    let other = br#"{"format": "tailboom-modes", "version": 2, "name": "x", "source": "", "length": 1,
        "stations": [0, 1], "mass": {"total": 1, "distributed": null, "polar": null, "lumped": []},
        "section": null, "normalisation": "generalised mass", "modes": []}"#;
    let modes_files: [(&str, Option<Vec<u8>>, &str); 7] = [
        ("garbage", Some(vec![0xff, 0xfe, 0x00, 0x80]), "UTF-8"),
        ("empty", Some(Vec::new()), "(the JSON)"),
        ("deep", Some(deep.into_bytes()), "(the JSON)"),
        (
            "huge-number",
            Some(br#"{"format": "tailboom-modes", "version": 1, "length": 1e999}"#.to_vec()),
            "out of range",
        ),
        ("other-version", Some(other.to_vec()), "version = 2"),
        ("directory", None, "not a regular file"),
        ("dev-zero", None, "not a regular file"),
    ];
    for (case, bytes, needle) in modes_files {
        p.push(probe(format!("modes-file/{case}"), move |ctx| {
            let dir = std::env::temp_dir().join(format!("tailboom-modes-{case}-{}", std::process::id()));
            std::fs::create_dir_all(&dir).unwrap();
            let path = match (&bytes, case) {
                (Some(b), _) => {
                    std::fs::write(dir.join("m.json"), b).unwrap();
                    dir.join("m.json")
                }
                (None, "dev-zero") => PathBuf::from("/dev/zero"),
                (None, _) => dir.clone(),
            };
            let inst = ctx.instance(&format!("modes-{case}"))?;
            let name = CString::new(path.to_str().unwrap()).unwrap();
            let vr = inst.vr("modes.file");
            let status = unsafe { (inst.api().fmi2SetString)(inst.c, &vr, 1, &name.as_ptr()) };
            let _ = std::fs::remove_dir_all(&dir);
            inst.refused("fmi2SetString", status, &["modes.file", needle])?;
            inst.init()?;
            inst.ok("fmi2DoStep", inst.step(0.0, 1e-3))
        }));
    }
    for (case, uri) in
        [("remote-host", "file://server/share/x"), ("bad-percent", "file:///%ff%fe"), ("not-a-uri", "resources")]
    {
        p.push(probe(format!("instantiate/resource-uri/{case}"), move |ctx| {
            let (uri, name) = (CString::new(uri).unwrap(), CString::new(format!("uri-{case}")).unwrap());
            let guid = c"{12345678-9abc-def0-1234-56789abcdef0}";
            let c = unsafe {
                (ctx.api.fmi2Instantiate)(name.as_ptr(), 1, guid.as_ptr(), uri.as_ptr(), ctx.callbacks(), 0, 0)
            };
            check(c.is_null(), "a wrong GUID accepted")?;
            logged(name.to_str().unwrap(), &["fmi2Instantiate", "does not match"])?;
            // and the true GUID still instantiates, whatever the URI
            let c = unsafe {
                (ctx.api.fmi2Instantiate)(name.as_ptr(), 1, ctx.guid.as_ptr(), uri.as_ptr(), ctx.callbacks(), 0, 0)
            };
            check(!c.is_null(), "the FMU's own GUID refused")?;
            unsafe { (ctx.api.fmi2FreeInstance)(c) };
            Ok(())
        }));
    }
    p.push(probe("instantiate/null-guid", |ctx| {
        check(ctx.instantiate(c"null-guid".as_ptr(), 1, null(), ctx.callbacks()).is_null(), "NULL GUID accepted")?;
        logged("null-guid", &["fmi2Instantiate", "fmuGUID is NULL"])
    }));
    p.push(probe("instantiate/empty-guid", |ctx| {
        check(
            ctx.instantiate(c"empty-guid".as_ptr(), 1, c"".as_ptr(), ctx.callbacks()).is_null(),
            "empty GUID accepted",
        )?;
        logged("empty-guid", &["fmi2Instantiate", "fmuGUID"])
    }));
    for kind in [2, -1] {
        p.push(probe(format!("instantiate/fmu-type-{kind}"), move |ctx| {
            let name = CString::new(format!("type-{kind}")).unwrap();
            check(ctx.instantiate(name.as_ptr(), kind, ctx.guid.as_ptr(), ctx.callbacks()).is_null(), "accepted")?;
            logged(name.to_str().unwrap(), &["fmi2Instantiate", &format!("fmuType {kind}")])
        }));
    }
    p.push(probe("instantiate/null-resource-location", |ctx| {
        let c = unsafe {
            (ctx.api.fmi2Instantiate)(c"no-resources".as_ptr(), 1, ctx.guid.as_ptr(), null(), ctx.callbacks(), 1, 1)
        };
        check(!c.is_null(), "refused without a resource location (it needs none)")?;
        unsafe { (ctx.api.fmi2FreeInstance)(c) };
        Ok(())
    }));
    p.push(probe("instance/free-null", |ctx| {
        unsafe { (ctx.api.fmi2FreeInstance)(null_mut()) };
        Ok(())
    }));
    p.push(probe("instance/null-component-everywhere", |ctx| {
        let dummy = ctx.instance("dummy")?;
        let null_inst = Inst { ctx, c: null_mut(), name: "null".into() };
        for call in Call::ALL.iter().filter(|c| **c != Call::FreeInstance) {
            for f in c_functions(*call) {
                status_is(&format!("{f}(NULL)"), invoke(&null_inst, f, 0.0), ERROR)?;
            }
        }
        drop(dummy);
        Ok(())
    }));
    p.push(probe("instance/many-instantiate-free", |ctx| {
        for k in 0..300 {
            let inst = ctx.instance(&format!("churn-{k}"))?;
            inst.init()?;
            inst.ok("step", inst.step(0.0, 1e-3))?;
        }
        Ok(())
    }));
}

fn vr_probes(p: &mut Vec<Probe>) {
    let cases: [(&str, CallFn, &[&str]); 14] = [
        (
            "get-real-unknown",
            |i| unsafe { (i.api().fmi2GetReal)(i.c, &99_999, 1, &mut 0.0) },
            &["fmi2GetReal", "unknown value reference 99999"],
        ),
        (
            "set-real-unknown",
            |i| unsafe { (i.api().fmi2SetReal)(i.c, &u32::MAX, 1, &1.0) },
            &["fmi2SetReal", "unknown value reference 4294967295"],
        ),
        (
            "get-integer-unknown",
            |i| unsafe { (i.api().fmi2GetInteger)(i.c, &77_777, 1, &mut 0) },
            &["fmi2GetInteger", "unknown value reference"],
        ),
        (
            "set-integer-unknown",
            |i| unsafe { (i.api().fmi2SetInteger)(i.c, &77_777, 1, &1) },
            &["fmi2SetInteger", "unknown value reference"],
        ),
        (
            "get-boolean-unknown",
            |i| unsafe { (i.api().fmi2GetBoolean)(i.c, &77_777, 1, &mut 0) },
            &["fmi2GetBoolean", "unknown value reference"],
        ),
        (
            "set-boolean-unknown",
            |i| unsafe { (i.api().fmi2SetBoolean)(i.c, &77_777, 1, &1) },
            &["fmi2SetBoolean", "unknown value reference"],
        ),
        (
            "get-integer-of-real",
            |i| unsafe { (i.api().fmi2GetInteger)(i.c, &i.vr("E"), 1, &mut 0) },
            &["fmi2GetInteger", "E, of type Real"],
        ),
        (
            "set-real-of-integer",
            |i| unsafe { (i.api().fmi2SetReal)(i.c, &i.vr("nModes"), 1, &4.0) },
            &["fmi2SetReal", "nModes, of type Integer"],
        ),
        ("set-output", |i| i.set_real("tip.w", 1.0), &["fmi2SetReal", "tip.w", "cannot be set"]),
        ("set-calculated", |i| i.set_real("EI", 1.0), &["fmi2SetReal", "EI", "cannot be set"]),
        ("set-fixed-in-step-mode", |i| i.set_real("E", 70e9), &["fmi2SetReal", "E is a fixed parameter"]),
        (
            "get-string",
            |i| unsafe { (i.api().fmi2GetString)(i.c, &0, 1, &mut null()) },
            &["fmi2GetString", "is L, of type Real, not String"],
        ),
        (
            "set-string",
            |i| unsafe { (i.api().fmi2SetString)(i.c, &0, 1, &c"x".as_ptr()) },
            &["fmi2SetString", "is L, of type Real, not String"],
        ),
        (
            "derivative-of-unknown",
            |i| unsafe { (i.api().fmi2GetDirectionalDerivative)(i.c, &55_555, 1, &i.vr("F_z"), 1, &1.0, &mut 0.0) },
            &["fmi2GetDirectionalDerivative", "unknown value reference 55555"],
        ),
    ];
    for (name, f, needles) in cases {
        p.push(probe(format!("vr/{name}"), move |ctx| {
            let inst = ctx.instance(&format!("vr-{name}"))?;
            inst.init()?;
            let before = inst.state_bytes()?;
            inst.refused(name, f(&inst), needles)?;
            check(inst.state_bytes()? == before, "refused but changed the instance")?;
            inst.ok("fmi2DoStep", inst.step(0.0, 1e-3))
        }));
    }
}

fn null_array_probes(p: &mut Vec<Probe>) {
    let cases: [(&str, CallFn, &str); 27] = [
        ("get-real-vr", |i| unsafe { (i.api().fmi2GetReal)(i.c, null(), 2, &mut [0.0; 2] as *mut f64) }, "vr is NULL"),
        ("get-real-value", |i| unsafe { (i.api().fmi2GetReal)(i.c, &i.vr("tip.w"), 1, null_mut()) }, "value is NULL"),
        ("set-real-vr", |i| unsafe { (i.api().fmi2SetReal)(i.c, null(), 1, &1.0) }, "vr is NULL"),
        ("set-real-value", |i| unsafe { (i.api().fmi2SetReal)(i.c, &i.vr("F_z"), 1, null()) }, "value is NULL"),
        (
            "get-integer-value",
            |i| unsafe { (i.api().fmi2GetInteger)(i.c, &i.vr("nModes"), 1, null_mut()) },
            "value is NULL",
        ),
        ("set-integer-vr", |i| unsafe { (i.api().fmi2SetInteger)(i.c, null(), 3, &1) }, "vr is NULL"),
        ("get-boolean-vr", |i| unsafe { (i.api().fmi2GetBoolean)(i.c, null(), 1, &mut 0) }, "vr is NULL"),
        (
            "set-boolean-value",
            |i| unsafe { (i.api().fmi2SetBoolean)(i.c, &i.vr("rotor.enabled"), 1, null()) },
            "value is NULL",
        ),
        ("get-string-vr", |i| unsafe { (i.api().fmi2GetString)(i.c, null(), 1, null_mut()) }, "vr is NULL"),
        ("set-string-vr", |i| unsafe { (i.api().fmi2SetString)(i.c, null(), 1, null()) }, "vr is NULL"),
        (
            "debug-logging-categories",
            |i| unsafe { (i.api().fmi2SetDebugLogging)(i.c, 1, 2, null()) },
            "categories is NULL",
        ),
        (
            "debug-logging-null-category",
            |i| unsafe { (i.api().fmi2SetDebugLogging)(i.c, 1, 1, &null()) },
            "category is NULL",
        ),
        (
            "debug-logging-unknown-category",
            |i| unsafe { (i.api().fmi2SetDebugLogging)(i.c, 1, 1, &c"logAll".as_ptr()) },
            "unknown log category",
        ),
        (
            "input-derivatives-order",
            |i| unsafe { (i.api().fmi2SetRealInputDerivatives)(i.c, &i.vr("F_z"), 1, null(), &1.0) },
            "order is NULL",
        ),
        (
            "input-derivatives-value",
            |i| unsafe { (i.api().fmi2SetRealInputDerivatives)(i.c, &i.vr("F_z"), 1, &1, null()) },
            "value is NULL",
        ),
        (
            "directional-derivative-seed",
            |i| unsafe {
                (i.api().fmi2GetDirectionalDerivative)(i.c, &i.vr("root.M"), 1, &i.vr("F_z"), 1, null(), &mut 0.0)
            },
            "dvKnown is NULL",
        ),
        (
            "directional-derivative-out",
            |i| unsafe {
                (i.api().fmi2GetDirectionalDerivative)(i.c, &i.vr("root.M"), 1, &i.vr("F_z"), 1, &1.0, null_mut())
            },
            "dvUnknown is NULL",
        ),
        ("get-fmu-state-slot", |i| unsafe { (i.api().fmi2GetFMUstate)(i.c, null_mut()) }, "FMUstate argument is NULL"),
        ("set-fmu-state-null", |i| unsafe { (i.api().fmi2SetFMUstate)(i.c, null_mut()) }, "FMU state is NULL"),
        (
            "serialized-size-null-state",
            |i| unsafe { (i.api().fmi2SerializedFMUstateSize)(i.c, null_mut(), &mut 0) },
            "FMU state is NULL",
        ),
        (
            "deserialize-null-bytes",
            |i| unsafe { (i.api().fmi2DeSerializeFMUstate)(i.c, null(), 64, &mut null_mut()) },
            "serializedState is NULL",
        ),
        (
            "deserialize-null-slot",
            |i| {
                let b = i.state_bytes().unwrap();
                unsafe { (i.api().fmi2DeSerializeFMUstate)(i.c, b.as_ptr() as _, b.len(), null_mut()) }
            },
            "FMUstate argument is NULL",
        ),
        ("get-status-value", |i| unsafe { (i.api().fmi2GetStatus)(i.c, 0, null_mut()) }, "value is NULL"),
        ("get-real-status-value", |i| unsafe { (i.api().fmi2GetRealStatus)(i.c, 2, null_mut()) }, "value is NULL"),
        (
            "get-integer-status-value",
            |i| unsafe { (i.api().fmi2GetIntegerStatus)(i.c, 0, null_mut()) },
            "value is NULL",
        ),
        (
            "get-boolean-status-value",
            |i| unsafe { (i.api().fmi2GetBooleanStatus)(i.c, 3, null_mut()) },
            "value is NULL",
        ),
        ("get-string-status-value", |i| unsafe { (i.api().fmi2GetStringStatus)(i.c, 1, null_mut()) }, "value is NULL"),
    ];
    for (name, f, needle) in cases {
        p.push(probe(format!("null-array/{name}"), move |ctx| {
            let inst = ctx.instance(&format!("null-{name}"))?;
            inst.init()?;
            let before = inst.state_bytes()?;
            inst.refused(name, f(&inst), &[needle])?;
            check(inst.state_bytes()? == before, "refused but changed the instance")?;
            inst.ok("fmi2DoStep", inst.step(0.0, 1e-3))
        }));
    }
    p.push(probe("null-array/serialize-null-buffer", |ctx| {
        let inst = ctx.instance("null-serialize")?;
        inst.init()?;
        let s = inst.get_state()?;
        let st = unsafe { (inst.api().fmi2SerializeFMUstate)(inst.c, s, null_mut(), 1 << 20) };
        inst.refused("fmi2SerializeFMUstate", st, &["serializedState is NULL"])?;
        let mut tiny = [0u8; 8];
        let st = unsafe { (inst.api().fmi2SerializeFMUstate)(inst.c, s, tiny.as_mut_ptr() as _, 8) };
        inst.refused("fmi2SerializeFMUstate", st, &["too small"])?;
        let st = unsafe { (inst.api().fmi2SerializedFMUstateSize)(inst.c, s, null_mut()) };
        inst.refused("fmi2SerializedFMUstateSize", st, &["size is NULL"])?;
        inst.free_state(s)
    }));
    p.push(probe("null-array/zero-elements-are-fine", |ctx| {
        let inst = ctx.instance("zero-elements")?;
        let (api, c) = (inst.api(), inst.c);
        let each = |inst: &Inst| -> Probed {
            unsafe {
                inst.ok("fmi2SetReal", (api.fmi2SetReal)(c, null(), 0, null()))?;
                inst.ok("fmi2SetInteger", (api.fmi2SetInteger)(c, null(), 0, null()))?;
                inst.ok("fmi2SetBoolean", (api.fmi2SetBoolean)(c, null(), 0, null()))?;
                inst.ok("fmi2SetString", (api.fmi2SetString)(c, null(), 0, null()))?;
                inst.ok(
                    "fmi2SetRealInputDerivatives",
                    (api.fmi2SetRealInputDerivatives)(c, null(), 0, null(), null()),
                )?;
                inst.ok("fmi2SetDebugLogging", (api.fmi2SetDebugLogging)(c, 0, 0, null()))?;
                inst.ok("fmi2FreeFMUstate", (api.fmi2FreeFMUstate)(c, null_mut()))?;
                inst.ok("fmi2FreeFMUstate", (api.fmi2FreeFMUstate)(c, &mut null_mut()))
            }
        };
        each(&inst)?;
        inst.init()?;
        each(&inst)?;
        unsafe {
            inst.ok("fmi2GetReal", (api.fmi2GetReal)(c, null(), 0, null_mut()))?;
            inst.ok("fmi2GetInteger", (api.fmi2GetInteger)(c, null(), 0, null_mut()))?;
            inst.ok("fmi2GetBoolean", (api.fmi2GetBoolean)(c, null(), 0, null_mut()))?;
            inst.ok("fmi2GetString", (api.fmi2GetString)(c, null(), 0, null_mut()))?;
            inst.ok(
                "fmi2GetDirectionalDerivative",
                (api.fmi2GetDirectionalDerivative)(c, null(), 0, null(), 0, null(), null_mut()),
            )?;
        }
        check(
            lines("zero-elements").iter().all(|(l, _)| *l != Level::Error),
            format!("errors: {:?}", lines("zero-elements")),
        )?;
        inst.ok("fmi2DoStep", inst.step(0.0, 1e-3))
    }));
}

fn value_probes(p: &mut Vec<Probe>) {
    // Non-finite values: refused when set, in the phases where each can be set.
    for (name, in_step_mode) in [
        ("F_z", true),
        ("F_tip_z", true),
        ("q_z[10]", true),
        ("E", false),
        ("L", false),
        ("zeta", true),
        ("q_inf", true),
        ("rotor.f", false),
        ("mass[1].z", false),
        ("zeta_lat[3]", true),
    ] {
        for x in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            p.push(probe(format!("value/{name}={x}"), move |ctx| {
                let inst = ctx.instance(&format!("value-{name}-{x}"))?;
                if in_step_mode {
                    inst.init()?;
                }
                let before = inst.state_bytes()?;
                inst.refused(
                    "fmi2SetReal",
                    inst.set_real(name, x),
                    &["fmi2SetReal", &format!("{name} = {x} rejected")],
                )?;
                check(inst.state_bytes()? == before, "refused but changed the instance")?;
                if !in_step_mode {
                    inst.init()?;
                }
                inst.ok("fmi2DoStep", inst.step(0.0, 1e-3))
            }));
        }
        p.push(probe(format!("value/{name}-derivative-NaN"), move |ctx| {
            let inst = ctx.instance(&format!("rate-{name}"))?;
            inst.init()?;
            let st = unsafe { (inst.api().fmi2SetRealInputDerivatives)(inst.c, &inst.vr(name), 1, &1, &f64::NAN) };
            inst.refused("fmi2SetRealInputDerivatives", st, &["fmi2SetRealInputDerivatives", name])
        }));
    }
    // Huge finite values: accepted when set; then either refused with a log
    // line (at fmi2ExitInitializationMode or when read) or finite outputs.
    for name in [
        "F_z",
        "F_tip_z",
        "q_z[1]",
        "E",
        "L",
        "D1",
        "rho_b",
        "m_c",
        "delta_s",
        "gamma",
        "q_inf",
        "S_F",
        "rotor.f",
        "rotor.alpha1",
        "zeta",
    ] {
        for x in [1e308, -1e308, 1e-308] {
            p.push(probe(format!("value/{name}={x:e}"), move |ctx| {
                let inst = ctx.instance(&format!("huge-{name}-{x:e}"))?;
                inst.ok("fmi2SetBoolean", unsafe {
                    (inst.api().fmi2SetBoolean)(inst.c, &inst.vr("rotor.enabled"), 1, &1)
                })?;
                inst.ok(&format!("fmi2SetReal({name} = {x:e})"), inst.set_real(name, x))?;
                inst.ok("setup", inst.setup(0.0))?;
                inst.ok("enter", inst.enter())?;
                match inst.exit() {
                    OK => {}
                    s => return inst.refused("fmi2ExitInitializationMode", s, &["fmi2ExitInitializationMode"]),
                }
                let mut t = 0.0;
                for h in [1e-3, 0.5, 1e3] {
                    match inst.step(t, h) {
                        OK => {}
                        // A step that overflows is an error; the master resets.
                        s => {
                            inst.refused("fmi2DoStep", s, &["fmi2DoStep", "overflowed"])?;
                            inst.ok("fmi2Reset after the error", inst.reset())?;
                            return inst.init();
                        }
                    }
                    t += h;
                    inst.outputs_finite_or_refused()?;
                }
                // Whatever it holds, the instance's own state deserializes.
                let bytes = inst.state_bytes()?;
                let mut s = null_mut();
                inst.ok(
                    "fmi2DeSerializeFMUstate of its own state",
                    inst.deserialize(bytes.as_ptr(), bytes.len(), &mut s),
                )?;
                inst.free_state(s)
            }));
        }
    }
}

fn step_probes(p: &mut Vec<Probe>) {
    for h in [0.0, -0.0, -1e-3, -1e300, f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        p.push(probe(format!("step/h={h}"), move |ctx| {
            let inst = ctx.instance(&format!("h-{h}"))?;
            inst.init()?;
            let before = inst.state_bytes()?;
            inst.refused(
                "fmi2DoStep",
                inst.step(0.0, h),
                &["fmi2DoStep", &format!("communication step size {h} rejected")],
            )?;
            check(inst.state_bytes()? == before, "refused but changed the instance")?;
            inst.ok("fmi2DoStep", inst.step(0.0, 1e-3))
        }));
    }
    for h in [1e-300, 5e-324, 1e6, 1e300] {
        p.push(probe(format!("step/h={h:e}"), move |ctx| {
            let inst = ctx.instance(&format!("h-{h:e}"))?;
            inst.ok("fmi2SetReal", inst.set_real("F_z", 500.0))?;
            inst.init()?;
            // Tiny and huge steps are legal: computed, or refused as an overflow.
            match inst.step(0.0, h) {
                OK => {
                    inst.outputs_finite_or_refused()?;
                    let t = inst.time()?;
                    inst.ok("next fmi2DoStep", inst.step(t, 1e-3))
                }
                s => {
                    inst.refused(&format!("fmi2DoStep(h = {h:e})"), s, &["fmi2DoStep", "overflowed"])?;
                    inst.ok("fmi2Reset", inst.reset())?;
                    inst.init()
                }
            }
        }));
    }
    for (what, t) in [
        ("ahead", 0.5),
        ("behind", -0.5),
        ("far", 1e9),
        ("NaN", f64::NAN),
        ("Inf", f64::INFINITY),
        ("-Inf", f64::NEG_INFINITY),
    ] {
        p.push(probe(format!("step/time-{what}"), move |ctx| {
            let inst = ctx.instance(&format!("t-{what}"))?;
            inst.ok("setup", inst.setup(2.0))?;
            inst.ok("enter", inst.enter())?;
            inst.ok("exit", inst.exit())?;
            let before = inst.state_bytes()?;
            inst.refused("fmi2DoStep", inst.step(2.0 + t, 1e-3), &["fmi2DoStep", "is not the FMU's time 2 s"])?;
            check(inst.state_bytes()? == before, "refused but changed the instance")?;
            inst.ok("fmi2DoStep", inst.step(2.0, 1e-3))
        }));
    }
    p.push(probe("step/setup-experiment-bad", |ctx| {
        let inst = ctx.instance("setup-bad")?;
        let api = inst.api();
        inst.refused(
            "start NaN",
            unsafe { (api.fmi2SetupExperiment)(inst.c, 0, 0.0, f64::NAN, 0, 0.0) },
            &["fmi2SetupExperiment"],
        )?;
        inst.refused(
            "start Inf",
            unsafe { (api.fmi2SetupExperiment)(inst.c, 0, 0.0, f64::INFINITY, 0, 0.0) },
            &["fmi2SetupExperiment"],
        )?;
        inst.refused(
            "stop < start",
            unsafe { (api.fmi2SetupExperiment)(inst.c, 0, 0.0, 1.0, 1, 0.0) },
            &["fmi2SetupExperiment"],
        )?;
        inst.refused(
            "stop NaN",
            unsafe { (api.fmi2SetupExperiment)(inst.c, 0, 0.0, 1.0, 1, f64::NAN) },
            &["fmi2SetupExperiment"],
        )?;
        inst.init()
    }));
    p.push(probe("step/status-kinds", |ctx| {
        let inst = ctx.instance("status-kinds")?;
        inst.init()?;
        let api = inst.api();
        let (mut i, mut x, mut s) = (0, 0.0, null());
        for kind in [-1, 1, 2, 3, 4, 1000] {
            inst.refused(
                "fmi2GetStatus",
                unsafe { (api.fmi2GetStatus)(inst.c, kind, &mut i) },
                &["fmi2GetStatus", "status kind"],
            )?;
        }
        inst.refused(
            "fmi2GetRealStatus(0)",
            unsafe { (api.fmi2GetRealStatus)(inst.c, 0, &mut x) },
            &["status kind 0"],
        )?;
        inst.refused(
            "fmi2GetIntegerStatus",
            unsafe { (api.fmi2GetIntegerStatus)(inst.c, 0, &mut i) },
            &["status kind 0"],
        )?;
        inst.refused(
            "fmi2GetStringStatus",
            unsafe { (api.fmi2GetStringStatus)(inst.c, 1, &mut s) },
            &["status kind 1"],
        )?;
        inst.refused(
            "fmi2GetRealOutputDerivatives",
            unsafe { (api.fmi2GetRealOutputDerivatives)(inst.c, &inst.vr("tip.w"), 1, &3, &mut x) },
            &["derivative order 3 of tip.w unsupported"],
        )?;
        inst.ok("fmi2GetRealOutputDerivatives(tip.w, 1)", unsafe {
            (api.fmi2GetRealOutputDerivatives)(inst.c, &inst.vr("tip.w"), 1, &1, &mut x)
        })?;
        inst.ok("fmi2GetStatus(DoStepStatus)", unsafe { (api.fmi2GetStatus)(inst.c, 0, &mut i) })?;
        check(i == OK, format!("DoStepStatus {i}"))?;
        inst.ok("fmi2GetBooleanStatus(Terminated)", unsafe { (api.fmi2GetBooleanStatus)(inst.c, 3, &mut i) })?;
        check(i == 0, "terminated before fmi2Terminate")
    }));
}

fn parameter_probes(p: &mut Vec<Probe>) {
    enum V {
        R(f64, f64),
        I(i32, i32),
    }
    let cases: Vec<(&'static str, V, &'static str)> = vec![
        ("E", V::R(0.0, 72e9), "E = 0"),
        ("E", V::R(-1.0, 72e9), "E = -1"),
        ("L", V::R(0.0, 4.0), "L = 0"),
        ("delta", V::R(1.0, 0.001), "delta = 1"),
        ("gamma", V::R(-1.0, 0.0), "gamma = -1"),
        ("zeta", V::R(1.0, 0.01), "zeta = 1"),
        ("zeta", V::R(-0.1, 0.0), "zeta = -0.1"),
        ("rotor.f", V::R(-6.0, 6.0), "rotor.f = -6"),
        ("nModes", V::I(0, 4), "nModes = 0"),
        ("nModes", V::I(11, 10), "nModes = 11"),
        ("nModes", V::I(-3, 1), "nModes = -3"),
        ("nModes", V::I(i32::MIN, 2), "nModes = -2147483648"),
        ("loadShape", V::I(3, 2), "loadShape = 3"),
        ("loadShape", V::I(0, 1), "loadShape = 0"),
        ("rotor.N", V::I(0, 4), "rotor.N = 0"),
        ("rotor.N", V::I(17, 16), "rotor.N = 17"),
        ("N_s", V::I(-1, 0), "N_s = -1"),
        ("N_s", V::I(1001, 1000), "N_s = 1001"),
        ("mass[2].y", V::R(5.0, 0.0), "mass[2].y = 5"),
        ("mass[4].z", V::R(-4.5, 0.3), "mass[4].z = -4.5"),
        ("zeta_lat[3]", V::R(1.0, -1.0), "zeta_lat[3] = 1"),
        ("zeta_vert[1]", V::R(-0.5, 0.02), "zeta_vert[1] = -0.5"),
    ];
    for (name, value, shown) in cases {
        let label = shown.replace(' ', "");
        p.push(probe(format!("parameter/{label}"), move |ctx| {
            let inst = ctx.instance(&format!("param-{label}"))?;
            let set = |bad: bool| match value {
                V::R(b, g) => inst.set_real(name, if bad { b } else { g }),
                V::I(b, g) => inst.set_int(name, if bad { b } else { g }),
            };
            inst.ok("setup", inst.setup(0.0))?;
            inst.ok("set the bad value", set(true))?;
            inst.ok("enter", inst.enter())?;
            inst.refused(
                "fmi2ExitInitializationMode",
                inst.exit(),
                &["fmi2ExitInitializationMode", &format!("parameter {shown} is invalid")],
            )?;
            // Still in initialization mode, and correctable.
            inst.refused("fmi2DoStep", inst.step(0.0, 1e-3), &["fmi2DoStep is not allowed in initialization mode"])?;
            inst.ok("set the corrected value", set(false))?;
            inst.ok("fmi2ExitInitializationMode", inst.exit())?;
            inst.ok("fmi2DoStep", inst.step(0.0, 1e-3))
        }));
    }
    p.push(probe("parameter/tunable-out-of-range-in-step-mode", |ctx| {
        let inst = ctx.instance("tunable")?;
        inst.init()?;
        let before = inst.state_bytes()?;
        inst.refused("zeta = 2", inst.set_real("zeta", 2.0), &["fmi2SetReal", "parameter zeta = 2 is invalid"])?;
        check(inst.state_bytes()? == before, "a refused retuning changed the instance")?;
        inst.ok("zeta = 0.1", inst.set_real("zeta", 0.1))?;
        check(inst.real("zeta")? == 0.1, "zeta not applied")?;
        inst.ok("fmi2DoStep", inst.step(0.0, 1e-3))
    }));
}

fn state_probes(p: &mut Vec<Probe>) {
    /// An instance in step mode with some motion, and its state bytes.
    fn moving<'a>(ctx: &'a Ctx, name: &str) -> Result<(Inst<'a>, Vec<u8>), String> {
        let inst = ctx.instance(name)?;
        inst.ok("rotor", unsafe { (inst.api().fmi2SetBoolean)(inst.c, &inst.vr("rotor.enabled"), 1, &1) })?;
        inst.init()?;
        for k in 0..20 {
            inst.ok("F_z", inst.set_real("F_z", 100.0 * k as f64))?;
            inst.ok("step", inst.step(k as f64 * 1e-3, 1e-3))?;
        }
        let bytes = inst.state_bytes()?;
        Ok((inst, bytes))
    }
    type Damage = fn(&mut Vec<u8>);
    let damages: [(&str, Damage, &str); 15] = [
        ("empty", |b| b.clear(), "truncated"),
        ("one-byte", |b| b.truncate(1), "truncated"),
        ("header-cut", |b| b.truncate(30), "truncated"),
        ("header-only", |b| b.truncate(36), "header says"),
        (
            "truncated-by-one",
            |b| {
                b.pop();
            },
            "header says",
        ),
        ("half", |b| b.truncate(b.len() / 2), "header says"),
        ("trailing-byte", |b| b.push(0), "header says"),
        ("all-0xff", |b| b.iter_mut().for_each(|x| *x = 0xff), "bad magic"),
        ("all-zero", |b| b.iter_mut().for_each(|x| *x = 0), "bad magic"),
        (
            "random",
            |b| {
                let mut x: u64 = 0x2545_f491_4f6c_dd1d;
                for byte in b.iter_mut() {
                    x ^= x << 13;
                    x ^= x >> 7;
                    x ^= x << 17;
                    *byte = (x >> 24) as u8;
                }
            },
            "bad magic",
        ),
        ("other-version", |b| b[8..12].copy_from_slice(&99u32.to_le_bytes()), "format version 99"),
        ("version-0xffffffff", |b| b[8..12].copy_from_slice(&u32::MAX.to_le_bytes()), "format version 4294967295"),
        ("other-model", |b| b[12] ^= 0x80, "another model version"),
        ("huge-length", |b| b[20..28].copy_from_slice(&u64::MAX.to_le_bytes()), "header says"),
        (
            "flipped-payload",
            |b| {
                let at = b.len() - 17;
                b[at] ^= 0x10;
            },
            "checksum",
        ),
    ];
    for (label, damage, why) in damages {
        p.push(probe(format!("state/{label}"), move |ctx| {
            let (inst, good) = moving(ctx, &format!("state-{label}"))?;
            let mut bad = good.clone();
            damage(&mut bad);
            let existing = inst.get_state()?;
            // Into a NULL slot and into an existing state: both refused.
            let mut slot = null_mut();
            let ptr = if bad.is_empty() { null() } else { bad.as_ptr() };
            inst.refused(
                "fmi2DeSerializeFMUstate",
                inst.deserialize(ptr, bad.len(), &mut slot),
                &["fmi2DeSerializeFMUstate", why],
            )?;
            check(slot.is_null(), "a refused deserialization allocated a state")?;
            let mut slot = existing;
            inst.refused(
                "fmi2DeSerializeFMUstate",
                inst.deserialize(ptr, bad.len(), &mut slot),
                &["fmi2DeSerializeFMUstate"],
            )?;
            check(slot == existing, "a refused deserialization replaced the state pointer")?;
            check(inst.serialize(existing)? == good, "a refused deserialization changed the existing state")?;
            inst.free_state(existing)?;
            check(inst.state_bytes()? == good, "a refused deserialization changed the instance")?;
            inst.ok("fmi2DoStep", inst.step(inst.time()?, 1e-3))
        }));
    }
    p.push(probe("state/random-sizes", |ctx| {
        let inst = ctx.instance("state-random-sizes")?;
        let mut x: u64 = 0x9e37_79b9_7f4a_7c15;
        for n in [2usize, 7, 8, 12, 35, 36, 37, 100, 1000, 4096, 1 << 20] {
            let bytes: Vec<u8> = (0..n)
                .map(|_| {
                    x = x.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
                    (x >> 33) as u8
                })
                .collect();
            let mut slot = null_mut();
            inst.refused(
                &format!("{n} random bytes"),
                inst.deserialize(bytes.as_ptr(), n, &mut slot),
                &["fmi2DeSerializeFMUstate"],
            )?;
            // With a valid magic and version but random rest.
            let mut magic = bytes.clone();
            if n >= 12 {
                magic[..8].copy_from_slice(b"TAILBOOM");
                magic[8..12].copy_from_slice(&1u32.to_le_bytes());
            }
            inst.refused(
                &format!("{n} bytes after the magic"),
                inst.deserialize(magic.as_ptr(), n, &mut slot),
                &["fmi2DeSerializeFMUstate"],
            )?;
            check(slot.is_null(), "allocated")?;
        }
        Ok(())
    }));
    p.push(probe("state/inconsistent-but-well-formed", |ctx| {
        // Valid checksum, impossible content: step mode without a boom.
        use tailboom::fmi::snapshot::Snapshot;
        let inst = ctx.instance("state-crafted")?;
        let bytes = inst.state_bytes()?;
        let model = &tailboom::fmi::model::TAIL_BOOM;
        check(bytes[12..20] == model.hash().to_le_bytes(), "the packed FMU is this model version")?;
        let mut snap = Snapshot::from_bytes(&bytes, model).map_err(|e| format!("our own bytes: {e}"))?;
        for phase in [Phase::StepComplete, Phase::Terminated] {
            snap.phase = phase;
            let crafted = snap.to_bytes(model);
            let mut s = null_mut();
            let status = match inst.deserialize(crafted.as_ptr(), crafted.len(), &mut s) {
                OK => unsafe { (inst.api().fmi2SetFMUstate)(inst.c, s) },
                refused => refused,
            };
            inst.refused("restoring an impossible state", status, &["FMUstate"])?;
            if !s.is_null() {
                inst.free_state(s)?;
            }
            check(inst.state_bytes()? == bytes, "an impossible state changed the instance")?;
        }
        inst.init()?;
        inst.ok("fmi2DoStep", inst.step(0.0, 1e-3))
    }));
    p.push(probe("state/double-free", |ctx| {
        let (inst, _) = moving(ctx, "state-double-free")?;
        let mut slot = inst.get_state()?;
        let stale = slot;
        inst.ok("first fmi2FreeFMUstate", unsafe { (inst.api().fmi2FreeFMUstate)(inst.c, &mut slot) })?;
        check(slot.is_null(), "the slot was not set to NULL")?;
        inst.ok("second fmi2FreeFMUstate (NULL slot)", unsafe { (inst.api().fmi2FreeFMUstate)(inst.c, &mut slot) })?;
        // A stale copy of the pointer (undefined behaviour by the standard):
        // the tag check must refuse it rather than free it again.
        let mut copy = stale;
        inst.refused(
            "fmi2FreeFMUstate(stale copy)",
            unsafe { (inst.api().fmi2FreeFMUstate)(inst.c, &mut copy) },
            &["fmi2FreeFMUstate", "not a live FMU state"],
        )?;
        inst.ok("fmi2DoStep", inst.step(inst.time()?, 1e-3))
    }));
    p.push(probe("state/round-trip-across-instances", |ctx| {
        let (a, bytes) = moving(ctx, "state-a")?;
        let b = ctx.instance("state-b")?;
        let mut s = null_mut();
        b.ok("fmi2DeSerializeFMUstate", b.deserialize(bytes.as_ptr(), bytes.len(), &mut s))?;
        b.ok("fmi2SetFMUstate", unsafe { (b.api().fmi2SetFMUstate)(b.c, s) })?;
        b.free_state(s)?;
        check(b.state_bytes()? == bytes, "B is not a copy of A")?;
        for _ in 0..50 {
            a.ok("a", a.step(a.time()?, 1e-3))?;
            b.ok("b", b.step(b.time()?, 1e-3))?;
        }
        check(a.real("tip.w")?.to_bits() == b.real("tip.w")?.to_bits(), "A and B diverged")
    }));
}

fn sequence_probes(p: &mut Vec<Probe>) {
    p.push(probe("sequence/after-terminate", |ctx| {
        let inst = ctx.instance("after-terminate")?;
        inst.init()?;
        inst.ok("fmi2SetReal", inst.set_real("F_z", 1000.0))?;
        inst.ok("fmi2DoStep", inst.step(0.0, 0.01))?;
        let w = inst.real("tip.w")?;
        inst.ok("fmi2Terminate", inst.terminate())?;
        inst.refused("fmi2Terminate", inst.terminate(), &["fmi2Terminate is not allowed in terminated"])?;
        inst.refused("fmi2DoStep", inst.step(0.01, 0.01), &["fmi2DoStep is not allowed in terminated"])?;
        inst.refused("fmi2SetReal", inst.set_real("F_z", 1.0), &["fmi2SetReal is not allowed in terminated"])?;
        inst.refused("fmi2EnterInitializationMode", inst.enter(), &["not allowed in terminated"])?;
        check(inst.real("tip.w")? == w, "outputs changed after fmi2Terminate")?;
        check(inst.real("F_z")? == 1000.0, "inputs changed after fmi2Terminate")?;
        let s = inst.get_state()?;
        inst.ok("fmi2SetFMUstate", unsafe { (inst.api().fmi2SetFMUstate)(inst.c, s) })?;
        inst.free_state(s)?;
        inst.ok("fmi2Reset", inst.reset())?;
        inst.init()?;
        check(inst.real("F_z")? == 0.0, "fmi2Reset kept an input")?;
        inst.ok("fmi2DoStep", inst.step(0.0, 0.01))
    }));
    p.push(probe("sequence/after-an-error", |ctx| {
        // After fmi2Error the standard allows fmi2Get*, fmi2SetFMUstate,
        // fmi2Reset and fmi2FreeInstance; this FMU's refusals change
        // nothing, so it also simply carries on.
        let inst = ctx.instance("after-error")?;
        inst.init()?;
        let s = inst.get_state()?;
        inst.ok("fmi2DoStep", inst.step(0.0, 0.01))?;
        let w = inst.real("tip.w")?;
        inst.refused("fmi2DoStep(h < 0)", inst.step(0.01, -1.0), &["fmi2DoStep"])?;
        inst.refused("fmi2SetReal(NaN)", inst.set_real("F_z", f64::NAN), &["fmi2SetReal"])?;
        check(inst.real("tip.w")? == w, "outputs changed by refused calls")?;
        inst.ok("fmi2SetFMUstate", unsafe { (inst.api().fmi2SetFMUstate)(inst.c, s) })?;
        inst.ok("fmi2DoStep", inst.step(0.0, 0.01))?;
        check(inst.real("tip.w")? == w, "replay after the error differs")?;
        inst.free_state(s)?;
        inst.ok("fmi2Reset", inst.reset())?;
        inst.init()?;
        inst.ok("fmi2DoStep", inst.step(0.0, 0.01))
    }));
    p.push(probe("sequence/long-run-with-everything", |ctx| {
        let inst = ctx.instance("long-run")?;
        inst.ok("nModes", inst.set_int("nModes", 10))?;
        inst.ok("rotor", unsafe { (inst.api().fmi2SetBoolean)(inst.c, &inst.vr("rotor.enabled"), 1, &1) })?;
        inst.init()?;
        let mut t = 0.0;
        for k in 0..20_000 {
            inst.ok("F_z", inst.set_real("F_z", 2000.0 * (k as f64 * 1e-3).sin()))?;
            if k % 7 == 0 {
                let st = unsafe { (inst.api().fmi2SetRealInputDerivatives)(inst.c, &inst.vr("F_tip_z"), 1, &1, &50.0) };
                inst.ok("rate", st)?;
            }
            inst.ok("step", inst.step(t, 5e-4))?;
            t += 5e-4;
        }
        inst.outputs_finite_or_refused()?;
        check((inst.time()? - 10.0).abs() < 1e-9, "time drifted")
    }));
}
