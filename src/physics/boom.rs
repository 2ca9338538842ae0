//! The configured boom: its modal basis — the modes kept, each with every
//! load projection and inertia weight precomputed once per configuration —
//! and the stations where loads are read. The simulation consumes this
//! basis and never asks how its modes were found.

use crate::error::ParamError;
use crate::physics::load::{Harmonic, LoadShape, RotorLoad, STRIPS};
use crate::physics::fe::{self, Mesh};
use crate::physics::modes::{ModeShape, Roots};
use crate::physics::oscillator::Oscillator;
use crate::physics::section::{BoomGeometry, Section};
use crate::physics::shape::Shape;
use crate::physics::structure::{Layout, Lumped, Structure, GAUGES};
use serde::{Deserialize, Serialize};
use std::f64::consts::{PI, TAU};

/// Largest number of modes a [`BoomConfig`] accepts.
pub const MAX_MODES: usize = 10;

/// Everything that defines a boom model (the FMU's parameters).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct BoomConfig {
    pub geometry: BoomGeometry,
    /// Taper, concentrated masses, root flexibility.
    pub structure: Structure,
    /// Strain-gauge stations, 0 ≤ x < L [m].
    pub gauges: [f64; GAUGES],
    pub roots: Roots,
    /// Modes kept, 1…MAX_MODES.
    pub modes: usize,
    /// Modal damping ratio ζ ∈ [0, 1).
    pub zeta: f64,
    pub load_shape: LoadShape,
    pub rotor: RotorLoad,
}

impl Default for BoomConfig {
    fn default() -> Self {
        BoomConfig {
            geometry: BoomGeometry::default(),
            structure: Structure::default(),
            gauges: [0.5, 1.0, 2.0, 3.0],
            roots: Roots::Exact,
            modes: 4,
            zeta: 0.0,
            load_shape: LoadShape::HalfSine,
            rotor: RotorLoad::default(),
        }
    }
}

/// One mode with its projections: how each load drives it and how it shows.
/// Projections are per unit load, in the modal equation
/// q̈ + 2ζω q̇ + ω² q = f, f = ∫ F φ dx / (m_ref L), m_ref the root's m_L.
#[derive(Clone, Debug, PartialEq)]
pub struct Mode {
    pub shape: Shape,
    pub oscillator: Oscillator,
    /// Modal force per newton of `F_z` [1/kg]: f_n = per_total · F_z.
    pub per_total: f64,
    /// Modal force per N/m on each strip.
    pub per_strip: [f64; STRIPS],
    /// Modal force per newton at the tip.
    pub per_tip: f64,
    /// Modal force amplitude of each rotor harmonic (index = order m).
    pub rotor: Vec<f64>,
    /// Modal force per m/s² of root acceleration and per rad/s² of root
    /// angular acceleration: the base motion's inertia load, projected.
    pub per_base: [f64; 2],
    /// Inertia-load resultant and its moment about the root per unit q̈, in
    /// units of m_ref L and m_ref L²: ∫ρφ dx̄ + Σμφ(x̄_k), and
    /// ∫x̄ρφ dx̄ + Σ(μ x̄_k φ(x̄_k) + j φ′(x̄_k)).
    pub area: f64,
    pub moment_arm: f64,
    /// The same moment about each gauge station, of what lies outboard.
    pub gauge_arm: [f64; GAUGES],
    /// φ(1) and φ at the strip centres.
    pub tip: f64,
    pub at_strips: [f64; STRIPS],
}

/// A station where the bending moment is read (a strain gauge).
#[derive(Clone, Debug, PartialEq)]
pub struct Station {
    /// x [m].
    pub x: f64,
    /// Bottom-fibre strain per moment there, (D/2)/EI [1/(N·m)].
    pub strain_per_moment: f64,
    /// Moment about the station of unit loads outboard: per newton of `F_z`,
    /// per N/m on each strip, per newton at the tip, per newton of rotor load.
    pub per_total: f64,
    pub per_strip: [f64; STRIPS],
    pub per_tip: f64,
    pub per_rotor: f64,
    /// Outboard rigid-body moments about the station: ∫(x − s) m dx + ΣM(x_k − s)
    /// [kg·m] and ∫(x − s) x m dx + ΣM(x_k − s)x_k + ΣJ [kg·m²].
    pub rigid: [f64; 2],
}

/// The boom ready to simulate.
#[derive(Clone, Debug, PartialEq)]
pub struct Boom {
    pub config: BoomConfig,
    /// The root section (the equivalent uniform one for an untapered boom).
    pub section: Section,
    pub modes: Vec<Mode>,
    /// Natural frequencies of the first MAX_MODES modes, kept or not [Hz].
    pub spectrum: Vec<f64>,
    /// Harmonics of the rotor load's time factor (empty when disabled).
    pub harmonics: Vec<Harmonic>,
    /// Root strain per root moment, (D/2)/EI [1/(N·m)].
    pub strain_per_moment: f64,
    /// Mass, first and second mass moment about the root, concentrated
    /// masses and their rotary inertia included [kg, kg·m, kg·m²].
    pub rigid: [f64; 3],
    pub gauges: Vec<Station>,
}

impl Boom {
    pub fn new(config: BoomConfig) -> Result<Boom, ParamError> {
        let layout = config.structure.layout(&config.geometry)?;
        validate(&config, layout.reference.length)?;
        let harmonics = if config.rotor.enabled { config.rotor.harmonics() } else { Vec::new() };
        let (spectrum, shapes) = basis(&config, &layout)?;
        let section = layout.reference.clone();
        let modes = shapes
            .into_iter()
            .map(|(omega, shape)| Mode::new(shape, omega, &config, &layout, &harmonics))
            .collect();
        let strain_per_moment = 0.5 * section.diameter / section.rigidity;
        let gauges = config.gauges.iter().map(|&x| Station::new(x, &config, &layout)).collect::<Result<_, _>>()?;
        let rigid = layout.mass_moments();
        Ok(Boom { config, section, modes, spectrum, harmonics, strain_per_moment, rigid, gauges })
    }

    /// Strip centres x̄_i = (i − ½)/20.
    pub fn strip_centre(i: usize) -> f64 {
        (i as f64 + 0.5) / STRIPS as f64
    }

    /// Blade-passage angle θ(t) = φ + NΩt of the rotor load.
    pub fn rotor_angle(&self, t: f64) -> f64 {
        let rotor = &self.config.rotor;
        rotor.phase + f64::from(rotor.blades) * rotor.angular_speed() * t
    }

    /// N Ω t0, the paper's dimensionless blade-passage frequency.
    pub fn n_omega_bar(&self) -> f64 {
        let rotor = &self.config.rotor;
        self.section.dimensionless(f64::from(rotor.blades) * rotor.angular_speed())
    }

    /// Natural frequencies of the modes kept [Hz].
    pub fn frequencies(&self) -> Vec<f64> {
        self.modes.iter().map(|m| m.oscillator.omega / TAU).collect()
    }
}

/// Frequency margin to a rotor order below which a mode is flagged.
pub const PLACEMENT_MARGIN: f64 = 0.10;

/// A mode close to a rotor order: resonance risk.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NearOrder {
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
    /// The kept modes within ±10 % of the main rotor's 1/rev, N/rev or 2N/rev.
    pub fn near_rotor_orders(&self) -> Vec<NearOrder> {
        let rotor = &self.config.rotor;
        let orders = [1, rotor.blades, 2 * rotor.blades];
        let mut near = Vec::new();
        for (n, frequency) in self.frequencies().into_iter().enumerate() {
            for order in orders {
                let order_frequency = f64::from(order) * rotor.frequency;
                let margin = (frequency - order_frequency) / order_frequency;
                if margin.abs() <= PLACEMENT_MARGIN {
                    near.push(NearOrder { mode: n + 1, frequency, order, order_frequency, margin });
                }
            }
        }
        near
    }
}

/// The first MAX_MODES natural frequencies [Hz], and the kept modes' ω and
/// shapes: in closed form for the uniform clamped boom, numerically otherwise.
fn basis(config: &BoomConfig, layout: &Layout) -> Result<(Vec<f64>, Vec<(f64, Shape)>), ParamError> {
    let t0 = layout.reference.t0;
    if config.structure.is_uniform_clamped() {
        let spectrum = (1..=MAX_MODES).map(|n| crate::physics::modes::root(n, config.roots)).map(|a| a * a / t0 / TAU);
        let shapes = (1..=config.modes)
            .map(|n| ModeShape::nth(n, config.roots))
            .map(|s| (s.omega_bar() / t0, Shape::Cantilever(s)));
        return Ok((spectrum.collect(), shapes.collect()));
    }
    let why = "the boom's element model is singular or overflows: check the masses, their inertias and the root compliance";
    let modes = fe::modes(layout, Mesh::default(), MAX_MODES).ok_or_else(|| ParamError::new("taper", 0.0, why))?;
    let spectrum = modes.iter().map(|(lambda, _)| lambda.sqrt() / t0 / TAU).collect();
    let shapes = modes.into_iter().take(config.modes).map(|(lambda, m)| (lambda.sqrt() / t0, Shape::Numerical(m)));
    Ok((spectrum, shapes.collect()))
}

fn validate(config: &BoomConfig, length: f64) -> Result<(), ParamError> {
    let n = config.modes;
    ParamError::require("nModes", n as f64, (1..=MAX_MODES).contains(&n), "must be 1…10")?;
    let z = config.zeta;
    ParamError::require("zeta", z, z.is_finite() && (0.0..1.0).contains(&z), "must be in [0, 1)")?;
    config.structure.validate(length)?;
    const NAMES: [&str; GAUGES] = ["gauge[1].x", "gauge[2].x", "gauge[3].x", "gauge[4].x"];
    for (name, &x) in NAMES.iter().zip(&config.gauges) {
        let why = format!("a gauge must be on the boom, 0 <= x < L = {length} m");
        ParamError::require(name, x, x.is_finite() && (0.0..length).contains(&x), &why)?;
    }
    let generalised = !config.structure.is_uniform_clamped();
    let why = "the paper's rounded roots belong to the uniform clamped boom: \
               set paperRoots = false for a tapered boom, concentrated masses or a flexible root";
    ParamError::require("paperRoots", 1.0, !(generalised && config.roots == Roots::Paper), why)?;
    config.rotor.validate()
}

impl Mode {
    fn new(shape: Shape, omega: f64, config: &BoomConfig, layout: &Layout, harmonics: &[Harmonic]) -> Mode {
        // f_n = (1/(m_L L)) ∫₀ᴸ F_L X_n dx = (1/m_L) ∫₀¹ F_L X_n dx̄
        let section = &layout.reference;
        let m_l = section.mass_per_length;
        let per_newton = 1.0 / (m_l * section.length);
        let half_sine = shape.half_sine();
        let shape_projection = match config.load_shape {
            LoadShape::HalfSine => half_sine,
            LoadShape::Uniform => shape.integral(0.0, 1.0),
        };
        let width = 1.0 / STRIPS as f64;
        let per_strip = std::array::from_fn(|i| shape.integral(i as f64 * width, (i + 1) as f64 * width) / m_l);
        let rotor_scale = config.rotor.force_scale() * per_newton * half_sine;
        let area = lumped_sum(&layout.masses, shape.mass_integral(0.0), |m| m.mass * shape.value(m.station));
        let moment_arm = outboard_moment(&shape, &layout.masses, 0.0);
        let length = section.length;
        Mode {
            oscillator: Oscillator { omega, zeta: config.zeta },
            per_total: per_newton * shape_projection,
            per_strip,
            per_tip: per_newton * shape.value(1.0),
            rotor: harmonics.iter().map(|h| rotor_scale * h.amplitude).collect(),
            per_base: [-area, -length * moment_arm],
            area,
            moment_arm,
            gauge_arm: std::array::from_fn(|g| outboard_moment(&shape, &layout.masses, config.gauges[g] / length)),
            tip: shape.value(1.0),
            at_strips: std::array::from_fn(|i| shape.value(Boom::strip_centre(i))),
            shape,
        }
    }
}

/// `start` plus the lumped masses' terms, adding nothing when there are none.
fn lumped_sum(masses: &[Lumped], start: f64, term: impl Fn(&Lumped) -> f64) -> f64 {
    masses.iter().fold(start, |sum, m| sum + term(m))
}

/// Moment about x̄ = s of the inertia load per unit q̈ outboard of s, in units of m_ref L².
fn outboard_moment(shape: &Shape, masses: &[Lumped], s: f64) -> f64 {
    let outboard = masses.iter().filter(|m| m.station > s).copied().collect::<Vec<_>>();
    lumped_sum(&outboard, shape.mass_moment(s), |m| {
        m.mass * (m.station - s) * shape.value(m.station) + m.rotary * shape.slope(m.station)
    })
}

impl Station {
    fn new(x: f64, config: &BoomConfig, layout: &Layout) -> Result<Station, ParamError> {
        let length = layout.reference.length;
        let s = x / length;
        let section =
            if config.structure.taper { config.geometry.tapered_section(s)? } else { layout.reference.clone() };
        // ∫_s^1 (x̄ − s) ½π sin(πx̄) dx̄ = (1 − s)/2 − sin(πs)/(2π), and (1 − s)²/2 uniform.
        let half_sine = length * (0.5 * (1.0 - s) - (PI * s).sin() / TAU);
        let per_total = match config.load_shape {
            LoadShape::HalfSine => half_sine,
            LoadShape::Uniform => 0.5 * length * (1.0 - s).powi(2),
        };
        let width = length / STRIPS as f64;
        let per_strip = std::array::from_fn(|i| {
            let (a, b) = ((i as f64 * width).max(x), ((i + 1) as f64 * width).max(x));
            0.5 * ((b - x).powi(2) - (a - x).powi(2))
        });
        let [r0, r1] = layout.density;
        let (m_ref, l) = (layout.reference.mass_per_length, length);
        // ∫_s^1 (x̄ − s)(r0 + r1 x̄) x̄ᵏ dx̄, k = 0, 1: polynomials, exact by 3-point Gauss.
        let rule = gauss_quad::GaussLegendre::new(3).expect("3 points");
        let moment = |k: i32| rule.integrate(s, 1.0, |u| (u - s) * (r0 + r1 * u) * u.powi(k));
        let outboard: Vec<&Lumped> = layout.masses.iter().filter(|m| m.station > s).collect();
        let lumped = |k: i32| outboard.iter().map(|m| m.mass * (m.station - s) * m.station.powi(k)).sum::<f64>();
        let rotary: f64 = outboard.iter().map(|m| m.rotary).sum();
        let scale = m_ref * l * l;
        Ok(Station {
            x,
            strain_per_moment: 0.5 * section.diameter / section.rigidity,
            per_total,
            per_strip,
            per_tip: length - x,
            per_rotor: half_sine,
            rigid: [scale * (moment(0) + lumped(0)), scale * l * (moment(1) + lumped(1) + rotary)],
        })
    }
}
