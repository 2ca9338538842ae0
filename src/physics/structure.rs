//! The boom as built: the taper law, concentrated masses on its axis (tail
//! rotor and gearboxes, fin, stabiliser) and the flexibility of its root
//! attachment; and how its mass and stiffness vary along it.

use crate::error::ParamError;
use crate::physics::section::{BoomGeometry, Section};
use serde::{Deserialize, Serialize};

/// Concentrated masses a boom may carry.
pub const MASSES: usize = 4;
/// Strain-gauge stations.
pub const GAUGES: usize = 4;

/// A concentrated mass on the boom axis.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct PointMass {
    /// Mass [kg].
    pub mass: f64,
    /// Station from the root, 0 < x ≤ L [m].
    pub station: f64,
    /// Rotary inertia about the bending axis [kg·m²]: it resists w′.
    pub rotary: f64,
}

impl Default for PointMass {
    /// No mass, at the default boom's tip.
    fn default() -> Self {
        PointMass { mass: 0.0, station: 4.0, rotary: 0.0 }
    }
}

impl PointMass {
    /// Whether it adds anything to the boom.
    pub fn is_present(&self) -> bool {
        self.mass > 0.0 || self.rotary > 0.0
    }
}

/// What the boom carries and how it is held, beyond its section.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Structure {
    /// false: the equivalent uniform boom; true: D(x) = (1 + γ)(D1 + (D2 − D1) x/L).
    pub taper: bool,
    pub masses: [PointMass; MASSES],
    /// Rotational flexibility of the root: w′(0) = c · M(0) [rad/(N·m)]; 0 = clamped.
    pub root_compliance: f64,
}

const MASS_NAMES: [[&str; 3]; MASSES] = [
    ["mass[1].m", "mass[1].x", "mass[1].J"],
    ["mass[2].m", "mass[2].x", "mass[2].J"],
    ["mass[3].m", "mass[3].x", "mass[3].J"],
    ["mass[4].m", "mass[4].x", "mass[4].J"],
];

impl Structure {
    /// Whether this is the paper's boom: uniform, bare and clamped, whose
    /// modes are known in closed form.
    pub fn is_uniform_clamped(&self) -> bool {
        !self.taper && self.root_compliance == 0.0 && !self.masses.iter().any(PointMass::is_present)
    }

    pub fn validate(&self, length: f64) -> Result<(), ParamError> {
        for (m, [mass, station, rotary]) in self.masses.iter().zip(MASS_NAMES) {
            let finite_non_negative = |v: f64| v.is_finite() && v >= 0.0;
            ParamError::require(mass, m.mass, finite_non_negative(m.mass), "must be finite and >= 0")?;
            ParamError::require(rotary, m.rotary, finite_non_negative(m.rotary), "must be finite and >= 0")?;
            let on_boom = m.station > 0.0 && m.station <= length;
            let why = format!("a mass must sit on the boom, 0 < x <= L = {length} m");
            ParamError::require(station, m.station, !m.is_present() || on_boom, &why)?;
        }
        let c = self.root_compliance;
        ParamError::require("root.compliance", c, c.is_finite() && c >= 0.0, "must be finite and >= 0 (0 = clamped)")
    }

    /// The boom's distribution of mass and stiffness, dimensionless.
    pub fn layout(&self, geometry: &BoomGeometry) -> Result<Layout, ParamError> {
        let reference = if self.taper { geometry.tapered_section(0.0)? } else { geometry.section()? };
        let tip = if self.taper { geometry.tapered_section(1.0)? } else { reference.clone() };
        let (length, m_ref, ei_ref) = (reference.length, reference.mass_per_length, reference.rigidity);
        let masses = self
            .masses
            .iter()
            .filter(|m| m.is_present())
            .map(|m| Lumped {
                station: m.station / length,
                mass: m.mass / (m_ref * length),
                rotary: m.rotary / (m_ref * length.powi(3)),
            })
            .collect();
        let root_spring = (self.root_compliance > 0.0).then(|| length / (self.root_compliance * ei_ref));
        if let Some(k) = root_spring.filter(|k| !k.is_finite()) {
            let why = format!("gives a root spring of {k} N.m/rad: use 0 for a clamped root");
            return Err(ParamError::new("root.compliance", self.root_compliance, why));
        }
        Ok(Layout {
            geometry: self.taper.then(|| geometry.clone()),
            density: [1.0, tip.mass_per_length / m_ref - 1.0],
            reference,
            masses,
            root_spring,
        })
    }
}

/// A concentrated mass in the dimensionless frame: station x̄ = x/L, mass
/// M/(m_ref L), rotary inertia J/(m_ref L³).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Lumped {
    pub station: f64,
    pub mass: f64,
    pub rotary: f64,
}

/// The boom on x̄ = x/L ∈ [0, 1], relative to its root section (the
/// reference): mass per length ρ(x̄) = m/m_ref and stiffness κ(x̄) = EI/EI_ref,
/// the lumped masses and the root spring k̄ = k L/EI_ref (None: clamped).
#[derive(Clone, Debug, PartialEq)]
pub struct Layout {
    /// The tapered boom's geometry; None for a uniform one (ρ = κ = 1).
    geometry: Option<BoomGeometry>,
    /// ρ(x̄) = density[0] + density[1] x̄: both section laws are linear in D.
    pub density: [f64; 2],
    pub reference: Section,
    pub masses: Vec<Lumped>,
    pub root_spring: Option<f64>,
}

impl Layout {
    /// ρ(x̄).
    pub fn density(&self, x: f64) -> f64 {
        self.density[0] + self.density[1] * x
    }

    /// κ(x̄), from the section formulas at that station: a polynomial of
    /// degree 4 in x̄, which the element quadrature integrates exactly.
    pub fn stiffness(&self, x: f64) -> f64 {
        match &self.geometry {
            None => 1.0,
            Some(g) => g.tapered_section(x).map_or(f64::NAN, |s| s.rigidity / self.reference.rigidity),
        }
    }

    /// Stations where the boom's properties jump: the ends and the masses.
    pub fn breakpoints(&self) -> Vec<f64> {
        let mut points: Vec<f64> = [0.0, 1.0].into_iter().chain(self.masses.iter().map(|m| m.station)).collect();
        points.sort_by(f64::total_cmp);
        points.dedup_by(|b, a| *b - *a <= 1e-9);
        points
    }

    /// Mass moments about the root, ∫ m xᵏ dx + Σ M x_jᵏ (+ Σ J for k = 2), k = 0, 1, 2, [kg, kg·m, kg·m²].
    pub fn mass_moments(&self) -> [f64; 3] {
        let sec = &self.reference;
        let (m_ref, l) = (sec.mass_per_length, sec.length);
        let [r0, r1] = self.density;
        // ∫₀¹ (r0 + r1 x̄) x̄ᵏ dx̄ = r0/(k + 1) + r1/(k + 2)
        let distributed = |k: f64| r0 / (k + 1.0) + r1 / (k + 2.0);
        let lumped = |k: i32| self.masses.iter().map(|m| m.mass * m.station.powi(k)).sum::<f64>();
        let rotary: f64 = self.masses.iter().map(|m| m.rotary).sum();
        let scale = m_ref * l;
        [
            scale * (distributed(0.0) + lumped(0)),
            scale * l * (distributed(1.0) + lumped(1)),
            scale * l * l * (distributed(2.0) + lumped(2) + rotary),
        ]
    }
}
