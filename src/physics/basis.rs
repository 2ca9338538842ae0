//! A modal basis: the modes of one family of planes (vertical or lateral
//! bending, torsion, or any of them coupled by offset masses), each mode
//! with a component in every plane of its family and every load projection
//! and inertia weight precomputed, and the stations where loads are read.
//! The simulation consumes a basis and never asks how its modes were found.

use crate::error::ParamError;
use crate::physics::fe::{self, Mesh};
use crate::physics::load::{LoadShape, STRIPS};
use crate::physics::modes::{self, ModeShape, Roots};
use crate::physics::oscillator::Oscillator;
use crate::physics::section::BoomGeometry;
use crate::physics::shape::Shape;
use crate::physics::structure::{FamilyLayout, Layout, Lumped, Offset, Operator, Plane};
use std::f64::consts::{PI, TAU};

/// Largest number of modes a family keeps.
pub const MAX_MODES: usize = 10;

/// One mode of a family: one modal coordinate, with a component in each of
/// the family's planes. Projections are per unit load, in the modal
/// equation q̈ + 2ζω q̇ + ω² q = f, f = (generalised force)/(m_ref L), m_ref
/// the family's reference mass per length at the root (its polar inertia
/// per length for a family of torsion alone).
#[derive(Clone, Debug, PartialEq)]
pub struct Mode {
    pub oscillator: Oscillator,
    /// The plane it is counted in: the one holding most of its kinetic energy.
    pub plane: Plane,
    /// Its shares of kinetic energy in w, v and φ ([`Plane::ALL`] order).
    pub shares: [f64; 3],
}

/// A mode as one plane sees it: its shape there, how that plane's loads
/// drive it, and how it shows in that plane's outputs.
#[derive(Clone, Debug, PartialEq)]
pub struct Component {
    /// w, v [m] or φ [rad] per unit of the modal coordinate, on x̄.
    pub shape: Shape,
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
    /// This plane's inertia-load resultant and its moment about the root per
    /// unit q̈, in units of m_ref L and m_ref L²: ∫ρφ dx̄ + Σμφ(x̄_k), and
    /// ∫x̄ρφ dx̄ + Σ(μ x̄_k φ(x̄_k) + j φ′(x̄_k)), plus the offset masses' coupling.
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

/// One plane of a family: what its outputs read beyond the modes.
#[derive(Clone, Debug, PartialEq)]
pub struct Side {
    pub plane: Plane,
    /// Natural frequencies of the first MAX_MODES modes counted in this
    /// plane, kept or not [Hz] (NaN past the modes the element model resolves).
    pub spectrum: Vec<f64>,
    /// Mass, first and second mass moment about the root, concentrated
    /// masses and their rotary inertia included [kg, kg·m, kg·m²]; in
    /// torsion the first is the total polar inertia [kg·m²].
    pub rigid: [f64; 3],
    /// Root strain per root moment, (D/2)/EI [1/(N·m)]; in torsion the Bredt
    /// shear stress per torque, 1/(2Aδ) with A = πD²/4 [1/m³].
    pub stress_per_load: f64,
    pub gauges: Vec<Station>,
}

/// A rigid-body inertia term of the offset masses that crosses planes: the
/// load on `output` (its shear, or its moment when `moment`) at the root or
/// at a gauge, per unit root motion of `input` (translation, or rotation
/// when `rotation`; a roll for torsion) [kg, kg·m or kg·m²].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Cross {
    pub gauge: Option<usize>,
    pub output: usize,
    pub moment: bool,
    pub input: usize,
    pub rotation: bool,
    pub value: f64,
}

/// The modes of one family and everything the simulation reads of them.
#[derive(Clone, Debug, PartialEq)]
pub struct Basis {
    /// Its modes, plane by plane in `sides` order, each plane's by frequency.
    pub modes: Vec<Mode>,
    /// Each mode's component in each side's plane: `components[side][mode]`.
    pub components: Vec<Vec<Component>>,
    pub sides: Vec<Side>,
    /// Where its modes came from.
    pub origin: Origin,
    /// The family's reference mass (polar inertia for torsion alone) per length at the root, and L.
    pub mass_per_length: f64,
    pub length: f64,
    /// The offset masses' rigid-body inertia across planes (empty on the axis).
    pub cross: Vec<Cross>,
}

/// What a basis is asked to hold beyond its structure.
pub struct Request<'a> {
    /// Modes kept in each plane ([`Plane::ALL`] order), 1…MAX_MODES.
    pub modes: [usize; 3],
    /// The damping of every mode, and of each plane's n-th mode where given.
    pub zeta: f64,
    pub mode_zeta: &'a [[Option<f64>; MAX_MODES]; 3],
    pub roots: Roots,
    pub load_shape: LoadShape,
    /// Gauge stations [m] (bending only).
    pub gauges: &'a [f64],
    /// The geometry, for the skin thickness of the Bredt shear stress.
    pub geometry: &'a BoomGeometry,
}

/// A mode as found, before its projections: ω [rad/s], the side holding most
/// of its kinetic energy, its shares of that energy and its shape in each of
/// the family's planes (normalised to the generalised mass m_ref L).
pub struct Found {
    pub omega: f64,
    /// Its own damping ratio, where its source gives one.
    pub damping: Option<f64>,
    pub side: usize,
    pub shares: Vec<f64>,
    pub shapes: Vec<Shape>,
}

/// Where a family's modes come from.
pub enum Source {
    /// The uniform clamped boom's, in closed form (a family of one plane).
    ClosedForm,
    /// The element model's.
    Elements,
    /// Given, by frequency (a modal model file's).
    Given(Vec<Found>),
}

/// Where a basis's modes came from, as the log names it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Origin {
    ClosedForm,
    Elements,
    Given,
}

impl Origin {
    pub fn name(self) -> &'static str {
        match self {
            Origin::ClosedForm => "closed-form",
            Origin::Elements => "numerical",
            Origin::Given => "given",
        }
    }
}

impl Basis {
    /// The modes of `family`, from `source`.
    pub fn new(family: &FamilyLayout, source: Source, request: &Request) -> Result<Basis, ParamError> {
        let origin = match source {
            Source::ClosedForm => Origin::ClosedForm,
            Source::Elements => Origin::Elements,
            Source::Given(_) => Origin::Given,
        };
        let (spectra, found) = shapes(family, source, request)?;
        let reference = family.reference();
        let mut counted = [0; 3];
        let mut components: Vec<Vec<Component>> = family.planes.iter().map(|_| Vec::new()).collect();
        let modes = found
            .into_iter()
            .map(|f| {
                let plane = family.planes[f.side].0;
                // A damping parameter of its own, else its source's, else zeta.
                let own = request.mode_zeta[plane as usize][counted[plane as usize]];
                let zeta = own.or(f.damping).unwrap_or(request.zeta);
                counted[plane as usize] += 1;
                let (mode, parts) = Mode::new(f, plane, zeta, family, request);
                components.iter_mut().zip(parts).for_each(|(side, c)| side.push(c));
                mode
            })
            .collect();
        let sides = family
            .planes
            .iter()
            .zip(spectra)
            .map(|((plane, layout), spectrum)| Side::new(*plane, layout, spectrum, request))
            .collect::<Result<_, _>>()?;
        Ok(Basis {
            modes,
            components,
            sides,
            origin,
            mass_per_length: reference.scale.mass,
            length: reference.reference.length,
            cross: cross_terms(family, request.gauges),
        })
    }

    /// No planes and no modes.
    pub fn empty() -> Basis {
        let (modes, components, sides, cross) = (Vec::new(), Vec::new(), Vec::new(), Vec::new());
        Basis { modes, components, sides, origin: Origin::ClosedForm, mass_per_length: 1.0, length: 1.0, cross }
    }

    /// The same modes in another plane alike (a family of one bending plane).
    pub fn relabelled(&self, plane: Plane) -> Basis {
        let mut basis = self.clone();
        for mode in &mut basis.modes {
            mode.shares = [0.0; 3];
            mode.shares[plane as usize] = 1.0;
            mode.plane = plane;
        }
        basis.sides[0].plane = plane;
        basis
    }

    /// Whether every number the simulation reads of it is finite.
    pub fn is_finite(&self) -> bool {
        let component = |c: &Component| {
            let scalars =
                [c.per_total, c.per_tip, c.half_sine, c.area, c.moment_arm, c.tip, c.per_base[0], c.per_base[1]];
            let arrays = c.per_strip.iter().chain(&c.at_strips).chain(&c.gauge_arm);
            scalars.iter().chain(arrays).all(|x| x.is_finite())
        };
        let side = |s: &Side| {
            let stations = s.gauges.iter().flat_map(|g| [g.per_total, g.per_tip, g.per_rotor, g.rigid[0], g.rigid[1]]);
            s.rigid.iter().copied().chain(stations).all(f64::is_finite)
        };
        self.components.iter().flatten().all(component)
            && self.sides.iter().all(side)
            && self.modes.iter().all(|m| m.oscillator.omega.is_finite() && m.oscillator.zeta.is_finite())
            && self.cross.iter().all(|c| c.value.is_finite())
    }

    /// The index of `plane`'s side, if the family carries it.
    pub fn side_of(&self, plane: Plane) -> Option<usize> {
        self.sides.iter().position(|s| s.plane == plane)
    }

    /// The modes counted in side `side`, as a range of `modes`.
    pub fn counted_in(&self, side: usize) -> std::ops::Range<usize> {
        let plane = self.sides[side].plane;
        let first = self.modes.iter().position(|m| m.plane == plane).unwrap_or(self.modes.len());
        let count = self.modes[first..].iter().take_while(|m| m.plane == plane).count();
        first..first + count
    }
}

impl Side {
    fn new(plane: Plane, layout: &Layout, spectrum: Vec<f64>, r: &Request) -> Result<Side, ParamError> {
        let stress_per_load = layout.stress_per_load(0.0, r.geometry.skin)?;
        let gauges = match layout.operator {
            Operator::Bending => r.gauges.iter().map(|&x| Station::new(x, layout, r)).collect::<Result<_, _>>()?,
            Operator::Torsion => Vec::new(),
        };
        Ok(Side { plane, spectrum, rigid: layout.mass_moments(), stress_per_load, gauges })
    }
}

/// Each plane's first MAX_MODES natural frequencies [Hz], and the kept
/// modes, plane by plane, each plane's by frequency.
fn shapes(family: &FamilyLayout, source: Source, r: &Request) -> Result<(Vec<Vec<f64>>, Vec<Found>), ParamError> {
    let layout = family.reference();
    let t0 = layout.scale.t0;
    let one =
        |omega: f64, shape: Shape| Found { omega, damping: None, side: 0, shares: vec![1.0], shapes: vec![shape] };
    if let Source::Given(found) = source {
        return Ok(kept(family, found, r));
    }
    if matches!(source, Source::ClosedForm) {
        let kept = r.modes[family.planes[0].0 as usize];
        return Ok(match layout.operator {
            Operator::Bending => {
                let spectrum = (1..=MAX_MODES).map(|n| modes::root(n, r.roots)).map(|a| a * a / t0 / TAU);
                let shapes = (1..=kept)
                    .map(|n| ModeShape::nth(n, r.roots))
                    .map(|s| one(s.omega_bar() / t0, Shape::Cantilever(s)));
                (vec![spectrum.collect()], shapes.collect())
            }
            Operator::Torsion => {
                let beta = |n: usize| (2 * n - 1) as f64 * PI / 2.0;
                let spectrum = (1..=MAX_MODES).map(|n| beta(n) / t0 / TAU);
                let shapes = (1..=kept).map(|n| one(beta(n) / t0, Shape::Twist(beta(n))));
                (vec![spectrum.collect()], shapes.collect())
            }
        });
    }
    let why =
        "the boom's element model is singular or overflows: check the masses, their inertias and the root compliances";
    // One plane's lowest MAX_MODES are its own; coupled planes share the
    // spectrum, so modes are sorted by kind until each plane has MAX_MODES.
    let sides = family.planes.len();
    let enough = |found: &[fe::FamilyMode]| {
        let mut counts = vec![0; sides];
        found.iter().for_each(|m| counts[m.dominant()] += 1);
        counts.iter().all(|&c| c >= MAX_MODES)
    };
    let modes = fe::modes_until(family, Mesh::default(), enough).ok_or_else(|| ParamError::new("taper", 0.0, why))?;
    let found = modes.into_iter().map(|mode| Found {
        omega: mode.lambda.sqrt() / t0,
        damping: None,
        side: mode.dominant(),
        shares: mode.shares,
        shapes: mode.components.into_iter().map(Shape::Numerical).collect(),
    });
    Ok(kept(family, found.collect(), r))
}

/// Each plane's first MAX_MODES natural frequencies [Hz] (NaN past the
/// last), and the modes kept, plane by plane, from `found` by frequency.
fn kept(family: &FamilyLayout, found: Vec<Found>, r: &Request) -> (Vec<Vec<f64>>, Vec<Found>) {
    let mut spectra = vec![Vec::new(); family.planes.len()];
    let mut kept: Vec<Vec<Found>> = (0..family.planes.len()).map(|_| Vec::new()).collect();
    for mode in found {
        let side = mode.side;
        if spectra[side].len() < MAX_MODES {
            spectra[side].push(mode.omega / TAU);
        }
        if kept[side].len() < r.modes[family.planes[side].0 as usize] {
            kept[side].push(mode);
        }
    }
    spectra.iter_mut().for_each(|s| s.resize(MAX_MODES, f64::NAN));
    (spectra, kept.into_iter().flatten().collect())
}

impl Mode {
    /// The mode, and its component in each of the family's planes.
    fn new(found: Found, plane: Plane, zeta: f64, family: &FamilyLayout, r: &Request) -> (Mode, Vec<Component>) {
        let reference = family.reference();
        let m_ref = reference.scale.mass;
        let mut components: Vec<Component> = found
            .shapes
            .into_iter()
            .zip(&family.planes)
            .map(|(shape, (_, layout))| Component::new(shape, layout, m_ref, r))
            .collect();
        couple(&mut components, family, r.gauges);
        let mut shares = [0.0; 3];
        for ((p, _), share) in family.planes.iter().zip(&found.shares) {
            shares[*p as usize] = *share;
        }
        (Mode { oscillator: Oscillator { omega: found.omega, zeta }, plane, shares }, components)
    }
}

impl Component {
    /// Its projections with the plane's own distributed and lumped inertia,
    /// in units of the family's reference mass per length `m_ref`.
    fn new(shape: Shape, layout: &Layout, m_ref: f64, r: &Request) -> Component {
        // f_n = (1/(m_ref L)) ∫₀ᴸ F X_n dx = (1/m_ref) ∫₀¹ F X_n dx̄
        let length = layout.reference.length;
        let per_newton = 1.0 / (m_ref * length);
        let half_sine = shape.half_sine();
        let shape_projection = match r.load_shape {
            LoadShape::HalfSine => half_sine,
            LoadShape::Uniform => shape.integral(0.0, 1.0),
        };
        let width = 1.0 / STRIPS as f64;
        let per_strip = std::array::from_fn(|i| shape.integral(i as f64 * width, (i + 1) as f64 * width) / m_ref);
        // The plane's inertia in the family's units (a twist's i_x against m_ref).
        let ratio = layout.scale.mass / m_ref;
        let in_units = |x: f64| if ratio == 1.0 { x } else { ratio * x };
        let area = in_units(lumped_sum(&layout.masses, shape.mass_integral(0.0), |m| m.mass * shape.value(m.station)));
        let moment_arm = in_units(outboard_moment(&shape, &layout.masses, 0.0));
        Component {
            per_total: per_newton * shape_projection,
            per_strip,
            per_tip: per_newton * shape.value(1.0),
            half_sine,
            per_base: [0.0; 2],
            area,
            moment_arm,
            gauge_arm: r.gauges.iter().map(|g| in_units(outboard_moment(&shape, &layout.masses, g / length))).collect(),
            tip: shape.value(1.0),
            at_strips: std::array::from_fn(|i| shape.value(strip_centre(i))),
            shape,
        }
    }
}

/// The displacement field a mass rides on: w, dw/dx̄, v, dv/dx̄ [m] and φ [rad]
/// at its station, per unit of a modal coordinate or of a root motion.
#[derive(Clone, Copy, Debug, Default)]
struct Field {
    w: f64,
    w_slope: f64,
    v: f64,
    v_slope: f64,
    phi: f64,
}

/// The inertia that an offset mass adds across planes when it rides on
/// `field`, in units of m_ref L (resultants) and m_ref L² (moments about x̄ =
/// s, for a mass outboard of s): its centre of gravity moves by
/// u_x = −(z w′ + y v′), u_y = v − z φ, u_z = w + y φ, and each plane's
/// force summation counts M ü. Returns (vertical shear, pitch moment,
/// lateral shear, yaw moment, torque).
fn offset_inertia(o: &Offset, field: Field, s: f64, length: f64) -> [f64; 5] {
    let (mu, y, z) = (o.mass, o.y, o.z);
    let yz = mu * y * z / (length * length);
    let arm = o.station - s;
    [
        mu * y * field.phi,
        mu * arm * y * field.phi + yz * field.v_slope,
        -mu * z * field.phi,
        -mu * arm * z * field.phi + yz * field.w_slope,
        mu * (y * field.w - z * field.v),
    ]
}

/// Adds the offset masses' coupling to each component's inertia (their
/// diagonal terms are already in the planes' own lumped masses), then
/// projects the root's motion by reciprocity: the modal force of a unit root
/// motion is minus the inertia load the mode puts on that root resultant.
fn couple(components: &mut [Component], family: &FamilyLayout, gauges: &[f64]) {
    let length = family.reference().reference.length;
    let side = |plane: Plane| family.planes.iter().position(|(p, _)| *p == plane);
    for o in &family.offsets {
        let at = |plane: Plane, k: usize| {
            side(plane).map_or(0.0, |i| {
                if k == 0 {
                    components[i].shape.value(o.station)
                } else {
                    components[i].shape.slope(o.station)
                }
            })
        };
        let field = Field {
            w: at(Plane::Vertical, 0),
            w_slope: at(Plane::Vertical, 1),
            v: at(Plane::Lateral, 0),
            v_slope: at(Plane::Lateral, 1),
            phi: at(Plane::Torsion, 0),
        };
        let root = offset_inertia(o, field, 0.0, length);
        let at_gauges: Vec<[f64; 5]> = gauges
            .iter()
            .map(|g| if o.station > g / length { offset_inertia(o, field, g / length, length) } else { [0.0; 5] })
            .collect();
        for (plane, (shear, moment)) in [(Plane::Vertical, (0, 1)), (Plane::Lateral, (2, 3)), (Plane::Torsion, (4, 4))]
        {
            let Some(i) = side(plane) else { continue };
            let c = &mut components[i];
            c.area += root[shear];
            if plane != Plane::Torsion {
                c.moment_arm += root[moment];
                c.gauge_arm.iter_mut().zip(&at_gauges).for_each(|(a, g)| *a += g[moment]);
            }
        }
    }
    for c in components.iter_mut() {
        c.per_base = [-c.area, -length * c.moment_arm];
    }
}

/// Where a plane's resultants stand in [`offset_inertia`]'s: its shear (the
/// torque in torsion), and its moment (none in torsion).
fn resultants(plane: Plane) -> (usize, Option<usize>) {
    match plane {
        Plane::Vertical => (0, Some(1)),
        Plane::Lateral => (2, Some(3)),
        Plane::Torsion => (4, None),
    }
}

/// A unit rigid motion of the root in `plane` (a translation, or a rotation
/// when `rotation`, a roll in torsion), as the field a mass at x̄ rides on.
fn rigid_field(plane: Plane, rotation: bool, x: f64, length: f64) -> Field {
    match (plane, rotation) {
        (Plane::Vertical, false) => Field { w: 1.0, ..Field::default() },
        (Plane::Vertical, true) => Field { w: x * length, w_slope: length, ..Field::default() },
        (Plane::Lateral, false) => Field { v: 1.0, ..Field::default() },
        (Plane::Lateral, true) => Field { v: x * length, v_slope: length, ..Field::default() },
        (Plane::Torsion, _) => Field { phi: 1.0, ..Field::default() },
    }
}

/// The offset masses' rigid-body inertia across planes, at the root and at
/// each gauge: [`offset_inertia`] of each unit rigid root motion, in kg, kg·m, kg·m².
fn cross_terms(family: &FamilyLayout, gauges: &[f64]) -> Vec<Cross> {
    let reference = family.reference();
    let (m_ref, length) = (reference.scale.mass, reference.reference.length);
    let mut cross = Vec::new();
    for (input, (plane, _)) in family.planes.iter().enumerate() {
        let motions: &[bool] = if *plane == Plane::Torsion { &[false] } else { &[false, true] };
        for (&rotation, gauge) in
            motions.iter().flat_map(|r| std::iter::once(None).chain((0..gauges.len()).map(Some)).map(move |g| (r, g)))
        {
            let s = gauge.map_or(0.0, |k| gauges[k] / length);
            let mut sum = [0.0; 5];
            for o in family.offsets.iter().filter(|o| gauge.is_none() || o.station > s) {
                let terms = offset_inertia(o, rigid_field(*plane, rotation, o.station, length), s, length);
                sum.iter_mut().zip(terms).for_each(|(a, t)| *a += t);
            }
            for (output, (out_plane, _)) in family.planes.iter().enumerate().filter(|(output, _)| *output != input) {
                let (shear, moment) = resultants(*out_plane);
                // a gauge reads a moment only
                let entries = [(shear, false)].into_iter().filter(|_| gauge.is_none()).chain(moment.map(|k| (k, true)));
                for (k, moment) in entries {
                    let value = if moment { m_ref * length * length } else { m_ref * length } * sum[k];
                    if value != 0.0 {
                        cross.push(Cross { gauge, output, moment, input, rotation, value });
                    }
                }
            }
        }
    }
    cross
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
        let moment = |k: i32| layout.density.integrate(&rule, s, 1.0, |u, rho| (u - s) * rho * u.powi(k));
        let outboard: Vec<&Lumped> = layout.masses.iter().filter(|m| m.station > s).collect();
        let lumped = |k: i32| outboard.iter().map(|m| m.mass * (m.station - s) * m.station.powi(k)).sum::<f64>();
        let rotary: f64 = outboard.iter().map(|m| m.rotary).sum();
        let scale = m_ref * l * l;
        Ok(Station {
            x,
            strain_per_moment: layout.stress_per_load(s, r.geometry.skin)?,
            per_total,
            per_strip,
            per_tip: length - x,
            per_rotor: half_sine,
            rigid: [scale * (moment(0) + lumped(0)), scale * l * (moment(1) + lumped(1) + rotary)],
        })
    }
}
