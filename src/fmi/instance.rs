//! The model instance: the FMI semantics, common to FMI 2.0 and 3.0, in
//! safe Rust. It holds the variable values, runs the state machine's
//! transitions and delegates the physics to [`Simulation`]. The C ABI front
//! ends, one per FMI version, only guard and translate.

use super::calls::{Call, Version};
use super::model::Model;
use super::readout;

mod exchange;
mod inputs;
mod loads_file;
mod modes_file;
mod step;
mod values;
mod wake;
pub use super::calls::Phase;
pub use super::refusal::{refuse, Outcome, Refusal, Status};
use super::snapshot::Snapshot;
use super::variables::{Kind, Role, Value, Variable, LOADS_FILE};
use crate::loads::table::Samples;
use crate::physics::boom::{BoomConfig, MAX_MODES};
use crate::physics::load::{Components, Loads};
use crate::physics::model_file::Model as ModalModel;
use crate::physics::simulation::Simulation;
use crate::physics::structure::Plane;
use std::ffi::CString;
use std::path::PathBuf;
use std::sync::Arc;

/// Which FMI interface an instance serves.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Interface {
    ModelExchange,
    CoSimulation,
}

/// Log categories, as declared in modelDescription.xml.
pub const CATEGORIES: [(&str, &str); 4] = [
    ("logEvents", "Mode changes, parameter summaries and other events"),
    ("logStatusWarning", "Warnings"),
    ("logStatusError", "Rejected calls and arguments: the variable and value"),
    ("logStatusFatal", "Internal failures; the instance is unusable"),
];

/// Where the instance's messages go: (status, category, message).
pub type LogSink = Box<dyn Fn(Status, &str, &str)>;

pub struct Instance {
    pub name: String,
    model: &'static Model,
    interface: Interface,
    version: Version,
    phase: Phase,
    log: LogSink,
    logging_on: bool,
    enabled: [bool; CATEGORIES.len()],
    /// Values of parameters, by value reference (None elsewhere: an input's
    /// value is a number in `loads`, where the boom's loads are held).
    values: Vec<Option<Value>>,
    /// Held loads and their rates, per family (vertical, lateral, torsion).
    loads: [Components; 3],
    rates: [Loads; 3],
    start_time: f64,
    /// The boom; rebuilt when parameters change before step mode.
    sim: Option<Simulation>,
    /// RotorWake: the wake, built with `sim` (None for the other models).
    wake: Option<wake::WakeRun>,
    /// The FMU's resources folder, where a modal model file is looked up first.
    resources: Option<PathBuf>,
    /// The modal model `modes.file` names, read and checked (None: the
    /// parametric boom), and the one its start value names, read once at
    /// instantiation for a reset to return to.
    file: Option<Arc<ModalModel>>,
    start_file: Option<Arc<ModalModel>>,
    /// The periodic load file `loads.file` names, read and checked, and the one its start value names.
    load_file: Option<Arc<Samples>>,
    start_load_file: Option<Arc<Samples>>,
    /// By value reference: whether the master set the variable since
    /// instantiation or reset (a structure parameter set beside a modal
    /// model file draws a warning).
    set_by_master: Vec<bool>,
    /// What the last GetString handed out: valid until the next one.
    strings: Vec<CString>,
    /// FMI 3.0: the rows of the arrays a call names, kept between calls so
    /// that a step's array of inputs or outputs allocates nothing.
    rows: Vec<u32>,
}

impl Instance {
    /// A new instance of `model`; `resources`, the FMU's resources folder.
    /// A model whose `modes.file` starts non-empty needs
    /// [`Instance::read_start_file`] before use.
    pub fn new(
        name: String,
        model: &'static Model,
        (interface, version): (Interface, Version),
        resources: Option<PathBuf>,
        log: LogSink,
        logging_on: bool,
    ) -> Instance {
        let mut inst = Instance {
            name,
            model,
            interface,
            version,
            phase: Phase::Instantiated,
            log,
            logging_on,
            enabled: [true; CATEGORIES.len()],
            values: Vec::new(),
            loads: [[0.0; Loads::COMPONENTS]; 3],
            rates: [Loads::default(); 3],
            start_time: 0.0,
            sim: None,
            wake: None,
            resources,
            file: None,
            start_file: None,
            load_file: None,
            start_load_file: None,
            set_by_master: Vec::new(),
            strings: Vec::new(),
            rows: Vec::with_capacity(model.table().len()),
        };
        inst.reset();
        inst
    }

    pub fn model(&self) -> &'static Model {
        self.model
    }

    pub fn phase(&self) -> Phase {
        self.phase
    }

    pub fn interface(&self) -> Interface {
        self.interface
    }

    pub fn version(&self) -> Version {
        self.version
    }

    /// What `call` is named in this instance's FMI version.
    pub fn call_name(&self, call: Call) -> String {
        call.name(self.version)
    }

    /// The instance's time: the simulation's, or the start time before it exists.
    pub fn time(&self) -> f64 {
        self.sim.as_ref().map_or(self.start_time, Simulation::time)
    }

    /// Marks the instance unusable after an internal failure.
    pub fn poison(&mut self) {
        self.phase = Phase::Fatal;
    }

    /// Logs `message` when its category is on (errors and fatals always).
    pub fn log(&self, status: Status, message: &str) {
        let index = match status {
            Status::Ok | Status::Discard => 0,
            Status::Warning => 1,
            Status::Error => 2,
            Status::Fatal => 3,
        };
        if status >= Status::Error || (self.logging_on && self.enabled[index]) {
            (self.log)(status, CATEGORIES[index].0, message);
        }
    }

    pub fn set_debug_logging(&mut self, on: bool, categories: &[&str]) -> Outcome {
        let mut enabled = [categories.is_empty(); CATEGORIES.len()];
        for name in categories {
            match CATEGORIES.iter().position(|(c, _)| c == name) {
                Some(i) => enabled[i] = true,
                None => return refuse(format!("unknown log category \"{name}\"")),
            }
        }
        self.logging_on = on;
        self.enabled = enabled;
        Ok(())
    }

    pub fn setup_experiment(&mut self, start: f64, stop: Option<f64>) -> Outcome {
        if !start.is_finite() || stop.is_some_and(|s| !(s >= start)) {
            return refuse(format!("invalid experiment: start time {start}, stop time {stop:?}"));
        }
        self.start_time = start;
        Ok(())
    }

    pub fn enter_initialization_mode(&mut self) -> Outcome {
        self.phase = Phase::Initialization;
        Ok(())
    }

    /// Validates every parameter at once; on error nothing changes and the
    /// instance stays in initialization mode for the master to correct it.
    pub fn exit_initialization_mode(&mut self) -> Outcome {
        self.simulation()?;
        self.phase = match self.interface {
            Interface::CoSimulation => Phase::StepComplete,
            Interface::ModelExchange => Phase::EventMode,
        };
        let sim = self.sim.as_ref().expect("built by simulation()");
        let boom = sim.boom();
        if self.model.wake {
            let message = self.wake_summary();
            self.log(Status::Ok, &message);
            return Ok(());
        }
        if !self.model.has_inputs {
            // RotorLoad: a load source, with no boom of its own to report.
            let message = readout::rotor_summary(&boom.config, self.start_time);
            self.log(Status::Ok, &message);
            return Ok(());
        }
        let (summary, warnings) = (readout::summary(boom, self.start_time), readout::placement_warnings(boom));
        self.log(Status::Ok, &summary);
        for w in &warnings {
            self.log(Status::Warning, w);
        }
        self.report_model_file(boom);
        self.report_load_file(boom);
        Ok(())
    }

    pub fn terminate(&mut self) -> Outcome {
        self.phase = Phase::Terminated;
        Ok(())
    }

    /// Back to the freshly instantiated state with start values.
    pub fn reset(&mut self) {
        self.values = self.model.table().iter().map(parameter_start).collect();
        self.file = self.start_file.clone();
        self.load_file = self.start_load_file.clone();
        self.set_by_master = vec![false; self.values.len()];
        self.loads = [[0.0; Loads::COMPONENTS]; 3];
        self.rates = [Loads::default(); 3];
        self.start_time = 0.0;
        self.sim = None;
        self.wake = None;
        self.phase = Phase::Instantiated;
    }

    /// The simulation, built from the current parameters when needed.
    fn simulation(&mut self) -> Outcome<&mut Simulation> {
        if self.sim.is_none() {
            let files = (self.file.as_ref(), self.load_file.as_ref());
            let mut sim = build(self.model, (&self.values, files), self.start_time, &self.held_loads())?;
            for plane in Plane::ALL {
                sim.plane_mut(plane).set_load_rates(&self.rates[plane as usize]);
            }
            // RotorWake's parameters are checked with the boom's, the wake built beside it.
            self.wake = self.build_wake()?;
            self.sim = Some(sim);
        }
        Ok(self.sim.as_mut().expect("just built"))
    }

    fn variable(&self, vr: u32, kind: Kind) -> Outcome<&'static Variable> {
        match self.model.by_vr(vr) {
            Some(v) if v.kind == kind => Ok(v),
            Some(v) => refuse(format!(
                "value reference {vr} is {}, of type {}, not {}",
                v.name,
                v.kind.name(self.version),
                kind.name(self.version)
            )),
            None => refuse(format!("unknown value reference {vr}")),
        }
    }

    pub fn snapshot(&self) -> Snapshot {
        if let Some(sim) = &self.sim {
            debug_assert!(Plane::ALL.iter().all(|&p| sim.plane(p).loads().components() == self.loads[p as usize]));
        }
        Snapshot {
            model: self.model.hash(),
            modes_digest: self.file.as_ref().map(|m| m.digest),
            phase: self.phase,
            start_time: self.start_time,
            values: self.values_with_inputs(),
            loads: self.held_loads(),
            rates: self.rates,
            boom: self.sim.as_ref().map(|s| s.state().clone()),
        }
    }

    /// Restores a snapshot; a snapshot that does not fit changes nothing.
    pub fn restore(&mut self, snap: &Snapshot) -> Outcome {
        if snap.model != self.model.hash() {
            return refuse(format!("the FMU state is not of a {} instance", self.model.identifier));
        }
        self.check_state_model(snap)?;
        self.check_state_loads(snap)?;
        let exchange_phase = matches!(snap.phase, Phase::EventMode | Phase::ContinuousTime);
        let cs_phase = snap.phase == Phase::StepComplete;
        if (exchange_phase && self.interface == Interface::CoSimulation)
            || (cs_phase && self.interface == Interface::ModelExchange)
        {
            return refuse(format!(
                "an FMU state in {} does not fit a {:?} instance",
                snap.phase.name(),
                self.interface
            ));
        }
        if snap.boom.is_none() && (snap.phase.is_running() || snap.phase == Phase::Terminated) {
            return refuse(format!("FMU state in {} has no boom state", snap.phase.name()));
        }
        let sim = match &snap.boom {
            Some(state) => {
                // The same parameters make the same boom: reuse it rather than
                // compute its modes again (a master iterating a step restores often).
                let mut sim = match &self.sim {
                    Some(sim) if self.same_parameters(&snap.values) => sim.clone(),
                    _ => {
                        let files = (self.file.as_ref(), self.load_file.as_ref());
                        build(self.model, (&snap.values, files), snap.start_time, &snap.loads)?
                    }
                };
                sim.set_state(state.clone()).map_err(param_refusal)?;
                Some(sim)
            }
            None => None,
        };
        self.values =
            self.model.table().iter().zip(&snap.values).map(|(v, x)| x.clone().filter(|_| !is_input(v))).collect();
        // RotorWake's wake is rebuilt from the parameters (momentum inflow holds no state).
        self.wake = if sim.is_some() { self.build_wake()? } else { None };
        self.sim = sim;
        self.loads = snap.loads.map(|l| l.components());
        self.rates = snap.rates;
        self.start_time = snap.start_time;
        self.phase = snap.phase;
        Ok(())
    }
}

impl Instance {
    /// The loads held, per family.
    fn held_loads(&self) -> [Loads; 3] {
        self.loads.each_ref().map(Loads::of_components)
    }

    /// The value table with the inputs' values filled in from the held
    /// loads, as an FMU state stores it.
    fn values_with_inputs(&self) -> Vec<Option<Value>> {
        let value = |(v, x): (&Variable, &Option<Value>)| match v.role {
            Role::Input(input) => Some(Value::Real(self.input(input))),
            _ => x.clone(),
        };
        self.model.table().iter().zip(&self.values).map(value).collect()
    }

    /// Whether `values` hold the parameter values this instance holds.
    fn same_parameters(&self, values: &[Option<Value>]) -> bool {
        let params = self.model.table().iter().filter(|v| matches!(v.role, Role::Parameter { .. }));
        params.map(|v| v.vr as usize).all(|i| self.values[i] == values[i])
    }
}

/// A variable's start value in the value table: a parameter's; an input's
/// value lives in the held loads, not here.
fn parameter_start(v: &Variable) -> Option<Value> {
    v.start.clone().filter(|_| !is_input(v))
}

fn is_input(v: &Variable) -> bool {
    matches!(v.role, Role::Input(_))
}

/// A refusal of the boom, naming the load file where it is the file's.
fn load_file_refusal(model: &Model, values: &[Option<Value>], e: crate::error::ParamError) -> Refusal {
    let name = model.by_name(LOADS_FILE).and_then(|v| values[v.vr as usize].clone());
    match name {
        Some(Value::String(name)) if e.name == LOADS_FILE => Refusal {
            status: Status::Error,
            message: format!("{}: {}", crate::fmi::loads_file::quoted(&name), e.reason),
        },
        _ => param_refusal(e),
    }
}

pub(super) fn param_refusal(e: crate::error::ParamError) -> Refusal {
    Refusal { status: Status::Error, message: e.to_string() }
}

/// A modal model file and a load file, each read and checked (None: none).
pub(super) type Files<'a> = (Option<&'a Arc<ModalModel>>, Option<&'a Arc<Samples>>);

/// The boom configuration the parameter values and the files describe.
pub(super) fn config(model: &Model, values: &[Option<Value>], (file, loads): Files) -> Outcome<BoomConfig> {
    let mut config = (model.base)();
    for var in model.table() {
        if let (Role::Parameter { apply, .. }, Some(value)) = (var.role, &values[var.vr as usize]) {
            apply(&mut config, value.clone()).map_err(param_refusal)?;
        }
    }
    config.model = file.cloned();
    config.loads.file = loads.cloned();
    Ok(config)
}

/// A boom at rest at `start` under `loads`, from the parameter values and the modal model file.
fn build(
    model: &Model,
    (values, files): (&[Option<Value>], Files),
    start: f64,
    loads: &[Loads; 3],
) -> Outcome<Simulation> {
    let file = files.0;
    let sim = Simulation::new(config(model, values, files)?);
    let mut sim = sim.map_err(|e| load_file_refusal(model, values, e))?;
    // Finite parameters can still overflow the beam data (say L = 1e308). A
    // modal model file's section is its own: it may lack some (NaN), and the
    // parameters named below make none of it.
    let boom = sim.boom();
    let sec = &boom.section;
    let beam = [("D", sec.diameter), ("m_L", sec.mass_per_length), ("EI", sec.rigidity), ("t0", sec.t0)];
    let beam = beam.into_iter().map(|(n, x)| (n.to_string(), x)).chain([("GJ".into(), sec.torsion_rigidity)]);
    let beam = beam.filter(|_| file.is_none());
    let frequencies = [("f", Plane::Vertical), ("f_lat", Plane::Lateral), ("f_tor", Plane::Torsion)]
        .into_iter()
        .flat_map(|(name, p)| {
            boom.frequencies(p).into_iter().enumerate().map(move |(n, f)| (format!("{name}[{}]", n + 1), f))
        });
    for (name, x) in beam.chain(frequencies) {
        if !(x.is_finite() && x > 0.0) {
            return refuse(format!(
                "the parameters give {name} = {x}: out of range (check L, D1, D2, delta, delta_s, L_s, E, G, rho_b, m_c, gamma)"
            ));
        }
    }
    sim.set_time(start);
    for plane in Plane::ALL {
        sim.plane_mut(plane).set_loads(&loads[plane as usize]);
    }
    sim.apply_start().map_err(param_refusal)?;
    Ok(sim)
}

const _: () = assert!(MAX_MODES == 10, "the variable table declares q[1..10] and f[1..10]");
