//! `simulate` on every axis: the summary of each output that moved, the
//! governing strain and the `--fatigue` default, `--settle` and `--start`,
//! each checked against the simulate.csv it comes from, and a `sweep` row
//! against simulate's metrics.csv.

mod common;

use common::{dir, read, refused, s, tailboom};
use std::path::Path;

const TAIL_ROTOR: [&str; 6] = ["simulate", "--tail-rotor", "--zeta", "0.02", "--duration", "2"];

/// The simulate.csv columns, SI, as (FMU output, column, scale from SI).
const AXES: [(&str, &str, f64); 7] = [
    ("tip.w", "tip_w_mm", 1e3),
    ("tip.v", "tip_v_mm", 1e3),
    ("tip.phi", "tip_phi_mrad", 1e3),
    ("root.strain", "root_strain_ue", 1e6),
    ("root.strain_lat", "root_strain_lat_ue", 1e6),
    ("root.strain_max", "root_strain_max_ue", 1e6),
    ("root.tau", "root_tau_MPa", 1e-6),
];

/// simulate.csv as (header, numeric rows).
fn trace(path: &Path) -> (Vec<String>, Vec<Vec<f64>>) {
    let (header, rows) = read(path);
    (header, rows.iter().map(|r| r.iter().map(|v| v.parse().unwrap()).collect()).collect())
}

fn column(header: &[String], rows: &[Vec<f64>], name: &str) -> Vec<f64> {
    let j = header.iter().position(|h| h == name).unwrap_or_else(|| panic!("no column {name} in {header:?}"));
    rows.iter().map(|r| r[j]).collect()
}

fn peak(x: &[f64]) -> f64 {
    x.iter().fold(0.0, |a: f64, v| a.max(v.abs()))
}

fn peak_to_peak(x: &[f64]) -> f64 {
    x.iter().fold(f64::NEG_INFINITY, |a: f64, &v| a.max(v)) - x.iter().fold(f64::INFINITY, |a: f64, &v| a.min(v))
}

fn close(a: f64, b: f64, rel: f64) -> bool {
    (a - b).abs() <= rel * a.abs().max(b.abs())
}

/// The summary line of `output` ("    tip.v   peak   p2p mm"): (peak, peak-to-peak).
fn printed(text: &str, output: &str) -> Option<(f64, f64)> {
    let line = text.lines().find(|l| l.split_whitespace().next() == Some(output))?;
    let v: Vec<f64> = line.split_whitespace().skip(1).filter_map(|w| w.parse().ok()).collect();
    assert_eq!(v.len(), 2, "{line}");
    Some((v[0], v[1]))
}

/// The first number after `label` on the line holding it.
fn after(text: &str, label: &str) -> f64 {
    let line = text.lines().find(|l| l.contains(label)).unwrap_or_else(|| panic!("no {label:?} in\n{text}"));
    let rest = &line[line.find(label).unwrap() + label.len()..];
    rest.split_whitespace().find_map(|w| w.parse().ok()).unwrap_or_else(|| panic!("no number in {line}"))
}

/// metrics.csv as (column, field) pairs.
fn metrics(path: &Path) -> Vec<(String, String)> {
    let (header, rows) = read(&path.join("metrics.csv"));
    assert_eq!(rows.len(), 1);
    header.into_iter().zip(rows[0].clone()).collect()
}

fn metric(m: &[(String, String)], name: &str) -> f64 {
    let field = &m.iter().find(|(n, _)| n == name).unwrap_or_else(|| panic!("no {name} in {m:?}")).1;
    field.parse().unwrap_or_else(|_| panic!("{name} = {field:?}"))
}

/// The damage per flight hour `tailboom fatigue` prints for `column` of `csv`, in µε.
fn fatigue_of(csv: &Path, column: &str, out: &Path) -> f64 {
    let text = tailboom(&["fatigue", "--csv", s(csv), "--column", column, "--scale", "1e-6", "--out", s(out)]);
    after(&text, "damage per flight hour")
}

#[test]
fn the_summary_and_the_fatigue_default_read_the_csv() {
    let d = dir("axes");
    let text = tailboom(&[&TAIL_ROTOR[..], &["--fatigue", "--out", s(&d)]].concat());
    let (header, rows) = trace(&d.join("simulate.csv"));
    assert_eq!(header.last().unwrap(), "root_tau_MPa");
    let m = metrics(&d);
    for (output, col, scale) in AXES {
        let x = column(&header, &rows, col);
        let (p, p2p) = printed(&text, output).unwrap_or_else(|| panic!("{output} moved but is not in\n{text}"));
        // printed to 7 significant digits, in the CSV's units
        assert!(close(p, peak(&x), 1e-6) && close(p2p, peak_to_peak(&x), 1e-6), "{output}: {p}, {p2p} vs {x:?}");
        // metrics.csv in SI, to the CSV's precision
        let stem = output.replace('.', "_");
        assert!(close(scale * metric(&m, &format!("peak_{stem}")), peak(&x), 1e-12), "peak_{stem}");
        assert!(close(scale * metric(&m, &format!("p2p_{stem}")), peak_to_peak(&x), 1e-12), "p2p_{stem}");
    }
    // The tail rotor's 2 kN bends the boom sideways: the lateral strain dwarfs the vertical one.
    assert!(
        peak(&column(&header, &rows, "root_strain_lat_ue")) > 10.0 * peak(&column(&header, &rows, "root_strain_ue"))
    );
    let governing = text.lines().find(|l| l.trim_start().starts_with("governing strain")).expect(&text);
    assert_eq!(governing.split_whitespace().nth(2), Some("root.strain_max"), "{governing}");
    let said = text.lines().find(|l| l.starts_with("fatigue output:")).expect(&text);
    assert!(said.contains("root.strain_max") && said.contains("governing"), "{said}");
    assert!(text.contains("Fatigue of root.strain_max:"), "{text}");
    let named: Vec<&str> =
        ["governing_strain", "fatigue_output"].map(|c| m.iter().find(|(n, _)| n == c).unwrap().1.as_str()).to_vec();
    assert_eq!(named, ["root.strain_max", "root.strain_max"]);
    // The damage is that of the CSV's column, counted by `tailboom fatigue`.
    let printed_damage = after(&text, "damage per flight hour");
    let counted = fatigue_of(&d.join("simulate.csv"), "root_strain_max_ue", &d.join("fatigue"));
    assert!(close(printed_damage, counted, 2e-6), "{printed_damage} vs {counted}");
    assert!(close(metric(&m, "damage_per_hour"), counted, 2e-6));
    // and it is not the vertical strain's
    let vertical = fatigue_of(&d.join("simulate.csv"), "root_strain_ue", &d.join("vertical"));
    assert!(!close(vertical, counted, 0.1), "{vertical} vs {counted}");

    // --fatigue-output still chooses another
    let e = dir("axes-vertical");
    let text = tailboom(&[&TAIL_ROTOR[..], &["--fatigue", "--fatigue-output", "root.strain", "--out", s(&e)]].concat());
    assert!(
        text.contains("Fatigue of root.strain:") && text.contains("fatigue output: root.strain (--fatigue-output)")
    );
    assert!(close(after(&text, "damage per flight hour"), vertical, 2e-6));
    assert_eq!(metrics(&e).last().unwrap().1, "root.strain");
    std::fs::remove_dir_all(d).ok();
    std::fs::remove_dir_all(e).ok();
}

#[test]
fn settle_measures_the_settled_part_of_the_csv() {
    let d = dir("settle");
    let text = tailboom(&[&TAIL_ROTOR[..], &["--settle", "1", "--fatigue", "--out", s(&d)]].concat());
    assert!(text.contains("over t ≥ 1 s"), "{text}");
    let (header, rows) = trace(&d.join("simulate.csv"));
    // the trace keeps the whole run
    assert_eq!(rows[0][0], 0.0);
    assert!((rows.last().unwrap()[0] - 2.0).abs() < 1e-3);
    let late: Vec<Vec<f64>> = rows.iter().filter(|r| r[0] >= 1.0).cloned().collect();
    let m = metrics(&d);
    let mut moved_less = 0;
    for (output, col, scale) in AXES {
        let stem = output.replace('.', "_");
        let (all, settled) = (column(&header, &rows, col), column(&header, &late, col));
        assert!(close(scale * metric(&m, &format!("peak_{stem}")), peak(&settled), 1e-12), "peak_{stem}");
        assert!(close(scale * metric(&m, &format!("p2p_{stem}")), peak_to_peak(&settled), 1e-12), "p2p_{stem}");
        let (p, p2p) = printed(&text, output).unwrap();
        assert!(close(p, peak(&settled), 1e-6) && close(p2p, peak_to_peak(&settled), 1e-6), "{output}");
        moved_less += usize::from(peak_to_peak(&settled) < 0.9 * peak_to_peak(&all));
    }
    assert!(moved_less >= 3, "the start-up transient is left out");
    assert!(close(metric(&m, "peak_tip_w"), 1e-3 * peak(&column(&header, &late, "tip_w_mm")), 1e-12));
    // the damage of the t ≥ 1 s rows, over their span
    let part = d.join("late.csv");
    let j = header.iter().position(|h| h == "root_strain_max_ue").unwrap();
    let body: String = late.iter().map(|r| format!("{},{}\n", r[0], r[j])).collect();
    std::fs::write(&part, format!("time_s,root_strain_max_ue\n{body}")).unwrap();
    let counted = fatigue_of(&part, "root_strain_max_ue", &d.join("fatigue"));
    assert!(close(metric(&m, "damage_per_hour"), counted, 2e-6), "{m:?} vs {counted}");
    assert!(close(after(&text, "damage per flight hour"), counted, 2e-6));

    // a settling time that leaves no run is refused before it runs
    for bad in ["2", "5", "-0.5"] {
        let err = refused(&["simulate", "--duration", "2", "--settle", bad, "--out", s(&d.join("bad"))]);
        assert!(err.contains("--settle") && err.contains("before the end"), "{bad}: {err}");
        assert!(!d.join("bad").exists());
        let grid = ["sweep", "--grid", "zeta=0.01,0.02", "--duration", "2", "--settle", bad];
        let err = refused(&[&grid[..], &["--out", s(&d.join("bad-sweep"))]].concat());
        assert!(err.contains("--settle"), "sweep --settle {bad}: {err}");
        assert!(!d.join("bad-sweep").exists(), "refused before anything runs");
    }
    std::fs::remove_dir_all(d).ok();
}

/// max |x| over the first and the last `n` samples.
fn ends(x: &[f64], n: usize) -> (f64, f64) {
    (peak(&x[..n]), peak(&x[x.len() - n..]))
}

#[test]
fn a_periodic_start_has_no_start_up_transient() {
    let d = dir("start");
    let go = |start: &str, tail: bool| {
        let out = d.join(format!("{start}-{tail}"));
        let mut args = vec!["simulate", "--zeta", "0.02", "--duration", "2", "--start", start, "--out", s(&out)];
        if tail {
            args.push("--tail-rotor");
        }
        tailboom(&args);
        trace(&out.join("simulate.csv"))
    };
    // One blade period of the main rotor (4 blades at 1° of azimuth a step): 90 steps, 91 samples.
    let blade = 91;
    let (header, periodic) = go("periodic", false);
    let (_, rest) = go("rest", false);
    for col in ["tip_w_mm", "root_strain_ue", "root_M_Nm"] {
        let (first, last) = ends(&column(&header, &periodic, col), blade);
        assert!(close(first, last, 1e-6), "periodic {col}: {first} vs {last}");
        let (first, last) = ends(&column(&header, &rest, col), blade);
        assert!(!close(first, last, 1e-2), "at rest {col}: {first} vs {last}");
    }
    assert_eq!(rest[0][1], 0.0);
    assert_ne!(periodic[0][1], 0.0);
    // static equilibrium of the rotor load at t = 0: displaced, not moving like the periodic start
    let (_, fixed) = go("static", false);
    assert!(fixed[0][1] != 0.0 && fixed[0][1] != periodic[0][1], "{} {}", fixed[0][1], periodic[0][1]);
    // The tail rotor turns 5.7 times as fast: its blade period is not a whole number of steps,
    // so over 0.2 s the sampled peaks agree to the sampling, and the start at rest overshoots.
    let (header, periodic) = go("periodic", true);
    let (_, rest) = go("rest", true);
    for col in ["tip_v_mm", "root_strain_max_ue", "tip_phi_mrad"] {
        let (first, last) = ends(&column(&header, &periodic, col), 434);
        assert!(close(first, last, 1e-3), "periodic {col}: {first} vs {last}");
        let (first, last) = ends(&column(&header, &rest, col), 434);
        assert!(first > 1.3 * last, "at rest {col}: {first} vs {last}");
    }
    let err = refused(&["simulate", "--start", "moving", "--out", s(&d)]);
    assert!(err.contains("rest, static, periodic"), "{err}");
    std::fs::remove_dir_all(d).ok();
}

#[test]
fn a_sweep_row_has_every_axis_of_its_simulate() {
    let d = dir("axes-sweep");
    let cases = d.join("cases.csv");
    std::fs::write(&cases, "tailRotor.enabled,initialState\ntrue,1\ntrue,3\nfalse,1\n").unwrap();
    let common = ["--zeta", "0.02", "--duration", "1", "--settle", "0.5"];
    let out = d.join("sweep");
    tailboom(&[&["sweep", "--cases", s(&cases), "--jobs", "2", "--out", s(&out)][..], &common].concat());
    let (header, rows) = read(&out.join("sweep.csv"));
    let life = header.iter().position(|h| h == "life_hours").unwrap();
    let added = [
        "peak_tip_v",
        "peak_tip_phi",
        "peak_root_strain_lat",
        "peak_root_strain_max",
        "peak_root_tau",
        "p2p_tip_w",
        "p2p_tip_v",
        "p2p_tip_phi",
        "p2p_root_strain",
        "p2p_root_strain_lat",
        "p2p_root_strain_max",
        "p2p_root_tau",
        "governing_strain",
        "fatigue_output",
        "error",
    ];
    assert_eq!(header[life + 1..], added);
    let singles: [&[&str]; 3] = [&["--tail-rotor"], &["--tail-rotor", "--start", "periodic"], &[]];
    for (k, extra) in singles.iter().enumerate() {
        let single = d.join(format!("single{k}"));
        tailboom(&[&["simulate", "--out", s(&single)][..], &common, extra].concat());
        let m = metrics(&single);
        assert_eq!(m.iter().map(|p| &p.0).collect::<Vec<_>>(), header[2..header.len() - 1].iter().collect::<Vec<_>>());
        assert_eq!(m.iter().map(|p| &p.1).collect::<Vec<_>>(), rows[k][2..header.len() - 1].iter().collect::<Vec<_>>());
        assert_eq!(rows[k].last().unwrap(), "", "case {k}");
    }
    // without the tail rotor the lateral plane rests and the vertical strain governs
    let governs = |k: usize| rows[k][header.len() - 3].as_str();
    assert_eq!([governs(0), governs(1), governs(2)], ["root.strain_max", "root.strain_max", "root.strain"]);
    assert_eq!(rows[2][header.iter().position(|h| h == "peak_tip_v").unwrap()], "0");
    std::fs::remove_dir_all(d).ok();
}
