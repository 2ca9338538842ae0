//! One family of modes in motion — vertical or lateral bending, or torsion:
//! its modal state, its exact steps, and the outputs read of it (tip motion,
//! root and gauge loads by force summation). It works on any modal basis:
//! nothing here asks how the modes were found. A family at rest with no
//! load on it is idle, and its step costs nothing.

use crate::error::ParamError;
use crate::physics::basis::{Basis, Mode, MAX_MODES};
use crate::physics::load::{Harmonic, Loads, STRIPS};
use crate::physics::oscillator::StepCoefficients;
use crate::physics::structure::GAUGES;
use num_complex::Complex64;
use serde::{Deserialize, Serialize};
use std::cell::{Cell, Ref, RefCell};
use std::sync::Arc;

/// What changes in time in one family: a plain value, snapshot with serde.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct FamilyState {
    /// Modal coordinates q_n [m, or rad in torsion] and their rates.
    pub q: Vec<f64>,
    pub q_dot: Vec<f64>,
    /// External loads now, and their rates (first-order hold).
    pub loads: Loads,
    pub rates: Loads,
}

/// Where a built-in load acts on its family.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum DriveShape {
    /// Spread as ½π sin(πx/L)/L, its resultant at mid-boom: the main rotor's load.
    #[default]
    HalfSine,
    /// At the tip: the tail rotor's thrust (lateral), or its torque (torsion).
    Tip,
}

/// A built-in periodic load on a family: the main rotor's on the vertical
/// one, the tail rotor's thrust and torque on the lateral one and on
/// torsion. Its time factor is Σ_m G_m cos(mθ), θ = phase + rate·t, each
/// harmonic integrated in closed form.
#[derive(Clone, Debug, Default)]
pub struct RotorDrive {
    pub phase: f64,
    /// θ̇ [rad/s].
    pub rate: f64,
    /// The resultant [N; N·m in torsion] per unit of the time factor.
    pub scale: f64,
    pub shape: DriveShape,
    /// G_m and the angular frequency m θ̇ of each harmonic m = 0…M (empty: no drive).
    pub harmonics: Vec<Harmonic>,
    /// Modal force amplitude of each harmonic, per mode.
    pub amplitudes: Vec<Vec<f64>>,
}

/// Coefficients of one step size, for every mode.
#[derive(Clone, Debug)]
struct StepCache {
    h: f64,
    modes: Vec<ModeStep>,
    /// (x, ẋ) response to each rotor harmonic m ≥ 1, per mode, amplitude included.
    rotor: Vec<[Complex64; 2]>,
}

/// One mode's exact step by columns, each entry a pair for (x, ẋ):
/// (x, ẋ) += by_x·x + by_v·ẋ (that is, Φ − I), then + hold·f + ramp·ḟ.
/// Laid out by columns so that both rows are computed side by side.
#[derive(Clone, Copy, Debug)]
struct ModeStep {
    by_x: [f64; 2],
    by_v: [f64; 2],
    hold: [f64; 2],
    ramp: [f64; 2],
}

impl From<StepCoefficients> for ModeStep {
    fn from(c: StepCoefficients) -> Self {
        let d = c.phi_minus_identity;
        ModeStep { by_x: [d[0][0], d[1][0]], by_v: [d[0][1], d[1][1]], hold: c.hold, ramp: c.ramp }
    }
}

impl ModeStep {
    /// (x, ẋ) after the step under modal force f held and ramping at ḟ.
    #[inline(always)]
    fn advance(&self, x: f64, v: f64, f: f64, f_rate: f64) -> [f64; 2] {
        let old = [x, v];
        std::array::from_fn(|r| {
            old[r] + (self.by_x[r] * x + self.by_v[r] * v) + self.hold[r] * f + self.ramp[r] * f_rate
        })
    }
}

/// One family of modes in motion.
#[derive(Clone, Debug)]
pub struct Family {
    basis: Arc<Basis>,
    state: FamilyState,
    /// Modal forces of the external loads now, and their rates.
    force: ModalLoad,
    force_rate: ModalLoad,
    rotor: RotorDrive,
    /// e^{i m θ(t)} for m = 0…N: the rotor harmonics' phasors now.
    phasors: Vec<Complex64>,
    /// Constant (m = 0) part of the rotor load's modal force, per mode (0 without a rotor).
    rotor_mean: Vec<f64>,
    /// Whether any load rate is non-zero (first-order hold active).
    ramping: bool,
    /// At rest, unloaded and undriven: stepping would leave it as it is.
    idle: bool,
    cache: Option<StepCache>,
    /// Resultant force and root moment of the strip loads alone.
    strip_resultant: (f64, f64),
    /// Moment of the strip loads about each gauge station, computed on the
    /// first gauge read after the strips change (None until then).
    strip_gauge_moments: Cell<Option<[f64; GAUGES]>>,
    /// What the outputs need now, recomputed in place on first use after a
    /// change of state, time or load (so a step followed by a new load costs one).
    now: RefCell<Now>,
    stale: Cell<bool>,
}

/// Modal accelerations, the applied resultant (force, root moment), the tip
/// acceleration and the root loads, now.
#[derive(Clone, Copy, Debug, Default)]
struct Now {
    /// q̈ of the modes kept; the entries beyond them stay 0.
    accel: [f64; MAX_MODES],
    applied: (f64, f64),
    /// The built-in load's resultant now [N; N·m in torsion].
    rotor: f64,
    tip_acceleration: f64,
    root: RootLoads,
}

/// Root loads: shear [N], bending moment [N·m], bottom-fibre strain [1]; in
/// torsion the shear is the torque [N·m] (moment and strain mean nothing).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct RootLoads {
    pub shear: f64,
    pub moment: f64,
    pub strain: f64,
}

impl Family {
    /// At rest at `time` with no external load.
    pub fn new(basis: Arc<Basis>, rotor: RotorDrive, time: f64) -> Family {
        let n = basis.modes.len();
        let mean = |n: usize| rotor.amplitudes.get(n).and_then(|a| a.first().copied()).unwrap_or(0.0);
        let rotor_mean = (0..n).map(mean).collect();
        let state = FamilyState { q: vec![0.0; n], q_dot: vec![0.0; n], ..FamilyState::default() };
        let mut family = Family {
            idle: rotor.harmonics.is_empty(),
            basis,
            state,
            force: ModalLoad::new(n),
            force_rate: ModalLoad::new(n),
            rotor,
            phasors: Vec::new(),
            rotor_mean,
            ramping: false,
            cache: None,
            strip_resultant: (0.0, 0.0),
            strip_gauge_moments: Cell::new(None),
            now: RefCell::new(Now::default()),
            stale: Cell::new(true),
        };
        family.update_phasors(time);
        family
    }

    pub fn basis(&self) -> &Arc<Basis> {
        &self.basis
    }

    pub fn state(&self) -> &FamilyState {
        &self.state
    }

    /// Its built-in load.
    pub fn drive(&self) -> &RotorDrive {
        &self.rotor
    }

    /// At rest, unloaded and undriven: its step costs nothing.
    pub fn is_idle(&self) -> bool {
        self.idle
    }

    /// Whether load rates are set (first-order hold over the next steps).
    pub fn is_ramping(&self) -> bool {
        self.ramping
    }

    /// Restores a state of this same family, at `time`.
    pub fn set_state(&mut self, state: FamilyState, time: f64) -> Result<(), ParamError> {
        let n = self.basis.modes.len();
        if state.q.len() != n || state.q_dot.len() != n {
            let why = format!("state has another mode count than {n}");
            return Err(ParamError::new("nModes", state.q.len() as f64, why));
        }
        self.state = state;
        self.force.update(&self.basis.modes, None, &self.state.loads);
        self.force_rate.update(&self.basis.modes, None, &self.state.rates);
        self.ramping = self.state.rates != Loads::default();
        self.update_strip_resultant();
        self.update_phasors(time);
        self.update_idle();
        self.stale.set(true);
        Ok(())
    }

    /// Initial modal displacements and velocities (the paper's φ, ξ
    /// projected on the modes); missing entries are zero.
    pub fn set_initial_modes(&mut self, q: &[f64], q_dot: &[f64]) {
        for (n, (x, v)) in self.state.q.iter_mut().zip(self.state.q_dot.iter_mut()).enumerate() {
            *x = q.get(n).copied().unwrap_or(0.0);
            *v = q_dot.get(n).copied().unwrap_or(0.0);
        }
        self.update_idle();
        self.stale.set(true);
    }

    /// Starts at the static equilibrium of the loads now, q = f/ω², q̇ = 0
    /// (the held loads, the root's motion and the drive's constant part);
    /// `periodic` adds the steady periodic response to each harmonic of the
    /// drive, the particular solution at its phase now. Err((mode, harmonic))
    /// names an undamped mode at a harmonic's frequency (to 1e-9), where no
    /// periodic response exists.
    pub fn start_steady(&mut self, periodic: bool) -> Result<(), (usize, usize)> {
        let n = self.basis.modes.len();
        let (mut q, mut q_dot) = (vec![0.0; n], vec![0.0; n]);
        for (k, mode) in self.basis.modes.iter().enumerate() {
            let osc = mode.oscillator;
            let w2 = osc.omega * osc.omega;
            q[k] = (self.force.modal[k] + self.rotor_mean[k]) / w2;
            if !periodic || self.phasors.is_empty() {
                continue;
            }
            let harmonics = self.rotor.harmonics.iter().zip(&self.rotor.amplitudes[k]).zip(&self.phasors);
            for (j, ((h, amplitude), z)) in harmonics.enumerate().skip(1) {
                // x'' + 2ζω x' + ω² x = Re(a z e^{iνt}): x = Re(a z e^{iνt} / (ω² − ν² + 2iζων))
                let nu = h.frequency;
                let receptance = Complex64::new(w2 - nu * nu, 2.0 * osc.zeta * osc.omega * nu);
                // undamped within rounding of ν = ω: a response 10⁹ times the static one, or none
                if osc.zeta == 0.0 && (w2 - nu * nu).abs() <= 1e-9 * w2 {
                    return Err((k, j));
                }
                let x = amplitude * z / receptance;
                q[k] += x.re;
                q_dot[k] += (Complex64::new(0.0, nu) * x).re;
            }
        }
        self.set_initial_modes(&q, &q_dot);
        Ok(())
    }

    /// Sets the modal coordinates and rates of the modes kept (the leading
    /// entries of `q` and `q_dot`): a master integrating the modes itself.
    pub fn set_motion(&mut self, q: &[f64], q_dot: &[f64]) {
        let n = self.state.q.len();
        self.state.q.copy_from_slice(&q[..n]);
        self.state.q_dot.copy_from_slice(&q_dot[..n]);
        self.update_idle();
        self.stale.set(true);
    }

    /// Holds `loads` from now on (rates stay as they are).
    pub fn set_loads(&mut self, loads: &Loads) {
        let strips_changed = loads.strips != self.state.loads.strips;
        self.force.update(&self.basis.modes, Some(&self.state.loads), loads);
        self.state.loads = *loads;
        if strips_changed {
            self.update_strip_resultant();
        }
        self.idle &= *loads == Loads::default();
        self.stale.set(true);
    }

    /// Holds a new total force and tip force, strip loads unchanged: two
    /// multiply-adds per mode.
    pub fn set_point_loads(&mut self, total: f64, tip: f64) {
        self.state.loads.total = total;
        self.state.loads.tip = tip;
        self.force.update_points(&self.basis.modes, total, tip);
        self.idle &= total == 0.0 && tip == 0.0;
        self.stale.set(true);
    }

    /// Holds new point loads and root motion, strip loads unchanged.
    pub fn set_point_loads_and_root_motion(&mut self, total: f64, tip: f64, motion: [f64; 2]) {
        let loads = &mut self.state.loads;
        (loads.total, loads.tip, loads.root_motion) = (total, tip, motion);
        self.force.update_base(&self.basis.modes, &self.state.loads);
        self.idle &= total == 0.0 && tip == 0.0 && motion == [0.0; 2];
        self.stale.set(true);
    }

    /// Rates of the loads over the coming steps (first-order hold).
    pub fn set_load_rates(&mut self, rates: &Loads) {
        self.force_rate.update(&self.basis.modes, Some(&self.state.rates), rates);
        self.state.rates = *rates;
        self.ramping = *rates != Loads::default();
        self.idle &= !self.ramping;
    }

    /// Idle once more if at rest, unloaded and undriven.
    fn update_idle(&mut self) {
        let s = &self.state;
        let still = s.q.iter().chain(&s.q_dot).all(|x| *x == 0.0);
        self.idle =
            still && s.loads == Loads::default() && s.rates == Loads::default() && self.rotor.harmonics.is_empty();
    }

    fn update_strip_resultant(&mut self) {
        let strips = Loads { strips: self.state.loads.strips, ..Loads::default() };
        self.strip_resultant = strips.resultant(self.basis.length);
        self.strip_gauge_moments.set(None);
    }

    fn strip_gauge_moment(&self, k: usize) -> f64 {
        let moments = self.strip_gauge_moments.get().unwrap_or_else(|| {
            let q = &self.state.loads.strips;
            let moments = std::array::from_fn(|g| {
                self.basis.gauges.get(g).map_or(0.0, |s| s.per_strip.iter().zip(q).map(|(c, q)| c * q).sum())
            });
            self.strip_gauge_moments.set(Some(moments));
            moments
        });
        moments[k]
    }

    /// The modal accelerations and applied resultant, recomputed if stale.
    #[inline]
    fn now(&self) -> Ref<'_, Now> {
        if self.stale.get() {
            self.refresh(&mut self.now.borrow_mut());
            self.stale.set(false);
        }
        self.now.borrow()
    }

    #[inline(never)]
    fn refresh(&self, now: &mut Now) {
        let length = self.basis.length;
        let rotor = self.rotor.scale
            * self.rotor.harmonics.iter().zip(&self.phasors).map(|(h, z)| h.amplitude * z.re).sum::<f64>();
        now.rotor = rotor;
        let loads = &self.state.loads;
        let (strip_force, strip_moment) = self.strip_resultant;
        now.applied = match self.rotor.shape {
            // the half-sine's resultant acts at mid-boom, as the total force's does
            DriveShape::HalfSine => (
                strip_force + loads.total + loads.tip + rotor,
                strip_moment + 0.5 * length * (loads.total + rotor) + length * loads.tip,
            ),
            DriveShape::Tip => (
                strip_force + loads.total + (loads.tip + rotor),
                strip_moment + 0.5 * length * loads.total + length * (loads.tip + rotor),
            ),
        };
        let motion = self.state.q.iter().zip(&self.state.q_dot).zip(&self.force.modal);
        for ((a, m), ((x, v), f)) in now.accel.iter_mut().zip(&self.basis.modes).zip(motion) {
            let osc = m.oscillator;
            *a = f - 2.0 * osc.zeta * osc.omega * v - osc.omega * osc.omega * x;
        }
        if !self.phasors.is_empty() {
            for (a, amplitudes) in now.accel.iter_mut().zip(&self.rotor.amplitudes) {
                *a += amplitudes.iter().zip(&self.phasors).map(|(r, z)| r * z.re).sum::<f64>();
            }
        }
        (now.tip_acceleration, now.root) = self.inertia_balance(now.applied, loads.root_motion, &now.accel);
    }

    /// Moves the rotor's phasors to `time`.
    #[inline]
    pub fn update_phasors(&mut self, time: f64) {
        if !self.rotor.harmonics.is_empty() {
            self.turn_phasors(time);
        }
    }

    #[inline(never)]
    fn turn_phasors(&mut self, time: f64) {
        let count = self.rotor.harmonics.len();
        let angle = self.rotor.phase + self.rotor.rate * time;
        let base = Complex64::from_polar(1.0, angle);
        self.phasors.clear();
        let mut z = Complex64::new(1.0, 0.0);
        for _ in 0..count {
            self.phasors.push(z);
            z *= base;
        }
        self.stale.set(true);
    }

    fn step_cache(&mut self, h: f64) -> &StepCache {
        if self.cache.as_ref().is_none_or(|c| c.h != h) {
            let orders = self.rotor.harmonics.iter().skip(1);
            let rotor = self
                .basis
                .modes
                .iter()
                .zip(&self.rotor.amplitudes)
                .flat_map(|(m, amplitudes)| {
                    orders
                        .clone()
                        .zip(amplitudes.iter().skip(1))
                        .map(move |(harm, amp)| m.oscillator.harmonic_response(h, harm.frequency).map(|r| r * *amp))
                })
                .collect();
            let modes = self.basis.modes.iter().map(|m| m.oscillator.coefficients(h).into()).collect();
            self.cache = Some(StepCache { h, modes, rotor });
        }
        self.cache.as_ref().expect("cache was just filled")
    }

    /// Advances the modes by `h` > 0 exactly: inputs held (or ramped at
    /// their rates) over the step, the rotor load integrated in closed form.
    /// The caller moves the clock, then the phasors. False if the state (or
    /// a ramped load) overflowed.
    #[inline]
    pub fn step(&mut self, h: f64) -> bool {
        self.idle || self.step_moving(h)
    }

    /// [`Family::step`] of a family that is not idle: kept apart so that an
    /// idle family's step costs one test where it is called.
    #[inline(never)]
    fn step_moving(&mut self, h: f64) -> bool {
        self.step_cache(h);
        let cache = self.cache.as_ref().expect("filled by step_cache");
        let rotor_phasors = self.phasors.get(1..).unwrap_or(&[]);
        let harmonics = rotor_phasors.len();
        let state = &mut self.state;
        let inputs = cache.modes.iter().zip(&self.force.modal).zip(&self.force_rate.modal).zip(&self.rotor_mean);
        let states = state.q.iter_mut().zip(state.q_dot.iter_mut());
        // 0·y is ±0 for a finite y and NaN otherwise: one sum of them tells
        // whether the whole state stayed finite, at no branch per mode.
        let mut probe = [0.0; 2];
        for (n, ((((c, &f), &f_rate), &mean), (x, v))) in inputs.zip(states).enumerate() {
            let [mut x1, mut v1] = c.advance(*x, *v, f + mean, f_rate);
            if harmonics > 0 {
                let responses = &cache.rotor[n * harmonics..(n + 1) * harmonics];
                for (z, [dx, dv]) in rotor_phasors.iter().zip(responses) {
                    x1 += (z * dx).re;
                    v1 += (z * dv).re;
                }
            }
            probe = [probe[0] + 0.0 * x1, probe[1] + 0.0 * v1];
            (*x, *v) = (x1, v1);
        }
        let mut finite = probe[0] + probe[1] == 0.0;
        if self.ramping {
            // Project the advanced loads afresh rather than accumulate
            // modal forces: the state alone then determines them.
            let loads = state.loads.advanced(&state.rates, h);
            finite &= loads.is_finite();
            self.set_loads(&loads);
        }
        self.stale.set(true);
        finite
    }

    /// The family as its own time derivative: state (q̇, q̈), the loads'
    /// rates as loads (held rates: their own rates are zero), the rotor's
    /// phasors differentiated. Every output is linear in the state, the loads
    /// and the rotor forcing, so each output read of it is that output's
    /// exact time derivative now; applied twice, the second derivative.
    pub fn derivative(&self) -> Family {
        let mut d = self.clone();
        d.state.q = self.state.q_dot.clone();
        d.state.q_dot = self.now().accel[..self.basis.modes.len()].to_vec();
        d.state.loads = self.state.rates;
        d.state.rates = Loads::default();
        d.force = self.force_rate.clone();
        d.force_rate = ModalLoad::new(self.basis.modes.len());
        d.ramping = false;
        // d/dt e^{i(mNΩt + θ)} = i mNΩ e^{i(...)}: the mean (m = 0) drops out.
        for (z, h) in d.phasors.iter_mut().zip(&self.rotor.harmonics) {
            *z *= Complex64::new(0.0, h.frequency);
        }
        d.update_strip_resultant();
        d.stale.set(true);
        d
    }

    /// The family's linear part at a perturbation: state `delta.q`,
    /// `delta.q_dot` and loads `delta.loads`, the rotor's forcing (which
    /// depends on time alone) removed. Its outputs are the exact directional
    /// derivatives of the outputs along that perturbation: the model is
    /// linear in its state and loads.
    pub fn linear_part(&self, delta: FamilyState) -> Family {
        let mut d = self.clone();
        d.state = FamilyState { rates: Loads::default(), ..delta };
        d.force.update(&d.basis.modes, None, &d.state.loads);
        d.force_rate = ModalLoad::new(self.basis.modes.len());
        d.ramping = false;
        d.phasors.iter_mut().for_each(|z| *z = Complex64::new(0.0, 0.0));
        d.update_strip_resultant();
        d.stale.set(true);
        d
    }

    /// q̈_n from the equation of motion, now.
    pub fn modal_acceleration(&self, n: usize) -> f64 {
        self.now().accel[n]
    }

    /// Σ_n c_n(mode) · s_n for a per-mode weight and a per-mode signal.
    fn modal_sum(&self, weight: impl Fn(&Mode) -> f64, signal: impl Fn(usize) -> f64) -> f64 {
        // A float sum starts from −0, and a negative weight times q = 0 is −0 too:
        // adding +0 turns an unloaded boom's −0 into 0 and changes nothing else.
        self.basis.modes.iter().enumerate().map(|(n, m)| weight(m) * signal(n)).sum::<f64>() + 0.0
    }

    /// Tip deflection (twist in torsion), relative to the moving root [m, rad].
    pub fn tip_deflection(&self) -> f64 {
        self.modal_sum(|m| m.tip, |n| self.state.q[n])
    }

    /// Tip velocity [m/s, rad/s].
    pub fn tip_velocity(&self) -> f64 {
        self.modal_sum(|m| m.tip, |n| self.state.q_dot[n])
    }

    /// Tip acceleration [m/s², rad/s²].
    pub fn tip_acceleration(&self) -> f64 {
        self.now().tip_acceleration
    }

    /// Deflection at any x ∈ [0, L] [m, rad].
    pub fn deflection(&self, x: f64) -> f64 {
        let xi = x / self.basis.length;
        self.modal_sum(|m| m.shape.value(xi), |n| self.state.q[n])
    }

    /// Deflection at the centre of strip i (0-based).
    pub fn strip_deflection(&self, i: usize) -> f64 {
        self.modal_sum(|m| m.at_strips[i], |n| self.state.q[n])
    }

    /// Deflections at all strip centres.
    pub fn strip_deflections(&self) -> [f64; STRIPS] {
        std::array::from_fn(|i| self.strip_deflection(i))
    }

    /// Root loads by force summation: the applied loads minus the inertia
    /// loads, exact in the static limit for any mode count.
    pub fn root_loads(&self) -> RootLoads {
        self.now().root
    }

    /// Bending moment [N·m] at gauge `k` by force summation over what lies
    /// outboard of it: applied loads minus inertia loads, masses included.
    pub fn gauge_moment(&self, k: usize) -> f64 {
        let now = self.now();
        let g = &self.basis.gauges[k];
        let loads = &self.state.loads;
        let applied = match self.rotor.shape {
            DriveShape::HalfSine => g.per_total * loads.total + g.per_tip * loads.tip + g.per_rotor * now.rotor,
            DriveShape::Tip => g.per_total * loads.total + g.per_tip * (loads.tip + now.rotor),
        };
        self.gauge_balance(k, applied + self.strip_gauge_moment(k), loads, &now.accel)
    }

    /// Bottom-fibre strain at gauge `k`, (D/2) M/EI there [1].
    pub fn gauge_strain(&self, k: usize) -> f64 {
        self.gauge_moment(k) * self.basis.gauges[k].strain_per_moment
    }

    fn gauge_balance(&self, k: usize, applied: f64, loads: &Loads, accel: &[f64]) -> f64 {
        let arm: f64 = self.basis.modes.iter().zip(accel).map(|(m, a)| m.gauge_arm[k] * a).sum();
        let b = &self.basis;
        let [a_z, alpha] = loads.root_motion;
        let [first, second] = b.gauges[k].rigid;
        applied - b.mass_per_length * b.length * b.length * arm - first * a_z - second * alpha
    }

    /// Tip acceleration and root loads from the applied (force, moment) and
    /// the modal accelerations: one pass, the root loads by force summation.
    fn inertia_balance(&self, (force, moment): (f64, f64), [a_z, alpha]: [f64; 2], accel: &[f64]) -> (f64, RootLoads) {
        let (mut tip, mut area, mut arm) = (0.0, 0.0, 0.0);
        for (m, a) in self.basis.modes.iter().zip(accel) {
            tip += m.tip * a;
            area += m.area * a;
            arm += m.moment_arm * a;
        }
        let b = &self.basis;
        let inertia = b.mass_per_length * b.length;
        let mut moment = moment - inertia * b.length * arm;
        let mut shear = force - inertia * area;
        if a_z != 0.0 || alpha != 0.0 {
            // The rigid-body inertia of the moving root's boom.
            let [mass, first, second] = b.rigid;
            shear -= mass * a_z + first * alpha;
            moment -= first * a_z + second * alpha;
        }
        (tip, RootLoads { shear, moment, strain: moment * b.stress_per_load })
    }

    /// Root moment from the mode shapes' curvature, EI w''(0) (bending):
    /// converges slowly with the mode count; kept to compare against force summation.
    pub fn curvature_root_moment(&self, rigidity: f64) -> f64 {
        let l = self.basis.length;
        rigidity / (l * l) * self.modal_sum(|m| m.shape.curvature(0.0), |n| self.state.q[n])
    }

    /// Mechanical energy ½ m_ref L Σ (q̇² + ω² q²) [J] (modes normalised to m_ref L).
    pub fn energy(&self) -> f64 {
        let b = &self.basis;
        let sum = self.modal_sum(|m| m.oscillator.omega.powi(2), |n| self.state.q[n].powi(2))
            + self.modal_sum(|_| 1.0, |n| self.state.q_dot[n].powi(2));
        0.5 * b.mass_per_length * b.length * sum
    }
}

/// A load set projected on the modes. The strip part is kept apart so that
/// a new total or tip force costs two multiply-adds per mode, and strips
/// cost 20 per mode only when they change.
#[derive(Clone, Debug)]
struct ModalLoad {
    /// Modal force of the strip loads alone.
    strips: Vec<f64>,
    /// Modal force of the root's motion (empty while the root is still).
    base: Vec<f64>,
    /// Modal force of all the loads.
    modal: Vec<f64>,
}

impl ModalLoad {
    fn new(modes: usize) -> Self {
        ModalLoad { strips: vec![0.0; modes], base: Vec::new(), modal: vec![0.0; modes] }
    }

    /// Projects `new`; the strips only if they differ from `old` (or no `old`).
    fn update(&mut self, modes: &[Mode], old: Option<&Loads>, new: &Loads) {
        if old.is_none_or(|o| o.strips != new.strips) {
            for (s, m) in self.strips.iter_mut().zip(modes) {
                *s = m.per_strip.iter().zip(&new.strips).map(|(p, q)| p * q).sum();
            }
        }
        self.update_base(modes, new);
    }

    /// Projects the root's motion, then the point loads.
    fn update_base(&mut self, modes: &[Mode], loads: &Loads) {
        self.base.clear();
        if loads.moves_root() {
            let [a_z, alpha] = loads.root_motion;
            self.base.extend(modes.iter().map(|m| m.per_base[0] * a_z + m.per_base[1] * alpha));
        }
        self.update_points(modes, loads.total, loads.tip);
    }

    /// Projects new point loads onto the modes, with the strip part kept.
    #[inline]
    fn update_points(&mut self, modes: &[Mode], total: f64, tip: f64) {
        for ((f, m), s) in self.modal.iter_mut().zip(modes).zip(&self.strips) {
            *f = m.per_total * total + m.per_tip * tip + s;
        }
        for (f, b) in self.modal.iter_mut().zip(&self.base) {
            *f += b;
        }
    }
}
