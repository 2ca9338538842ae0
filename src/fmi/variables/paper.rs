//! The paper's boom: its geometry, model and rotor parameters, loads, outputs
//! and derived data, in the value-reference order of the first release.

use super::*;

pub(super) fn geometry_parameters(b: &mut Builder) {
    let m = Some("m");
    boom_length(b).structure();
    b.real_parameter(
        "D1",
        m,
        0.546,
        |c, v| Ok(c.geometry.d_root = real(v)),
        "Boom diameter at the fuselage (clamped) end",
    )
    .structure()
    .display("mm");
    b.real_parameter("D2", m, 0.346, |c, v| Ok(c.geometry.d_tip = real(v)), "Boom diameter at the free end")
        .structure()
        .display("mm");
    b.real_parameter("delta", m, 0.001, |c, v| Ok(c.geometry.skin = real(v)), "Skin (wall) thickness")
        .structure()
        .display("mm");
    b.real_parameter("delta_s", m, 0.003, |c, v| Ok(c.geometry.stringer_thickness = real(v)), "Stringer thickness")
        .structure()
        .display("mm");
    b.real_parameter("L_s", m, 0.015, |c, v| Ok(c.geometry.stringer_length = real(v)), "Stringer (flange) length")
        .structure()
        .display("mm");
    b.parameter(
        "N_s",
        Value::Integer(10),
        |c, v| Ok(c.geometry.stringers = checked("N_s", v, 0..=1000)?),
        "Number of stringers",
    )
    .structure()
    .range(0.0, 1000.0);
    b.real_parameter("rho_b", Some("kg/m3"), 2700.0, |c, v| Ok(c.geometry.density = real(v)), "Boom material density")
        .structure();
    b.real_parameter(
        "E",
        Some("Pa"),
        72e9,
        |c, v| Ok(c.geometry.young = real(v)),
        "Young's modulus of the boom material",
    )
    .structure()
    .display("GPa");
    b.real_parameter(
        "m_c",
        Some("kg/m"),
        30.0,
        |c, v| Ok(c.geometry.equipment_mass = real(v)),
        "Mass of internal equipment per unit length (paper section 5)",
    )
    .structure();
    b.real_parameter(
        "gamma",
        None,
        0.0,
        |c, v| Ok(c.geometry.gamma = real(v)),
        "Equivalent-diameter parameter: D = (D1 + D2)/2 (1 + gamma) (Table 3)",
    )
    .structure();
    b.parameter(
        "paperSection",
        Value::Boolean(true),
        |c, v| Ok(c.geometry.paper_section = boolean(v)),
        "true: the paper's section formulas as printed (2 pi delta D, (D - delta)^4); \
         false: standard thin wall (pi delta D, (D - 2 delta)^4)",
    )
    .structure();
}

pub(super) fn model_parameters(b: &mut Builder) {
    b.parameter(
        "paperRoots",
        Value::Boolean(false),
        |c, v| Ok(c.roots = if boolean(v) { Roots::Paper } else { Roots::Exact }),
        "true: the paper's rounded eigenvalues 1.875, 4.694, 7.855, (2n-1)pi/2; false: exact roots of cos a cosh a = -1",
    )
    .structure();
    b.parameter(
        "nModes",
        Value::Integer(4),
        |c, v| Ok(c.modes = checked("nModes", v, 1..=MAX_MODES as i32)? as usize),
        "Number of cantilever modes kept (1...10)",
    )
    .structure()
    .range(1.0, MAX_MODES as f64);
    b.real_parameter("zeta", None, 0.0, |c, v| Ok(c.zeta = real(v)), "Modal damping ratio of every mode, in [0, 1)")
        .tunable()
        .min = Some(0.0);
    load_scale(b);
    b.parameter(
        "loadShape",
        Value::Integer(1),
        |c, v| Ok(c.load_shape = LoadShape::from_code(integer(v))?),
        "How F_z is spread along the boom: 1 half-sine pi/2 sin(pi x/L) (paper), 2 uniform",
    )
    .range(1.0, 2.0);
}

pub(super) fn boom_length(b: &mut Builder) -> &mut Variable {
    b.real_parameter("L", Some("m"), 4.0, |c, v| Ok(c.geometry.length = real(v)), "Boom length (Table 2)")
}

/// q∞ and S_F, which scale the rotor load.
pub(super) fn load_scale(b: &mut Builder) {
    b.real_parameter(
        "q_inf",
        Some("Pa"),
        653.7,
        |c, v| Ok(c.rotor.dynamic_pressure = real(v)),
        "Free-stream dynamic pressure of the rotor load (0.5 rho V^2, V = 0.15 * 0.64 * 340.3 m/s)",
    )
    .tunable();
    b.real_parameter(
        "S_F",
        Some("m2"),
        4.269,
        |c, v| Ok(c.rotor.fuselage_area = real(v)),
        "Fuselage reference area of the rotor load",
    )
    .tunable();
}

pub(super) fn enable_rotor(b: &mut Builder) {
    b.parameter(
        "rotor.enabled",
        Value::Boolean(false),
        |c, v| Ok(c.rotor.enabled = boolean(v)),
        "Add the paper's built-in rotor load q_inf S_F/L c_F(t, x) (eq. 2, section 5)",
    )
    .tunable();
}

pub(super) fn rotor_parameters(b: &mut Builder) {
    b.real_parameter("rotor.f", Some("Hz"), 6.023, |c, v| Ok(c.rotor.frequency = real(v)), "Main rotor frequency");
    b.parameter(
        "rotor.N",
        Value::Integer(4),
        |c, v| Ok(c.rotor.blades = checked("rotor.N", v, 1..=16)?),
        "Number of main rotor blades N (harmonic and exponent of eq. 2)",
    )
    .range(1.0, 16.0);
    b.real_parameter("rotor.alpha1", None, 0.0189, |c, v| Ok(c.rotor.alpha1 = real(v)), "alpha1 of eq. 2 (load scale)");
    b.real_parameter("rotor.alpha2", None, -0.329, |c, v| Ok(c.rotor.alpha2 = real(v)), "alpha2 of eq. 2");
    b.real_parameter("rotor.alpha3", None, 0.7891, |c, v| Ok(c.rotor.alpha3 = real(v)), "alpha3 of eq. 2");
    b.real_parameter(
        "rotor.phase",
        Some("rad"),
        0.15,
        |c, v| Ok(c.rotor.phase = real(v)),
        "Phase of eq. 2 (the paper's gamma = 0.15 rad)",
    );
}

pub(super) fn inputs(b: &mut Builder) {
    let v = Plane::Vertical;
    input(b, "F_z", "N", v, Load::Total, "Total vertical load on the boom (up positive), spread by loadShape");
    for i in 0..STRIPS {
        let doc = format!("Vertical load per length on strip {} of 20, x in [{}L/20, {}L/20]", i + 1, i, i + 1);
        input(b, format!("q_z[{}]", i + 1), "N/m", v, Load::Strip(i), doc);
    }
    input(b, "F_tip_z", "N", v, Load::Tip, "Vertical point force at the boom tip (up positive)");
}

pub(super) fn outputs(b: &mut Builder) {
    b.output("tip.w", "m", Some("mm"), Output::TipDeflection(Plane::Vertical), "Tip deflection w(L), up positive");
    b.output("tip.w_dot", "m/s", Some("mm/s"), Output::TipVelocity(Plane::Vertical), "Tip velocity");
    b.output("tip.w_ddot", "m/s2", None, Output::TipAcceleration(Plane::Vertical), "Tip acceleration");
    b.output(
        "root.M",
        "N.m",
        None,
        Output::RootMoment(Plane::Vertical),
        "Root bending moment by force summation (EI w''(0), positive for an upward load)",
    );
    b.output(
        "root.Q",
        "N",
        None,
        Output::RootShear(Plane::Vertical),
        "Root shear force by force summation (positive for an upward load)",
    );
    b.output(
        "root.strain",
        "m/m",
        Some("µε"),
        Output::RootStrain(Plane::Vertical),
        "Root bending strain (D/2) M/EI of the bottom fibre, tension positive",
    );
    b.output(
        "tip.relDeflection",
        "1",
        None,
        Output::RelativeDeflection,
        "w(L)/L: the paper's 'relative deviation' (its 'microstrains' are this quantity, not surface strain)",
    );
    for n in 0..MAX_MODES {
        b.output(
            format!("q[{}]", n + 1),
            "m",
            Some("mm"),
            Output::Modal(n),
            format!("Modal coordinate of mode {} (0 beyond nModes)", n + 1),
        );
    }
    for i in 0..STRIPS {
        let doc = format!("Deflection at the centre of strip {} of 20, x = {}L/40", i + 1, 2 * i + 1);
        b.output(format!("w[{}]", i + 1), "m", Some("mm"), Output::StripDeflection(Plane::Vertical, i), doc);
    }
}

pub(super) fn calculated(b: &mut Builder) {
    b.calculated(
        "D",
        Some("m"),
        Derived::Diameter,
        Depends::Diameter,
        "Boom diameter: the equivalent uniform one, or the root's when tapered",
    );
    b.calculated(
        "m_L",
        Some("kg/m"),
        Derived::MassPerLength,
        Depends::Mass,
        "Mass per unit length (of the root section when tapered)",
    );
    b.calculated(
        "I",
        Some("m4"),
        Derived::Inertia,
        Depends::Inertia,
        "Area moment of inertia, skin and stringers (of the root section when tapered)",
    );
    b.calculated(
        "EI",
        Some("N.m2"),
        Derived::Rigidity,
        Depends::Rigidity,
        "Flexural rigidity (of the root section when tapered)",
    );
    b.calculated("t0", Some("s"), Derived::TimeScale, Depends::TimeScale, "Reference time L^2/sqrt(EI/m_L)");
    b.calculated(
        "NomegaBar",
        None,
        Derived::BladeFrequency,
        Depends::BladeFrequency,
        "Dimensionless blade-passage frequency N Omega t0",
    );
    for n in 0..MAX_MODES {
        b.calculated(
            format!("f[{}]", n + 1),
            Some("Hz"),
            Derived::Frequency(Plane::Vertical, n),
            Depends::Frequencies(Plane::Vertical),
            format!(
                "Natural frequency of vertical bending mode {} (closed form, or numerical for a tapered, loaded or flexibly \
                 held boom); with masses off the axis a mode counts here when its largest share of kinetic energy is \
                 in w (the initialisation log lists each mode's shares in w, v and phi)",
                n + 1
            ),
        );
    }
}
