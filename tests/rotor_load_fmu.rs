//! RotorLoad.fmu (the same library, a second model) loaded by the `fmi`
//! crate: its outputs are the paper's eq. (2), evaluated here independently.

mod common;

use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common};
use fmi::traits::FmiImport;
use std::f64::consts::{PI, TAU};

/// Eq. (2) and §5 with the defaults: total load [N] at time t.
fn eq2_total(t: f64) -> f64 {
    let (q_s, a1, a2, a3, phase, n, f) = (653.7 * 4.269, 0.0189, -0.329, 0.7891, 0.15, 4.0, 6.023);
    q_s * a1 * (1.0 + a2 * (1.0 + a3 * (phase + n * TAU * f * t).cos()).powi(4))
}

#[test]
fn outputs_are_equation_2_on_the_strips() {
    common::packed_fmu();
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/target/fmu/RotorLoad.fmu");
    let import: Fmi2Import = fmi::import::from_path(path).expect("import RotorLoad.fmu");
    let md = import.model_description();
    let vr = |name: &str| md.model_variable_by_name(name).expect(name).value_reference;
    let strips: Vec<u32> = (1..=20).map(|i| vr(&format!("q_z[{i}]"))).collect();
    let (total, length) = (vr("F_z"), vr("L"));
    let mut inst = import.instantiate_cs("rotor", false, true).unwrap();
    inst.setup_experiment(None, 0.0, None).unwrap();
    inst.set_real(&[length], &[5.0]).unwrap();
    inst.enter_initialization_mode().unwrap();
    inst.exit_initialization_mode().unwrap();
    let h = 1.0 / (360.0 * 6.023);
    for k in 0..400 {
        let t = k as f64 * h;
        let mut f = [0.0];
        inst.get_real(&[total], &mut f).unwrap();
        assert!((f[0] - eq2_total(t)).abs() < 1e-12 * 130.0, "t={t}: {} vs {}", f[0], eq2_total(t));
        let mut q = vec![0.0; 20];
        inst.get_real(&strips, &mut q).unwrap();
        // strip i carries (F/L) ∫ ½π sin(πx̄) over it, per unit length
        for (i, qi) in q.iter().enumerate() {
            let (a, b) = (i as f64 / 20.0, (i + 1) as f64 / 20.0);
            let expected = f[0] / 5.0 * 0.5 * ((PI * a).cos() - (PI * b).cos()) * 20.0;
            assert!((qi - expected).abs() < 1e-12 * 30.0, "strip {i}: {qi} vs {expected}");
        }
        assert!((q.iter().sum::<f64>() * 5.0 / 20.0 - f[0]).abs() < 1e-11 * 130.0, "strips sum to the total");
        inst.do_step(t, h, true).unwrap();
    }
}

#[test]
fn tail_rotor_outputs_are_a_mean_and_two_blade_passage_harmonics() {
    common::packed_fmu();
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/target/fmu/RotorLoad.fmu");
    let import: Fmi2Import = fmi::import::from_path(path).expect("import RotorLoad.fmu");
    let md = import.model_description();
    let vr = |name: &str| md.model_variable_by_name(name).expect(name).value_reference;
    let mut inst = import.instantiate_cs("tail", false, true).unwrap();
    inst.setup_experiment(None, 0.0, None).unwrap();
    inst.enter_initialization_mode().unwrap();
    inst.set_real(&[vr("tailRotor.thrust"), vr("tailRotor.phase")], &[1500.0, 0.3]).unwrap();
    inst.set_integer(&[vr("tailRotor.N")], &[4]).unwrap();
    inst.exit_initialization_mode().unwrap();
    let h = 1e-4;
    for k in 0..500 {
        let t = k as f64 * h;
        let theta = 0.3 + 4.0 * TAU * 34.3 * t; // 4 blades at the default 34.3 Hz
        let thrust = 1500.0 * (1.0 + 0.10 * theta.cos() + 0.03 * (2.0 * theta).cos());
        let mut out = [0.0; 2];
        inst.get_real(&[vr("F_tip_y"), vr("T_tip")], &mut out).unwrap();
        assert!((out[0] - thrust).abs() < 1e-12 * 1500.0, "t = {t}: {} vs {thrust}", out[0]);
        assert!((out[1] + 1.2 * thrust).abs() < 1e-12 * 1800.0, "the hub 1.2 m above the axis: {}", out[1]);
        inst.do_step(t, h, true).unwrap();
    }
}

#[test]
fn a_state_of_one_model_is_refused_by_the_other() {
    use std::ffi::CString;
    use tailboom::fmi::abi::*;
    use tailboom::fmi::model::{ROTOR_LOAD, TAIL_BOOM};
    let callbacks = Box::new(fmi::fmi2::CallbackFunctions::default());
    let cb = &*callbacks as *const _ as *const fmi2CallbackFunctions;
    let name = CString::new("either").unwrap();
    let instantiate = |guid: &str| {
        let guid = CString::new(guid).unwrap();
        // SAFETY: valid strings and callbacks that outlive the instance.
        let c = unsafe { fmi2Instantiate(name.as_ptr(), 1, guid.as_ptr(), std::ptr::null(), cb, 0, 0) };
        assert!(!c.is_null());
        c
    };
    let (boom, rotor) = (instantiate(TAIL_BOOM.guid()), instantiate(ROTOR_LOAD.guid()));
    // SAFETY: live instances from fmi2Instantiate; the state slot starts NULL.
    unsafe {
        let mut state: fmi2FMUstate = std::ptr::null_mut();
        assert_eq!(fmi2GetFMUstate(boom, &mut state), 0);
        assert_eq!(fmi2SetFMUstate(rotor, state), 3, "a TailBoom state does not fit RotorLoad");
        assert_eq!(fmi2SetFMUstate(boom, state), 0);
        assert_eq!(fmi2FreeFMUstate(boom, &mut state), 0);
        fmi2FreeInstance(boom);
        fmi2FreeInstance(rotor);
    }
}
