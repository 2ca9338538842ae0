//! A boom in motion: the clock shared by its families of modes — a family
//! per plane (vertical bending, lateral bending, torsion), or planes that
//! offset masses couple in one — which step together; and the boom seen in
//! each plane.

use crate::error::ParamError;
use crate::physics::basis::{Basis, Side};
use crate::physics::boom::{Boom, BoomConfig, Start, MAX_MODES};
pub use crate::physics::family::{Family, FamilyState, RootLoads};
use crate::physics::load::Loads;
use crate::physics::load::STRIPS;
use crate::physics::structure::Plane;
use serde::{Deserialize, Serialize};
use std::sync::Arc;

/// Continuous states of the Model Exchange interface: (q, q̇) × MAX_MODES × 3 planes.
pub const STATES: usize = 6 * MAX_MODES;

/// Everything that changes in time: a plain value, snapshot with serde.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct BoomState {
    /// Time [s]; also the rotor's azimuth clock (ψ = Ω t).
    pub time: f64,
    /// Rounding carried by the compensated sum of the step sizes that made
    /// `time`: part of the state, so that a restored run repeats bit for bit.
    pub time_carry: f64,
    pub vertical: FamilyState,
    pub lateral: FamilyState,
    pub torsion: FamilyState,
}

/// The simulated boom.
#[derive(Clone, Debug)]
pub struct Simulation {
    boom: Boom,
    time: f64,
    time_carry: f64,
    /// One per family of the boom's modal bases, in their order, then
    /// empty ones: three slots, so that the step visits each without a loop.
    families: [Family; 3],
    /// Where each plane is: its family and side ([`Plane::ALL`] order).
    places: [(usize, usize); 3],
    /// Whether any family has a periodic load, turning with time.
    turning: bool,
}

/// The boom seen in one plane: its outputs there.
#[derive(Clone, Copy)]
pub struct PlaneView<'a> {
    family: &'a Family,
    side: usize,
}

/// The boom's loads and motion in one plane, to set.
pub struct PlaneViewMut<'a> {
    family: &'a mut Family,
    side: usize,
}

impl Simulation {
    /// A boom at rest at t = 0 with no external load.
    pub fn new(config: BoomConfig) -> Result<Simulation, ParamError> {
        let boom = Boom::new(config)?;
        let families = std::array::from_fn(|f| match boom.families.get(f) {
            Some(basis) => Family::new(basis.clone(), boom.periodic_loads(f), 0.0),
            None => Family::empty(),
        });
        let places = Plane::ALL.map(|p| boom.place(p));
        debug_assert_eq!(places[Plane::Vertical as usize], (0, 0), "the vertical plane leads the first family");
        let turning = families.iter().any(Family::is_turning);
        Ok(Simulation { families, places, turning, boom, time: 0.0, time_carry: 0.0 })
    }

    pub fn boom(&self) -> &Boom {
        &self.boom
    }

    pub fn time(&self) -> f64 {
        self.time
    }

    /// The boom in `plane`.
    #[inline]
    pub fn plane(&self, plane: Plane) -> PlaneView<'_> {
        // The vertical plane leads the first family (families come in the
        // order of their first planes): known without a look-up.
        let (f, side) = if plane == Plane::Vertical { (0, 0) } else { self.places[plane as usize] };
        PlaneView { family: &self.families[f], side }
    }

    #[inline]
    pub fn plane_mut(&mut self, plane: Plane) -> PlaneViewMut<'_> {
        let (f, side) = if plane == Plane::Vertical { (0, 0) } else { self.places[plane as usize] };
        PlaneViewMut { family: &mut self.families[f], side }
    }

    /// The vertical plane: the paper's.
    #[inline]
    pub fn vertical(&self) -> PlaneView<'_> {
        self.plane(Plane::Vertical)
    }

    pub fn vertical_mut(&mut self) -> PlaneViewMut<'_> {
        self.plane_mut(Plane::Vertical)
    }

    /// Whether any family's loads ramp (first-order hold over the next step).
    pub fn is_ramping(&self) -> bool {
        self.families.iter().any(Family::is_ramping)
    }

    pub fn state(&self) -> BoomState {
        let [vertical, lateral, torsion] = Plane::ALL.map(|p| self.plane(p).state());
        BoomState { time: self.time, time_carry: self.time_carry, vertical, lateral, torsion }
    }

    /// Restores a state of this same boom (as taken by [`Simulation::state`]).
    pub fn set_state(&mut self, state: BoomState) -> Result<(), ParamError> {
        let mut next = self.families.clone();
        let mut planes = [state.vertical, state.lateral, state.torsion].map(Some);
        for (f, family) in next.iter_mut().enumerate() {
            let sides = self.sides_of(f).map(|p| planes[p as usize].take().expect("a plane is in one family"));
            family.set_state(sides.collect(), state.time)?;
        }
        (self.families, self.time, self.time_carry) = (next, state.time, state.time_carry);
        Ok(())
    }

    /// The planes of family `f`, side by side.
    fn sides_of(&self, f: usize) -> impl Iterator<Item = Plane> + '_ {
        self.boom.families.get(f).into_iter().flat_map(|b| b.sides.iter().map(|s| s.plane))
    }

    /// Puts every family where `config.start` says a run starts, under the
    /// loads it holds now, at the time now (at rest: nothing to do). Refused
    /// for a periodic start at an exact undamped resonance, naming the mode
    /// and the harmonic.
    pub fn apply_start(&mut self) -> Result<(), ParamError> {
        let periodic = match self.boom.config.start {
            Start::Rest => return Ok(()),
            Start::Static => false,
            Start::Periodic => true,
        };
        for f in 0..self.families.len() {
            if let Err((mode, load, harmonic)) = self.families[f].start_steady(periodic) {
                let basis = &self.boom.families[f];
                let m = &basis.modes[mode];
                let number = basis.modes[..mode].iter().filter(|o| o.plane == m.plane).count() + 1;
                let load = self.families[f].periodic_loads().nth(load).expect("the load start_steady names");
                let why = format!(
                    "no steady periodic response exists: {} mode {number} ({:.3} Hz) is undamped and exactly at harmonic {harmonic} \
                     of {} ({:.3} Hz); set zeta > 0, or start at rest (1) or static (2)",
                    m.plane.name(),
                    m.oscillator.omega / (2.0 * std::f64::consts::PI),
                    load.name,
                    load.frequencies[harmonic] / (2.0 * std::f64::consts::PI),
                );
                return Err(ParamError::new("initialState", 3.0, why));
            }
        }
        Ok(())
    }

    /// Moves the clock to `time` (e.g. the master's communication point),
    /// the state unchanged.
    pub fn set_time(&mut self, time: f64) {
        if time != self.time {
            self.time = time;
            self.time_carry = 0.0;
            self.families.iter_mut().for_each(|f| f.update_phasors(time));
        }
    }

    /// The same boom with a new configuration of the same modes (damping,
    /// loads), continuing from the current state.
    pub fn reconfigure(&mut self, config: BoomConfig) -> Result<(), ParamError> {
        let mut next = Simulation::new(config)?;
        next.set_state(self.state())?;
        *self = next;
        Ok(())
    }

    /// The boom as its `order`-th time derivative (see [`Family::derivative`]):
    /// its outputs are the outputs' exact time derivatives now.
    pub fn derivative(&self, order: u32) -> Simulation {
        let mut d = self.clone();
        for _ in 0..order {
            d.families = d.families.each_ref().map(Family::derivative);
        }
        d
    }

    /// The boom's linear part at a perturbation of the states (as in
    /// [`Simulation::modal_states`]) and of each plane's loads (see
    /// [`Family::linear_part`]): outputs and state derivatives read of it
    /// are the exact directional derivatives along the perturbation.
    pub fn linear_part(&self, dx: &[f64; STATES], loads: &[Loads; 3]) -> Simulation {
        let mut d = self.clone();
        for (f, family) in d.families.iter_mut().enumerate() {
            let sides = self.sides_of(f).enumerate().map(|(side, plane)| {
                let n = self.families[f].basis().counted_in(side).len();
                let (q, q_dot) = dx[plane as usize * 2 * MAX_MODES..][..2 * MAX_MODES].split_at(MAX_MODES);
                FamilyState {
                    q: q[..n].to_vec(),
                    q_dot: q_dot[..n].to_vec(),
                    loads: loads[plane as usize],
                    ..Default::default()
                }
            });
            *family = family.linear_part(sides.collect());
        }
        d
    }

    /// The continuous states a master integrates (Model Exchange): q then q̇
    /// of each plane's modes, vertical, lateral, torsion, MAX_MODES of each;
    /// the entries of modes not kept stay 0.
    pub fn modal_states(&self, x: &mut [f64; STATES]) {
        x.fill(0.0);
        for (plane, chunk) in Plane::ALL.into_iter().zip(x.chunks_mut(2 * MAX_MODES)) {
            let (q, q_dot) = chunk.split_at_mut(MAX_MODES);
            let (f, side) = self.places[plane as usize];
            let (x, v) = self.families[f].motion(side);
            q[..x.len()].copy_from_slice(x);
            q_dot[..v.len()].copy_from_slice(v);
        }
    }

    pub fn set_modal_states(&mut self, x: &[f64; STATES]) {
        for (plane, chunk) in Plane::ALL.into_iter().zip(x.chunks(2 * MAX_MODES)) {
            let (q, q_dot) = chunk.split_at(MAX_MODES);
            let (f, side) = self.places[plane as usize];
            self.families[f].set_motion(side, q, q_dot);
        }
    }

    /// d/dt of [`Simulation::modal_states`]: (q̇, q̈) of each plane's modes.
    pub fn state_derivatives(&self, dx: &mut [f64; STATES]) {
        dx.fill(0.0);
        for (plane, chunk) in Plane::ALL.into_iter().zip(dx.chunks_mut(2 * MAX_MODES)) {
            let (dq, dq_dot) = chunk.split_at_mut(MAX_MODES);
            let (f, side) = self.places[plane as usize];
            let family = &self.families[f];
            let (_, v) = family.motion(side);
            dq[..v.len()].copy_from_slice(v);
            for (a, n) in dq_dot.iter_mut().zip(family.basis().counted_in(side)) {
                *a = family.modal_acceleration(n);
            }
        }
    }

    /// Advances every family by `h` > 0 exactly (an idle one costs nothing).
    /// False if the state overflowed (parameters or inputs out of range).
    #[inline]
    pub fn step(&mut self, h: f64) -> bool {
        // `&` rather than `&&`: every family steps.
        let [a, b, c] = &mut self.families;
        let finite = a.step(h) & b.step(h) & c.step(h);
        // Compensated (Kahan) sum: the rotor phase N Ω t must not drift
        // with the rounding of thousands of step sizes.
        let increment = h - self.time_carry;
        let time = self.time + increment;
        self.time_carry = (time - self.time) - increment;
        self.time = time;
        if self.turning {
            let [a, b, c] = &mut self.families;
            a.update_phasors(time);
            b.update_phasors(time);
            c.update_phasors(time);
        }
        finite
    }
}

impl<'a> PlaneView<'a> {
    /// The family carrying this plane.
    #[inline]
    pub fn family(&self) -> &'a Family {
        self.family
    }

    #[inline]
    pub fn basis(&self) -> &'a Arc<Basis> {
        self.family.basis()
    }

    /// What this plane's outputs read beyond the modes.
    #[inline]
    pub fn side(&self) -> &'a Side {
        &self.family.basis().sides[self.side]
    }

    /// This plane's modes' coordinates and rates, its loads and their rates.
    #[inline]
    pub fn state(&self) -> FamilyState {
        self.family.state(self.side)
    }

    #[inline]
    pub fn loads(&self) -> &'a Loads {
        self.family.loads(self.side)
    }

    /// The coordinate of this plane's mode n (0-based), 0 for a mode not kept.
    #[inline(always)]
    pub fn coordinate(&self, n: usize) -> f64 {
        self.family.coordinate(self.side, n)
    }

    /// Tip deflection (twist in torsion), relative to the moving root [m, rad].
    #[inline]
    pub fn tip_deflection(&self) -> f64 {
        self.family.tip_deflection(self.side)
    }

    #[inline]
    pub fn tip_velocity(&self) -> f64 {
        self.family.tip_velocity(self.side)
    }

    #[inline]
    pub fn tip_acceleration(&self) -> f64 {
        self.family.tip_acceleration(self.side)
    }

    /// Deflection at any x ∈ [0, L] [m, rad].
    #[inline]
    pub fn deflection(&self, x: f64) -> f64 {
        self.family.deflection(self.side, x)
    }

    /// Deflection at the centre of strip i (0-based).
    #[inline]
    pub fn strip_deflection(&self, i: usize) -> f64 {
        self.family.strip_deflection(self.side, i)
    }

    /// Velocity at the centre of strip i (0-based): what an aerodynamic model
    /// of the strips sees of the boom's motion.
    #[inline]
    pub fn strip_velocity(&self, i: usize) -> f64 {
        self.family.strip_velocity(self.side, i)
    }

    /// Deflections at all strip centres.
    #[inline]
    pub fn strip_deflections(&self) -> [f64; STRIPS] {
        std::array::from_fn(|i| self.strip_deflection(i))
    }

    /// Root loads by force summation (in torsion the shear is the torque).
    #[inline]
    pub fn root_loads(&self) -> RootLoads {
        self.family.root_loads(self.side)
    }

    /// Bending moment at gauge `k` by force summation [N·m].
    #[inline]
    pub fn gauge_moment(&self, k: usize) -> f64 {
        self.family.gauge_moment(self.side, k)
    }

    /// Bottom-fibre strain at gauge `k` [1].
    #[inline]
    pub fn gauge_strain(&self, k: usize) -> f64 {
        self.family.gauge_strain(self.side, k)
    }

    /// Root moment from the mode shapes' curvature, EI w″(0).
    #[inline]
    pub fn curvature_root_moment(&self, rigidity: f64) -> f64 {
        self.family.curvature_root_moment(self.side, rigidity)
    }

    /// Mechanical energy of the family carrying this plane [J].
    #[inline]
    pub fn energy(&self) -> f64 {
        self.family.energy()
    }
}

impl PlaneViewMut<'_> {
    /// Holds `loads` in this plane from now on (rates stay as they are).
    #[inline]
    pub fn set_loads(&mut self, loads: &Loads) {
        self.family.set_loads(self.side, loads);
    }

    /// Holds a new total force and tip force, strip loads unchanged.
    #[inline]
    pub fn set_point_loads(&mut self, total: f64, tip: f64) {
        self.family.set_point_loads(self.side, total, tip);
    }

    /// Holds new point loads and root motion, strip loads unchanged.
    #[inline]
    pub fn set_point_loads_and_root_motion(&mut self, total: f64, tip: f64, motion: [f64; 2]) {
        self.family.set_point_loads_and_root_motion(self.side, total, tip, motion);
    }

    /// Rates of this plane's loads over the coming steps (first-order hold).
    #[inline]
    pub fn set_load_rates(&mut self, rates: &Loads) {
        self.family.set_load_rates(self.side, rates);
    }

    /// Initial coordinates and rates of this plane's modes; missing entries are zero.
    #[inline]
    pub fn set_initial_modes(&mut self, q: &[f64], q_dot: &[f64]) {
        self.family.set_initial_modes(self.side, q, q_dot);
    }

    /// This plane's loads now.
    #[inline]
    pub fn loads(&self) -> Loads {
        *self.family.loads(self.side)
    }
}
