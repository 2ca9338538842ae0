//! Cantilever mode shapes against closed forms and independent quadrature.

use gauss_quad::GaussLegendre;
use tailboom::modes::{root, ModeShape, Roots};

/// ∫₀¹ f by composite 40-point Gauss–Legendre on 64 panels: independent of
/// the antiderivatives under test and exact to round-off for these shapes.
fn quad(f: impl Fn(f64) -> f64) -> f64 {
    let rule = GaussLegendre::new(40).unwrap();
    let panels = 64;
    (0..panels).map(|k| rule.integrate(k as f64 / panels as f64, (k + 1) as f64 / panels as f64, &f)).sum()
}

/// The paper's formula evaluated literally (accurate only for small a).
fn naive(a: f64, x: f64) -> f64 {
    let sigma = (a.cos() + a.cosh()) / (a.sin() + a.sinh());
    (a * x).cos() - (a * x).cosh() - sigma * ((a * x).sin() - (a * x).sinh())
}

#[test]
fn exact_roots_to_1e_13() {
    let known = [1.87510406871196, 4.69409113297418, 7.85475743823761, 10.9955407348755];
    for (n, &a) in known.iter().enumerate() {
        let r = root(n + 1, Roots::Exact);
        assert!((r - a).abs() < 1e-13, "root {}: {r} vs {a}", n + 1);
    }
    for n in 1..=30 {
        let a = root(n, Roots::Exact);
        // cos a + 1/cosh a = 0 to the rounding of a itself (|d/da| ≈ 1)
        let residual = a.cos() + 1.0 / a.cosh();
        assert!(residual.abs() < 4.0 * f64::EPSILON * a, "n={n}: residual {residual}");
    }
}

#[test]
fn paper_roots_are_its_rounded_values() {
    assert_eq!(root(1, Roots::Paper), 1.875);
    assert_eq!(root(3, Roots::Paper), 7.855);
    assert_eq!(root(5, Roots::Paper), 4.5 * std::f64::consts::PI);
}

#[test]
fn exact_modes_are_orthonormal_by_quadrature() {
    let modes: Vec<_> = (1..=10).map(|n| ModeShape::nth(n, Roots::Exact)).collect();
    for (i, a) in modes.iter().enumerate() {
        for (j, b) in modes.iter().enumerate() {
            let m = quad(|x| a.value(x) * b.value(x));
            let expected = if i == j { 1.0 } else { 0.0 };
            assert!((m - expected).abs() < 1e-12, "∫X{}X{} = {m}", i + 1, j + 1);
        }
    }
}

#[test]
fn paper_roots_are_orthonormal_only_to_about_1e_4() {
    let x1 = ModeShape::nth(1, Roots::Paper);
    let x2 = ModeShape::nth(2, Roots::Paper);
    let norm = quad(|x| x1.value(x).powi(2));
    let cross = quad(|x| x1.value(x) * x2.value(x));
    assert!((norm - 1.0).abs() > 1e-7 && (norm - 1.0).abs() < 1e-3, "∫X1² = {norm}");
    assert!(cross.abs() > 1e-7 && cross.abs() < 1e-3, "∫X1X2 = {cross}");
}

#[test]
fn cancellation_free_form_equals_literal_formula_where_that_is_accurate() {
    for n in 1..=4 {
        let m = ModeShape::nth(n, Roots::Exact);
        for k in 0..=20 {
            let x = k as f64 / 20.0;
            assert!((m.value(x) - naive(m.a, x)).abs() < 1e-11, "n={n} x={x}");
        }
    }
}

#[test]
fn boundary_conditions_hold_for_any_n() {
    for n in 1..=40 {
        let m = ModeShape::nth(n, Roots::Exact);
        let scale = m.a.powi(3);
        assert!(m.value(0.0).abs() < 1e-13, "X(0), n={n}");
        assert!(m.derivative(1, 0.0).abs() < 1e-13 * m.a, "X'(0), n={n}");
        assert!(m.derivative(2, 1.0).abs() < 1e-12 * m.a * m.a, "X''(1), n={n}");
        assert!(m.derivative(3, 1.0).abs() < 1e-12 * scale, "X'''(1), n={n}");
        assert!((m.value(1.0).abs() - 2.0).abs() < 1e-12, "|X(1)| = 2 for cantilever, n={n}");
    }
}

#[test]
fn derivatives_match_finite_differences() {
    let step = 1e-5;
    for n in [1, 3, 7] {
        let m = ModeShape::nth(n, Roots::Exact);
        for x in [0.1, 0.45, 0.9] {
            for k in -2..3 {
                let fd = (m.derivative(k, x + step) - m.derivative(k, x - step)) / (2.0 * step);
                let exact = m.derivative(k + 1, x);
                let tol = 1e-7 * m.a.powi(k + 3).max(1.0);
                assert!((fd - exact).abs() < tol, "n={n} k={k} x={x}: {fd} vs {exact}");
            }
        }
    }
}

#[test]
fn exact_integrals_match_quadrature() {
    use std::f64::consts::PI;
    for roots in [Roots::Exact, Roots::Paper] {
        for n in 1..=10 {
            let m = ModeShape::nth(n, roots);
            assert!((m.integral(0.0, 1.0) - quad(|x| m.value(x))).abs() < 1e-13);
            assert!((m.integral(0.35, 0.4) - quad(|x| 0.05 * m.value(0.35 + 0.05 * x))).abs() < 1e-14);
            assert!((m.first_moment() - quad(|x| x * m.value(x))).abs() < 1e-13);
            let hs = quad(|x| 0.5 * PI * (PI * x).sin() * m.value(x));
            assert!((m.half_sine_projection() - hs).abs() < 1e-13, "n={n}: {hs}");
        }
    }
}
