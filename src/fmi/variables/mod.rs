//! The one table of the FMU's variables. Value references, names, units,
//! start values, causality, dependencies, the get/set dispatch and the
//! generated modelDescription.xml all come from here. The rows are built
//! in groups, each in a file of its own: the paper's boom, the RotorLoad
//! model, the real boom, the three axes, the Model Exchange states, where a
//! run starts and the tail rotor, and the coupled basis's parameters (the
//! masses' offsets, the damping per mode), and the modal model file.

use super::calls::Version;
use super::model::TAIL_BOOM;
use crate::error::ParamError;
use crate::physics::boom::{BoomConfig, MAX_MODES};
use crate::physics::load::Loads;
use crate::physics::load::{LoadShape, STRIPS};
use crate::physics::modes::Roots;
use crate::physics::structure::{Plane, GAUGES, MASSES};
use std::sync::Arc;

/// FMI base type of a variable.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    Real,
    Integer,
    Boolean,
    String,
}

impl Kind {
    /// The type's name in `version`'s API.
    pub fn name(self, version: Version) -> &'static str {
        match (self, version) {
            (Kind::Real, Version::Fmi2) => "Real",
            (Kind::Real, Version::Fmi3) => "Float64",
            (Kind::Integer, Version::Fmi2) => "Integer",
            (Kind::Integer, Version::Fmi3) => "Int32",
            (Kind::Boolean, _) => "Boolean",
            (Kind::String, _) => "String",
        }
    }
}

/// A value of any [`Kind`]. A String is shared, not copied: instance values
/// and FMU states hold it alike.
#[derive(Clone, Debug, PartialEq)]
pub enum Value {
    Real(f64),
    Integer(i32),
    Boolean(bool),
    String(Arc<str>),
}

impl Value {
    pub fn kind(&self) -> Kind {
        match self {
            Value::Real(_) => Kind::Real,
            Value::Integer(_) => Kind::Integer,
            Value::Boolean(_) => Kind::Boolean,
            Value::String(_) => Kind::String,
        }
    }

    /// The value as a number, for numeric parameters; NaN for a String.
    pub fn as_f64(&self) -> f64 {
        match self {
            Value::Real(v) => *v,
            Value::Integer(v) => (*v).into(),
            Value::Boolean(v) => f64::from(u8::from(*v)),
            Value::String(_) => f64::NAN,
        }
    }
}

/// As a message shows it: a number, true/false, or a quoted string.
impl std::fmt::Display for Value {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Value::Real(v) => write!(f, "{v}"),
            Value::Integer(v) => write!(f, "{v}"),
            Value::Boolean(v) => write!(f, "{v}"),
            Value::String(s) => write!(f, "{s:?}"),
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

    /// Its index in the loads' [`Components`](crate::physics::load::Components).
    pub fn component(self) -> u8 {
        match self {
            Load::Total => 0,
            Load::Strip(i) => Loads::FIRST_STRIP + i as u8,
            Load::Tip => Loads::TIP,
            Load::RootAcceleration => Loads::ROOT_MOTION,
            Load::RootAngular => Loads::ROOT_MOTION + 1,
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

/// Where an input's number lives: family `plane`'s loads, at index
/// `component` of their [`Components`](crate::physics::load::Components).
/// Every other variable has none. `run`: how many rows from this one on
/// hold the components that follow it, in order (an array of strips is one
/// run), so that a call setting them is one copy.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Slot {
    pub plane: u8,
    pub component: u8,
    pub run: u8,
}

impl Slot {
    pub const NONE: Slot = Slot { plane: u8::MAX, component: 0, run: 0 };

    /// The slots of `table`'s rows, by value reference.
    pub fn of_table(table: &[Variable]) -> Vec<Slot> {
        let mut slots = vec![Slot::NONE; table.len()];
        for (vr, v) in table.iter().enumerate().rev() {
            let Role::Input(input) = v.role else { continue };
            let (plane, component) = (input.plane as u8, input.load.component());
            let next = slots.get(vr + 1).filter(|s| s.plane == plane && s.component == component + 1);
            slots[vr] = Slot { plane, component, run: next.map_or(1, |s| s.run + 1) };
        }
        slots
    }

    #[inline(always)]
    pub fn is_input(self) -> bool {
        self.plane != u8::MAX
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
    /// Velocity at the centre of strip i, Σ φ(x_i) q̇ (appended after the releases before it).
    StripVelocity(Plane, usize),
    /// RotorWake: the wake's strip loads, induced velocities and rotor state.
    Wake(WakeOut),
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
            Output::TipVelocity(p) | Output::StripVelocity(p, _) => vel(p).collect(),
            Output::Modal(n) => vec![n],
            Output::TipAcceleration(p)
            | Output::RootMoment(p)
            | Output::RootShear(p)
            | Output::RootStrain(p)
            | Output::GaugeMoment(p, _)
            | Output::GaugeStrain(p, _) => both(p),
            Output::RootShearStress => both(Plane::Torsion),
            Output::RootStrainMax | Output::GaugeStrainMax(_) => [both(Plane::Vertical), both(Plane::Lateral)].concat(),
            Output::RotorTotal | Output::RotorStrip(_) | Output::TailThrust | Output::TailTorque | Output::Wake(_) => {
                Vec::new()
            }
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
            // The strip loads read the boom's strip velocities, both planes' inputs.
            Output::Wake(w) if w.fed() => BENDING,
            _ => &[],
        }
    }

    /// Whether the output feeds through from the inputs within a step.
    pub fn has_feedthrough(self) -> bool {
        !self.feedthrough().is_empty()
    }

    /// Whether the output is a strain or a stress, which needs the section.
    pub fn is_strain(self) -> bool {
        matches!(
            self,
            Output::RootStrain(_)
                | Output::RootShearStress
                | Output::RootStrainMax
                | Output::GaugeStrain(..)
                | Output::GaugeStrainMax(_)
        )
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
    /// The independent variable, the instance's time.
    Time,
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
    /// RotorWake's outputs: its parameters, and (true) its inputs.
    Wake(bool),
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
    /// A parameter of the parametric boom's structure (geometry, material,
    /// section, masses, root compliances, mode counts): a modal model file
    /// replaces it, so setting it with one in use draws a warning.
    pub structure: bool,
    /// RotorWake's parameters: how the value enters the wake's configuration.
    pub wake: Option<WakeApply>,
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

    fn structure(&mut self) -> &mut Self {
        self.structure = true;
        self
    }

    pub fn causality(&self) -> &'static str {
        match self.role {
            Role::Parameter { .. } => "parameter",
            Role::Input(_) => "input",
            Role::Output(_) => "output",
            Role::Calculated(_) => "calculatedParameter",
            Role::State(_) | Role::Derivative(_) => "local",
            Role::Time => "independent",
        }
    }

    pub fn variability(&self) -> &'static str {
        match self.role {
            Role::Parameter { tunable: true, .. } => "tunable",
            Role::Parameter { .. } | Role::Calculated(_) => "fixed",
            Role::Input(_) | Role::Output(_) | Role::State(_) | Role::Derivative(_) | Role::Time => "continuous",
        }
    }

    /// Whether the FMU computes the value (it cannot be set).
    pub fn is_computed(&self) -> bool {
        matches!(self.role, Role::Output(_) | Role::Calculated(_) | Role::State(_) | Role::Derivative(_) | Role::Time)
    }

    /// The `initial` attribute, where FMI allows a choice.
    pub fn initial(&self) -> Option<&'static str> {
        match self.role {
            Role::Parameter { .. } => Some("exact"),
            Role::Output(_) | Role::Calculated(_) | Role::State(_) | Role::Derivative(_) => Some("calculated"),
            Role::Input(_) | Role::Time => None,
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
            structure: false,
            wake: None,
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
        // At the start, an output depends on what its family starts from
        // (a static or periodic start: the loads and parameters), and then
        // also on the inputs it feeds through from.
        let planes = match out.feedthrough() {
            [] => out.states().first().map_or(&[][..], |&i| single(plane_of_state(i))),
            planes => planes,
        };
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
    time(&mut b);
    flight(&mut b);
    coupled(&mut b);
    modes_file(&mut b);
    strip_velocities(&mut b);
    loads_file(&mut b);
    b.0
}

/// The boom's velocity at each strip centre, for an aerodynamic model of the
/// strips to close the loop (RotorWake's w_dot and v_dot inputs).
fn strip_velocities(b: &mut Builder) {
    for (name, plane, what) in [("w_dot", Plane::Vertical, "Vertical"), ("v_dot", Plane::Lateral, "Lateral")] {
        for i in 0..STRIPS {
            let doc = format!(
                "{what} velocity at the centre of strip {} of 20, the modal sum of the mode shapes there times the modal rates",
                i + 1
            );
            b.output(format!("{name}[{}]", i + 1), "m/s", Some("mm/s"), Output::StripVelocity(plane, i), doc);
        }
    }
}

/// The independent variable, after the rows of the releases before it.
fn time(b: &mut Builder) {
    b.push("time", Kind::Real, Role::Time, "Simulation time").unit = Some("s");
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

pub mod arrays;
mod coupled;
mod depends;
mod exchange;
mod flight;
mod loads_file;
mod modes_file;
mod paper;
mod real_boom;
mod rotor;
mod three_axes;

use coupled::coupled;
pub use coupled::TAKE_ZETA;
use exchange::{model_exchange, single};
pub use exchange::{plane_of_state, state_name, velocity};
use flight::flight;
use loads_file::loads_file;
pub use loads_file::{LOADS_FILE, LOADS_HARMONICS, LOADS_PERIOD, LOADS_SCALE};
use modes_file::modes_file;
pub use modes_file::MODES_FILE;
use paper::{calculated, enable_rotor, geometry_parameters, inputs, model_parameters, outputs, rotor_parameters};
use real_boom::real_boom;
pub(super) use rotor::rotor_load;
pub mod rotor_wake;
pub(super) use rotor_wake::rotor_wake;
use rotor_wake::{WakeApply, WakeOut};
use three_axes::three_axes;
