//! Robustness of the *packed* FMI 3.0 FMU: target/fmu/fmi3/TailBoom.fmu is
//! unpacked, its `binaries/x86_64-linux/TailBoom.so` loaded with
//! libloading, and every probe runs in a child process of its own (see
//! tests/common/children.rs), so that a crash, an abort or a hang is a
//! failure that names the probe. tests/robustness.rs probes the FMI 2.0
//! functions the same way; these are its hostile host in FMI 3.0's terms.
//!
//! Probes: NULL and foreign instances; a format-string instance name; no
//! logger; NULL, wrong and FMI 2.0 tokens; NULL arrays and output arguments
//! with n > 0 (and NULL with n == 0); NaN and ±Inf inputs, whole arrays
//! included; bad step sizes and communication points; FMU state bytes that
//! are random, truncated, empty or all 0xff; freeing a state twice; an
//! array element's own value reference and unknown ones; an FMI 2.0
//! instance handed to the fmi3 functions; calls after fmi3Terminate and
//! after a refusal; clocks, other types and Scheduled Execution; and, from
//! the packed description's own variable list, every Float64 variable (an
//! array whole) set non-finite and huge, and every Int32 and Boolean set to
//! the extremes of its type. Each must give the status FMI prescribes, and
//! a refusal a log line.

mod common;

use std::ffi::{c_char, c_void, CStr, CString};
use std::path::{Path, PathBuf};
use std::ptr::{null, null_mut};
use std::sync::{Mutex, OnceLock};
use std::time::Instant;

use common::children;
use common::fmi3_api::Api3;
use tailboom::fmi::abi::fmi3::{fmi3FMUState, fmi3Instance, fmi3LogMessageCallback as Logger};

const OK: i32 = 0;
const ERROR: i32 = 3;
const TEST_NAME: &str = "packed_fmi3_fmu_survives_every_probe";

#[test]
fn packed_fmi3_fmu_survives_every_probe() {
    if let Ok(name) = std::env::var(children::PROBE_ENV) {
        return child(&name);
    }
    let entries = [("binaries/x86_64-linux/TailBoom.so", "TailBoom.so"), ("modelDescription.xml", "md.xml")];
    let dir = common::unpack(&common::packed_fmi3_fmu(), "robustness3", &entries);
    let names: Vec<String> = probes().iter().map(|(name, _)| name.to_string()).collect();
    let started = Instant::now();
    let failures = children::run(TEST_NAME, &names, &dir);
    println!(
        "robustness (FMI 3.0): {} probes, {} failed, {:.1} s",
        names.len(),
        failures.len(),
        started.elapsed().as_secs_f64()
    );
    let _ = std::fs::remove_dir_all(&dir);
    assert!(failures.is_empty(), "{} of {} probes failed:\n{}", failures.len(), names.len(), failures.join("\n"));
}

// ==================================================================== child

/// What the FMU logged: (status, message).
static LOG: Mutex<Vec<(i32, String)>> = Mutex::new(Vec::new());

unsafe extern "C" fn logger(_env: *mut c_void, status: i32, category: *const c_char, message: *const c_char) {
    // SAFETY: the FMU passes NUL-terminated strings.
    let (_, message) = unsafe { (CStr::from_ptr(category), CStr::from_ptr(message).to_string_lossy().into_owned()) };
    LOG.lock().unwrap_or_else(|e| e.into_inner()).push((status, message));
}

fn child(name: &str) {
    let dir = PathBuf::from(std::env::var(children::DIR_ENV).expect("the unpacked FMU"));
    let ctx = Ctx::load(&dir);
    let probes = probes();
    let (_, run) = probes.iter().find(|(n, _)| *n == name).unwrap_or_else(|| panic!("no probe {name}"));
    match run(&ctx) {
        Ok(()) => println!("PROBE PASSED {name}"),
        Err(why) => {
            println!("PROBE FAILED {name}: {why}");
            for (status, line) in LOG.lock().unwrap_or_else(|e| e.into_inner()).iter().rev().take(5) {
                println!("  logged {status}: {line}");
            }
            std::process::exit(1);
        }
    }
}

/// The loaded binary, and the token and value references of its own description.
struct Ctx {
    api: Api3,
    lib: &'static libloading::Library,
    token: CString,
    /// Every variable of the packed description, in its order.
    variables: Vec<Variable>,
}

#[derive(Clone, Copy, PartialEq)]
enum Kind {
    Float64,
    Int32,
    Boolean,
}

/// One variable of the packed description, an array counted as one.
struct Variable {
    name: String,
    vr: u32,
    kind: Kind,
    causality: String,
    /// Elements: 1 for a scalar.
    len: usize,
}

impl Variable {
    /// Settable in initialization mode (FMI 3.0: inputs and parameters of any variability).
    fn settable(&self) -> bool {
        matches!(self.causality.as_str(), "input" | "parameter")
    }
}

impl Ctx {
    fn load(dir: &Path) -> Ctx {
        static LIB: OnceLock<libloading::Library> = OnceLock::new();
        // SAFETY: loading the FMU runs no initialisers that need arguments.
        let lib =
            LIB.get_or_init(|| unsafe { libloading::Library::new(dir.join("TailBoom.so")) }.expect("TailBoom.so"));
        let xml = std::fs::read_to_string(dir.join("md.xml")).unwrap();
        let token = CString::new(attribute(&xml, "instantiationToken").unwrap()).unwrap();
        let mut variables = Vec::new();
        for (tag, kind) in [("<Float64 ", Kind::Float64), ("<Int32 ", Kind::Int32), ("<Boolean ", Kind::Boolean)] {
            for element in xml.split(tag).skip(1) {
                let end = element.find('>').unwrap();
                let head = format!(" {}", &element[..end]);
                let (Some(name), Some(vr)) = (attribute(&head, "name"), attribute(&head, "valueReference")) else {
                    continue;
                };
                // An array's <Dimension start="N"/> is the element's first child.
                let body = &element[end..];
                let dimension = (!head.ends_with('/')
                    && body.trim_start_matches('>').trim_start().starts_with("<Dimension"))
                .then(|| attribute(body, "start").unwrap().parse().unwrap());
                let attr = |key, default: &str| attribute(&head, key).unwrap_or_else(|| default.to_string());
                variables.push(Variable {
                    causality: attr("causality", "local"),
                    name,
                    vr: vr.parse().unwrap(),
                    kind,
                    len: dimension.unwrap_or(1),
                });
            }
        }
        Ctx { api: Api3::load(lib), lib, token, variables }
    }

    fn vr(&self, name: &str) -> u32 {
        let var = self.variables.iter().find(|v| v.name == name);
        var.unwrap_or_else(|| panic!("the packed FMU has no variable {name}")).vr
    }

    /// fmi3InstantiateCoSimulation without event mode or intermediate variables.
    fn instantiate(&self, name: &str, token: *const c_char, logger: Option<Logger>) -> fmi3Instance {
        let name = CString::new(name).unwrap();
        let (n, none) = (name.as_ptr(), null_mut());
        unsafe { (self.api.fmi3InstantiateCoSimulation)(n, token, null(), 0, 1, 0, 0, null(), 0, none, logger, null()) }
    }

    /// A Co-Simulation instance with the logger.
    fn instance(&self, name: &str) -> Result<Inst<'_>, String> {
        let c = self.instantiate(name, self.token.as_ptr(), Some(logger));
        check(!c.is_null(), "fmi3InstantiateCoSimulation returned NULL")?;
        Ok(Inst { ctx: self, c })
    }

    /// An instance in initialization mode.
    fn initializing(&self, name: &str) -> Result<Inst<'_>, String> {
        let inst = self.instance(name)?;
        status("enter", unsafe { (self.api.fmi3EnterInitializationMode)(inst.c, 0, 0.0, 0.0, 0, 0.0) }, OK)?;
        Ok(inst)
    }

    /// An instance in step mode.
    fn stepping(&self, name: &str) -> Result<Inst<'_>, String> {
        self.stepping_or_initializing(name, true)
    }

    fn stepping_or_initializing(&self, name: &str, step_mode: bool) -> Result<Inst<'_>, String> {
        let inst = self.initializing(name)?;
        if step_mode {
            status("exit", unsafe { (self.api.fmi3ExitInitializationMode)(inst.c) }, OK)?;
        }
        Ok(inst)
    }
}

/// The value of `name="..."` in the first element that has it.
fn attribute(text: &str, name: &str) -> Option<String> {
    let key = format!(" {name}=\"");
    let start = text.find(&key)? + key.len();
    let end = text[start..].find('"')? + start;
    Some(text[start..end].to_string())
}

struct Inst<'a> {
    ctx: &'a Ctx,
    c: fmi3Instance,
}

impl Drop for Inst<'_> {
    fn drop(&mut self) {
        unsafe { (self.ctx.api.fmi3FreeInstance)(self.c) }
    }
}

impl Inst<'_> {
    fn get(&self, name: &str, n: usize) -> Result<Vec<f64>, String> {
        let (vr, mut out) = (self.ctx.vr(name), vec![0.0; n]);
        status(name, unsafe { (self.ctx.api.fmi3GetFloat64)(self.c, &vr, 1, out.as_mut_ptr(), n) }, OK)?;
        Ok(out)
    }

    fn set(&self, name: &str, values: &[f64]) -> i32 {
        let vr = self.ctx.vr(name);
        unsafe { (self.ctx.api.fmi3SetFloat64)(self.c, &vr, 1, values.as_ptr(), values.len()) }
    }

    /// Every Float64 output, arrays whole: finite, or refused with a line.
    fn outputs_finite_or_refused(&self, what: &str) -> Probed {
        let outputs = self.ctx.variables.iter().filter(|v| v.kind == Kind::Float64 && v.causality == "output");
        for var in outputs {
            let mut out = vec![0.0; var.len];
            match unsafe { (self.ctx.api.fmi3GetFloat64)(self.c, &var.vr, 1, out.as_mut_ptr(), var.len) } {
                OK => check(out.iter().all(|x| x.is_finite()), format!("{what}: {} = {out:?}", var.name))?,
                st => refused(&format!("{what}: reading {}", var.name), st, &["fmi3GetFloat64"])?,
            }
        }
        Ok(())
    }

    fn step(&self, t: f64, h: f64) -> i32 {
        let (mut flags, mut last) = ([0u8; 3], 0.0);
        let [a, b, c] = flags.each_mut().map(|f| f as *mut u8);
        unsafe { (self.ctx.api.fmi3DoStep)(self.c, t, h, 0, a, b, c, &mut last) }
    }

    fn state_bytes(&self) -> Result<Vec<u8>, String> {
        let api = &self.ctx.api;
        let (mut s, mut size): (fmi3FMUState, usize) = (null_mut(), 0);
        unsafe {
            status("get state", (api.fmi3GetFMUState)(self.c, &mut s), OK)?;
            status("size", (api.fmi3SerializedFMUStateSize)(self.c, s, &mut size), OK)?;
            let mut bytes = vec![0u8; size];
            status("serialize", (api.fmi3SerializeFMUState)(self.c, s, bytes.as_mut_ptr(), size), OK)?;
            status("free state", (api.fmi3FreeFMUState)(self.c, &mut s), OK)?;
            Ok(bytes)
        }
    }
}

type Probed = Result<(), String>;

fn check(ok: bool, why: impl Into<String>) -> Probed {
    if ok {
        Ok(())
    } else {
        Err(why.into())
    }
}

fn status(what: &str, got: i32, expected: i32) -> Probed {
    check(got == expected, format!("{what}: status {got}, expected {expected}"))
}

/// Status Error, and an error line containing every needle.
fn refused(what: &str, got: i32, needles: &[&str]) -> Probed {
    status(what, got, ERROR)?;
    logged_error(what, needles)
}

fn logged_error(what: &str, needles: &[&str]) -> Probed {
    let log = LOG.lock().unwrap_or_else(|e| e.into_inner());
    let hit = log.iter().any(|(s, m)| *s == ERROR && needles.iter().all(|n| m.contains(n)));
    check(hit, format!("{what}: no error line with {needles:?}"))
}

type Probe = (&'static str, fn(&Ctx) -> Probed);

fn probes() -> Vec<Probe> {
    vec![
        ("null-instance", null_instance),
        ("foreign-instance", foreign_instance),
        ("format-string-name", format_string_name),
        ("no-logger", no_logger),
        ("tokens", tokens),
        ("null-arrays", null_arrays),
        ("null-with-zero-length", null_with_zero_length),
        ("non-finite-inputs", non_finite_inputs),
        ("bad-steps", bad_steps),
        ("state-bytes", state_bytes),
        ("state-freed-twice", state_freed_twice),
        ("value-references", value_references),
        ("fmi2-instance", fmi2_instance),
        ("after-terminate", after_terminate),
        ("after-refusal", after_refusal),
        ("lacking", lacking),
        ("model-exchange-null-arguments", model_exchange_null_arguments),
        ("every-float64-non-finite", every_float64_non_finite),
        ("every-float64-huge", every_float64_huge),
        ("every-int32-and-boolean-extreme", every_int32_and_boolean_extreme),
    ]
}

fn null_instance(ctx: &Ctx) -> Probed {
    let (api, vr, mut x) = (&ctx.api, ctx.vr("tip.w"), 0.0);
    let mut s: fmi3FMUState = null_mut();
    unsafe {
        status("fmi3GetFloat64(NULL)", (api.fmi3GetFloat64)(null_mut(), &vr, 1, &mut x, 1), ERROR)?;
        status("fmi3SetFloat64(NULL)", (api.fmi3SetFloat64)(null_mut(), &vr, 1, &x, 1), ERROR)?;
        status(
            "fmi3EnterInitializationMode(NULL)",
            (api.fmi3EnterInitializationMode)(null_mut(), 0, 0.0, 0.0, 0, 0.0),
            ERROR,
        )?;
        status("fmi3Terminate(NULL)", (api.fmi3Terminate)(null_mut()), ERROR)?;
        status("fmi3Reset(NULL)", (api.fmi3Reset)(null_mut()), ERROR)?;
        status("fmi3GetFMUState(NULL)", (api.fmi3GetFMUState)(null_mut(), &mut s), ERROR)?;
        let (mut flags, mut last) = ([0u8; 3], 0.0);
        let [a, b, c] = flags.each_mut().map(|f| f as *mut u8);
        status("fmi3DoStep(NULL)", (api.fmi3DoStep)(null_mut(), 0.0, 1e-3, 0, a, b, c, &mut last), ERROR)?;
        (api.fmi3FreeInstance)(null_mut());
    }
    Ok(())
}

fn foreign_instance(ctx: &Ctx) -> Probed {
    let mut junk = vec![0u64; 1024];
    let c = junk.as_mut_ptr() as fmi3Instance;
    let (vr, mut x) = (ctx.vr("tip.w"), 0.0);
    unsafe {
        status("fmi3GetFloat64(foreign)", (ctx.api.fmi3GetFloat64)(c, &vr, 1, &mut x, 1), ERROR)?;
        status("fmi3Terminate(foreign)", (ctx.api.fmi3Terminate)(c), ERROR)?;
        (ctx.api.fmi3FreeInstance)(c);
    }
    check(junk.iter().all(|w| *w == 0), "a foreign instance was written to")
}

fn format_string_name(ctx: &Ctx) -> Probed {
    let inst = ctx.instance("%s%s%s%n%n%x")?;
    refused("step before initialization", inst.step(0.0, 1e-3), &["fmi3DoStep is not allowed in instantiated"])?;
    check(LOG.lock().unwrap().iter().any(|(_, m)| m.contains("%s%s%s%n%n%x")), "the name was not logged as given")
}

fn no_logger(ctx: &Ctx) -> Probed {
    let c = ctx.instantiate("quiet", ctx.token.as_ptr(), None);
    check(!c.is_null(), "no instance without a logger")?;
    let inst = Inst { ctx, c };
    status("step before initialization", inst.step(0.0, 1e-3), ERROR)?;
    status("NaN input", inst.set("F_z", &[f64::NAN]), ERROR)?;
    Ok(())
}

fn tokens(ctx: &Ctx) -> Probed {
    let name = CString::new("token").unwrap();
    let guid = CString::new(tailboom::fmi::model::TAIL_BOOM.guid()).unwrap();
    let wrong = CString::new("{00000000-0000-0000-0000-000000000000}").unwrap();
    for (what, token) in [("NULL", null()), ("the FMI 2.0 GUID", guid.as_ptr()), ("a wrong token", wrong.as_ptr())] {
        let c = ctx.instantiate("token", token, Some(logger));
        check(c.is_null(), format!("{what} was accepted"))?;
    }
    logged_error("wrong token", &["does not match this FMU"])?;
    let se = unsafe {
        (ctx.api.fmi3InstantiateScheduledExecution)(
            name.as_ptr(),
            ctx.token.as_ptr(),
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
    check(se.is_null(), "Scheduled Execution was instantiated")
}

fn null_arrays(ctx: &Ctx) -> Probed {
    let inst = ctx.stepping("null-arrays")?;
    let (api, c, vr) = (&ctx.api, inst.c, ctx.vr("q_z"));
    let mut x = [0.0; 20];
    unsafe {
        refused("values NULL", (api.fmi3GetFloat64)(c, &vr, 1, null_mut(), 20), &["values is NULL with 20 elements"])?;
        refused("vrs NULL", (api.fmi3GetFloat64)(c, null(), 1, x.as_mut_ptr(), 20), &["valueReferences is NULL"])?;
        refused("set values NULL", (api.fmi3SetFloat64)(c, &vr, 1, null(), 20), &["values is NULL"])?;
        let (mut flag, mut last) = (0u8, 0.0);
        refused(
            "DoStep outputs NULL",
            (api.fmi3DoStep)(c, 0.0, 1e-3, 0, null_mut(), &mut flag, &mut flag, &mut last),
            &["is NULL"],
        )?;
        let mut s: fmi3FMUState = null_mut();
        status("get state", (api.fmi3GetFMUState)(c, &mut s), OK)?;
        refused("size NULL", (api.fmi3SerializedFMUStateSize)(c, s, null_mut()), &["size is NULL"])?;
        refused("bytes NULL", (api.fmi3SerializeFMUState)(c, s, null_mut(), 1 << 20), &["serializedState is NULL"])?;
        refused("state slot NULL", (api.fmi3GetFMUState)(c, null_mut()), &["FMUstate argument is NULL"])?;
        status("free state", (api.fmi3FreeFMUState)(c, &mut s), OK)?;
        let mut dx = [0.0; 1];
        let (tip, f_z) = (ctx.vr("tip.w"), ctx.vr("F_z"));
        refused(
            "seed NULL",
            (api.fmi3GetAdjointDerivative)(c, &tip, 1, &f_z, 1, null(), 1, dx.as_mut_ptr(), 1),
            &["seed is NULL"],
        )?;
        refused(
            "orders NULL",
            (api.fmi3GetOutputDerivatives)(c, &tip, 1, null(), dx.as_mut_ptr(), 1),
            &["orders is NULL"],
        )?;
    }
    inst.get("tip.w", 1).map(|_| ())
}

fn null_with_zero_length(ctx: &Ctx) -> Probed {
    let inst = ctx.stepping("zero")?;
    unsafe {
        status("get nothing", (ctx.api.fmi3GetFloat64)(inst.c, null(), 0, null_mut(), 0), OK)?;
        status("set nothing", (ctx.api.fmi3SetFloat64)(inst.c, null(), 0, null(), 0), OK)?;
        status("Int8 nothing", (ctx.api.fmi3GetInt8)(inst.c, null(), 0, null_mut(), 0), OK)?;
    }
    Ok(())
}

fn non_finite_inputs(ctx: &Ctx) -> Probed {
    let inst = ctx.stepping("non-finite")?;
    let load: Vec<f64> = (0..20).map(|i| i as f64).collect();
    status("q_z", inst.set("q_z", &load), OK)?;
    let before = inst.state_bytes()?;
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        let mut values = load.clone();
        values[7] = bad;
        refused("q_z with a non-finite element", inst.set("q_z", &values), &["q_z[8]", "must be finite"])?;
        refused("F_z non-finite", inst.set("F_z", &[bad]), &["F_z", "must be finite"])?;
    }
    check(inst.get("q_z", 20)? == load, "a refused array set changed q_z")?;
    check(inst.state_bytes()? == before, "refused sets changed the instance")?;
    status("F_z = 1e308", inst.set("F_z", &[1e308]), OK)?;
    let stepped = inst.step(0.0, 1e-3);
    check(stepped == OK || stepped == ERROR, format!("a huge load's step gave status {stepped}"))?;
    Ok(())
}

fn bad_steps(ctx: &Ctx) -> Probed {
    let inst = ctx.stepping("bad-steps")?;
    for (t, h) in [(0.0, 0.0), (0.0, -1e-3), (0.0, f64::NAN), (0.0, f64::INFINITY), (1.0, 1e-3), (f64::NAN, 1e-3)] {
        refused(&format!("step {t} by {h}"), inst.step(t, h), &["fmi3DoStep"])?;
    }
    check(inst.get("time", 1)? == [0.0], "a refused step moved time")?;
    status("a good step", inst.step(0.0, 1e-3), OK)
}

fn state_bytes(ctx: &Ctx) -> Probed {
    let inst = ctx.stepping("state-bytes")?;
    let good = inst.state_bytes()?;
    let mut random = good.clone();
    let mut seed = 0x2545_f491_4f6c_dd1du64;
    for b in random.iter_mut().skip(16) {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        *b = seed as u8;
    }
    let cases: [(&str, Vec<u8>); 5] = [
        ("empty", Vec::new()),
        ("truncated", good[..good.len() / 2].to_vec()),
        ("all 0xff", vec![0xff; good.len()]),
        ("random body", random),
        ("one byte", vec![4]),
    ];
    for (what, bytes) in cases {
        let mut s: fmi3FMUState = null_mut();
        let got = unsafe { (ctx.api.fmi3DeserializeFMUState)(inst.c, bytes.as_ptr(), bytes.len(), &mut s) };
        if got == OK {
            // A random body may still parse: then it must restore or be refused, never crash.
            let set = unsafe { (ctx.api.fmi3SetFMUState)(inst.c, s) };
            check(set == OK || set == ERROR, format!("{what}: set gave {set}"))?;
            unsafe { (ctx.api.fmi3FreeFMUState)(inst.c, &mut s) };
        } else {
            refused(what, got, &["fmi3DeserializeFMUState"])?;
        }
    }
    let mut s: fmi3FMUState = null_mut();
    unsafe {
        status("good bytes", (ctx.api.fmi3DeserializeFMUState)(inst.c, good.as_ptr(), good.len(), &mut s), OK)?;
        status("restore", (ctx.api.fmi3SetFMUState)(inst.c, s), OK)?;
        status("free", (ctx.api.fmi3FreeFMUState)(inst.c, &mut s), OK)?;
    }
    check(inst.state_bytes()? == good, "the restored state differs")
}

fn state_freed_twice(ctx: &Ctx) -> Probed {
    let inst = ctx.stepping("freed-twice")?;
    let mut s: fmi3FMUState = null_mut();
    unsafe {
        status("get", (ctx.api.fmi3GetFMUState)(inst.c, &mut s), OK)?;
        let stale = s;
        status("free", (ctx.api.fmi3FreeFMUState)(inst.c, &mut s), OK)?;
        check(s.is_null(), "the slot was not cleared")?;
        status("free NULL", (ctx.api.fmi3FreeFMUState)(inst.c, &mut s), OK)?;
        let mut again = stale;
        refused("free the stale pointer", (ctx.api.fmi3FreeFMUState)(inst.c, &mut again), &["not a live FMU state"])?;
        refused("set the stale pointer", (ctx.api.fmi3SetFMUState)(inst.c, stale), &["not a live FMU state"])?;
    }
    Ok(())
}

fn value_references(ctx: &Ctx) -> Probed {
    let inst = ctx.stepping("vrs")?;
    let mut x = 0.0;
    for (what, vr, needle) in [
        ("q_z's second element", ctx.vr("q_z") + 1, "element 2 of the array q_z"),
        ("an unknown vr", u32::MAX, "unknown value reference"),
    ] {
        refused(what, unsafe { (ctx.api.fmi3GetFloat64)(inst.c, &vr, 1, &mut x, 1) }, &[needle])?;
    }
    let n_modes = ctx.vr("nModes");
    refused(
        "Float64 of an Int32",
        unsafe { (ctx.api.fmi3GetFloat64)(inst.c, &n_modes, 1, &mut x, 1) },
        &["of type Int32, not Float64"],
    )?;
    refused(
        "nValues short",
        unsafe { (ctx.api.fmi3GetFloat64)(inst.c, &ctx.vr("w"), 1, &mut x, 1) },
        &["nValues = 1", "20 elements"],
    )
}

fn fmi2_instance(ctx: &Ctx) -> Probed {
    type Instantiate2 =
        unsafe extern "C" fn(*const c_char, i32, *const c_char, *const c_char, *const c_void, i32, i32) -> fmi3Instance;
    let callbacks = Box::leak(Box::new(fmi::fmi2::CallbackFunctions::default()));
    let guid = CString::new(tailboom::fmi::model::TAIL_BOOM.guid()).unwrap();
    // SAFETY: the same library's FMI 2.0 instantiate, with its standard signature.
    let c2 = unsafe {
        let instantiate: libloading::Symbol<Instantiate2> = ctx.lib.get(b"fmi2Instantiate").unwrap();
        instantiate(c"fmi2".as_ptr(), 1, guid.as_ptr(), null(), callbacks as *const _ as *const c_void, 0, 0)
    };
    check(!c2.is_null(), "fmi2Instantiate failed")?;
    let (vr, mut x) = (ctx.vr("tip.w"), 0.0);
    status("fmi3GetFloat64 of an FMI 2.0 instance", unsafe { (ctx.api.fmi3GetFloat64)(c2, &vr, 1, &mut x, 1) }, ERROR)?;
    status("fmi3Terminate of an FMI 2.0 instance", unsafe { (ctx.api.fmi3Terminate)(c2) }, ERROR)?;
    unsafe { (ctx.api.fmi3FreeInstance)(c2) }; // refused: the instance lives on
                                               // SAFETY: the same library's FMI 2.0 functions, with their standard signatures.
    unsafe {
        let get: libloading::Symbol<unsafe extern "C" fn(fmi3Instance, *const u32, usize, *mut f64) -> i32> =
            ctx.lib.get(b"fmi2GetReal").unwrap();
        status("the FMI 2.0 instance, still alive", get(c2, &vr, 1, &mut x), ERROR)?; // instantiated: not readable
        let free: libloading::Symbol<unsafe extern "C" fn(fmi3Instance)> = ctx.lib.get(b"fmi2FreeInstance").unwrap();
        free(c2);
    }
    Ok(())
}

fn after_terminate(ctx: &Ctx) -> Probed {
    let inst = ctx.stepping("terminated")?;
    status("step", inst.step(0.0, 1e-3), OK)?;
    status("terminate", unsafe { (ctx.api.fmi3Terminate)(inst.c) }, OK)?;
    inst.get("tip.w", 1)?;
    refused("step after terminate", inst.step(1e-3, 1e-3), &["fmi3DoStep is not allowed in terminated"])?;
    refused("set after terminate", inst.set("F_z", &[1.0]), &["fmi3SetFloat64 is not allowed in terminated"])?;
    status("reset", unsafe { (ctx.api.fmi3Reset)(inst.c) }, OK)
}

fn after_refusal(ctx: &Ctx) -> Probed {
    let inst = ctx.stepping("after-refusal")?;
    refused("bad step", inst.step(5.0, 1e-3), &["is not the FMU's time"])?;
    status("F_z", inst.set("F_z", &[1000.0]), OK)?;
    status("step", inst.step(0.0, 1e-3), OK)?;
    check(inst.get("tip.w", 1)?[0] != 0.0, "no response after a refusal")
}

fn lacking(ctx: &Ctx) -> Probed {
    let inst = ctx.stepping("lacking")?;
    let (vr, mut b, mut i) = (ctx.vr("tip.w"), 0u8, 0i8);
    unsafe {
        refused("clock", (ctx.api.fmi3GetClock)(inst.c, &vr, 1, &mut b), &["fmi3GetClock", "no clocks"])?;
        refused("Int8", (ctx.api.fmi3GetInt8)(inst.c, &vr, 1, &mut i, 1), &["fmi3GetInt8", "no Int8 variables"])?;
        refused("Int32 of a Float64", (ctx.api.fmi3SetInt32)(inst.c, &vr, 1, &3, 1), &["of type Float64, not Int32"])?;
    }
    Ok(())
}

fn model_exchange_null_arguments(ctx: &Ctx) -> Probed {
    let name = CString::new("me").unwrap();
    let c = unsafe {
        (ctx.api.fmi3InstantiateModelExchange)(
            name.as_ptr(),
            ctx.token.as_ptr(),
            null(),
            0,
            1,
            null_mut(),
            Some(logger),
        )
    };
    check(!c.is_null(), "no Model Exchange instance")?;
    let inst = Inst { ctx, c };
    let mut flags = [0u8; 4];
    let [a, b, d, e] = flags.each_mut().map(|f| f as *mut u8);
    unsafe {
        status("enter", (ctx.api.fmi3EnterInitializationMode)(c, 0, 0.0, 0.0, 0, 0.0), OK)?;
        status("exit", (ctx.api.fmi3ExitInitializationMode)(c), OK)?;
        refused(
            "update, NULL",
            (ctx.api.fmi3UpdateDiscreteStates)(c, a, b, d, e, null_mut(), null_mut()),
            &["is NULL"],
        )?;
        refused("states, NULL", (ctx.api.fmi3GetContinuousStates)(c, null_mut(), 60), &["is NULL with 60 elements"])?;
        refused("states, nx = 59", (ctx.api.fmi3GetContinuousStates)(c, [0.0; 59].as_mut_ptr(), 59), &["nx = 59"])?;
    }
    drop(inst);
    Ok(())
}

/// Every Float64 variable, an array whole with one bad element, set to NaN
/// and ±Inf in initialization mode and in step mode: refused with a line
/// naming it, the instance unchanged, and a good step after.
fn every_float64_non_finite(ctx: &Ctx) -> Probed {
    let floats = || ctx.variables.iter().filter(|v| v.kind == Kind::Float64);
    check(floats().count() > 100, "the description's Float64 variables were not all found")?;
    for step_mode in [false, true] {
        let inst = ctx.stepping_or_initializing(&format!("non-finite-{step_mode}"), step_mode)?;
        let before = inst.state_bytes()?;
        for var in floats() {
            for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
                let mut values = vec![1.0; var.len];
                values[var.len / 2] = bad;
                let st = unsafe { (ctx.api.fmi3SetFloat64)(inst.c, &var.vr, 1, values.as_ptr(), var.len) };
                // A line names the element: q_z[8], der(q[1]).
                let named = var.name.trim_end_matches(')');
                refused(&format!("{} = {bad} (step mode {step_mode})", var.name), st, &["fmi3SetFloat64", named])?;
            }
        }
        check(inst.state_bytes()? == before, format!("refused sets changed the instance (step mode {step_mode})"))?;
        if !step_mode {
            status("exit", unsafe { (ctx.api.fmi3ExitInitializationMode)(inst.c) }, OK)?;
        }
        status("a good step after the refusals", inst.step(0.0, 1e-3), OK)?;
    }
    Ok(())
}

/// Every settable Float64 variable at ±1e308 (and 1e-308), one instance
/// each: the set succeeds, then initialization either succeeds or is
/// refused with a log line, steps succeed or are refused as an overflow,
/// and every output read is finite or refused: never a crash, never a NaN.
fn every_float64_huge(ctx: &Ctx) -> Probed {
    let settable: Vec<_> = ctx.variables.iter().filter(|v| v.kind == Kind::Float64 && v.settable()).collect();
    check(settable.len() > 50, "the description's settable Float64 variables were not all found")?;
    for var in settable {
        for x in [1e308, -1e308, 1e-308] {
            let what = format!("{} = {x:e}", var.name);
            let inst = ctx.instance(&what)?;
            let values = vec![x; var.len];
            let st = unsafe { (ctx.api.fmi3SetFloat64)(inst.c, &var.vr, 1, values.as_ptr(), var.len) };
            status(&what, st, OK)?;
            unsafe {
                status("enter", (ctx.api.fmi3EnterInitializationMode)(inst.c, 0, 0.0, 0.0, 0, 0.0), OK)?;
                match (ctx.api.fmi3ExitInitializationMode)(inst.c) {
                    OK => {}
                    st => {
                        refused(&format!("exit with {what}"), st, &["fmi3ExitInitializationMode"])?;
                        continue;
                    }
                }
            }
            let mut t = 0.0;
            for h in [1e-3, 0.5, 1e3] {
                match inst.step(t, h) {
                    OK => t += h,
                    st => {
                        refused(&format!("step with {what}"), st, &["fmi3DoStep", "overflowed"])?;
                        break;
                    }
                }
                inst.outputs_finite_or_refused(&what)?;
            }
        }
    }
    Ok(())
}

/// Every Int32 and Boolean variable at the extremes of its type, in
/// initialization mode: accepted or refused with a line naming it; then
/// initialization succeeds or is refused, and a step runs or is refused.
fn every_int32_and_boolean_extreme(ctx: &Ctx) -> Probed {
    let discrete: Vec<_> = ctx.variables.iter().filter(|v| v.kind != Kind::Float64).collect();
    check(discrete.len() >= 9, "the description's Int32 and Boolean variables were not all found")?;
    for var in discrete {
        let values: &[i32] = match var.kind {
            Kind::Int32 => &[i32::MIN, -1, 0, 11, i32::MAX],
            _ => &[0, 1, 2, 255],
        };
        for &x in values {
            let what = format!("{} = {x}", var.name);
            let inst = ctx.initializing(&what)?;
            let st = unsafe {
                match var.kind {
                    Kind::Int32 => (ctx.api.fmi3SetInt32)(inst.c, &var.vr, 1, &x, 1),
                    _ => (ctx.api.fmi3SetBoolean)(inst.c, &var.vr, 1, &(x as u8), 1),
                }
            };
            if st != OK {
                refused(&what, st, &[&var.name])?;
            }
            match unsafe { (ctx.api.fmi3ExitInitializationMode)(inst.c) } {
                OK => {
                    let st = inst.step(0.0, 1e-3);
                    check(st == OK || st == ERROR, format!("{what}: a step gave status {st}"))?;
                }
                st => refused(&format!("exit with {what}"), st, &["fmi3ExitInitializationMode"])?,
            }
        }
    }
    Ok(())
}
