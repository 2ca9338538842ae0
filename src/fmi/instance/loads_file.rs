//! The instance's periodic load file: `loads.file` names it, setting the
//! name reads and checks it (a bad file is refused and the instance keeps
//! what it had), the boom is built with it, its harmonics and their
//! residual are logged at initialization, and an FMU state belongs to the
//! file it was taken with.

use super::{refuse, Instance, Outcome, Status};
use crate::fmi::loads_file;
use crate::fmi::snapshot::Snapshot;
use crate::fmi::variables::{Value, LOADS_FILE};
use crate::loads::table::Samples;
use crate::physics::boom::Boom;
use std::sync::Arc;

impl Instance {
    /// The samples the file `name` holds: None for "", no file.
    pub(super) fn read_load_file(&self, name: &str) -> Outcome<Option<Arc<Samples>>> {
        if name.is_empty() {
            return Ok(None);
        }
        loads_file::read(name, self.resources.as_deref()).map(Some).or_else(refuse)
    }

    /// Reads the file the model's `loads.file` starts with (a packed
    /// variant's, in its resources), once: a reset returns to it unread.
    pub(super) fn read_start_load_file(&mut self) -> Outcome {
        let start = self.model.by_name(LOADS_FILE).and_then(|v| v.start.clone());
        if let Some(Value::String(name)) = start {
            self.start_load_file = self.read_load_file(&name)?;
            self.load_file = self.start_load_file.clone();
        }
        Ok(())
    }

    /// The name `loads.file` holds in `values` ("" without the variable).
    pub(super) fn load_file_name(&self, values: &[Option<Value>]) -> Arc<str> {
        let value = self.model.by_name(LOADS_FILE).and_then(|v| values[v.vr as usize].clone());
        match value {
            Some(Value::String(name)) => name,
            _ => "".into(),
        }
    }

    /// At initialization with a load file: what it holds, the harmonics
    /// kept, and per axis the residual of the fit at the samples, station by station.
    pub(super) fn report_load_file(&self, boom: &Boom) {
        let Some(loads) = &boom.loads else { return };
        let table = &loads.table;
        let name = loads_file::quoted(&self.load_file_name(&self.values));
        let s = &loads.spectrum;
        let period = match boom.config.loads.period {
            Some(p) => format!(" (its period from loads.period = {})", p.code()),
            None => String::new(),
        };
        let line = format!(
            "{name}: {}{period}; {} of the {} harmonics it resolves kept, scaled by loads.scale = {}",
            table.extent(),
            s.kept,
            s.resolved,
            boom.config.loads.scale
        );
        self.log(Status::Ok, &line);
        for axis in &s.axes {
            let (load, coefficient) = axis.axis.names();
            let column = if axis.coefficient { coefficient } else { load };
            let stations: Vec<String> = table
                .stations
                .iter()
                .zip(axis.residual_max.iter().zip(&axis.residual_rms))
                .map(|(x, (max, rms))| format!("{x} m: {max:.3e}/{rms:.3e}"))
                .collect();
            let worst = axis.residual_max.iter().fold(0.0_f64, |m, r| m.max(*r));
            let line = format!(
                "{name}: {column}, the residual of the harmonics kept at the samples, max/RMS per station (of a peak of \
                 {:.6e}; worst {worst:.3e}): {}",
                axis.peak,
                stations.join(", ")
            );
            self.log(Status::Ok, &line);
        }
    }

    /// Refuses an FMU state taken with another load file (or none) than
    /// this instance's: its loads are not this instance's.
    pub(super) fn check_state_loads(&self, snap: &Snapshot) -> Outcome {
        let (theirs, mine) = (self.load_file_name(&snap.values), self.load_file_name(&self.values));
        if theirs == mine {
            return Ok(());
        }
        let describe = |n: &str| if n.is_empty() { "no loads.file".to_string() } else { loads_file::quoted(n) };
        refuse(format!(
            "the FMU state is of {}, this instance uses {}: restore it where that file is set",
            describe(&theirs),
            describe(&mine)
        ))
    }
}
