//! The equivalent uniform boom against the paper's Table 3 (its slips: docs/model.md).

use tailboom::{Boom, BoomConfig, BoomGeometry, Roots};

/// Section data and N ω̄ for a γ, with the paper's section formulas.
fn variant(gamma: f64) -> (f64, f64, f64) {
    let mut config = BoomConfig::default();
    config.geometry.gamma = gamma;
    config.roots = Roots::Paper;
    let boom = Boom::new(config).unwrap();
    (boom.section.diameter, boom.section.mass_per_length, boom.n_omega_bar())
}

/// `value` printed with `decimals` decimals equals `printed`.
fn rounds_to(value: f64, printed: f64, decimals: i32) -> bool {
    let scale = 10f64.powi(decimals);
    (value * scale).round() == (printed * scale).round()
}

#[test]
fn variants_2_3_5_6_match_every_printed_digit() {
    // (γ, D, decimals, m_L, decimals, Nω̄, decimals) as printed in Table 3
    let rows = [
        (0.0, 0.446, 3, 38.78, 2, 10.52, 2),
        (-0.02914, 0.433, 3, 38.56, 2, 10.9, 1),
        (-0.04484, 0.426, 3, 38.44, 2, 11.12, 2),
        (-0.06502, 0.417, 3, 38.29, 2, 11.41, 2),
    ];
    for (gamma, d, dd, m, dm, w, dw) in rows {
        let (d_c, m_c, w_c) = variant(gamma);
        assert!(rounds_to(d_c, d, dd), "γ={gamma}: D {d_c} vs {d}");
        assert!(rounds_to(m_c, m, dm), "γ={gamma}: m_L {m_c} vs {m}");
        assert!(rounds_to(w_c, w, dw), "γ={gamma}: Nω̄ {w_c} vs {w}");
    }
}

#[test]
fn variant_4_printed_row_belongs_to_gamma_minus_0_0374() {
    // Printed γ = −0.03812 gives D = 0.4290 and another m_L than printed ...
    let (d, m, _) = variant(-0.03812);
    assert!(rounds_to(d, 0.4290, 4), "D = {d}");
    assert!(!rounds_to(m, 38.498, 3), "m_L = {m}");
    // ... while γ = −0.0374 reproduces the printed D = 0.4293 and m_L = 38.498,
    let (d, m, w) = variant(-0.0374);
    assert!(rounds_to(d, 0.4293, 4), "D = {d}");
    assert!(rounds_to(m, 38.498, 3), "m_L = {m}");
    // the resonant case: 2Nω̄ = ω̄_2 = 4.694² (paper roots) to within 0.1 %.
    assert!((2.0 * w / 4.694f64.powi(2) - 1.0).abs() < 1e-3, "2Nω̄ = {}", 2.0 * w);
}

#[test]
fn variant_7_frequency_is_that_of_d_0_346() {
    let (d, m, w) = variant(-0.225);
    assert!(rounds_to(d, 0.346, 3) && rounds_to(m, 37.08, 2), "D {d}, m_L {m}");
    assert!(rounds_to(w, 14.29, 2), "γ = −0.225 gives D = {d} and Nω̄ = {w}");
    let (_, _, w) = variant(0.346 / 0.446 - 1.0);
    assert!(rounds_to(w, 14.27, 2), "D = 0.346 gives Nω̄ = {w}");
}

#[test]
fn variant_1_printed_frequency_contradicts_its_own_d_and_m() {
    let (d, m, w) = variant(0.224);
    assert!(rounds_to(d, 0.546, 3) && rounds_to(m, 40.48, 2), "D {d}, m_L {m}");
    assert!(rounds_to(w, 8.24, 2), "formulas give Nω̄ = {w}; the paper prints 9.07");
}

#[test]
fn thin_wall_option_uses_pi_delta_d_and_d_minus_2_delta() {
    let geometry = BoomGeometry { paper_section: false, ..BoomGeometry::default() };
    let s = geometry.section().unwrap();
    let d: f64 = 0.446;
    let pi = std::f64::consts::PI;
    let m = 2700.0 * (10.0 * 0.015 * 0.003 + pi * 0.001 * d) + 30.0;
    let i = pi / 64.0 * (d.powi(4) - (d - 0.002).powi(4)) + 10.0 / 8.0 * d * d * 0.003 * 0.015;
    assert!((s.mass_per_length / m - 1.0).abs() < 1e-14);
    assert!((s.inertia / i - 1.0).abs() < 1e-14);
}

#[test]
fn bad_geometry_names_the_parameter_and_value() {
    let cases: [(fn(&mut BoomGeometry), &str); 5] = [
        (|g| g.young = 0.0, "E"),
        (|g| g.length = -1.0, "L"),
        (|g| g.d_root = f64::NAN, "D1"),
        (|g| g.skin = 0.3, "delta"),
        (|g| g.gamma = f64::INFINITY, "gamma"),
    ];
    for (spoil, name) in cases {
        let mut g = BoomGeometry::default();
        spoil(&mut g);
        let err = g.section().unwrap_err();
        assert_eq!(err.name, name, "{err}");
        assert!(err.to_string().contains(name), "{err}");
    }
}
