//! README's worked example: the made-up wake load of tests/data/loads/wake_lag.csv
//! (a phase lag root to tip in both planes and torsion) on the default boom, its
//! steady periodic response beside eq. (2)'s, ζ = 0.02, one revolution.
//! `cargo run --release --example wake_loads`

use std::sync::Arc;
use tailboom::loads::table;
use tailboom::physics::boom::Start;
use tailboom::{BoomConfig, Plane, Simulation};

/// Over one revolution from a periodic start: per plane, the tip's peak-to-peak [m, rad] and the root's (moment; torque in torsion) [N·m].
fn revolution(config: BoomConfig) -> [(f64, f64); 3] {
    let mut sim = Simulation::new(config.clone()).unwrap();
    sim.apply_start().unwrap();
    let n = 3600;
    let h = 1.0 / config.rotor.frequency / n as f64;
    let mut range = [[(f64::INFINITY, f64::NEG_INFINITY); 2]; 3];
    for _ in 0..n {
        sim.step(h);
        for (p, plane) in Plane::ALL.into_iter().enumerate() {
            let v = sim.plane(plane);
            let root = if plane == Plane::Torsion { v.root_loads().shear } else { v.root_loads().moment };
            for (r, x) in range[p].iter_mut().zip([v.tip_deflection(), root]) {
                *r = (r.0.min(x), r.1.max(x));
            }
        }
    }
    range.map(|[a, b]| (a.1 - a.0, b.1 - b.0))
}

fn main() {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/loads/wake_lag.csv");
    let text = std::fs::read_to_string(&path).unwrap();
    let base = BoomConfig { zeta: 0.02, start: Start::Periodic, ..BoomConfig::default() };
    let mut eq2 = base.clone();
    eq2.rotor.enabled = true;
    let mut file = base.clone();
    file.loads.file = Some(Arc::new(table::Samples::parse(&text).unwrap()));
    println!("peak-to-peak over one revolution, periodic start, zeta = 0.02");
    println!("{:<16} {:>14} {:>16} {:>14} {:>16}", "plane", "eq. (2) tip", "eq. (2) root", "file tip", "file root");
    for (p, ((a, b), (c, d))) in revolution(eq2).into_iter().zip(revolution(file)).enumerate() {
        println!("{:<16} {a:>14.4e} {b:>16.1} {c:>14.4e} {d:>16.1}", Plane::ALL[p].name());
    }
}
