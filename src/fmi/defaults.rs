//! A packed variant of a model: the FMU's `resources/defaults.json` names
//! the model it varies, its own name and description, and the start values
//! it sets. `fmu-build --defaults FILE` writes the file beside the
//! description those start values give, so the variant has its own GUID
//! (FMI 3.0: instantiation token); at instantiation the library reads the
//! file back from the resource location and recognises the variant by it.
//! `fmu-build --modes FILE` and/or `--loads FILE`, with `--name NAME`, makes
//! such a file for a modal model file, a load file or both (`packed.rs`),
//! which the FMU then carries beside it.

use super::model::{Model, MODELS, TAIL_BOOM};
use super::variables::{Kind, Value};
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::path::Path;
use std::sync::Mutex;

/// The file's name in the FMU's resources folder.
pub const FILE: &str = "defaults.json";
const FORMAT: &str = "tailboom-defaults";
const VERSION: u32 = 1;

/// What `resources/defaults.json` holds.
#[derive(Serialize, Deserialize, Debug, Clone, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct Defaults {
    /// Always "tailboom-defaults".
    pub format: String,
    /// The format's version: 1.
    pub version: u32,
    /// The model varied: its modelIdentifier, "TailBoom" or "RotorLoad".
    pub model: String,
    /// The variant's modelName, and the name of its .fmu file.
    pub name: String,
    /// Its description, for the modelDescription.
    pub description: String,
    /// Parameter name → start value (a number, true/false for a Boolean, a
    /// JSON string for a String).
    pub start: BTreeMap<String, serde_json::Value>,
}

impl Defaults {
    /// The variant a defaults file's text describes.
    pub fn variant_of(text: &str) -> Result<Model, String> {
        let defaults: Defaults = serde_json::from_str(text).map_err(|e| e.to_string())?;
        defaults.variant()
    }

    /// The variant these defaults describe.
    pub fn variant(&self) -> Result<Model, String> {
        if self.format != FORMAT || self.version != VERSION {
            return Err(format!(
                "format {:?} version {}: expected {FORMAT:?} version {VERSION}",
                self.format, self.version
            ));
        }
        // The name becomes a file name beside the library's own FMUs.
        let plain = self.name.chars().all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '-');
        if self.name.is_empty() || !plain || MODELS.iter().any(|m| m.name == self.name) {
            return Err(format!(
                "name {:?}: give letters, digits, '_' or '-', and not a name of this library's models",
                self.name
            ));
        }
        let base = MODELS
            .into_iter()
            .find(|m| m.identifier == self.model)
            .ok_or_else(|| format!("model {:?}: not one of this library's (TailBoom, RotorLoad)", self.model))?;
        let starts = self.start.iter().map(|(name, json)| Ok((name.clone(), value(base, name, json)?)));
        base.variant(&self.name, &self.description, starts.collect::<Result<_, String>>()?)
    }
}

impl Defaults {
    /// Defaults of a variant of TailBoom named `name`, described so, with `start` values.
    pub(super) fn of_tail_boom(
        name: &str,
        description: String,
        start: BTreeMap<String, serde_json::Value>,
    ) -> Defaults {
        Defaults {
            format: FORMAT.into(),
            version: VERSION,
            model: TAIL_BOOM.identifier.into(),
            name: name.into(),
            description,
            start,
        }
    }
}

/// A JSON start value as the type of parameter `name`.
fn value(base: &Model, name: &str, json: &serde_json::Value) -> Result<Value, String> {
    let kind = base.by_name(name).map(|v| v.kind);
    let value = match (kind, json) {
        (Some(Kind::Boolean), serde_json::Value::Bool(b)) => Some(Value::Boolean(*b)),
        (Some(Kind::Integer), serde_json::Value::Number(n)) => {
            n.as_i64().and_then(|i| i32::try_from(i).ok()).map(Value::Integer)
        }
        (Some(Kind::Real), serde_json::Value::Number(n)) => n.as_f64().map(Value::Real),
        (Some(Kind::String), serde_json::Value::String(text)) => Some(Value::String(text.as_str().into())),
        (None, _) => return Err(format!("start.{name}: no such variable in {}", base.identifier)),
        _ => None,
    };
    value.ok_or_else(|| format!("start.{name} = {json}: not of its type, {:?}", kind.expect("known")))
}

/// The variants read so far, by the text of their file: a process that
/// loads the same FMU again finds its variant without rebuilding it.
static READ: Mutex<Vec<(String, &'static Model)>> = Mutex::new(Vec::new());

/// The variant in the resources folder `dir`, if it has a defaults file.
pub fn variant_in(dir: &Path) -> Result<Option<&'static Model>, String> {
    let path = dir.join(FILE);
    let text = match std::fs::read_to_string(&path) {
        Ok(text) => text,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(None),
        Err(e) => return Err(format!("{}: {e}", path.display())),
    };
    let mut read = READ.lock().unwrap_or_else(|e| e.into_inner());
    if let Some((_, model)) = read.iter().find(|(t, _)| *t == text) {
        return Ok(Some(model));
    }
    let model = Defaults::variant_of(&text).map_err(|e| format!("{}: {e}", path.display()))?;
    // Leaked on purpose: instances hold their model for the life of the process.
    let model: &'static Model = Box::leak(Box::new(model));
    read.push((text, model));
    Ok(Some(model))
}

/// The model whose identity `key` (the GUID, or the FMI 3.0 token, called
/// `what` in messages) is `id`: one of this library's, or the variant in
/// `resources`. The error names a broken defaults file, or lists what `id`
/// could have been.
pub fn find(
    (what, id): (&str, &str),
    resources: Option<&Path>,
    key: fn(&Model) -> &str,
) -> Result<&'static Model, String> {
    if let Some(model) = MODELS.into_iter().find(|m| key(m) == id) {
        return Ok(model);
    }
    let variant = resources.map(variant_in).transpose()?.flatten();
    match variant {
        Some(model) if key(model) == id => Ok(model),
        _ => {
            let known = MODELS.into_iter().chain(variant).map(|m| format!("{} {}", m.name, key(m)));
            Err(format!("{what} {id} does not match this FMU ({})", known.collect::<Vec<_>>().join(", ")))
        }
    }
}

/// The local folder an FMI 2.0 resource location names: a `file:` URI,
/// percent-encoded, with or without an authority.
pub fn folder_of_uri(uri: &str) -> Option<std::path::PathBuf> {
    let rest = uri.strip_prefix("file:")?;
    let path = match rest.strip_prefix("//") {
        Some(authority_and_path) => {
            let slash = authority_and_path.find('/')?;
            let host = &authority_and_path[..slash];
            if !(host.is_empty() || host.eq_ignore_ascii_case("localhost")) {
                return None;
            }
            &authority_and_path[slash..]
        }
        None => rest,
    };
    let decoded = percent_encoding::percent_decode_str(path).decode_utf8().ok()?;
    // a relative path would be read against the host's working directory
    decoded.starts_with('/').then(|| std::path::PathBuf::from(decoded.into_owned()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn resource_uris_of_the_usual_masters_name_their_folder() {
        for (uri, path) in [
            ("file:///tmp/a%20b/resources", "/tmp/a b/resources"),
            ("file://localhost/tmp/x/resources/", "/tmp/x/resources/"),
            ("file:/tmp/x/resources", "/tmp/x/resources"),
        ] {
            assert_eq!(folder_of_uri(uri), Some(path.into()), "{uri}");
        }
        for uri in ["http://host/x", "file://server/share/x", "/tmp/x", "file:///%ff", "file:relative/x"] {
            assert_eq!(folder_of_uri(uri), None, "{uri}");
        }
    }

    fn defaults(start: &str) -> Defaults {
        let text = format!(
            r#"{{"format": "tailboom-defaults", "version": 1, "model": "TailBoom", "name": "V3",
                "description": "variant 3", "start": {start}}}"#
        );
        serde_json::from_str(&text).expect("well-formed")
    }

    #[test]
    fn a_variant_has_its_starts_and_its_own_guid() {
        let v = defaults(r#"{"gamma": -0.02914, "rotor.enabled": true, "nModes": 6}"#).variant().unwrap();
        assert_eq!(v.by_name("gamma").unwrap().start, Some(Value::Real(-0.02914)));
        assert_eq!(v.by_name("rotor.enabled").unwrap().start, Some(Value::Boolean(true)));
        assert_eq!(v.by_name("nModes").unwrap().start, Some(Value::Integer(6)));
        assert_ne!(v.guid(), super::super::model::TAIL_BOOM.guid());
        assert_ne!(v.token(), super::super::model::TAIL_BOOM.token());
        assert!(v.description_xml().contains(r#"modelName="V3""#));
        assert!(v.description_xml().contains(r#"modelIdentifier="TailBoom""#));
    }

    #[test]
    fn bad_defaults_are_refused_by_name() {
        for (start, needle) in [
            (r#"{"gama": 1.0}"#, "start.gama: no such variable"),
            (r#"{"tip.w": 1.0}"#, "tip.w: not a parameter"),
            (r#"{"rotor.enabled": 1.0}"#, "start.rotor.enabled = 1.0: not of its type, Boolean"),
            (r#"{"nModes": 2.5}"#, "start.nModes = 2.5: not of its type, Integer"),
            (r#"{"nModes": 11}"#, "nModes = 11"),
            (r#"{"zeta": -0.5}"#, "zeta = -0.5"),
        ] {
            let e = defaults(start).variant().err().unwrap_or_else(|| panic!("{start} accepted"));
            assert!(e.contains(needle), "{start}: {e}");
        }
        let mut d = defaults("{}");
        d.version = 2;
        assert!(d.variant().err().unwrap().contains("version 2"));
        for name in ["TailBoom", "../up", "", "a b"] {
            let d = Defaults { name: name.into(), ..defaults("{}") };
            assert!(d.variant().err().unwrap_or_default().contains("name"), "{name:?} accepted");
        }
    }
}
