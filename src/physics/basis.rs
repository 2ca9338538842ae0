//! A modal basis: the modes of one family (vertical or lateral bending, or
//! torsion), each with every load projection and inertia weight
//! precomputed, and the stations where loads are read. The simulation
//! consumes a basis and never asks how its modes were found.

use crate::error::ParamError;
use crate::physics::fe::{self, Mesh};
use crate::physics::load::{LoadShape, STRIPS};
use crate::physics::modes::{self, ModeShape, Roots};
use crate::physics::oscillator::Oscillator;
use crate::physics::section::BoomGeometry;
use crate::physics::shape::Shape;
use crate::physics::structure::{Layout, Lumped, Operator, Scale};
use std::f64::consts::{PI, TAU};

/// Largest number of modes a family keeps.
pub const MAX_MODES: usize = 10;

/// One mode with its projections: how each load drives it and how it shows.
/// Projections are per unit load, in the modal equation
/// q̈ + 2ζω q̇ + ω² q = f, f = ∫ F φ dx / (m_ref L), m_ref the root's mass
/// per length (its polar inertia per length in torsion).
#[derive(Clone, Debug, PartialEq)]
pub struct Mode {
    pub shape: Shape,
    pub oscillator: Oscillator,
    /// Modal force per newton of the total load (`F_z`, `F_y`) [1/kg].
    pub per_total: f64,
    /// Modal force per N/m (N·m/m in torsion) on each strip.
    pub per_strip: [f64; STRIPS],
    /// Modal force per newton (N·m in torsion) at the tip.
    pub per_tip: f64,
    /// ∫₀¹ ½π sin(πx̄) φ dx̄: the projection of the half-sine shape (the rotor load's).
    pub half_sine: f64,
    /// Modal force per unit root acceleration and per unit root angular
    /// acceleration: the base motion's inertia load, projected.
    pub per_base: [f64; 2],
    /// Inertia-load resultant and its moment about the root per unit q̈, in
    /// units of m_ref L and m_ref L²: ∫ρφ dx̄ + Σμφ(x̄_k), and
    /// ∫x̄ρφ dx̄ + Σ(μ x̄_k φ(x̄_k) + j φ′(x̄_k)).
    pub area: f64,
    pub moment_arm: f64,
    /// The same moment about each gauge station, of what lies outboard.
    pub gauge_arm: Vec<f64>,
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
    /// Moment about the station of unit loads outboard: per newton of the
    /// total load, per N/m on each strip, per newton at the tip, per newton
    /// of half-sine load (the rotor's).
    pub per_total: f64,
    pub per_strip: [f64; STRIPS],
    pub per_tip: f64,
    pub per_rotor: f64,
    /// Outboard rigid-body moments about the station: ∫(x − s) m dx + ΣM(x_k − s)
    /// [kg·m] and ∫(x − s) x m dx + ΣM(x_k − s)x_k + ΣJ [kg·m²].
    pub rigid: [f64; 2],
}

/// The modes of one family and everything the simulation reads of them.
#[derive(Clone, Debug, PartialEq)]
pub struct Basis {
    pub modes: Vec<Mode>,
    /// Natural frequencies of the first MAX_MODES modes, kept or not [Hz].
    pub spectrum: Vec<f64>,
    /// Whether the modes are the closed-form ones.
    pub closed_form: bool,
    /// The family's mass (polar inertia in torsion) per length at the root, and L.
    pub mass_per_length: f64,
    pub length: f64,
    /// Mass, first and second mass moment about the root, concentrated
    /// masses and their rotary inertia included [kg, kg·m, kg·m²]; in
    /// torsion the first is the total polar inertia [kg·m²].
    pub rigid: [f64; 3],
    /// Root strain per root moment, (D/2)/EI [1/(N·m)]; in torsion the Bredt
    /// shear stress per torque, 1/(2Aδ) with A = πD²/4 [1/m³].
    pub stress_per_load: f64,
    pub gauges: Vec<Station>,
}

/// What a basis is asked to hold beyond its structure.
pub struct Request<'a> {
    pub modes: usize,
    pub zeta: f64,
    pub roots: Roots,
    pub load_shape: LoadShape,
    /// Gauge stations [m] (bending only).
    pub gauges: &'a [f64],
    /// The geometry, for the gauge sections of a tapered boom.
    pub geometry: &'a BoomGeometry,
    pub taper: bool,
}

impl Basis {
    /// The modes of `layout`: in closed form when `closed_form`, numerically otherwise.
    pub fn new(layout: &Layout, closed_form: bool, request: &Request) -> Result<Basis, ParamError> {
        let (spectrum, shapes) = shapes(layout, closed_form, request)?;
        let modes = shapes.into_iter().map(|(omega, shape)| Mode::new(shape, omega, layout, request)).collect();
        let sec = &layout.reference;
        let stress_per_load = match layout.operator {
            Operator::Bending => 0.5 * sec.diameter / sec.rigidity,
            Operator::Torsion => 1.0 / (2.0 * PI / 4.0 * sec.diameter * sec.diameter * request.geometry.skin),
        };
        let gauges = match layout.operator {
            Operator::Bending => {
                request.gauges.iter().map(|&x| Station::new(x, layout, request)).collect::<Result<_, _>>()?
            }
            Operator::Torsion => Vec::new(),
        };
        Ok(Basis {
            modes,
            spectrum,
            closed_form,
            mass_per_length: layout.scale.mass,
            length: sec.length,
            rigid: layout.mass_moments(),
            stress_per_load,
            gauges,
        })
    }

    /// Natural frequencies of the modes kept [Hz].
    pub fn frequencies(&self) -> Vec<f64> {
        self.modes.iter().map(|m| m.oscillator.omega / TAU).collect()
    }
}

/// The first MAX_MODES natural frequencies [Hz], and the kept modes' ω and shapes.
fn shapes(layout: &Layout, closed_form: bool, r: &Request) -> Result<(Vec<f64>, Vec<(f64, Shape)>), ParamError> {
    let t0 = layout.scale.t0;
    if closed_form {
        return Ok(match layout.operator {
            Operator::Bending => {
                let spectrum = (1..=MAX_MODES).map(|n| modes::root(n, r.roots)).map(|a| a * a / t0 / TAU);
                let shapes = (1..=r.modes)
                    .map(|n| ModeShape::nth(n, r.roots))
                    .map(|s| (s.omega_bar() / t0, Shape::Cantilever(s)));
                (spectrum.collect(), shapes.collect())
            }
            Operator::Torsion => {
                let beta = |n: usize| (2 * n - 1) as f64 * PI / 2.0;
                let spectrum = (1..=MAX_MODES).map(|n| beta(n) / t0 / TAU);
                let shapes = (1..=r.modes).map(|n| (beta(n) / t0, Shape::Twist(beta(n))));
                (spectrum.collect(), shapes.collect())
            }
        });
    }
    let why =
        "the boom's element model is singular or overflows: check the masses, their inertias and the root compliances";
    let modes = fe::modes(layout, Mesh::default(), MAX_MODES).ok_or_else(|| ParamError::new("taper", 0.0, why))?;
    let spectrum = modes.iter().map(|(lambda, _)| lambda.sqrt() / t0 / TAU).collect();
    let shapes = modes.into_iter().take(r.modes).map(|(lambda, m)| (lambda.sqrt() / t0, Shape::Numerical(m)));
    Ok((spectrum, shapes.collect()))
}

impl Mode {
    fn new(shape: Shape, omega: f64, layout: &Layout, r: &Request) -> Mode {
        // f_n = (1/(m_L L)) ∫₀ᴸ F_L X_n dx = (1/m_L) ∫₀¹ F_L X_n dx̄
        let m_l = layout.scale.mass;
        let length = layout.reference.length;
        let per_newton = 1.0 / (m_l * length);
        let half_sine = shape.half_sine();
        let shape_projection = match r.load_shape {
            LoadShape::HalfSine => half_sine,
            LoadShape::Uniform => shape.integral(0.0, 1.0),
        };
        let width = 1.0 / STRIPS as f64;
        let per_strip = std::array::from_fn(|i| shape.integral(i as f64 * width, (i + 1) as f64 * width) / m_l);
        let area = lumped_sum(&layout.masses, shape.mass_integral(0.0), |m| m.mass * shape.value(m.station));
        let moment_arm = outboard_moment(&shape, &layout.masses, 0.0);
        Mode {
            oscillator: Oscillator { omega, zeta: r.zeta },
            per_total: per_newton * shape_projection,
            per_strip,
            per_tip: per_newton * shape.value(1.0),
            half_sine,
            per_base: [-area, -length * moment_arm],
            area,
            moment_arm,
            gauge_arm: r.gauges.iter().map(|g| outboard_moment(&shape, &layout.masses, g / length)).collect(),
            tip: shape.value(1.0),
            at_strips: std::array::from_fn(|i| shape.value(strip_centre(i))),
            shape,
        }
    }
}

/// Strip centres x̄_i = (i − ½)/20.
pub fn strip_centre(i: usize) -> f64 {
    (i as f64 + 0.5) / STRIPS as f64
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
    fn new(x: f64, layout: &Layout, r: &Request) -> Result<Station, ParamError> {
        let length = layout.reference.length;
        let s = x / length;
        let section = if r.taper { r.geometry.tapered_section(s)? } else { layout.reference.clone() };
        let bending = Scale::of(&section, Operator::Bending);
        // ∫_s^1 (x̄ − s) ½π sin(πx̄) dx̄ = (1 − s)/2 − sin(πs)/(2π), and (1 − s)²/2 uniform.
        let half_sine = length * (0.5 * (1.0 - s) - (PI * s).sin() / TAU);
        let per_total = match r.load_shape {
            LoadShape::HalfSine => half_sine,
            LoadShape::Uniform => 0.5 * length * (1.0 - s).powi(2),
        };
        let width = length / STRIPS as f64;
        let per_strip = std::array::from_fn(|i| {
            let (a, b) = ((i as f64 * width).max(x), ((i + 1) as f64 * width).max(x));
            0.5 * ((b - x).powi(2) - (a - x).powi(2))
        });
        let (m_ref, l) = (layout.scale.mass, length);
        // ∫_s^1 (x̄ − s) ρ x̄ᵏ dx̄, k = 0, 1: polynomials, exact by 4-point Gauss.
        let rule = gauss_quad::GaussLegendre::new(4).expect("4 points");
        let moment = |k: i32| rule.integrate(s, 1.0, |u| (u - s) * layout.density(u) * u.powi(k));
        let outboard: Vec<&Lumped> = layout.masses.iter().filter(|m| m.station > s).collect();
        let lumped = |k: i32| outboard.iter().map(|m| m.mass * (m.station - s) * m.station.powi(k)).sum::<f64>();
        let rotary: f64 = outboard.iter().map(|m| m.rotary).sum();
        let scale = m_ref * l * l;
        Ok(Station {
            x,
            strain_per_moment: 0.5 * section.diameter / bending.stiffness,
            per_total,
            per_strip,
            per_tip: length - x,
            per_rotor: half_sine,
            rigid: [scale * (moment(0) + lumped(0)), scale * l * (moment(1) + lumped(1) + rotary)],
        })
    }
}
