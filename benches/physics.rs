//! ns per step of the physics core: 1, 4, 10 modes; a new F_z every step,
//! all 20 strip loads every step, or the built-in rotor load.

use criterion::{black_box, criterion_group, criterion_main, BenchmarkId, Criterion};
use tailboom::{BoomConfig, Loads, Simulation};

const H: f64 = 1e-3;

fn sim(modes: usize, rotor: bool) -> Simulation {
    let mut config = BoomConfig { modes, ..BoomConfig::default() };
    config.rotor.enabled = rotor;
    Simulation::new(config).unwrap()
}

fn steps(c: &mut Criterion) {
    let mut group = c.benchmark_group("step");
    for modes in [1, 4, 10] {
        group.bench_with_input(BenchmarkId::new("F_z", modes), &modes, |b, &n| {
            let mut s = sim(n, false);
            let mut total = 0.0;
            b.iter(|| {
                total += 1.0;
                s.set_point_loads(black_box(total), 0.0);
                s.step(H);
                black_box(s.tip_deflection())
            })
        });
        group.bench_with_input(BenchmarkId::new("strips", modes), &modes, |b, &n| {
            let mut s = sim(n, false);
            let mut loads = Loads { strips: [1.0; 20], ..Loads::default() };
            b.iter(|| {
                for q in loads.strips.iter_mut() {
                    *q += 1.0;
                }
                s.set_loads(black_box(&loads));
                s.step(H);
                black_box(s.tip_deflection())
            })
        });
        group.bench_with_input(BenchmarkId::new("rotor", modes), &modes, |b, &n| {
            let mut s = sim(n, true);
            b.iter(|| {
                s.step(H);
                black_box(s.tip_deflection())
            })
        });
    }
    group.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default().warm_up_time(std::time::Duration::from_millis(500))
        .measurement_time(std::time::Duration::from_secs(2));
    targets = steps
}
criterion_main!(benches);
