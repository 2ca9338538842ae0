//! `tailboom loads --file F`: a periodic load file's harmonic content per
//! axis and the residual of the harmonics kept, and its load map (station
//! against azimuth) beside the map its harmonics rebuild. And `--period`,
//! which every command that takes a load file takes.

use crate::heatmap::{self, Heatmap};
use crate::OutArgs;
use anyhow::{anyhow, bail, Result};
use clap::builder::{PossibleValuesParser, TypedValueParser};
use clap::Args;
use std::path::{Path, PathBuf};
use tailboom::loads::fourier::{AxisHarmonics, Spectrum};
use tailboom::loads::period::PARAMETER;
use tailboom::loads::table::{self, Period, Table};

/// `--period`: what a load file's rows cover, as the FMU's `loads.period` says it.
#[derive(Args, Clone, Debug, Default)]
pub struct PeriodArgs {
    /// What the load file's rows cover, the FMU's loads.period: one revolution of the main rotor or one
    /// blade passage, for a file without a `# period = ...` line (a file naming another period is refused)
    #[arg(long, value_name = "PERIOD", value_parser = period_parser())]
    pub period: Option<Period>,
}

fn period_parser() -> impl TypedValueParser<Value = Period> {
    PossibleValuesParser::new(Period::ALL.map(Period::slug)).map(|s| Period::from_slug(&s).expect("a listed value"))
}

impl PeriodArgs {
    /// `loads.period` = its code, where --period is given beside the load file `file`.
    pub fn parameter(&self, file: Option<&Path>) -> Result<Option<(String, String)>> {
        match (self.period, file) {
            (Some(_), None) => bail!("--period goes with a load file: give --loads FILE"),
            (p, _) => Ok(p.map(|p| (PARAMETER.to_string(), p.code().to_string()))),
        }
    }

    /// The table of the load file at `path`, over --period (or its header's).
    /// A refusal that names the FMU's parameter says which option is it here.
    pub fn read(&self, path: &Path) -> Result<Table> {
        table::read(path, self.period).map_err(|e| match e.to_string() {
            m if m.contains(PARAMETER) => anyhow!("{m} [{PARAMETER} is --period revolution|blade-passage here]"),
            m => anyhow!(m),
        })
    }
}

/// Whether the built-in rotor load, eq. (2), acts: a load of the user's own (`own`: a load file, or
/// simulate's --load or --random) turns it off, so that the user's load is not doubled by the paper's
/// fit of the same rotor, unless `rotor` (--rotor) keeps it on. The one rule of simulate, sweep and
/// campbell.
pub fn builtin_rotor_load(rotor: bool, own: bool) -> bool {
    rotor || !own
}

/// The periodic loads a run is under, as its title and table name them: eq. (2) (`rotor`), a load
/// file (`file`), both or neither.
pub fn periodic_name(rotor: bool, file: bool) -> &'static str {
    match (rotor, file) {
        (true, false) => "paper rotor load",
        (true, true) => "load file + rotor",
        (false, true) => "load file",
        (false, false) => "no periodic load",
    }
}

#[derive(Args, Debug)]
pub struct LoadsArgs {
    /// The periodic load file (docs/loads-file.md)
    #[arg(long, value_name = "CSV")]
    file: PathBuf,
    #[command(flatten)]
    period: PeriodArgs,
    /// Harmonics kept, as the FMU's loads.harmonics (0: every one the table resolves)
    #[arg(long, default_value_t = 0)]
    harmonics: usize,
    /// Harmonics listed per axis, largest first
    #[arg(long, default_value_t = 8)]
    top: usize,
    #[command(flatten)]
    out: OutArgs,
}

pub fn run(args: &LoadsArgs) -> Result<()> {
    let table = args.period.read(&args.file)?;
    let spectrum = Spectrum::new(&table, args.harmonics);
    println!("{}: {}; {} of {} harmonics kept", args.file.display(), table.extent(), spectrum.kept, spectrum.resolved);
    std::fs::create_dir_all(&args.out.out)?;
    for axis in &spectrum.axes {
        print_axis(&table, axis, args.top);
        let (name, unit) = names(axis);
        let path = args.out.out.join(format!("loads_{name}.png"));
        let [map, fit] = maps(&table, axis, name, unit);
        heatmap::draw_pair(&map, &fit, &path)?;
        println!("  wrote {}", path.display());
    }
    Ok(())
}

fn names(axis: &AxisHarmonics) -> (&'static str, &'static str) {
    let (load, coefficient) = axis.axis.names();
    match (axis.coefficient, load) {
        (true, _) => (coefficient, "1"),
        (false, "t_x") => (load, "N·m/m"),
        (false, _) => (load, "N/m"),
    }
}

/// The largest harmonics of an axis and the residual of those kept.
fn print_axis(table: &Table, axis: &AxisHarmonics, top: usize) {
    let (name, unit) = names(axis);
    let mut orders: Vec<usize> = (0..axis.coefficients.len()).collect();
    orders.sort_by(|&a, &b| axis.amplitude(b).total_cmp(&axis.amplitude(a)));
    println!("{name} [{unit}]: largest |value| {:.6e}", axis.peak);
    println!("  harmonic  max over stations |C_h|");
    for h in orders.into_iter().take(top) {
        println!("  {h:>8}  {:.6e}", axis.amplitude(h));
    }
    let (j, max) =
        axis.residual_max.iter().enumerate().fold((0, 0.0), |(jm, m), (j, &r)| if r > m { (j, r) } else { (jm, m) });
    let rms = (axis.residual_rms.iter().map(|r| r * r).sum::<f64>() / axis.residual_rms.len() as f64).sqrt();
    println!("  residual at the samples: max {max:.3e} (x = {} m), RMS over all {rms:.3e} {unit}", table.stations[j]);
}

/// The table's map and the map its kept harmonics rebuild on 360 azimuths per period.
fn maps(table: &Table, axis: &AxisHarmonics, name: &str, unit: &str) -> [Heatmap; 2] {
    let x = &table.stations;
    let j = x.len();
    let mut x_edges = vec![x[0] - 0.5 * (x.get(1).unwrap_or(&(x[0] + 1.0)) - x[0])];
    x_edges.extend(x.windows(2).map(|w| 0.5 * (w[0] + w[1])));
    x_edges.push(x[j - 1] + 0.5 * (x[j - 1] - x[j.saturating_sub(2)]).max(1e-3));
    let m = table.azimuths;
    let column = table.columns.iter().find(|c| c.axis == axis.axis).expect("the spectrum's column");
    let (psi0, span) = (table.first_azimuth.to_degrees(), table.span.to_degrees());
    let samples = (0..j).map(|jj| (0..m).map(|k| Some(column.values[k * j + jj])).collect()).collect();
    let edges = |count: usize| (0..=count).map(|k| psi0 + span * (k as f64 - 0.5) / count as f64).collect::<Vec<_>>();
    let fine = 360;
    let alpha0 = std::f64::consts::TAU * table.first_azimuth / table.span;
    let rebuilt = (0..j)
        .map(|jj| {
            (0..fine).map(|k| Some(axis.value(alpha0 + std::f64::consts::TAU * k as f64 / fine as f64, jj))).collect()
        })
        .collect();
    let map = |title: String, y_edges: Vec<f64>, values| Heatmap {
        title,
        x_label: "x [m]".into(),
        y_label: "azimuth ψ [deg]".into(),
        x_edges: x_edges.clone(),
        y_edges,
        values,
        value_label: format!("{name} [{unit}]"),
        log: false,
    };
    [
        map(format!("{name}: the table, {m} azimuths"), edges(m), samples),
        map(format!("{name}: its {} harmonics, rebuilt", axis.coefficients.len() - 1), edges(fine), rebuilt),
    ]
}
