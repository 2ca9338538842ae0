//! The boom's held loads: the external inputs a master sets (total force,
//! strip loads, tip force, the root's motion), how the total force is spread,
//! and their resultants. The periodic loads (eq. (2), the tail rotor, a load
//! file) are the `loads` module's.

use crate::error::ParamError;
use serde::{Deserialize, Serialize};

/// Number of equal strips the boom is divided into for `q_z[i]` and `w[i]`.
pub const STRIPS: usize = 20;

/// Each strip's centre in strip widths, i + ½ (exact).
const CENTRES: [f64; STRIPS] = {
    let mut centres = [0.0; STRIPS];
    let mut i = 0;
    while i < STRIPS {
        centres[i] = i as f64 + 0.5;
        i += 1;
    }
    centres
};

/// How the total force `F_z` is spread along the boom.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum LoadShape {
    /// ½π sin(πx/L) per unit length of total 1 (the paper's c_Fx).
    HalfSine,
    /// 1/L per unit length.
    Uniform,
}

impl LoadShape {
    /// The FMU's `loadShape` code: 1 half-sine, 2 uniform.
    pub fn from_code(code: i32) -> Result<Self, ParamError> {
        match code {
            1 => Ok(LoadShape::HalfSine),
            2 => Ok(LoadShape::Uniform),
            _ => Err(ParamError::new("loadShape", code.into(), "must be 1 (half-sine) or 2 (uniform)")),
        }
    }
}

/// The loads as numbers in a row, each where a master's input writes it:
/// total, the strips in order, tip, the root's two motions.
pub type Components = [f64; Loads::COMPONENTS];

/// The external loads and the root's motion (or their time derivatives),
/// all positive up (+z).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Loads {
    /// Total vertical force on the boom, spread by the [`LoadShape`] [N].
    pub total: f64,
    /// Load per length on each strip ((i−1)L/20, iL/20) [N/m].
    pub strips: [f64; STRIPS],
    /// Point force at the tip [N].
    pub tip: f64,
    /// Motion of the root attachment: vertical acceleration [m/s²] and
    /// angular acceleration, positive raising the tip [rad/s²].
    pub root_motion: [f64; 2],
}

impl Loads {
    /// Whether every component is finite.
    pub fn is_finite(&self) -> bool {
        let points = [self.total, self.tip, self.root_motion[0], self.root_motion[1]];
        self.strips.iter().chain(&points).all(|x| x.is_finite())
    }

    /// `self + rate · dt`, component by component.
    pub fn advanced(&self, rate: &Loads, dt: f64) -> Loads {
        let mut strips = self.strips;
        for (s, r) in strips.iter_mut().zip(&rate.strips) {
            *s += r * dt;
        }
        let [a, alpha] = self.root_motion;
        let [da, dalpha] = rate.root_motion;
        Loads {
            total: self.total + rate.total * dt,
            strips,
            tip: self.tip + rate.tip * dt,
            root_motion: [a + da * dt, alpha + dalpha * dt],
        }
    }

    /// Number of [`Components`]: total, the strips, tip, the root's two motions.
    pub const COMPONENTS: usize = STRIPS + 4;
    /// The first strip's component; the strips follow in order.
    pub const FIRST_STRIP: u8 = 1;
    pub const TIP: u8 = STRIPS as u8 + 1;
    pub const ROOT_MOTION: u8 = STRIPS as u8 + 2;

    /// The loads as [`Components`].
    pub fn components(&self) -> Components {
        let mut c = [0.0; Loads::COMPONENTS];
        c[0] = self.total;
        c[1..=STRIPS].copy_from_slice(&self.strips);
        c[Loads::TIP as usize] = self.tip;
        c[Loads::ROOT_MOTION as usize..].copy_from_slice(&self.root_motion);
        c
    }

    /// The loads that [`Components`] `c` hold.
    #[inline]
    pub fn of_components(c: &Components) -> Loads {
        let root = Loads::ROOT_MOTION as usize;
        Loads {
            total: c[0],
            strips: c[1..=STRIPS].try_into().expect("20 strips"),
            tip: c[Loads::TIP as usize],
            root_motion: [c[root], c[root + 1]],
        }
    }

    /// Whether the root moves.
    pub fn moves_root(&self) -> bool {
        self.root_motion != [0.0; 2]
    }

    /// Resultant vertical force [N] and its moment about the root [N·m] of
    /// the applied loads (the root's motion applies none).
    pub fn resultant(&self, length: f64) -> (f64, f64) {
        let width = length / STRIPS as f64;
        let mut force = self.total + self.tip;
        // Both load shapes are symmetric about mid-boom.
        let mut moment = 0.5 * length * self.total + length * self.tip;
        for (q, centre) in self.strips.iter().zip(CENTRES) {
            force += q * width;
            moment += q * width * centre * width;
        }
        (force, moment)
    }

    /// [`Loads::resultant`] of strip loads `strips` alone: the same sums.
    pub fn strip_resultant(strips: &[f64; STRIPS], length: f64) -> (f64, f64) {
        let width = length / STRIPS as f64;
        let (mut force, mut moment) = (0.0, 0.0);
        for (q, centre) in strips.iter().zip(CENTRES) {
            force += q * width;
            moment += q * width * centre * width;
        }
        (force, moment)
    }
}
