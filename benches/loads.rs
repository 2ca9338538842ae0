//! ns per step of a periodic load file against eq. (2): a file of 40
//! harmonics (80 azimuths a revolution) in all three axes on 10 modes in
//! each plane, at 20 and at 200 stations (the step's cost follows harmonics
//! × modes, not the table's size), at 10 and 20 harmonics, on 2 and 5 modes
//! a plane, beside eq. (2)'s built-in step on the same boom; both again when
//! the step size changes every step; and the cost of making the load (DFT,
//! exact projection) at each table size.

use criterion::{black_box, criterion_group, criterion_main, BenchmarkId, Criterion};
use std::fmt::Write;
use std::sync::Arc;
use tailboom::loads::table::Samples;
use tailboom::{BoomConfig, Simulation};

const H: f64 = 1e-3;

/// A revolution of 80 azimuths at `stations` stations, every harmonic up to 40 present, all three axes.
fn table(stations: usize, length: f64) -> Samples {
    let mut s = String::from("# period = revolution\nazimuth [deg], x [m], q_z [N/m], q_y [N/m], t_x [N.m/m]\n");
    for k in 0..80 {
        let psi = std::f64::consts::TAU * k as f64 / 80.0;
        for j in 0..stations {
            let x = length * j as f64 / (stations - 1) as f64;
            let f: f64 = (0..=40).map(|h| (h as f64 * psi - x).cos() / (1.0 + h as f64)).sum();
            writeln!(s, "{}, {x}, {}, {}, {}", 4.5 * k as f64, 50.0 * f, -20.0 * f, 2.0 * f).unwrap();
        }
    }
    Samples::parse(&s).unwrap()
}

fn config() -> BoomConfig {
    BoomConfig { modes: 10, torsion_modes: 10, ..BoomConfig::default() }
}

fn with_file(stations: usize, harmonics: usize) -> BoomConfig {
    let mut c = config();
    c.loads.file = Some(Arc::new(table(stations, c.geometry.length)));
    c.loads.harmonics = harmonics;
    c
}

/// The 40-harmonic file at 20 stations on `modes` modes in each plane.
fn on_modes(modes: usize) -> BoomConfig {
    BoomConfig { modes, torsion_modes: modes, ..with_file(20, 0) }
}

fn step(c: &mut Criterion) {
    let mut group = c.benchmark_group("loads_step");
    let mut eq2 = config();
    eq2.rotor.enabled = true;
    let runs = [("eq2", eq2), ("file_40h_20st", with_file(20, 0)), ("file_40h_200st", with_file(200, 0))]
        .into_iter()
        .chain([10, 20].map(|h| (if h == 10 { "file_10h_20st" } else { "file_20h_20st" }, with_file(20, h))))
        .chain([(2, "file_40h_20st_2modes"), (5, "file_40h_20st_5modes")].map(|(n, name)| (name, on_modes(n))));
    for (name, config) in runs {
        let mut sim = Simulation::new(config).unwrap();
        group.bench_function(BenchmarkId::from_parameter(name), |b| b.iter(|| black_box(sim.step(H))));
    }
    group.finish();
}

/// A master whose step size changes every step (alternating 1 ms and 1.1 ms):
/// each harmonic's response over the step is made again for every mode.
fn new_step_size(c: &mut Criterion) {
    let mut group = c.benchmark_group("loads_step_new_size");
    let mut eq2 = config();
    eq2.rotor.enabled = true;
    for (name, config) in [("eq2", eq2), ("file_40h_20st", with_file(20, 0))] {
        let mut sim = Simulation::new(config).unwrap();
        let mut sizes = [H, 1.1 * H].into_iter().cycle();
        group.bench_function(BenchmarkId::from_parameter(name), |b| {
            b.iter(|| black_box(sim.step(sizes.next().unwrap_or(H))))
        });
    }
    group.finish();
}

fn make(c: &mut Criterion) {
    let mut group = c.benchmark_group("loads_make");
    group.sample_size(10);
    for stations in [20, 200] {
        let config = with_file(stations, 0);
        group.bench_function(BenchmarkId::from_parameter(stations), |b| {
            b.iter(|| Simulation::new(black_box(config.clone())).unwrap())
        });
    }
    group.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default().warm_up_time(std::time::Duration::from_millis(500)).measurement_time(std::time::Duration::from_secs(2));
    targets = step, new_step_size, make
}
criterion_main!(benches);
