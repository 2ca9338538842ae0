//! The configured boom: its equivalent section, the modes kept, and every
//! load projection precomputed once per configuration.

use crate::error::ParamError;
use crate::load::{Harmonic, LoadShape, RotorLoad, STRIPS};
use crate::modes::{ModeShape, Roots};
use crate::oscillator::Oscillator;
use crate::section::{BoomGeometry, Section};
use serde::{Deserialize, Serialize};

/// Largest number of modes a [`BoomConfig`] accepts.
pub const MAX_MODES: usize = 10;

/// Everything that defines a boom model (the FMU's parameters).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct BoomConfig {
    pub geometry: BoomGeometry,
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
            roots: Roots::Exact,
            modes: 4,
            zeta: 0.0,
            load_shape: LoadShape::HalfSine,
            rotor: RotorLoad::default(),
        }
    }
}

/// One mode with its projections: how each load drives it and how it shows.
#[derive(Clone, Debug, PartialEq)]
pub struct Mode {
    pub shape: ModeShape,
    pub oscillator: Oscillator,
    /// Modal force per newton of `F_z` [1/kg]: f_n = per_total · F_z.
    pub per_total: f64,
    /// Modal force per N/m on each strip.
    pub per_strip: [f64; STRIPS],
    /// Modal force per newton at the tip.
    pub per_tip: f64,
    /// Modal force amplitude of each rotor harmonic (index = order m).
    pub rotor: Vec<f64>,
    /// ∫₀¹ X dx̄ and ∫₀¹ x̄ X dx̄: the mode's inertia-load resultant and moment arm.
    pub area: f64,
    pub moment_arm: f64,
    /// X(1) and X at the strip centres.
    pub tip: f64,
    pub at_strips: [f64; STRIPS],
}

/// The boom ready to simulate.
#[derive(Clone, Debug, PartialEq)]
pub struct Boom {
    pub config: BoomConfig,
    pub section: Section,
    pub modes: Vec<Mode>,
    /// Harmonics of the rotor load's time factor (empty when disabled).
    pub harmonics: Vec<Harmonic>,
    /// Root strain per root moment, (D/2)/EI [1/(N·m)].
    pub strain_per_moment: f64,
}

impl Boom {
    pub fn new(config: BoomConfig) -> Result<Boom, ParamError> {
        let section = config.geometry.section()?;
        validate(&config)?;
        let harmonics = if config.rotor.enabled { config.rotor.harmonics() } else { Vec::new() };
        let modes = (1..=config.modes)
            .map(|n| Mode::new(ModeShape::nth(n, config.roots), &config, &section, &harmonics))
            .collect();
        let strain_per_moment = 0.5 * section.diameter / section.rigidity;
        Ok(Boom { config, section, modes, harmonics, strain_per_moment })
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

    /// Natural frequencies [Hz].
    pub fn frequencies(&self) -> Vec<f64> {
        self.modes.iter().map(|m| m.oscillator.omega / std::f64::consts::TAU).collect()
    }
}

fn validate(config: &BoomConfig) -> Result<(), ParamError> {
    let n = config.modes;
    ParamError::require("nModes", n as f64, (1..=MAX_MODES).contains(&n), "must be 1…10")?;
    let z = config.zeta;
    ParamError::require("zeta", z, z.is_finite() && (0.0..1.0).contains(&z), "must be in [0, 1)")?;
    config.rotor.validate()
}

impl Mode {
    fn new(shape: ModeShape, config: &BoomConfig, section: &Section, harmonics: &[Harmonic]) -> Mode {
        // f_n = (1/(m_L L)) ∫₀ᴸ F_L X_n dx = (1/m_L) ∫₀¹ F_L X_n dx̄
        let m_l = section.mass_per_length;
        let per_newton = 1.0 / (m_l * section.length);
        let half_sine = shape.half_sine_projection();
        let shape_projection = match config.load_shape {
            LoadShape::HalfSine => half_sine,
            LoadShape::Uniform => shape.integral(0.0, 1.0),
        };
        let width = 1.0 / STRIPS as f64;
        let per_strip = std::array::from_fn(|i| shape.integral(i as f64 * width, (i + 1) as f64 * width) / m_l);
        let rotor_scale = config.rotor.force_scale() * per_newton * half_sine;
        Mode {
            oscillator: Oscillator { omega: shape.omega_bar() / section.t0, zeta: config.zeta },
            per_total: per_newton * shape_projection,
            per_strip,
            per_tip: per_newton * shape.value(1.0),
            rotor: harmonics.iter().map(|h| rotor_scale * h.amplitude).collect(),
            area: shape.integral(0.0, 1.0),
            moment_arm: shape.first_moment(),
            tip: shape.value(1.0),
            at_strips: std::array::from_fn(|i| shape.value(Boom::strip_centre(i))),
            shape,
        }
    }
}
