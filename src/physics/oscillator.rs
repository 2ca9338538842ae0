//! The exact step of one modal oscillator ẍ + 2ζω ẋ + ω² x = f(t) over [0, h].
//!
//! With λ = −ζω + iω_d the impulse response is g(s) = Im(e^{λs})/ω_d, and
//! every coefficient is an integral of g against the input's time shape,
//! which we write through φ1(z) = (e^z − 1)/z and φ2(z) = (e^z − 1 − z)/z².
//! Evaluated by series near z = 0 they keep full relative accuracy for tiny
//! steps, and a harmonic force exactly at resonance is just φ1(0) = 1:
//! secular growth with no special case and no division by zero.

use num_complex::Complex64;

/// ω and ζ of one mode.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Oscillator {
    pub omega: f64,
    pub zeta: f64,
}

/// Everything a step of size `h` needs, computed once per step size.
#[derive(Clone, Debug, PartialEq)]
pub struct StepCoefficients {
    pub h: f64,
    /// Homogeneous transition minus identity, Φ − I, of (x, ẋ): kept apart
    /// from the 1 on the diagonal so that small steps keep full precision.
    pub phi_minus_identity: [[f64; 2]; 2],
    /// (x, ẋ) response to a unit force held over the step.
    pub hold: [f64; 2],
    /// (x, ẋ) response to a unit-rate ramp f = τ over the step.
    pub ramp: [f64; 2],
}

impl Oscillator {
    fn lambda(&self) -> Complex64 {
        let damped = self.omega * (1.0 - self.zeta * self.zeta).sqrt();
        Complex64::new(-self.zeta * self.omega, damped)
    }

    /// The per-step coefficients for step size `h` > 0.
    pub fn coefficients(&self, h: f64) -> StepCoefficients {
        let lam = self.lambda();
        let wd = lam.im;
        let (sigma, w2) = (-lam.re, self.omega * self.omega);
        let e = (lam.re * h).exp();
        let (s, c) = (wd * h).sin_cos();
        let g = e * s / wd; // g(h) = Φ12
        let z = lam * h;
        // ∫₀ʰ g(u) du and ∫₀ʰ g(u)(h − u) du
        let g0 = h * phi1(z).im / wd;
        let g1 = h * h * phi2(z).im / wd;
        // e^{−σh} cos ω_d h − 1 without cancellation
        let half = (0.5 * wd * h).sin();
        let ec_m1 = (lam.re * h).exp_m1() * c - 2.0 * half * half;
        let mut phi = [[ec_m1 + sigma * g, g], [-w2 * g, ec_m1 - sigma * g]];
        if self.zeta == 0.0 {
            // Undamped, det Φ = (1 + ec_m1)² − Φ12 Φ21 must be 1: a rounding
            // error in it, repeated every step, makes the energy drift.
            phi[1][0] = ec_m1 * (2.0 + ec_m1) / g;
        }
        StepCoefficients { h, phi_minus_identity: phi, hold: [g0, g], ramp: [g1, g0] }
    }

    /// (x, ẋ) response over a step of `h` to the force Re(e^{iΩτ}) with τ the
    /// time since the step start: multiply by the force phasor at the step start.
    pub fn harmonic_response(&self, h: f64, omega_force: f64) -> [Complex64; 2] {
        let lam = self.lambda();
        let i_omega = Complex64::new(0.0, omega_force);
        let near = phi1((lam - i_omega) * h); // resonant branch
        let far = phi1((lam.conj() - i_omega) * h);
        let scale = Complex64::new(0.0, omega_force * h).exp() * h / Complex64::new(0.0, 2.0 * lam.im);
        [scale * (near - far), scale * (lam * near - lam.conj() * far)]
    }
}

/// e^z − 1 without cancellation for small |z|.
fn exp_m1(z: Complex64) -> Complex64 {
    let half = (0.5 * z.im).sin();
    Complex64::new(z.re.exp_m1() * z.im.cos() - 2.0 * half * half, z.re.exp() * z.im.sin())
}

const SERIES_RADIUS: f64 = 0.5;

/// Σ_{k≥0} z^k/(k + j)!, the Taylor series of φ_j, for |z| < SERIES_RADIUS.
fn phi_series(z: Complex64, j: u32) -> Complex64 {
    let mut term = Complex64::new(1.0 / (1..=j).product::<u32>() as f64, 0.0);
    let mut sum = term;
    for k in 1..24 {
        term = term * z / f64::from(k + j);
        sum += term;
    }
    sum
}

/// φ1(z) = (e^z − 1)/z.
pub fn phi1(z: Complex64) -> Complex64 {
    if z.norm() < SERIES_RADIUS {
        phi_series(z, 1)
    } else {
        exp_m1(z) / z
    }
}

/// φ2(z) = (e^z − 1 − z)/z².
pub fn phi2(z: Complex64) -> Complex64 {
    if z.norm() < SERIES_RADIUS {
        phi_series(z, 2)
    } else {
        (phi1(z) - 1.0) / z
    }
}
