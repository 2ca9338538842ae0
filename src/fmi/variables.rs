//! The one table of the FMU's variables. Value references, names, units,
//! start values, causality, dependencies, the get/set dispatch and the
//! generated modelDescription.xml all come from here.

use super::model::TAIL_BOOM;
use crate::error::ParamError;
use crate::physics::boom::{BoomConfig, MAX_MODES};
use crate::physics::load::Loads;
use crate::physics::load::{LoadShape, STRIPS};
use crate::physics::modes::Roots;
use crate::physics::structure::{Plane, GAUGES, MASSES};

/// FMI base type of a variable.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    Real,
    Integer,
    Boolean,
}

/// A value of any [`Kind`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Value {
    Real(f64),
    Integer(i32),
    Boolean(bool),
}

impl Value {
    pub fn kind(self) -> Kind {
        match self {
            Value::Real(_) => Kind::Real,
            Value::Integer(_) => Kind::Integer,
            Value::Boolean(_) => Kind::Boolean,
        }
    }

    /// The value as a number, for messages and numeric parameters.
    pub fn as_f64(self) -> f64 {
        match self {
            Value::Real(v) => v,
            Value::Integer(v) => v.into(),
            Value::Boolean(v) => f64::from(u8::from(v)),
        }
    }
}

/// Which load of a family an input sets.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Load {
    /// `F_z`, `F_y`: a total force spread by `loadShape`.
    Total,
    /// `q_z[i]`, `q_y[i]`, `t_x[i]`: per length on strip i.
    Strip(usize),
    /// `F_tip_z`, `F_tip_y`, `T_tip`.
    Tip,
    /// The root's acceleration: `root.a_z`, `root.a_y`, `root.alpha_x`.
    RootAcceleration,
    /// The root's angular acceleration in a bending plane: `root.alpha`, `root.alpha_lat`.
    RootAngular,
}

impl Load {
    pub fn of(self, loads: &Loads) -> f64 {
        match self {
            Load::Total => loads.total,
            Load::Tip => loads.tip,
            Load::Strip(i) => loads.strips[i],
            Load::RootAcceleration => loads.root_motion[0],
            Load::RootAngular => loads.root_motion[1],
        }
    }

    pub fn set(self, loads: &mut Loads, value: f64) {
        match self {
            Load::Total => loads.total = value,
            Load::Tip => loads.tip = value,
            Load::Strip(i) => loads.strips[i] = value,
            Load::RootAcceleration => loads.root_motion[0] = value,
            Load::RootAngular => loads.root_motion[1] = value,
        }
    }
}

/// An external load input: a load of one family.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Input {
    pub plane: Plane,
    pub load: Load,
}

/// Quantities computed from the simulated boom (and its rotor load).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Output {
    /// Tip deflection, velocity, acceleration of a family (twist in torsion).
    TipDeflection(Plane),
    TipVelocity(Plane),
    TipAcceleration(Plane),
    /// Root loads of a family: in torsion the shear is the torque.
    RootMoment(Plane),
    RootShear(Plane),
    RootStrain(Plane),
    /// Bredt shear stress at the root, T/(2Aδ).
    RootShearStress,
    /// √(ε_z² + ε_lat²) at the root and at gauge k.
    RootStrainMax,
    GaugeStrainMax(usize),
    RelativeDeflection,
    Modal(usize),
    StripDeflection(Plane, usize),
    /// Bending moment and strain at gauge k.
    GaugeMoment(Plane, usize),
    GaugeStrain(Plane, usize),
    /// RotorLoad: the total rotor load and its per-strip average, the tail
    /// rotor's thrust and its torque.
    RotorTotal,
    RotorStrip(usize),
    TailThrust,
    TailTorque,
}

impl Output {
    /// The continuous states the output reads (Model Exchange dependencies).
    pub fn states(self) -> Vec<usize> {
        let pos = |p: Plane| state_indices(p).0;
        let vel = |p: Plane| state_indices(p).1;
        let both = |p: Plane| pos(p).chain(vel(p)).collect::<Vec<_>>();
        match self {
            Output::TipDeflection(p) | Output::StripDeflection(p, _) => pos(p).collect(),
            Output::RelativeDeflection => pos(Plane::Vertical).collect(),
            Output::TipVelocity(p) => vel(p).collect(),
            Output::Modal(n) => vec![n],
            Output::TipAcceleration(p)
            | Output::RootMoment(p)
            | Output::RootShear(p)
            | Output::RootStrain(p)
            | Output::GaugeMoment(p, _)
            | Output::GaugeStrain(p, _) => both(p),
            Output::RootShearStress => both(Plane::Torsion),
            Output::RootStrainMax | Output::GaugeStrainMax(_) => [both(Plane::Vertical), both(Plane::Lateral)].concat(),
            Output::RotorTotal | Output::RotorStrip(_) | Output::TailThrust | Output::TailTorque => Vec::new(),
        }
    }

    /// The families whose inputs feed through to the output within a step.
    pub fn feedthrough(self) -> &'static [Plane] {
        const BENDING: &[Plane] = &[Plane::Vertical, Plane::Lateral];
        let one = single;
        match self {
            Output::TipAcceleration(p)
            | Output::RootMoment(p)
            | Output::RootShear(p)
            | Output::RootStrain(p)
            | Output::GaugeMoment(p, _)
            | Output::GaugeStrain(p, _) => one(p),
            Output::RootShearStress => &[Plane::Torsion],
            Output::RootStrainMax | Output::GaugeStrainMax(_) => BENDING,
            _ => &[],
        }
    }

    /// Whether the output feeds through from the inputs within a step.
    pub fn has_feedthrough(self) -> bool {
        !self.feedthrough().is_empty()
    }
}

/// Derived beam data (calculated parameters).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Derived {
    Diameter,
    MassPerLength,
    Inertia,
    Rigidity,
    TorsionRigidity,
    TimeScale,
    BladeFrequency,
    /// Natural frequency n of a family.
    Frequency(Plane, usize),
    TotalMass,
}

/// How a parameter value enters the [`BoomConfig`].
pub type Apply = fn(&mut BoomConfig, Value) -> Result<(), ParamError>;

/// What a variable is and where its value lives.
#[derive(Clone, Copy)]
pub enum Role {
    /// A parameter; `tunable` ones may change in step mode.
    Parameter {
        apply: Apply,
        tunable: bool,
    },
    Input(Input),
    Output(Output),
    Calculated(Derived),
    /// A continuous state of Model Exchange (index into the state vector),
    /// beyond the vertical q[n] outputs, which are states 0…9.
    State(usize),
    /// The time derivative of state i.
    Derivative(usize),
}

/// The state-vector indices of family `plane`'s positions and velocities.
pub fn state_indices(plane: Plane) -> (std::ops::Range<usize>, std::ops::Range<usize>) {
    let first = 2 * MAX_MODES * plane as usize;
    (first..first + MAX_MODES, first + MAX_MODES..first + 2 * MAX_MODES)
}

/// Which knowns an initial unknown depends on (ModelStructure/InitialUnknowns).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Depends {
    Nothing,
    Diameter,
    Inertia,
    Mass,
    Rigidity,
    TimeScale,
    BladeFrequency,
    TorsionRigidity,
    Frequencies(Plane),
    TotalMass,
    /// Outputs with feedthrough from the inputs of these families.
    Loads(&'static [Plane]),
    /// RotorLoad's outputs: its own parameters.
    RotorLoad,
    TailRotor,
}

/// One row of the table.
#[derive(Clone)]
pub struct Variable {
    pub vr: u32,
    pub name: String,
    pub kind: Kind,
    pub role: Role,
    pub unit: Option<&'static str>,
    pub display_unit: Option<&'static str>,
    pub start: Option<Value>,
    pub min: Option<f64>,
    pub max: Option<f64>,
    pub description: String,
    pub depends: Depends,
    /// For a state derivative: the value reference of its state.
    pub derivative_of: Option<u32>,
}

impl Variable {
    fn tunable(&mut self) -> &mut Self {
        if let Role::Parameter { tunable, .. } = &mut self.role {
            *tunable = true;
        }
        self
    }

    fn display(&mut self, unit: &'static str) -> &mut Self {
        self.display_unit = Some(unit);
        self
    }

    fn range(&mut self, min: f64, max: f64) -> &mut Self {
        (self.min, self.max) = (Some(min), Some(max));
        self
    }

    pub fn causality(&self) -> &'static str {
        match self.role {
            Role::Parameter { .. } => "parameter",
            Role::Input(_) => "input",
            Role::Output(_) => "output",
            Role::Calculated(_) => "calculatedParameter",
            Role::State(_) | Role::Derivative(_) => "local",
        }
    }

    pub fn variability(&self) -> &'static str {
        match self.role {
            Role::Parameter { tunable: true, .. } => "tunable",
            Role::Parameter { .. } | Role::Calculated(_) => "fixed",
            Role::Input(_) | Role::Output(_) | Role::State(_) | Role::Derivative(_) => "continuous",
        }
    }

    /// The `initial` attribute, where FMI 2.0 allows a choice.
    pub fn initial(&self) -> Option<&'static str> {
        match self.role {
            Role::Parameter { .. } => Some("exact"),
            Role::Output(_) | Role::Calculated(_) | Role::State(_) | Role::Derivative(_) => Some("calculated"),
            Role::Input(_) => None,
        }
    }
}

/// TailBoom's table.
pub fn table() -> &'static [Variable] {
    TAIL_BOOM.table()
}

/// TailBoom's variable with value reference `vr`, if any.
pub fn by_vr(vr: u32) -> Option<&'static Variable> {
    TAIL_BOOM.by_vr(vr)
}

/// TailBoom's variable named `name`, if any.
pub fn by_name(name: &str) -> Option<&'static Variable> {
    TAIL_BOOM.by_name(name)
}

/// Rows are pushed in value-reference order: vr = index.
struct Builder(Vec<Variable>);

impl Builder {
    fn push(
        &mut self,
        name: impl Into<String>,
        kind: Kind,
        role: Role,
        description: impl Into<String>,
    ) -> &mut Variable {
        let vr = self.0.len() as u32;
        self.0.push(Variable {
            vr,
            name: name.into(),
            kind,
            role,
            unit: None,
            display_unit: None,
            start: None,
            min: None,
            max: None,
            description: description.into(),
            depends: Depends::Nothing,
            derivative_of: None,
        });
        self.0.last_mut().expect("just pushed")
    }

    fn real_parameter(
        &mut self,
        name: &str,
        unit: Option<&'static str>,
        start: f64,
        apply: Apply,
        doc: &str,
    ) -> &mut Variable {
        let v = self.push(name, Kind::Real, Role::Parameter { apply, tunable: false }, doc);
        v.unit = unit;
        v.start = Some(Value::Real(start));
        v
    }

    fn parameter(&mut self, name: &str, start: Value, apply: Apply, doc: &str) -> &mut Variable {
        let v = self.push(name, start.kind(), Role::Parameter { apply, tunable: false }, doc);
        v.start = Some(start);
        v
    }

    fn output(
        &mut self,
        name: impl Into<String>,
        unit: &'static str,
        display: Option<&'static str>,
        out: Output,
        doc: impl Into<String>,
    ) {
        let planes = out.feedthrough();
        let depends = if planes.is_empty() { Depends::Nothing } else { Depends::Loads(planes) };
        let v = self.push(name, Kind::Real, Role::Output(out), doc);
        v.unit = Some(unit);
        v.display_unit = display;
        v.depends = depends;
    }

    fn calculated(
        &mut self,
        name: impl Into<String>,
        unit: Option<&'static str>,
        d: Derived,
        depends: Depends,
        doc: impl Into<String>,
    ) {
        let v = self.push(name, Kind::Real, Role::Calculated(d), doc);
        v.unit = unit;
        v.depends = depends;
    }
}

fn real(v: Value) -> f64 {
    match v {
        Value::Real(x) => x,
        other => other.as_f64(),
    }
}

fn integer(v: Value) -> i32 {
    match v {
        Value::Integer(x) => x,
        other => other.as_f64() as i32,
    }
}

fn boolean(v: Value) -> bool {
    matches!(v, Value::Boolean(true))
}

/// An integer parameter that must lie in `range`.
fn checked(name: &'static str, v: Value, range: std::ops::RangeInclusive<i32>) -> Result<u32, ParamError> {
    let n = integer(v);
    let why = format!("must be an integer in {}…{}", range.start(), range.end());
    ParamError::require(name, n.into(), range.contains(&n), &why)?;
    Ok(n as u32)
}

/// TailBoom's variables.
pub(super) fn tail_boom() -> Vec<Variable> {
    let mut b = Builder(Vec::new());
    geometry_parameters(&mut b);
    model_parameters(&mut b);
    enable_rotor(&mut b);
    rotor_parameters(&mut b);
    inputs(&mut b);
    outputs(&mut b);
    calculated(&mut b);
    real_boom(&mut b);
    three_axes(&mut b);
    model_exchange(&mut b);
    b.0
}

fn geometry_parameters(b: &mut Builder) {
    let m = Some("m");
    boom_length(b);
    b.real_parameter(
        "D1",
        m,
        0.546,
        |c, v| Ok(c.geometry.d_root = real(v)),
        "Boom diameter at the fuselage (clamped) end",
    )
    .display("mm");
    b.real_parameter("D2", m, 0.346, |c, v| Ok(c.geometry.d_tip = real(v)), "Boom diameter at the free end")
        .display("mm");
    b.real_parameter("delta", m, 0.001, |c, v| Ok(c.geometry.skin = real(v)), "Skin (wall) thickness").display("mm");
    b.real_parameter("delta_s", m, 0.003, |c, v| Ok(c.geometry.stringer_thickness = real(v)), "Stringer thickness")
        .display("mm");
    b.real_parameter("L_s", m, 0.015, |c, v| Ok(c.geometry.stringer_length = real(v)), "Stringer (flange) length")
        .display("mm");
    b.parameter(
        "N_s",
        Value::Integer(10),
        |c, v| Ok(c.geometry.stringers = checked("N_s", v, 0..=1000)?),
        "Number of stringers",
    )
    .range(0.0, 1000.0);
    b.real_parameter("rho_b", Some("kg/m3"), 2700.0, |c, v| Ok(c.geometry.density = real(v)), "Boom material density");
    b.real_parameter(
        "E",
        Some("Pa"),
        72e9,
        |c, v| Ok(c.geometry.young = real(v)),
        "Young's modulus of the boom material",
    )
    .display("GPa");
    b.real_parameter(
        "m_c",
        Some("kg/m"),
        30.0,
        |c, v| Ok(c.geometry.equipment_mass = real(v)),
        "Mass of internal equipment per unit length (paper section 5)",
    );
    b.real_parameter(
        "gamma",
        None,
        0.0,
        |c, v| Ok(c.geometry.gamma = real(v)),
        "Equivalent-diameter parameter: D = (D1 + D2)/2 (1 + gamma) (Table 3)",
    );
    b.parameter(
        "paperSection",
        Value::Boolean(true),
        |c, v| Ok(c.geometry.paper_section = boolean(v)),
        "true: the paper's section formulas as printed (2 pi delta D, (D - delta)^4); \
         false: standard thin wall (pi delta D, (D - 2 delta)^4)",
    );
}

fn model_parameters(b: &mut Builder) {
    b.parameter(
        "paperRoots",
        Value::Boolean(false),
        |c, v| Ok(c.roots = if boolean(v) { Roots::Paper } else { Roots::Exact }),
        "true: the paper's rounded eigenvalues 1.875, 4.694, 7.855, (2n-1)pi/2; false: exact roots of cos a cosh a = -1",
    );
    b.parameter(
        "nModes",
        Value::Integer(4),
        |c, v| Ok(c.modes = checked("nModes", v, 1..=MAX_MODES as i32)? as usize),
        "Number of cantilever modes kept (1...10)",
    )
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

fn boom_length(b: &mut Builder) {
    b.real_parameter("L", Some("m"), 4.0, |c, v| Ok(c.geometry.length = real(v)), "Boom length (Table 2)");
}

/// q∞ and S_F, which scale the rotor load.
fn load_scale(b: &mut Builder) {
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

fn enable_rotor(b: &mut Builder) {
    b.parameter(
        "rotor.enabled",
        Value::Boolean(false),
        |c, v| Ok(c.rotor.enabled = boolean(v)),
        "Add the paper's built-in rotor load q_inf S_F/L c_F(t, x) (eq. 2, section 5)",
    )
    .tunable();
}

fn rotor_parameters(b: &mut Builder) {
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

/// RotorLoad's variables: eq. (2) on the boom as outputs.
pub(super) fn rotor_load() -> Vec<Variable> {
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
    tail_rotor(&mut b);
    b.0
}

/// RotorLoad's tail rotor: its parameters and its thrust and torque on the tip.
fn tail_rotor(b: &mut Builder) {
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

fn inputs(b: &mut Builder) {
    let v = Plane::Vertical;
    input(b, "F_z", "N", v, Load::Total, "Total vertical load on the boom (up positive), spread by loadShape");
    for i in 0..STRIPS {
        let doc = format!("Vertical load per length on strip {} of 20, x in [{}L/20, {}L/20]", i + 1, i, i + 1);
        input(b, format!("q_z[{}]", i + 1), "N/m", v, Load::Strip(i), doc);
    }
    input(b, "F_tip_z", "N", v, Load::Tip, "Vertical point force at the boom tip (up positive)");
}

fn outputs(b: &mut Builder) {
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

fn calculated(b: &mut Builder) {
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
            format!("Natural frequency of vertical bending mode {} (closed form, or numerical for a tapered, loaded or flexibly held boom)", n + 1),
        );
    }
}

impl Depends {
    /// Names of the knowns this initial unknown depends on.
    pub fn names(self) -> Vec<&'static str> {
        const DIAMETER: &[&str] = &["D1", "D2", "gamma", "taper"];
        const SECTION: &[&str] = &["delta", "delta_s", "L_s", "N_s", "paperSection"];
        const MASS: &[&str] = &["rho_b", "m_c"];
        const ROTOR: &[&str] = &["rotor.f", "rotor.N"];
        const BEAM: &[&str] = &["L", "E", "paperRoots", "nModes", "loadShape"];
        const ROTOR_LOAD: &[&str] =
            &["q_inf", "S_F", "rotor.enabled", "rotor.alpha1", "rotor.alpha2", "rotor.alpha3", "rotor.phase"];
        const GAUGE_STATIONS: &[&str] = &["gauge[1].x", "gauge[2].x", "gauge[3].x", "gauge[4].x"];
        let groups: Vec<&[&str]> = match self {
            Depends::Nothing => vec![],
            Depends::Diameter => vec![DIAMETER],
            Depends::Inertia => vec![DIAMETER, SECTION],
            Depends::Mass => vec![DIAMETER, SECTION, MASS],
            Depends::Rigidity => vec![DIAMETER, SECTION, &["E"]],
            Depends::TorsionRigidity => vec![DIAMETER, &["delta", "G"]],
            Depends::TimeScale => vec![&["L"], DIAMETER, SECTION, MASS, &["E"]],
            Depends::BladeFrequency => vec![&["L"], DIAMETER, SECTION, MASS, &["E"], ROTOR],
            Depends::Frequencies(plane) => vec![&["L"], DIAMETER, SECTION, MASS, family(plane)],
            Depends::TotalMass => vec![DIAMETER, SECTION, MASS, &TOTAL_MASS[..]],
            Depends::Loads(planes) => {
                let mut g = vec![DIAMETER, SECTION, MASS, BEAM];
                g.extend(planes.iter().map(|&p| family(p)));
                if planes.contains(&Plane::Vertical) {
                    g.extend([ROTOR, ROTOR_LOAD]);
                }
                if planes.iter().any(|&p| p != Plane::Torsion) {
                    g.push(GAUGE_STATIONS);
                }
                g
            }
            Depends::RotorLoad => vec![
                &["L", "q_inf", "S_F", "rotor.f", "rotor.N", "rotor.alpha1", "rotor.alpha2", "rotor.alpha3"],
                &["rotor.phase"],
            ],
            Depends::TailRotor => vec![&[
                "tailRotor.thrust",
                "tailRotor.f",
                "tailRotor.N",
                "tailRotor.a1",
                "tailRotor.a2",
                "tailRotor.phase",
                "tailRotor.height",
            ]],
        };
        let mut names: Vec<&str> = groups.iter().flat_map(|g| g.iter().copied()).collect();
        names.sort_unstable();
        names.dedup();
        if let Depends::Loads(planes) = self {
            let fed = |v: &&Variable| matches!(v.role, Role::Input(i) if planes.contains(&i.plane));
            names.extend(table().iter().filter(fed).map(|v| v.name.as_str()));
        }
        names
    }
}

/// The parameters that make a family's modes, beyond the section.
fn family(plane: Plane) -> &'static [&'static str] {
    const VERTICAL: &[&str] = &[
        "E",
        "paperRoots",
        "nModes",
        "mass[1].m",
        "mass[1].x",
        "mass[1].J",
        "mass[2].m",
        "mass[2].x",
        "mass[2].J",
        "mass[3].m",
        "mass[3].x",
        "mass[3].J",
        "mass[4].m",
        "mass[4].x",
        "mass[4].J",
        "root.compliance",
    ];
    const LATERAL: &[&str] = &[
        "E",
        "paperRoots",
        "nModes",
        "mass[1].m",
        "mass[1].x",
        "mass[1].J",
        "mass[2].m",
        "mass[2].x",
        "mass[2].J",
        "mass[3].m",
        "mass[3].x",
        "mass[3].J",
        "mass[4].m",
        "mass[4].x",
        "mass[4].J",
        "root.complianceLat",
    ];
    const TORSION: &[&str] = &[
        "G",
        "nModesTorsion",
        "mass[1].x",
        "mass[1].Jx",
        "mass[2].x",
        "mass[2].Jx",
        "mass[3].x",
        "mass[3].Jx",
        "mass[4].x",
        "mass[4].Jx",
        "root.complianceTorsion",
    ];
    match plane {
        Plane::Vertical => VERTICAL,
        Plane::Lateral => LATERAL,
        Plane::Torsion => TORSION,
    }
}

/// What m_total depends on beyond the section.
const TOTAL_MASS: [&str; 5] = ["L", "mass[1].m", "mass[2].m", "mass[3].m", "mass[4].m"];

/// The real boom: taper, concentrated masses, root flexibility, the
/// fuselage's motion at the root, and strain gauges. Appended to the table so
/// that the paper boom's value references stay as they were.
fn real_boom(b: &mut Builder) {
    b.parameter(
        "taper",
        Value::Boolean(false),
        |c, v| Ok(c.structure.taper = boolean(v)),
        "false: the equivalent uniform boom; true: tapered, D(x) = (1 + gamma)(D1 + (D2 - D1) x/L), \
         the section formulas evaluated at each x",
    );
    for k in 0..MASSES {
        let n = k + 1;
        b.real_parameter(
            &format!("mass[{n}].m"),
            Some("kg"),
            0.0,
            MASS_SETTERS[k][0],
            &format!("Concentrated mass {n} on the boom axis (tail rotor, gearbox, fin...); 0 = none"),
        )
        .min = Some(0.0);
        b.real_parameter(
            &format!("mass[{n}].x"),
            Some("m"),
            4.0,
            MASS_SETTERS[k][1],
            &format!("Station of mass {n} from the root, 0 < x <= L (checked when the mass is present)"),
        );
        b.real_parameter(
            &format!("mass[{n}].J"),
            Some("kg.m2"),
            0.0,
            MASS_SETTERS[k][2],
            &format!("Rotary inertia of mass {n} about the bending axis (it resists the slope w')"),
        )
        .min = Some(0.0);
    }
    b.real_parameter(
        "root.compliance",
        Some("rad/(N.m)"),
        0.0,
        |c, v| Ok(c.structure.root_compliance = real(v)),
        "Rotational flexibility of the root attachment, w'(0) = c M(0); 0 = clamped",
    )
    .min = Some(0.0);
    for (k, x) in [0.5, 1.0, 2.0, 3.0].into_iter().enumerate() {
        let doc = format!("Station of strain gauge {}, 0 <= x < L", k + 1);
        b.real_parameter(&format!("gauge[{}].x", k + 1), Some("m"), x, GAUGE_SETTERS[k], &doc);
    }
    root_motion_inputs(b);
    for k in 0..GAUGES {
        let n = k + 1;
        let doc = format!("Bending moment at gauge {n} by force summation over the boom outboard of it");
        b.output(format!("gauge[{n}].M"), "N.m", None, Output::GaugeMoment(Plane::Vertical, k), doc);
        let doc = format!("Bottom-fibre bending strain at gauge {n}, (D(x)/2) M/EI(x), tension positive");
        b.output(format!("gauge[{n}].strain"), "m/m", Some("µε"), Output::GaugeStrain(Plane::Vertical, k), doc);
    }
    b.calculated(
        "m_total",
        Some("kg"),
        Derived::TotalMass,
        Depends::TotalMass,
        "Mass of the boom with its concentrated masses",
    );
}

fn root_motion_inputs(b: &mut Builder) {
    let v = Plane::Vertical;
    let doc = "Vertical acceleration of the root attachment (the fuselage's motion), up positive";
    input(b, "root.a_z", "m/s2", v, Load::RootAcceleration, doc);
    let doc = "Angular (pitch) acceleration of the root attachment, positive raising the tip";
    input(b, "root.alpha", "rad/s2", v, Load::RootAngular, doc);
}

fn set_mass<const K: usize>(c: &mut BoomConfig, v: Value) -> Result<(), ParamError> {
    c.structure.masses[K].mass = real(v);
    Ok(())
}

fn set_station<const K: usize>(c: &mut BoomConfig, v: Value) -> Result<(), ParamError> {
    c.structure.masses[K].station = real(v);
    Ok(())
}

fn set_rotary<const K: usize>(c: &mut BoomConfig, v: Value) -> Result<(), ParamError> {
    c.structure.masses[K].rotary = real(v);
    Ok(())
}

fn set_gauge<const K: usize>(c: &mut BoomConfig, v: Value) -> Result<(), ParamError> {
    c.gauges[K] = real(v);
    Ok(())
}

const MASS_SETTERS: [[Apply; 3]; MASSES] = [
    [set_mass::<0>, set_station::<0>, set_rotary::<0>],
    [set_mass::<1>, set_station::<1>, set_rotary::<1>],
    [set_mass::<2>, set_station::<2>, set_rotary::<2>],
    [set_mass::<3>, set_station::<3>, set_rotary::<3>],
];
const GAUGE_SETTERS: [Apply; GAUGES] = [set_gauge::<0>, set_gauge::<1>, set_gauge::<2>, set_gauge::<3>];

/// Lateral bending and torsion: their parameters, loads, motion of the
/// root, outputs and frequencies. Appended, like the real boom's.
fn three_axes(b: &mut Builder) {
    b.real_parameter(
        "G",
        Some("Pa"),
        27e9,
        |c, v| Ok(c.geometry.shear = real(v)),
        "Shear modulus of the boom material",
    )
    .display("GPa");
    b.parameter(
        "nModesTorsion",
        Value::Integer(4),
        |c, v| Ok(c.torsion_modes = checked("nModesTorsion", v, 1..=MAX_MODES as i32)? as usize),
        "Number of torsion modes kept (1...10)",
    )
    .range(1.0, MAX_MODES as f64);
    for k in 0..MASSES {
        let doc = format!("Polar inertia of mass {} about the boom axis (it resists the twist)", k + 1);
        b.real_parameter(&format!("mass[{}].Jx", k + 1), Some("kg.m2"), 0.0, POLAR_SETTERS[k], &doc).min = Some(0.0);
    }
    b.real_parameter(
        "root.complianceLat",
        Some("rad/(N.m)"),
        0.0,
        |c, v| Ok(c.structure.root_compliance_lat = real(v)),
        "Rotational flexibility of the root attachment in yaw, v'(0) = c M_lat(0); 0 = clamped",
    )
    .min = Some(0.0);
    b.real_parameter(
        "root.complianceTorsion",
        Some("rad/(N.m)"),
        0.0,
        |c, v| Ok(c.structure.root_compliance_torsion = real(v)),
        "Rotational flexibility of the root attachment in roll, phi(0) = c T(0); 0 = clamped",
    )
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
            let doc = format!("Natural frequency of {what} mode {}", n + 1);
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

fn input(
    b: &mut Builder,
    name: impl Into<String>,
    unit: &'static str,
    plane: Plane,
    load: Load,
    doc: impl Into<String>,
) {
    let v = b.push(name, Kind::Real, Role::Input(Input { plane, load }), doc);
    v.unit = Some(unit);
    v.start = Some(Value::Real(0.0));
}

fn lateral_and_torsion_inputs(b: &mut Builder) {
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

fn lateral_outputs(b: &mut Builder) {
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

fn torsion_outputs(b: &mut Builder) {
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

fn set_polar<const K: usize>(c: &mut BoomConfig, v: Value) -> Result<(), ParamError> {
    c.structure.masses[K].polar = real(v);
    Ok(())
}

const POLAR_SETTERS: [Apply; MASSES] = [set_polar::<0>, set_polar::<1>, set_polar::<2>, set_polar::<3>];

/// Model Exchange: the modal states beyond the vertical q[n] outputs, and
/// the derivatives of all of them. Appended, like the others.
fn model_exchange(b: &mut Builder) {
    let name = |i: usize| state_name(i);
    for i in MAX_MODES..6 * MAX_MODES {
        let unit = state_unit(i);
        let doc = format!("Continuous state (Model Exchange): {}", state_meaning(i));
        b.push(name(i), Kind::Real, Role::State(i), doc).unit = Some(unit);
    }
    for i in 0..6 * MAX_MODES {
        let state = b.0.iter().find(|v| v.name == name(i)).map(|v| v.vr);
        let doc = format!("Time derivative of {}", name(i));
        let plane = Plane::ALL[i / (2 * MAX_MODES)];
        let v = b.push(format!("der({})", name(i)), Kind::Real, Role::Derivative(i), doc);
        v.unit = Some(derivative_unit(i));
        v.derivative_of = state;
        // q̇ starts at rest; q̈ feels the loads from the start.
        v.depends = if velocity(i) { Depends::Loads(single(plane)) } else { Depends::Nothing };
    }
}

/// Whether state i is a rate (q̇) rather than a coordinate.
pub fn velocity(i: usize) -> bool {
    (i / MAX_MODES) % 2 == 1
}

fn single(plane: Plane) -> &'static [Plane] {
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

fn state_meaning(i: usize) -> String {
    let family = ["vertical", "lateral", "torsion"][i / (2 * MAX_MODES)];
    let what = if (i / MAX_MODES) % 2 == 1 { "rate of the modal coordinate" } else { "modal coordinate" };
    format!("{what} of {family} mode {} (0 beyond the modes kept)", i % MAX_MODES + 1)
}

fn state_unit(i: usize) -> &'static str {
    let torsion = i >= 4 * MAX_MODES;
    match ((i / MAX_MODES) % 2 == 1, torsion) {
        (false, false) => "m",
        (true, false) => "m/s",
        (false, true) => "rad",
        (true, true) => "rad/s",
    }
}

fn derivative_unit(i: usize) -> &'static str {
    let torsion = i >= 4 * MAX_MODES;
    match ((i / MAX_MODES) % 2 == 1, torsion) {
        (false, false) => "m/s",
        (true, false) => "m/s2",
        (false, true) => "rad/s",
        (true, true) => "rad/s2",
    }
}
