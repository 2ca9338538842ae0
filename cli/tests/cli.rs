//! The built `tailboom` command, run as a user runs it: checks the numbers it
//! prints and writes against the paper (and the model's known values), not
//! just its exit code.

mod common;

use common::{dir as out_dir, refused, tailboom};

/// The numbers on a line (a leading sign and decimals included).
fn numbers(line: &str) -> Vec<f64> {
    line.split(|c: char| !(c.is_ascii_digit() || c == '.' || c == '-')).filter_map(|w| w.parse().ok()).collect()
}

fn row<'a>(text: &'a str, starts: &str) -> &'a str {
    text.lines().find(|l| l.trim_start().starts_with(starts)).unwrap_or_else(|| panic!("no line {starts:?} in\n{text}"))
}

#[test]
fn table3_recomputes_the_paper_rows() {
    let text = tailboom(&["table3"]);
    // var, γ, D ours, D paper, m_L ours, m_L paper, NΩ̄ ours, NΩ̄ paper
    let v2 = numbers(row(&text, "2 "));
    assert_eq!(v2.len(), 8, "{v2:?}");
    assert!((v2[2] - 0.446).abs() < 5e-4 && (v2[4] - 38.78).abs() < 5e-3 && (v2[6] - 10.52).abs() < 5e-3, "{v2:?}");
    assert_eq!(&v2[3..8].iter().step_by(2).copied().collect::<Vec<_>>(), &[0.446, 38.78, 10.52]);
    // variant 1: the printed 9.07 is flagged; the formulas give 8.24
    let v1 = row(&text, "1 ");
    assert!((numbers(v1)[6] - 8.24).abs() < 5e-3 && v1.contains('≠'), "{v1}");
    assert!(!row(&text, "3 ").contains('≠'));
}

#[test]
fn simulate_variant_3_beats_at_two_seconds_with_half_a_millimetre() {
    let dir = out_dir("simulate");
    let text = tailboom(&["simulate", "--variant", "3", "--duration", "8", "--out", dir.to_str().unwrap()]);
    let mut csv = csv::Reader::from_path(dir.join("simulate.csv")).unwrap();
    let header: Vec<String> = csv.headers().unwrap().iter().map(String::from).collect();
    let columns = ["time_s", "tip_w_mm", "tip_acc_m_s2", "root_M_Nm", "root_strain_ue", "tip_rel_deflection"];
    let three_axes = ["tip_v_mm", "tip_phi_mrad", "root_strain_lat_ue", "root_strain_max_ue", "root_tau_MPa"];
    assert_eq!(header, [&columns[..], &three_axes[..]].concat());
    let rows: Vec<Vec<f64>> = csv.records().map(|r| r.unwrap().iter().map(|v| v.parse().unwrap()).collect()).collect();
    // The paper's load is vertical: the lateral plane and torsion stay at rest,
    // and the peak strain round the section is the vertical one's magnitude.
    assert!(rows.iter().all(|r| r[6] == 0.0 && r[7] == 0.0 && r[8] == 0.0 && r[9] == r[4].abs() && r[10] == 0.0));
    // so the summary lists the vertical family and the section's peak, and the vertical strain governs
    for (output, moved) in [("tip.w", true), ("tip.v", false), ("tip.phi", false), ("root.strain_lat", false)] {
        assert_eq!(text.lines().any(|l| l.split_whitespace().next() == Some(output)), moved, "{output}:\n{text}");
    }
    assert!(row(&text, "governing strain").contains("root.strain (the lateral plane is at rest"), "{text}");
    let last_time = rows.last().unwrap()[0];
    assert!((last_time - 8.0).abs() < 1e-3, "ends at {last_time} s");
    let peak = rows.iter().map(|r| r[1].abs()).fold(0.0, f64::max);
    assert!((peak - 0.5).abs() <= 0.1, "peak |tip| {peak} mm, paper ≈ 0.5 mm");
    // the summary reads the same trace
    let printed_peak = numbers(row(&text, "peak |tip deflection|"))[0];
    assert!((printed_peak - peak).abs() < 1e-3, "{printed_peak} vs CSV {peak}");
    let beat = numbers(row(&text, "beat period"))[0];
    assert!((beat - 1.97).abs() <= 0.06 * 1.97, "beat {beat} s; the model gives 1.97 s (paper 2.016 s)");
    assert!(std::fs::metadata(dir.join("simulate.png")).unwrap().len() > 10_000);
    std::fs::remove_dir_all(dir).ok();
}

#[test]
fn campbell_versus_gamma_finds_the_variant_4_resonance() {
    let dir = out_dir("campbell");
    let text = tailboom(&["campbell", "--versus", "gamma", "--out", dir.to_str().unwrap()]);
    let line = text
        .lines()
        .find(|l| l.contains("2N/rev") && l.contains("f2"))
        .unwrap_or_else(|| panic!("no 2N/rev = f2 crossing in\n{text}"));
    let gamma: f64 = line.split("γ = ").nth(1).and_then(|s| s.split_whitespace().next()).unwrap().parse().unwrap();
    assert!((gamma + 0.0375).abs() < 1e-3, "2NΩ = ω2 at γ = {gamma}; paper's resonant row is γ ≈ -0.0374");
    assert!(line.contains("variant 4"), "{line}");
    assert!(dir.join("campbell.png").exists());
    std::fs::remove_dir_all(dir).ok();
}

#[test]
fn modes_of_a_real_boom_take_its_parameters() {
    // The bare boom at γ = 0 has f1 = 8.05 Hz; a 30 kg tip mass takes it to 6.03 Hz.
    let out = out_dir("real-modes");
    let text = tailboom(&["modes", "--variant", "2", "--set", "mass[1].m=30", "--out", out.to_str().unwrap()]);
    let first = numbers(row(&text, "1 "));
    assert!((first[1] - 6.03).abs() < 0.01 && (first[2] - 8.05).abs() < 0.01, "{first:?}");
    assert!(text.contains("warning: mode 1 at"), "f1 = 6.03 Hz sits 0.1 % above 1/rev:\n{text}");
    assert!(out.join("modes.png").exists());
    let err = refused(&["modes", "--set", "mass[1].x=9", "--set", "mass[1].m=3"]);
    assert!(err.contains("mass[1].x = 9"), "{err}");
}
