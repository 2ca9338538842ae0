//! modelDescription.xml, generated from the variable table with quick-xml.
//! The GUID is a hash of the description itself, so any change to the
//! table changes it.

use super::instance::CATEGORIES;
use super::model::{Model, TAIL_BOOM};
use super::snapshot::hash64;
use super::variables::{velocity, Output, Role, Value, Variable};
use crate::physics::boom::MAX_MODES;
use crate::physics::structure::Plane;
use quick_xml::events::{BytesDecl, BytesEnd, BytesStart, Event};
use quick_xml::Writer;
use sha2::{Digest, Sha256};
use std::collections::HashMap;

/// Units: name, SI base exponents (kg, m, s, rad) and display units (name, factor).
const UNITS: &[(&str, [i32; 4], &[(&str, f64)])] = &[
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
    /// modelDescription.xml, with the GUID.
    pub fn description_xml(&self) -> &str {
        self.xml.get_or_init(|| write(self, self.guid()))
    }

    /// "{8-4-4-4-12}" from the SHA-256 of the description without a GUID.
    pub fn guid(&self) -> &str {
        self.guid.get_or_init(|| {
            let d = Sha256::digest(write(self, "").as_bytes());
            let hex: String = d[..16].iter().map(|b| format!("{b:02x}")).collect();
            format!("{{{}-{}-{}-{}-{}}}", &hex[..8], &hex[8..12], &hex[12..16], &hex[16..20], &hex[20..32])
        })
    }

    /// A number identifying this model version, for serialized FMU states.
    pub fn hash(&self) -> u64 {
        hash64(self.guid().as_bytes())
    }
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

fn write(model: &Model, guid: &str) -> String {
    let mut x = Xml(Writer::new_with_indent(Vec::new(), b' ', 2));
    x.0.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None))).expect("writing to memory");
    let version = env!("CARGO_PKG_VERSION");
    let tool = format!("tailboom {version} (Rust)");
    x.open(
        "fmiModelDescription",
        &[
            ("fmiVersion", "2.0"),
            ("modelName", model.identifier),
            ("guid", guid),
            ("description", model.description),
            ("version", version),
            ("generationTool", &tool),
            ("variableNamingConvention", "structured"),
            ("numberOfEventIndicators", "0"),
        ],
    );
    x.empty(
        "CoSimulation",
        &[
            ("modelIdentifier", model.identifier),
            ("needsExecutionTool", "false"),
            ("canHandleVariableCommunicationStepSize", "true"),
            ("canInterpolateInputs", flag(model.has_inputs)),
            ("maxOutputDerivativeOrder", if model.has_inputs { "2" } else { "0" }),
            ("canRunAsynchronuously", "false"),
            ("canBeInstantiatedOnlyOncePerProcess", "false"),
            ("canNotUseMemoryManagementFunctions", "true"),
            ("canGetAndSetFMUstate", "true"),
            ("canSerializeFMUstate", "true"),
            ("providesDirectionalDerivative", flag(model.has_inputs)),
        ],
    );
    if model.model_exchange {
        x.empty(
            "ModelExchange",
            &[
                ("modelIdentifier", model.identifier),
                ("needsExecutionTool", "false"),
                ("completedIntegratorStepNotNeeded", "true"),
                ("canBeInstantiatedOnlyOncePerProcess", "false"),
                ("canNotUseMemoryManagementFunctions", "true"),
                ("canGetAndSetFMUstate", "true"),
                ("canSerializeFMUstate", "true"),
                ("providesDirectionalDerivative", "true"),
            ],
        );
    }
    units(&mut x);
    x.open("LogCategories", &[]);
    for (name, description) in CATEGORIES {
        x.empty("Category", &[("name", name), ("description", description)]);
    }
    x.close("LogCategories");
    let step = format!("{}", 1.0 / (360.0 * 6.023));
    x.empty("DefaultExperiment", &[("startTime", "0"), ("stopTime", "10"), ("stepSize", &step)]);
    x.open("ModelVariables", &[]);
    model.table().iter().for_each(|v| variable(&mut x, v));
    x.close("ModelVariables");
    structure(&mut x, model.table(), model.model_exchange);
    x.close("fmiModelDescription");
    let mut text = String::from_utf8(x.0.into_inner()).expect("quick-xml writes UTF-8");
    text.push('\n');
    text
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

fn variable(x: &mut Xml, v: &Variable) {
    let vr = v.vr.to_string();
    let mut attrs = vec![
        ("name", v.name.as_str()),
        ("valueReference", vr.as_str()),
        ("description", v.description.as_str()),
        ("causality", v.causality()),
        ("variability", v.variability()),
    ];
    if let Some(initial) = v.initial() {
        attrs.push(("initial", initial));
    }
    x.open("ScalarVariable", &attrs);
    let start = v.start.map(|s| match s {
        Value::Real(r) => r.to_string(),
        Value::Integer(i) => i.to_string(),
        Value::Boolean(b) => b.to_string(),
    });
    let (min, max) = (v.min.map(|m| m.to_string()), v.max.map(|m| m.to_string()));
    let mut attrs: Vec<(&str, &str)> = Vec::new();
    let optional =
        [("unit", v.unit), ("displayUnit", v.display_unit), ("min", min.as_deref()), ("max", max.as_deref())];
    attrs.extend(optional.iter().filter_map(|(k, val)| val.map(|val| (*k, val))));
    if let Some(s) = &start {
        attrs.push(("start", s));
    }
    let derivative = v.derivative_of.map(|vr| (vr + 1).to_string());
    if let Some(d) = &derivative {
        attrs.push(("derivative", d));
    }
    x.empty(&format!("{:?}", v.kind), &attrs);
    x.close("ScalarVariable");
}

/// Outputs with the states they read and their feedthrough inputs; state
/// derivatives with theirs (Model Exchange); initial unknowns with their knowns.
fn structure(x: &mut Xml, table: &[Variable], exchange: bool) {
    // Indices (from 1) by name and by state number, looked up once.
    let by_name: HashMap<&str, usize> = table.iter().enumerate().map(|(i, v)| (v.name.as_str(), i + 1)).collect();
    let states: HashMap<usize, usize> = table
        .iter()
        .enumerate()
        .filter_map(|(i, v)| match v.role {
            Role::Output(Output::Modal(n)) | Role::State(n) => Some((n, i + 1)),
            _ => None,
        })
        .collect();
    let index = |name: &str| by_name.get(name).copied();
    let state = |i: usize| -> usize { states[&i] };
    let inputs = |planes: &[Plane]| -> Vec<usize> {
        let fed = |v: &&Variable| matches!(v.role, Role::Input(input) if planes.contains(&input.plane));
        table.iter().filter(fed).map(|v| v.vr as usize + 1).collect()
    };
    let unknown = |x: &mut Xml, v: &Variable, mut deps: Vec<usize>| {
        deps.sort_unstable();
        deps.dedup();
        let deps: Vec<String> = deps.iter().map(usize::to_string).collect();
        x.empty("Unknown", &[("index", &(v.vr + 1).to_string()), ("dependencies", &deps.join(" "))]);
    };
    x.open("ModelStructure", &[]);
    x.open("Outputs", &[]);
    for v in table {
        if let Role::Output(o) = v.role {
            let states = if exchange { o.states().into_iter().map(state).collect() } else { Vec::new() };
            unknown(x, v, [states, inputs(o.feedthrough())].concat());
        }
    }
    x.close("Outputs");
    if exchange {
        x.open("Derivatives", &[]);
        for v in table {
            if let Role::Derivative(i) = v.role {
                // q̇ is its own state; q̈ = f − 2ζω q̇ − ω² q reads both and the family's loads.
                let deps = if velocity(i) {
                    let plane = Plane::ALL[i / (2 * MAX_MODES)];
                    [vec![state(i - MAX_MODES), state(i)], inputs(&[plane])].concat()
                } else {
                    vec![state(i + MAX_MODES)]
                };
                unknown(x, v, deps);
            }
        }
        x.close("Derivatives");
    }
    x.open("InitialUnknowns", &[]);
    let initial =
        |v: &&Variable| matches!(v.role, Role::Output(_) | Role::Calculated(_) | Role::State(_) | Role::Derivative(_));
    for v in table.iter().filter(initial) {
        unknown(x, v, v.depends.names().iter().filter_map(|n| index(n)).collect());
    }
    x.close("InitialUnknowns");
    x.close("ModelStructure");
}
