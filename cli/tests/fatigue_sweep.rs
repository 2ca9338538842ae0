//! `tailboom fatigue`, `sweep` and `--set` as scripts use them: the files they
//! write, checked against the ASTM example, closed forms and single runs.

mod common;

use common::{dir, read, refused, s, tailboom};
use std::collections::HashMap;
use std::path::Path;

#[test]
fn fatigue_counts_the_astm_e1049_example() {
    let d = dir("astm");
    let csv = d.join("history.csv");
    let history = [-2.0, 1.0, -3.0, 5.0, -1.0, 3.0, -4.0, 4.0, -2.0];
    let rows: String = history.iter().enumerate().map(|(k, x)| format!("{k},{x}\n")).collect();
    std::fs::write(&csv, format!("t,load\n{rows}")).unwrap();
    tailboom(&["fatigue", "--csv", s(&csv), "--column", "load", "--sn-quantity", "stress", "--out", s(&d)]);
    let (header, rows) = read(&d.join("fatigue_cycles.csv"));
    assert_eq!(header[..3], ["range", "mean", "count"]);
    let mut by_range: HashMap<String, f64> = HashMap::new();
    for r in &rows {
        *by_range.entry(r[0].clone()).or_default() += r[2].parse::<f64>().unwrap();
    }
    // ASTM E1049-85 Table 4 (rainflow): ranges 3, 4, 6, 8, 9 with 0.5, 1.5, 0.5, 1, 0.5 cycles
    let table4: HashMap<String, f64> = [("3", 0.5), ("4", 1.5), ("6", 0.5), ("8", 1.0), ("9", 0.5)]
        .into_iter()
        .map(|(r, n)| (r.to_string(), n))
        .collect();
    assert_eq!(by_range, table4);
    assert!(d.join("fatigue_matrix.png").exists() && d.join("fatigue_histogram.png").exists());
    std::fs::remove_dir_all(d).ok();
}

#[test]
fn fatigue_damage_of_a_sine_is_basquin_in_closed_form() {
    // 40 periods of 0.1 s at amplitude 80 MPa, mean 0: D = 40/N, N = ½ (S_a/σ'_f)^(1/b)
    let d = dir("sine");
    let csv = d.join("stress.csv");
    let m = 50;
    let rows: String = (0..=40 * m)
        .map(|j| {
            format!("{},{}\n", j as f64 * 0.1 / m as f64, 80e6 * (std::f64::consts::TAU * j as f64 / m as f64).cos())
        })
        .collect();
    std::fs::write(&csv, format!("time,sigma\n{rows}")).unwrap();
    let text = tailboom(&[
        "fatigue",
        "--csv",
        s(&csv),
        "--column",
        "sigma",
        "--sn-quantity",
        "stress",
        "--sn-coefficient",
        "1000e6",
        "--sn-exponent",
        "-0.1",
        "--mean-stress",
        "none",
        "--out",
        s(&d),
    ]);
    let n = 0.5 * (80e6_f64 / 1000e6).powf(-10.0);
    let per_hour = 40.0 / n * 3600.0 / 4.0;
    let line = text.lines().find(|l| l.contains("damage per flight hour")).expect(&text);
    let printed: f64 = line.split_whitespace().nth(4).unwrap().parse().unwrap();
    assert!((printed / per_hour - 1.0).abs() < 1e-5, "{printed} vs {per_hour}");
    std::fs::remove_dir_all(d).ok();
}

const CASES: &str = "gamma,zeta,rotor.N\n-0.02914,0,4\n-0.0374,0.002,\n-0.03,5,4\n,0.01,5\n";
const SHORT: [&str; 2] = ["--duration", "0.6"];

#[test]
fn each_sweep_row_is_a_single_simulate_to_the_bit() {
    let d = dir("sweep");
    let cases = d.join("cases.csv");
    std::fs::write(&cases, CASES).unwrap();
    let out = d.join("sweep");
    tailboom(&[&["sweep", "--cases", s(&cases), "--jobs", "2", "--out", s(&out)][..], &SHORT].concat());
    let (header, rows) = read(&out.join("sweep.csv"));
    assert_eq!(header[..3], ["gamma", "zeta", "rotor.N"]);
    for col in ["peak_tip_w", "peak_root_strain", "beat_period", "damage_per_hour"] {
        assert!(header.contains(&col.to_string()), "{header:?}");
    }
    assert_eq!(header.last().unwrap(), "error");
    let case_rows: Vec<Vec<String>> = rows.iter().map(|r| r[..3].to_vec()).collect();
    let expected: Vec<Vec<String>> = CASES.lines().skip(1).map(|l| l.split(',').map(String::from).collect()).collect();
    assert_eq!(case_rows, expected, "rows in case order");
    // The refused case: a row with the FMU's reason, the others ran.
    assert!(rows[2].last().unwrap().contains("zeta"), "{:?}", rows[2]);
    assert!(rows[2][3..header.len() - 1].iter().all(String::is_empty));
    for (k, row) in rows.iter().enumerate().filter(|&(k, _)| k != 2) {
        assert_eq!(row.last().unwrap(), "", "case {k}: {row:?}");
        let mut args: Vec<String> = ["simulate", "--out"].map(String::from).to_vec();
        let single = d.join(format!("single{k}"));
        args.push(s(&single).into());
        args.extend(SHORT.map(String::from));
        for (name, value) in header.iter().zip(&row[..3]).filter(|(_, v)| !v.is_empty()) {
            args.extend(["--set".into(), format!("{name}={value}")]);
        }
        tailboom(&args.iter().map(String::as_str).collect::<Vec<_>>());
        let (metric_header, metric_rows) = read(&single.join("metrics.csv"));
        assert_eq!(metric_header[..], header[3..header.len() - 1]);
        assert_eq!(metric_rows[0][..], row[3..header.len() - 1], "case {k}");
        // and the peak is the one of the simulate trace (written in mm)
        let (_, trace) = read(&single.join("simulate.csv"));
        let peak_mm = trace.iter().map(|r| r[1].parse::<f64>().unwrap().abs()).fold(0.0, f64::max);
        let peak: f64 = row[3].parse().unwrap();
        assert!((1e3 * peak - peak_mm).abs() <= 1e-12 * peak_mm, "{peak} m vs {peak_mm} mm");
    }
    // rotor.N = 5 moves the nearest order: the column reached the FMU
    let margin = header.iter().position(|h| h == "rotor_margin").unwrap();
    assert_ne!(rows[3][margin], rows[0][margin]);
    assert!(out.join("sweep_map.png").exists());
    std::fs::remove_dir_all(d).ok();
}

#[test]
fn a_sweep_resumes_and_skips_the_cases_it_has() {
    let d = dir("resume");
    let (first, all) = (d.join("first.csv"), d.join("all.csv"));
    std::fs::write(&first, "zeta\n0\n0.01\n").unwrap();
    std::fs::write(&all, "zeta\n0.02\n0\n0.01\n").unwrap();
    let out = d.join("out");
    tailboom(&[&["sweep", "--cases", s(&first), "--out", s(&out)][..], &SHORT].concat());
    // Mark a finished row: a rerun would overwrite it.
    let path = out.join("sweep.csv");
    let text = std::fs::read_to_string(&path).unwrap();
    let marked = {
        let mut lines: Vec<String> = text.lines().map(String::from).collect();
        let mut fields: Vec<String> = lines[1].split(',').map(String::from).collect();
        fields[1] = "123".into();
        lines[1] = fields.join(",");
        lines.join("\n") + "\n"
    };
    std::fs::write(&path, &marked).unwrap();
    let said = tailboom(&[&["sweep", "--cases", s(&all), "--out", s(&out)][..], &SHORT].concat());
    assert!(said.contains("2 cases already there, 1 to run"), "{said}");
    let (_, rows) = read(&path);
    let zetas: Vec<&str> = rows.iter().map(|r| r[0].as_str()).collect();
    assert_eq!(zetas, ["0.02", "0", "0.01"]);
    assert_eq!(rows[1][1], "123", "case zeta = 0 ran again");
    // more damping, a smaller peak: the new case really ran
    assert!(rows[0][1].parse::<f64>().unwrap() < rows[2][1].parse::<f64>().unwrap());
    std::fs::remove_dir_all(d).ok();
}

#[test]
fn an_unknown_parameter_is_a_clear_error() {
    let d = dir("unknown");
    let cases = d.join("cases.csv");
    std::fs::write(&cases, "gamma,nope\n0,1\n").unwrap();
    let err = refused(&["sweep", "--cases", s(&cases), "--out", s(&d)]);
    assert!(err.contains("\"nope\""), "{err}");
    let err = refused(&["simulate", "--set", "f[1]=3", "--duration", "0.1", "--out", s(&d)]);
    assert!(err.contains("not a parameter"), "{err}");
    std::fs::remove_dir_all(d).ok();
}

#[test]
fn a_params_file_sets_what_set_does() {
    let d = dir("params");
    let toml = d.join("p.toml");
    std::fs::write(&toml, "zeta = 0.01\n[rotor]\nN = 5\n").unwrap();
    let (a, b, c) = (d.join("a"), d.join("b"), d.join("c"));
    tailboom(&[&["simulate", "--params", s(&toml), "--out", s(&a)][..], &SHORT].concat());
    tailboom(&[&["simulate", "--set", "rotor.N=5", "--set", "zeta=0.01", "--out", s(&b)][..], &SHORT].concat());
    tailboom(&[&["simulate", "--out", s(&c)][..], &SHORT].concat());
    let metrics = |p: &Path| read(&p.join("metrics.csv")).1;
    assert_eq!(metrics(&a), metrics(&b));
    assert_ne!(metrics(&a), metrics(&c));
    std::fs::remove_dir_all(d).ok();
}
