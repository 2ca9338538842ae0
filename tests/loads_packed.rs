//! The packed load-file variants of `fmu-build` loaded by the `fmi` crate,
//! a real importer: `--loads FILE [--period P] --name NAME` runs as the
//! default TailBoom.fmu with `loads.file` (and `loads.period`) set to the
//! same file, to the bit; `--modes M --loads F --period P --name NAME`
//! carries both files and runs as the default FMU with the three set; a bad combination of
//! flags is refused before anything is packed.

mod common;

use common::loads_fmu::{bare, OUTPUTS, WAKE};
use common::modes_file::{fmu_build, temp_dir, valid, write};
use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common, InstanceCS};
use fmi::traits::FmiImport;
use std::ffi::CString;
use std::path::{Path, PathBuf};
use tailboom::fmi::model::TAIL_BOOM;

fn import(fmu: &Path) -> Fmi2Import {
    fmi::import::from_path(fmu).unwrap_or_else(|e| panic!("import {}: {e}", fmu.display()))
}

fn vr(imp: &Fmi2Import, name: &str) -> u32 {
    imp.model_description().model_variable_by_name(name).expect(name).value_reference
}

/// target/fmu/NAME.fmu, packed by `fmu-build ARGS --name NAME`.
fn packed(args: &[&str], name: &str) -> PathBuf {
    let (ok, stderr) = fmu_build(&[args, &["--name", name]].concat());
    assert!(ok, "fmu-build {args:?} --name {name} failed: {stderr}");
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join(format!("target/fmu/{name}.fmu"))
}

/// What a test sets before initialization: strings and integers by name.
#[derive(Default)]
struct Set<'a> {
    strings: Vec<(&'a str, String)>,
    integers: Vec<(&'a str, i32)>,
}

/// An instance of `imp` after `set`, ζ = 0.02 from a periodic start, in initialization mode.
fn entered(imp: &Fmi2Import, tag: &str, set: &Set) -> InstanceCS {
    let mut inst = imp.instantiate_cs(tag, false, true).expect("instantiate");
    inst.setup_experiment(None, 0.0, None).unwrap();
    inst.enter_initialization_mode().unwrap();
    for (name, value) in &set.strings {
        inst.set_string(&[vr(imp, name)], &[CString::new(value.as_str()).unwrap()]).unwrap();
    }
    let integers = set.integers.iter().chain(&[("initialState", 3)]);
    for &(name, value) in integers {
        inst.set_integer(&[vr(imp, name)], &[value]).unwrap();
    }
    inst.set_real(&[vr(imp, "zeta")], &[0.02]).unwrap();
    inst
}

/// 300 steps of 1 ms from initialization mode: [`OUTPUTS`] after each, as bits.
fn run(imp: &Fmi2Import, mut inst: InstanceCS) -> Vec<[u64; 6]> {
    inst.exit_initialization_mode().unwrap();
    let vrs = OUTPUTS.map(|n| vr(imp, n));
    let h = 1e-3;
    (0..300)
        .map(|k| {
            inst.do_step(k as f64 * h, h, true).unwrap();
            let mut out = [0.0; 6];
            inst.get_real(&vrs, &mut out).unwrap();
            out.map(f64::to_bits)
        })
        .collect()
}

/// A string parameter's value in `inst`.
fn string(imp: &Fmi2Import, inst: &mut InstanceCS, name: &str) -> String {
    let mut got = [CString::default()];
    inst.get_string(&[vr(imp, name)], &mut got).unwrap();
    got[0].to_str().unwrap().to_string()
}

fn integer(imp: &Fmi2Import, inst: &mut InstanceCS, name: &str) -> i32 {
    let mut got = [0];
    inst.get_integer(&[vr(imp, name)], &mut got).unwrap();
    got[0]
}

#[test]
fn a_packed_loads_variant_runs_as_the_default_fmu_with_loads_file_set_to_the_bit() {
    let dir = temp_dir("packed-loads");
    let file = write(&dir, "bare-wake.csv", &bare(WAKE));
    let fmu = packed(&["--loads", file.to_str().unwrap(), "--period", "revolution"], "LoadsTestBoom");
    let variant = import(&fmu);
    let md = variant.model_description();
    assert_ne!(md.guid, TAIL_BOOM.guid(), "a variant of its own");
    let about = md.description.as_deref().unwrap_or_default();
    assert!(
        about.starts_with("TailBoom under the periodic load file bare-wake.csv (36 azimuths, 14 stations"),
        "{about}"
    );
    assert_eq!(std::fs::read_to_string(variant.resource_path().join("bare-wake.csv")).unwrap(), bare(WAKE));

    let mut inst = entered(&variant, "packed", &Set::default());
    assert_eq!(string(&variant, &mut inst, "loads.file"), "bare-wake.csv", "the start value names the file");
    assert_eq!(integer(&variant, &mut inst, "loads.period"), 1, "--period revolution starts loads.period at 1");
    let packed_run = run(&variant, inst);
    assert!(packed_run.iter().any(|r| r[1] != 0.0_f64.to_bits()), "the file loads the lateral plane");

    let default = import(&common::packed_fmu());
    let set =
        Set { strings: vec![("loads.file", file.to_str().unwrap().to_string())], integers: vec![("loads.period", 1)] };
    assert_eq!(run(&default, entered(&default, "default", &set)), packed_run, "the default FMU, loads.file set");
    // the packed file's period is the parameter's: without it the default FMU refuses the bare file
    let mut alone = entered(&default, "no-period", &Set { strings: set.strings.clone(), ..Set::default() });
    assert!(alone.exit_initialization_mode().is_err(), "a file without a period accepted");
}

#[test]
fn a_variant_with_a_modal_model_file_a_load_file_and_its_period_carries_them_and_runs_as_them_set() {
    let dir = temp_dir("packed-both");
    let boom = write(&dir, "boom.json", &serde_json::to_string_pretty(&valid(1.0)).unwrap());
    let wake = write(&dir, "wake.csv", &bare(WAKE));
    let args = ["--modes", boom.to_str().unwrap(), "--loads", wake.to_str().unwrap(), "--period", "revolution"];
    let fmu = packed(&args, "BothTestBoom");
    let variant = import(&fmu);
    let about = variant.model_description().description.as_deref().unwrap_or_default().to_string();
    assert!(about.starts_with("TailBoom of test boom: tests/common/modes_file.rs (model sha256 "), "{about}");
    assert!(about.contains(", under the periodic load file wake.csv (36 azimuths, 14 stations, sha256 "), "{about}");
    for (name, path) in [("boom.json", &boom), ("wake.csv", &wake)] {
        let carried = std::fs::read(variant.resource_path().join(name)).unwrap();
        assert_eq!(carried, std::fs::read(path).unwrap(), "{name} in resources/");
    }
    let mut inst = entered(&variant, "both", &Set::default());
    assert_eq!(string(&variant, &mut inst, "modes.file"), "boom.json");
    assert_eq!(string(&variant, &mut inst, "loads.file"), "wake.csv");
    assert_eq!(integer(&variant, &mut inst, "loads.period"), 1, "--period revolution");
    let mut f1 = [0.0];
    inst.get_real(&[vr(&variant, "f[1]")], &mut f1).unwrap();
    assert!((f1[0] - 7.8).abs() <= 1e-12 * 7.8, "the boom is the modal model file's: f[1] = {}", f1[0]);
    let both_run = run(&variant, inst);

    let default = import(&common::packed_fmu());
    let path = |p: &Path| p.to_str().unwrap().to_string();
    let period = vec![("loads.period", 1)];
    let set = Set { strings: vec![("modes.file", path(&boom)), ("loads.file", path(&wake))], integers: period.clone() };
    assert_eq!(run(&default, entered(&default, "default-both", &set)), both_run, "both files set on the default FMU");
    let loads_only = Set { strings: vec![("loads.file", path(&wake))], integers: period };
    assert_ne!(run(&default, entered(&default, "loads-only", &loads_only)), both_run, "the modal model file acts");
}

#[test]
fn fmu_build_refuses_a_bad_combination_of_file_flags_by_flag_and_value() {
    let dir = temp_dir("packed-refused");
    let wake = write(&dir, "wake.csv", WAKE);
    let boom = write(&dir, "boom.json", &serde_json::to_string_pretty(&valid(1.0)).unwrap());
    let same = write(&dir.join("other"), "wake.csv", &serde_json::to_string_pretty(&valid(1.0)).unwrap());
    let (wake, boom, same) = (wake.to_str().unwrap(), boom.to_str().unwrap(), same.to_str().unwrap());
    let cases: [(&[&str], &str); 5] = [
        (&["--modes", boom, "--period", "revolution", "--name", "A"], "--period goes with --loads FILE.csv"),
        (&["--loads", wake, "--period", "sideways", "--name", "B"], "--period sideways: revolution or blade-passage"),
        (&["--loads", wake, "--period", "blade-passage", "--name", "C"], "period = revolution, and loads.period = 2"),
        (&["--modes", same, "--loads", wake, "--name", "D"], "one name in resources/, wake.csv: rename one"),
        (&["--loads", wake, "--loads", wake, "--name", "E"], "--loads twice before a --name"),
    ];
    for (args, needle) in cases {
        let (ok, stderr) = fmu_build(args);
        assert!(!ok, "{args:?} packed");
        assert!(stderr.contains(needle), "{args:?}: {needle:?} not in {stderr}");
    }
}
