//! The rows of lateral bending and torsion.

use super::*;

/// Lateral bending and torsion: their parameters, loads, motion of the
/// root, outputs and frequencies. Appended, like the real boom's.
pub(super) fn three_axes(b: &mut Builder) {
    b.real_parameter(
        "G",
        Some("Pa"),
        27e9,
        |c, v| Ok(c.geometry.shear = real(v)),
        "Shear modulus of the boom material",
    )
    .structure()
    .display("GPa");
    b.parameter(
        "nModesTorsion",
        Value::Integer(4),
        |c, v| Ok(c.torsion_modes = checked("nModesTorsion", v, 1..=MAX_MODES as i32)? as usize),
        "Number of torsion modes kept (1...10)",
    )
    .structure()
    .range(1.0, MAX_MODES as f64);
    for (n, set_polar) in (1..).zip(POLAR_SETTERS) {
        let doc = format!(
            "Polar inertia of mass {n} about the x axis through its own centre of gravity (it resists the twist); \
             the model adds its offset's parallel-axis terms"
        );
        b.real_parameter(&format!("mass[{n}].Jx"), Some("kg.m2"), 0.0, set_polar, &doc).structure().min = Some(0.0);
    }
    b.real_parameter(
        "root.complianceLat",
        Some("rad/(N.m)"),
        0.0,
        |c, v| Ok(c.structure.root_compliance_lat = real(v)),
        "Rotational flexibility of the root attachment in yaw, v'(0) = c M_lat(0); 0 = clamped",
    )
    .structure()
    .min = Some(0.0);
    b.real_parameter(
        "root.complianceTorsion",
        Some("rad/(N.m)"),
        0.0,
        |c, v| Ok(c.structure.root_compliance_torsion = real(v)),
        "Rotational flexibility of the root attachment in roll, phi(0) = c T(0); 0 = clamped",
    )
    .structure()
    .min = Some(0.0);
    lateral_and_torsion_inputs(b);
    lateral_outputs(b);
    torsion_outputs(b);
    b.output(
        "root.strain_max",
        "m/m",
        Some("µε"),
        Output::RootStrainMax,
        "Peak bending strain round the root section, sqrt(strain^2 + strain_lat^2)",
    );
    for k in 0..GAUGES {
        let doc = format!("Peak bending strain round the section at gauge {}", k + 1);
        b.output(format!("gauge[{}].strain_max", k + 1), "m/m", Some("µε"), Output::GaugeStrainMax(k), doc);
    }
    b.calculated(
        "GJ",
        Some("N.m2"),
        Derived::TorsionRigidity,
        Depends::TorsionRigidity,
        "Torsional rigidity G (pi/4) D^3 delta (Bredt; of the root section when tapered)",
    );
    for (plane, name, what) in [(Plane::Lateral, "f_lat", "lateral bending"), (Plane::Torsion, "f_tor", "torsion")] {
        for n in 0..MAX_MODES {
            let share = if plane == Plane::Lateral { "v" } else { "phi" };
            let doc = format!(
                "Natural frequency of {what} mode {}; with masses off the axis a mode counts here when its largest \
                 share of kinetic energy is in {share} (the initialisation log lists each mode's shares in w, v and phi)",
                n + 1
            );
            b.calculated(
                format!("{name}[{}]", n + 1),
                Some("Hz"),
                Derived::Frequency(plane, n),
                Depends::Frequencies(plane),
                doc,
            );
        }
    }
}

pub(super) fn lateral_and_torsion_inputs(b: &mut Builder) {
    let lat = Plane::Lateral;
    input(b, "F_y", "N", lat, Load::Total, "Total lateral load on the boom (+y), spread by loadShape");
    for i in 0..STRIPS {
        let doc = format!("Lateral load per length on strip {} of 20, x in [{}L/20, {}L/20]", i + 1, i, i + 1);
        input(b, format!("q_y[{}]", i + 1), "N/m", lat, Load::Strip(i), doc);
    }
    input(b, "F_tip_y", "N", lat, Load::Tip, "Lateral point force at the tip (+y): the tail rotor's thrust");
    input(b, "root.a_y", "m/s2", lat, Load::RootAcceleration, "Lateral acceleration of the root attachment (+y)");
    input(
        b,
        "root.alpha_lat",
        "rad/s2",
        lat,
        Load::RootAngular,
        "Yaw acceleration of the root attachment, positive moving the tip to +y",
    );
    let tor = Plane::Torsion;
    input(
        b,
        "T_tip",
        "N.m",
        tor,
        Load::Tip,
        "Torque about the boom axis at the tip (tail-rotor thrust x hub height), right-handed about +x",
    );
    for i in 0..STRIPS {
        let doc = format!("Torque per length on strip {} of 20, right-handed about +x", i + 1);
        input(b, format!("t_x[{}]", i + 1), "N.m/m", tor, Load::Strip(i), doc);
    }
    input(
        b,
        "root.alpha_x",
        "rad/s2",
        tor,
        Load::RootAcceleration,
        "Roll acceleration of the root attachment, positive as the twist",
    );
}

pub(super) fn lateral_outputs(b: &mut Builder) {
    let lat = Plane::Lateral;
    b.output(
        "tip.v",
        "m",
        Some("mm"),
        Output::TipDeflection(lat),
        "Lateral tip deflection v(L), +y, relative to the root",
    );
    b.output("tip.v_dot", "m/s", Some("mm/s"), Output::TipVelocity(lat), "Lateral tip velocity");
    b.output("tip.v_ddot", "m/s2", None, Output::TipAcceleration(lat), "Lateral tip acceleration");
    for i in 0..STRIPS {
        let doc = format!("Lateral deflection at the centre of strip {} of 20, x = {}L/40", i + 1, 2 * i + 1);
        b.output(format!("v[{}]", i + 1), "m", Some("mm"), Output::StripDeflection(lat, i), doc);
    }
    b.output("root.Q_lat", "N", None, Output::RootShear(lat), "Lateral root shear by force summation (+y)");
    b.output(
        "root.M_lat",
        "N.m",
        None,
        Output::RootMoment(lat),
        "Lateral root bending moment by force summation (EI v''(0) when clamped)",
    );
    b.output(
        "root.strain_lat",
        "m/m",
        Some("µε"),
        Output::RootStrain(lat),
        "Lateral root bending strain at the -y fibre, tension positive",
    );
}

pub(super) fn torsion_outputs(b: &mut Builder) {
    let tor = Plane::Torsion;
    b.output(
        "tip.phi",
        "rad",
        Some("deg"),
        Output::TipDeflection(tor),
        "Tip twist, right-handed about +x, relative to the root",
    );
    b.output("tip.phi_dot", "rad/s", None, Output::TipVelocity(tor), "Tip twist rate");
    b.output("root.T", "N.m", None, Output::RootShear(tor), "Root torque by force summation, applied and inertial");
    b.output(
        "root.tau",
        "Pa",
        None,
        Output::RootShearStress,
        "Bredt shear stress in the root skin, T/(2 A delta), A = pi D^2/4",
    );
}

pub(super) fn set_polar<const K: usize>(c: &mut BoomConfig, v: Value) -> Result<(), ParamError> {
    c.structure.masses[K].polar = real(v);
    Ok(())
}

pub(super) const POLAR_SETTERS: [Apply; MASSES] = [set_polar::<0>, set_polar::<1>, set_polar::<2>, set_polar::<3>];
