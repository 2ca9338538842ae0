//! A boom's load file as its configuration holds it (its samples, the
//! period they cover, its scale, the harmonics kept), checked against the
//! boom, and the periodic load it makes on each family of modes: its
//! stations' load, linear between them, projected exactly on each mode's
//! components.

use crate::error::ParamError;
use crate::loads::distribution::Distribution;
use crate::loads::fourier::Spectrum;
use crate::loads::main_rotor::RotorLoad;
use crate::loads::periodic::{PeriodicLoad, SideHarmonics, Spread};
use crate::loads::table::{Axis, Period, Samples, Table};
use crate::physics::basis::Basis;
use crate::physics::structure::Plane;
use num_complex::Complex64;
use serde::{Deserialize, Serialize};
use std::sync::Arc;

/// The FMU's `loads.*` parameters.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct LoadsConfig {
    /// The file `loads.file` names, parsed (None: no file).
    #[serde(skip)]
    pub file: Option<Arc<Samples>>,
    /// `loads.scale`: every value times it.
    pub scale: f64,
    /// `loads.harmonics`: the mean and the first K kept (0: all the table resolves).
    pub harmonics: usize,
    /// `loads.period`: the period the file's rows cover (None: as its header says).
    #[serde(default)]
    pub period: Option<Period>,
}

impl Default for LoadsConfig {
    fn default() -> Self {
        LoadsConfig { file: None, scale: 1.0, harmonics: 0, period: None }
    }
}

/// What a boom makes of its load file: its table over the period, the
/// harmonics kept and the load on each family.
#[derive(Clone, Debug, PartialEq)]
pub struct BoomLoads {
    pub table: Arc<Table>,
    pub spectrum: Arc<Spectrum>,
    /// Per family of modes, its part of the load (None: the file loads none of its planes).
    pub families: Vec<Option<Arc<PeriodicLoad>>>,
}

impl LoadsConfig {
    pub fn validate(&self) -> Result<(), ParamError> {
        ParamError::require("loads.scale", self.scale, self.scale.is_finite(), "must be finite")
    }

    /// The file's load on `families`, a boom of `length` under `rotor`'s
    /// azimuth (None without a file); its period resolved (the header's and
    /// `loads.period`), its stations and its blade passage checked against
    /// the boom and the rotor.
    pub fn on_boom(
        &self,
        families: &[Arc<Basis>],
        length: f64,
        rotor: &RotorLoad,
    ) -> Result<Option<BoomLoads>, ParamError> {
        let Some(file) = &self.file else { return Ok(None) };
        self.validate()?;
        let refuse = |e: crate::loads::table::TableError| ParamError::new("loads.file", f64::NAN, e.to_string());
        let table = file.with_period(self.period).map_err(refuse)?;
        table.check_length(length).map_err(refuse)?;
        table.check_blades(rotor.blades).map_err(refuse)?;
        let spectrum = Spectrum::new(&table, self.harmonics);
        let drive = Drive {
            frequency: rotor.frequency,
            blades: rotor.blades,
            phase: rotor.phase,
            force_scale: rotor.dynamic_pressure * rotor.fuselage_area,
            scale: self.scale,
        };
        let on = |b: &Arc<Basis>| on_family(&table, &spectrum, &drive, b).map(Arc::new);
        let families = families.iter().map(on).collect();
        Ok(Some(BoomLoads { table: Arc::new(table), spectrum: Arc::new(spectrum), families }))
    }
}

/// What turns a table into loads: the rotor that drives its azimuth and the
/// scales of its values.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Drive {
    /// rotor.f [Hz], rotor.N, rotor.phase [rad]: ψ = phase/N + 2π f t.
    pub frequency: f64,
    pub blades: u32,
    pub phase: f64,
    /// q∞ S_F [N], which turns a coefficient into N/m (q∞ S_F c / L) or N·m/m (q∞ S_F c).
    pub force_scale: f64,
    /// loads.scale: every value times it.
    pub scale: f64,
}

fn axis_of(plane: Plane) -> Axis {
    match plane {
        Plane::Vertical => Axis::Vertical,
        Plane::Lateral => Axis::Lateral,
        Plane::Torsion => Axis::Torsion,
    }
}

/// The table's load on `basis` (a boom of its length), its harmonics
/// `spectrum`'s; None if the table loads none of the family's planes.
pub fn on_family(table: &Table, spectrum: &Spectrum, drive: &Drive, basis: &Basis) -> Option<PeriodicLoad> {
    let length = basis.length;
    let harmonics = spectrum.kept + 1;
    let mut modal = vec![vec![Complex64::new(0.0, 0.0); harmonics]; basis.modes.len()];
    let mut sides = Vec::new();
    for (side, s) in basis.sides.iter().enumerate() {
        let Some(axis) = spectrum.axis(axis_of(s.plane)) else {
            sides.push(Spread::Off);
            continue;
        };
        let unit = match (axis.coefficient, axis.axis) {
            (false, _) => 1.0,
            (true, Axis::Torsion) => drive.force_scale,
            (true, _) => drive.force_scale / length,
        } * drive.scale;
        let mut out = SideHarmonics { gauges: vec![Vec::new(); s.gauges.len()], ..SideHarmonics::default() };
        for (h, values) in axis.coefficients.iter().enumerate() {
            let values: Vec<Complex64> = values.iter().map(|c| c * unit).collect();
            let d = Distribution { stations: &table.stations, values: &values };
            for (mode, c) in modal.iter_mut().zip(&basis.components[side]) {
                mode[h] += d.project(&c.shape, length) / basis.mass_per_length;
            }
            out.force.push(d.force());
            out.moment.push(d.moment_about(0.0));
            for (g, station) in out.gauges.iter_mut().zip(&s.gauges) {
                g.push(d.moment_about(station.x));
            }
        }
        sides.push(Spread::Stations(out));
    }
    if sides.iter().all(|s| *s == Spread::Off) {
        return None;
    }
    // α = 2π ψ / span, ψ = phase/N + Ω t
    let per_psi = std::f64::consts::TAU / table.span;
    let rate = per_psi * std::f64::consts::TAU * drive.frequency;
    let phase = per_psi * drive.phase / f64::from(drive.blades);
    let frequencies = (0..harmonics).map(|h| h as f64 * rate).collect();
    Some(PeriodicLoad { name: "the load file", phase, rate, frequencies, modal, sides })
}
