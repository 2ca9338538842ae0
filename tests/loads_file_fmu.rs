//! `loads.file`, the periodic load file (issue 28), through the FMI 2.0 C
//! functions in process (the rlib): a run with the file is the physics'
//! run with its table to the bit; each broken file is refused with one line
//! naming the file, the line and the value while the instance keeps what it
//! had and stays usable; a station beyond the boom is refused at
//! initialization and the instance initialises once the file is unset;
//! the harmonics and their residual are logged; an FMU state belongs to its file.

use std::ptr::null_mut;
use std::sync::Arc;
use tailboom::fmi::abi::*;
use tailboom::{BoomConfig, Plane, Simulation};

mod common;
use common::loads_fmu::{Fmu, ERROR, OK, OUTPUTS, WAKE};
use common::log_lines::lines;
use common::modes_file::{temp_dir, write};

#[test]
fn a_run_with_the_file_is_the_physics_run_to_the_bit() {
    let dir = temp_dir("loads-run");
    write(&dir, "wake.csv", WAKE);
    let fmu = Fmu::new("loads-run", &dir);
    fmu.enter();
    assert_eq!(fmu.set_file("wake.csv"), OK, "{:?}", lines("loads-run"));
    fmu.set_real("loads.scale", 1.5);
    fmu.set_real("zeta", 0.02);
    assert_eq!(fmu.exit(), OK, "{:?}", lines("loads-run"));
    let log = lines("loads-run");
    assert!(
        log.iter().any(|(_, m)| m.contains("loads.file \"wake.csv\": 36 azimuths over one revolution, 14 stations")
            && m.contains("18 of the 18 harmonics it resolves kept")),
        "{log:#?}"
    );
    assert!(log.iter().any(|(_, m)| m.contains("q_z, the residual of the harmonics kept at the samples")), "{log:#?}");
    let mut config = BoomConfig { zeta: 0.02, ..BoomConfig::default() };
    config.loads.file = Some(Arc::new(tailboom::loads::table::Samples::parse(WAKE).unwrap()));
    config.loads.scale = 1.5;
    let mut sim = Simulation::new(config).unwrap();
    let h = 1e-3;
    for k in 0..500 {
        fmu.step(k as f64 * h, h);
        sim.step(h);
        let want = [
            sim.plane(Plane::Vertical).tip_deflection(),
            sim.plane(Plane::Lateral).tip_deflection(),
            sim.plane(Plane::Torsion).tip_deflection(),
            sim.plane(Plane::Vertical).root_loads().moment,
            sim.plane(Plane::Lateral).root_loads().moment,
            sim.plane(Plane::Vertical).root_loads().shear,
        ];
        for (name, want) in OUTPUTS.iter().zip(want) {
            assert_eq!(fmu.get(name).to_bits(), want.to_bits(), "step {k}: {name}");
        }
    }
    assert!(fmu.get("tip.phi").abs() > 0.0 && fmu.get("tip.v").abs() > 0.0);
}

#[test]
fn broken_files_are_refused_by_file_line_and_value_and_the_instance_stays_usable() {
    let dir = temp_dir("loads-broken");
    write(&dir, "wake.csv", WAKE);
    let head = "# period = revolution\nazimuth [deg], x [m], q_z [N/m]\n";
    let cases = [
        (
            "uneven.csv",
            format!("{head}0,0,1\n90,0,1\n185,0,1\n270,0,1\n"),
            "line 5: azimuth = 185 deg, 180 deg expected",
        ),
        ("open.csv", format!("{head}0,0,1\n90,0,1\n180,0,1\n"), "line 5: azimuth = 180 deg: the grid of 3 azimuths"),
        ("order.csv", format!("{head}0,1,1\n0,0.5,1\n"), "line 4: x = 0.5 m after 1 m: stations must increase"),
        ("nan.csv", format!("{head}0,0,1\n180,0,NaN\n"), "line 4: q_z = NaN: must be finite"),
        (
            "unit.csv",
            "# period = revolution\nazimuth [deg], x [m], q_z [lbf/in]\n".into(),
            "line 2: column \"q_z [lbf/in]\": unit [lbf/in] is not N/m",
        ),
        ("column.csv", "# period = revolution\nazimuth [deg], q_z [N/m]\n0,0\n".into(), "line 2: no column x [m]"),
    ];
    let fmu = Fmu::new("loads-broken", &dir);
    fmu.enter();
    assert_eq!(fmu.set_file("wake.csv"), OK);
    for (file, text, needle) in &cases {
        write(&dir, file, text);
        let before = lines("loads-broken").len();
        assert_eq!(fmu.set_file(file), ERROR, "{file} accepted");
        let new = fmu.new_lines(before);
        assert_eq!(new.len(), 1, "{file}: {new:?}");
        let want = format!("fmi2SetString: loads.file \"{file}\": {needle}");
        assert!(new[0].1.starts_with(&want), "{:?} is not {want:?}", new[0].1);
    }
    let missing = fmu.set_file("none.csv");
    assert_eq!(missing, ERROR);
    // a file over 64 MiB is refused unread
    let big = dir.join("big.csv");
    std::fs::File::create(&big).unwrap().set_len((64 << 20) + 1).unwrap();
    let before = lines("loads-broken").len();
    assert_eq!(fmu.set_file("big.csv"), ERROR);
    assert!(
        fmu.new_lines(before)[0].1.contains("67108865 bytes, more than a load file holds"),
        "{:?}",
        fmu.new_lines(before)
    );
    std::fs::remove_file(&big).unwrap();
    // the file it had is kept: the run loads the boom
    assert_eq!(fmu.exit(), OK, "{:?}", lines("loads-broken"));
    fmu.step(0.0, 1e-3);
    assert!(fmu.get("tip.v") != 0.0, "the wake file's lateral load acts");
}

#[test]
fn a_station_beyond_the_boom_is_refused_at_initialization_and_an_fmu_state_keeps_to_its_file() {
    let dir = temp_dir("loads-length");
    write(&dir, "wake.csv", WAKE);
    let fmu = Fmu::new("loads-length", &dir);
    fmu.enter();
    assert_eq!(fmu.set_file("wake.csv"), OK);
    fmu.set_real("L", 3.5);
    let before = lines("loads-length").len();
    assert_eq!(fmu.exit(), ERROR);
    let new = fmu.new_lines(before);
    assert!(
        new.iter().any(|(_, m)| m.contains("loads.file \"wake.csv\": line ")
            && m.contains("m is outside the boom, [0, L = 3.5 m]")),
        "{new:?}"
    );
    // usable after: the boom as long as the file's
    fmu.set_real("L", 4.0);
    assert_eq!(fmu.exit(), OK, "{:?}", lines("loads-length"));
    fmu.step(0.0, 1e-3);
    let mut state = null_mut();
    assert_eq!(unsafe { fmi2GetFMUstate(fmu.c, &mut state) }, OK);
    let other = Fmu::new("loads-none", &dir);
    other.enter();
    assert_eq!(other.exit(), OK);
    let before = lines("loads-none").len();
    assert_eq!(unsafe { fmi2SetFMUstate(other.c, state) }, ERROR);
    assert!(other.new_lines(before)[0]
        .1
        .contains("the FMU state is of loads.file \"wake.csv\", this instance uses no loads.file"));
    assert_eq!(unsafe { fmi2SetFMUstate(fmu.c, state) }, OK);
    unsafe { fmi2FreeFMUstate(fmu.c, &mut state) };
}
