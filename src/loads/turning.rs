//! A periodic load on a family, turning: its phasors now, each harmonic's
//! exact response over a step, its steady response. The mean (h = 0) is a
//! constant force, which the family holds with its other forces; the
//! harmonics h ≥ 1 are integrated here in closed form.

use crate::loads::periodic::{PeriodicLoad, SideLoad};
use crate::physics::family::with_room;
use crate::physics::oscillator::Oscillator;
use num_complex::Complex64;
use std::sync::Arc;

#[derive(Debug)]
pub struct Turning {
    pub load: Arc<PeriodicLoad>,
    /// e^{i h α(t)}, h = 0…H.
    phasors: Vec<Complex64>,
    /// The step size the responses are for (NaN: none yet).
    h: f64,
    /// `responses[n · H + h − 1]`: mode n's (x, ẋ) response over a step to harmonic h ≥ 1, its amplitude included.
    responses: Vec<[Complex64; 2]>,
}

/// A copy with the same room (a derived clone would keep only what is
/// filled, and a new step size would then allocate).
impl Clone for Turning {
    fn clone(&self) -> Self {
        let (phasors, responses) = (with_room(&self.phasors), with_room(&self.responses));
        Turning { load: self.load.clone(), phasors, h: self.h, responses }
    }
}

impl Turning {
    /// Made with room for every response, so that a new step size fills them in place.
    pub fn new(load: Arc<PeriodicLoad>, time: f64) -> Turning {
        let room = load.modal.len() * load.frequencies.len().saturating_sub(1);
        let mut t = Turning {
            phasors: Vec::with_capacity(load.frequencies.len()),
            h: f64::NAN,
            responses: Vec::with_capacity(room),
            load,
        };
        t.turn(time);
        t
    }

    /// Moves the phasors to `time`.
    #[inline]
    pub fn turn(&mut self, time: f64) {
        self.load.turn(time, &mut self.phasors);
    }

    /// Adds every harmonic h ≥ 1's exact response over a step of `h` to the
    /// modes' (x, ẋ), which have already taken the step of their free motion
    /// and held forces (the mean among them).
    pub fn step(&mut self, h: f64, oscillators: impl Iterator<Item = Oscillator>, q: &mut [f64], q_dot: &mut [f64]) {
        let harmonics = self.load.frequencies.get(1..).unwrap_or(&[]);
        if harmonics.is_empty() {
            return;
        }
        if self.h != h {
            self.responses.clear();
            for (osc, amplitudes) in oscillators.zip(&self.load.modal) {
                for (nu, a) in harmonics.iter().zip(&amplitudes[1..]) {
                    self.responses.push(osc.harmonic_response(h, *nu).map(|r| r * a));
                }
            }
            self.h = h;
        }
        let states = q.iter_mut().zip(q_dot.iter_mut());
        for ((x, v), per_mode) in states.zip(self.responses.chunks_exact(harmonics.len())) {
            for (z, [dx, dv]) in self.phasors[1..].iter().zip(per_mode) {
                *x += (z * dx).re;
                *v += (z * dv).re;
            }
        }
    }

    /// Mode n's modal force now, the mean included.
    #[inline]
    pub fn modal_force(&self, n: usize) -> f64 {
        PeriodicLoad::sum(&self.load.modal[n], &self.phasors)
    }

    /// Adds its resultants on side `side` now to `now`.
    #[inline]
    pub fn add_to(&self, side: usize, now: &mut SideLoad) {
        self.load.add_to(side, &self.phasors, now);
    }

    /// Its moment about gauge k of side `side` now (None: spread as a held input, or elsewhere).
    #[inline]
    pub fn gauge_moment(&self, side: usize, k: usize) -> Option<f64> {
        self.load.gauge_moment(side, k, &self.phasors)
    }

    /// The time derivative's phasors: d/dt e^{ihα} = i h α̇ e^{ihα} (the mean drops out).
    pub fn differentiate(&mut self) {
        for (z, nu) in self.phasors.iter_mut().zip(&self.load.frequencies) {
            *z *= Complex64::new(0.0, *nu);
        }
    }

    /// No forcing at all (a linear part about the state).
    pub fn silence(&mut self) {
        self.phasors.iter_mut().for_each(|z| *z = Complex64::new(0.0, 0.0));
    }

    /// Adds mode n's steady response to every harmonic h ≥ 1 now to (x, ẋ);
    /// Err(h) for an undamped mode at harmonic h's frequency (to 1e-9),
    /// where none exists.
    pub fn add_steady(&self, n: usize, osc: Oscillator, x: &mut f64, v: &mut f64) -> Result<(), usize> {
        let w2 = osc.omega * osc.omega;
        let harmonics = self.load.modal[n].iter().zip(&self.phasors).zip(&self.load.frequencies);
        for (h, ((a, z), &nu)) in harmonics.enumerate().skip(1) {
            // undamped within rounding of ν = ω: a response 10⁹ times the static one, or none
            if osc.zeta == 0.0 && (w2 - nu * nu).abs() <= 1e-9 * w2 {
                return Err(h);
            }
            // x'' + 2ζω x' + ω² x = Re(a z e^{iνt}): x = Re(a z e^{iνt} / (ω² − ν² + 2iζων))
            let r = a * z / Complex64::new(w2 - nu * nu, 2.0 * osc.zeta * osc.omega * nu);
            *x += r.re;
            *v += (Complex64::new(0.0, nu) * r).re;
        }
        Ok(())
    }
}
