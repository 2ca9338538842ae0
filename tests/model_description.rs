//! modelDescription.xml: generated from the variable table, committed, and
//! consistent with what the importers read.

use fmi::fmi2::schema::Fmi2ModelDescription;
use sha2::{Digest, Sha256};
use std::str::FromStr;
use tailboom::fmi::variables::{table, Role};
use tailboom::fmi::xml::{guid, model_description};

#[test]
fn committed_description_is_current() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/modelDescription/modelDescription.xml");
    let committed = std::fs::read_to_string(path).expect("modelDescription/modelDescription.xml is committed");
    assert!(
        committed == model_description(),
        "modelDescription/modelDescription.xml is stale: run `cargo run --release -p fmu-build -- --update-description`"
    );
}

#[test]
fn committed_rotor_load_description_is_current() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/modelDescription/RotorLoad.xml");
    let committed = std::fs::read_to_string(path).expect("modelDescription/RotorLoad.xml is committed");
    let rotor = &tailboom::fmi::model::ROTOR_LOAD;
    assert!(committed == rotor.description_xml(), "RotorLoad.xml is stale: run fmu-build --update-description");
    assert_ne!(rotor.guid(), guid(), "the two models have their own GUIDs");
}

#[test]
fn committed_fmi3_descriptions_are_current() {
    for (model, file) in [
        (&tailboom::fmi::model::TAIL_BOOM, "modelDescription.xml"),
        (&tailboom::fmi::model::ROTOR_LOAD, "RotorLoad.xml"),
    ] {
        let path = format!("{}/modelDescription/fmi3/{file}", env!("CARGO_MANIFEST_DIR"));
        let committed = std::fs::read_to_string(&path).unwrap_or_else(|_| panic!("{path} is committed"));
        assert!(committed == model.description_xml3(), "{path} is stale: run fmu-build --update-description");
        assert!(committed.contains(&format!("instantiationToken=\"{}\"", model.token())));
        assert_ne!(model.token(), model.guid(), "the FMI 3.0 token is the hash of the FMI 3.0 description");
    }
}

#[test]
fn guid_is_the_hash_of_the_description() {
    let blank = model_description().replace(guid(), "");
    let digest = Sha256::digest(blank.as_bytes());
    let hex: String = digest[..16].iter().map(|b| format!("{b:02x}")).collect();
    assert_eq!(guid().replace(['{', '}', '-'], ""), hex);
}

#[test]
fn importer_reads_every_variable_back() {
    let md = Fmi2ModelDescription::from_str(model_description()).expect("fmi-schema parses it");
    let vars = &md.model_variables.variables;
    assert_eq!(vars.len(), table().len());
    for (parsed, ours) in vars.iter().zip(table()) {
        assert_eq!(parsed.name, ours.name);
        assert_eq!(parsed.value_reference, ours.vr);
    }
    let mut names: Vec<&str> = table().iter().map(|v| v.name.as_str()).collect();
    names.sort();
    names.dedup();
    assert_eq!(names.len(), table().len(), "names are unique");
    let cs = md.co_simulation.expect("a CoSimulation element");
    assert_eq!(cs.model_identifier, "TailBoom");
}

#[test]
fn every_real_has_a_unit_or_is_dimensionless_by_name() {
    let dimensionless = [
        "gamma",
        "zeta",
        "rotor.alpha1",
        "rotor.alpha2",
        "rotor.alpha3",
        "NomegaBar",
        "tailRotor.a1",
        "tailRotor.a2",
        "loads.scale",
    ];
    for v in table().iter().filter(|v| v.kind == tailboom::fmi::variables::Kind::Real) {
        let per_mode_damping = ["zeta_vert[", "zeta_lat[", "zeta_tor["].iter().any(|p| v.name.starts_with(p));
        assert!(
            v.unit.is_some() || dimensionless.contains(&v.name.as_str()) || per_mode_damping,
            "{} has no unit",
            v.name
        );
        assert!(!v.description.is_empty(), "{} has no description", v.name);
    }
}

/// Each `<Unknown>` of a ModelStructure block: its name and its dependencies' names.
fn unknowns(block: &str) -> std::collections::HashMap<String, Vec<String>> {
    let name = |i: &str| table()[i.parse::<usize>().unwrap() - 1].name.clone();
    block
        .lines()
        .filter(|l| l.contains("<Unknown"))
        .map(|l| {
            let attr = |a: &str| l.split(&format!("{a}=\"")).nth(1).unwrap().split('"').next().unwrap().to_string();
            (name(&attr("index")), attr("dependencies").split_whitespace().map(name).collect())
        })
        .collect()
}

#[test]
fn outputs_feed_through_only_where_the_physics_does() {
    let xml = model_description();
    let outputs = &xml[xml.find("<Outputs>").unwrap()..xml.find("</Outputs>").unwrap()];
    let count = table().iter().filter(|v| matches!(v.role, Role::Output(_))).count();
    assert_eq!(outputs.matches("<Unknown").count(), count);
    let deps = unknowns(outputs);
    let inputs = |prefixes: &[&str]| -> Vec<String> {
        let mut v: Vec<String> = table()
            .iter()
            .filter(|v| matches!(v.role, Role::Input(_)) && prefixes.iter().any(|p| v.name.starts_with(p)))
            .map(|v| v.name.clone())
            .collect();
        v.sort();
        v
    };
    let vertical = inputs(&["F_z", "q_z[", "F_tip_z", "root.a_z", "root.alpha"]);
    let vertical: Vec<String> = vertical.into_iter().filter(|n| n != "root.alpha_lat" && n != "root.alpha_x").collect();
    let lateral = inputs(&["F_y", "q_y[", "F_tip_y", "root.a_y", "root.alpha_lat"]);
    let torsion = inputs(&["T_tip", "t_x[", "root.alpha_x"]);
    assert_eq!((vertical.len(), lateral.len(), torsion.len()), (24, 24, 22));
    // Feedthrough: the inputs among an output's dependencies (the rest are states).
    let is_input = |n: &String| tailboom::fmi::variables::by_name(n).is_some_and(|v| matches!(v.role, Role::Input(_)));
    let sorted = |n: &str| {
        let mut d: Vec<String> = deps[n].iter().filter(|d| is_input(d)).cloned().collect();
        d.sort();
        d
    };
    for n in ["tip.w_ddot", "root.M", "root.Q", "root.strain", "gauge[1].M", "gauge[4].strain"] {
        assert_eq!(sorted(n), vertical, "{n}");
    }
    for n in ["tip.v_ddot", "root.M_lat", "root.Q_lat", "root.strain_lat"] {
        assert_eq!(sorted(n), lateral, "{n}");
    }
    for n in ["root.T", "root.tau"] {
        assert_eq!(sorted(n), torsion, "{n}");
    }
    let mut both = [vertical, lateral].concat();
    both.sort();
    assert_eq!(sorted("root.strain_max"), both);
    for n in ["tip.w", "tip.v", "tip.phi", "w[3]", "v[3]", "q[1]", "tip.relDeflection"] {
        assert!(sorted(n).is_empty(), "{n} has no feedthrough");
    }
    // Model Exchange: outputs list the states they read.
    let mut tip: Vec<String> = deps["tip.w"].clone();
    tip.sort();
    let mut positions: Vec<String> = (1..=10).map(|n| format!("q[{n}]")).collect();
    positions.sort();
    assert_eq!(tip, positions);
    assert_eq!(deps["q[4]"], ["q[4]"]);
    assert!(deps["root.T"].contains(&"q_tor_dot[7]".to_string()) && !deps["root.T"].contains(&"q[1]".to_string()));
    let fed = deps.keys().filter(|n| !sorted(n).is_empty()).count();
    assert_eq!(fed, 4 + 2 * tailboom::GAUGES + 4 + 2 + 1 + tailboom::GAUGES, "nothing else feeds through");
}

#[test]
fn state_derivatives_depend_on_their_mode_and_their_family_inputs() {
    let xml = model_description();
    let block = &xml[xml.find("<Derivatives>").unwrap()..xml.find("</Derivatives>").unwrap()];
    let deps = unknowns(block);
    assert_eq!(deps.len(), 60, "(q, q_dot) of 10 modes in 3 families");
    assert_eq!(deps["der(q[3])"], ["q_dot[3]"]);
    let d = &deps["der(q_lat_dot[2])"];
    assert!(d.contains(&"q_lat[2]".to_string()) && d.contains(&"q_lat_dot[2]".to_string()), "{d:?}");
    assert!(d.contains(&"F_y".to_string()) && !d.contains(&"F_z".to_string()) && d.len() == 2 + 24, "{d:?}");
    assert_eq!(deps["der(q_tor_dot[1])"].len(), 2 + 22);
    // Each derivative names its state.
    let der = table().iter().find(|v| v.name == "der(q_tor[5])").unwrap();
    assert_eq!(table()[der.derivative_of.unwrap() as usize].name, "q_tor[5]");
}

/// FMI Library (FMUComplianceChecker, PyFMI and the tools built on it) skips a
/// `<ModelExchange>` that follows `<CoSimulation>`, though the schema allows
/// either order: every FMI 2.0 and 3.0 description puts Model Exchange first,
/// and right after the root element, as the standard's examples do.
#[test]
fn model_exchange_comes_before_co_simulation() {
    use tailboom::fmi::model::MODELS;
    for model in MODELS {
        for (version, xml) in [("2.0", model.description_xml()), ("3.0", model.description_xml3())] {
            let elements: Vec<&str> = xml
                .lines()
                .map(str::trim_start)
                .filter_map(|l| l.strip_prefix('<'))
                .filter(|l| !l.starts_with(['?', '/']))
                .map(|l| l.split([' ', '>', '/']).next().unwrap_or(""))
                .collect();
            let (me, cs) = (
                elements.iter().position(|e| *e == "ModelExchange"),
                elements.iter().position(|e| *e == "CoSimulation"),
            );
            let what = format!("{} FMI {version}: elements {:?}", model.name, &elements[..4.min(elements.len())]);
            assert_eq!(elements[0], "fmiModelDescription", "{what}");
            match (me, cs) {
                (Some(me), Some(cs)) => assert!(me == 1 && cs == 2, "{what}"),
                (None, Some(cs)) => assert!(cs == 1 && !model.model_exchange, "{what}"),
                _ => panic!("{what}: no CoSimulation element"),
            }
        }
    }
}

/// The `<ScalarVariable ...>` line of `name` in an FMI 2.0 description, and its type's line.
fn scalar<'a>(xml: &'a str, name: &str) -> (&'a str, &'a str) {
    let mut lines = xml.lines().skip_while(|l| !l.contains(&format!("<ScalarVariable name=\"{name}\"")));
    let head = lines.next().unwrap_or_else(|| panic!("no ScalarVariable {name}"));
    (head, lines.next().expect("its type"))
}

/// The value of attribute `a` in an element's line.
fn attr<'a>(line: &'a str, a: &str) -> Option<&'a str> {
    line.split(&format!(" {a}=\"")).nth(1).map(|rest| rest.split('"').next().unwrap())
}

#[test]
fn offsets_and_per_mode_damping_are_appended_parameters() {
    let xml = model_description();
    let first_new = table().iter().position(|v| v.name == "mass[1].y").expect("mass[1].y");
    assert_eq!(first_new, table().iter().position(|v| v.name == "tailRotor.height").unwrap() + 1, "appended");
    for k in 1..=4 {
        for axis in ["y", "z"] {
            let name = format!("mass[{k}].{axis}");
            let (head, real) = scalar(xml, &name);
            assert_eq!(
                [attr(head, "causality"), attr(head, "variability"), attr(head, "initial")],
                [Some("parameter"), Some("fixed"), Some("exact")],
                "{head}"
            );
            assert!(attr(head, "description").unwrap().contains("centre of gravity"), "{head}");
            assert_eq!([attr(real, "unit"), attr(real, "start")], [Some("m"), Some("0")], "{real}");
        }
        for inertia in ["J", "Jx"] {
            let (head, _) = scalar(xml, &format!("mass[{k}].{inertia}"));
            assert!(attr(head, "description").unwrap().contains("its own centre of gravity"), "{head}");
        }
    }
    let mut count = 0;
    for family in ["zeta_vert", "zeta_lat", "zeta_tor"] {
        for n in 1..=10 {
            let (head, real) = scalar(xml, &format!("{family}[{n}]"));
            assert_eq!([attr(head, "causality"), attr(head, "variability")], [Some("parameter"), Some("tunable")]);
            let doc = attr(head, "description").unwrap();
            assert!(doc.contains(&format!(" mode {n},")) && doc.contains("-1 (default): take zeta"), "{doc}");
            assert_eq!([attr(real, "unit"), attr(real, "min"), attr(real, "start")], [None, Some("-1"), Some("-1")]);
            count += 1;
        }
    }
    let file = table().iter().position(|v| v.name == "modes.file").expect("modes.file");
    assert_eq!(first_new + 8 + count, file, "nothing between them and modes.file");
    // after modes.file, the strip velocities of the release after it, then the load file's parameters, loads.period last
    let after: Vec<&str> = table()[file + 1..].iter().map(|v| v.name.as_str()).collect();
    let mut later: Vec<String> =
        ["w_dot", "v_dot"].iter().flat_map(|p| (1..=20).map(move |i| format!("{p}[{i}]"))).collect();
    later.extend(["loads.file", "loads.scale", "loads.harmonics", "loads.period"].map(String::from));
    assert_eq!(after, later);
    // FMI 3.0: the offsets scalars in metres, each family's damping one tunable array of 10.
    let xml3 = tailboom::fmi::model::TAIL_BOOM.description_xml3();
    let line = |name: &str| xml3.lines().find(|l| l.contains(&format!("<Float64 name=\"{name}\""))).expect(name);
    assert_eq!(attr(line("mass[3].z"), "declaredType"), Some("m"));
    for family in ["zeta_vert", "zeta_lat", "zeta_tor"] {
        let l = line(family);
        assert_eq!([attr(l, "variability"), attr(l, "min")], [Some("tunable"), Some("-1")], "{l}");
        assert_eq!(attr(l, "start"), Some(["-1"; 10].join(" ").as_str()), "{l}");
        assert!(attr(l, "description").unwrap().contains("modes 1…10"), "{l}");
    }
    assert!(!tailboom::fmi::model::ROTOR_LOAD.description_xml().contains("zeta_"), "RotorLoad has none");
}

#[test]
fn offsets_make_the_frequencies_and_m_total_but_damping_none() {
    let xml = model_description();
    let block = &xml[xml.find("<InitialUnknowns>").unwrap()..xml.find("</InitialUnknowns>").unwrap()];
    let deps = unknowns(block);
    for unknown in ["f[1]", "f_lat[3]", "f_tor[10]", "m_total"] {
        let d = &deps[unknown];
        for k in 1..=4 {
            for axis in ["y", "z"] {
                assert!(d.contains(&format!("mass[{k}].{axis}")), "{unknown} depends on mass[{k}].{axis}: {d:?}");
            }
        }
        assert!(!d.iter().any(|n| n.starts_with("zeta")), "{unknown}: {d:?}");
    }
}
