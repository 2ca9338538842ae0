//! Cross-sections of the boom (paper §5): from the Table 2 data and the
//! small parameter γ to D, m_L, I, EI and the time scale t0, either of the
//! equivalent uniform boom or of the tapered boom at any station.

use crate::error::ParamError;
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// Geometry and material of the tapered boom (Table 2) plus γ and the
/// non-structural mass. All SI.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct BoomGeometry {
    /// Boom length [m].
    pub length: f64,
    /// Diameter at the fuselage (clamped) end [m].
    pub d_root: f64,
    /// Diameter at the free end [m].
    pub d_tip: f64,
    /// Skin thickness δ [m].
    pub skin: f64,
    /// Stringer thickness δ_s [m].
    pub stringer_thickness: f64,
    /// Stringer (flange) length L_s [m].
    pub stringer_length: f64,
    /// Number of stringers N_s.
    pub stringers: u32,
    /// Material density ρ_b [kg/m³].
    pub density: f64,
    /// Young's modulus E [Pa].
    pub young: f64,
    /// Shear modulus G [Pa].
    pub shear: f64,
    /// Mass of internal equipment per length m_c [kg/m].
    pub equipment_mass: f64,
    /// Equivalent-diameter parameter γ (Table 3).
    pub gamma: f64,
    /// true: the paper's section formulas as printed; false: standard thin wall.
    pub paper_section: bool,
}

impl Default for BoomGeometry {
    /// Table 2 and §5 of the paper, variant 2 (γ = 0).
    fn default() -> Self {
        BoomGeometry {
            length: 4.0,
            d_root: 0.546,
            d_tip: 0.346,
            skin: 0.001,
            stringer_thickness: 0.003,
            stringer_length: 0.015,
            stringers: 10,
            density: 2700.0,
            young: 72e9,
            shear: 27e9,
            equipment_mass: 30.0,
            gamma: 0.0,
            paper_section: true,
        }
    }
}

/// The equivalent uniform beam derived from [`BoomGeometry`].
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Section {
    pub length: f64,
    /// Equivalent diameter D [m].
    pub diameter: f64,
    /// Mass per length m_L [kg/m].
    pub mass_per_length: f64,
    /// Stringer moment of inertia I_s [m⁴].
    pub stringer_inertia: f64,
    /// Total area moment of inertia I [m⁴].
    pub inertia: f64,
    /// Flexural rigidity EI [N·m²].
    pub rigidity: f64,
    /// Reference time t0 = L²/b, b = √(EI/m_L) [s].
    pub t0: f64,
    /// Torsional rigidity of the closed thin-walled tube (Bredt),
    /// GJ = G (π/4) D³ δ, stringers neglected [N·m²].
    pub torsion_rigidity: f64,
    /// Polar mass moment of inertia per length, (m_L − m_c)(D/2)²: the
    /// structure at the skin radius, the equipment on the axis [kg·m].
    pub polar_inertia: f64,
}

impl BoomGeometry {
    /// Checks every input and derives the equivalent uniform section.
    pub fn section(&self) -> Result<Section, ParamError> {
        self.validate()?;
        self.section_at(0.5 * (self.d_root + self.d_tip) * (1.0 + self.gamma))
    }

    /// The tapered boom's section at x̄ = x/L: D(x̄) = (1 + γ)(D1 + (D2 − D1) x̄).
    pub fn tapered_section(&self, x: f64) -> Result<Section, ParamError> {
        self.validate()?;
        self.section_at((self.d_root + (self.d_tip - self.d_root) * x) * (1.0 + self.gamma))
    }

    /// The section formulas at outer diameter `d` (`paper_section` chooses which).
    fn section_at(&self, d: f64) -> Result<Section, ParamError> {
        let (skin_area, inner) = if self.paper_section {
            // Paper §5 as printed: 2πδD and (D − δ)⁴ (they reproduce Table 3).
            (2.0 * PI * self.skin * d, d - self.skin)
        } else {
            // Thin-walled tube of outer diameter D: πδD and (D − 2δ)⁴.
            (PI * self.skin * d, d - 2.0 * self.skin)
        };
        if d <= 2.0 * self.skin {
            let why = format!("wall must be thinner than half the diameter D = {d} m");
            return Err(ParamError::new("delta", self.skin, why));
        }
        let n_s = f64::from(self.stringers);
        let strip_area = n_s * self.stringer_length * self.stringer_thickness;
        let mass_per_length = self.density * (strip_area + skin_area) + self.equipment_mass;
        let stringer_inertia = n_s / 8.0 * d * d * self.stringer_thickness * self.stringer_length;
        let inertia = PI / 64.0 * (d.powi(4) - inner.powi(4)) + stringer_inertia;
        let rigidity = self.young * inertia;
        let b = (rigidity / mass_per_length).sqrt();
        let torsion_rigidity = self.shear * PI / 4.0 * d.powi(3) * self.skin;
        let polar_inertia = (mass_per_length - self.equipment_mass) * 0.25 * d * d;
        Ok(Section {
            length: self.length,
            diameter: d,
            mass_per_length,
            stringer_inertia,
            inertia,
            rigidity,
            t0: self.length * self.length / b,
            torsion_rigidity,
            polar_inertia,
        })
    }

    fn validate(&self) -> Result<(), ParamError> {
        let positive = [
            ("L", self.length),
            ("D1", self.d_root),
            ("D2", self.d_tip),
            ("delta", self.skin),
            ("rho_b", self.density),
            ("E", self.young),
            ("G", self.shear),
        ];
        for (name, v) in positive {
            ParamError::require(name, v, v.is_finite() && v > 0.0, "must be finite and > 0")?;
        }
        let non_negative =
            [("delta_s", self.stringer_thickness), ("L_s", self.stringer_length), ("m_c", self.equipment_mass)];
        for (name, v) in non_negative {
            ParamError::require(name, v, v.is_finite() && v >= 0.0, "must be finite and >= 0")?;
        }
        let g = self.gamma;
        ParamError::require("gamma", g, g.is_finite() && g > -1.0, "must be finite and > -1")
    }
}

impl Section {
    /// Dimensionless frequency ω̄ = ω t0 of an angular frequency ω [rad/s].
    pub fn dimensionless(&self, omega: f64) -> f64 {
        omega * self.t0
    }
}
