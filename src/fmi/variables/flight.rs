//! Where a run starts, and the tail rotor as a built-in load: appended
//! after `time`, so that no earlier value reference moves.

use super::rotor::tail_rotor_parameters;
use super::*;
use crate::physics::boom::Start;

pub(super) fn flight(b: &mut Builder) {
    b.parameter(
        "initialState",
        Value::Integer(1),
        |c, v| Ok(c.start = Start::from_code(integer(v))?),
        "Where the run starts: 1 at rest (the paper's start), 2 static equilibrium of the loads at the start \
         time (q = f/omega^2), 3 steady periodic response to the built-in rotor loads plus the static part of \
         the rest (no start-up transient)",
    )
    .range(1.0, 3.0);
    b.parameter(
        "tailRotor.enabled",
        Value::Boolean(false),
        |c, v| Ok(c.tail_rotor.enabled = boolean(v)),
        "Add the tail rotor's thrust at the tip (+y) and its torque -height*thrust about the boom axis, \
         integrated in closed form (RotorLoad's F_tip_y and T_tip, built in)",
    )
    .tunable();
    tail_rotor_parameters(b);
}
