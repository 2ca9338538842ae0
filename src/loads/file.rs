//! A boom's load file as its configuration holds it (its samples, the
//! period they cover, its scale, the harmonics kept), checked against the
//! boom, and the periodic load it makes on each family of modes.

use crate::error::ParamError;
use crate::loads::fourier::Spectrum;
use crate::loads::periodic::{Drive, PeriodicLoad};
use crate::loads::table::{Period, Samples, Table};
use crate::physics::basis::Basis;
use crate::physics::load::RotorLoad;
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
        let on = |b: &Arc<Basis>| PeriodicLoad::from_table(&table, &spectrum, &drive, b).map(Arc::new);
        let families = families.iter().map(on).collect();
        Ok(Some(BoomLoads { table: Arc::new(table), spectrum: Arc::new(spectrum), families }))
    }
}
