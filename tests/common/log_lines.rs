//! A `log` backend that records what the FMU logged, for the tests that
//! assert a refused call left a line (the `fmi` crate's C logger forwards
//! FMU messages to `log`, target = instance name).
#![allow(dead_code)]

use log::{Level, Log, Metadata, Record};
use std::sync::Mutex;

/// Every message the FMU sent: (instance name, level, message).
pub static LINES: Mutex<Vec<(String, Level, String)>> = Mutex::new(Vec::new());

pub struct Recorder;

impl Log for Recorder {
    fn enabled(&self, _: &Metadata) -> bool {
        true
    }

    fn log(&self, record: &Record) {
        let line = (record.target().to_string(), record.level(), record.args().to_string());
        LINES.lock().unwrap_or_else(|e| e.into_inner()).push(line);
    }

    fn flush(&self) {}
}

pub static RECORDER: Recorder = Recorder;

/// Makes [`RECORDER`] the logger, once per test binary.
pub fn init_logging() {
    static ONCE: std::sync::Once = std::sync::Once::new();
    ONCE.call_once(|| {
        log::set_logger(&RECORDER).expect("no other logger in this test binary");
        log::set_max_level(log::LevelFilter::Trace);
    });
}

/// The messages logged so far by the instance called `name`.
pub fn lines(name: &str) -> Vec<(Level, String)> {
    let all = LINES.lock().unwrap_or_else(|e| e.into_inner());
    all.iter().filter(|(t, _, _)| t == name).map(|(_, l, m)| (*l, m.clone())).collect()
}
