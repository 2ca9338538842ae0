//! A boom in motion: the clock shared by its three families of modes —
//! vertical bending, lateral bending, torsion — which step together.

use crate::error::ParamError;
use crate::physics::boom::{Boom, BoomConfig, Start, MAX_MODES};
pub use crate::physics::family::{DriveShape, Family, FamilyState, RootLoads, RotorDrive};
use crate::physics::load::Loads;
use crate::physics::structure::Plane;
use serde::{Deserialize, Serialize};

/// Continuous states of the Model Exchange interface: (q, q̇) × MAX_MODES × 3 families.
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
    /// Vertical, lateral, torsion: the order of [`Plane::ALL`].
    families: [Family; 3],
}

impl Simulation {
    /// A boom at rest at t = 0 with no external load.
    pub fn new(config: BoomConfig) -> Result<Simulation, ParamError> {
        let boom = Boom::new(config)?;
        let families = Plane::ALL.map(|plane| Family::new(boom.basis(plane).clone(), boom.drive(plane), 0.0));
        Ok(Simulation { boom, time: 0.0, time_carry: 0.0, families })
    }

    pub fn boom(&self) -> &Boom {
        &self.boom
    }

    pub fn time(&self) -> f64 {
        self.time
    }

    pub fn family(&self, plane: Plane) -> &Family {
        &self.families[plane as usize]
    }

    pub fn family_mut(&mut self, plane: Plane) -> &mut Family {
        &mut self.families[plane as usize]
    }

    /// The vertical family: the paper's plane.
    pub fn vertical(&self) -> &Family {
        self.family(Plane::Vertical)
    }

    pub fn vertical_mut(&mut self) -> &mut Family {
        self.family_mut(Plane::Vertical)
    }

    /// Whether any family's loads ramp (first-order hold over the next step).
    pub fn is_ramping(&self) -> bool {
        self.families.iter().any(Family::is_ramping)
    }

    pub fn state(&self) -> BoomState {
        let [v, l, t] = &self.families;
        BoomState {
            time: self.time,
            time_carry: self.time_carry,
            vertical: v.state().clone(),
            lateral: l.state().clone(),
            torsion: t.state().clone(),
        }
    }

    /// Restores a state of this same boom (as taken by [`Simulation::state`]).
    pub fn set_state(&mut self, state: BoomState) -> Result<(), ParamError> {
        let mut next = self.families.clone();
        let states = [state.vertical, state.lateral, state.torsion];
        for (family, s) in next.iter_mut().zip(states) {
            family.set_state(s, state.time)?;
        }
        (self.families, self.time, self.time_carry) = (next, state.time, state.time_carry);
        Ok(())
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
        for plane in Plane::ALL {
            if let Err((mode, harmonic)) = self.family_mut(plane).start_steady(periodic) {
                let (frequency, h) =
                    (self.boom.basis(plane).frequencies()[mode], &self.family(plane).drive().harmonics[harmonic]);
                let rotor = if plane == Plane::Vertical { "main rotor's" } else { "tail rotor's" };
                let why = format!(
                    "no steady periodic response exists: {} mode {} ({frequency:.3} Hz) is undamped and exactly at harmonic {} \
                     of the {rotor} blade passage ({:.3} Hz); set zeta > 0, or start at rest (1) or static (2)",
                    plane.name(),
                    mode + 1,
                    h.order,
                    h.frequency / (2.0 * std::f64::consts::PI),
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
    /// [`Simulation::modal_states`]) and of each family's loads (see
    /// [`Family::linear_part`]): outputs and state derivatives read of it
    /// are the exact directional derivatives along the perturbation.
    pub fn linear_part(&self, dx: &[f64; STATES], loads: &[Loads; 3]) -> Simulation {
        let mut d = self.clone();
        for ((family, chunk), delta) in d.families.iter_mut().zip(dx.chunks(2 * MAX_MODES)).zip(loads) {
            let n = family.state().q.len();
            let (q, q_dot) = chunk.split_at(MAX_MODES);
            let state =
                FamilyState { q: q[..n].to_vec(), q_dot: q_dot[..n].to_vec(), loads: *delta, ..Default::default() };
            *family = family.linear_part(state);
        }
        d
    }

    /// The continuous states a master integrates (Model Exchange): q then q̇
    /// of each family, vertical, lateral, torsion, MAX_MODES of each; the
    /// entries of modes not kept stay 0.
    pub fn modal_states(&self, x: &mut [f64; STATES]) {
        x.fill(0.0);
        for (family, chunk) in self.families.iter().zip(x.chunks_mut(2 * MAX_MODES)) {
            let (q, q_dot) = chunk.split_at_mut(MAX_MODES);
            let s = family.state();
            q[..s.q.len()].copy_from_slice(&s.q);
            q_dot[..s.q_dot.len()].copy_from_slice(&s.q_dot);
        }
    }

    pub fn set_modal_states(&mut self, x: &[f64; STATES]) {
        for (family, chunk) in self.families.iter_mut().zip(x.chunks(2 * MAX_MODES)) {
            let (q, q_dot) = chunk.split_at(MAX_MODES);
            family.set_motion(q, q_dot);
        }
    }

    /// d/dt of [`Simulation::modal_states`]: (q̇, q̈) of each family.
    pub fn state_derivatives(&self, dx: &mut [f64; STATES]) {
        dx.fill(0.0);
        for (family, chunk) in self.families.iter().zip(dx.chunks_mut(2 * MAX_MODES)) {
            let (dq, dq_dot) = chunk.split_at_mut(MAX_MODES);
            let s = family.state();
            dq[..s.q_dot.len()].copy_from_slice(&s.q_dot);
            for (n, a) in dq_dot.iter_mut().take(s.q.len()).enumerate() {
                *a = family.modal_acceleration(n);
            }
        }
    }

    /// Advances every family by `h` > 0 exactly (an idle one costs nothing).
    /// False if the state overflowed (parameters or inputs out of range).
    #[inline]
    pub fn step(&mut self, h: f64) -> bool {
        let [vertical, lateral, torsion] = &mut self.families;
        // `&` rather than `&&`: every family steps.
        let finite = vertical.step(h) & lateral.step(h) & torsion.step(h);
        // Compensated (Kahan) sum: the rotor phase N Ω t must not drift
        // with the rounding of thousands of step sizes.
        let increment = h - self.time_carry;
        let time = self.time + increment;
        self.time_carry = (time - self.time) - increment;
        self.time = time;
        self.families.iter_mut().for_each(|f| f.update_phasors(time));
        finite
    }
}
