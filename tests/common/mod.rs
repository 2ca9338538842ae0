//! The one set of helpers of the tests that load the packed FMUs: each test
//! binary takes them with `mod common;`. The benches and examples that load
//! the library's C functions share `fmi_api.rs` and `fmi3_api.rs` from here.
#![allow(dead_code)]

pub mod children;
pub mod cs;
pub mod fmi3_api;
pub mod fmi_api;
pub mod loads_fmu;
pub mod log_lines;
pub mod modes_file;

use std::io::Read;
use std::path::{Path, PathBuf};
use std::sync::Once;

/// target/fmu/TailBoom.fmu, packed once per test binary by `cargo run
/// --release -p fmu-build` (cargo rebuilds whatever is stale, so the FMU is
/// always the sources'), unless TAILBOOM_NO_FMU_BUILD is set and it exists.
/// The same run packs RotorLoad.fmu and both FMI 3.0 FMUs beside it.
pub fn packed_fmu() -> PathBuf {
    static BUILD: Once = Once::new();
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let fmu = root.join("target/fmu/TailBoom.fmu");
    BUILD.call_once(|| {
        if std::env::var_os("TAILBOOM_NO_FMU_BUILD").is_some() && fmu.exists() {
            return;
        }
        let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
        let status = std::process::Command::new(cargo)
            .current_dir(&root)
            .args(["run", "--quiet", "--release", "-p", "fmu-build"])
            .status()
            .expect("running fmu-build");
        assert!(status.success(), "cargo run --release -p fmu-build failed");
    });
    assert!(fmu.exists(), "{} was not built", fmu.display());
    fmu
}

/// target/fmu/fmi3/TailBoom.fmu, packed with the FMI 2.0 one.
pub fn packed_fmi3_fmu() -> PathBuf {
    packed_fmu().parent().expect("target/fmu").join("fmi3/TailBoom.fmu")
}

/// Unpacks `entries` (path in the FMU, file name) of `fmu` into a fresh
/// directory of the system's temporary one named after `tag` and this
/// process. (fmu-build renames a finished FMU into place, so a concurrent
/// build never shows a half-written one.)
pub fn unpack(fmu: &Path, tag: &str, entries: &[(&str, &str)]) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("tailboom-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let file = std::fs::File::open(fmu).unwrap_or_else(|e| panic!("{}: {e}", fmu.display()));
    let mut zip = zip::ZipArchive::new(file).unwrap_or_else(|e| panic!("{}: {e}", fmu.display()));
    for (entry, name) in entries {
        let mut data = Vec::new();
        zip.by_name(entry).and_then(|mut f| Ok(f.read_to_end(&mut data)?)).unwrap_or_else(|e| panic!("{entry}: {e}"));
        std::fs::write(dir.join(name), data).unwrap();
    }
    dir
}
