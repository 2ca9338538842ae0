//! A parametric boom as a modal model file: its stations, mass, section and
//! kept modes, each mode's shape in w, w′, v, v′, φ and φ′ (the twist's slope
//! makes it cubic between stations, as the bending shapes are).

use crate::error::ParamError;
use crate::physics::basis::Basis;
use crate::physics::boom::{Boom, BoomConfig};
use crate::physics::model_file::{
    FileMass, FileMode, MassTable, ModalModel, SectionTable, FORMAT, NORMALISATION, VERSION,
};
use crate::physics::section::Section;
use crate::physics::structure::Plane;
use std::f64::consts::{PI, TAU};

impl ModalModel {
    /// `boom` at `intervals` equal intervals of [0, L] and every concentrated
    /// mass's station.
    pub fn of_boom(boom: &Boom, name: &str, intervals: usize) -> Result<ModalModel, ParamError> {
        let c = &boom.config;
        let length = c.geometry.length;
        let stations = stations(boom, intervals);
        let sections = stations.iter().map(|x| section_at(c, x / length)).collect::<Result<Vec<Section>, _>>()?;
        let per_station = |f: &dyn Fn(&Section) -> f64| sections.iter().map(f).collect::<Vec<f64>>();
        let lumped = c.structure.masses.iter().filter(|m| m.is_present());
        let lumped =
            lumped.map(|m| FileMass { x: m.station, mass: m.mass, y: m.y, z: m.z, rotary: m.rotary, polar: m.polar });
        let bredt = |s: &Section| 1.0 / (2.0 * PI / 4.0 * s.diameter * s.diameter * c.geometry.skin);
        let mut modes: Vec<FileMode> = boom.families.iter().flat_map(|b| modes(b, c, &stations, length)).collect();
        modes.sort_by(|a, b| a.frequency_hz.total_cmp(&b.frequency_hz));
        Ok(ModalModel {
            format: FORMAT.into(),
            version: VERSION,
            name: name.into(),
            source: format!("tailboom modes --export: the parametric boom ({})", describe(boom)),
            length,
            mass: MassTable {
                total: boom.total_mass(),
                distributed: Some(per_station(&|s| s.mass_per_length)),
                polar: Some(per_station(&|s| s.polar_inertia)),
                lumped: lumped.collect(),
            },
            section: Some(SectionTable {
                EI_z: per_station(&|s| s.rigidity),
                EI_y: per_station(&|s| s.rigidity),
                c_z: per_station(&|s| 0.5 * s.diameter),
                c_y: per_station(&|s| 0.5 * s.diameter),
                shear_per_torque: per_station(&bredt),
            }),
            stations,
            normalisation: NORMALISATION.into(),
            modes,
        })
    }
}

/// `intervals` equal intervals of [0, L], with every concentrated mass's station.
fn stations(boom: &Boom, intervals: usize) -> Vec<f64> {
    let length = boom.config.geometry.length;
    let mut x: Vec<f64> = (0..=intervals).map(|i| length * i as f64 / intervals as f64).collect();
    x.extend(boom.config.structure.masses.iter().filter(|m| m.is_present()).map(|m| m.station));
    x.sort_by(f64::total_cmp);
    x.dedup_by(|a, b| (*a - *b).abs() <= 1e-12 * length);
    x
}

/// The section at x̄: the tapered one there, or the equivalent uniform one.
fn section_at(c: &BoomConfig, x: f64) -> Result<Section, ParamError> {
    if c.structure.taper {
        c.geometry.tapered_section(x)
    } else {
        c.geometry.section()
    }
}

/// One family's modes, by frequency, each with its shape in every plane
/// (zero in the planes the family does not carry).
fn modes(b: &Basis, c: &BoomConfig, stations: &[f64], length: f64) -> Vec<FileMode> {
    let mut counted = [0; 3];
    let mut out = Vec::new();
    for (n, mode) in b.modes.iter().enumerate() {
        let own = c.mode_zeta[mode.plane as usize][counted[mode.plane as usize]];
        counted[mode.plane as usize] += 1;
        let shape = |plane: Plane, slope: bool| -> Vec<f64> {
            let Some(side) = b.side_of(plane) else { return vec![0.0; stations.len()] };
            let s = &b.components[side][n].shape;
            let at = |x: f64| if slope { s.slope(x / length) / length } else { s.value(x / length) };
            stations.iter().map(|&x| at(x)).collect()
        };
        out.push(FileMode {
            frequency_hz: mode.oscillator.omega / TAU,
            damping: own,
            generalised_mass: b.mass_per_length * b.length,
            w: shape(Plane::Vertical, false),
            w_slope: shape(Plane::Vertical, true),
            v: shape(Plane::Lateral, false),
            v_slope: shape(Plane::Lateral, true),
            phi: shape(Plane::Torsion, false),
            phi_slope: Some(shape(Plane::Torsion, true)),
        });
    }
    out
}

/// What the boom is, in a few words.
fn describe(boom: &Boom) -> String {
    let s = &boom.config.structure;
    let masses = s.masses.iter().filter(|m| m.is_present()).count();
    format!(
        "L = {} m, {}, {masses} concentrated mass(es), root compliances {} / {} / {} rad/(N.m)",
        boom.config.geometry.length,
        if s.taper { "tapered" } else { "uniform" },
        s.root_compliance,
        s.root_compliance_lat,
        s.root_compliance_torsion
    )
}
