//! Modal model files for the tests of `modes.file`: a small valid one
//! (docs/modes-file.md), its broken variants, and a packed `--modes` FMU.
#![allow(dead_code)]

use serde_json::{json, Value};
use std::path::{Path, PathBuf};

/// A valid tailboom-modes file: a 4 m boom of 9 stations, 30 kg/m and a
/// 10 kg mass at the tip, with two vertical modes, a lateral and a
/// torsional one. `frequency` scales every mode's frequency (another file,
/// another digest).
pub fn valid(frequency: f64) -> Value {
    let stations: Vec<f64> = (0..9).map(|k| 0.5 * f64::from(k)).collect();
    let per_station = |f: &dyn Fn(f64) -> f64| stations.iter().map(|&x| f(x / 4.0)).collect::<Vec<f64>>();
    let zero = per_station(&|_| 0.0);
    let (bend, bend_slope) = (per_station(&|s| s * s), per_station(&|s| 2.0 * s / 4.0));
    let (second, second_slope) =
        (per_station(&|s| s * s - 1.3 * s * s * s), per_station(&|s| (2.0 * s - 3.9 * s * s) / 4.0));
    let mode = |f: f64, damping: Value, gm: f64, [w, w_slope, v, v_slope, phi]: [&Vec<f64>; 5]| {
        json!({"frequency_hz": f * frequency, "damping": damping, "generalised_mass": gm,
               "w": w, "w_slope": w_slope, "v": v, "v_slope": v_slope, "phi": phi})
    };
    json!({
        "format": "tailboom-modes",
        "version": 1,
        "name": "test boom",
        "source": "tests/common/modes_file.rs",
        "length": 4.0,
        "stations": stations,
        "mass": {
            "total": 130.0,
            "distributed": per_station(&|_| 30.0),
            "polar": per_station(&|_| 0.5),
            "lumped": [{"x": 4.0, "mass": 10.0, "y": 0.0, "z": 0.5, "J": 1.0, "Jx": 1.0}],
        },
        "section": {
            "EI_z": per_station(&|_| 2.0e7),
            "EI_y": per_station(&|_| 2.0e7),
            "c_z": per_station(&|_| 0.22),
            "c_y": per_station(&|_| 0.22),
            "shear_per_torque": per_station(&|_| 5000.0),
        },
        "normalisation": "generalised mass",
        "modes": [
            mode(7.8, Value::Null, 30.0, [&bend, &bend_slope, &zero, &zero, &zero]),
            mode(7.8, json!(0.02), 30.0, [&zero, &zero, &bend, &bend_slope, &zero]),
            mode(48.7, Value::Null, 25.0, [&second, &second_slope, &zero, &zero, &zero]),
            mode(129.5, Value::Null, 2.0, [&zero, &zero, &zero, &zero, &per_station(&|s| s)]),
        ],
    })
}

/// A broken file: its name, its text, and what the refusal must name.
pub struct Broken {
    pub file: &'static str,
    pub text: String,
    pub needles: &'static [&'static str],
}

/// One broken file for each rule of the format a test must see refused.
pub fn broken() -> Vec<Broken> {
    let edit = |f: &dyn Fn(&mut Value)| {
        let mut v = valid(1.0);
        f(&mut v);
        serde_json::to_string_pretty(&v).unwrap()
    };
    let text = serde_json::to_string_pretty(&valid(1.0)).unwrap();
    let at = text.find("0.5,").expect("a station");
    let overflow = format!("{}1e999,{}", &text[..at], &text[at + 4..]);
    vec![
        Broken { file: "not-json.json", text: "not a modal model".into(), needles: &["(the JSON) = line 1"] },
        Broken {
            file: "format.json",
            text: edit(&|v| v["format"] = json!("nastran")),
            needles: &["format = \"nastran\"", "must be \"tailboom-modes\""],
        },
        Broken { file: "version.json", text: edit(&|v| v["version"] = json!(2)), needles: &["version = 2"] },
        Broken {
            file: "order.json",
            text: edit(&|v| v["stations"][4] = json!(1.4)),
            needles: &["stations[4] = 1.4", "must increase strictly"],
        },
        Broken {
            file: "shape.json",
            text: edit(&|v| {
                v["modes"][1]["v"].as_array_mut().unwrap().pop();
            }),
            needles: &["modes[1].v = 8 values", "one value per station (9)"],
        },
        Broken { file: "overflow.json", text: overflow, needles: &["(the JSON) = line", "number out of range"] },
        Broken {
            file: "frequency.json",
            text: edit(&|v| v["modes"][3]["frequency_hz"] = json!(-2.0)),
            needles: &["modes[3].frequency_hz = -2", "must be finite and > 0 [Hz]"],
        },
        Broken {
            file: "mass.json",
            text: edit(&|v| v["modes"][0]["generalised_mass"] = json!(0.0)),
            needles: &["modes[0].generalised_mass = 0", "must be finite and > 0"],
        },
        Broken {
            file: "damping.json",
            text: edit(&|v| v["modes"][1]["damping"] = json!(1.0)),
            needles: &["modes[1].damping = 1", "in [0, 1)"],
        },
        Broken {
            file: "length.json",
            text: edit(&|v| v["length"] = json!(-4.0)),
            needles: &["length = -4", "must be finite and > 0 [m]"],
        },
    ]
}

/// Writes `text` as `dir/name`, `dir` made if need be.
pub fn write(dir: &Path, name: &str, text: &str) -> PathBuf {
    std::fs::create_dir_all(dir).unwrap();
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    path
}

/// A fresh folder of the system's temporary one, named after `tag` and this process.
pub fn temp_dir(tag: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("tailboom-modes-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// Runs `cargo run --release -p fmu-build -- ARGS`: its status and stderr.
pub fn fmu_build(args: &[&str]) -> (bool, String) {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let out = std::process::Command::new(cargo)
        .current_dir(&root)
        .args(["run", "--quiet", "--release", "-p", "fmu-build", "--"])
        .args(args)
        .output()
        .expect("running fmu-build");
    (out.status.success(), String::from_utf8_lossy(&out.stderr).into_owned())
}

/// target/fmu/NAME.fmu (FMI 2.0) and target/fmu/fmi3/NAME.fmu, packed by
/// `fmu-build --modes FILE --name NAME`.
pub fn packed_modes_fmu(file: &Path, name: &str) -> (PathBuf, PathBuf) {
    let (ok, stderr) = fmu_build(&["--modes", file.to_str().unwrap(), "--name", name]);
    assert!(ok, "fmu-build --modes {} --name {name} failed: {stderr}", file.display());
    let fmu = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("target/fmu");
    (fmu.join(format!("{name}.fmu")), fmu.join(format!("fmi3/{name}.fmu")))
}
