//! An in-process TailBoom instance through the FMI 2.0 C functions (the
//! rlib), for the tests of `loads.file` and `loads.period`: instantiated
//! with `dir` as its resources, its log recorded (`log_lines`).
#![allow(dead_code)]

use super::log_lines::{init_logging, lines};
use fmi::fmi2::CallbackFunctions;
use log::Level;
use std::ffi::CString;
use std::path::Path;
use tailboom::fmi::abi::*;
use tailboom::fmi::model::TAIL_BOOM;
use tailboom::fmi::variables::by_name;

pub const OK: fmi2Status = 0;
pub const ERROR: fmi2Status = 3;

/// The made-up wake of README's example: a revolution, 36 azimuths, 14 stations.
pub const WAKE: &str = include_str!("../data/loads/wake_lag.csv");

/// The outputs the tests compare: tip and root of every plane.
pub const OUTPUTS: [&str; 6] = ["tip.w", "tip.v", "tip.phi", "root.M", "root.M_lat", "root.Q"];

/// `text` without its `# period = …` line.
pub fn bare(text: &str) -> String {
    let lines: Vec<&str> = text.lines().filter(|l| !l.trim_start().starts_with("# period")).collect();
    assert!(lines.len() < text.lines().count(), "the text had a period line");
    lines.join("\n") + "\n"
}

pub fn vr(name: &str) -> u32 {
    by_name(name).unwrap_or_else(|| panic!("no variable {name}")).vr
}

pub struct Fmu {
    pub c: fmi2Component,
    pub name: String,
}

impl Fmu {
    pub fn new(name: &str, dir: &Path) -> Fmu {
        init_logging();
        let cb: &'static CallbackFunctions = Box::leak(Box::new(CallbackFunctions::default()));
        let callbacks = cb as *const CallbackFunctions as *const fmi2CallbackFunctions;
        let (cname, guid) = (CString::new(name).unwrap(), CString::new(TAIL_BOOM.guid()).unwrap());
        let uri = CString::new(format!("file://{}", dir.display())).unwrap();
        let c = unsafe { fmi2Instantiate(cname.as_ptr(), 1, guid.as_ptr(), uri.as_ptr(), callbacks, 0, 1) };
        assert!(!c.is_null(), "{:?}", lines(name));
        Fmu { c, name: name.into() }
    }

    pub fn set_file(&self, value: &str) -> fmi2Status {
        let value = CString::new(value).unwrap();
        unsafe { fmi2SetString(self.c, &vr("loads.file"), 1, &value.as_ptr()) }
    }

    pub fn set_real(&self, name: &str, x: f64) {
        assert_eq!(unsafe { fmi2SetReal(self.c, &vr(name), 1, &x) }, OK);
    }

    pub fn set_int(&self, name: &str, n: i32) {
        assert_eq!(unsafe { fmi2SetInteger(self.c, &vr(name), 1, &n) }, OK);
    }

    pub fn enter(&self) {
        assert_eq!(unsafe { fmi2SetupExperiment(self.c, 0, 0.0, 0.0, 0, 0.0) }, OK);
        assert_eq!(unsafe { fmi2EnterInitializationMode(self.c) }, OK);
    }

    pub fn exit(&self) -> fmi2Status {
        unsafe { fmi2ExitInitializationMode(self.c) }
    }

    #[track_caller]
    pub fn step(&self, t: f64, h: f64) {
        assert_eq!(unsafe { fmi2DoStep(self.c, t, h, 1) }, OK, "{:?}", lines(&self.name));
    }

    pub fn get(&self, name: &str) -> f64 {
        let mut x = f64::NAN;
        assert_eq!(unsafe { fmi2GetReal(self.c, &vr(name), 1, &mut x) }, OK);
        x
    }

    /// The lines logged since the first `before`.
    pub fn new_lines(&self, before: usize) -> Vec<(Level, String)> {
        lines(&self.name)[before..].to_vec()
    }

    /// Every line logged so far.
    pub fn logged(&self) -> Vec<(Level, String)> {
        lines(&self.name)
    }

    /// `steps` steps of `h` from t = 0, [`OUTPUTS`] after each, as bits.
    pub fn run(&self, steps: usize, h: f64) -> Vec<[u64; 6]> {
        (0..steps)
            .map(|k| {
                self.step(k as f64 * h, h);
                OUTPUTS.map(|n| self.get(n).to_bits())
            })
            .collect()
    }
}

impl Drop for Fmu {
    fn drop(&mut self) {
        unsafe { fmi2FreeInstance(self.c) };
    }
}
