//! FMU parameters by name, as text: `--set NAME=VALUE` and `--params FILE.toml`.
//! The master turns each value into the variable's type from the FMU's
//! modelDescription, so any parameter the FMU declares can be set.

use anyhow::{bail, Context, Result};
use clap::Args;
use std::path::{Path, PathBuf};

/// (name, value) pairs, applied in order: a later one wins.
pub type Params = Vec<(String, String)>;

#[derive(Args, Clone, Debug, Default)]
pub struct ParamArgs {
    /// TOML file of FMU parameters: `gamma = -0.02914`, `"rotor.f" = 6.0` or `[rotor]` tables
    #[arg(long, value_name = "FILE.toml")]
    pub params: Option<PathBuf>,
    /// Set any FMU parameter by its modelDescription name, e.g. --set rotor.N=5 (repeatable; after --params)
    #[arg(long = "set", value_name = "NAME=VALUE")]
    pub set: Vec<String>,
}

impl ParamArgs {
    pub fn resolve(&self) -> Result<Params> {
        let mut out = match &self.params {
            Some(path) => read_toml(path)?,
            None => Vec::new(),
        };
        for item in &self.set {
            out.push(split_assignment(item)?);
        }
        Ok(out)
    }
}

/// "NAME=VALUE" → (NAME, VALUE), both trimmed.
pub fn split_assignment(item: &str) -> Result<(String, String)> {
    match item.split_once('=') {
        Some((name, value)) if !name.trim().is_empty() => Ok((name.trim().into(), value.trim().into())),
        _ => bail!("{item:?} is not NAME=VALUE"),
    }
}

pub fn read_toml(path: &Path) -> Result<Params> {
    let text = std::fs::read_to_string(path).with_context(|| format!("reading {}", path.display()))?;
    let table: toml::Table = text.parse().with_context(|| format!("parsing {}", path.display()))?;
    flatten(&table, "").with_context(|| format!("in {}", path.display()))
}

/// A TOML table as dotted names: `[rotor] f = 6` is `rotor.f`.
pub fn flatten(table: &toml::Table, prefix: &str) -> Result<Params> {
    let mut out = Vec::new();
    for (key, value) in table {
        let name = if prefix.is_empty() { key.clone() } else { format!("{prefix}.{key}") };
        match value {
            toml::Value::Table(inner) => out.extend(flatten(inner, &name)?),
            other => out.push((name.clone(), scalar(other).with_context(|| format!("parameter {name}"))?)),
        }
    }
    Ok(out)
}

/// A TOML scalar as the text the master parses (floats round-trip exactly).
pub fn scalar(value: &toml::Value) -> Result<String> {
    Ok(match value {
        toml::Value::Float(v) => v.to_string(),
        toml::Value::Integer(v) => v.to_string(),
        toml::Value::Boolean(v) => v.to_string(),
        toml::Value::String(v) => v.clone(),
        other => bail!("{other} is not a number, boolean or string"),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nested_tables_become_dotted_names() {
        let table: toml::Table = "gamma = -0.02914\nnModes = 6\n[rotor]\nf = 6.5\nenabled = false\n".parse().unwrap();
        let got = flatten(&table, "").unwrap();
        let want = [("gamma", "-0.02914"), ("nModes", "6"), ("rotor.enabled", "false"), ("rotor.f", "6.5")];
        let mut got_sorted = got.clone();
        got_sorted.sort();
        assert_eq!(got_sorted, want.map(|(a, b)| (a.to_string(), b.to_string())));
        assert!(flatten(&"x = [1, 2]".parse().unwrap(), "").is_err());
    }

    #[test]
    fn assignments_need_a_name() {
        assert_eq!(split_assignment(" rotor.N = 5").unwrap(), ("rotor.N".into(), "5".into()));
        assert!(split_assignment("=5").is_err() && split_assignment("gamma").is_err());
    }
}
