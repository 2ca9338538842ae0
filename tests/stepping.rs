//! Exact modal stepping against closed-form responses (Duhamel integrals).

use tailboom::loads::periodic::Harmonic;
use tailboom::{BoomConfig, Loads, Plane, Roots, Simulation};

fn config(zeta: f64) -> BoomConfig {
    BoomConfig { zeta, ..BoomConfig::default() }
}

/// Steps of `h` for a span `until`; returns the number of steps.
fn run(sim: &mut Simulation, h: f64, until: f64) -> usize {
    let steps = (until / h).round() as usize;
    for _ in 0..steps {
        sim.step(h);
    }
    steps
}

/// Closed-form step response of mode n of a damped oscillator to force f from rest.
fn duhamel_step(omega: f64, zeta: f64, f: f64, t: f64) -> f64 {
    let sigma = zeta * omega;
    let wd = omega * (1.0 - zeta * zeta).sqrt();
    f / (omega * omega) * (1.0 - (-sigma * t).exp() * ((wd * t).cos() + sigma / wd * (wd * t).sin()))
}

fn tip_step_response(sim: &Simulation, force: f64, t: f64) -> f64 {
    let boom = sim.boom();
    boom.components(Plane::Vertical)
        .iter()
        .zip(boom.modes(Plane::Vertical))
        .map(|(c, m)| (c, m.oscillator))
        .map(|(c, o)| c.tip * duhamel_step(o.omega, o.zeta, c.per_total * force, t))
        .sum()
}

/// Modal static tip deflection Σ X_n(1) f_n / ω_n².
fn static_tip(sim: &Simulation, force: f64) -> f64 {
    sim.boom()
        .components(Plane::Vertical)
        .iter()
        .zip(sim.boom().modes(Plane::Vertical))
        .map(|(c, m)| c.tip * c.per_total * force / m.oscillator.omega.powi(2))
        .sum()
}

#[test]
fn step_response_equals_duhamel_for_any_step_size() {
    for zeta in [0.0, 0.02] {
        for h in [1e-4, 1e-3, 1e-2, 0.1] {
            let mut sim = Simulation::new(config(zeta)).unwrap();
            sim.vertical_mut().set_loads(&Loads { total: 1000.0, ..Loads::default() });
            let (mut done, mut steps) = (0.0, 0);
            for t in [0.01, 0.1, 1.0] {
                if t < h {
                    continue;
                }
                steps += run(&mut sim, h, t - done);
                done = t;
                // the exact time of `steps` steps (sim.time() sums rounded steps)
                let exact = tip_step_response(&sim, 1000.0, steps as f64 * h);
                let got = sim.vertical().tip_deflection();
                // relative to the response's scale, its static deflection
                // (at t = 1 s the undamped tip passes near zero)
                let scale = exact.abs().max(static_tip(&sim, 1000.0).abs());
                assert!((got - exact).abs() < 1e-12 * scale, "ζ={zeta} h={h} t={t}: {got} vs {exact}");
            }
        }
    }
}

#[test]
fn one_step_of_2h_equals_two_steps_of_h() {
    let mut a = Simulation::new(config(0.05)).unwrap();
    a.vertical_mut().set_initial_modes(&[1e-3, -2e-4], &[0.01, 0.3]);
    a.vertical_mut().set_loads(&Loads { total: 300.0, tip: -50.0, ..Loads::default() });
    let mut b = a.clone();
    a.step(0.02);
    b.step(0.01);
    b.step(0.01);
    for n in 0..4 {
        let (qa, qb) = (a.state().vertical.q[n], b.state().vertical.q[n]);
        assert!((qa - qb).abs() <= 1e-14 * qa.abs().max(1e-6), "mode {n}: {qa} vs {qb}");
        let (va, vb) = (a.state().vertical.q_dot[n], b.state().vertical.q_dot[n]);
        assert!((va - vb).abs() <= 1e-13 * va.abs().max(1e-4), "mode {n}: {va} vs {vb}");
    }
}

#[test]
fn ramp_input_with_rates_is_exact() {
    // f = r t from rest, undamped: q = r/ω² (t − sin ωt / ω)
    let rate = 2000.0;
    for h in [1e-3, 0.05] {
        let mut sim = Simulation::new(config(0.0)).unwrap();
        sim.vertical_mut().set_load_rates(&Loads { total: rate, ..Loads::default() });
        run(&mut sim, h, 0.5);
        let t = sim.time();
        let exact: f64 = sim
            .boom()
            .components(Plane::Vertical)
            .iter()
            .zip(sim.boom().modes(Plane::Vertical))
            .map(|(c, m)| {
                let w = m.oscillator.omega;
                c.tip * c.per_total * rate / (w * w) * (t - (w * t).sin() / w)
            })
            .sum();
        let got = sim.vertical().tip_deflection();
        assert!((got / exact - 1.0).abs() < 1e-11, "h={h}: {got} vs {exact}");
        assert!((sim.state().vertical.loads.total - rate * t).abs() < 1e-9, "held load follows the ramp");
    }
}

/// Undamped response from rest to F cos(Ωt + θ), Ω ≠ ω or Ω = ω.
fn harmonic_from_rest(omega: f64, h: &Harmonic, force: f64, t: f64) -> f64 {
    let (w, big_w, th) = (omega, h.frequency, h.phase);
    if (w - big_w).abs() < 1e-12 * w {
        // secular growth at resonance
        force * t * (w * t + th).sin() / (2.0 * w) - force * th.sin() / (2.0 * w * w) * (w * t).sin()
    } else {
        let a = force / (w * w - big_w * big_w);
        a * ((big_w * t + th).cos() - th.cos() * (w * t).cos() + big_w / w * th.sin() * (w * t).sin())
    }
}

fn rotor_tip_closed_form(sim: &Simulation, t: f64) -> f64 {
    let boom = sim.boom();
    boom.modes(Plane::Vertical)
        .iter()
        .zip(boom.components(Plane::Vertical))
        .zip(&boom.periodic_loads(0)[0].modal)
        .map(|((m, c), rotor)| {
            let w = m.oscillator.omega;
            let per_harmonic: f64 =
                boom.harmonics.iter().zip(rotor).map(|(h, f)| harmonic_from_rest(w, h, f.re, t)).sum();
            c.tip * per_harmonic
        })
        .sum()
}

#[test]
fn rotor_harmonics_reproduce_equation_2() {
    let rotor = tailboom::RotorLoad { enabled: true, ..Default::default() };
    for k in 0..50 {
        let t = 0.0123 * k as f64;
        let series: f64 = rotor.harmonics().iter().map(|h| h.amplitude * (h.frequency * t + h.phase).cos()).sum();
        assert!((series - rotor.time_factor(t)).abs() < 1e-14, "t={t}");
    }
}

#[test]
fn rotor_load_response_is_the_closed_form() {
    let mut c = config(0.0);
    c.rotor.enabled = true;
    c.roots = Roots::Paper;
    for h in [1.0 / (360.0 * 6.023), 0.01] {
        let mut sim = Simulation::new(c.clone()).unwrap();
        run(&mut sim, h, 1.0);
        let exact = rotor_tip_closed_form(&sim, sim.time());
        let got = sim.vertical().tip_deflection();
        assert!((got - exact).abs() < 1e-11 * 1e-4, "h={h}: {got} vs {exact}");
    }
}

#[test]
fn exact_resonance_grows_secularly_without_nan() {
    // Tune the rotor so that 2NΩ = ω_2 exactly (the paper's variant 4 case).
    let mut c = config(0.0);
    c.rotor.enabled = true;
    let omega2 = Simulation::new(c.clone()).unwrap().boom().modes(Plane::Vertical)[1].oscillator.omega;
    c.rotor.frequency = omega2 / (2.0 * 4.0 * std::f64::consts::TAU);
    let mut sim = Simulation::new(c).unwrap();
    assert_eq!(sim.boom().harmonics[2].frequency, omega2);
    let mut peak_early: f64 = 0.0;
    for k in 0..4000 {
        sim.step(1e-3);
        if k < 500 {
            peak_early = peak_early.max(sim.state().vertical.q[1].abs());
        }
    }
    let exact = rotor_tip_closed_form(&sim, sim.time());
    let got = sim.vertical().tip_deflection();
    assert!(got.is_finite() && (got - exact).abs() < 1e-10 * exact.abs().max(1e-4), "{got} vs {exact}");
    assert!(sim.state().vertical.q[1].abs() > 4.0 * peak_early, "mode 2 grows linearly");
}

#[test]
fn undamped_free_vibration_keeps_its_energy_over_1e7_steps() {
    let mut sim = Simulation::new(config(0.0)).unwrap();
    sim.vertical_mut().set_initial_modes(&[2e-3, 3e-4, -5e-5, 1e-5], &[0.0, 0.0, 0.0, 0.0]);
    let e0 = sim.vertical().energy();
    let mut worst: f64 = 0.0;
    for k in 0..10_000_000u32 {
        sim.step(1e-4);
        if k % 100_000 == 0 {
            worst = worst.max((sim.vertical().energy() / e0 - 1.0).abs());
        }
    }
    worst = worst.max((sim.vertical().energy() / e0 - 1.0).abs());
    assert!(worst <= 1e-9, "relative energy drift {worst:e}");
    eprintln!("energy drift over 1e7 steps: {worst:e}");
}
