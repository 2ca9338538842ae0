//! Lateral bending and torsion against closed forms: the symmetry of the two
//! bending planes, the torsion frequencies of the uniform boom with and
//! without a tip inertia, the tapered boom's convergence, and the statics.

use gauss_quad::GaussLegendre;
use std::f64::consts::PI;
use tailboom::physics::basis::Origin;
use tailboom::physics::fe::{self, Mesh};
use tailboom::{BoomConfig, BoomGeometry, Loads, Plane, PointMass, Simulation, STRIPS};

fn real_boom(modes: usize, zeta: f64) -> BoomConfig {
    let mut c = BoomConfig { modes, torsion_modes: modes, zeta, ..BoomConfig::default() };
    c.structure.taper = true;
    c.structure.masses[0] = PointMass { mass: 30.0, station: 4.0, rotary: 3.0, polar: 2.0, ..PointMass::default() };
    c.structure.masses[1] = PointMass { mass: 10.0, station: 2.6, rotary: 0.2, polar: 0.4, ..PointMass::default() };
    c.structure.root_compliance = 1e-7;
    c.structure.root_compliance_lat = 1e-7;
    c.structure.root_compliance_torsion = 2e-7;
    c
}

fn close(got: f64, want: f64, rel: f64) -> bool {
    (got - want).abs() <= rel * want.abs()
}

#[test]
fn the_same_load_history_in_y_gives_the_vertical_response_to_the_bit() {
    let mut sim = Simulation::new(real_boom(6, 0.02)).unwrap();
    let boom = sim.boom();
    assert_eq!(
        boom.modes(Plane::Vertical),
        boom.modes(Plane::Lateral)
            .iter()
            .map(|m| m.clone())
            .map(|mut m| {
                (m.plane, m.shares) = (Plane::Vertical, [1.0, 0.0, 0.0]);
                m
            })
            .collect::<Vec<_>>()
            .as_slice(),
        "the same modes, relabelled"
    );
    for k in 0..3000 {
        let t = k as f64 * 1e-3;
        let loads = Loads {
            total: 500.0 * (31.0 * t).sin(),
            tip: 80.0 * (7.0 * t).cos(),
            strips: std::array::from_fn(|i| (i as f64 * t).sin()),
            root_motion: [0.3 * (5.0 * t).sin(), 0.1],
        };
        sim.plane_mut(Plane::Vertical).set_loads(&loads);
        sim.plane_mut(Plane::Lateral).set_loads(&loads);
        sim.step(1e-3);
        let (v, l) = (sim.plane(Plane::Vertical), sim.plane(Plane::Lateral));
        assert_eq!(v.tip_deflection().to_bits(), l.tip_deflection().to_bits(), "step {k}");
        assert_eq!(v.root_loads(), l.root_loads(), "step {k}");
        assert_eq!(v.gauge_moment(2).to_bits(), l.gauge_moment(2).to_bits(), "step {k}");
    }
    assert!(sim.plane(Plane::Lateral).tip_deflection().abs() > 1e-6);
}

/// GJ = G (π/4) D³ δ and i_x = (m − m_c)(D/2)² of the equivalent boom, by hand.
fn uniform_torsion() -> (f64, f64) {
    let g = BoomGeometry::default();
    let d = 0.5 * (g.d_root + g.d_tip);
    let m = g.density * (f64::from(g.stringers) * g.stringer_length * g.stringer_thickness + 2.0 * PI * g.skin * d);
    (g.shear * PI / 4.0 * d.powi(3) * g.skin, m * d * d / 4.0)
}

#[test]
fn uniform_torsion_frequencies_are_odd_quarter_waves() {
    let (gj, ix) = uniform_torsion();
    let closed = Simulation::new(BoomConfig { torsion_modes: 10, ..BoomConfig::default() }).unwrap();
    // The numerical route on the same boom, for an independent check of the elements.
    let layout =
        tailboom::physics::structure::Structure::default().layout(&BoomGeometry::default(), Plane::Torsion).unwrap();
    let numerical = fe::plane_modes(&layout, Mesh::default(), 10).unwrap();
    let t0 = layout.scale.t0;
    for n in 1..=10 {
        let exact = (2 * n - 1) as f64 / (4.0 * 4.0) * (gj / ix).sqrt();
        let f = closed.boom().frequencies(Plane::Torsion)[n - 1];
        assert!(close(f, exact, 1e-12), "mode {n}: {f} vs {exact}");
        let fe = numerical[n - 1].0.sqrt() / t0 / std::f64::consts::TAU;
        assert!(close(fe, exact, 1e-10), "elements, mode {n}: {fe} vs {exact}");
    }
}

/// Roots of β tan β = r (r = i_x L/J_x), one in each ((n − 1)π, (n − ½)π).
fn tip_inertia_roots(r: f64, count: usize) -> Vec<f64> {
    (1..=count)
        .map(|n| {
            let (mut lo, mut hi) = ((n - 1) as f64 * PI + 1e-12, (n as f64 - 0.5) * PI - 1e-12);
            let f = |b: f64| b * b.sin() - r * b.cos();
            for _ in 0..200 {
                let mid = 0.5 * (lo + hi);
                if (f(mid) > 0.0) == (f(hi) > 0.0) {
                    hi = mid;
                } else {
                    lo = mid;
                }
            }
            0.5 * (lo + hi)
        })
        .collect()
}

#[test]
fn a_tip_polar_inertia_gives_the_roots_of_beta_tan_beta() {
    let (gj, ix) = uniform_torsion();
    for jx in [0.5, 3.0, 20.0] {
        let mut c = BoomConfig { torsion_modes: 6, ..BoomConfig::default() };
        c.structure.masses[0].polar = jx;
        let sim = Simulation::new(c).unwrap();
        assert!(
            sim.boom().basis(Plane::Torsion).origin == Origin::Elements
                && sim.boom().basis(Plane::Vertical).origin == Origin::ClosedForm
        );
        let roots = tip_inertia_roots(ix * 4.0 / jx, 6);
        for (n, (f, beta)) in sim.boom().frequencies(Plane::Torsion).iter().zip(roots).enumerate() {
            let exact = beta / 4.0 * (gj / ix).sqrt() / std::f64::consts::TAU;
            assert!(close(*f, exact, 1e-10), "J_x = {jx}, mode {}: {f} vs {exact}", n + 1);
        }
    }
}

#[test]
fn tapered_torsion_converges_to_1e_9() {
    let mut s = real_boom(6, 0.0).structure;
    s.root_compliance_torsion = 0.0;
    let layout = s.layout(&BoomGeometry::default(), Plane::Torsion).unwrap();
    let reference: Vec<f64> =
        fe::plane_modes(&layout, Mesh { order: 20, max_element: 0.125 }, 6).unwrap().iter().map(|m| m.0).collect();
    println!("tapered boom in torsion, tip and gearbox inertias: max relative change of f1…f6 against p = 20");
    println!("  p    max |Δf/f|");
    for order in [4, 6, 8, 10, 12, 14] {
        let got = fe::plane_modes(&layout, Mesh { order, ..Mesh::default() }, 6).unwrap();
        let err = got.iter().zip(&reference).map(|(g, r)| ((g.0 / r).sqrt() - 1.0).abs()).fold(0.0, f64::max);
        println!("  {order:<4} {err:.2e}");
        if order == Mesh::default().order {
            assert!(err < 1e-9, "p = {order}: {err:e}");
        }
    }
}

fn at_rest(config: BoomConfig, plane: Plane, loads: &Loads) -> Simulation {
    let mut sim = Simulation::new(config).unwrap();
    sim.plane_mut(plane).set_loads(loads);
    for _ in 0..400 {
        sim.step(0.01);
    }
    sim
}

#[test]
fn torsion_at_rest_twists_by_the_flexibility_and_carries_the_torque() {
    let torque = 300.0;
    let base = real_boom(1, 0.9);
    let g = &base.geometry;
    // φ_tip = T ∫₀ᴸ dx/GJ(x) + c T, from the section formulas by quadrature.
    let gj = |x: f64| g.tapered_section(x / 4.0).unwrap().torsion_rigidity;
    let rule = GaussLegendre::new(40).unwrap();
    let exact = torque * rule.integrate(0.0, 4.0, |x| 1.0 / gj(x)) + base.structure.root_compliance_torsion * torque;
    println!("tip torque on the tapered boom: tip twist error against T ∫dx/GJ + c T");
    println!("  modes  phi_tip [mrad]  relative error");
    let mut last = f64::INFINITY;
    for modes in 1..=10 {
        let loads = Loads { tip: torque, ..Loads::default() };
        let sim = at_rest(real_boom(modes, 0.9), Plane::Torsion, &loads);
        let t = sim.plane(Plane::Torsion);
        assert!(close(t.root_loads().shear, torque, 1e-9), "{modes} modes: root.T = {}", t.root_loads().shear);
        let err = (t.tip_deflection() / exact - 1.0).abs();
        println!("  {modes:<6} {:<15.9} {err:.2e}", 1e3 * t.tip_deflection());
        assert!(err <= last * 1.0001, "not monotone at {modes} modes");
        last = err;
    }
    assert!(last < 1e-4, "10 modes: {last:e}");
    // A steady roll acceleration: root.T = −(total polar inertia) α_x, the
    // structure's i_x by quadrature plus the masses' J_x.
    let alpha = 3.0;
    let sim = at_rest(real_boom(4, 0.9), Plane::Torsion, &Loads { root_motion: [alpha, 0.0], ..Loads::default() });
    let ix = |x: f64| g.tapered_section(x / 4.0).unwrap().polar_inertia;
    let polar = rule.integrate(0.0, 4.0, ix) + 2.0 + 0.4;
    let got = sim.plane(Plane::Torsion).root_loads().shear;
    assert!(close(got, -polar * alpha, 1e-9), "{got} vs {}", -polar * alpha);
}

#[test]
fn lateral_root_loads_at_rest_are_the_exact_statics() {
    for modes in [1, 4] {
        let mut c = real_boom(modes, 0.9);
        c.structure.root_compliance_lat = 3e-7; // its own basis
        let lat = |loads: Loads| at_rest(c.clone(), Plane::Lateral, &loads).plane(Plane::Lateral).root_loads();
        let tip = lat(Loads { tip: 700.0, ..Loads::default() });
        assert!(close(tip.moment, 2800.0, 1e-9) && close(tip.shear, 700.0, 1e-9), "{tip:?}");
        let q = lat(Loads { strips: [50.0; STRIPS], ..Loads::default() });
        assert!(close(q.moment, 50.0 * 8.0, 1e-9) && close(q.shear, 200.0, 1e-9), "{q:?}");
        let sim = Simulation::new(c.clone()).unwrap();
        let [mass, first, _] = sim.boom().side(Plane::Lateral).rigid;
        let a = lat(Loads { root_motion: [2.0, 0.0], ..Loads::default() });
        assert!(close(a.shear, -2.0 * mass, 1e-9) && close(a.moment, -2.0 * first, 1e-9), "{a:?}");
        assert!(
            sim.boom().frequencies(Plane::Lateral)[0] < sim.boom().frequencies(Plane::Vertical)[0],
            "softer in yaw"
        );
    }
}

#[test]
fn idle_families_stay_exactly_at_rest() {
    let mut c = BoomConfig::default();
    c.rotor.enabled = true;
    let mut sim = Simulation::new(c).unwrap();
    for _ in 0..100 {
        sim.step(1e-3);
    }
    assert!(sim.vertical().tip_deflection() != 0.0);
    for plane in [Plane::Lateral, Plane::Torsion] {
        let s = sim.plane(plane).state();
        assert!(s.q.iter().chain(&s.q_dot).all(|x| *x == 0.0), "{plane:?} moved");
    }
}
