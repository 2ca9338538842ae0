//! `tailboom modes --export FILE`: a parametric boom as a modal model file
//! (`docs/modes-file.md`, format `tailboom-modes` version 1).

use anyhow::{Context, Result};
use std::path::Path;
use tailboom::physics::model_file::ModalModel;
use tailboom::Boom;

/// Equal intervals of the exported stations (the masses' stations join them).
pub const INTERVALS: usize = 200;

/// Writes `boom` to `path`, at `intervals` equal intervals.
pub fn write(boom: &Boom, name: &str, path: &Path, intervals: usize) -> Result<()> {
    let text = serde_json::to_string_pretty(&ModalModel::of_boom(boom, name, intervals)?)?;
    std::fs::write(path, text + "\n").with_context(|| format!("writing {}", path.display()))
}
