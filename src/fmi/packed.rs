//! The files a packed variant of TailBoom carries in its resources/
//! (`fmu-build --modes FILE --loads FILE [--period P] --name NAME`): a modal
//! model file, a periodic load file, or both, each checked as an instance
//! checks it, and the defaults that start `modes.file`, `loads.file` and
//! `loads.period` at them.

use super::defaults::Defaults;
use super::variables::{LOADS_FILE, LOADS_PERIOD, MODES_FILE};
use super::{loads_file, modes_file};
use crate::loads::table::Period;
use crate::physics::boom::{Boom, BoomConfig};
use serde_json::Value as Json;
use std::collections::BTreeMap;

/// A variant's files, each (its name in resources/, its text), and the
/// period of the load file's rows (None: as its header says).
#[derive(Clone, Copy, Debug, Default)]
pub struct Packed<'a> {
    pub modes: Option<(&'a str, &'a str)>,
    pub loads: Option<(&'a str, &'a str)>,
    pub period: Option<Period>,
}

impl Defaults {
    /// A variant of TailBoom named `name` that carries `files`: the boom
    /// the modal model file's (its gauges at 1/8, 1/4, 1/2 and 3/4 of its
    /// length), under the load file, checked on that boom. The description
    /// names each file and its digest, so another file's variant has another GUID.
    pub fn of_files(name: &str, files: &Packed) -> Result<Defaults, String> {
        let mut config = BoomConfig::default();
        let mut start = BTreeMap::new();
        let mut about = Vec::new();
        if let Some((file_name, text)) = files.modes {
            let model = modes_file::parse(file_name, text)?;
            config.gauges = BoomConfig::default_gauges(model.file.length);
            start.insert(MODES_FILE.to_string(), Json::String(file_name.into()));
            for (k, x) in config.gauges.iter().enumerate() {
                start.insert(format!("gauge[{}].x", k + 1), (*x).into());
            }
            let f = &model.file;
            about.push(format!("of {}: {} (model sha256 {})", f.name, f.source, model.short_digest()));
            config.model = Some(model);
        }
        if let Some((file_name, text)) = files.loads {
            config.loads.file = Some(loads_file::parse(file_name, text)?);
            config.loads.period = files.period;
            start.insert(LOADS_FILE.to_string(), Json::String(file_name.into()));
            if let Some(p) = files.period {
                start.insert(LOADS_PERIOD.to_string(), p.code().into());
            }
        }
        let boom = Boom::new(config).map_err(|e| match (files.loads, files.modes) {
            (Some((file, _)), _) if e.name == LOADS_FILE => format!("{}: {}", loads_file::quoted(file), e.reason),
            (_, Some((file, _))) => format!("{}: {e}", modes_file::quoted(file)),
            _ => e.to_string(),
        })?;
        if let (Some((file_name, text)), Some(loads)) = (files.loads, &boom.loads) {
            use sha2::Digest;
            let digest = sha2::Sha256::digest(text.as_bytes());
            about.push(format!(
                "under the periodic load file {file_name} ({} azimuths, {} stations, sha256 {})",
                loads.table.azimuths,
                loads.table.stations.len(),
                crate::physics::model_file::short_hex(&digest.into())
            ));
        }
        Ok(Defaults::of_tail_boom(name, format!("TailBoom {}", about.join(", ")), start))
    }
}
