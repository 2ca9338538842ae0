//! The modal model file as the boom's fourth source of modes: a parametric
//! boom written to a file and read back runs as the parametric boom does,
//! every output to 1e-12 of its signal; a file's modes are classified and
//! damped as the format says; and every broken rule of the format is refused
//! by name.

use std::sync::Arc;
use tailboom::physics::model_file::{ModalModel, Model};
use tailboom::{BoomConfig, Loads, Plane, PointMass, Simulation, GAUGES, STRIPS};

/// A boom that uses every part of the model: a fin off the axis in y and z,
/// a gearbox on the axis, a flexible root in all three planes, both rotors.
fn real_boom() -> BoomConfig {
    let mut c = BoomConfig::default();
    c.structure.masses[0] = PointMass { mass: 15.0, station: 4.0, rotary: 0.5, polar: 0.8, y: 0.3, z: 0.6 };
    c.structure.masses[1] = PointMass { mass: 20.0, station: 2.1, rotary: 0.3, polar: 0.0, y: 0.0, z: 0.0 };
    c.structure.root_compliance = 2e-7;
    c.structure.root_compliance_lat = 3e-7;
    c.structure.root_compliance_torsion = 1e-6;
    c.zeta = 0.02;
    c.rotor.enabled = true;
    c.tail_rotor.enabled = true;
    c.roots = tailboom::Roots::Exact;
    c
}

/// `config` written as a file at `intervals` and read back as its text is.
fn round_trip(config: &BoomConfig, intervals: usize) -> BoomConfig {
    let boom = tailboom::Boom::new(config.clone()).unwrap();
    let file = ModalModel::of_boom(&boom, "round trip", intervals).unwrap();
    let model = Model::parse(&serde_json::to_string(&file).unwrap()).unwrap();
    BoomConfig { model: Some(Arc::new(model)), ..config.clone() }
}

/// Loads on every input that varies in time: strips and tip in z and y,
/// torque strips and tip torque, the root's motion in every plane.
fn loads(t: f64) -> [Loads; 3] {
    let s = |f: f64, phase: f64| (std::f64::consts::TAU * f * t + phase).sin();
    let plane = |k: f64| Loads {
        total: 300.0 * k * s(7.0, k),
        strips: std::array::from_fn(|i| 40.0 * k * s(3.0 + i as f64 * 0.7, 0.3 * i as f64)),
        tip: 150.0 * k * s(11.0, 1.0 + k),
        root_motion: [2.0 * k * s(5.0, 0.2), 0.5 * k * s(9.0, 0.4)],
    };
    [plane(1.0), plane(0.7), Loads { total: 0.0, ..plane(0.2) }]
}

/// Every output of every plane after each of `steps` steps of 1 ms, the
/// loads held first-order (ramped to their next sample).
fn history(config: BoomConfig, steps: usize) -> Vec<Vec<f64>> {
    let mut sim = Simulation::new(config).unwrap();
    let mut rows = Vec::new();
    for k in 0..steps {
        // First-order hold: each load ramps to its next sample over the step.
        let (now, next) = (loads(k as f64 * 1e-3), loads((k + 1) as f64 * 1e-3));
        for plane in Plane::ALL {
            let (a, b) = (&now[plane as usize], &next[plane as usize]);
            let per_second = |x: f64, y: f64| (y - x) / 1e-3;
            let rates = Loads {
                total: per_second(a.total, b.total),
                strips: std::array::from_fn(|i| per_second(a.strips[i], b.strips[i])),
                tip: per_second(a.tip, b.tip),
                root_motion: [0, 1].map(|i| per_second(a.root_motion[i], b.root_motion[i])),
            };
            sim.plane_mut(plane).set_loads(a);
            sim.plane_mut(plane).set_load_rates(&rates);
        }
        sim.step(1e-3);
        let mut row = Vec::new();
        for plane in Plane::ALL {
            let v = sim.plane(plane);
            let r = v.root_loads();
            row.extend([v.tip_deflection(), v.tip_velocity(), v.tip_acceleration(), r.moment, r.shear, r.strain]);
            row.extend((0..STRIPS).map(|i| v.strip_deflection(i)));
            if plane != Plane::Torsion {
                row.extend((0..GAUGES).flat_map(|g| [v.gauge_moment(g), v.gauge_strain(g)]));
            }
        }
        rows.push(row);
    }
    rows
}

/// The largest error of `got` against `want` in each output, relative to
/// that output's largest magnitude over the run.
fn worst(got: &[Vec<f64>], want: &[Vec<f64>]) -> (f64, usize) {
    let mut worst = (0.0, 0);
    for j in 0..want[0].len() {
        let signal = want.iter().fold(0.0_f64, |m, r| m.max(r[j].abs()));
        let error = got.iter().zip(want).fold(0.0_f64, |m, (g, w)| m.max((g[j] - w[j]).abs()));
        if signal > 0.0 && error / signal > worst.0 {
            worst = (error / signal, j);
        }
    }
    worst
}

#[test]
fn a_parametric_boom_read_back_from_its_file_runs_as_it_does() {
    // The shapes are cubic between stations: the error falls as h⁴, to
    // 2e-9 of the signal at 200 intervals and 2e-13 at 2,000.
    for config in [BoomConfig::default(), real_boom()] {
        let want = history(config.clone(), 2000);
        let got = history(round_trip(&config, 2000), 2000);
        let (error, at) = worst(&got, &want);
        assert!(error <= 1e-12, "output {at}: {error:e} of its signal");
    }
}

#[test]
fn a_kink_between_stations_costs_the_cubic_its_order() {
    // A roll inertia away from the tip makes the twist's slope jump there:
    // one slope per station cannot carry it, and the error falls as h².
    let mut config = real_boom();
    config.structure.masses[1].polar = 0.4;
    let want = history(config.clone(), 400);
    let error = |n| worst(&history(round_trip(&config, n), 400), &want).0;
    let (coarse, fine) = (error(200), error(1000));
    let order = (coarse / fine).ln() / 5.0_f64.ln();
    assert!((1.8..2.2).contains(&order), "order {order}: {coarse:e} at 200, {fine:e} at 1000 intervals");
}

/// The default boom's file, as JSON to break.
fn default_file() -> serde_json::Value {
    let boom = tailboom::Boom::new(BoomConfig::default()).unwrap();
    serde_json::to_value(ModalModel::of_boom(&boom, "default", 20).unwrap()).unwrap()
}

#[test]
fn a_mode_takes_its_own_damping_parameter_then_the_files_then_zeta() {
    let mut file = default_file();
    file["modes"][0]["damping"] = 0.05.into();
    let model = Arc::new(Model::parse(&file.to_string()).unwrap());
    let zetas = |config: BoomConfig| {
        let boom = tailboom::Boom::new(BoomConfig { model: Some(model.clone()), ..config }).unwrap();
        boom.modes(Plane::Vertical).iter().map(|m| m.oscillator.zeta).collect::<Vec<f64>>()
    };
    let config = BoomConfig { zeta: 0.01, ..BoomConfig::default() };
    assert_eq!(zetas(config.clone())[..2], [0.05, 0.01]);
    let mut own = config;
    own.mode_zeta[0][0] = Some(0.03);
    assert_eq!(zetas(own)[..2], [0.03, 0.01]);
}

#[test]
fn every_broken_rule_is_refused_by_its_field_and_value() {
    use serde_json::json;
    type Breaks = Box<dyn Fn(&mut serde_json::Value)>;
    let cases: Vec<(&str, Breaks)> = vec![
        ("format", Box::new(|f| f["format"] = json!("tailboom-defaults"))),
        ("version", Box::new(|f| f["version"] = json!(2))),
        ("stations[3]", Box::new(|f| f["stations"][3] = json!(0.1))),
        ("modes[1].w", Box::new(|f| f["modes"][1]["w"].as_array_mut().unwrap().pop().map(drop).unwrap())),
        ("modes[0].frequency_hz", Box::new(|f| f["modes"][0]["frequency_hz"] = json!(0.0))),
        ("modes[2].generalised_mass", Box::new(|f| f["modes"][2]["generalised_mass"] = json!(-1.0))),
        ("modes[0].damping", Box::new(|f| f["modes"][0]["damping"] = json!(1.0))),
        ("length", Box::new(|f| f["length"] = json!(0.0))),
        ("mass.total", Box::new(|f| f["mass"]["total"] = json!(10.0))),
        ("section.EI_z[4]", Box::new(|f| f["section"]["EI_z"][4] = json!(0.0))),
        ("modes[1].frequency_hz", Box::new(|f| f["modes"][1]["frequency_hz"] = json!(1.0))),
        ("modes[0].w[0]", Box::new(|f| f["modes"][0]["w"][0] = json!(0.5))),
    ];
    for (field, breaks) in cases {
        let mut file = default_file();
        breaks(&mut file);
        let e = Model::parse(&file.to_string()).unwrap_err();
        assert_eq!(e.field, field, "{e}");
    }
    // A number beyond f64's range is no number JSON can give.
    let text = default_file().to_string().replacen("\"length\":4.0", "\"length\":1e999", 1);
    assert!(Model::parse(&text).unwrap_err().to_string().contains("number out of range"), "1e999");
    let e = Model::parse("{\"format\": \"tailboom-modes\"}").unwrap_err();
    assert!(e.to_string().contains("missing field"), "{e}");
}

#[test]
fn a_files_modes_are_one_family_counted_in_the_plane_of_most_energy() {
    let boom = tailboom::Boom::new(round_trip(&real_boom(), 200)).unwrap();
    let parametric = tailboom::Boom::new(real_boom()).unwrap();
    assert_eq!(boom.families.len(), 1);
    assert_eq!(boom.families[0].origin, tailboom::physics::basis::Origin::Given);
    for plane in Plane::ALL {
        let (got, want) = (boom.frequencies(plane), parametric.frequencies(plane));
        assert_eq!(got.len(), want.len(), "{plane:?}");
        got.iter().zip(&want).for_each(|(g, w)| assert!((g - w).abs() <= 1e-12 * w, "{plane:?}: {g} Hz, {w} Hz"));
        for (a, b) in boom.modes(plane).iter().zip(parametric.modes(plane)) {
            a.shares.iter().zip(b.shares).for_each(|(x, y)| assert!((x - y).abs() < 1e-6, "{plane:?} shares {x} {y}"));
        }
    }
    assert!((boom.total_mass() - parametric.total_mass()).abs() <= 1e-12 * parametric.total_mass());
}

/// pyNastran's `beam_modes` (a 10 in steel rod, clamped, a CONM2 at the tip)
/// as `scripts/import-nastran.sh` writes it from the OP2.
fn nastran() -> BoomConfig {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/nastran/beam_modes.json");
    let model = Model::parse(&std::fs::read_to_string(path).unwrap()).unwrap();
    let mut config =
        BoomConfig { model: Some(Arc::new(model)), start: tailboom::boom::Start::Static, ..BoomConfig::default() };
    config.gauges = [0.0254, 0.0635, 0.127, 0.2032];
    config
}

#[test]
fn nastrans_modes_hold_a_static_tip_load_as_the_beam_does() {
    // Force summation is exact in statics whatever the modes kept: the root
    // carries F and F L. The deflection is the modes' sum: Timoshenko's
    // FL³/3EI (1 + 3EI/(κGAL²)) (the deck's PBARL ROD carries shear
    // flexibility; E = 3.0e7, G = 1.1628e7 psi, r/L = 0.1, Cowper's κ for a
    // solid circle), short of it by the four bending modes' truncation
    // (the uniform cantilever's: 0.99939).
    let force = 100.0;
    let mut sim = Simulation::new(nastran()).unwrap();
    sim.plane_mut(Plane::Vertical).set_point_loads(0.0, force);
    sim.apply_start().unwrap();
    let model = sim.boom().config.model.clone().unwrap();
    let (l, ei) = (model.file.length, model.file.section.as_ref().unwrap().EI_z[0]);
    let v = sim.plane(Plane::Vertical);
    let r = v.root_loads();
    assert!((r.shear - force).abs() <= 1e-9 * force, "root shear {}", r.shear);
    assert!((r.moment - force * l).abs() <= 1e-9 * force * l, "root moment {}", r.moment);
    let (e, g, r_over_l) = (3.0e7, 1.1628e7, 0.1);
    let nu = e / (2.0 * g) - 1.0;
    let kappa = 6.0 * (1.0 + nu) / (7.0 + 6.0 * nu);
    let shear = 3.0 * e * r_over_l * r_over_l / (4.0 * kappa * g);
    let beam = force * l.powi(3) / (3.0 * ei) * (1.0 + shear);
    let ratio = v.tip_deflection() / beam;
    assert!((ratio - 0.99939).abs() < 5e-4, "tip deflection {} of Timoshenko's {beam}: {ratio}", v.tip_deflection());
    for g in 0..GAUGES {
        let x = sim.boom().config.gauges[g];
        let want = force * (l - x);
        assert!((v.gauge_moment(g) - want).abs() <= 1e-9 * force * l, "gauge {g}: {} for {want}", v.gauge_moment(g));
    }
    // The lateral plane and the twist carry nothing.
    assert!(sim.plane(Plane::Torsion).tip_deflection().abs() < 1e-12);
}

mod fuzz {
    use super::*;
    use proptest::prelude::*;

    /// The default boom's file at 20 intervals, as text.
    fn text() -> String {
        default_file().to_string()
    }

    /// Reads `text` as the FMU does; when it parses, builds the boom and
    /// steps it once under a tip load: nothing may panic, and a boom that
    /// builds gives finite outputs.
    fn survives(text: &str) -> Result<(), TestCaseError> {
        let Ok(model) = Model::parse(text) else { return Ok(()) };
        let config = BoomConfig { model: Some(Arc::new(model)), gauges: [0.0; GAUGES], ..BoomConfig::default() };
        let Ok(mut sim) = Simulation::new(config) else { return Ok(()) };
        sim.plane_mut(Plane::Vertical).set_point_loads(0.0, 100.0);
        sim.step(1e-3);
        let tip = sim.plane(Plane::Vertical).tip_deflection();
        prop_assert!(tip.is_finite(), "tip deflection {tip}");
        Ok(())
    }

    proptest! {
        #![proptest_config(ProptestConfig { cases: 300, failure_persistence: None, ..ProptestConfig::default() })]

        /// Bytes of a valid file changed, cut or inserted anywhere.
        #[test]
        fn a_damaged_file_is_refused_or_read_never_a_panic(
            edits in proptest::collection::vec((any::<prop::sample::Index>(), any::<u8>(), 0..3u8), 1..8),
            cut in any::<prop::sample::Index>(),
        ) {
            let mut bytes = text().into_bytes();
            for (at, byte, kind) in edits {
                let i = at.index(bytes.len());
                match kind {
                    0 => bytes[i] = byte,
                    1 => bytes.insert(i, byte),
                    _ => { bytes.remove(i); }
                }
            }
            if cut.index(4) == 0 {
                bytes.truncate(cut.index(bytes.len()));
            }
            survives(&String::from_utf8_lossy(&bytes))?;
        }

        /// Any number in any numeric field: refused by name, or a boom that runs.
        #[test]
        fn any_number_anywhere_is_refused_or_runs(
            path in prop::sample::select(vec![
                "/length", "/stations/3", "/mass/total", "/mass/distributed/5", "/mass/polar/0",
                "/section/EI_z/2", "/section/c_y/20", "/modes/0/frequency_hz", "/modes/1/generalised_mass",
                "/modes/2/damping", "/modes/3/w/7", "/modes/0/w_slope/0", "/modes/5/phi/20",
            ]),
            value in prop_oneof![any::<f64>(), -1e3..1e3f64, Just(0.0), Just(-0.0), Just(f64::MIN_POSITIVE), Just(1e300)],
        ) {
            let mut file = default_file();
            if let Some(slot) = file.pointer_mut(path) {
                *slot = serde_json::Number::from_f64(value).map_or(serde_json::Value::Null, serde_json::Value::Number);
            }
            survives(&file.to_string())?;
        }
    }
}

#[test]
fn a_file_of_one_planes_modes_leaves_the_others_rigid() {
    // Only the vertical modes: the lateral plane and the twist have no modes, so under a
    // static load they do not deflect, and force summation still gives their root loads.
    let mut file = default_file();
    let vertical: Vec<serde_json::Value> = file["modes"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|m| m["v"].as_array().unwrap().iter().all(|x| x.as_f64() == Some(0.0)))
        .filter(|m| m["phi"].as_array().unwrap().iter().all(|x| x.as_f64() == Some(0.0)))
        .cloned()
        .collect();
    assert_eq!(vertical.len(), 4);
    file["modes"] = vertical.into();
    let model = Arc::new(Model::parse(&file.to_string()).unwrap());
    let config = BoomConfig { model: Some(model), start: tailboom::boom::Start::Static, ..BoomConfig::default() };
    let mut sim = Simulation::new(config).unwrap();
    assert_eq!(sim.boom().frequencies(Plane::Lateral).len(), 0);
    assert!(sim.boom().side(Plane::Lateral).spectrum.iter().all(|f| f.is_nan()));
    for plane in Plane::ALL {
        sim.plane_mut(plane).set_point_loads(0.0, 100.0);
    }
    sim.apply_start().unwrap();
    sim.step(1e-3);
    let l = 4.0;
    for plane in [Plane::Lateral, Plane::Torsion] {
        let v = sim.plane(plane);
        assert_eq!(v.tip_deflection(), 0.0, "{plane:?}");
        let r = v.root_loads();
        assert!((r.shear - 100.0).abs() < 1e-9, "{plane:?}: root shear {}", r.shear);
    }
    assert!((sim.plane(Plane::Lateral).root_loads().moment - 100.0 * l).abs() < 1e-9);
    assert!(sim.plane(Plane::Vertical).tip_deflection() > 0.0);
}
