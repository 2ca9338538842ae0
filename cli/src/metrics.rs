//! The numbers one run is reduced to, the same for `simulate` and for each
//! row of `sweep`: one code path, so a sweep row is that case's simulate.

use crate::fatigue::SnArgs;
use crate::load_history::LoadHistory;
use crate::master::{Fmu, Setup, Trace};
use crate::progress::Progress;
use anyhow::{anyhow, Result};
use clap::Args;
use tailboom_analysis as analysis;
use tailboom_analysis::fatigue::{rainflow, Life, SnCurve};

#[derive(Args, Clone, Debug)]
pub struct MetricArgs {
    /// The FMU output whose rainflow cycles give damage_per_hour
    #[arg(long, default_value = "root.strain", value_name = "OUTPUT")]
    pub fatigue_output: String,
    /// Also report max |OUTPUT| of this FMU output as a peak_OUTPUT column (repeatable)
    #[arg(long = "peak", value_name = "OUTPUT")]
    pub peaks: Vec<String>,
    #[command(flatten)]
    pub sn: SnArgs,
}

impl MetricArgs {
    /// The outputs a run must record beyond the fixed ones.
    pub fn outputs(&self) -> Vec<String> {
        let mut names: Vec<String> = Vec::new();
        for name in self.peaks.iter().chain([&self.fatigue_output]) {
            let fixed = ["tip.w", "tip.w_ddot", "root.M", "root.strain", "tip.relDeflection"].contains(&name.as_str());
            if !fixed && !names.contains(name) {
                names.push(name.clone());
            }
        }
        names
    }

    /// The metric column names, in row order (`error` last is the sweep's).
    pub fn columns(&self) -> Vec<String> {
        let head = ["peak_tip_w", "peak_root_strain"].map(String::from);
        let peaks = self.peaks.iter().map(|p| format!("peak_{p}"));
        let tail = ["beat_period", "dominant_frequency", "rotor_margin", "margin_mode", "margin_order"];
        let tail = tail.into_iter().chain(["damage_per_hour", "life_hours"]).map(String::from);
        head.into_iter().chain(peaks).chain(tail).collect()
    }
}

/// One run's metrics as CSV fields (empty where a value does not exist).
pub struct Metrics {
    pub fields: Vec<String>,
    /// Wall time of the analysis (FFTs, rainflow) that made them.
    pub elapsed: std::time::Duration,
}

fn max_abs(x: &[f64]) -> f64 {
    x.iter().fold(0.0, |a: f64, v| a.max(v.abs()))
}

/// A number as CSV text that reads back to the same f64: plain for
/// ordinary magnitudes, exponent notation for tiny and huge ones.
pub fn field(v: f64) -> String {
    if v == 0.0 || !v.is_finite() || (1e-4..1e15).contains(&v.abs()) {
        v.to_string()
    } else {
        format!("{v:e}")
    }
}

fn opt(v: Option<f64>) -> String {
    v.map_or(String::new(), field)
}

/// The 1/rev, N/rev and 2N/rev order nearest to a natural frequency:
/// (signed margin (f_mode − f_order)/f_order, mode number, order name).
pub fn rotor_margin(frequencies: &[f64], rotor_f: f64, blades: i32) -> Option<(f64, usize, &'static str)> {
    if !(rotor_f > 0.0) {
        return None;
    }
    let orders = [(1.0, "1/rev"), (f64::from(blades), "N/rev"), (2.0 * f64::from(blades), "2N/rev")];
    let mut best: Option<(f64, usize, &'static str)> = None;
    for (n, &f) in frequencies.iter().enumerate() {
        for (k, name) in orders {
            let order = k * rotor_f;
            let margin = (f - order) / order;
            if best.is_none_or(|(b, _, _)| margin.abs() < b.abs()) {
                best = Some((margin, n + 1, name));
            }
        }
    }
    best
}

pub fn evaluate(trace: &Trace, args: &MetricArgs, curve: &SnCurve) -> Result<Metrics> {
    let started = std::time::Instant::now();
    let series = |name: &str| trace.series(name).ok_or_else(|| anyhow!("the run did not record {name}"));
    let mut fields = vec![field(max_abs(&trace.tip_w)), field(max_abs(&trace.root_strain))];
    for p in &args.peaks {
        fields.push(field(max_abs(series(p)?)));
    }
    // The beat of the tip near f[2], as `simulate` prints it.
    let beat = trace.frequencies.get(1).and_then(|&f2| trace.beat_period(f2));
    let dominant = analysis::dominant_frequencies(&trace.tip_w, trace.step, 1).first().copied();
    let margin = rotor_margin(&trace.frequencies, trace.rotor_f, trace.blades);
    let life = Life::new(curve.damage(&rainflow(series(&args.fatigue_output)?)), trace.duration());
    fields.extend([
        opt(beat),
        opt(dominant),
        opt(margin.map(|m| m.0)),
        margin.map_or(String::new(), |m| m.1.to_string()),
        margin.map_or(String::new(), |m| m.2.to_string()),
        field(life.damage_per_hour),
        field(life.hours),
    ]);
    Ok(Metrics { fields, elapsed: started.elapsed() })
}

/// Runs `setup` and reduces it: the one path of `simulate` and `sweep`.
pub fn run_case(
    fmu: &Fmu,
    setup: &Setup,
    loads: Option<&LoadHistory>,
    args: &MetricArgs,
    curve: &SnCurve,
    progress: &mut Progress,
) -> Result<(Trace, Metrics)> {
    let mut setup = setup.clone();
    record(&mut setup, args);
    let trace = fmu.run(&setup, loads, progress)?;
    let metrics = evaluate(&trace, args, curve)?;
    Ok((trace, metrics))
}

/// Adds the outputs `args` needs to what `setup` records.
pub fn record(setup: &mut Setup, args: &MetricArgs) {
    for name in args.outputs() {
        if !setup.record.contains(&name) {
            setup.record.push(name);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::rotor_margin;

    #[test]
    fn the_nearest_order_wins_with_its_sign() {
        // rotor 6 Hz, 4 blades: orders 6, 24, 48 Hz
        let (m, mode, order) = rotor_margin(&[5.0, 23.0, 49.0], 6.0, 4).unwrap();
        assert_eq!((mode, order), (3, "2N/rev"));
        assert!((m - 1.0 / 48.0).abs() < 1e-15);
        let (m, mode, order) = rotor_margin(&[5.7, 30.0], 6.0, 4).unwrap();
        assert_eq!((mode, order), (1, "1/rev"));
        assert!((m + 0.05).abs() < 1e-12);
        assert!(rotor_margin(&[5.0], 0.0, 4).is_none());
    }

    #[test]
    fn fields_read_back_to_the_same_number() {
        for v in [0.0, 1.0 / 3.0, 2.1923981857806174e-11, -4.5e-300, 6.02e23, 48.44, f64::INFINITY, 1e-4] {
            let text = super::field(v);
            assert_eq!(text.parse::<f64>().unwrap(), v, "{text}");
        }
        assert_eq!(super::field(2.5e-11), "2.5e-11");
    }
}
