//! `tailboom modes --file --test --export`: a shake test's frequencies and
//! damping in a modal model file. The test is made from the exported model's
//! own shapes at a few stations (scaled and signed as a test would, listed
//! in another order, frequencies shifted by known amounts), so each test
//! mode has one right model mode; the updated file must carry the test's
//! values on exactly those modes, and the model's shapes bit for bit.

mod common;
use common::{dir, refused, s, tailboom, FIN};
use std::path::{Path, PathBuf};
use tailboom::physics::model_file::{interpolate, FileMode, ModalModel, Model};

/// A tapered boom with an offset tip mass (common's FIN): its modes couple all three planes.
const BOOM: [&str; 6] = ["--set", "taper=true", "--set", "nModes=4", "--set", "nModesTorsion=2"];

/// The measured values: (component, x [m]).
const DOFS: [(&str, f64); 12] = [
    ("w", 0.8),
    ("v", 0.8),
    ("w", 1.7),
    ("v", 1.7),
    ("w", 2.5),
    ("phi", 2.5),
    ("v", 2.5),
    ("w", 3.3),
    ("v", 3.3),
    ("w", 4.0),
    ("v", 4.0),
    ("phi", 4.0),
];

/// The test's rows: (the model mode it is, 0-based; frequency factor; damping).
const ROWS: [(usize, f64, f64); 10] = [
    (7, 1.03, 0.012),
    (2, 0.98, 0.020),
    (9, 1.01, 0.008),
    (0, 1.05, 0.015),
    (4, 0.97, 0.031),
    (1, 1.00, 0.018),
    (8, 0.96, 0.011),
    (3, 1.02, 0.025),
    (6, 1.04, 0.009),
    (5, 0.99, 0.014),
];

fn model(path: &Path) -> ModalModel {
    Model::parse(&std::fs::read_to_string(path).unwrap()).unwrap_or_else(|e| panic!("{}: {e}", path.display())).file
}

/// The exported boom (once per test: each has its own folder).
fn export(out: &Path) -> (PathBuf, ModalModel) {
    let path = out.join("m.json");
    let mut args = vec!["modes"];
    args.extend(BOOM);
    args.extend(FIN);
    args.extend(["--out", s(out), "--export", s(&path)]);
    tailboom(&args);
    let m = model(&path);
    assert_eq!(m.modes.len(), 10);
    (path, m)
}

/// A model mode's shape at the measured values, as the CLI reads it.
fn shape(m: &ModalModel, mode: &FileMode) -> Vec<f64> {
    let x = &m.stations;
    let value = |&(c, at): &(&str, f64)| match c {
        "w" => interpolate(x, &mode.w, Some(&mode.w_slope), at),
        "v" => interpolate(x, &mode.v, Some(&mode.v_slope), at),
        _ => interpolate(x, &mode.phi, mode.phi_slope.as_deref(), at),
    };
    DOFS.iter().map(value).collect()
}

fn header() -> String {
    let dofs: Vec<String> = DOFS.iter().map(|(c, x)| format!("{c}@{x}")).collect();
    format!("mode,frequency_hz,damping,{}\n", dofs.join(","))
}

fn row(number: usize, f: f64, zeta: f64, shape: &[f64]) -> String {
    let values: Vec<String> = shape.iter().map(|v| format!("{v:?}")).collect();
    format!("{number},{f:?},{zeta:?},{}\n", values.join(","))
}

/// The printed pair rows: the first token a model mode number, then seven
/// columns (f model, test mode, f test, Δf, ζ model, ζ test, MAC) and the note.
fn pair_rows(text: &str) -> Vec<Vec<String>> {
    let table = text.split("Model beside shake test").nth(1).unwrap_or_else(|| panic!("no pair table in\n{text}"));
    let rows = table.lines().map(|l| l.split_whitespace().map(String::from).collect::<Vec<_>>());
    rows.filter(|t| t.len() >= 8 && t[0].parse::<usize>().is_ok() && t[1].parse::<f64>().is_ok()).collect()
}

/// The updated file's mode that is the model's `mode`: the same shapes and
/// generalised mass, bit for bit (exactly one).
fn same_shapes<'a>(updated: &'a ModalModel, mode: &FileMode) -> &'a FileMode {
    let same = |u: &&FileMode| {
        u.generalised_mass.to_bits() == mode.generalised_mass.to_bits()
            && u.fields().zip(mode.fields()).all(|((a, u), (b, m))| {
                a == b && u.len() == m.len() && u.iter().zip(m).all(|(p, q)| p.to_bits() == q.to_bits())
            })
            && u.fields().count() == mode.fields().count()
    };
    let found: Vec<&FileMode> = updated.modes.iter().filter(same).collect();
    assert_eq!(found.len(), 1, "the model's mode at {} Hz in the updated file", mode.frequency_hz);
    found[0]
}

#[test]
fn a_shake_test_pairs_by_mac_and_replaces_frequencies_and_damping() {
    let out = dir("shake");
    let (m_path, m) = export(&out);
    // scaled and signed per mode as a test's normalisation would: MAC does not see it
    let mut csv = header();
    for (k, &(j, factor, zeta)) in ROWS.iter().enumerate() {
        let scale = if k % 2 == 0 { -2.5e3 } else { 0.7 };
        let shape: Vec<f64> = shape(&m, &m.modes[j]).iter().map(|v| scale * v).collect();
        csv += &row(k + 1, factor * m.modes[j].frequency_hz, zeta, &shape);
    }
    let (t_path, u_path) = (out.join("t.csv"), out.join("u.json"));
    std::fs::write(&t_path, csv).unwrap();
    let text = tailboom(&["modes", "--file", s(&m_path), "--test", s(&t_path), "--export", s(&u_path)]);
    // every model mode is paired with its own test mode, MAC > 0.99, and applied
    let rows = pair_rows(&text);
    assert_eq!(rows.len(), 10, "{text}");
    for r in &rows {
        let (model_mode, test_mode): (usize, usize) = (r[0].parse().unwrap(), r[2].parse().unwrap());
        assert_eq!(ROWS[test_mode - 1].0 + 1, model_mode, "test mode {test_mode}: {r:?}\n{text}");
        let mac: f64 = r[7].parse().unwrap();
        assert!(mac > 0.99 && r.len() == 8, "{r:?}");
        let df: f64 = r[4].parse().unwrap();
        assert!((df - 100.0 * (ROWS[test_mode - 1].1 - 1.0)).abs() < 0.006, "Δf {r:?}");
    }
    assert!(text.contains("10 of 10 model modes take the test's frequency and damping"), "{text}");
    let u = model(&u_path);
    assert!(u.source.starts_with(&m.source), "{}", u.source);
    assert!(u.source.ends_with("; frequencies and damping from shake test t.csv (10 modes paired by MAC)"));
    assert!(u.modes.windows(2).all(|w| w[0].frequency_hz <= w[1].frequency_hz), "by frequency");
    for &(j, factor, zeta) in &ROWS {
        let mode = same_shapes(&u, &m.modes[j]);
        assert_eq!((mode.frequency_hz, mode.damping), (factor * m.modes[j].frequency_hz, Some(zeta)));
    }
    // the shifts reorder the modes: the file says so, and is re-sorted
    assert!(text.contains("re-sorted by frequency"), "{text}");
    let (mut u_rest, mut m_rest) = (u.clone(), m.clone());
    (u_rest.modes, u_rest.source, m_rest.modes, m_rest.source) = (vec![], String::new(), vec![], String::new());
    assert_eq!(u_rest, m_rest, "all but the modes and the source are the model's");
}

#[test]
fn a_poor_mac_is_reported_and_not_applied_and_unpaired_modes_keep_theirs() {
    let out = dir("shake-partial");
    let (m_path, m) = export(&out);
    let (a, b) = (shape(&m, &m.modes[2]), shape(&m, &m.modes[3]));
    let norm = |v: &[f64]| v.iter().map(|x| x * x).sum::<f64>().sqrt();
    // half one mode, half another: no model mode is that one
    let mixed: Vec<f64> = a.iter().zip(&b).map(|(p, q)| p / norm(&a) + q / norm(&b)).collect();
    let csv =
        header() + &row(1, 1.1 * m.modes[0].frequency_hz, 0.02, &shape(&m, &m.modes[0])) + &row(2, 50.0, 0.03, &mixed);
    let (t_path, u_path) = (out.join("t.csv"), out.join("u.json"));
    std::fs::write(&t_path, csv).unwrap();
    let text = tailboom(&["modes", "--file", s(&m_path), "--test", s(&t_path), "--export", s(&u_path)]);
    let rows = pair_rows(&text);
    assert_eq!(rows.len(), 10, "{text}");
    let poor = rows.iter().find(|r| r[2] == "2").unwrap_or_else(|| panic!("test mode 2 unpaired\n{text}"));
    let mac: f64 = poor[7].parse().unwrap();
    assert!(mac < 0.6 && poor.join(" ").contains("not applied"), "{poor:?}");
    let kept = rows.iter().filter(|r| r[2] == "–" && r.join(" ").contains("not in the test: model values kept"));
    assert_eq!(kept.count(), 8, "{text}");
    assert!(text.contains("1 of 10 model modes take the test's frequency and damping"), "{text}");
    let u = model(&u_path);
    assert!(u.source.ends_with("(1 modes paired by MAC)"), "{}", u.source);
    for (j, mode) in m.modes.iter().enumerate() {
        let updated = same_shapes(&u, mode);
        let expected = if j == 0 { (1.1 * mode.frequency_hz, Some(0.02)) } else { (mode.frequency_hz, mode.damping) };
        assert_eq!((updated.frequency_hz, updated.damping), expected, "model mode {}", j + 1);
    }
    // a lower threshold takes the poor pair too
    let low = tailboom(&["modes", "--file", s(&m_path), "--test", s(&t_path), "--min-mac", "0.3"]);
    assert!(low.contains("2 of 10 model modes take"), "{low}");
}

#[test]
fn a_test_without_shapes_pairs_by_the_model_mode_number() {
    let out = dir("shake-numbers");
    let (m_path, m) = export(&out);
    let t_path = out.join("t.csv");
    std::fs::write(&t_path, "mode,frequency_hz,damping\n2,3.5,0.04\n1,3.0,0.05\n").unwrap();
    let u_path = out.join("u.json");
    let text = tailboom(&["modes", "--file", s(&m_path), "--test", s(&t_path), "--export", s(&u_path)]);
    let rows = pair_rows(&text);
    let first = rows.iter().find(|r| r[0] == "1").unwrap();
    assert_eq!((first[2].as_str(), first[3].as_str(), first[7].as_str()), ("1", "3.0000", "–"), "{text}");
    let u = model(&u_path);
    assert!(u.source.ends_with("(2 modes paired by mode number)"), "{}", u.source);
    assert_eq!((u.modes[0].frequency_hz, u.modes[0].damping), (3.0, Some(0.05)));
    assert_eq!((u.modes[1].frequency_hz, u.modes[1].damping), (3.5, Some(0.04)));
    assert_eq!(u.modes[2..], m.modes[2..]);
}

#[test]
fn a_model_file_lists_its_modes() {
    let out = dir("shake-list");
    let (m_path, m) = export(&out);
    let text = tailboom(&["modes", "--file", s(&m_path)]);
    let rows: Vec<Vec<&str>> = text
        .lines()
        .map(|l| l.split_whitespace().collect::<Vec<_>>())
        .filter(|t| t.len() > 4 && t[0].parse::<usize>().is_ok())
        .collect();
    assert_eq!(rows.len(), 10, "{text}");
    for (r, mode) in rows.iter().zip(&m.modes) {
        assert!((r[1].parse::<f64>().unwrap() - mode.frequency_hz).abs() < 1e-4, "{r:?}");
        assert_eq!(r[2], "–", "the export's damping is null (the FMU's zeta)");
        assert!((r[3].parse::<f64>().unwrap() / mode.generalised_mass - 1.0).abs() < 1e-5, "{r:?}");
    }
    // the first mode is the vertical one (the offset mass couples a little of the others in)
    assert!(rows[0][4..].join(" ").starts_with("vertical bending"), "{:?}", rows[0]);
    assert!(rows.iter().any(|r| r[4] == "torsion"), "{text}");
}

/// Runs the CLI on a test file with `csv` as its text; its one-line error.
fn error_of(out: &Path, m_path: &Path, csv: &str) -> String {
    let t_path = out.join("bad.csv");
    std::fs::write(&t_path, csv).unwrap();
    let err = refused(&["modes", "--file", s(m_path), "--test", s(&t_path)]);
    assert_eq!(err.trim().lines().count(), 1, "one line: {err}");
    assert!(err.contains(s(&t_path)), "names the file: {err}");
    err
}

#[test]
fn bad_test_files_are_refused_naming_the_file_the_row_the_column_and_the_value() {
    let out = dir("shake-bad");
    let (m_path, _) = export(&out);
    let cases = [
        ("mode,frequency_hz\n1,3.0\n", "no column damping"),
        ("mode,frequency_hz,damping\n1,3.0,0.01\n2,abc,0.01\n", "line 3, column frequency_hz: \"abc\" is not a number"),
        ("mode,frequency_hz,damping\n1,3.0,1.0\n", "line 2, column damping: 1: a damping ratio must be in [0, 1)"),
        ("mode,frequency_hz,damping\n1,3.0,-0.1\n", "line 2, column damping: -0.1"),
        ("mode,frequency_hz,damping\n1,0,0.01\n", "line 2, column frequency_hz: 0: a frequency must be > 0"),
        ("mode,frequency_hz,damping\n1,-3,0.01\n", "line 2, column frequency_hz: -3"),
        ("mode,frequency_hz,damping\n11,3.0,0.01\n", "line 2, column mode: 11: the model has 10 modes"),
        ("mode,frequency_hz,damping\n0,3.0,0.01\n", "line 2, column mode: \"0\" is not a mode number"),
        ("mode,frequency_hz,damping\n1,3.0,0.01\n1,4.0,0.01\n", "line 3, column mode: 1 is given twice (line 2 too)"),
        (
            "mode,frequency_hz,damping,w@2,w@5.5\n1,3.0,0.01,1,2\n",
            "column w@5.5: x = 5.5 m is outside the boom, [0, 4] m",
        ),
        ("mode,frequency_hz,damping,w@-1\n1,3.0,0.01,1\n", "column w@-1: x = -1 m is outside the boom"),
        ("mode,frequency_hz,damping,u@2\n1,3.0,0.01,1\n", "column u@2 is none of"),
        ("mode,frequency_hz,damping,w@2\n1,3.0,0.01,x\n", "line 2, column w@2: \"x\" is not a number"),
        ("mode,frequency_hz,damping,w@2,v@2\n1,3.0,0.01,0,0\n", "line 2: the shape is 0 in every shape column"),
        ("mode,frequency_hz,damping\n", "no modes"),
    ];
    for (csv, expected) in cases {
        let err = error_of(&out, &m_path, csv);
        assert!(err.contains(expected), "{csv:?}: expected {expected:?} in {err}");
    }
}
