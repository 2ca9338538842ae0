//! One periodic load on a family of modes, whatever made it: eq. (2)
//! (`main_rotor`), the tail rotor's thrust or torque (`tail_rotor`) or a
//! load file (`file`). Each is harmonics h = 0…H of an angle α = phase +
//! rate·t: per harmonic its complex modal force on each mode, and per side
//! where its resultant acts. The family integrates every harmonic exactly
//! (`turning`) and sums its outputs by force summation from these alone.

use crate::physics::basis::{Basis, Component, Station};
use crate::physics::load::Loads;
use num_complex::Complex64;

/// One harmonic of a cosine series in an angle θ = φ + θ̇ t:
/// `amplitude · cos(m θ)`, `frequency` = m θ̇, `phase` = m φ.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Harmonic {
    /// The multiple m of the angle.
    pub order: u32,
    /// Angular frequency m θ̇ [rad/s].
    pub frequency: f64,
    pub phase: f64,
    pub amplitude: f64,
}

/// Harmonics h = 0…H of α = phase + rate·t: the load is Σ_h Re(A_h e^{i h α}).
#[derive(Clone, Debug, PartialEq)]
pub struct PeriodicLoad {
    /// What α is, for messages: "the main rotor's blade passage", "the load file".
    pub name: &'static str,
    pub phase: f64,
    /// α̇ [rad/s].
    pub rate: f64,
    /// h α̇ of each harmonic [rad/s].
    pub frequencies: Vec<f64>,
    /// `modal[n][h]`: the complex modal force of harmonic h on mode n [m/s²].
    pub modal: Vec<Vec<Complex64>>,
    /// Per side of the family, where its resultant acts.
    pub sides: Vec<Spread>,
}

/// Where a periodic load's resultant acts on one side of its family.
#[derive(Clone, Debug, PartialEq)]
pub enum Spread {
    /// Nowhere: the load acts on other sides.
    Off,
    /// As the held total force is, ½π sin(πx/L)/L (its resultant at mid-boom): a cosine series.
    HalfSine(Cosine),
    /// As the held tip force is (the tip torque in torsion): a cosine series.
    Tip(Cosine),
    /// A distribution of its own: per harmonic its resultants.
    Stations(SideHarmonics),
}

/// A resultant `scale` Σ_h G_h cos(hα) [N; N·m in torsion].
#[derive(Clone, Debug, PartialEq)]
pub struct Cosine {
    pub scale: f64,
    /// G_h, h = 0…H.
    pub factors: Vec<f64>,
}

/// A load's resultants on one side per harmonic [N, N·m; N·m in torsion].
#[derive(Clone, Debug, Default, PartialEq)]
pub struct SideHarmonics {
    pub force: Vec<Complex64>,
    pub moment: Vec<Complex64>,
    /// `gauges[k][h]`: its moment about gauge k of what lies outboard.
    pub gauges: Vec<Vec<Complex64>>,
}

/// What a side's periodic loads apply now, beside its held inputs: the
/// resultants spread as the half-sine total force and as the tip force
/// are, and those of the loads of a distribution of their own (None: no
/// such load).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct SideLoad {
    pub half_sine: f64,
    pub tip: f64,
    pub own: Option<(f64, f64)>,
}

impl PeriodicLoad {
    /// A cosine series `scale` Σ_m G_m cos(mθ), θ = phase + rate·t, on side
    /// `side` of `basis`, spread as `spread` says, each mode's force per unit
    /// of the series `per_mode` of its component there (None without harmonics).
    pub fn cosine(
        name: &'static str,
        (phase, rate): (f64, f64),
        (scale, harmonics): (f64, &[Harmonic]),
        (basis, side): (&Basis, usize),
        per_mode: impl Fn(&Component) -> f64,
        spread: fn(Cosine) -> Spread,
    ) -> Option<PeriodicLoad> {
        if harmonics.is_empty() {
            return None;
        }
        let modal = basis.components[side]
            .iter()
            .map(|c| harmonics.iter().map(|h| Complex64::new(per_mode(c) * h.amplitude, 0.0)).collect())
            .collect();
        let mut sides = vec![Spread::Off; basis.sides.len()];
        sides[side] = spread(Cosine { scale, factors: harmonics.iter().map(|h| h.amplitude).collect() });
        let frequencies = harmonics.iter().map(|h| h.frequency).collect();
        Some(PeriodicLoad { name, phase, rate, frequencies, modal, sides })
    }

    /// e^{i h α(t)} for every harmonic, into `phasors`.
    pub fn turn(&self, time: f64, phasors: &mut Vec<Complex64>) {
        let base = Complex64::from_polar(1.0, self.phase + self.rate * time);
        phasors.clear();
        let mut z = Complex64::new(1.0, 0.0);
        for _ in &self.frequencies {
            phasors.push(z);
            z *= base;
        }
    }

    /// Σ_h Re(a_h z_h).
    #[inline]
    pub fn sum(amplitudes: &[Complex64], phasors: &[Complex64]) -> f64 {
        amplitudes.iter().zip(phasors).map(|(a, z)| (a * z).re).sum()
    }

    /// Adds its resultants on side `side` under `phasors` to `now`.
    #[inline]
    pub fn add_to(&self, side: usize, phasors: &[Complex64], now: &mut SideLoad) {
        let cosine = |c: &Cosine| c.scale * c.factors.iter().zip(phasors).map(|(g, z)| g * z.re).sum::<f64>();
        match &self.sides[side] {
            Spread::Off => {}
            Spread::HalfSine(c) => now.half_sine += cosine(c),
            Spread::Tip(c) => now.tip += cosine(c),
            Spread::Stations(s) => {
                let (force, moment) = (Self::sum(&s.force, phasors), Self::sum(&s.moment, phasors));
                let (f, m) = now.own.unwrap_or_default();
                now.own = Some((f + force, m + moment));
            }
        }
    }

    /// Its moment about gauge k on side `side` (None: it spreads as a held input, or acts elsewhere).
    #[inline]
    pub fn gauge_moment(&self, side: usize, k: usize, phasors: &[Complex64]) -> Option<f64> {
        match &self.sides[side] {
            Spread::Stations(s) => Some(s.gauges.get(k).map_or(0.0, |g| Self::sum(g, phasors))),
            _ => None,
        }
    }
}

impl SideLoad {
    /// The applied (force, root moment) of held loads `loads`, strip loads
    /// of resultant `strips` and these: the one place the held inputs and
    /// the periodic loads spread as they are combine (the half-sine's
    /// resultant at mid-boom, as the total force's).
    #[inline(always)]
    pub fn applied(&self, loads: &Loads, (strip_force, strip_moment): (f64, f64), length: f64) -> (f64, f64) {
        let (total, tip) = (loads.total + self.half_sine, loads.tip + self.tip);
        let force = strip_force + loads.total + tip + self.half_sine;
        let moment = strip_moment + 0.5 * length * total + length * tip;
        match self.own {
            Some((f, m)) => (force + f, moment + m),
            None => (force, moment),
        }
    }

    /// The moment about gauge `g` of the held point loads and the loads spread as they are.
    #[inline]
    pub fn gauge_moment(&self, g: &Station, loads: &Loads) -> f64 {
        g.per_total * loads.total + g.per_tip * (loads.tip + self.tip) + g.per_rotor * self.half_sine
    }
}
