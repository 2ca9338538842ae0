//! `loads.period` (issue 28: "the period is one revolution or one blade
//! passage, said in the file's header or by a parameter"), through the FMI
//! 2.0 C functions in process: a file without its `# period = …` line runs
//! under the parameter as it runs with the line, to the bit, whichever is
//! set first; a header naming another period, or no period anywhere, or a
//! grid that does not close on the period the parameter gives, is refused
//! at initialization naming the file, the line and loads.period's value;
//! an invalid code is refused by name and value; the instance stays usable.

mod common;
use common::loads_fmu::{bare, Fmu, ERROR, OK, WAKE};
use common::modes_file::{temp_dir, write};

/// 8 azimuths `step` deg apart at 3 stations, in c_z, under the header line `period` (None: none):
/// a blade passage of 4 blades (90 deg) at a step of 11.25 deg.
fn eight_azimuths(period: Option<&str>, step: f64) -> String {
    let mut s = period.map_or(String::new(), |p| format!("# period = {p}\n")) + "azimuth [deg], x [m], c_z [1]\n";
    for k in 0..8 {
        let theta = std::f64::consts::TAU * k as f64 / 8.0;
        for (j, x) in [0.0, 2.0, 4.0].iter().enumerate() {
            s += &format!(
                "{}, {x}, {}\n",
                step * k as f64,
                0.01 * (1.0 + j as f64) * (1.0 + theta.cos() + 0.3 * (2.0 * theta).sin())
            );
        }
    }
    s
}

fn passage() -> String {
    eight_azimuths(Some("blade passage"), 11.25)
}

/// A run of `file` under `loads.period` = `period` (None: left at 0), set before or after the file.
fn run(dir: &std::path::Path, tag: &str, file: &str, period: Option<(i32, bool)>) -> Vec<[u64; 6]> {
    let fmu = Fmu::new(tag, dir);
    fmu.enter();
    if let Some((p, true)) = period {
        fmu.set_int("loads.period", p);
    }
    assert_eq!(fmu.set_file(file), OK, "{:?}", fmu.logged());
    if let Some((p, false)) = period {
        fmu.set_int("loads.period", p);
    }
    fmu.set_real("zeta", 0.02);
    fmu.set_int("initialState", 3);
    assert_eq!(fmu.exit(), OK, "{:?}", fmu.logged());
    let said = match period {
        Some((p, _)) if p != 0 => format!("(its period from loads.period = {p})"),
        _ => String::new(),
    };
    assert!(fmu.logged().iter().any(|(_, m)| m.contains("azimuths over") && m.contains(&said)), "{:?}", fmu.logged());
    fmu.run(300, 1e-3)
}

#[test]
fn a_file_without_its_period_line_runs_under_loads_period_as_with_it_to_the_bit() {
    let dir = temp_dir("period-same");
    write(&dir, "wake.csv", WAKE);
    write(&dir, "bare.csv", &bare(WAKE));
    let header = run(&dir, "rev-header", "wake.csv", None);
    assert!(header.iter().any(|r| r.iter().any(|&b| f64::from_bits(b) != 0.0)), "the file loads the boom");
    assert_eq!(run(&dir, "rev-before", "bare.csv", Some((1, true))), header, "loads.period = 1 set before the file");
    assert_eq!(run(&dir, "rev-after", "bare.csv", Some((1, false))), header, "loads.period = 1 set after the file");
    assert_eq!(run(&dir, "rev-both", "wake.csv", Some((1, false))), header, "the header and the parameter agreeing");
    write(&dir, "passage.csv", &passage());
    write(&dir, "passage-bare.csv", &bare(&passage()));
    let header = run(&dir, "bp-header", "passage.csv", None);
    assert_eq!(run(&dir, "bp-bare", "passage-bare.csv", Some((2, false))), header, "loads.period = 2");
    assert_eq!(run(&dir, "bp-both", "passage.csv", Some((2, true))), header);
    // the same rows as one revolution are another load (a quarter of the frequency): the parameter acts
    write(&dir, "passage-as-revolution.csv", &eight_azimuths(None, 45.0));
    assert_ne!(run(&dir, "bp-rev", "passage-as-revolution.csv", Some((1, false))), header);
}

/// Exit initialization refused with one line containing every needle.
#[track_caller]
fn refused_at_exit(fmu: &Fmu, needles: &[&str]) {
    let before = fmu.logged().len();
    assert_eq!(fmu.exit(), ERROR, "accepted: {:?}", fmu.logged());
    let new = fmu.new_lines(before);
    assert!(new.iter().any(|(_, m)| needles.iter().all(|n| m.contains(n))), "{needles:?} not in {new:?}");
}

#[test]
fn a_header_naming_another_period_is_refused_naming_both_and_the_instance_stays_usable() {
    let dir = temp_dir("period-mismatch");
    write(&dir, "wake.csv", WAKE);
    let fmu = Fmu::new("mismatch", &dir);
    fmu.enter();
    assert_eq!(fmu.set_file("wake.csv"), OK);
    fmu.set_int("loads.period", 2);
    refused_at_exit(
        &fmu,
        &["fmi2ExitInitializationMode: loads.file \"wake.csv\": line 2: period = revolution, and loads.period = 2 \
             (one blade passage): the file and the parameter disagree"],
    );
    fmu.set_int("loads.period", 1);
    assert_eq!(fmu.exit(), OK, "{:?}", fmu.logged());
    fmu.step(0.0, 1e-3);
    assert!(fmu.get("tip.v") != 0.0);
}

#[test]
fn without_a_period_or_with_a_grid_that_does_not_close_on_it_the_file_is_refused_at_initialization() {
    let dir = temp_dir("period-none");
    write(&dir, "bare.csv", &bare(WAKE));
    let fmu = Fmu::new("none", &dir);
    fmu.enter();
    assert_eq!(fmu.set_file("bare.csv"), OK, "accepted when set: loads.period may still come");
    refused_at_exit(
        &fmu,
        &["loads.file \"bare.csv\": no period: add a line `# period = revolution`", "set loads.period", "it is 0"],
    );
    // three azimuths 90 deg apart are no revolution: the grid is checked once the period is known
    let open = "azimuth [deg], x [m], q_z [N/m]\n0, 0, 1\n90, 0, 2\n180, 0, 3\n";
    write(&dir, "open.csv", open);
    assert_eq!(fmu.set_file("open.csv"), OK);
    fmu.set_int("loads.period", 1);
    refused_at_exit(
        &fmu,
        &[
            "loads.file \"open.csv\": line 4: azimuth = 180 deg: the grid of 3 azimuths",
            "does not close (the period loads.period = 1 gives)",
        ],
    );
    // 36 azimuths over 360 deg as a blade passage: one of a single blade, not of rotor.N = 4
    assert_eq!(fmu.set_file("bare.csv"), OK);
    fmu.set_int("loads.period", 2);
    refused_at_exit(&fmu, &["loads.file \"bare.csv\": a blade passage of 360 deg is one of 1 blades, and rotor.N = 4"]);
    fmu.set_int("loads.period", 1);
    assert_eq!(fmu.exit(), OK, "{:?}", fmu.logged());
    fmu.step(0.0, 1e-3);
    assert!(fmu.get("tip.w") != 0.0);
}

#[test]
fn an_invalid_loads_period_is_refused_by_name_and_value_and_the_instance_stays_usable() {
    let dir = temp_dir("period-invalid");
    write(&dir, "wake.csv", WAKE);
    let fmu = Fmu::new("invalid", &dir);
    fmu.enter();
    assert_eq!(fmu.set_file("wake.csv"), OK);
    for code in [3, -1, i32::MIN] {
        fmu.set_int("loads.period", code);
        refused_at_exit(
            &fmu,
            &[&format!("fmi2ExitInitializationMode: parameter loads.period = {code} is invalid: must be 0")],
        );
    }
    fmu.set_int("loads.period", 0);
    assert_eq!(fmu.exit(), OK, "{:?}", fmu.logged());
    fmu.step(0.0, 1e-3);
    // without a file the parameter says nothing
    let plain = Fmu::new("no-file", &dir);
    plain.enter();
    plain.set_int("loads.period", 2);
    assert_eq!(plain.exit(), OK, "{:?}", plain.logged());
}
