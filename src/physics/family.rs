//! One family of modes in motion — a plane of its own (vertical or lateral
//! bending, torsion) or planes that offset masses couple: its modal state,
//! its exact steps, and the outputs read of it in each of its planes (tip
//! motion, root and gauge loads by force summation). It works on any modal
//! basis: nothing here asks how the modes were found. A family at rest with
//! no load on it is idle, and its step costs nothing.

use crate::error::ParamError;
use crate::loads::periodic::{PeriodicLoad, SideLoad};
use crate::loads::turning::Turning;
use crate::physics::basis::{Basis, Component, MAX_MODES};
use crate::physics::load::Loads;
use crate::physics::modal_load::{ModalLoad, StripMatrix};
use crate::physics::oscillator::StepCoefficients;
use crate::physics::structure::GAUGES;
use serde::{Deserialize, Serialize};
use std::cell::{Cell, Ref, RefCell};
use std::sync::Arc;

/// What changes in time in one plane: a plain value, snapshot with serde.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct FamilyState {
    /// Coordinates q_n of the modes counted in the plane [m; rad for a
    /// family of torsion alone] and their rates.
    pub q: Vec<f64>,
    pub q_dot: Vec<f64>,
    /// External loads now, and their rates (first-order hold).
    pub loads: Loads,
    pub rates: Loads,
}

/// Coefficients of one step size, for every mode.
#[derive(Debug)]
struct StepCache {
    h: f64,
    modes: Vec<ModeStep>,
}

/// A copy with the same room (a derived clone would keep only what is filled).
impl Clone for StepCache {
    fn clone(&self) -> Self {
        StepCache { h: self.h, modes: with_room(&self.modes) }
    }
}

/// A copy of `v` with as much room as it has.
pub(crate) fn with_room<T: Clone>(v: &Vec<T>) -> Vec<T> {
    let mut copy = Vec::with_capacity(v.capacity());
    copy.extend_from_slice(v);
    copy
}

impl StepCache {
    /// Room for the coefficients of `modes` modes, of no step size yet.
    fn empty(modes: usize) -> StepCache {
        StepCache { h: f64::NAN, modes: Vec::with_capacity(modes) }
    }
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
    /// Modal coordinates and rates of every mode, in the basis's order.
    q: Vec<f64>,
    q_dot: Vec<f64>,
    /// External loads now, and their rates (first-order hold), per side.
    loads: Vec<Loads>,
    rates: Vec<Loads>,
    /// The strip loads' projection on the modes, laid out for one product.
    strip_matrix: Arc<StripMatrix>,
    /// Modal forces of the external loads now, and their rates.
    force: ModalLoad,
    force_rate: ModalLoad,
    /// The periodic loads on it (eq. (2), the tail rotor, a load file), each turning.
    periodic: Vec<Turning>,
    /// Their mean (h = 0) modal force, per mode: held as the external loads' is.
    mean: Vec<f64>,
    /// Whether any periodic load acts (its phasors turn with time).
    turning: bool,
    /// (2ζω, ω²) of each mode: the equation of motion's terms, q̈ = f − 2ζω q̇ − ω² q.
    terms: Vec<[f64; 2]>,
    /// Whether any load rate is non-zero (first-order hold active).
    ramping: bool,
    /// At rest, unloaded and undriven: stepping would leave it as it is.
    idle: bool,
    /// Made with room for every mode and harmonic, filled in place for each
    /// new step size: a step never allocates.
    cache: StepCache,
    /// Resultant force and root moment of each side's strip loads alone.
    strip_resultant: Vec<(f64, f64)>,
    /// Moment of each side's strip loads about each gauge station, computed
    /// on the first gauge read after the strips change (None until then).
    strip_gauge_moments: Vec<Cell<Option<[f64; GAUGES]>>>,
    /// What the outputs need now, recomputed in place on first use after a
    /// change of state, time or load (so a step followed by a new load costs one).
    now: RefCell<Now>,
    stale: Cell<bool>,
}

/// Modal accelerations and, per side, what its outputs read now.
#[derive(Clone, Copy, Debug, Default)]
struct Now {
    /// q̈ of the modes kept; the entries beyond them stay 0.
    accel: [f64; 3 * MAX_MODES],
    sides: [SideNow; 3],
}

/// The applied resultant (force, root moment), the periodic loads' part
/// of it, the tip acceleration and the root loads of one side, now.
#[derive(Clone, Copy, Debug, Default)]
struct SideNow {
    applied: (f64, f64),
    periodic: SideLoad,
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
    /// At rest at `time` with no external load, under periodic loads `periodic`.
    pub fn new(basis: Arc<Basis>, periodic: Vec<Arc<PeriodicLoad>>, time: f64) -> Family {
        let (n, sides) = (basis.modes.len(), basis.sides.len());
        let mean_of = |l: &PeriodicLoad, n: usize| l.modal[n].first().map_or(0.0, |a| a.re);
        let mean = (0..n).map(|k| periodic.iter().map(|l| mean_of(l, k)).reduce(|s, m| s + m).unwrap_or(0.0)).collect();
        let periodic: Vec<Turning> = periodic.into_iter().map(|l| Turning::new(l, time)).collect();
        let turning = !periodic.is_empty();
        let terms =
            basis.modes.iter().map(|m| m.oscillator).map(|o| [2.0 * o.zeta * o.omega, o.omega * o.omega]).collect();
        let (cache, strip_matrix) = (StepCache::empty(n), Arc::new(StripMatrix::new(&basis.components)));
        let mut family = Family {
            cache,
            strip_matrix,
            terms,
            idle: !turning,
            turning,
            basis,
            q: vec![0.0; n],
            q_dot: vec![0.0; n],
            loads: vec![Loads::default(); sides],
            rates: vec![Loads::default(); sides],
            force: ModalLoad::new(n),
            force_rate: ModalLoad::new(n),
            periodic,
            mean,
            ramping: false,
            strip_resultant: vec![(0.0, 0.0); sides],
            strip_gauge_moments: vec![Cell::new(None); sides],
            now: RefCell::new(Now::default()),
            stale: Cell::new(true),
        };
        family.update_phasors(time);
        family
    }

    /// The periodic loads on it, in the order it was made with.
    pub fn periodic_loads(&self) -> impl Iterator<Item = &PeriodicLoad> {
        self.periodic.iter().map(|t| &*t.load)
    }

    /// A family of no plane and no mode: idle for ever, an unused slot.
    pub fn empty() -> Family {
        Family::new(Arc::new(Basis::empty()), Vec::new(), 0.0)
    }

    pub fn basis(&self) -> &Arc<Basis> {
        &self.basis
    }

    /// The coordinates and rates of side `side`'s modes.
    pub fn motion(&self, side: usize) -> (&[f64], &[f64]) {
        let r = self.basis.counted_in(side);
        (&self.q[r.clone()], &self.q_dot[r])
    }

    /// The state of side `side`: its plane's modes, loads and rates.
    pub fn state(&self, side: usize) -> FamilyState {
        let r = self.basis.counted_in(side);
        FamilyState {
            q: self.q[r.clone()].to_vec(),
            q_dot: self.q_dot[r].to_vec(),
            loads: self.loads[side],
            rates: self.rates[side],
        }
    }

    /// The coordinate of side `side`'s mode n (0-based), 0 for a mode not kept.
    pub fn coordinate(&self, side: usize, n: usize) -> f64 {
        let r = self.basis.counted_in(side);
        if n < r.len() {
            self.q[r.start + n]
        } else {
            0.0
        }
    }

    /// The loads side `side` holds now.
    pub fn loads(&self, side: usize) -> &Loads {
        &self.loads[side]
    }

    /// At rest, unloaded and undriven: its step costs nothing.
    pub fn is_idle(&self) -> bool {
        self.idle
    }

    /// Whether periodic loads act on it (they turn with time).
    pub fn is_turning(&self) -> bool {
        self.turning
    }

    /// Whether load rates are set (first-order hold over the next steps).
    pub fn is_ramping(&self) -> bool {
        self.ramping
    }

    /// Restores a state of this same family (one per side), at `time`.
    pub fn set_state(&mut self, states: Vec<FamilyState>, time: f64) -> Result<(), ParamError> {
        for (side, state) in states.into_iter().enumerate() {
            let r = self.basis.counted_in(side);
            if state.q.len() != r.len() || state.q_dot.len() != r.len() {
                let why = format!("state has another mode count than {}", r.len());
                return Err(ParamError::new("nModes", state.q.len() as f64, why));
            }
            self.q[r.clone()].copy_from_slice(&state.q);
            self.q_dot[r].copy_from_slice(&state.q_dot);
            (self.loads[side], self.rates[side]) = (state.loads, state.rates);
        }
        self.force.update((&self.basis.components, &self.strip_matrix), true, &self.loads);
        self.force_rate.update((&self.basis.components, &self.strip_matrix), true, &self.rates);
        self.ramping = self.rates.iter().any(|r| *r != Loads::default());
        (0..self.loads.len()).for_each(|side| self.update_strip_resultant(side));
        self.update_phasors(time);
        self.update_idle();
        self.stale.set(true);
        Ok(())
    }

    /// Initial coordinates and rates of side `side`'s modes (the paper's φ, ξ
    /// projected on the modes); missing entries are zero.
    pub fn set_initial_modes(&mut self, side: usize, q: &[f64], q_dot: &[f64]) {
        let r = self.basis.counted_in(side);
        for (n, (x, v)) in self.q[r.clone()].iter_mut().zip(self.q_dot[r].iter_mut()).enumerate() {
            *x = q.get(n).copied().unwrap_or(0.0);
            *v = q_dot.get(n).copied().unwrap_or(0.0);
        }
        self.update_idle();
        self.stale.set(true);
    }

    /// Starts at the static equilibrium of the loads now, q = f/ω², q̇ = 0
    /// (the held loads, the root's motion and the periodic loads' means);
    /// `periodic` adds the steady periodic response to each harmonic of the
    /// periodic loads, the particular solution at its phase now. Err((mode,
    /// load, harmonic)) names an undamped mode at a harmonic's frequency (to
    /// 1e-9), where no periodic response exists.
    pub fn start_steady(&mut self, periodic: bool) -> Result<(), (usize, usize, usize)> {
        let n = self.basis.modes.len();
        let (mut q, mut q_dot) = (vec![0.0; n], vec![0.0; n]);
        for (k, mode) in self.basis.modes.iter().enumerate() {
            let osc = mode.oscillator;
            q[k] = (self.force.modal[k] + self.mean[k]) / (osc.omega * osc.omega);
            for (i, load) in self.periodic.iter().enumerate().filter(|_| periodic) {
                load.add_steady(k, osc, &mut q[k], &mut q_dot[k]).map_err(|h| (k, i, h))?;
            }
        }
        (self.q, self.q_dot) = (q, q_dot);
        self.update_idle();
        self.stale.set(true);
        Ok(())
    }

    /// Sets the coordinates and rates of side `side`'s modes (the leading
    /// entries of `q` and `q_dot`): a master integrating the modes itself.
    pub fn set_motion(&mut self, side: usize, q: &[f64], q_dot: &[f64]) {
        let r = self.basis.counted_in(side);
        let n = r.len();
        self.q[r.clone()].copy_from_slice(&q[..n]);
        self.q_dot[r].copy_from_slice(&q_dot[..n]);
        self.update_idle();
        self.stale.set(true);
    }

    /// Side `side` holds `loads` from now on (rates stay as they are).
    pub fn set_loads(&mut self, side: usize, loads: &Loads) {
        let strips_changed = loads.strips != self.loads[side].strips;
        self.loads[side] = *loads;
        self.force.update((&self.basis.components, &self.strip_matrix), strips_changed, &self.loads);
        if strips_changed {
            self.update_strip_resultant(side);
        }
        if self.idle {
            self.idle = *loads == Loads::default();
        }
        self.stale.set(true);
    }

    /// Side `side` holds a new total force and tip force, strip loads
    /// unchanged: two multiply-adds per mode and side.
    #[inline]
    pub fn set_point_loads(&mut self, side: usize, total: f64, tip: f64) {
        let loads = &mut self.loads[side];
        (loads.total, loads.tip) = (total, tip);
        self.force.update_points(&self.basis.components, &self.loads);
        self.idle &= total == 0.0 && tip == 0.0;
        self.stale.set(true);
    }

    /// Side `side` holds new point loads and root motion, strip loads unchanged.
    pub fn set_point_loads_and_root_motion(&mut self, side: usize, total: f64, tip: f64, motion: [f64; 2]) {
        let loads = &mut self.loads[side];
        (loads.total, loads.tip, loads.root_motion) = (total, tip, motion);
        self.force.update_base(&self.basis.components, &self.loads);
        self.idle &= total == 0.0 && tip == 0.0 && motion == [0.0; 2];
        self.stale.set(true);
    }

    /// Rates of side `side`'s loads over the coming steps (first-order hold).
    pub fn set_load_rates(&mut self, side: usize, rates: &Loads) {
        let strips_changed = rates.strips != self.rates[side].strips;
        self.rates[side] = *rates;
        self.force_rate.update((&self.basis.components, &self.strip_matrix), strips_changed, &self.rates);
        self.ramping = self.rates.iter().any(|r| *r != Loads::default());
        self.idle &= !self.ramping;
    }

    /// Idle once more if at rest, unloaded and undriven.
    fn update_idle(&mut self) {
        let still = self.q.iter().chain(&self.q_dot).all(|x| *x == 0.0);
        let unloaded = self.loads.iter().chain(&self.rates).all(|l| *l == Loads::default());
        self.idle = still && unloaded && !self.turning;
    }

    fn update_strip_resultant(&mut self, side: usize) {
        self.strip_resultant[side] = Loads::strip_resultant(&self.loads[side].strips, self.basis.length);
        self.strip_gauge_moments[side].set(None);
    }

    fn strip_gauge_moment(&self, side: usize, k: usize) -> f64 {
        let cell = &self.strip_gauge_moments[side];
        let moments = cell.get().unwrap_or_else(|| {
            let q = &self.loads[side].strips;
            let gauges = &self.basis.sides[side].gauges;
            let moments = std::array::from_fn(|g| {
                gauges.get(g).map_or(0.0, |s| s.per_strip.iter().zip(q).map(|(c, q)| c * q).sum())
            });
            cell.set(Some(moments));
            moments
        });
        moments[k]
    }

    /// The modal accelerations and applied resultants, recomputed if stale.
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
        let motion = self.q.iter().zip(&self.q_dot).zip(&self.force.modal);
        for ((a, [damping, stiffness]), ((x, v), f)) in now.accel.iter_mut().zip(&self.terms).zip(motion) {
            *a = f - damping * v - stiffness * x;
        }
        for t in &self.periodic {
            for (n, a) in now.accel[..self.q.len()].iter_mut().enumerate() {
                *a += t.modal_force(n);
            }
        }
        // A family of one plane (each, where nothing is offset) by its one side, known.
        match self.loads.len() {
            1 => self.refresh_side(0, now),
            sides => (0..sides).for_each(|side| self.refresh_side(side, now)),
        }
    }

    /// Side `side`'s applied loads, tip acceleration and root loads, now.
    #[inline(always)]
    fn refresh_side(&self, side: usize, now: &mut Now) {
        let out = &mut now.sides[side];
        out.periodic = SideLoad::default();
        self.periodic.iter().for_each(|t| t.add_to(side, &mut out.periodic));
        out.applied = out.periodic.applied(&self.loads[side], self.strip_resultant[side], self.basis.length);
        (out.tip_acceleration, out.root) = self.inertia_balance(side, out.applied, &now.accel);
    }

    /// Moves the periodic loads' phasors to `time`.
    #[inline]
    pub fn update_phasors(&mut self, time: f64) {
        if self.turning {
            self.turn_phasors(time);
        }
    }

    #[inline(never)]
    fn turn_phasors(&mut self, time: f64) {
        self.periodic.iter_mut().for_each(|t| t.turn(time));
        self.stale.set(true);
    }

    fn step_cache(&mut self, h: f64) {
        if self.cache.h == h {
            return;
        }
        let (modes, cache) = (&self.basis.modes, &mut self.cache);
        cache.modes.clear();
        cache.modes.extend(modes.iter().map(|m| ModeStep::from(m.oscillator.coefficients(h))));
        cache.h = h;
    }

    /// Advances the modes by `h` > 0 exactly: inputs held (or ramped at
    /// their rates) over the step, the periodic loads (eq. (2), the tail
    /// rotor, a load file) integrated in closed form. The caller moves the
    /// clock, then the phasors. False if the state (or a ramped load) overflowed.
    #[inline]
    pub fn step(&mut self, h: f64) -> bool {
        self.idle || self.step_moving(h)
    }

    /// [`Family::step`] of a family that is not idle: kept apart so that an
    /// idle family's step costs one test where it is called.
    #[inline(never)]
    fn step_moving(&mut self, h: f64) -> bool {
        self.step_cache(h);
        let cache = &self.cache;
        let inputs = cache.modes.iter().zip(&self.force.modal).zip(&self.force_rate.modal).zip(&self.mean);
        // 0·y is ±0 for a finite y and NaN otherwise: one sum of them tells
        // whether the whole state stayed finite, at no branch per mode.
        let mut probe = [0.0; 2];
        let states = self.q.iter_mut().zip(self.q_dot.iter_mut());
        if !self.turning {
            for ((((c, &f), &f_rate), &mean), (x, v)) in inputs.zip(states) {
                [*x, *v] = c.advance(*x, *v, f + mean, f_rate);
                probe = [probe[0] + 0.0 * *x, probe[1] + 0.0 * *v];
            }
        } else {
            for ((((c, &f), &f_rate), &mean), (x, v)) in inputs.zip(states) {
                [*x, *v] = c.advance(*x, *v, f + mean, f_rate);
            }
            for t in self.periodic.iter_mut() {
                t.step(h, self.basis.modes.iter().map(|m| m.oscillator), &mut self.q, &mut self.q_dot);
            }
            for (x, v) in self.q.iter().zip(&self.q_dot) {
                probe = [probe[0] + 0.0 * x, probe[1] + 0.0 * v];
            }
        }
        let mut finite = probe[0] + probe[1] == 0.0;
        if self.ramping {
            // Project the advanced loads afresh rather than accumulate
            // modal forces: the state alone then determines them.
            for side in 0..self.loads.len() {
                let loads = self.loads[side].advanced(&self.rates[side], h);
                finite &= loads.is_finite();
                self.set_loads(side, &loads);
            }
        }
        self.stale.set(true);
        finite
    }

    /// The family as its own time derivative: state (q̇, q̈), the loads'
    /// rates as loads (held rates: their own rates are zero), the periodic
    /// loads' phasors differentiated. Every output is linear in the state, the
    /// loads and the periodic forcing, so each output read of it is that output's
    /// exact time derivative now; applied twice, the second derivative.
    pub fn derivative(&self) -> Family {
        let mut d = self.clone();
        d.q = self.q_dot.clone();
        d.q_dot = self.now().accel[..self.basis.modes.len()].to_vec();
        d.loads = self.rates.clone();
        d.rates = vec![Loads::default(); self.rates.len()];
        d.force = self.force_rate.clone();
        d.force_rate = ModalLoad::new(self.basis.modes.len());
        d.ramping = false;
        d.periodic.iter_mut().for_each(Turning::differentiate);
        (0..d.loads.len()).for_each(|side| d.update_strip_resultant(side));
        d.stale.set(true);
        d
    }

    /// The family's linear part at a perturbation: each side's state
    /// `delta.q`, `delta.q_dot` and loads `delta.loads`, the periodic forcing
    /// (which depends on time alone) removed. Its outputs are the exact
    /// directional derivatives of the outputs along that perturbation: the
    /// model is linear in its state and loads.
    pub fn linear_part(&self, delta: Vec<FamilyState>) -> Family {
        let mut d = self.clone();
        let rest = delta.iter().map(|s| FamilyState { rates: Loads::default(), ..s.clone() }).collect();
        d.force_rate = ModalLoad::new(self.basis.modes.len());
        d.rates = vec![Loads::default(); self.rates.len()];
        d.set_state(rest, 0.0).expect("a perturbation of this family's own shape");
        d.periodic.iter_mut().for_each(Turning::silence);
        d.ramping = false;
        d.stale.set(true);
        d
    }

    /// q̈ of mode `n` of the family from the equation of motion, now.
    pub fn modal_acceleration(&self, n: usize) -> f64 {
        self.now().accel[n]
    }

    /// Σ_n c_n · s_n over the modes, c_n a weight of mode n's component on `side`.
    #[inline]
    fn modal_sum(&self, side: usize, weight: impl Fn(&Component) -> f64, signal: impl Fn(usize) -> f64) -> f64 {
        // A float sum starts from −0, and a negative weight times q = 0 is −0 too:
        // adding +0 turns an unloaded boom's −0 into 0 and changes nothing else.
        self.basis.components[side].iter().enumerate().map(|(n, c)| weight(c) * signal(n)).sum::<f64>() + 0.0
    }

    /// Tip deflection of side `side` (twist in torsion), relative to the moving root [m, rad].
    #[inline]
    pub fn tip_deflection(&self, side: usize) -> f64 {
        self.modal_sum(side, |c| c.tip, |n| self.q[n])
    }

    /// Tip velocity [m/s, rad/s].
    #[inline]
    pub fn tip_velocity(&self, side: usize) -> f64 {
        self.modal_sum(side, |c| c.tip, |n| self.q_dot[n])
    }

    /// Tip acceleration [m/s², rad/s²].
    #[inline]
    pub fn tip_acceleration(&self, side: usize) -> f64 {
        self.now().sides[side].tip_acceleration
    }

    /// Deflection at any x ∈ [0, L] [m, rad].
    pub fn deflection(&self, side: usize, x: f64) -> f64 {
        let xi = x / self.basis.length;
        self.modal_sum(side, |c| c.shape.value(xi), |n| self.q[n])
    }

    /// Deflection at the centre of strip i (0-based).
    #[inline]
    pub fn strip_deflection(&self, side: usize, i: usize) -> f64 {
        self.modal_sum(side, |c| c.at_strips[i], |n| self.q[n])
    }

    /// Velocity at the centre of strip i (0-based), Σ φ_n(x_i) q̇_n.
    #[inline]
    pub fn strip_velocity(&self, side: usize, i: usize) -> f64 {
        self.modal_sum(side, |c| c.at_strips[i], |n| self.q_dot[n])
    }

    /// Root loads by force summation: the applied loads minus the inertia
    /// loads, exact in the static limit for any mode count.
    #[inline]
    pub fn root_loads(&self, side: usize) -> RootLoads {
        self.now().sides[side].root
    }

    /// Bending moment [N·m] at gauge `k` by force summation over what lies
    /// outboard of it: applied loads minus inertia loads, masses included.
    pub fn gauge_moment(&self, side: usize, k: usize) -> f64 {
        let now = self.now();
        let g = &self.basis.sides[side].gauges[k];
        let mut applied = now.sides[side].periodic.gauge_moment(g, &self.loads[side]);
        for m in self.periodic.iter().filter_map(|t| t.gauge_moment(side, k)) {
            applied += m;
        }
        self.gauge_balance(side, k, applied + self.strip_gauge_moment(side, k), &now.accel)
    }

    /// Bottom-fibre strain at gauge `k`, (D/2) M/EI there [1].
    pub fn gauge_strain(&self, side: usize, k: usize) -> f64 {
        self.gauge_moment(side, k) * self.basis.sides[side].gauges[k].strain_per_moment
    }

    fn gauge_balance(&self, side: usize, k: usize, applied: f64, accel: &[f64]) -> f64 {
        let arm: f64 = self.basis.components[side].iter().zip(accel).map(|(c, a)| c.gauge_arm[k] * a).sum();
        let b = &self.basis;
        let [a_z, alpha] = self.loads[side].root_motion;
        let [first, second] = b.sides[side].gauges[k].rigid;
        let mut moment = applied - b.mass_per_length * b.length * b.length * arm - first * a_z - second * alpha;
        for c in b.cross.iter().filter(|c| c.gauge == Some(k) && c.output == side) {
            moment -= c.value * self.loads[c.input].root_motion[usize::from(c.rotation)];
        }
        moment
    }

    /// Tip acceleration and root loads of side `side` from its applied
    /// (force, moment) and the modal accelerations: one pass, the root loads
    /// by force summation.
    #[inline(always)]
    fn inertia_balance(&self, side: usize, (force, moment): (f64, f64), accel: &[f64]) -> (f64, RootLoads) {
        let (mut tip, mut area, mut arm) = (0.0, 0.0, 0.0);
        let b = &self.basis;
        let (components, s) = (&b.components[side], &b.sides[side]);
        for (c, a) in components.iter().zip(accel) {
            tip += c.tip * a;
            area += c.area * a;
            arm += c.moment_arm * a;
        }
        let inertia = b.mass_per_length * b.length;
        let mut moment = moment - inertia * b.length * arm;
        let mut shear = force - inertia * area;
        let [a_z, alpha] = self.loads[side].root_motion;
        if a_z != 0.0 || alpha != 0.0 {
            // The rigid-body inertia of the moving root's boom.
            let [mass, first, second] = s.rigid;
            shear -= mass * a_z + first * alpha;
            moment -= first * a_z + second * alpha;
        }
        if !b.cross.is_empty() {
            for c in b.cross.iter().filter(|c| c.gauge.is_none() && c.output == side) {
                let load = c.value * self.loads[c.input].root_motion[usize::from(c.rotation)];
                if c.moment {
                    moment -= load;
                } else {
                    shear -= load;
                }
            }
        }
        let strain = moment * s.stress_per_load;
        (tip, RootLoads { shear, moment, strain })
    }

    /// Root moment from the mode shapes' curvature, EI w''(0) (bending):
    /// converges slowly with the mode count; kept to compare against force summation.
    pub fn curvature_root_moment(&self, side: usize, rigidity: f64) -> f64 {
        let l = self.basis.length;
        rigidity / (l * l) * self.modal_sum(side, |c| c.shape.curvature(0.0), |n| self.q[n])
    }

    /// Mechanical energy ½ m_ref L Σ (q̇² + ω² q²) [J] (modes normalised to m_ref L).
    pub fn energy(&self) -> f64 {
        let b = &self.basis;
        let sum = |f: &dyn Fn(usize) -> f64| b.modes.iter().enumerate().map(|(n, _)| f(n)).sum::<f64>() + 0.0;
        let potential = sum(&|n| b.modes[n].oscillator.omega.powi(2) * self.q[n].powi(2));
        0.5 * b.mass_per_length * b.length * (potential + sum(&|n| self.q_dot[n].powi(2)))
    }
}
