//! The Model Exchange rows: the continuous states and their derivatives.

use super::*;

/// Model Exchange: the modal states beyond the vertical q[n] outputs, and
/// the derivatives of all of them. Appended, like the others.
pub(super) fn model_exchange(b: &mut Builder) {
    let name = |i: usize| state_name(i);
    for i in MAX_MODES..6 * MAX_MODES {
        let unit = state_unit(i);
        let doc = format!("Continuous state (Model Exchange): {}", state_meaning(i));
        let v = b.push(name(i), Kind::Real, Role::State(i), doc);
        v.unit = Some(unit);
        // a static or periodic start puts the modes where the loads hold them
        v.depends = Depends::Loads(single(plane_of_state(i)));
    }
    for i in 0..6 * MAX_MODES {
        let state_name = name(i);
        let state = b.0.iter().find(|v| v.name == state_name).map(|v| v.vr);
        let doc = format!("Time derivative of {}", name(i));
        let plane = plane_of_state(i);
        let v = b.push(format!("der({})", name(i)), Kind::Real, Role::Derivative(i), doc);
        v.unit = Some(derivative_unit(i));
        v.derivative_of = state;
        v.depends = Depends::Loads(single(plane));
    }
}

/// The family whose mode state i belongs to.
pub fn plane_of_state(i: usize) -> Plane {
    Plane::ALL[i / (2 * MAX_MODES)]
}

/// Whether state i is a rate (q̇) rather than a coordinate.
pub fn velocity(i: usize) -> bool {
    (i / MAX_MODES) % 2 == 1
}

pub(super) fn single(plane: Plane) -> &'static [Plane] {
    match plane {
        Plane::Vertical => &[Plane::Vertical],
        Plane::Lateral => &[Plane::Lateral],
        Plane::Torsion => &[Plane::Torsion],
    }
}

/// The variable name of state i: q[n], q_dot[n], q_lat[n], q_lat_dot[n], q_tor[n], q_tor_dot[n].
pub fn state_name(i: usize) -> String {
    let (family, velocity, n) = (i / (2 * MAX_MODES), (i / MAX_MODES) % 2 == 1, i % MAX_MODES + 1);
    let stem = ["q", "q_lat", "q_tor"][family];
    if velocity {
        format!("{stem}_dot[{n}]")
    } else {
        format!("{stem}[{n}]")
    }
}

pub(super) fn state_meaning(i: usize) -> String {
    let family = ["vertical", "lateral", "torsion"][i / (2 * MAX_MODES)];
    let what = if (i / MAX_MODES) % 2 == 1 { "rate of the modal coordinate" } else { "modal coordinate" };
    format!("{what} of {family} mode {} (0 beyond the modes kept)", i % MAX_MODES + 1)
}

pub(super) fn state_unit(i: usize) -> &'static str {
    let torsion = i >= 4 * MAX_MODES;
    match ((i / MAX_MODES) % 2 == 1, torsion) {
        (false, false) => "m",
        (true, false) => "m/s",
        (false, true) => "rad",
        (true, true) => "rad/s",
    }
}

pub(super) fn derivative_unit(i: usize) -> &'static str {
    let torsion = i >= 4 * MAX_MODES;
    match ((i / MAX_MODES) % 2 == 1, torsion) {
        (false, false) => "m/s",
        (true, false) => "m/s2",
        (false, true) => "rad/s",
        (true, true) => "rad/s2",
    }
}
