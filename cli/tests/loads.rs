//! `tailboom loads`, `campbell --loads` and `simulate --loads`: a periodic
//! load file's harmonic content, fit residual and maps; the orders it holds
//! marked; the FMU run under it; a broken file refused with its line; eq.
//! (2) off beside a file unless --rotor, in simulate, sweep and campbell;
//! --period for a file without its period line.

mod common;
use common::{dir, refused, s, tailboom};

const WAKE: &str = "tests/data/loads/wake_lag.csv";

#[test]
fn loads_prints_the_harmonics_and_residual_and_draws_the_maps() {
    let out = dir("loads-content");
    let text = tailboom(&["loads", "--file", WAKE, "--top", "4", "--out", s(&out)]);
    assert!(
        text.contains("36 azimuths over one revolution, 14 stations on [0, 4] m; 18 of 18 harmonics kept"),
        "{text}"
    );
    // the made-up wake's q_z: a mean of 60 N/m and 25, 8, 2 N/m at 4, 8, 12/rev (at the root)
    for row in ["         0  6.000000e1", "         4  2.500000e1", "         8  8.000000e0", "        12  2.000000e0"]
    {
        assert!(text.contains(row), "{row:?} in {text}");
    }
    assert!(text.contains("residual at the samples: max"), "{text}");
    for column in ["q_z", "q_y", "t_x"] {
        assert!(out.join(format!("loads_{column}.png")).exists(), "{column}");
    }
    // three harmonics kept: 4/rev stays, 8 and 12/rev are the residual (8 + 2 N/m at the root at most)
    let three = tailboom(&["loads", "--file", WAKE, "--harmonics", "4", "--out", s(&out)]);
    assert!(three.contains("4 of 18 harmonics kept"), "{three}");
    let q_z = three.lines().skip_while(|l| !l.starts_with("q_z")).find(|l| l.contains("residual")).unwrap().to_string();
    let max: f64 = q_z.split("max ").nth(1).unwrap().split(' ').next().unwrap().parse().unwrap();
    assert!(max > 5.0 && max <= 10.0 + 1e-9, "{q_z}");
}

#[test]
fn campbell_marks_the_orders_the_file_holds_and_a_bad_file_is_refused_with_its_line() {
    let out = dir("loads-campbell");
    let text = tailboom(&["campbell", "--loads", WAKE, "--out", s(&out)]);
    assert!(text.contains("8/rev (the file)") && !text.contains("N/rev"), "{text}");
    let bad = out.join("bad.csv");
    std::fs::write(&bad, "# period = revolution\nazimuth [deg], x [m], q_z [N/m]\n0,0,1\n90,0,1\n185,0,1\n270,0,1\n")
        .unwrap();
    let e = refused(&["loads", "--file", s(&bad)]);
    assert!(e.contains("line 5: azimuth = 185 deg, 180 deg expected: the azimuths are unevenly spaced"), "{e}");
}

#[test]
fn simulate_runs_the_fmu_under_the_file() {
    let out = dir("loads-simulate");
    let args = ["simulate", "--loads", WAKE, "--duration", "0.3", "--zeta", "0.02", "--start", "periodic"];
    let text = tailboom(&[&args[..], &["--out", s(&out)]].concat());
    assert!(out.join("simulate.csv").exists(), "{text}");
    // the file loads the lateral plane, which eq. (2) never does
    let line = text.lines().find(|l| l.trim_start().starts_with("tip.v ")).expect("a tip.v row");
    let amplitude: f64 = line.split_whitespace().nth(1).unwrap().parse().unwrap();
    assert!(amplitude > 0.01, "{line}");
}

/// A load file of zeros on the default boom's 4 m: a load of the user's own that loads nothing.
fn zero_file(dir: &std::path::Path) -> std::path::PathBuf {
    let path = dir.join("zero.csv");
    std::fs::write(
        &path,
        "# period = revolution\nazimuth [deg], x [m], q_z [N/m]\n0, 0, 0\n0, 4, 0\n180, 0, 0\n180, 4, 0\n",
    )
    .unwrap();
    path
}

/// simulate's printed peak tip deflection line.
fn peak_line(text: &str) -> String {
    text.lines().find(|l| l.contains("peak |tip deflection|")).expect("a peak line").to_string()
}

/// sweep's peak_tip_w of its one case.
fn swept_peak(out: &std::path::Path) -> f64 {
    let (header, rows) = common::read(&out.join("sweep.csv"));
    let column = header.iter().position(|h| h == "peak_tip_w").expect("peak_tip_w");
    rows[0][column].parse().unwrap()
}

#[test]
fn a_load_file_turns_eq_2_off_unless_rotor_in_simulate_sweep_and_campbell_alike() {
    let out = dir("loads-rotor-rule");
    let zero = zero_file(&out);
    let simulate = |extra: &[&str]| {
        let base = ["simulate", "--duration", "0.3", "--out", s(&out)];
        tailboom(&[&base[..], extra].concat())
    };
    let paper = simulate(&[]);
    assert!(!peak_line(&paper).contains(" 0.0000 mm"), "eq. (2) alone moves the tip: {paper}");
    let off = simulate(&["--loads", s(&zero)]);
    assert!(peak_line(&off).contains(" 0.0000 mm") && off.contains(", load file\n"), "{off}");
    let on = simulate(&["--loads", s(&zero), "--rotor"]);
    assert_eq!(peak_line(&on), peak_line(&paper), "--rotor keeps eq. (2) on beside the file");
    assert!(on.contains(", load file + rotor"), "{on}");

    let sweep = |tag: &str, extra: &[&str]| {
        let to = out.join(tag);
        let base = ["sweep", "--grid", "zeta=0.02", "--duration", "0.3", "--out", s(&to)];
        tailboom(&[&base[..], extra].concat());
        swept_peak(&to)
    };
    let paper = sweep("paper", &[]);
    assert!(paper > 0.0, "eq. (2) alone moves the tip");
    assert_eq!(sweep("off", &["--loads", s(&zero)]), 0.0, "sweep --loads turns eq. (2) off");
    assert_eq!(sweep("on", &["--loads", s(&zero), "--rotor"]), paper, "sweep --loads --rotor keeps it on");

    let campbell = |extra: &[&str]| tailboom(&[&["campbell", "--out", s(&out)][..], extra].concat());
    let orders = |text: &str| text.lines().find(|l| l.starts_with("  orders: ")).expect("the orders").to_string();
    let rotor = "1/rev, N/rev (4/rev), 2N/rev (8/rev)";
    let file = "4/rev (the file), 8/rev (the file), 12/rev (the file)";
    assert_eq!(orders(&campbell(&[])), format!("  orders: {rotor}"));
    assert_eq!(orders(&campbell(&["--loads", WAKE])), format!("  orders: {file}"), "campbell --loads: eq. (2) off");
    let on = campbell(&["--loads", WAKE, "--rotor"]);
    assert_eq!(orders(&on), format!("  orders: {file}, {rotor}"), "campbell --loads --rotor keeps it on");
}

#[test]
fn period_gives_a_file_without_its_period_line_its_period_and_goes_only_with_a_load_file() {
    let out = dir("loads-period");
    let text = std::fs::read_to_string(common::root().join(WAKE)).unwrap();
    let bare = out.join("bare.csv");
    std::fs::write(&bare, text.lines().filter(|l| !l.starts_with("# period")).collect::<Vec<_>>().join("\n")).unwrap();
    let e = refused(&["loads", "--file", s(&bare), "--out", s(&out)]);
    assert!(e.contains("no period: add a line `# period = revolution`"), "{e}");
    assert!(e.contains("[loads.period is --period revolution|blade-passage here]"), "the option named: {e}");
    let given = tailboom(&["loads", "--file", s(&bare), "--period", "revolution", "--out", s(&out)]);
    let header = tailboom(&["loads", "--file", WAKE, "--out", s(&out)]);
    let first = |t: &str| t.lines().skip(1).collect::<Vec<_>>().join("\n");
    assert!(given.contains("36 azimuths over one revolution"), "{given}");
    assert_eq!(first(&given), first(&header), "the same content as the file with its line");
    let e = refused(&["loads", "--file", WAKE, "--period", "blade-passage", "--out", s(&out)]);
    assert!(e.contains("line 2: period = revolution, and loads.period = 2 (one blade passage)"), "{e}");
    assert!(e.contains("is --period revolution|blade-passage here"), "{e}");
    let e = refused(&["simulate", "--period", "revolution", "--duration", "0.1", "--out", s(&out)]);
    assert!(e.contains("--period goes with a load file"), "{e}");
    let e = refused(&["campbell", "--period", "sideways", "--loads", WAKE, "--out", s(&out)]);
    assert!(e.contains("sideways") && e.contains("blade-passage"), "{e}");
}
