//! ns per step of the physics core: 1, 4, 10 modes; a new F_z every step,
//! all 20 strip loads every step, or the built-in rotor load; the same on
//! the real boom (numerical modes), and the cost of computing its modes;
//! a coupled basis (a fin off the axis): its modes, and its step against
//! the number of modes; a modal model file: the cost of loading one, and
//! its step against the number of modes.

use criterion::{black_box, criterion_group, criterion_main, BenchmarkId, Criterion};
use std::sync::Arc;
use tailboom::physics::model_file::{ModalModel, Model};
use tailboom::{Boom, BoomConfig, Loads, Plane, PointMass, Simulation};

const H: f64 = 1e-3;

fn sim(modes: usize, rotor: bool) -> Simulation {
    let mut config = BoomConfig { modes, ..BoomConfig::default() };
    config.rotor.enabled = rotor;
    Simulation::new(config).unwrap()
}

/// Tapered, a 30 kg tail rotor and gearbox at the tip, a 10 kg intermediate
/// gearbox at 2.6 m, a flexible root.
fn real_boom(modes: usize) -> BoomConfig {
    let mut c = BoomConfig { modes, ..BoomConfig::default() };
    c.structure.taper = true;
    c.structure.masses[0] = PointMass { mass: 30.0, station: 4.0, rotary: 3.0, polar: 0.0, ..PointMass::default() };
    c.structure.masses[1] = PointMass { mass: 10.0, station: 2.6, rotary: 0.2, polar: 0.0, ..PointMass::default() };
    c.structure.root_compliance = 1e-7;
    c
}

fn real_boom_modes(c: &mut Criterion) {
    c.bench_function("modes/real boom, 10 modes", |b| b.iter(|| Boom::new(black_box(real_boom(10))).unwrap()));
    c.bench_function("modes/paper boom, 10 modes", |b| {
        b.iter(|| Boom::new(black_box(BoomConfig { modes: 10, ..BoomConfig::default() })).unwrap())
    });
    let mut group = c.benchmark_group("step real boom");
    for modes in [4, 10] {
        group.bench_with_input(BenchmarkId::new("F_z", modes), &modes, |b, &n| {
            point_loads(b, Simulation::new(real_boom(n)).unwrap())
        });
        group.bench_with_input(BenchmarkId::new("F_z and root.a_z", modes), &modes, |b, &n| {
            let mut s = Simulation::new(real_boom(n)).unwrap();
            let mut total = 0.0;
            b.iter(|| {
                total += 1.0;
                s.vertical_mut().set_point_loads_and_root_motion(black_box(total), 0.0, [black_box(1e-3 * total), 0.0]);
                s.step(H);
                black_box(s.vertical().tip_deflection())
            })
        });
    }
    group.finish();
}

/// A new F_z every step, then the step and a tip read.
fn point_loads(b: &mut criterion::Bencher, mut s: Simulation) {
    let mut total = 0.0;
    b.iter(|| {
        total += 1.0;
        s.vertical_mut().set_point_loads(black_box(total), 0.0);
        s.step(H);
        black_box(s.vertical().tip_deflection())
    })
}

fn steps(c: &mut Criterion) {
    let mut group = c.benchmark_group("step");
    for modes in [1, 4, 10] {
        group.bench_with_input(BenchmarkId::new("F_z", modes), &modes, |b, &n| point_loads(b, sim(n, false)));
        // The FMU hot path's physics alone: what benches/fmu_abi.rs asks, without the C ABI.
        group.bench_with_input(BenchmarkId::new("F_z, four outputs", modes), &modes, |b, &n| {
            let (mut s, mut total) = (sim(n, false), 0.0);
            b.iter(|| {
                total += 1.0;
                s.vertical_mut().set_point_loads(black_box(total), 0.0);
                s.step(H);
                let v = s.vertical();
                let root = v.root_loads();
                black_box([v.tip_deflection(), v.tip_acceleration(), root.moment, root.strain])
            })
        });
        group.bench_with_input(BenchmarkId::new("strips", modes), &modes, |b, &n| {
            let mut s = sim(n, false);
            let mut loads = Loads { strips: [1.0; 20], ..Loads::default() };
            b.iter(|| {
                for q in loads.strips.iter_mut() {
                    *q += 1.0;
                }
                s.vertical_mut().set_loads(black_box(&loads));
                s.step(H);
                black_box(s.vertical().tip_deflection())
            })
        });
        group.bench_with_input(BenchmarkId::new("rotor", modes), &modes, |b, &n| {
            let mut s = sim(n, true);
            b.iter(|| {
                s.step(H);
                black_box(s.vertical().tip_deflection())
            })
        });
    }
    group.finish();
}

/// 4 vertical + 4 lateral + 4 torsion modes, every family loaded every
/// step (a total and a tip load, root motion), beside the vertical alone.
fn three_axes(c: &mut Criterion) {
    let mut group = c.benchmark_group("three axes");
    let live = |planes: &'static [Plane]| {
        move |b: &mut criterion::Bencher| {
            let mut s = Simulation::new(BoomConfig::default()).unwrap();
            let mut k = 0.0;
            b.iter(|| {
                k += 1.0;
                for &p in planes {
                    s.plane_mut(p).set_point_loads_and_root_motion(black_box(k), black_box(0.5 * k), [1e-3 * k, 0.0]);
                }
                s.step(H);
                black_box(planes.iter().map(|&p| s.plane(p).tip_deflection()).sum::<f64>())
            })
        }
    };
    group.bench_function("vertical only, 4 modes", live(&[Plane::Vertical]));
    group.bench_function("all three, 4 + 4 + 4 modes", live(&[Plane::Vertical, Plane::Lateral, Plane::Torsion]));
    group.finish();
}

/// A 15 kg fin at the tip, its centre of gravity 0.6 m above the axis and
/// 0.3 m aside: one coupled family of all three planes.
fn fin(modes: usize) -> BoomConfig {
    let mut c = BoomConfig { modes, torsion_modes: modes, ..BoomConfig::default() };
    c.structure.masses[0] = PointMass { mass: 15.0, station: 4.0, rotary: 0.5, polar: 0.5, y: 0.3, z: 0.6 };
    c
}

/// The coupled basis: the cost of computing 3 × n modes, and of a step
/// loaded in all three planes, against the number of modes.
fn coupled(c: &mut Criterion) {
    c.bench_function("modes/coupled fin, 3 x 10 modes", |b| b.iter(|| Boom::new(black_box(fin(10))).unwrap()));
    let mut group = c.benchmark_group("step coupled");
    for modes in [1, 4, 10] {
        group.bench_with_input(BenchmarkId::new("F_z, F_y, T_tip", 3 * modes), &modes, |b, &n| {
            tip_loads_in_every_plane(b, Simulation::new(fin(n)).unwrap())
        });
    }
    group.finish();
}

/// A step with a new tip load in every plane, and every plane's tip read.
fn tip_loads_in_every_plane(b: &mut criterion::Bencher, mut s: Simulation) {
    let mut k = 0.0;
    b.iter(|| {
        k += 1.0;
        for p in Plane::ALL {
            s.plane_mut(p).set_point_loads(0.0, black_box(k));
        }
        s.step(H);
        black_box(Plane::ALL.map(|p| s.plane(p).tip_deflection()))
    })
}

/// A modal model file of `modes` modes a plane at `intervals` intervals (the fin boom's).
fn model_text(modes: usize, intervals: usize) -> String {
    let boom = Boom::new(fin(modes)).unwrap();
    serde_json::to_string(&ModalModel::of_boom(&boom, "fin", intervals).unwrap()).unwrap()
}

/// A modal model file: the cost of reading one (parse and check, then the
/// boom's basis from it) against its stations, and of a step of its boom
/// against its modes (and, to show it does not depend on them, its stations).
fn model_file(c: &mut Criterion) {
    let mut group = c.benchmark_group("modes file");
    for intervals in [50, 200, 800] {
        let text = model_text(10, intervals);
        group.bench_with_input(BenchmarkId::new("load 30 modes, stations", intervals + 1), &text, |b, text| {
            b.iter(|| {
                let model = Arc::new(Model::parse(black_box(text)).unwrap());
                Boom::new(BoomConfig { model: Some(model), ..BoomConfig::default() }).unwrap()
            })
        });
    }
    group.finish();
    let mut group = c.benchmark_group("step modes file");
    let cases = [(1, 200), (4, 200), (10, 200), (10, 50), (10, 800)];
    for (modes, intervals) in cases {
        let model = Arc::new(Model::parse(&model_text(modes, intervals)).unwrap());
        let id = BenchmarkId::new(format!("F_z, F_y, T_tip, {} stations", intervals + 1), 3 * modes);
        group.bench_with_input(id, &model, |b, model| {
            let config = BoomConfig { model: Some(model.clone()), ..BoomConfig::default() };
            tip_loads_in_every_plane(b, Simulation::new(config).unwrap())
        });
    }
    group.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default().warm_up_time(std::time::Duration::from_millis(500))
        .measurement_time(std::time::Duration::from_secs(2));
    targets = steps, real_boom_modes, three_axes, coupled, model_file
}
criterion_main!(benches);
