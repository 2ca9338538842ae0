//! The tail rotor's load on the boom: its thrust on the tip (lateral) and
//! the torque of that thrust at the hub's height (torsion), a mean and two
//! harmonics of its blade passage, and the periodic load each makes on a
//! family (spread as the tip force and tip torque are).

use crate::error::ParamError;
use crate::loads::check_rotor;
use crate::loads::periodic::{Harmonic, PeriodicLoad, Spread};
use crate::physics::basis::{Basis, Component};
use crate::physics::structure::Plane;
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// The tail rotor's thrust on the boom tip (lateral, +y) and the torque its
/// hub height above the boom axis adds: a mean plus the first two
/// harmonics of the tail rotor's blade passage,
/// T(t) = T0 [1 + a1 cos θ + a2 cos 2θ], θ = φ + N_t Ω_t t.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct TailRotor {
    /// Whether TailBoom applies it itself, integrated in closed form (RotorLoad always makes it).
    pub enabled: bool,
    /// Mean thrust T0 [N].
    pub thrust: f64,
    /// Tail-rotor frequency [Hz].
    pub frequency: f64,
    /// Blades N_t.
    pub blades: u32,
    /// Blade-passage harmonics a1, a2, relative to the mean.
    pub harmonics: [f64; 2],
    /// Phase φ [rad].
    pub phase: f64,
    /// Hub height above the boom axis [m].
    pub height: f64,
}

impl Default for TailRotor {
    /// Hover of a helicopter of the paper's class: 2 kN balances the main
    /// rotor's torque (about 500 kW at 6.023 Hz, 13 kN·m) on a 6.5 m arm; a
    /// two-bladed tail rotor at 5.7 times the main rotor's speed (34.3 Hz,
    /// blade passage 68.7 Hz); 10 % and 3 % vibratory thrust at 1 and 2
    /// times blade passage; hub 1.2 m above the boom axis, on the fin.
    fn default() -> Self {
        TailRotor {
            enabled: false,
            thrust: 2000.0,
            frequency: 34.3,
            blades: 2,
            harmonics: [0.10, 0.03],
            phase: 0.0,
            height: 1.2,
        }
    }
}

impl TailRotor {
    pub fn validate(&self) -> Result<(), ParamError> {
        let finite = [
            ("tailRotor.thrust", self.thrust),
            ("tailRotor.f", self.frequency),
            ("tailRotor.a1", self.harmonics[0]),
            ("tailRotor.a2", self.harmonics[1]),
            ("tailRotor.phase", self.phase),
            ("tailRotor.height", self.height),
        ];
        check_rotor(&finite, ("tailRotor.f", self.frequency), ("tailRotor.N", self.blades))
    }

    /// The blade-passage rate N_t Ω_t [rad/s]: θ = φ + N_t Ω_t t.
    pub fn blade_rate(&self) -> f64 {
        f64::from(self.blades) * 2.0 * PI * self.frequency
    }

    /// The thrust's time factor T/T0 = Σ_m G_m cos(mθ), m = 0, 1, 2 (empty when not enabled).
    pub fn harmonics(&self) -> Vec<Harmonic> {
        if !self.enabled {
            return Vec::new();
        }
        let amplitudes = [1.0, self.harmonics[0], self.harmonics[1]];
        let harmonic = |(m, amplitude): (usize, f64)| Harmonic {
            order: m as u32,
            frequency: m as f64 * self.blade_rate(),
            phase: m as f64 * self.phase,
            amplitude,
        };
        amplitudes.into_iter().enumerate().map(harmonic).collect()
    }

    /// Thrust on the tip at time t, along +y [N].
    pub fn thrust_at(&self, t: f64) -> f64 {
        let theta = self.phase + self.blade_rate() * t;
        self.thrust * (1.0 + self.harmonics[0] * theta.cos() + self.harmonics[1] * (2.0 * theta).cos())
    }

    /// Torque about the boom axis (+x) of that thrust at the hub height:
    /// (0, 0, h) × (0, T, 0) = −h T [N·m].
    pub fn torque_at(&self, t: f64) -> f64 {
        -self.height * self.thrust_at(t)
    }
}

impl TailRotor {
    /// Its thrust on a lateral side `side` of `basis`, or its torque on a
    /// torsion side (None when off, or on the vertical plane).
    pub fn on_family(&self, basis: &Basis, side: usize) -> Option<PeriodicLoad> {
        // (0, 0, h) × (0, T, 0) = −h T about +x
        let scale = match basis.sides[side].plane {
            Plane::Lateral => self.thrust,
            Plane::Torsion => -self.height * self.thrust,
            Plane::Vertical => return None,
        };
        let harmonics = self.harmonics();
        let per_mode = |c: &Component| scale * c.per_tip;
        let name = "the tail rotor's blade passage";
        let series = (scale, harmonics.as_slice());
        PeriodicLoad::cosine(name, (self.phase, self.blade_rate()), series, (basis, side), per_mode, Spread::Tip)
    }
}
