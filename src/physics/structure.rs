//! The boom as built: the taper law, concentrated masses on its axis (tail
//! rotor and gearboxes, fin, stabiliser), the flexibility of its root
//! attachment in each plane; and how its mass and stiffness vary along it,
//! in bending and in torsion.

use crate::error::ParamError;
use crate::physics::section::{BoomGeometry, Section};
use serde::{Deserialize, Serialize};

/// Concentrated masses a boom may carry.
pub const MASSES: usize = 4;
/// Strain-gauge stations.
pub const GAUGES: usize = 4;

/// A concentrated mass at a station of the boom, its centre of gravity on
/// the axis or offset from it by (y, z). The inertias are the mass's own,
/// about its centre of gravity: the model adds the offset's parallel-axis
/// terms.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct PointMass {
    /// Mass [kg].
    pub mass: f64,
    /// Station from the root, 0 < x ≤ L [m].
    pub station: f64,
    /// Rotary inertia J about the bending axes through its centre of gravity [kg·m²]: it resists w′ and v′.
    pub rotary: f64,
    /// Polar inertia Jx about the x axis through its centre of gravity [kg·m²]: it resists the twist.
    pub polar: f64,
    /// Lateral offset of its centre of gravity from the boom axis, +y, |y| ≤ L [m].
    #[serde(default)]
    pub y: f64,
    /// Vertical offset of its centre of gravity from the boom axis, +z up, |z| ≤ L [m].
    #[serde(default)]
    pub z: f64,
}

impl Default for PointMass {
    /// No mass, on the axis at the default boom's tip.
    fn default() -> Self {
        PointMass { mass: 0.0, station: 4.0, rotary: 0.0, polar: 0.0, y: 0.0, z: 0.0 }
    }
}

impl PointMass {
    /// Whether it adds anything to the boom.
    pub fn is_present(&self) -> bool {
        self.mass > 0.0 || self.rotary > 0.0 || self.polar > 0.0
    }

    /// Whether its offset couples bending with torsion: a mass off the axis.
    pub fn is_offset(&self) -> bool {
        self.mass > 0.0 && (self.y != 0.0 || self.z != 0.0)
    }

    /// Its inertia about the axis through its station that `plane`'s rotation
    /// turns: pitch J + M z², yaw J + M y², roll Jx + M (y² + z²) [kg·m²].
    pub fn inertia(&self, plane: Plane) -> f64 {
        let (y2, z2) = (self.mass * self.y * self.y, self.mass * self.z * self.z);
        match plane {
            Plane::Vertical => self.rotary + z2,
            Plane::Lateral => self.rotary + y2,
            Plane::Torsion => self.polar + (y2 + z2),
        }
    }
}

/// The three uncoupled families of motion (masses sit on the axis).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Plane {
    /// Bending in z, w(x, t).
    Vertical,
    /// Bending in y, v(x, t).
    Lateral,
    /// Twist about x, φ(x, t).
    Torsion,
}

impl Plane {
    pub const ALL: [Plane; 3] = [Plane::Vertical, Plane::Lateral, Plane::Torsion];

    /// What its modes are called: "vertical bending", "lateral bending", "torsion".
    pub fn name(self) -> &'static str {
        match self {
            Plane::Vertical => "vertical bending",
            Plane::Lateral => "lateral bending",
            Plane::Torsion => "torsion",
        }
    }

    pub fn operator(self) -> Operator {
        match self {
            Plane::Vertical | Plane::Lateral => Operator::Bending,
            Plane::Torsion => Operator::Torsion,
        }
    }
}

/// The differential operator of a family: EI w⁗ or −(GJ φ′)′.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Operator {
    Bending,
    Torsion,
}

impl Operator {
    /// Degrees of freedom at an element node: (w, w′), or φ.
    pub fn node_dofs(self) -> usize {
        match self {
            Operator::Bending => 2,
            Operator::Torsion => 1,
        }
    }
}

/// What the boom carries and how it is held, beyond its section.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Structure {
    /// false: the equivalent uniform boom; true: D(x) = (1 + γ)(D1 + (D2 − D1) x/L).
    pub taper: bool,
    pub masses: [PointMass; MASSES],
    /// Rotational flexibility of the root in pitch: w′(0) = c · M(0) [rad/(N·m)]; 0 = clamped.
    pub root_compliance: f64,
    /// The same in yaw, v′(0) = c · M_lat(0), and in roll, φ(0) = c · T(0).
    pub root_compliance_lat: f64,
    pub root_compliance_torsion: f64,
}

const MASS_NAMES: [[&str; 6]; MASSES] = [
    ["mass[1].m", "mass[1].x", "mass[1].J", "mass[1].Jx", "mass[1].y", "mass[1].z"],
    ["mass[2].m", "mass[2].x", "mass[2].J", "mass[2].Jx", "mass[2].y", "mass[2].z"],
    ["mass[3].m", "mass[3].x", "mass[3].J", "mass[3].Jx", "mass[3].y", "mass[3].z"],
    ["mass[4].m", "mass[4].x", "mass[4].J", "mass[4].Jx", "mass[4].y", "mass[4].z"],
];

impl Structure {
    /// The root compliance of a plane.
    pub fn compliance(&self, plane: Plane) -> f64 {
        match plane {
            Plane::Vertical => self.root_compliance,
            Plane::Lateral => self.root_compliance_lat,
            Plane::Torsion => self.root_compliance_torsion,
        }
    }

    /// Whether a plane's modes are known in closed form: the boom is
    /// uniform, clamped in that plane and bare of what that plane feels.
    pub fn is_closed_form(&self, plane: Plane) -> bool {
        let felt = |m: &PointMass| match plane.operator() {
            Operator::Bending => m.mass > 0.0 || m.rotary > 0.0,
            Operator::Torsion => m.polar > 0.0 || m.is_offset(),
        };
        !self.taper && self.compliance(plane) == 0.0 && !self.masses.iter().any(felt)
    }

    /// The planes whose motions the offset masses couple, in groups: a
    /// lateral offset couples vertical bending with torsion, a vertical one
    /// lateral bending with torsion (both: all three). On the axis, each
    /// plane is a group of its own. Groups and their planes in [`Plane::ALL`] order.
    pub fn families(&self) -> Vec<Vec<Plane>> {
        let offset = |pick: fn(&PointMass) -> f64| self.masses.iter().any(|m| m.is_offset() && pick(m) != 0.0);
        let (vertical_twist, lateral_twist) = (offset(|m| m.y), offset(|m| m.z));
        let mut groups: Vec<Vec<Plane>> = Vec::new();
        for plane in Plane::ALL {
            let joins = |g: &Vec<Plane>| match plane {
                Plane::Torsion => {
                    (vertical_twist && g.contains(&Plane::Vertical)) || (lateral_twist && g.contains(&Plane::Lateral))
                }
                _ => false,
            };
            match groups.iter().position(joins) {
                Some(i) => groups[i].push(plane),
                None => groups.push(vec![plane]),
            }
        }
        // y and z offsets together join vertical and lateral through torsion.
        if groups.len() == 2 && vertical_twist && lateral_twist {
            let second = groups.pop().expect("two groups");
            groups[0].extend(second);
            groups[0].sort_by_key(|p| *p as usize);
        }
        groups
    }

    /// Whether the boom is the same in both bending planes: the same root
    /// compliance, and every mass's pitch inertia equal to its yaw inertia.
    pub fn bending_planes_alike(&self) -> bool {
        self.root_compliance_lat == self.root_compliance
            && self.masses.iter().all(|m| m.inertia(Plane::Vertical) == m.inertia(Plane::Lateral))
    }

    /// Whether this is the paper's boom in the vertical plane.
    pub fn is_uniform_clamped(&self) -> bool {
        self.is_closed_form(Plane::Vertical)
    }

    pub fn validate(&self, length: f64) -> Result<(), ParamError> {
        for (m, [mass, station, rotary, polar, y, z]) in self.masses.iter().zip(MASS_NAMES) {
            let finite_non_negative = |v: f64| v.is_finite() && v >= 0.0;
            for (name, v) in [(mass, m.mass), (rotary, m.rotary), (polar, m.polar)] {
                ParamError::require(name, v, finite_non_negative(v), "must be finite and >= 0")?;
            }
            let on_boom = m.station > 0.0 && m.station <= length;
            let why = format!("a mass must sit on the boom, 0 < x <= L = {length} m");
            ParamError::require(station, m.station, !m.is_present() || on_boom, &why)?;
            // Checked present or not, as the inertias are: an offset is never ignored silently.
            for (name, v, axis) in [(y, m.y, "y"), (z, m.z, "z")] {
                let why = format!(
                    "the offset of a mass's centre of gravity from the boom axis must be finite, |{axis}| <= L = {length} m"
                );
                ParamError::require(name, v, v.is_finite() && v.abs() <= length, &why)?;
            }
        }
        let compliances = [
            ("root.compliance", self.root_compliance),
            ("root.complianceLat", self.root_compliance_lat),
            ("root.complianceTorsion", self.root_compliance_torsion),
        ];
        for (name, c) in compliances {
            ParamError::require(name, c, c.is_finite() && c >= 0.0, "must be finite and >= 0 (0 = clamped)")?;
        }
        Ok(())
    }

    /// A plane's distribution of mass and stiffness, dimensionless.
    pub fn layout(&self, geometry: &BoomGeometry, plane: Plane) -> Result<Layout, ParamError> {
        let operator = plane.operator();
        let section_at = |x: f64| if self.taper { geometry.tapered_section(x) } else { geometry.section() };
        let reference = section_at(0.0)?;
        let scale = Scale::of(&reference, operator);
        let length = reference.length;
        let density = if !self.taper {
            vec![1.0]
        } else {
            // Exact for the section laws: m is linear and i_x cubic in x̄.
            let samples = match operator {
                Operator::Bending => vec![0.0, 1.0],
                Operator::Torsion => vec![0.0, 1.0 / 3.0, 2.0 / 3.0, 1.0],
            };
            let values: Vec<f64> = samples
                .iter()
                .map(|&x| section_at(x).map(|s| Scale::of(&s, operator).mass / scale.mass))
                .collect::<Result<_, _>>()?;
            monomial(&samples, &values)
        };
        let density = Density::polynomial(density);
        let masses = lumped(&self.masses, plane, scale.mass, length);
        let compliance = self.compliance(plane);
        // k̄ = k L/EI in bending (w′ = (1/L) dw/dx̄); k̄ = k L/GJ in torsion.
        let root_spring = (compliance > 0.0).then(|| length / (compliance * scale.stiffness));
        if let Some(k) = root_spring.filter(|k| !k.is_finite()) {
            let name = ["root.compliance", "root.complianceLat", "root.complianceTorsion"][plane as usize];
            let why = format!("gives a root spring of {k}: use 0 for a clamped root");
            return Err(ParamError::new(name, compliance, why));
        }
        Ok(Layout {
            operator,
            geometry: self.taper.then(|| geometry.clone()),
            density,
            reference,
            scale,
            masses,
            root_spring,
            stress_table: None,
        })
    }
}

/// The planes of one family laid out together for the element model: each
/// plane's own layout (its masses with their parallel-axis inertias), and
/// the offset masses that couple the planes.
#[derive(Clone, Debug, PartialEq)]
pub struct FamilyLayout {
    /// In [`Plane::ALL`] order; the first is the reference whose scales make
    /// the family dimensionless (a bending plane whenever there is one).
    pub planes: Vec<(Plane, Layout)>,
    pub offsets: Vec<Offset>,
}

/// A mass off the axis: station x̄, mass μ = M/(m_ref L) in the family's
/// reference units, and its centre of gravity's offset (y, z) [m].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Offset {
    pub station: f64,
    pub mass: f64,
    pub y: f64,
    pub z: f64,
}

impl FamilyLayout {
    /// The reference layout (the first plane's).
    pub fn reference(&self) -> &Layout {
        &self.planes[0].1
    }

    /// ℓ of plane `i`'s coordinate: a twist θ enters the family's eigenproblem
    /// as ℓθ with ℓ² = i_ref/m_ref [m], so that its inertia per length has the
    /// bending one's scale; 1 for a bending plane or a family of torsion alone.
    pub fn unit(&self, i: usize) -> f64 {
        let (own, reference) = (self.planes[i].1.scale, self.reference().scale);
        if self.planes[i].0.operator() == self.reference().operator {
            1.0
        } else {
            (own.mass / reference.mass).sqrt()
        }
    }

    /// The factor on plane `i`'s stiffness in the family's units: (t0_ref/t0)²
    /// (1 for the reference's own operator).
    pub fn stiffness_factor(&self, i: usize) -> f64 {
        let (own, reference) = (self.planes[i].1.scale, self.reference().scale);
        if self.planes[i].0.operator() == self.reference().operator {
            1.0
        } else {
            (reference.t0 / own.t0).powi(2)
        }
    }

    /// Stations where any plane's properties jump.
    pub fn breakpoints(&self) -> Vec<f64> {
        let mut points: Vec<f64> = self.planes.iter().flat_map(|(_, l)| l.breakpoints()).collect();
        points.sort_by(f64::total_cmp);
        points.dedup_by(|later, earlier| *later - *earlier <= 1e-9);
        points
    }
}

impl Structure {
    /// The layout of a family of planes (see [`Structure::families`]).
    pub fn family_layout(&self, geometry: &BoomGeometry, planes: &[Plane]) -> Result<FamilyLayout, ParamError> {
        let planes: Vec<(Plane, Layout)> =
            planes.iter().map(|&p| self.layout(geometry, p).map(|l| (p, l))).collect::<Result<_, _>>()?;
        let reference = &planes[0].1;
        let (m_ref, length) = (reference.scale.mass, reference.reference.length);
        let coupled = planes.len() > 1;
        let offsets = if coupled { offsets(&self.masses, m_ref, length) } else { Vec::new() };
        Ok(FamilyLayout { planes, offsets })
    }
}

/// `plane`'s view of the masses present, in units of the scale `mass` per
/// length and the length L: mass and rotary inertia in bending (about the
/// axis through the station, the offset's parallel-axis term included),
/// the roll inertia in place of the mass in torsion.
pub fn lumped(masses: &[PointMass], plane: Plane, mass: f64, length: f64) -> Vec<Lumped> {
    masses
        .iter()
        .filter(|m| m.is_present())
        .map(|m| match plane.operator() {
            Operator::Bending => Lumped {
                station: m.station / length,
                mass: m.mass / (mass * length),
                rotary: m.inertia(plane) / (mass * length.powi(3)),
            },
            Operator::Torsion => {
                Lumped { station: m.station / length, mass: m.inertia(plane) / (mass * length), rotary: 0.0 }
            }
        })
        .filter(|m| m.mass > 0.0 || m.rotary > 0.0)
        .collect()
}

/// The masses off the axis, in units of the reference mass per length `m_ref` and L.
pub fn offsets(masses: &[PointMass], m_ref: f64, length: f64) -> Vec<Offset> {
    let off = masses.iter().filter(|m| m.is_offset());
    off.map(|m| Offset { station: m.station / length, mass: m.mass / (m_ref * length), y: m.y, z: m.z }).collect()
}

/// Coefficients c of Σ cᵢ xⁱ through the points (xs, ys), by Newton's divided differences.
fn monomial(xs: &[f64], ys: &[f64]) -> Vec<f64> {
    let n = xs.len();
    let mut d = ys.to_vec();
    for j in 1..n {
        for i in (j..n).rev() {
            d[i] = (d[i] - d[i - 1]) / (xs[i] - xs[i - j]);
        }
    }
    // Horner expansion of the Newton form into monomials.
    let mut c = vec![0.0; n];
    for i in (0..n).rev() {
        for k in (1..n).rev() {
            c[k] = c[k - 1] - xs[i] * c[k];
        }
        c[0] = d[i] - xs[i] * c[0];
    }
    c
}

/// The scales that make a family dimensionless: mass (or polar inertia) and
/// stiffness per length of the root section, and the time t0 with ω = ω̄/t0.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Scale {
    pub mass: f64,
    pub stiffness: f64,
    pub t0: f64,
}

impl Scale {
    pub fn of(section: &Section, operator: Operator) -> Scale {
        match operator {
            Operator::Bending => Scale { mass: section.mass_per_length, stiffness: section.rigidity, t0: section.t0 },
            Operator::Torsion => {
                let (i, gj) = (section.polar_inertia, section.torsion_rigidity);
                Scale { mass: i, stiffness: gj, t0: section.length * (i / gj).sqrt() }
            }
        }
    }
}

/// A concentrated mass in the dimensionless frame: station x̄ = x/L, mass
/// M/(m_ref L), rotary inertia J/(m_ref L³); in torsion its polar inertia
/// J_x/(i_ref L) takes the place of the mass.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Lumped {
    pub station: f64,
    pub mass: f64,
    pub rotary: f64,
}

/// One family of the boom on x̄ = x/L ∈ [0, 1], relative to its root
/// section: mass per length ρ(x̄) = m/m_ref (or i_x/i_ref) and stiffness
/// κ(x̄) = EI/EI_ref (or GJ/GJ_ref), the lumped masses and the root spring
/// k̄ (None: clamped).
#[derive(Clone, Debug, PartialEq)]
pub struct Layout {
    pub operator: Operator,
    /// The tapered boom's geometry; None for a uniform one (ρ = κ = 1).
    geometry: Option<BoomGeometry>,
    pub density: Density,
    /// The root section (the equivalent uniform one when untapered).
    pub reference: Section,
    pub scale: Scale,
    pub masses: Vec<Lumped>,
    pub root_spring: Option<f64>,
    /// A modal model file's stress per load at its stations, instead of the
    /// section formulas: (stations x̄, values), values None when the file has
    /// no section.
    pub stress_table: Option<(Vec<f64>, Option<Vec<f64>>)>,
}

impl Layout {
    /// The layout of a modal model file's plane: mass per length ρ(x̄) (in
    /// units of `scale.mass`), lumped masses and the stress per load from
    /// its tables; `reference` carries L and what the file gives of the root section.
    pub fn tabulated(
        operator: Operator,
        reference: Section,
        scale: Scale,
        density: Density,
        masses: Vec<Lumped>,
        stress_table: (Vec<f64>, Option<Vec<f64>>),
    ) -> Layout {
        let stress_table = Some(stress_table);
        Layout { operator, geometry: None, density, reference, scale, masses, root_spring: None, stress_table }
    }

    /// ρ(x̄).
    pub fn density(&self, x: f64) -> f64 {
        self.density.value(x)
    }

    /// The stress per load at x̄: bottom-fibre strain per bending moment,
    /// (D/2)/EI [1/(N·m)], or the shear stress per torque [1/m³] (Bredt's
    /// 1/(2Aδ), A = πD²/4, for the parametric boom of skin `skin`); NaN where
    /// a model file has no section.
    pub fn stress_per_load(&self, x: f64, skin: f64) -> Result<f64, ParamError> {
        if let Some((stations, values)) = &self.stress_table {
            return Ok(values
                .as_ref()
                .map_or(f64::NAN, |v| crate::physics::model_file::interpolate(stations, v, None, x)));
        }
        let section = match &self.geometry {
            Some(g) => g.tapered_section(x)?,
            None => self.reference.clone(),
        };
        Ok(match self.operator {
            Operator::Bending => 0.5 * section.diameter / Scale::of(&section, Operator::Bending).stiffness,
            Operator::Torsion => 1.0 / (2.0 * std::f64::consts::PI / 4.0 * section.diameter * section.diameter * skin),
        })
    }

    /// κ(x̄), from the section formulas at that station: a polynomial of
    /// degree ≤ 4 in x̄, which the element quadrature integrates exactly.
    pub fn stiffness(&self, x: f64) -> f64 {
        match &self.geometry {
            None => 1.0,
            Some(g) => {
                g.tapered_section(x).map_or(f64::NAN, |s| Scale::of(&s, self.operator).stiffness / self.scale.stiffness)
            }
        }
    }

    /// Stations where the boom's properties jump: the ends and the masses.
    pub fn breakpoints(&self) -> Vec<f64> {
        let mut points: Vec<f64> = [0.0, 1.0].into_iter().chain(self.masses.iter().map(|m| m.station)).collect();
        points.sort_by(f64::total_cmp);
        points.dedup_by(|later, earlier| *later - *earlier <= 1e-9);
        points
    }

    /// ∫₀¹ ρ x̄ᵏ dx̄ + Σ μ x̄_jᵏ (+ Σ j for k = 2): the dimensionless moments.
    fn moment(&self, k: i32) -> f64 {
        let distributed = self.density.moment(k);
        let lumped: f64 = self.masses.iter().map(|m| m.mass * m.station.powi(k)).sum();
        let rotary: f64 = if k == 2 { self.masses.iter().map(|m| m.rotary).sum() } else { 0.0 };
        distributed + lumped + rotary
    }

    /// Mass moments about the root, ∫ m xᵏ dx + Σ M x_jᵏ (+ Σ J for k = 2), k = 0, 1, 2,
    /// [kg, kg·m, kg·m²]; in torsion the first is the total polar inertia [kg·m²].
    pub fn mass_moments(&self) -> [f64; 3] {
        let l = self.reference.length;
        let scale = self.scale.mass * l;
        [scale * self.moment(0), scale * l * self.moment(1), scale * l * l * self.moment(2)]
    }
}

/// A mass law ρ(x̄) on [0, 1]: a polynomial on each piece (one piece for the
/// parametric boom's section laws; a linear one between each pair of a
/// model file's stations).
#[derive(Clone, Debug, PartialEq)]
pub struct Density {
    /// Piece ends, 0 = ends[0] < … < ends[n] = 1.
    ends: Vec<f64>,
    /// Σ cᵢ x̄ⁱ on each piece, in x̄ itself.
    pieces: Vec<Vec<f64>>,
}

impl Density {
    /// One polynomial on all of [0, 1].
    pub fn polynomial(coefficients: Vec<f64>) -> Density {
        Density { ends: vec![0.0, 1.0], pieces: vec![coefficients] }
    }

    /// Linear between `values` at the stations `xs` (x̄, from 0 to 1).
    pub fn linear(xs: &[f64], values: &[f64]) -> Density {
        let pieces = xs
            .windows(2)
            .zip(values.windows(2))
            .map(|(x, v)| {
                let slope = (v[1] - v[0]) / (x[1] - x[0]);
                vec![v[0] - slope * x[0], slope]
            })
            .collect();
        Density { ends: xs.to_vec(), pieces }
    }

    /// ρ(x̄).
    pub fn value(&self, x: f64) -> f64 {
        let piece = &self.pieces[crate::physics::model_file::segment(&self.ends, x)];
        piece.iter().rev().fold(0.0, |acc, c| acc * x + c)
    }

    /// ∫₀¹ ρ x̄ᵏ dx̄.
    pub fn moment(&self, k: i32) -> f64 {
        let mut sum = 0.0;
        for (w, piece) in self.ends.windows(2).zip(&self.pieces) {
            let (a, b) = (w[0], w[1]);
            sum += piece
                .iter()
                .enumerate()
                .map(|(i, c)| {
                    let n = i as i32 + k + 1;
                    c * (b.powi(n) - a.powi(n)) / f64::from(n)
                })
                .sum::<f64>();
        }
        sum
    }

    /// ∫_a^b f(x̄, ρ(x̄)) dx̄ by `rule` on each piece: exact when f is a
    /// polynomial of the rule's degree on every piece.
    pub fn integrate(&self, rule: &gauss_quad::GaussLegendre, a: f64, b: f64, f: impl Fn(f64, f64) -> f64) -> f64 {
        let mut sum = 0.0;
        for (w, piece) in self.ends.windows(2).zip(&self.pieces) {
            let (lo, hi) = (w[0].max(a), w[1].min(b));
            if hi > lo {
                sum += rule.integrate(lo, hi, |x| f(x, piece.iter().rev().fold(0.0, |acc, c| acc * x + c)));
            }
        }
        sum
    }
}
