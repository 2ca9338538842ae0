//! The one set of helpers of the CLI's tests: the built `tailboom` command,
//! run from the workspace root (where target/fmu/TailBoom.fmu lives; the CLI
//! packs it first if it is missing), a fresh output folder, and CSV reading.
#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

pub fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..")
}

pub fn run(args: &[&str]) -> Output {
    let out = Command::new(env!("CARGO_BIN_EXE_tailboom")).args(args).current_dir(root()).output();
    out.expect("running tailboom")
}

/// What `tailboom args` printed, asserting it succeeded.
pub fn tailboom(args: &[&str]) -> String {
    let out = run(args);
    let stdout = String::from_utf8(out.stdout).expect("utf-8 output");
    assert!(out.status.success(), "tailboom {args:?} failed:\n{stdout}\n{}", String::from_utf8_lossy(&out.stderr));
    stdout
}

/// What `tailboom args` wrote to stderr, asserting it failed.
pub fn refused(args: &[&str]) -> String {
    let out = run(args);
    let stderr = String::from_utf8_lossy(&out.stderr).into_owned();
    assert!(!out.status.success(), "tailboom {args:?} succeeded; stderr: {stderr}");
    stderr
}

/// An empty folder of the system's temporary one, for this process and `name`.
pub fn dir(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("tailboom-cli-test-{}-{name}", std::process::id()));
    std::fs::remove_dir_all(&dir).ok();
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// A CSV file as (header, rows of fields).
pub fn read(path: &Path) -> (Vec<String>, Vec<Vec<String>>) {
    let mut r = csv::Reader::from_path(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let header = r.headers().unwrap().iter().map(String::from).collect();
    (header, r.records().map(|rec| rec.unwrap().iter().map(String::from).collect()).collect())
}

pub fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

/// A 15 kg fin at the tip, its centre of gravity 0.6 m above the axis and
/// 0.2 m aside, Jx = 0.5 kg·m²: `--set` arguments coupling all three planes.
pub const FIN: [&str; 10] = [
    "--set",
    "mass[1].m=15",
    "--set",
    "mass[1].x=4",
    "--set",
    "mass[1].z=0.6",
    "--set",
    "mass[1].y=0.2",
    "--set",
    "mass[1].Jx=0.5",
];
