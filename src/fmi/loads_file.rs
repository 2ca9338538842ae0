//! Finding and reading the periodic load file that `loads.file` names
//! (`docs/loads-file.md`), as `modes.file`'s is found: a name in the FMU's
//! resources folder, or a path. Every failure is one line that names the
//! file and, for a bad file, the line and its value.

use super::modes_file::locate_as;
use crate::loads::table::{Samples, MAX_BYTES};
use std::path::Path;
use std::sync::Arc;

/// The samples in the file `name` names: looked up in `resources` first (a
/// relative name: a packed FMU carries its file there), then as a path.
pub fn read(name: &str, resources: Option<&Path>) -> Result<Arc<Samples>, String> {
    let path = locate_as(&quoted(name), name, resources)?;
    let at = || format!("{}: {}", quoted(name), path.display());
    let meta = std::fs::metadata(&path).map_err(|e| format!("{}: {e}", at()))?;
    if !meta.is_file() {
        return Err(format!("{}: not a regular file", at()));
    }
    if meta.len() > MAX_BYTES {
        return Err(format!("{}: {} bytes, more than a load file holds ({MAX_BYTES})", at(), meta.len()));
    }
    let text = std::fs::read_to_string(&path).map_err(|e| format!("{}: {e}", at()))?;
    parse(name, &text)
}

/// The samples in `text`, the file `name`'s, checked (whole if its header
/// names its period; else their period is checked once `loads.period` is known).
pub fn parse(name: &str, text: &str) -> Result<Arc<Samples>, String> {
    Samples::parse(text).map(Arc::new).map_err(|e| format!("{}: {e}", quoted(name)))
}

/// `loads.file "name"`, as every message names the file.
pub fn quoted(name: &str) -> String {
    format!("{} {name:?}", super::variables::LOADS_FILE)
}
