//! The periodic load file: parsed, checked (each refusal naming its line
//! and value), its harmonics against closed forms (eq. (2)'s binomial
//! expansion, a known series), and the parser fuzzed.

use proptest::prelude::*;
use std::f64::consts::{PI, TAU};
use std::fmt::Write;
use tailboom::loads::fourier::Spectrum;
use tailboom::loads::table::{Axis, Period, Table};
use tailboom::RotorLoad;

/// Eq. (2)'s c_F = α1 g(θ) as a file: `azimuths` blade-passage angles, uniform at `stations`.
fn eq2_file(rotor: &RotorLoad, azimuths: usize, stations: &[f64]) -> String {
    let mut s = String::from("# eq. (2) of the paper\n# period = blade passage\nazimuth [deg], x [m], c_z [1]\n");
    let n = f64::from(rotor.blades);
    for k in 0..azimuths {
        // ψ over one blade passage, 360/N deg; θ = N ψ
        let psi = 360.0 / n * k as f64 / azimuths as f64;
        let theta = n * psi.to_radians();
        let g = 1.0 + rotor.alpha2 * (1.0 + rotor.alpha3 * theta.cos()).powi(rotor.blades as i32);
        for x in stations {
            writeln!(s, "{psi:.17}, {x}, {:e}", rotor.alpha1 * g).unwrap();
        }
    }
    s
}

#[test]
fn eq2_sampled_has_eq2s_harmonics() {
    let rotor = RotorLoad { enabled: true, ..RotorLoad::default() };
    let table = Table::parse(&eq2_file(&rotor, 360, &[0.0, 2.0, 6.0])).unwrap();
    assert_eq!((table.period, table.azimuths, table.stations.len()), (Period::BladePassage, 360, 3));
    assert_eq!(table.blades(), Some(4));
    let spectrum = Spectrum::new(&table, 0);
    assert_eq!((spectrum.kept, spectrum.resolved), (180, 180));
    let z = spectrum.axis(Axis::Vertical).unwrap();
    assert!(z.coefficient);
    for h in rotor.harmonics() {
        for j in 0..3 {
            let c = z.coefficients[h.order as usize][j];
            assert!((c.re - rotor.alpha1 * h.amplitude).abs() < 1e-16 && c.im.abs() < 1e-16, "{h:?}: {c}");
        }
    }
    // nothing past 4N/rev (m > N per blade passage)
    assert!((5..=180).all(|h| z.amplitude(h) < 1e-17), "{}", z.amplitude(5));
    assert!(z.residual_max.iter().all(|r| *r < 1e-15 * z.peak), "{:?} of {}", z.residual_max, z.peak);
}

#[test]
fn truncated_harmonics_report_their_residual() {
    // f = 1 + 2 cos ψ + 0.5 sin 3ψ at 12 azimuths from 15 deg, revolution: kept K = 2 leaves 0.5 sin 3ψ
    let mut s = String::from("# period = revolution\nazimuth [rad], x [mm], q_y [kN/m]\n");
    for k in 0..12 {
        let psi = 15f64.to_radians() + TAU * k as f64 / 12.0;
        for x in [0.0, 1000.0] {
            writeln!(s, "{psi:.17}, {x}, {:e}", 1.0 + 2.0 * psi.cos() + 0.5 * (3.0 * psi).sin()).unwrap();
        }
    }
    let table = Table::parse(&s).unwrap();
    assert_eq!(table.stations, vec![0.0, 1.0]);
    let all = Spectrum::new(&table, 0);
    let y = all.axis(Axis::Lateral).unwrap();
    // C_h such that f = Σ Re(C_h e^{ihψ}): C1 = 2 kN/m, C3 = −0.5 i kN/m
    assert!((y.coefficients[0][0].re - 1e3).abs() < 1e-9);
    assert!((y.coefficients[1][1] - num_complex::Complex64::new(2e3, 0.0)).norm() < 1e-9);
    assert!((y.coefficients[3][0] - num_complex::Complex64::new(0.0, -0.5e3)).norm() < 1e-9);
    assert!(y.residual_max[0] < 1e-9);
    let two = Spectrum::new(&table, 2);
    let y = two.axis(Axis::Lateral).unwrap();
    assert_eq!(two.kept, 2);
    // 0.5 sin 3ψ at 3ψ = 45° + k·90°
    assert!((y.residual_max[1] - 500.0 * (PI / 4.0).sin()).abs() < 1e-9, "{}", y.residual_max[1]);
    assert!((y.residual_rms[1] - 500.0 / 2f64.sqrt()).abs() < 1e-9, "{}", y.residual_rms[1]);
    // the kept series reads back between samples
    let alpha = 0.3;
    assert!((y.value(alpha, 0) - 1e3 * (1.0 + 2.0 * alpha.cos())).abs() < 1e-9);
}

#[test]
fn a_closing_azimuth_is_dropped_and_must_repeat_the_first() {
    let rows = |last: f64| {
        format!("# period = revolution\nazimuth [deg],x [m],t_x [N.m/m]\n0,0,1\n0,1,2\n180,0,3\n180,1,4\n360,0,1\n360,1,{last}\n")
    };
    let table = Table::parse(&rows(2.0)).unwrap();
    assert_eq!(table.azimuths, 2);
    assert_eq!(table.columns[0].values, vec![1.0, 2.0, 3.0, 4.0]);
    let e = Table::parse(&rows(2.5)).unwrap_err().to_string();
    assert_eq!(e, "line 8: t_x = 2.5 at the closing azimuth, 2 at the first: the period does not close");
}

fn refusal(text: &str) -> String {
    Table::parse(text).unwrap_err().to_string()
}

const HEAD: &str = "# period = revolution\nazimuth [deg], x [m], q_z [N/m]\n";

#[test]
fn bad_tables_are_refused_with_line_and_value() {
    let uneven = format!("{HEAD}0,0,1\n90,0,1\n185,0,1\n270,0,1\n");
    assert_eq!(refusal(&uneven), "line 5: azimuth = 185 deg, 180 deg expected: the azimuths are unevenly spaced");
    let incomplete = format!("{HEAD}0,0,1\n90,0,1\n180,0,1\n");
    let e = refusal(&incomplete);
    assert!(e.starts_with("line 5: azimuth = 180 deg: the grid of 3 azimuths") && e.contains("does not close"), "{e}");
    let missing_station = format!("{HEAD}0,0,1\n0,1,1\n180,0,1\n");
    assert_eq!(refusal(&missing_station), "line 5: azimuth 180 deg has 1 stations, not 2");
    let disorder = format!("{HEAD}0,1,1\n0,0.5,1\n");
    assert_eq!(refusal(&disorder), "line 4: x = 0.5 m after 1 m: stations must increase");
    let thrice = format!("{HEAD}0,0,1\n0,1,1\n0,1,2\n0,1,3\n");
    assert_eq!(refusal(&thrice), "line 6: x = 1 m after 1 m: a third time: a station repeats once, for a jump");
    let other = format!("{HEAD}0,0,1\n0,1,1\n180,0,1\n180,2,1\n");
    assert!(refusal(&other).starts_with("line 6: x = 2 m where the first azimuth has 1 m"));
    let nan = format!("{HEAD}0,0,1\n180,0,NaN\n");
    assert_eq!(refusal(&nan), "line 4: q_z = NaN: must be finite");
    let word = format!("{HEAD}0,0,1\n180,0,abc\n");
    assert_eq!(refusal(&word), "line 4: \"abc\" is no number");
    let short = format!("{HEAD}0,0\n");
    assert_eq!(refusal(&short), "line 3: 2 values, the header has 3 columns");
    assert_eq!(
        refusal("# period = revolution\nazimuth [deg], x [m]\n0,0\n"),
        "line 2: no load column (q_z, q_y, t_x or c_z, c_y, c_t)"
    );
    assert_eq!(refusal("# period = revolution\nazimuth [deg], q_z [N/m]\n0,0\n"), "line 2: no column x [m]");
    assert_eq!(
        refusal("# period = revolution\nazimuth [deg], x [m], q_z\n"),
        "line 2: column \"q_z\" has no unit: write it `name [unit]`"
    );
    assert_eq!(
        refusal("# period = revolution\nazimuth [deg], x [ft], q_z [N/m]\n"),
        "line 2: column \"x [ft]\": unit [ft] is not m or mm"
    );
    assert_eq!(
        refusal("# period = revolution\nazimuth [deg], x [m], q_z [N/m], c_z [1]\n"),
        "line 2: column \"c_z [1]\": its quantity is given twice"
    );
    assert_eq!(
        refusal("# period = sometimes\n"),
        "line 1: period = \"sometimes\": must be \"revolution\" or \"blade passage\""
    );
    assert!(refusal("azimuth [deg], x [m], q_z [N/m]\n0,0,1\n180,0,1\n").starts_with("no period"));
    let backwards = format!("{HEAD}90,0,1\n0,0,1\n");
    assert_eq!(refusal(&backwards), "line 4: azimuth = 0 deg after 90 deg: rows go azimuth by azimuth, increasing");
}

#[test]
fn a_refusal_quotes_at_most_60_characters_of_a_megabyte_cell_and_says_its_length() {
    let long = "z".repeat(1 << 20);
    let head = format!("# period = revolution\nazimuth [deg], x [m], {long} [N/m]\n");
    let cut = format!("line 2: column \"{}\"… (1048582 bytes): no such column", &long[..60]);
    assert!(refusal(&head).starts_with(&cut), "{}", &refusal(&head)[..200]);
    let number = format!("{HEAD}0,0,1{long}\n");
    assert_eq!(refusal(&number), format!("line 3: \"1{}\"… (1048577 bytes) is no number", &long[..59]));
    let infinite = format!("{HEAD}0,0,1e{}\n", "9".repeat(1 << 20));
    assert_eq!(refusal(&infinite), format!("line 3: q_z = 1e{}… (1048578 bytes): must be finite", &"9".repeat(58)));
    let unit = format!("# period = revolution\nazimuth [deg], x [{long}], q_z [N/m]\n");
    assert!(refusal(&unit).len() < 300, "{}", &refusal(&unit)[..300]);
    // a short value is quoted whole, as before
    assert_eq!(refusal(&format!("{HEAD}0,0,abc\n")), "line 3: \"abc\" is no number");
}

#[test]
fn stations_are_checked_against_the_boom_and_blades_against_the_rotor() {
    let t = Table::parse(&format!("{HEAD}0,0,1\n0,6.5,1\n180,0,1\n180,6.5,1\n")).unwrap();
    assert!(t.check_length(6.5).is_ok());
    assert_eq!(t.check_length(6.0).unwrap_err().to_string(), "line 4: x = 6.5 m is outside the boom, [0, L = 6 m]");
    let neg = Table::parse(&format!("{HEAD}0,-0.1,1\n180,-0.1,1\n")).unwrap();
    assert!(neg.check_length(6.0).unwrap_err().to_string().starts_with("line 3: x = -0.1 m is outside"));
    let rotor = RotorLoad::default();
    let bp = Table::parse(&eq2_file(&rotor, 8, &[0.0])).unwrap();
    assert!(bp.check_blades(4).is_ok());
    assert_eq!(
        bp.check_blades(5).unwrap_err().to_string(),
        "a blade passage of 90 deg is one of 4 blades, and rotor.N = 5"
    );
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 256, ..ProptestConfig::default() })]

    /// Any text: a table or a refusal naming a line of it, never a panic.
    #[test]
    fn any_text_parses_or_is_refused(text in "(# period = (revolution|blade passage)\n)?(azimuth \\[(deg|rad)\\], ?x \\[m\\], ?(q_z|c_y|t_x) \\[(N/m|1|N.m/m)\\]\n)?([-0-9.,eNa ]{0,12}\n){0,12}") {
        match Table::parse(&text) {
            Ok(t) => {
                prop_assert!(t.azimuths >= 2 && !t.stations.is_empty());
                let s = Spectrum::new(&t, 0);
                prop_assert!(s.axes.iter().all(|a| a.residual_max.iter().all(|r| r.is_finite())));
            }
            Err(e) => prop_assert!(e.line <= text.lines().count(), "{e}"),
        }
    }

    /// A random valid table survives a corrupted cell: refused on that cell's line.
    #[test]
    fn a_corrupted_cell_is_refused_on_its_line(m in 2usize..9, j in 1usize..5, pick in 0usize..1000, bad in prop::sample::select(vec!["NaN", "inf", "x", ""])) {
        let mut s = String::from(HEAD);
        for k in 0..m {
            for i in 0..j {
                writeln!(s, "{}, {}, {}", 360.0 * k as f64 / m as f64, i as f64 * 0.5, (k * i) as f64 * PI).unwrap();
            }
        }
        prop_assert!(Table::parse(&s).is_ok());
        let rows = m * j;
        let line = 3 + pick % rows;
        let lines: Vec<String> = s.lines().enumerate().map(|(i, l)| {
            if i + 1 == line { let mut c: Vec<&str> = l.split(',').collect(); c[2] = bad; c.join(",") } else { l.to_string() }
        }).collect();
        let e = Table::parse(&lines.join("\n")).unwrap_err();
        prop_assert_eq!(e.line, line, "{}", e);
    }
}
