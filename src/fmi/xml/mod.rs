//! modelDescription.xml, FMI 2.0 and 3.0, generated from the one variable
//! table with quick-xml: what both versions share (units, log categories,
//! the dependency structure) lives here, each version's elements in its own
//! file. The GUID (FMI 3.0: the instantiation token) is a hash of the
//! description itself, so any change to the table changes it.

mod fmi2;
mod fmi3;

use super::instance::CATEGORIES;
use super::model::{Model, TAIL_BOOM};
use super::snapshot::hash64;
use super::variables::{plane_of_state, velocity, Output, Role, Value, Variable};
use crate::physics::boom::MAX_MODES;
use crate::physics::structure::Plane;
use quick_xml::events::{BytesDecl, BytesEnd, BytesStart, Event};
use quick_xml::Writer;
use sha2::{Digest, Sha256};
use std::collections::HashMap;

/// A unit: its name, SI base exponents (kg, m, s, rad) and display units (name, factor).
type Unit = (&'static str, [i32; 4], &'static [(&'static str, f64)]);

const UNITS: &[Unit] = &[
    ("1", [0, 0, 0, 0], &[]),
    ("m/m", [0, 0, 0, 0], &[("µε", 1e6)]),
    ("m", [0, 1, 0, 0], &[("mm", 1e3)]),
    ("m/s", [0, 1, -1, 0], &[("mm/s", 1e3)]),
    ("m/s2", [0, 1, -2, 0], &[]),
    ("rad/s2", [0, 0, -2, 1], &[]),
    ("rad/s", [0, 0, -1, 1], &[("deg/s", 57.29577951308232)]),
    ("N.m/m", [1, 1, -2, 0], &[]),
    ("kg", [1, 0, 0, 0], &[]),
    ("kg.m2", [1, 2, 0, 0], &[]),
    ("rad/(N.m)", [-1, -2, 2, 1], &[]),
    ("N", [1, 1, -2, 0], &[("kN", 1e-3)]),
    ("N/m", [1, 0, -2, 0], &[]),
    ("N.m", [1, 2, -2, 0], &[("kN.m", 1e-3)]),
    ("N.m2", [1, 3, -2, 0], &[]),
    ("Pa", [1, -1, -2, 0], &[("GPa", 1e-9)]),
    ("kg/m3", [1, -3, 0, 0], &[]),
    ("kg/m", [1, -1, 0, 0], &[]),
    ("m2", [0, 2, 0, 0], &[]),
    ("m4", [0, 4, 0, 0], &[]),
    ("s", [0, 0, 1, 0], &[]),
    ("Hz", [0, 0, -1, 0], &[]),
    ("rad", [0, 0, 0, 1], &[("deg", 57.29577951308232)]),
];

/// TailBoom's description with its GUID.
pub fn model_description() -> &'static str {
    TAIL_BOOM.description_xml()
}

/// TailBoom's GUID.
pub fn guid() -> &'static str {
    TAIL_BOOM.guid()
}

impl Model {
    /// The FMI 2.0 modelDescription.xml, with the GUID.
    pub fn description_xml(&self) -> &str {
        self.xml.get_or_init(|| fmi2::write(self, self.guid()))
    }

    /// "{8-4-4-4-12}" from the SHA-256 of the FMI 2.0 description without a GUID.
    pub fn guid(&self) -> &str {
        self.guid.get_or_init(|| hash_id(&fmi2::write(self, "")))
    }

    /// The FMI 3.0 modelDescription.xml, with the instantiation token.
    pub fn description_xml3(&self) -> &str {
        self.xml3.get_or_init(|| fmi3::write(self, self.token()))
    }

    /// The FMI 3.0 instantiation token, made as the GUID is.
    pub fn token(&self) -> &str {
        self.token.get_or_init(|| hash_id(&fmi3::write(self, "")))
    }

    /// A number identifying this model version, for serialized FMU states.
    pub fn hash(&self) -> u64 {
        hash64(self.guid().as_bytes())
    }
}

fn hash_id(description: &str) -> String {
    let d = Sha256::digest(description.as_bytes());
    let hex: String = d[..16].iter().map(|b| format!("{b:02x}")).collect();
    format!("{{{}-{}-{}-{}-{}}}", &hex[..8], &hex[8..12], &hex[12..16], &hex[16..20], &hex[20..32])
}

fn elem<'a>(name: &'a str, attrs: &[(&str, &str)]) -> BytesStart<'a> {
    let mut e = BytesStart::new(name);
    for (k, v) in attrs {
        e.push_attribute((*k, *v));
    }
    e
}

struct Xml(Writer<Vec<u8>>);

impl Xml {
    fn open(&mut self, name: &str, attrs: &[(&str, &str)]) {
        self.0.write_event(Event::Start(elem(name, attrs))).expect("writing to memory");
    }

    fn close(&mut self, name: &str) {
        self.0.write_event(Event::End(BytesEnd::new(name))).expect("writing to memory");
    }

    fn empty(&mut self, name: &str, attrs: &[(&str, &str)]) {
        self.0.write_event(Event::Empty(elem(name, attrs))).expect("writing to memory");
    }
}

fn flag(on: bool) -> &'static str {
    if on {
        "true"
    } else {
        "false"
    }
}

fn units(x: &mut Xml) {
    x.open("UnitDefinitions", &[]);
    for (name, [kg, m, s, rad], displays) in UNITS {
        x.open("Unit", &[("name", name)]);
        let exps: Vec<(&str, String)> = [("kg", kg), ("m", m), ("s", s), ("rad", rad)]
            .iter()
            .filter(|(_, e)| **e != 0)
            .map(|(k, e)| (*k, e.to_string()))
            .collect();
        let attrs: Vec<(&str, &str)> = exps.iter().map(|(k, v)| (*k, v.as_str())).collect();
        x.empty("BaseUnit", &attrs);
        for (display, factor) in displays.iter() {
            x.empty("DisplayUnit", &[("name", display), ("factor", &factor.to_string())]);
        }
        x.close("Unit");
    }
    x.close("UnitDefinitions");
}

/// A new document with its root element open.
fn document(attrs: &[(&str, &str)]) -> Xml {
    let mut x = Xml(Writer::new_with_indent(Vec::new(), b' ', 2));
    x.0.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None))).expect("writing to memory");
    x.open("fmiModelDescription", attrs);
    x
}

fn finish(mut x: Xml) -> String {
    x.close("fmiModelDescription");
    let mut text = String::from_utf8(x.0.into_inner()).expect("quick-xml writes UTF-8");
    text.push('\n');
    text
}

/// "tailboom <version> (Rust)".
fn tool() -> String {
    format!("tailboom {} (Rust)", env!("CARGO_PKG_VERSION"))
}

/// The elements between the interfaces and the variables, alike in both
/// versions but for the type definitions: units, types, log categories and
/// the default experiment.
fn definitions(x: &mut Xml, types: impl FnOnce(&mut Xml)) {
    units(x);
    types(x);
    x.open("LogCategories", &[]);
    for (name, description) in CATEGORIES {
        x.empty("Category", &[("name", name), ("description", description)]);
    }
    x.close("LogCategories");
    let step = format!("{}", 1.0 / (360.0 * 6.023));
    x.empty("DefaultExperiment", &[("startTime", "0"), ("stopTime", "10"), ("stepSize", &step)]);
}

fn start_text(start: &Value) -> String {
    match start {
        Value::Real(r) => r.to_string(),
        Value::Integer(i) => i.to_string(),
        Value::Boolean(b) => b.to_string(),
        Value::String(s) => s.to_string(),
    }
}

/// One unknown of ModelStructure: its row and the rows of its knowns, sorted.
struct Unknown {
    vr: u32,
    knowns: Vec<u32>,
}

/// The dependency structure, by rows, for either version to write.
struct Structure {
    outputs: Vec<Unknown>,
    derivatives: Vec<Unknown>,
    initial: Vec<Unknown>,
}

/// Outputs with the states they read and their feedthrough inputs; state
/// derivatives with theirs (Model Exchange); initial unknowns with their knowns.
fn structure(table: &[Variable], exchange: bool) -> Structure {
    // Rows by name and by state number, looked up once.
    let by_name: HashMap<&str, u32> = table.iter().map(|v| (v.name.as_str(), v.vr)).collect();
    let states: HashMap<usize, u32> = table
        .iter()
        .filter_map(|v| match v.role {
            Role::Output(Output::Modal(n)) | Role::State(n) => Some((n, v.vr)),
            _ => None,
        })
        .collect();
    let state = |i: usize| -> u32 { states[&i] };
    let inputs = |planes: &[Plane]| -> Vec<u32> {
        let fed = |v: &&Variable| matches!(v.role, Role::Input(input) if planes.contains(&input.plane));
        table.iter().filter(fed).map(|v| v.vr).collect()
    };
    let unknown = |v: &Variable, mut knowns: Vec<u32>| {
        knowns.sort_unstable();
        knowns.dedup();
        Unknown { vr: v.vr, knowns }
    };
    let outputs = table
        .iter()
        .filter_map(|v| match v.role {
            Role::Output(o) => {
                let states = if exchange { o.states().into_iter().map(state).collect() } else { Vec::new() };
                Some(unknown(v, [states, inputs(o.feedthrough())].concat()))
            }
            _ => None,
        })
        .collect();
    let derivatives = table
        .iter()
        .filter(|_| exchange)
        .filter_map(|v| match v.role {
            // q̇ is its own state; q̈ = f − 2ζω q̇ − ω² q reads both and the family's loads.
            Role::Derivative(i) if velocity(i) => {
                let plane = plane_of_state(i);
                Some(unknown(v, [vec![state(i - MAX_MODES), state(i)], inputs(&[plane])].concat()))
            }
            Role::Derivative(i) => Some(unknown(v, vec![state(i + MAX_MODES)])),
            _ => None,
        })
        .collect();
    let initial = table
        .iter()
        .filter(|v| v.is_computed() && !matches!(v.role, Role::Time))
        .map(|v| unknown(v, v.depends.names().iter().filter_map(|n| by_name.get(n).copied()).collect()))
        .collect();
    Structure { outputs, derivatives, initial }
}
