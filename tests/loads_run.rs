//! A periodic load file on the boom in motion: eq. (2) written as a file
//! runs as eq. (2)'s own closed-form harmonics do; a load varying along the
//! boom, fed as strip inputs held first-order at shrinking steps, converges
//! to the file's exact run; the mean load's root shear and moment are ∫ f dx
//! and ∫ f x dx by force summation (parametric, coupled, modes.file boom);
//! the periodic start repeats itself a period on.

use std::f64::consts::TAU;
use std::fmt::Write;
use std::sync::Arc;
use tailboom::loads::periodic::{PeriodicLoad, Spread};
use tailboom::loads::table::Samples;
use tailboom::physics::basis::Component;
use tailboom::physics::boom::Start;
use tailboom::physics::family::Family;
use tailboom::physics::model_file::{ModalModel, Model};
use tailboom::{BoomConfig, Loads, Plane, PointMass, RotorLoad, Simulation, STRIPS};

/// Eq. (2)'s c_F = α1 g(θ) as a blade-passage file of 360 azimuths, uniform at `stations`.
fn eq2_file(rotor: &RotorLoad, stations: &[f64]) -> Samples {
    let mut s = String::from("# period = blade passage\nazimuth [deg], x [m], c_z [1]\n");
    let n = f64::from(rotor.blades);
    for k in 0..360 {
        let theta = TAU * k as f64 / 360.0;
        let g = 1.0 + rotor.alpha2 * (1.0 + rotor.alpha3 * theta.cos()).powi(rotor.blades as i32);
        for x in stations {
            writeln!(s, "{:.17}, {x:.17}, {:.17e}", (theta / n).to_degrees(), rotor.alpha1 * g).unwrap();
        }
    }
    Samples::parse(&s).unwrap()
}

fn with_file(mut c: BoomConfig, file: Samples) -> BoomConfig {
    c.loads.file = Some(Arc::new(file));
    c
}

/// The largest |x| of each column.
fn peaks(rows: &[Vec<f64>]) -> Vec<f64> {
    (0..rows[0].len()).map(|i| rows.iter().fold(0.0_f64, |m, r| m.max(r[i].abs()))).collect()
}

#[test]
fn eq2_as_a_file_runs_as_eq2s_own_harmonics() {
    for zeta in [0.0, 0.02] {
        let rotor = RotorLoad { enabled: true, ..RotorLoad::default() };
        let base = BoomConfig { zeta, modes: 6, ..BoomConfig::default() };
        let length = base.geometry.length;
        let mut sim = Simulation::new(with_file(base.clone(), eq2_file(&rotor, &[0.0, 0.3 * length, length]))).unwrap();
        // The reference: eq. (2)'s binomial harmonics on the same modes, spread uniformly
        // (∫₀¹ φ dx̄ per mode), integrated by the family's own closed-form drive.
        let basis = sim.boom().families[0].clone();
        let per_newton = 1.0 / (basis.mass_per_length * basis.length);
        let harmonics = rotor.harmonics();
        let per_mode = |c: &Component| rotor.force_scale() * per_newton * c.shape.integral(0.0, 1.0);
        let series = (rotor.force_scale(), harmonics.as_slice());
        // its resultant at mid-boom, as the uniform load's
        let load = PeriodicLoad::cosine(
            "eq. (2)",
            (rotor.phase, rotor.blade_rate()),
            series,
            (&basis, 0),
            per_mode,
            Spread::HalfSine,
        )
        .unwrap();
        let mut reference = Family::new(basis.clone(), vec![Arc::new(load)], 0.0);
        let (h, mut rows) = (2.5e-4, Vec::new());
        for k in 1..=4000 {
            sim.step(h);
            reference.step(h);
            reference.update_phasors(k as f64 * h);
            let v = sim.vertical();
            let (a, b) = (v.root_loads(), reference.root_loads(0));
            rows.push(vec![
                v.tip_deflection(),
                reference.tip_deflection(0),
                v.tip_acceleration(),
                reference.tip_acceleration(0),
                a.shear,
                b.shear,
                a.moment,
                b.moment,
            ]);
        }
        let peak = peaks(&rows);
        for r in &rows {
            for i in (0..r.len()).step_by(2) {
                assert!((r[i] - r[i + 1]).abs() <= 1e-12 * peak[i], "ζ = {zeta}, column {i}: {} vs {}", r[i], r[i + 1]);
            }
        }
    }
}

/// A load varying along the boom, lagging in phase root to tip, in both
/// planes and in torsion: on strip i of 20, its value at ψ [N/m, N·m/m].
fn wake(plane: Plane, i: usize, psi: f64) -> f64 {
    let x = (i as f64 + 0.5) / STRIPS as f64;
    let (mean, a4, a8, lag) = match plane {
        Plane::Vertical => (60.0, 25.0, 8.0, 1.6),
        Plane::Lateral => (-12.0, 10.0, 3.0, 2.2),
        Plane::Torsion => (1.5, 2.0, 0.6, 1.2),
    };
    (1.0 - 0.5 * x) * (mean + a4 * (4.0 * psi - lag * x).cos() + a8 * (8.0 * psi - 1.8 * lag * x).cos())
}

/// [`wake`] as a revolution file constant on each strip: each strip's ends as stations, a jump between.
fn strip_file(length: f64) -> Samples {
    let mut s = String::from("# period = revolution\nazimuth [deg], x [m], q_z [N/m], q_y [N/m], t_x [N.m/m]\n");
    for k in 0..36 {
        let psi = TAU * k as f64 / 36.0;
        for i in 0..STRIPS {
            for end in [i, i + 1] {
                let x = end as f64 * length / STRIPS as f64;
                let [z, y, t] = [Plane::Vertical, Plane::Lateral, Plane::Torsion].map(|p| wake(p, i, psi));
                writeln!(s, "{}, {x:.17}, {z:.17e}, {y:.17e}, {t:.17e}", 10 * k).unwrap();
            }
        }
    }
    Samples::parse(&s).unwrap()
}

/// The tip outputs of every plane.
fn tips(sim: &Simulation) -> Vec<f64> {
    Plane::ALL.iter().flat_map(|&p| [sim.plane(p).tip_deflection(), sim.plane(p).root_loads().shear]).collect()
}

#[test]
fn strip_inputs_held_first_order_converge_to_the_files_exact_run() {
    let base = BoomConfig { zeta: 0.02, modes: 6, torsion_modes: 4, ..BoomConfig::default() };
    let (length, f) = (base.geometry.length, base.rotor.frequency);
    let period = 1.0 / f;
    // ψ = rotor.phase/N + Ω t
    let psi = |t: f64| base.rotor.phase / f64::from(base.rotor.blades) + TAU * f * t;
    let steps_of = |n: usize| period / n as f64;
    // the exact run, at every sample of the finest grid
    let finest = 11520;
    let mut exact = Simulation::new(with_file(base.clone(), strip_file(length))).unwrap();
    let mut truth = Vec::new();
    for _ in 0..finest {
        exact.step(steps_of(finest));
        truth.push(tips(&exact));
    }
    let peak = peaks(&truth);
    let mut errors = Vec::new();
    for n in [360, 720, 1440, 2880, 5760, 11520] {
        let h = steps_of(n);
        let mut sim = Simulation::new(base.clone()).unwrap();
        let mut worst = 0.0_f64;
        for k in 0..n {
            let (t0, t1) = (k as f64 * h, (k + 1) as f64 * h);
            for plane in Plane::ALL {
                let now = Loads { strips: std::array::from_fn(|i| wake(plane, i, psi(t0))), ..Loads::default() };
                let next: [f64; STRIPS] = std::array::from_fn(|i| wake(plane, i, psi(t1)));
                let rates =
                    Loads { strips: std::array::from_fn(|i| (next[i] - now.strips[i]) / h), ..Loads::default() };
                sim.plane_mut(plane).set_loads(&now);
                sim.plane_mut(plane).set_load_rates(&rates);
            }
            sim.step(h);
            let row = &truth[(k + 1) * (finest / n) - 1];
            for (i, (got, want)) in tips(&sim).iter().zip(row).enumerate() {
                worst = worst.max((got - want).abs() / peak[i]);
            }
        }
        errors.push((n, worst));
    }
    let orders: Vec<f64> = errors.windows(2).map(|w| (w[0].1 / w[1].1).log2()).collect();
    println!("steps per revolution, largest error of the signal's peak: {errors:?}; orders {orders:?}");
    // first-order hold: second order in h
    assert!(orders.iter().all(|p| (1.8..2.3).contains(p)), "{orders:?}");
    assert!(errors.last().unwrap().1 < 1e-6, "{errors:?}");
}

/// A steady load (the same at every azimuth), piecewise linear on irregular stations.
fn mean_file(length: f64) -> (Samples, Vec<f64>, [Vec<f64>; 3]) {
    let stations: Vec<f64> = [0.0, 0.04, 0.1, 0.25, 0.4, 0.55, 0.7, 0.9, 1.0].iter().map(|x| x * length).collect();
    let value = |p: usize, x: f64| {
        [[60.0, -30.0], [-12.0, 20.0], [1.5, -0.5]][p][0]
            + [[60.0, -30.0], [-12.0, 20.0], [1.5, -0.5]][p][1] * (x / length).powi(2)
    };
    let mut s = String::from("# period = revolution\nazimuth [deg], x [m], q_z [N/m], q_y [N/m], t_x [N.m/m]\n");
    for k in 0..4 {
        for x in &stations {
            writeln!(s, "{}, {x:.17}, {:.17e}, {:.17e}, {:.17e}", 90 * k, value(0, *x), value(1, *x), value(2, *x))
                .unwrap();
        }
    }
    let values = std::array::from_fn(|p| stations.iter().map(|&x| value(p, x)).collect());
    (Samples::parse(&s).unwrap(), stations, values)
}

/// ∫ f dx and ∫ f x dx of a load linear between stations, by Simpson's rule on each piece (exact to cubics).
fn integrals(x: &[f64], f: &[f64]) -> (f64, f64) {
    let (mut force, mut moment) = (0.0, 0.0);
    for j in 1..x.len() {
        let (a, b) = (x[j - 1], x[j]);
        let m = 0.5 * (f[j - 1] + f[j]);
        let w = (b - a) / 6.0;
        force += w * (f[j - 1] + 4.0 * m + f[j]);
        moment += w * (a * f[j - 1] + 4.0 * 0.5 * (a + b) * m + b * f[j]);
    }
    (force, moment)
}

fn statics_hold(config: BoomConfig, what: &str) {
    let length = config.geometry.length;
    let length = config.model.as_ref().map_or(length, |m| m.file.length);
    let (table, stations, values) = mean_file(length);
    let mut sim = Simulation::new(BoomConfig { start: Start::Static, ..with_file(config, table) }).unwrap();
    sim.apply_start().unwrap();
    for (p, plane) in Plane::ALL.into_iter().enumerate() {
        let (force, moment) = integrals(&stations, &values[p]);
        let root = sim.plane(plane).root_loads();
        assert!((root.shear - force).abs() <= 1e-12 * force.abs(), "{what} {plane:?}: shear {} vs {force}", root.shear);
        if plane == Plane::Torsion {
            continue;
        }
        assert!(
            (root.moment - moment).abs() <= 1e-12 * moment.abs(),
            "{what} {plane:?}: moment {} vs {moment}",
            root.moment
        );
        // about each gauge, the moment of what lies outboard: ∫_s (x − s) f dx
        for (k, gauge) in sim.boom().side(plane).gauges.iter().enumerate() {
            let s = gauge.x;
            let mut x: Vec<f64> = std::iter::once(s).chain(stations.iter().copied().filter(|&x| x > s)).collect();
            let at = |x: f64| {
                let j = stations.partition_point(|&y| y <= x).clamp(1, stations.len() - 1);
                let t = (x - stations[j - 1]) / (stations[j] - stations[j - 1]);
                values[p][j - 1] * (1.0 - t) + values[p][j] * t
            };
            let f: Vec<f64> = x.iter().map(|&x| at(x)).collect();
            let (force, first) = integrals(&x, &f);
            let want = first - s * force;
            x.clear();
            let got = sim.plane(plane).gauge_moment(k);
            assert!((got - want).abs() <= 1e-12 * want.abs(), "{what} {plane:?} gauge {k} at {s} m: {got} vs {want}");
        }
    }
}

#[test]
fn the_mean_loads_root_shear_and_moment_are_its_integrals() {
    let parametric = BoomConfig { modes: 6, torsion_modes: 4, ..BoomConfig::default() };
    statics_hold(parametric.clone(), "parametric");
    let mut fin = BoomConfig { modes: 10, torsion_modes: 10, ..BoomConfig::default() };
    fin.structure.masses[0] = PointMass { mass: 15.0, station: 4.0, rotary: 0.5, polar: 0.5, y: 0.3, z: 0.6 };
    statics_hold(fin.clone(), "coupled fin");
    let boom = tailboom::Boom::new(fin.clone()).unwrap();
    let file = ModalModel::of_boom(&boom, "fin", 40).unwrap();
    let model = Model::parse(&serde_json::to_string(&file).unwrap()).unwrap();
    statics_hold(BoomConfig { model: Some(Arc::new(model)), ..fin }, "modes.file");
}

#[test]
fn a_periodic_start_repeats_a_period_on() {
    let base = BoomConfig { zeta: 0.02, modes: 6, torsion_modes: 4, start: Start::Periodic, ..BoomConfig::default() };
    let length = base.geometry.length;
    let mut sim = Simulation::new(with_file(base.clone(), strip_file(length))).unwrap();
    sim.apply_start().unwrap();
    let n = 720;
    let h = 1.0 / base.rotor.frequency / n as f64;
    let mut first = Vec::new();
    for _ in 0..n {
        first.push(tips(&sim));
        sim.step(h);
    }
    let peak = peaks(&first);
    for row in &first {
        for (i, (now, was)) in tips(&sim).iter().zip(row).enumerate() {
            assert!((now - was).abs() <= 1e-10 * peak[i], "output {i}: {now:e} vs {was:e} of {:e}", peak[i]);
        }
        sim.step(h);
    }
}
