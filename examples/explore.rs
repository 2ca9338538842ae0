use tailboom::*;
fn main() {
    for gamma in [0.224, 0.0, -0.02914, -0.0374, -0.04484, -0.06502, -0.225] {
        let mut c = BoomConfig::default();
        c.geometry.gamma = gamma;
        c.roots = Roots::Paper;
        c.rotor.enabled = true;
        let mut s = Simulation::new(c).unwrap();
        let h = 1.0 / (360.0 * 6.023);
        let n = (12.0 / h) as usize;
        let mut w = Vec::with_capacity(n);
        for _ in 0..n {
            s.step(h);
            w.push(s.tip_deflection());
        }
        let b = s.boom();
        let t2 = b.frequencies()[1];
        println!(
            "γ={gamma}: amp={:.4}mm beatformula={:.3}s measured={:?} dom={:?}",
            analysis::amplitude(&w) * 1e3,
            std::f64::consts::TAU / ((b.modes[1].shape.omega_bar() - 2.0 * b.n_omega_bar()).abs()) * b.section.t0,
            analysis::beat_period(&w, h, t2),
            analysis::dominant_frequencies(&w, h, 4)
        );
    }
}
