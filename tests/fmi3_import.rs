//! The packed FMI 3.0 TailBoom.fmu (target/fmu/fmi3/TailBoom.fmu) loaded by
//! the `fmi` crate (rust-fmi 0.8), a real importer, against the FMI 2.0
//! TailBoom.fmu of the same cdylib: the same variables under their FMI 3
//! names (arrays for the `x[1]..x[N]` groups), bit-identical Co-Simulation
//! traces, FMU state round trips, and Model Exchange derivatives.
//!
//! rust-fmi 0.8 has no FMI 3 FMU-state API (it is `#[cfg(false)]` in its
//! sources), so the state test drives the FMU through the raw `fmi-sys`
//! binding that the crate loads from the unpacked FMU (`FmiImport::binding`).

mod common;

use std::collections::HashMap;
use std::ffi::{CStr, CString};

use fmi::fmi3::binding as b3;
use fmi::fmi3::import::Fmi3Import;
use fmi::fmi3::schema::{AbstractVariableTrait, ArrayableVariableTrait, Dimension, Variable};
use fmi::fmi3::{CoSimulation, Common, Fmi3Model, GetSet, ModelExchange};
use fmi::traits::FmiImport;

fn import3() -> Fmi3Import {
    fmi::import::from_path(common::packed_fmi3_fmu()).expect("import the FMI 3.0 TailBoom.fmu")
}

fn import2() -> fmi::fmi2::import::Fmi2Import {
    fmi::import::from_path(common::packed_fmu()).expect("import the FMI 2.0 TailBoom.fmu")
}

/// One FMI 3 variable: value reference, number of elements, type tag.
#[derive(Debug, Clone)]
struct Var3 {
    vr: u32,
    len: usize,
    kind: &'static str,
    causality: String,
}

fn variables3(imp: &Fmi3Import) -> HashMap<String, Var3> {
    let md = imp.model_description();
    let mut out = HashMap::new();
    for v in &md.model_variables.variables {
        let (name, vr, dims, kind, causality): (&str, u32, &[Dimension], &'static str, String) = match v {
            Variable::Float64(x) => {
                (x.name(), x.value_reference(), x.dimensions(), "Float64", format!("{:?}", x.causality()))
            }
            Variable::Int32(x) => {
                (x.name(), x.value_reference(), x.dimensions(), "Int32", format!("{:?}", x.causality()))
            }
            Variable::Boolean(x) => {
                (x.name(), x.value_reference(), x.dimensions(), "Boolean", format!("{:?}", x.causality()))
            }
            other => {
                let a: &dyn AbstractVariableTrait = match other {
                    Variable::Int8(x) => x,
                    Variable::UInt8(x) => x,
                    Variable::Int16(x) => x,
                    Variable::UInt16(x) => x,
                    Variable::UInt32(x) => x,
                    Variable::Int64(x) => x,
                    Variable::UInt64(x) => x,
                    Variable::Float32(x) => x,
                    Variable::String(x) => x,
                    Variable::Binary(x) => x,
                    Variable::Clock(x) => x,
                    _ => unreachable!(),
                };
                (a.name(), a.value_reference(), &[], "other", format!("{:?}", a.causality()))
            }
        };
        let len = dims
            .iter()
            .map(|d| d.as_fixed().unwrap_or_else(|| panic!("{name}: dimension is not a fixed start")) as usize)
            .product::<usize>();
        let prev = out.insert(name.to_owned(), Var3 { vr, len, kind, causality });
        assert!(prev.is_none(), "FMI 3 variable name {name} is not unique");
    }
    out
}

fn vr3(vars: &HashMap<String, Var3>, name: &str) -> u32 {
    vars.get(name).unwrap_or_else(|| panic!("FMI 3 modelDescription has no variable {name}")).vr
}

fn vr2(imp: &fmi::fmi2::import::Fmi2Import, name: &str) -> u32 {
    imp.model_description()
        .model_variable_by_name(name)
        .unwrap_or_else(|_| panic!("FMI 2 has no {name}"))
        .value_reference
}

/// `base[k]` -> (`base`, k) and `der(base[k])` -> (`der(base)`, k); anything else is a scalar.
fn split_element(name: &str) -> Option<(String, usize)> {
    let (inner, wrap) = match name.strip_prefix("der(").and_then(|s| s.strip_suffix(')')) {
        Some(inner) => (inner, true),
        None => (name, false),
    };
    let open = inner.rfind('[')?;
    let index: usize = inner.strip_suffix(']')?[open + 1..].parse().ok()?;
    let base = &inner[..open];
    Some((if wrap { format!("der({base})") } else { base.to_owned() }, index))
}

const H: f64 = 1.0 / (360.0 * 6.023); // one degree of rotor azimuth
const STEPS: usize = 400;
const STRIPS: usize = 20;
const MODES: usize = 10;

/// The strip loads of step k: a ramp along the boom, scaled in time [N/m].
fn q_z(k: usize) -> [f64; STRIPS] {
    let s = 40.0 * (0.021 * k as f64).sin() + 10.0;
    std::array::from_fn(|i| s * (i + 1) as f64 / STRIPS as f64)
}

fn f_z(k: usize) -> f64 {
    300.0 * (0.013 * k as f64).cos()
}

/// One row per step: tip.w, root.M, w[1..20], q[1..10], as bit patterns.
type Trace = Vec<Vec<u64>>;

fn bits(values: &[f64]) -> Vec<u64> {
    values.iter().map(|x| x.to_bits()).collect()
}

fn assert_same_trace(label: &str, a: &Trace, b: &Trace) {
    assert_eq!(a.len(), b.len(), "{label}: trace lengths");
    for (k, (ra, rb)) in a.iter().zip(b).enumerate() {
        if ra != rb {
            let i = ra.iter().zip(rb).position(|(x, y)| x != y).unwrap();
            panic!(
                "{label}: first difference at step {k}, column {i} (0 tip.w, 1 root.M, 2..21 w, 22..31 q): {:e} vs {:e}",
                f64::from_bits(ra[i]),
                f64::from_bits(rb[i])
            );
        }
    }
}

/// The whole FMI 3 variable list against the FMI 2 one: names, types, causalities, value references.
#[test]
fn fmi3_variables_are_the_fmi2_variables_with_arrays() {
    let (imp3, imp2) = (import3(), import2());
    let vars = variables3(&imp3);
    let md2 = imp2.model_description();

    // expected FMI 3 variables, grouped from the FMI 2 list
    let mut expected: HashMap<String, (u32, usize, &'static str, String)> = HashMap::new();
    let mut elements: HashMap<String, Vec<(usize, u32)>> = HashMap::new();
    for sv in md2.get_model_variables() {
        let kind = match sv.elem {
            fmi::schema::fmi2::ScalarVariableElement::Real(_) => "Float64",
            fmi::schema::fmi2::ScalarVariableElement::Integer(_) => "Int32",
            fmi::schema::fmi2::ScalarVariableElement::Boolean(_) => "Boolean",
            _ => "other",
        };
        let causality = format!("{:?}", sv.causality);
        match split_element(&sv.name) {
            Some((base, index)) => {
                elements.entry(base.clone()).or_default().push((index, sv.value_reference));
                let e = expected.entry(base).or_insert((sv.value_reference, 0, kind, causality.clone()));
                e.1 += 1;
                assert_eq!((e.2, &e.3), (kind, &causality), "{}: mixed types or causalities in one group", sv.name);
            }
            None => {
                expected.insert(sv.name.clone(), (sv.value_reference, 1, kind, causality));
            }
        }
    }
    for (base, mut els) in elements {
        els.sort();
        for (j, (index, vr)) in els.iter().enumerate() {
            assert_eq!(*index, j + 1, "FMI 2 group {base} is not 1..N");
            assert_eq!(*vr, els[0].1 + j as u32, "FMI 2 group {base} has non-consecutive value references");
        }
        expected.get_mut(&base).unwrap().0 = els[0].1;
    }

    let mut problems = Vec::new();
    for (name, (vr, len, kind, causality)) in &expected {
        match vars.get(name) {
            None => problems.push(format!("missing FMI 3 variable {name}")),
            Some(v) => {
                if v.vr != *vr {
                    problems.push(format!("{name}: valueReference {} but FMI 2 has {vr}", v.vr));
                }
                if v.len != *len {
                    problems.push(format!("{name}: {} elements but FMI 2 has {len}", v.len));
                }
                if v.kind != *kind {
                    problems.push(format!("{name}: type {} but expected {kind}", v.kind));
                }
                if &v.causality != causality {
                    problems.push(format!("{name}: causality {} but FMI 2 has {causality}", v.causality));
                }
            }
        }
    }
    let extra: Vec<_> =
        vars.iter().filter(|(n, v)| !expected.contains_key(*n) && v.causality != "Independent").collect();
    for (name, _) in &extra {
        problems.push(format!("FMI 3 variable {name} has no FMI 2 counterpart"));
    }
    let independents = vars.values().filter(|v| v.causality == "Independent").count();
    if independents != 1 {
        problems.push(format!("{independents} independent variables (FMI 3 requires exactly one)"));
    }
    assert!(problems.is_empty(), "{} problems:\n{}", problems.len(), problems.join("\n"));

    // the arrays the brief names
    for (name, len) in [("q_z", STRIPS), ("w", STRIPS), ("q", MODES), ("f", MODES), ("der(q)", MODES)] {
        assert_eq!(vars[name].len, len, "{name}");
    }
}

#[test]
fn capability_flags_are_declared() {
    let imp = import3();
    let md = imp.model_description();
    assert!(md.fmi_version.starts_with("3."), "fmiVersion {}", md.fmi_version);
    let cs = md.co_simulation.as_ref().expect("CoSimulation element");
    let me = md.model_exchange.as_ref().expect("ModelExchange element");
    assert_eq!(cs.model_identifier, "TailBoom");
    assert_eq!(me.model_identifier, "TailBoom");
    assert_eq!(cs.has_event_mode, Some(false), "hasEventMode");
    assert_eq!(cs.can_handle_variable_communication_step_size, Some(true), "canHandleVariableCommunicationStepSize");
    assert_eq!(cs.max_output_derivative_order, Some(2), "maxOutputDerivativeOrder");
    for (label, flags) in [
        (
            "CoSimulation",
            [
                cs.can_get_and_set_fmu_state,
                cs.can_serialize_fmu_state,
                cs.provides_directional_derivatives,
                cs.provides_adjoint_derivatives,
            ],
        ),
        (
            "ModelExchange",
            [
                me.can_get_and_set_fmu_state,
                me.can_serialize_fmu_state,
                me.provides_directional_derivatives,
                me.provides_adjoint_derivatives,
            ],
        ),
    ] {
        assert_eq!(
            flags,
            [Some(true); 4],
            "{label}: canGetAndSetFMUState, canSerializeFMUState, providesDirectionalDerivatives, providesAdjointDerivatives"
        );
    }
    let states: usize = md
        .model_structure
        .continuous_state_derivatives()
        .map(|u| variables3(&imp).values().find(|v| v.vr == u.value_reference).expect("derivative variable").len)
        .sum();
    assert_eq!(states, 60, "elements of the ContinuousStateDerivative variables");
}

/// The FMI 3 Co-Simulation run through rust-fmi's InstanceCS.
fn fmi3_cs_trace(imp: &Fmi3Import) -> Trace {
    let vars = variables3(imp);
    let (rotor, qz, fz) = (vr3(&vars, "rotor.enabled"), vr3(&vars, "q_z"), vr3(&vars, "F_z"));
    let (tip, m, w, q) = (vr3(&vars, "tip.w"), vr3(&vars, "root.M"), vr3(&vars, "w"), vr3(&vars, "q"));
    let mut inst = imp.instantiate_cs("cs3", false, true, false, false, &[]).expect("fmi3InstantiateCoSimulation");
    inst.set_boolean(&[rotor], &[true]).expect("set rotor.enabled");
    inst.enter_initialization_mode(None, 0.0, None).expect("fmi3EnterInitializationMode");
    inst.exit_initialization_mode().expect("fmi3ExitInitializationMode");
    let mut trace = Vec::with_capacity(STEPS);
    for k in 0..STEPS {
        inst.set_float64(&[qz], &q_z(k)).expect("set the q_z array");
        inst.set_float64(&[fz], &[f_z(k)]).expect("set F_z");
        let (mut event, mut terminate, mut early, mut last) = (false, false, false, 0.0);
        inst.do_step(k as f64 * H, H, true, &mut event, &mut terminate, &mut early, &mut last).expect("fmi3DoStep");
        assert!(!event && !terminate && !early, "step {k}: event {event}, terminate {terminate}, early return {early}");
        let mut row = [0.0; 2 + STRIPS + MODES];
        inst.get_float64(&[tip, m], &mut row[..2]).expect("get tip.w, root.M");
        inst.get_float64(&[w], &mut row[2..2 + STRIPS]).expect("get the w array");
        inst.get_float64(&[q], &mut row[2 + STRIPS..]).expect("get the q array");
        trace.push(bits(&row));
    }
    inst.terminate().expect("fmi3Terminate");
    trace
}

/// The same run through the FMI 2 FMU, the arrays element by element.
fn fmi2_cs_trace(imp: &fmi::fmi2::import::Fmi2Import) -> Trace {
    use fmi::fmi2::instance::{CoSimulation as _, Common as _};
    let (rotor, fz) = (vr2(imp, "rotor.enabled"), vr2(imp, "F_z"));
    let qz: Vec<u32> = (1..=STRIPS).map(|i| vr2(imp, &format!("q_z[{i}]"))).collect();
    let mut outs = vec![vr2(imp, "tip.w"), vr2(imp, "root.M")];
    outs.extend((1..=STRIPS).map(|i| vr2(imp, &format!("w[{i}]"))));
    outs.extend((1..=MODES).map(|i| vr2(imp, &format!("q[{i}]"))));
    let mut inst = imp.instantiate_cs("cs2", false, true).expect("fmi2Instantiate");
    inst.setup_experiment(None, 0.0, None).unwrap();
    inst.set_boolean(&[rotor], &[1]).unwrap();
    inst.enter_initialization_mode().unwrap();
    inst.exit_initialization_mode().unwrap();
    let mut trace = Vec::with_capacity(STEPS);
    for k in 0..STEPS {
        let loads = q_z(k);
        for (vr, value) in qz.iter().zip(loads) {
            inst.set_real(&[*vr], &[value]).unwrap();
        }
        inst.set_real(&[fz], &[f_z(k)]).unwrap();
        inst.do_step(k as f64 * H, H, true).unwrap();
        let mut row = vec![0.0; outs.len()];
        inst.get_real(&outs, &mut row).unwrap();
        trace.push(bits(&row));
    }
    inst.terminate().unwrap();
    trace
}

#[test]
fn fmi3_cosimulation_is_bit_identical_to_fmi2() {
    let three = fmi3_cs_trace(&import3());
    let two = fmi2_cs_trace(&import2());
    let peak = two.iter().map(|r| f64::from_bits(r[0]).abs()).fold(0.0, f64::max);
    assert!(peak > 1e-6, "the load moved the tip: peak |tip.w| = {peak:e} m");
    assert!(three.iter().any(|r| r[2 + STRIPS..].iter().any(|&x| f64::from_bits(x) != 0.0)), "q moved");
    assert_same_trace("FMI 3 vs FMI 2", &three, &two);
}

// ---------- FMU state through the raw fmi-sys binding ----------

unsafe extern "C" fn log_message(
    _env: b3::fmi3InstanceEnvironment,
    status: b3::fmi3Status,
    category: b3::fmi3String,
    message: b3::fmi3String,
) {
    let text = |p: b3::fmi3String| {
        if p.is_null() {
            String::new()
        } else {
            unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
        }
    };
    eprintln!("[fmu status {status}] {}: {}", text(category), text(message));
}

/// A Co-Simulation instance on the raw binding, for the calls rust-fmi 0.8 does not wrap.
struct Raw {
    lib: b3::Fmi3Binding,
    inst: b3::fmi3Instance,
}

fn ok(call: &str, status: b3::fmi3Status) {
    assert_eq!(status, b3::fmi3Status_fmi3OK, "{call} returned status {status}");
}

impl Raw {
    fn new(imp: &Fmi3Import, name: &str) -> Self {
        let lib = imp.binding("TailBoom").expect("load binaries/x86_64-linux/TailBoom.so");
        let name = CString::new(name).unwrap();
        let token = CString::new(imp.model_description().instantiation_token.as_str()).unwrap();
        let resources = CString::new(imp.canonical_resource_path_string()).unwrap();
        let inst = unsafe {
            lib.fmi3InstantiateCoSimulation(
                name.as_ptr(),
                token.as_ptr(),
                resources.as_ptr(),
                false,
                true,
                false,
                false,
                std::ptr::null(),
                0,
                std::ptr::null_mut(),
                Some(log_message),
                None,
            )
        };
        assert!(!inst.is_null(), "fmi3InstantiateCoSimulation returned NULL");
        Raw { lib, inst }
    }
    fn set_f64(&mut self, vr: u32, values: &[f64]) {
        ok("fmi3SetFloat64", unsafe { self.lib.fmi3SetFloat64(self.inst, &vr, 1, values.as_ptr(), values.len()) });
    }
    fn get_f64(&mut self, vr: u32, values: &mut [f64]) {
        ok("fmi3GetFloat64", unsafe { self.lib.fmi3GetFloat64(self.inst, &vr, 1, values.as_mut_ptr(), values.len()) });
    }
    fn init(&mut self, rotor: u32) {
        ok("fmi3SetBoolean", unsafe { self.lib.fmi3SetBoolean(self.inst, &rotor, 1, &true, 1) });
        ok("fmi3EnterInitializationMode", unsafe {
            self.lib.fmi3EnterInitializationMode(self.inst, false, 0.0, 0.0, false, 0.0)
        });
        ok("fmi3ExitInitializationMode", unsafe { self.lib.fmi3ExitInitializationMode(self.inst) });
    }
    fn step(&mut self, t: f64, h: f64) {
        let (mut event, mut terminate, mut early, mut last) = (false, false, false, 0.0);
        ok("fmi3DoStep", unsafe {
            self.lib.fmi3DoStep(self.inst, t, h, false, &mut event, &mut terminate, &mut early, &mut last)
        });
        assert!(!event && !terminate && !early);
    }
    fn get_state(&mut self) -> b3::fmi3FMUState {
        let mut s: b3::fmi3FMUState = std::ptr::null_mut();
        ok("fmi3GetFMUState", unsafe { self.lib.fmi3GetFMUState(self.inst, &mut s) });
        assert!(!s.is_null(), "fmi3GetFMUState gave a NULL state");
        s
    }
    fn set_state(&mut self, s: b3::fmi3FMUState) {
        ok("fmi3SetFMUState", unsafe { self.lib.fmi3SetFMUState(self.inst, s) });
    }
    fn free_state(&mut self, mut s: b3::fmi3FMUState) {
        ok("fmi3FreeFMUState", unsafe { self.lib.fmi3FreeFMUState(self.inst, &mut s) });
        assert!(s.is_null(), "fmi3FreeFMUState must set the state to NULL");
    }
    fn serialize(&mut self, s: b3::fmi3FMUState) -> Vec<u8> {
        let mut size = 0usize;
        ok("fmi3SerializedFMUStateSize", unsafe { self.lib.fmi3SerializedFMUStateSize(self.inst, s, &mut size) });
        assert!(size > 0, "serialized state size 0");
        let mut bytes = vec![0u8; size];
        ok("fmi3SerializeFMUState", unsafe { self.lib.fmi3SerializeFMUState(self.inst, s, bytes.as_mut_ptr(), size) });
        bytes
    }
    fn deserialize(&mut self, bytes: &[u8]) -> b3::fmi3FMUState {
        let mut s: b3::fmi3FMUState = std::ptr::null_mut();
        ok("fmi3DeserializeFMUState", unsafe {
            self.lib.fmi3DeserializeFMUState(self.inst, bytes.as_ptr(), bytes.len(), &mut s)
        });
        assert!(!s.is_null(), "fmi3DeserializeFMUState gave a NULL state");
        s
    }
}

impl Drop for Raw {
    fn drop(&mut self) {
        unsafe { self.lib.fmi3FreeInstance(self.inst) };
    }
}

#[test]
fn fmu_state_serialization_continues_bit_identically() {
    let imp = import3();
    let vars = variables3(&imp);
    let (rotor, qz, tip, m, w, q) = (
        vr3(&vars, "rotor.enabled"),
        vr3(&vars, "q_z"),
        vr3(&vars, "tip.w"),
        vr3(&vars, "root.M"),
        vr3(&vars, "w"),
        vr3(&vars, "q"),
    );
    let run = |fmu: &mut Raw, from: usize| -> Trace {
        (from..from + 200)
            .map(|k| {
                fmu.set_f64(qz, &q_z(k));
                fmu.step(k as f64 * H, H);
                let mut row = [0.0; 2 + STRIPS + MODES];
                fmu.get_f64(tip, &mut row[..1]);
                fmu.get_f64(m, &mut row[1..2]);
                fmu.get_f64(w, &mut row[2..2 + STRIPS]);
                fmu.get_f64(q, &mut row[2 + STRIPS..]);
                bits(&row)
            })
            .collect()
    };

    // the uninterrupted run
    let mut straight = Raw::new(&imp, "straight");
    straight.init(rotor);
    run(&mut straight, 0);
    let uninterrupted = run(&mut straight, 200);

    // the interrupted one: state at step 200, continued, rolled back, serialized, restored
    let mut fmu = Raw::new(&imp, "rollback");
    fmu.init(rotor);
    run(&mut fmu, 0);
    let state = fmu.get_state();
    let bytes = fmu.serialize(state);
    let first = run(&mut fmu, 200);
    assert_same_trace("continuation vs uninterrupted run", &first, &uninterrupted);

    assert_eq!(fmu.serialize(state), bytes, "the saved state, serialized again after the FMU moved on, changed");
    fmu.set_state(state);
    assert_same_trace("after fmi3SetFMUState", &run(&mut fmu, 200), &uninterrupted);

    let restored = fmu.deserialize(&bytes);
    assert_eq!(fmu.serialize(restored), bytes, "deserialize -> serialize is not the identity on the bytes");
    fmu.set_state(restored);
    assert_same_trace("after deserialize + fmi3SetFMUState", &run(&mut fmu, 200), &uninterrupted);

    // a state deserialized into a fresh instance that never stepped
    let mut fresh = Raw::new(&imp, "fresh");
    fresh.init(rotor);
    let moved = fresh.deserialize(&bytes);
    fresh.set_state(moved);
    assert_same_trace("fresh instance after deserialize", &run(&mut fresh, 200), &uninterrupted);
    fresh.free_state(moved);

    fmu.free_state(restored);
    fmu.free_state(state);
}

// ---------- Model Exchange ----------

#[test]
fn model_exchange_has_60_states_and_loaded_derivatives() {
    let imp = import3();
    let vars = variables3(&imp);
    let fz = vr3(&vars, "F_z");
    let mut inst = imp.instantiate_me("me3", false, true).expect("fmi3InstantiateModelExchange");
    inst.enter_initialization_mode(None, 0.0, None).expect("fmi3EnterInitializationMode");
    inst.set_float64(&[fz], &[1500.0]).expect("set F_z");
    inst.exit_initialization_mode().expect("fmi3ExitInitializationMode");
    let mut flags = fmi::EventFlags::default();
    loop {
        inst.update_discrete_states(&mut flags).expect("fmi3UpdateDiscreteStates");
        assert!(!flags.terminate_simulation);
        if !flags.discrete_states_need_update {
            break;
        }
    }
    inst.enter_continuous_time_mode().expect("fmi3EnterContinuousTimeMode");
    let n = inst.get_number_of_continuous_states().expect("fmi3GetNumberOfContinuousStates");
    assert_eq!(n, 60);
    assert_eq!(inst.get_number_of_event_indicators().expect("fmi3GetNumberOfEventIndicators"), 0);
    inst.set_time(0.0).expect("fmi3SetTime");
    let mut x = vec![f64::NAN; n];
    inst.get_continuous_states(&mut x).expect("fmi3GetContinuousStates");
    assert!(x.iter().all(|&v| v == 0.0), "the boom starts at rest: {x:?}");
    let mut dx = vec![f64::NAN; n];
    inst.get_continuous_state_derivatives(&mut dx).expect("fmi3GetContinuousStateDerivatives");
    assert!(dx[..MODES].iter().all(|&v| v == 0.0), "der(q) = q_dot = 0 at rest: {:?}", &dx[..MODES]);
    assert!(dx[MODES] != 0.0 && dx[MODES].is_finite(), "der(q_dot[1]) under F_z = 1500 N: {}", dx[MODES]);

    // the same derivatives as the FMI 2 Model Exchange interface
    use fmi::fmi2::instance::{Common as _, ModelExchange as _};
    let imp2 = import2();
    let mut me2 = imp2.instantiate_me("me2", false, true).expect("fmi2Instantiate");
    me2.setup_experiment(None, 0.0, None).unwrap();
    me2.enter_initialization_mode().unwrap();
    me2.set_real(&[vr2(&imp2, "F_z")], &[1500.0]).unwrap();
    me2.exit_initialization_mode().unwrap();
    let mut flags2 = fmi::EventFlags::default();
    me2.new_discrete_states(&mut flags2).unwrap();
    me2.enter_continuous_time_mode().unwrap();
    me2.set_time(0.0).unwrap();
    let mut dx2 = vec![f64::NAN; n];
    me2.get_derivatives(&mut dx2).unwrap();
    assert_eq!(bits(&dx), bits(&dx2), "FMI 3 vs FMI 2 derivatives at t = 0");

    // and at a state away from rest
    let x1: Vec<f64> = (0..n).map(|i| 1e-4 * ((i as f64) * 0.7).sin()).collect();
    inst.set_time(0.25).unwrap();
    inst.set_continuous_states(&x1).expect("fmi3SetContinuousStates");
    me2.set_time(0.25).unwrap();
    me2.set_continuous_states(&x1).unwrap();
    inst.get_continuous_state_derivatives(&mut dx).unwrap();
    me2.get_derivatives(&mut dx2).unwrap();
    assert_eq!(bits(&dx), bits(&dx2), "FMI 3 vs FMI 2 derivatives at t = 0.25, x != 0");
    let mut kept = [0i32];
    inst.get_int32(&[vr3(&vars, "nModes")], &mut kept).expect("get nModes");
    let kept = kept[0] as usize;
    assert!((1..=MODES).contains(&kept), "nModes = {kept}");
    assert_eq!(&dx[..kept], &x1[MODES..MODES + kept], "der(q) = q_dot for the nModes kept modes");
    inst.terminate().expect("fmi3Terminate");
}
