//! The periodic load file (issue 28): `loads.file`, its scale and the
//! harmonics kept, appended after the strip velocities; and the period its
//! rows cover, `loads.period`, after them: no earlier value reference moves.

use super::*;
use crate::loads::table::Period;

/// The parameters' names.
pub const LOADS_FILE: &str = "loads.file";
pub const LOADS_SCALE: &str = "loads.scale";
pub const LOADS_HARMONICS: &str = "loads.harmonics";
pub const LOADS_PERIOD: &str = crate::loads::period::PARAMETER;

pub(super) fn loads_file(b: &mut Builder) {
    b.parameter(
        LOADS_FILE,
        Value::String("".into()),
        // The instance reads the file (it knows the FMU's resources folder)
        // and hands the boom its rows (the boom makes the table at the
        // period they close on); the name alone configures nothing.
        |_, _| Ok(()),
        "Periodic load file (CSV of sectional loads by azimuth and station, docs/loads-file.md): a path, or a name \
         in the FMU's resources folder; empty: none. Its azimuth is the main rotor's (rotor.f, rotor.phase, \
         rotor.N), whether or not rotor.enabled; each harmonic integrated exactly",
    );
    b.real_parameter(
        LOADS_SCALE,
        None,
        1.0,
        |c, v| Ok(c.loads.scale = real(v)),
        "Every value of loads.file times this (a CFD run moved to another dynamic pressure: q_inf new / q_inf of the run)",
    );
    b.parameter(
        LOADS_HARMONICS,
        Value::Integer(0),
        |c, v| Ok(c.loads.harmonics = checked(LOADS_HARMONICS, v, 0..=i32::MAX)? as usize),
        "Harmonics of loads.file kept: the mean and the first K of its period; 0: every one the table resolves",
    )
    .range(0.0, f64::from(i32::MAX));
    b.parameter(
        LOADS_PERIOD,
        Value::Integer(0),
        |c, v| Ok(c.loads.period = Period::from_code(integer(v))?),
        "What the rows of loads.file cover: 0 as the file's header line `# period = ...` says (it must then have \
         one), 1 one revolution of the main rotor (azimuth over 360 deg), 2 one blade passage (over 360/rotor.N \
         deg); a header naming another period is refused",
    )
    .range(0.0, 2.0);
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi::model::ROTOR_LOAD;

    #[test]
    fn the_rows_are_tail_boom_s_last_and_fixed_parameters() {
        let t = table();
        let names: Vec<&str> = t[t.len() - 4..].iter().map(|v| v.name.as_str()).collect();
        assert_eq!(names, [LOADS_FILE, LOADS_SCALE, LOADS_HARMONICS, LOADS_PERIOD]);
        assert_eq!(t[t.len() - 5].name, "v_dot[20]", "after the strip velocities, which came after modes.file");
        for v in &t[t.len() - 4..] {
            assert_eq!((v.causality(), v.variability()), ("parameter", "fixed"), "{}", v.name);
            assert!(!v.structure);
            assert!(ROTOR_LOAD.by_name(&v.name).is_none());
        }
        assert_eq!(t[t.len() - 4].start, Some(Value::String("".into())));
        let period = &t[t.len() - 1];
        assert_eq!(
            (period.kind, period.start.clone(), period.min, period.max),
            (Kind::Integer, Some(Value::Integer(0)), Some(0.0), Some(2.0))
        );
    }

    #[test]
    fn loads_period_takes_0_1_2_and_refuses_the_rest_by_name_and_value() {
        let v = by_name(LOADS_PERIOD).unwrap();
        let Role::Parameter { apply, .. } = v.role else { panic!("a parameter") };
        for (code, want) in [(0, None), (1, Some(Period::Revolution)), (2, Some(Period::BladePassage))] {
            let mut c = BoomConfig::default();
            apply(&mut c, Value::Integer(code)).unwrap();
            assert_eq!(c.loads.period, want);
        }
        for code in [-1, 3, i32::MAX] {
            let e = apply(&mut BoomConfig::default(), Value::Integer(code)).unwrap_err();
            assert_eq!((e.name, e.value), (LOADS_PERIOD, f64::from(code)));
            assert!(
                e.to_string().starts_with(&format!("parameter loads.period = {code} is invalid: must be 0")),
                "{e}"
            );
        }
    }
}
