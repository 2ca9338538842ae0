//! Cantilever (clamped–free) Euler–Bernoulli mode shapes on x̄ = x/L ∈ [0, 1].
//!
//! X(x̄) = cos ax̄ − cosh ax̄ − σ (sin ax̄ − sinh ax̄), σ = (cos a + cosh a)/(sin a + sinh a).
//! For large a the cosh and sinh terms are ~e^a/2 and cancel to leave an O(1)
//! result, so we never form them: with k = (1 − σ) e^a, computed without
//! cancellation, the hyperbolic part is −½ k e^{ax̄ − a} − ½ (1 + σ) e^{−ax̄},
//! which is exact algebra for any a and bounded for every x̄ ∈ [0, 1].

use serde::{Deserialize, Serialize};
use std::f64::consts::{FRAC_PI_2, PI};

/// Which eigenvalues ā_n to use.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Roots {
    /// Roots of cos a · cosh a = −1 to full double precision.
    Exact,
    /// The paper's rounded values: 1.875, 4.694, 7.855, then π(2n − 1)/2.
    Paper,
}

/// ā_n (n from 1) of the chosen root set.
pub fn root(n: usize, roots: Roots) -> f64 {
    assert!(n >= 1, "modes are numbered from 1");
    match (roots, n) {
        (Roots::Paper, 1) => 1.875,
        (Roots::Paper, 2) => 4.694,
        (Roots::Paper, 3) => 7.855,
        (Roots::Paper, _) => PI * (2 * n - 1) as f64 / 2.0,
        (Roots::Exact, _) => exact_root(n),
    }
}

/// n-th root of cos a cosh a = −1, by Newton on cos a + 1/cosh a = 0, which
/// is well scaled for every n (no overflow, simple root near (2n − 1)π/2).
fn exact_root(n: usize) -> f64 {
    let mut a = (2 * n - 1) as f64 * FRAC_PI_2;
    if n == 1 {
        a = 1.875; // (π/2 is too far from the first root for a clean start)
    }
    for _ in 0..50 {
        let sech = sech(a);
        let f = a.cos() + sech;
        let df = -a.sin() - a.tanh() * sech;
        let step = f / df;
        a -= step;
        if step.abs() <= 1e-16 * a {
            break;
        }
    }
    a
}

fn sech(a: f64) -> f64 {
    let e = (-a.abs()).exp();
    2.0 * e / (1.0 + e * e)
}

/// One mode shape X(x̄), its derivatives and antiderivatives.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct ModeShape {
    /// ā, the dimensionless wavenumber.
    pub a: f64,
    /// σ of the mode-shape formula.
    pub sigma: f64,
    /// (1 − σ) e^a, the scaled coefficient of the growing exponential.
    grow: f64,
}

impl ModeShape {
    /// The shape for wavenumber `a`, with the paper's σ(a) used literally.
    pub fn new(a: f64) -> Self {
        let (s, c) = a.sin_cos();
        let em = (-a).exp();
        // 1 − σ = (sin a − cos a − e^{−a}) / (sin a + sinh a): no cancellation.
        let grow = 2.0 * (s - c - em) / (2.0 * s * em + 1.0 - em * em);
        ModeShape { a, sigma: 1.0 - grow * em, grow }
    }

    /// Mode n of a root set.
    pub fn nth(n: usize, roots: Roots) -> Self {
        Self::new(root(n, roots))
    }

    /// Dimensionless natural frequency ω̄ = ā².
    pub fn omega_bar(&self) -> f64 {
        self.a * self.a
    }

    /// X(x̄).
    pub fn value(&self, x: f64) -> f64 {
        self.derivative(0, x)
    }

    /// d^k X / dx̄^k for k = 0…3; k = −1, −2 give antiderivatives (up to a
    /// constant, resp. a linear function, which cancel in definite integrals).
    pub fn derivative(&self, k: i32, x: f64) -> f64 {
        let y = self.a * x;
        let (s, c) = y.sin_cos();
        // d^k/dy^k (cos y − σ sin y) cycles with period 4.
        let trig = match k.rem_euclid(4) {
            0 => c - self.sigma * s,
            1 => -s - self.sigma * c,
            2 => -c + self.sigma * s,
            _ => s + self.sigma * c,
        };
        let sign = if k.rem_euclid(2) == 0 { 1.0 } else { -1.0 };
        let growing = self.grow * (y - self.a).exp();
        let decaying = (1.0 + self.sigma) * (-y).exp();
        self.a.powi(k) * (trig - 0.5 * growing - 0.5 * sign * decaying)
    }

    /// ∫ X dx̄ over [x0, x1], exactly.
    pub fn integral(&self, x0: f64, x1: f64) -> f64 {
        self.derivative(-1, x1) - self.derivative(-1, x0)
    }

    /// ∫ x̄ X dx̄ over [0, 1] (the moment arm of the mode), exactly.
    pub fn first_moment(&self) -> f64 {
        // by parts: [x̄ X⁽⁻¹⁾]₀¹ − ∫₀¹ X⁽⁻¹⁾ dx̄
        self.derivative(-1, 1.0) - (self.derivative(-2, 1.0) - self.derivative(-2, 0.0))
    }

    /// ∫₀¹ ½π sin(πx̄) X dx̄: projection of the paper's half-sine load shape.
    pub fn half_sine_projection(&self) -> f64 {
        let a = self.a;
        let (sa, ca) = a.sin_cos();
        let p2 = PI * PI;
        // ∫ sin πx cos ax, ∫ sin πx sin ax, ∫ sin πx e^{±ax} over [0, 1]
        let cos_part = PI * (1.0 + ca) / (p2 - a * a);
        let sin_part = PI * sa / (p2 - a * a);
        let exp_part = PI * (1.0 + (-a).exp()) / (p2 + a * a);
        let integral =
            cos_part - self.sigma * sin_part - 0.5 * self.grow * exp_part - 0.5 * (1.0 + self.sigma) * exp_part;
        0.5 * PI * integral
    }
}
