//! The paper's main rotor load, eq. (2): its parameters, its time factor
//! g(t) and the closed-form expansion of g in harmonics of the blade
//! passage, and the periodic load it makes on a family (spread as the
//! half-sine total force is).

use crate::error::ParamError;
use crate::loads::check_rotor;
use crate::loads::periodic::{Harmonic, PeriodicLoad, Spread};
use crate::physics::basis::{Basis, Component};
use crate::physics::load::STRIPS;
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// The paper's rotor load: F_L = q∞ S_F / L · ½π α1 sin(πx̄) · g(t),
/// g(t) = 1 + α2 [1 + α3 cos(φ + N Ω t)]^N, Ω = 2π f.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct RotorLoad {
    pub enabled: bool,
    /// Rotor frequency f [Hz].
    pub frequency: f64,
    /// Number of blades N (harmonic of the blade passage and exponent).
    pub blades: u32,
    pub alpha1: f64,
    pub alpha2: f64,
    pub alpha3: f64,
    /// Phase φ [rad].
    pub phase: f64,
    /// Free-stream dynamic pressure q∞ [Pa].
    pub dynamic_pressure: f64,
    /// Fuselage reference area S_F [m²].
    pub fuselage_area: f64,
}

impl Default for RotorLoad {
    /// Eq. (2) and §5 of the paper, with q∞ and S_F chosen to reproduce its tip amplitudes (docs/model.md); disabled.
    fn default() -> Self {
        RotorLoad {
            enabled: false,
            frequency: 6.023,
            blades: 4,
            alpha1: 0.0189,
            alpha2: -0.329,
            alpha3: 0.7891,
            phase: 0.15,
            dynamic_pressure: 653.7,
            fuselage_area: 4.269,
        }
    }
}

impl RotorLoad {
    pub fn validate(&self) -> Result<(), ParamError> {
        let finite = [
            ("rotor.f", self.frequency),
            ("rotor.alpha1", self.alpha1),
            ("rotor.alpha2", self.alpha2),
            ("rotor.alpha3", self.alpha3),
            ("rotor.phase", self.phase),
            ("q_inf", self.dynamic_pressure),
            ("S_F", self.fuselage_area),
        ];
        check_rotor(&finite, ("rotor.f", self.frequency), ("rotor.N", self.blades))
    }

    /// Ω = 2π f [rad/s].
    pub fn angular_speed(&self) -> f64 {
        2.0 * PI * self.frequency
    }

    /// The blade-passage rate NΩ [rad/s]: θ = φ + NΩt.
    pub fn blade_rate(&self) -> f64 {
        f64::from(self.blades) * self.angular_speed()
    }

    /// Total rotor force scale q∞ S_F α1 [N]: the resultant is this times g(t).
    pub fn force_scale(&self) -> f64 {
        if self.enabled {
            self.dynamic_pressure * self.fuselage_area * self.alpha1
        } else {
            0.0
        }
    }

    /// The load at time `t` on a boom of `length`: its total [N] and its
    /// average over each of the 20 strips [N/m] (the half-sine shape
    /// integrated exactly over each strip).
    pub fn on_strips(&self, length: f64, t: f64) -> (f64, [f64; STRIPS]) {
        let total = self.force_scale() * self.time_factor(t);
        let width = 1.0 / STRIPS as f64;
        // (1/L)(1/Δx̄) ∫ ½π sin(πx̄) dx̄ over the strip
        let strip = |i: usize| {
            let (a, b) = (i as f64 * width, (i + 1) as f64 * width);
            total / length * ((PI * a).cos() - (PI * b).cos()) / (2.0 * width)
        };
        (total, std::array::from_fn(strip))
    }

    /// The time factor g(t) evaluated directly from eq. (2).
    pub fn time_factor(&self, t: f64) -> f64 {
        let theta = self.phase + self.blade_rate() * t;
        1.0 + self.alpha2 * (1.0 + self.alpha3 * theta.cos()).powi(self.blades as i32)
    }

    /// g(t) = Σ_m G_m cos(m(φ + NΩt)), m = 0…N: the binomial expansion of
    /// [1 + α3 cos θ]^N with cos^k θ = 2^{−k} Σ_j C(k, j) cos((k − 2j)θ).
    pub fn harmonics(&self) -> Vec<Harmonic> {
        let n = self.blades as usize;
        let mut coeff = vec![0.0; n + 1];
        for k in 0..=n {
            let weight = binomial(n, k) * (0.5 * self.alpha3).powi(k as i32);
            for j in 0..=k {
                coeff[k.abs_diff(2 * j)] += weight * binomial(k, j);
            }
        }
        let blade_rate = self.blade_rate();
        (0..=n)
            .map(|m| Harmonic {
                order: m as u32,
                frequency: m as f64 * blade_rate,
                phase: m as f64 * self.phase,
                amplitude: self.alpha2 * coeff[m] + if m == 0 { 1.0 } else { 0.0 },
            })
            .collect()
    }
}

fn binomial(n: usize, k: usize) -> f64 {
    (0..k).fold(1.0, |acc, i| acc * (n - i) as f64 / (i + 1) as f64)
}

impl RotorLoad {
    /// Eq. (2) on the vertical side `side` of `basis`, `harmonics` its
    /// expansion (None when empty: the rotor load is off).
    pub fn on_family(&self, harmonics: &[Harmonic], basis: &Basis, side: usize) -> Option<PeriodicLoad> {
        let per_newton = 1.0 / (basis.mass_per_length * basis.length);
        let per_mode = |c: &Component| self.force_scale() * per_newton * c.half_sine;
        let series = (self.force_scale(), harmonics);
        let name = "the main rotor's blade passage";
        PeriodicLoad::cosine(name, (self.phase, self.blade_rate()), series, (basis, side), per_mode, Spread::HalfSine)
    }
}
