//! The boom of a modal model file: its modes become one family of all three
//! planes (a file's modes may couple any of them), each scaled to the
//! generalised mass m_ref L that every family's modes have, with m_ref the
//! file's mean mass per length; its mass and section become each plane's
//! layout, so that loads, force summation and strains go the way they go
//! for the parametric boom.

use crate::physics::basis::Found;
use crate::physics::model_file::{FileMass, ModalModel};
use crate::physics::sampled::{Grid, SampledMode};
use crate::physics::section::Section;
use crate::physics::shape::Shape;
use crate::physics::structure::{self, Density, FamilyLayout, Layout, Operator, Plane, PointMass, Scale};
use std::f64::consts::TAU;
use std::sync::Arc;

/// A file's boom, ready for its basis.
pub struct Given {
    pub family: FamilyLayout,
    /// Its modes by frequency, each counted in the plane with most of its kinetic energy.
    pub modes: Vec<Found>,
    /// What the file gives of the root section (NaN for what it does not).
    pub section: Section,
}

impl Given {
    pub fn new(file: &ModalModel) -> Given {
        let length = file.length;
        let m_ref = file.mass.total / length;
        let mut xs: Vec<f64> = file.stations.iter().map(|x| x / length).collect();
        *xs.last_mut().expect("two stations at least") = 1.0;
        let masses: Vec<PointMass> = file.mass.lumped.iter().map(point_mass).collect();
        let section = root_section(file);
        let scale = Scale { mass: m_ref, stiffness: f64::NAN, t0: f64::NAN };
        let mut grids = Vec::new();
        let planes = Plane::ALL
            .into_iter()
            .map(|plane| {
                let per_length = match plane.operator() {
                    Operator::Bending => &file.mass.distributed,
                    Operator::Torsion => &file.mass.polar,
                };
                let rho: Vec<f64> =
                    per_length.as_ref().map_or(vec![0.0; xs.len()], |v| v.iter().map(|m| m / m_ref).collect());
                let density = Density::linear(&xs, &rho);
                grids.push(Arc::new(Grid::new(xs.clone(), density.clone())));
                let lumped = structure::lumped(&masses, plane, m_ref, length);
                let layout = Layout::tabulated(
                    plane.operator(),
                    section.clone(),
                    scale,
                    density,
                    lumped,
                    (xs.clone(), stress(file, plane)),
                );
                (plane, layout)
            })
            .collect();
        let family = FamilyLayout { planes, offsets: structure::offsets(&masses, m_ref, length) };
        let modes = file.modes.iter().map(|m| found(m, &grids, &family, m_ref * length, length)).collect();
        Given { family, modes, section }
    }
}

fn point_mass(m: &FileMass) -> PointMass {
    PointMass { mass: m.mass, station: m.x, rotary: m.rotary, polar: m.polar, y: m.y, z: m.z }
}

/// The stress per load at each station of `plane`: c/EI in bending, the
/// shear per torque in torsion; None without a section.
fn stress(file: &ModalModel, plane: Plane) -> Option<Vec<f64>> {
    let s = file.section.as_ref()?;
    let per_moment = |c: &[f64], ei: &[f64]| c.iter().zip(ei).map(|(c, ei)| c / ei).collect();
    Some(match plane {
        Plane::Vertical => per_moment(&s.c_z, &s.EI_z),
        Plane::Lateral => per_moment(&s.c_y, &s.EI_y),
        Plane::Torsion => s.shear_per_torque.clone(),
    })
}

/// The root section as far as the file gives it: L, the outer fibre (as a
/// diameter), the mass, polar inertia and vertical stiffness per length,
/// and the time scale they make; the rest is NaN.
fn root_section(file: &ModalModel) -> Section {
    let first = |v: &Option<Vec<f64>>| v.as_ref().map_or(f64::NAN, |v| v[0]);
    let mass_per_length = first(&file.mass.distributed);
    let (diameter, rigidity) = file.section.as_ref().map_or((f64::NAN, f64::NAN), |s| (2.0 * s.c_z[0], s.EI_z[0]));
    let length = file.length;
    Section {
        length,
        diameter,
        mass_per_length,
        stringer_inertia: f64::NAN,
        inertia: f64::NAN,
        rigidity,
        t0: length * length / (rigidity / mass_per_length).sqrt(),
        torsion_rigidity: f64::NAN,
        polar_inertia: first(&file.mass.polar),
    }
}

/// A file's mode in the family's units: its shape scaled to the
/// generalised mass m_ref L (`unit_mass`), on x̄, and its shares of kinetic
/// energy with the file's mass.
fn found(
    mode: &crate::physics::model_file::FileMode,
    grids: &[Arc<Grid>],
    family: &FamilyLayout,
    unit_mass: f64,
    length: f64,
) -> Found {
    let scale = (unit_mass / mode.generalised_mass).sqrt();
    let scaled = |v: &[f64], by: f64| v.iter().map(|x| x * by).collect::<Vec<f64>>();
    let component = |grid: &Arc<Grid>, values: &[f64], slopes: Option<&Vec<f64>>| {
        let slopes = slopes.map(|d| scaled(d, scale * length));
        SampledMode::new(grid.clone(), scaled(values, scale), slopes)
    };
    let parts = [
        component(&grids[0], &mode.w, Some(&mode.w_slope)),
        component(&grids[1], &mode.v, Some(&mode.v_slope)),
        component(&grids[2], &mode.phi, mode.phi_slope.as_ref()),
    ];
    let shares = shares(&parts, family);
    let side = (0..3).fold(0, |best, i| if shares[i] > shares[best] { i } else { best });
    Found {
        omega: TAU * mode.frequency_hz,
        damping: mode.damping,
        side,
        shares,
        shapes: parts.into_iter().map(Shape::Sampled).collect(),
    }
}

/// The mode's kinetic energy split between w, v and φ: each plane's own
/// (distributed and lumped, the offsets' parallel-axis terms included), and
/// each cross term of an offset mass half to each of its two planes; as
/// fractions of the whole.
fn shares(parts: &[SampledMode; 3], family: &FamilyLayout) -> Vec<f64> {
    let mut energy: Vec<f64> = parts
        .iter()
        .zip(&family.planes)
        .map(|(part, (_, layout))| {
            let own = part.integrate(0.0, 1.0, |x| layout.density(x) * part.derivative(0, x));
            let lumped = layout.masses.iter().map(|m| {
                m.mass * part.derivative(0, m.station).powi(2) + m.rotary * part.derivative(1, m.station).powi(2)
            });
            own + lumped.sum::<f64>()
        })
        .collect();
    let length = family.reference().reference.length;
    for o in &family.offsets {
        let at = |i: usize, k: usize| parts[i].derivative(k, o.station);
        let (w, w_slope, v, v_slope, phi) = (at(0, 0), at(0, 1), at(1, 0), at(1, 1), at(2, 0));
        let w_phi = o.mass * o.y * w * phi;
        let v_phi = -o.mass * o.z * v * phi;
        let slopes = o.mass * o.y * o.z * w_slope * v_slope / (length * length);
        energy[0] += w_phi + slopes;
        energy[1] += v_phi + slopes;
        energy[2] += w_phi + v_phi;
    }
    let total: f64 = energy.iter().sum();
    energy.iter().map(|e| e / total).collect()
}
