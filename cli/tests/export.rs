//! `tailboom modes --export`: a parametric boom as a modal model file. Each
//! mode's generalised mass and its orthogonality to the others, recomputed
//! from the file alone (its shapes, mass per length and lumped masses, by
//! Simpson's rule over the stations and the offset mass's kinematics), and
//! its frequencies against the physics core's.

mod common;
use common::{dir, tailboom, FIN};
use serde_json::Value;

fn array(v: &Value) -> Vec<f64> {
    v.as_array().expect("an array").iter().map(|x| x.as_f64().expect("a number")).collect()
}

/// ∫ f dx by Simpson's rule over equal intervals (an even number of them).
fn simpson(x: &[f64], f: &[f64]) -> f64 {
    let h = x[1] - x[0];
    assert!(x.windows(2).all(|w| ((w[1] - w[0]) / h - 1.0).abs() < 1e-9) && (x.len() - 1).is_multiple_of(2));
    let inner: f64 = (1..x.len() - 1).map(|k| if k % 2 == 1 { 4.0 * f[k] } else { 2.0 * f[k] }).sum();
    h / 3.0 * (f[0] + inner + f[x.len() - 1])
}

/// φ_aᵀ M φ_b from the file: distributed mass in w and v, polar inertia in φ,
/// and each lumped mass moving with u = (−z w′ − y v′, v − z φ, w + y φ).
fn mass_product(file: &Value, a: &Value, b: &Value) -> f64 {
    let x = array(&file["stations"]);
    let (m, i_x) = (array(&file["mass"]["distributed"]), array(&file["mass"]["polar"]));
    let (wa, wb, va, vb, pa, pb) =
        (array(&a["w"]), array(&b["w"]), array(&a["v"]), array(&b["v"]), array(&a["phi"]), array(&b["phi"]));
    let (dwa, dwb, dva, dvb) = (array(&a["w_slope"]), array(&b["w_slope"]), array(&a["v_slope"]), array(&b["v_slope"]));
    let f: Vec<f64> = (0..x.len()).map(|k| m[k] * (wa[k] * wb[k] + va[k] * vb[k]) + i_x[k] * pa[k] * pb[k]).collect();
    let mut sum = simpson(&x, &f);
    for lumped in file["mass"]["lumped"].as_array().unwrap() {
        let at = x.iter().position(|s| (s - lumped["x"].as_f64().unwrap()).abs() < 1e-12).expect("a station");
        let (mass, y, z) =
            (lumped["mass"].as_f64().unwrap(), lumped["y"].as_f64().unwrap(), lumped["z"].as_f64().unwrap());
        let (j, jx) = (lumped["J"].as_f64().unwrap(), lumped["Jx"].as_f64().unwrap());
        let u = |w: &[f64], dw: &[f64], v: &[f64], dv: &[f64], p: &[f64]| {
            [-z * dw[at] - y * dv[at], v[at] - z * p[at], w[at] + y * p[at]]
        };
        let (ua, ub) = (u(&wa, &dwa, &va, &dva, &pa), u(&wb, &dwb, &vb, &dvb, &pb));
        sum += mass * (0..3).map(|k| ua[k] * ub[k]).sum::<f64>()
            + jx * pa[at] * pb[at]
            + j * (dwa[at] * dwb[at] + dva[at] * dvb[at]);
    }
    sum
}

#[test]
fn an_exported_boom_carries_its_modes_generalised_masses() {
    let out = dir("export");
    let path = out.join("fin.json");
    let mut args =
        vec!["modes", "--exact-roots", "--set", "taper=true", "--set", "nModes=6", "--set", "nModesTorsion=4"];
    args.extend(FIN);
    args.extend(["--out", out.to_str().unwrap(), "--export", path.to_str().unwrap()]);
    tailboom(&args);
    let file: Value = serde_json::from_str(&std::fs::read_to_string(&path).unwrap()).unwrap();
    assert_eq!((file["format"].as_str(), file["version"].as_i64()), (Some("tailboom-modes"), Some(1)));
    let modes = file["modes"].as_array().unwrap();
    assert_eq!(modes.len(), 6 + 6 + 4, "every kept mode, the three planes coupled");
    let x = array(&file["stations"]);
    assert_eq!((x[0], *x.last().unwrap(), file["length"].as_f64()), (0.0, 4.0, Some(4.0)));
    let frequencies: Vec<f64> = modes.iter().map(|m| m["frequency_hz"].as_f64().unwrap()).collect();
    assert!(frequencies.windows(2).all(|w| w[0] <= w[1]), "by frequency");
    // The physics core's frequencies of the same boom.
    let mut c = tailboom::BoomConfig { modes: 6, torsion_modes: 4, ..tailboom::BoomConfig::default() };
    c.geometry.gamma = -0.02914; // the CLI's default, variant 3
    c.structure.taper = true;
    c.structure.masses[0] = tailboom::PointMass { mass: 15.0, station: 4.0, rotary: 0.0, polar: 0.5, y: 0.2, z: 0.6 };
    let boom = tailboom::Boom::new(c).unwrap();
    let mut core: Vec<f64> = tailboom::Plane::ALL.iter().flat_map(|&p| boom.frequencies(p)).collect();
    core.sort_by(f64::total_cmp);
    assert_eq!(frequencies, core);
    // Simpson on 200 intervals is good to about 1e-4 for the modes below 150 Hz (a wrong scale of a
    // component, its slope or its twist would be wrong by far more).
    let low = |m: &Value| m["frequency_hz"].as_f64().unwrap() < 150.0;
    for (i, a) in modes.iter().enumerate().filter(|(_, m)| low(m)) {
        let gm = a["generalised_mass"].as_f64().unwrap();
        let own = mass_product(&file, a, a);
        assert!((own / gm - 1.0).abs() < 5e-4, "mode {}: φᵀMφ {own} from the file vs its generalised mass {gm}", i + 1);
        for (j, b) in modes.iter().enumerate().filter(|(j, m)| *j < i && low(m)) {
            let cross = mass_product(&file, a, b);
            assert!(cross.abs() < 5e-4 * gm, "modes {} and {}: φᵀMφ = {cross}", j + 1, i + 1);
        }
    }
}
