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
