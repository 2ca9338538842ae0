//! RotorLoad's table: eq. (2) on the boom as outputs, and the tail rotor.

use super::paper::{boom_length, load_scale, rotor_parameters};
use super::*;

/// RotorLoad's variables: eq. (2) on the boom as outputs.
pub(in crate::fmi) fn rotor_load() -> Vec<Variable> {
    let mut b = Builder(Vec::new());
    boom_length(&mut b);
    load_scale(&mut b);
    rotor_parameters(&mut b);
    let v = b.push(
        "F_z",
        Kind::Real,
        Role::Output(Output::RotorTotal),
        "Total vertical rotor load on the boom, q_inf S_F alpha1 g(t)",
    );
    v.unit = Some("N");
    v.depends = Depends::RotorLoad;
    for i in 0..STRIPS {
        let doc =
            format!("Rotor load per length averaged over strip {} of 20 (feeds TailBoom's q_z[{}])", i + 1, i + 1);
        let v = b.push(format!("q_z[{}]", i + 1), Kind::Real, Role::Output(Output::RotorStrip(i)), doc);
        v.unit = Some("N/m");
        v.depends = Depends::RotorLoad;
    }
    tail_rotor_parameters(&mut b);
    tail_rotor_outputs(&mut b);
    time(&mut b);
    b.0
}

/// The tail rotor's parameters, in RotorLoad and in TailBoom.
pub(super) fn tail_rotor_parameters(b: &mut Builder) {
    b.real_parameter(
        "tailRotor.thrust",
        Some("N"),
        2000.0,
        |c, v| Ok(c.tail_rotor.thrust = real(v)),
        "Mean tail-rotor thrust (+y): hover torque balance of the paper's class of helicopter",
    );
    b.real_parameter(
        "tailRotor.f",
        Some("Hz"),
        34.3,
        |c, v| Ok(c.tail_rotor.frequency = real(v)),
        "Tail-rotor frequency (5.7 times the main rotor's)",
    );
    b.parameter(
        "tailRotor.N",
        Value::Integer(2),
        |c, v| Ok(c.tail_rotor.blades = checked("tailRotor.N", v, 1..=16)?),
        "Number of tail-rotor blades (blade passage at N f)",
    )
    .range(1.0, 16.0);
    b.real_parameter(
        "tailRotor.a1",
        None,
        0.10,
        |c, v| Ok(c.tail_rotor.harmonics[0] = real(v)),
        "Vibratory thrust at the blade-passage frequency, relative to the mean",
    );
    b.real_parameter(
        "tailRotor.a2",
        None,
        0.03,
        |c, v| Ok(c.tail_rotor.harmonics[1] = real(v)),
        "Vibratory thrust at twice the blade-passage frequency, relative to the mean",
    );
    b.real_parameter(
        "tailRotor.phase",
        Some("rad"),
        0.0,
        |c, v| Ok(c.tail_rotor.phase = real(v)),
        "Phase of the blade passage at t = 0",
    );
    b.real_parameter(
        "tailRotor.height",
        Some("m"),
        1.2,
        |c, v| Ok(c.tail_rotor.height = real(v)),
        "Hub height above the boom axis: the thrust's arm about it",
    );
}

/// RotorLoad's tail-rotor outputs: the thrust and its torque on the tip.
fn tail_rotor_outputs(b: &mut Builder) {
    let v = b.push(
        "F_tip_y",
        Kind::Real,
        Role::Output(Output::TailThrust),
        "Tail-rotor thrust on the boom tip (+y), T0 (1 + a1 cos theta + a2 cos 2 theta) (feeds TailBoom's F_tip_y)",
    );
    v.unit = Some("N");
    v.depends = Depends::TailRotor;
    let v = b.push(
        "T_tip",
        Kind::Real,
        Role::Output(Output::TailTorque),
        "Torque of the thrust at the hub height about the boom axis, -height F_tip_y (feeds TailBoom's T_tip)",
    );
    v.unit = Some("N.m");
    v.depends = Depends::TailRotor;
}
