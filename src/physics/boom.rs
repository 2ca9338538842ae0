//! The configured boom: its parameters, its root section, and a modal basis
//! for each family of motion — vertical and lateral bending, torsion —
//! with the rotor load projected on the vertical one.

use crate::error::ParamError;
use crate::loads::file::{BoomLoads, LoadsConfig};
use crate::loads::main_rotor::RotorLoad;
use crate::loads::periodic::Harmonic;
use crate::loads::periodic::PeriodicLoad;
use crate::loads::tail_rotor::TailRotor;
pub use crate::physics::basis::MAX_MODES;
use crate::physics::basis::{Basis, Component, Mode, Request, Side, Source};
use crate::physics::given::Given;
use crate::physics::load::LoadShape;
use crate::physics::model_file::{ModalModel, Model};
use crate::physics::modes::Roots;
use crate::physics::section::{BoomGeometry, Section};
use crate::physics::structure::{Plane, Structure, GAUGES};
use serde::{Deserialize, Serialize};
use std::sync::Arc;

/// Everything that defines a boom model (the FMU's parameters).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct BoomConfig {
    pub geometry: BoomGeometry,
    /// Taper, concentrated masses, root flexibility.
    pub structure: Structure,
    /// Strain-gauge stations, 0 ≤ x < L [m].
    pub gauges: [f64; GAUGES],
    pub roots: Roots,
    /// Bending modes kept in each plane, 1…MAX_MODES.
    pub modes: usize,
    /// Torsion modes kept, 1…MAX_MODES.
    pub torsion_modes: usize,
    /// Modal damping ratio ζ ∈ [0, 1).
    pub zeta: f64,
    /// Damping ratio of each family's modes, indexed `[Plane as usize][n]`
    /// (Vertical, Lateral, Torsion), entry n for that family's mode n + 1 as
    /// the initialisation log numbers them: with coupled modes, "lateral mode
    /// 2" is the second mode classified as lateral bending by its largest share
    /// of kinetic energy. Each in [0, 1) when given; None: `zeta`.
    #[serde(default)]
    pub mode_zeta: [[Option<f64>; MAX_MODES]; 3],
    pub load_shape: LoadShape,
    pub rotor: RotorLoad,
    /// The tail rotor's load: built in when enabled, and RotorLoad's outputs.
    pub tail_rotor: TailRotor,
    /// Where a run starts.
    pub start: Start,
    /// A modal model from a file: with one, the boom's structure (stations,
    /// mass, section, modes) is the file's, and `geometry`'s section, the
    /// structure, the mode counts and `roots` have no effect.
    #[serde(skip)]
    pub model: Option<Arc<Model>>,
    /// A periodic load file, its scale and the harmonics kept.
    #[serde(default)]
    pub loads: LoadsConfig,
}

/// Where a run starts (the FMU's `initialState`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum Start {
    /// At rest and undeflected: the paper's start (its beats come from it), and the default.
    #[default]
    Rest,
    /// At the static equilibrium of the loads at the start time, q = f/ω² and q̇ = 0: the held
    /// inputs, the built-in loads' constant parts and the root's accelerations.
    Static,
    /// On the steady periodic response to the built-in rotor loads, plus the static deflection
    /// under the rest: a damped run then has no start-up transient at all.
    Periodic,
}

impl Start {
    /// The FMU's `initialState` code: 1 at rest, 2 static equilibrium, 3 steady periodic.
    pub fn from_code(code: i32) -> Result<Start, ParamError> {
        match code {
            1 => Ok(Start::Rest),
            2 => Ok(Start::Static),
            3 => Ok(Start::Periodic),
            _ => Err(ParamError::new(
                "initialState",
                code.into(),
                "must be 1 (at rest), 2 (static equilibrium) or 3 (steady periodic)",
            )),
        }
    }
}

impl BoomConfig {
    /// The default boom's gauge stations as the same fractions of a boom of
    /// `length` (where a modal model file's gauges start) [m].
    pub fn default_gauges(length: f64) -> [f64; GAUGES] {
        let base = BoomConfig::default();
        base.gauges.map(|x| x / base.geometry.length * length)
    }

    /// What a basis is asked to hold beyond its structure, `modes` kept in each plane.
    fn request(&self, modes: [usize; 3]) -> Request<'_> {
        Request {
            modes,
            zeta: self.zeta,
            mode_zeta: &self.mode_zeta,
            roots: self.roots,
            load_shape: self.load_shape,
            gauges: &self.gauges,
            geometry: &self.geometry,
        }
    }
}

impl Default for BoomConfig {
    fn default() -> Self {
        BoomConfig {
            geometry: BoomGeometry::default(),
            structure: Structure::default(),
            gauges: [0.5, 1.0, 2.0, 3.0],
            roots: Roots::Exact,
            modes: 4,
            torsion_modes: 4,
            zeta: 0.0,
            mode_zeta: [[None; MAX_MODES]; 3],
            load_shape: LoadShape::HalfSine,
            rotor: RotorLoad::default(),
            tail_rotor: TailRotor::default(),
            start: Start::Rest,
            model: None,
            loads: LoadsConfig::default(),
        }
    }
}

/// The boom ready to simulate.
#[derive(Clone, Debug, PartialEq)]
pub struct Boom {
    pub config: BoomConfig,
    /// The root section (the equivalent uniform one for an untapered boom).
    pub section: Section,
    /// The modal basis of each family of planes that offset masses couple
    /// (a family per plane when every mass sits on the axis), in the order
    /// of their first planes.
    pub families: Vec<Arc<Basis>>,
    /// Harmonics of the rotor load's time factor (empty when disabled).
    pub harmonics: Vec<Harmonic>,
    /// The load file's harmonics and its load on each family (None without a file).
    pub loads: Option<BoomLoads>,
}

impl Boom {
    pub fn new(config: BoomConfig) -> Result<Boom, ParamError> {
        if let Some(model) = config.model.clone() {
            return Boom::given(config, &model.file);
        }
        let c = &config;
        let section = c.geometry.section()?;
        validate_structure(c, section.length)?;
        validate(c, section.length)?;
        let request = c.request([c.modes, c.modes, c.torsion_modes]);
        let s = &c.structure;
        let mut families: Vec<Arc<Basis>> = Vec::new();
        for planes in s.families() {
            // The lateral plane of a boom the same in both bending planes
            // takes the vertical one's modes, relabelled.
            let twin = planes == [Plane::Lateral] && s.bending_planes_alike() && c.mode_zeta[0] == c.mode_zeta[1];
            if let (true, Some(vertical)) = (twin, families.first().filter(|f| f.sides.len() == 1)) {
                families.push(Arc::new(vertical.relabelled(Plane::Lateral)));
                continue;
            }
            let layout = s.family_layout(&c.geometry, &planes)?;
            let closed_form = planes.len() == 1 && s.is_closed_form(planes[0]);
            let source = if closed_form { Source::ClosedForm } else { Source::Elements };
            families.push(Arc::new(Basis::new(&layout, source, &request)?));
        }
        let harmonics = if c.rotor.enabled { c.rotor.harmonics() } else { Vec::new() };
        let section = c.structure.layout(&c.geometry, Plane::Vertical)?.reference;
        let loads = c.loads.on_boom(&families, section.length, &c.rotor)?;
        Ok(Boom { config, section, families, harmonics, loads })
    }

    /// The boom of a modal model file: one family of all three planes, with
    /// every mode the file has, up to MAX_MODES counted in each plane.
    fn given(config: BoomConfig, file: &ModalModel) -> Result<Boom, ParamError> {
        let c = &config;
        validate(c, file.length)?;
        let given = Given::new(file);
        let basis = Basis::new(&given.family, Source::Given(given.modes), &c.request([MAX_MODES; 3]))?;
        // Numbers each in range can still overflow together (a generalised
        // mass of 1e-308, a length of 1e300): refused, not run as NaN.
        let why = "the file's numbers overflow the model together: check its generalised masses, length and masses";
        ParamError::require("modes.file", f64::NAN, basis.is_finite(), why)?;
        let harmonics = if c.rotor.enabled { c.rotor.harmonics() } else { Vec::new() };
        let families = vec![Arc::new(basis)];
        let loads = c.loads.on_boom(&families, file.length, &c.rotor)?;
        Ok(Boom { section: given.section, config, families, harmonics, loads })
    }

    /// The load file's periodic load on family `family`, if it loads any of its planes.
    pub fn load_file(&self, family: usize) -> Option<Arc<PeriodicLoad>> {
        self.loads.as_ref().and_then(|l| l.families.get(family).cloned().flatten())
    }

    /// The periodic loads on family `family`, side by side: the main
    /// rotor's on the vertical plane, the tail rotor's thrust on the lateral
    /// one and its torque on torsion (where each is on), then the load file's.
    pub fn periodic_loads(&self, family: usize) -> Vec<Arc<PeriodicLoad>> {
        let (basis, c) = (&self.families[family], &self.config);
        let on_side = |(side, s): (usize, &Side)| match s.plane {
            Plane::Vertical => c.rotor.on_family(&self.harmonics, basis, side),
            Plane::Lateral | Plane::Torsion => c.tail_rotor.on_family(basis, side),
        };
        let rotors = basis.sides.iter().enumerate().filter_map(on_side).map(Arc::new);
        rotors.chain(self.load_file(family)).collect()
    }

    /// The family carrying `plane`, and the side of it that is `plane`.
    pub fn place(&self, plane: Plane) -> (usize, usize) {
        self.families
            .iter()
            .enumerate()
            .find_map(|(f, b)| b.side_of(plane).map(|side| (f, side)))
            .expect("every plane is in a family")
    }

    /// The basis of the family carrying `plane`.
    pub fn basis(&self, plane: Plane) -> &Arc<Basis> {
        &self.families[self.place(plane).0]
    }

    /// What `plane`'s outputs read beyond the modes, its spectrum included.
    pub fn side(&self, plane: Plane) -> &Side {
        let (f, side) = self.place(plane);
        &self.families[f].sides[side]
    }

    /// The kept modes counted in `plane`, by frequency.
    pub fn modes(&self, plane: Plane) -> &[Mode] {
        let (f, side) = self.place(plane);
        let basis = &self.families[f];
        &basis.modes[basis.counted_in(side)]
    }

    /// The kept modes counted in `plane`, as that plane sees them.
    pub fn components(&self, plane: Plane) -> &[Component] {
        let (f, side) = self.place(plane);
        let basis = &self.families[f];
        &basis.components[side][basis.counted_in(side)]
    }

    /// Natural frequencies of the kept modes counted in `plane` [Hz].
    pub fn frequencies(&self, plane: Plane) -> Vec<f64> {
        self.modes(plane).iter().map(|m| m.oscillator.omega / std::f64::consts::TAU).collect()
    }

    /// The boom's mass with its concentrated masses [kg].
    pub fn total_mass(&self) -> f64 {
        self.side(Plane::Vertical).rigid[0]
    }

    /// N Ω t0, the paper's dimensionless blade-passage frequency.
    pub fn n_omega_bar(&self) -> f64 {
        let rotor = &self.config.rotor;
        self.section.dimensionless(rotor.blade_rate())
    }
}

/// Frequency margin to a rotor order below which a mode is flagged.
pub const PLACEMENT_MARGIN: f64 = 0.10;

/// A mode close to a rotor order: resonance risk.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NearOrder {
    pub plane: Plane,
    /// Mode number, from 1.
    pub mode: usize,
    /// Its natural frequency [Hz].
    pub frequency: f64,
    /// The rotor order (per rev) and its frequency [Hz].
    pub order: u32,
    pub order_frequency: f64,
    /// (f_mode − f_order)/f_order.
    pub margin: f64,
}

impl Boom {
    /// The kept modes of every family within ±10 % of the main rotor's
    /// 1/rev, N/rev or 2N/rev.
    pub fn near_rotor_orders(&self) -> Vec<NearOrder> {
        let rotor = &self.config.rotor;
        let orders = [1, rotor.blades, 2 * rotor.blades];
        let mut near = Vec::new();
        for plane in Plane::ALL {
            for (n, frequency) in self.frequencies(plane).into_iter().enumerate() {
                for order in orders {
                    let order_frequency = f64::from(order) * rotor.frequency;
                    let margin = (frequency - order_frequency) / order_frequency;
                    if margin.abs() <= PLACEMENT_MARGIN {
                        near.push(NearOrder { plane, mode: n + 1, frequency, order, order_frequency, margin });
                    }
                }
            }
        }
        near
    }
}

/// The parameters of the parametric boom's structure.
fn validate_structure(config: &BoomConfig, length: f64) -> Result<(), ParamError> {
    for (name, n) in [("nModes", config.modes), ("nModesTorsion", config.torsion_modes)] {
        ParamError::require(name, n as f64, (1..=MAX_MODES).contains(&n), "must be 1…10")?;
    }
    config.structure.validate(length)?;
    let generalised = !config.structure.is_uniform_clamped();
    let why = "the paper's rounded roots belong to the uniform clamped boom: \
               set paperRoots = false for a tapered boom, concentrated masses or a flexible root";
    ParamError::require("paperRoots", 1.0, !(generalised && config.roots == Roots::Paper), why)
}

/// The parameters every boom takes: damping, gauges, rotors.
fn validate(config: &BoomConfig, length: f64) -> Result<(), ParamError> {
    let z = config.zeta;
    ParamError::require("zeta", z, z.is_finite() && (0.0..1.0).contains(&z), "must be in [0, 1)")?;
    for (names, zetas) in MODE_ZETA_NAMES.iter().zip(&config.mode_zeta) {
        for (name, &z) in names.iter().zip(zetas) {
            if let Some(z) = z {
                ParamError::require(name, z, is_damping_ratio(z), "must be in [0, 1) (None: take zeta)")?;
            }
        }
    }
    const NAMES: [&str; GAUGES] = ["gauge[1].x", "gauge[2].x", "gauge[3].x", "gauge[4].x"];
    for (name, &x) in NAMES.iter().zip(&config.gauges) {
        let why = format!("a gauge must be on the boom, 0 <= x < L = {length} m");
        ParamError::require(name, x, x.is_finite() && (0.0..length).contains(&x), &why)?;
    }
    config.tail_rotor.validate()?;
    config.rotor.validate()
}

/// Whether `z` is a damping ratio the model takes, 0 ≤ ζ < 1.
pub fn is_damping_ratio(z: f64) -> bool {
    z.is_finite() && (0.0..1.0).contains(&z)
}

/// The FMU's names of [`BoomConfig::mode_zeta`], `[Plane as usize][n]`.
pub const MODE_ZETA_NAMES: [[&str; MAX_MODES]; 3] = [
    [
        "zeta_vert[1]",
        "zeta_vert[2]",
        "zeta_vert[3]",
        "zeta_vert[4]",
        "zeta_vert[5]",
        "zeta_vert[6]",
        "zeta_vert[7]",
        "zeta_vert[8]",
        "zeta_vert[9]",
        "zeta_vert[10]",
    ],
    [
        "zeta_lat[1]",
        "zeta_lat[2]",
        "zeta_lat[3]",
        "zeta_lat[4]",
        "zeta_lat[5]",
        "zeta_lat[6]",
        "zeta_lat[7]",
        "zeta_lat[8]",
        "zeta_lat[9]",
        "zeta_lat[10]",
    ],
    [
        "zeta_tor[1]",
        "zeta_tor[2]",
        "zeta_tor[3]",
        "zeta_tor[4]",
        "zeta_tor[5]",
        "zeta_tor[6]",
        "zeta_tor[7]",
        "zeta_tor[8]",
        "zeta_tor[9]",
        "zeta_tor[10]",
    ],
];
