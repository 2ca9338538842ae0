//! `tailboom simulate`: one case through TailBoom.fmu, written as CSV and a
//! two-panel PNG, with the paper's way of reading the trace as a summary.

use crate::load_history::LoadHistory;
use crate::master::{Fmu, Setup, Trace};
use crate::metrics::{self, MetricArgs};
use crate::params::ParamArgs;
use crate::plot::{self, Line, Panel, PALETTE};
use crate::progress::Progress;
use crate::random_load::{self, RandomArgs};
use crate::{beam, BeamArgs, OutArgs};
use anyhow::{Context, Result};
use clap::{Args, ValueEnum};
use std::path::{Path, PathBuf};
use tailboom::{BoomConfig, RotorLoad};
use tailboom_analysis as analysis;

/// The lateral and torsion outputs every simulate run records and writes,
/// with their simulate.csv column and its scale from SI.
const THREE_AXES: [(&str, &str, f64); 5] = [
    ("tip.v", "tip_v_mm", 1e3),
    ("tip.phi", "tip_phi_mrad", 1e3),
    ("root.strain_lat", "root_strain_lat_ue", 1e6),
    ("root.strain_max", "root_strain_max_ue", 1e6),
    ("root.tau", "root_tau_MPa", 1e-6),
];

#[derive(Args, Debug)]
pub struct SimulateArgs {
    #[command(flatten)]
    pub beam: BeamArgs,
    #[command(flatten)]
    pub run: RunArgs,
    /// Load history CSV: a time column (time, time_s or t) and F_z, F_tip_z and/or q_z[1]…q_z[20]
    /// columns [N, N/m], linearly interpolated; turns the built-in rotor load off unless --rotor
    #[arg(long, value_name = "CSV")]
    pub load: Option<PathBuf>,
    #[command(flatten)]
    pub random: RandomArgs,
    /// Also load the tip with the FMU's built-in tail rotor (tailRotor.enabled): its thrust, 2 kN mean
    /// plus blade-passage harmonics at 68.6 Hz, and its torque at the 1.2 m hub height (tailRotor.* to change them)
    #[arg(long)]
    pub tail_rotor: bool,
    /// Also count the rainflow cycles of --fatigue-output (default: the governing strain): damage per
    /// flight hour, life, fatigue_cycles.csv and plots
    #[arg(long)]
    pub fatigue: bool,
    #[command(flatten)]
    pub metrics: MetricArgs,
    /// Load the boom with the main rotor's wake at the flight condition of --airspeed, --shaft-angle,
    /// --ct, … coupled both ways (the boom's strip velocities enter its strip loads), instead of the
    /// paper's eq. (2); writes simulate_wake.csv and simulate_wake.png
    #[arg(long)]
    pub rotor_wake: bool,
    #[command(flatten)]
    pub flight: crate::wake::FlightArgs,
    #[command(flatten)]
    pub wake_run: crate::wake_sweep::WakeRunArgs,
    #[command(flatten)]
    pub out: OutArgs,
}

/// Options shared by every command that runs the FMU.
#[derive(Args, Clone, Debug)]
pub struct RunArgs {
    /// Free-stream dynamic pressure q∞ [Pa] (q∞·S_F = 2790.7 N gives the paper's amplitudes)
    #[arg(long, default_value_t = RotorLoad::default().dynamic_pressure)]
    pub q_inf: f64,
    /// Fuselage reference area S_F [m²]
    #[arg(long, default_value_t = RotorLoad::default().fuselage_area)]
    pub s_f: f64,
    /// Modal damping ratio ζ (the paper has none)
    #[arg(long, default_value_t = 0.0)]
    pub zeta: f64,
    /// Modes kept, 1…10 (the paper uses 4)
    #[arg(long, default_value_t = BoomConfig::default().modes as i32)]
    pub modes: i32,
    /// Main-rotor frequency [Hz]
    #[arg(long, default_value_t = RotorLoad::default().frequency)]
    pub rotor_f: f64,
    /// Simulated time [s]
    #[arg(long, default_value_t = 10.0)]
    pub duration: f64,
    /// Communication step [s] (default: 1° of rotor azimuth, 1/(360·rotor.f))
    #[arg(long)]
    pub step: Option<f64>,
    /// Where the run starts (initialState): at rest (the paper's start), in static equilibrium of the
    /// loads at t = 0, or on the steady periodic response to the built-in rotor loads (no start-up transient)
    #[arg(long, value_enum, default_value_t = Start::Rest)]
    pub start: Start,
    /// TailBoom.fmu to drive [default: target/fmu/TailBoom.fmu, packed with fmu-build if missing]
    #[arg(long)]
    pub fmu: Option<PathBuf>,
    /// A periodic load file (docs/loads-file.md), the FMU's loads.file: one period of the boom's sectional
    /// loads by azimuth and station, every harmonic integrated exactly. Not --load, a load history fed as
    /// inputs. It turns the built-in rotor load, eq. (2), off unless --rotor
    #[arg(long, value_name = "CSV")]
    pub loads: Option<PathBuf>,
    #[command(flatten)]
    pub period: crate::loads::PeriodArgs,
    /// Keep the built-in rotor load, eq. (2), on beside a load of your own (--loads, or simulate's --load
    /// or --random), which turns it off by default
    #[arg(long)]
    pub rotor: bool,
    #[command(flatten)]
    pub params: ParamArgs,
}

/// The FMU's `initialState`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum Start {
    /// initialState = 1
    Rest,
    /// initialState = 2
    Static,
    /// initialState = 3
    Periodic,
}

impl RunArgs {
    /// Whether the built-in rotor load, eq. (2), runs beside --loads and `own` (simulate's --load or
    /// --random): [`crate::loads::builtin_rotor_load`].
    pub fn rotor_load(&self, own: bool) -> bool {
        crate::loads::builtin_rotor_load(self.rotor, own || self.loads.is_some())
    }

    /// The run these options describe, `own` telling whether a load of the user's own beside --loads
    /// (simulate's --load or --random) acts.
    pub fn setup(&self, beam: &BeamArgs, own: bool) -> Result<Setup> {
        let step = match self.step {
            Some(h) => h,
            None if self.rotor_f > 0.0 => 1.0 / (360.0 * self.rotor_f),
            None => anyhow::bail!("--rotor-f 0 has no azimuth step: give --step"),
        };
        // Before --set and --params, so they still win; at rest the FMU's default is left alone.
        let start = match self.start {
            Start::Rest => None,
            Start::Static => Some("2"),
            Start::Periodic => Some("3"),
        };
        let params = start.map(|v| ("initialState".to_string(), v.to_string())).into_iter();
        // The FMU reads the file; an absolute name, so that the working directory does not matter.
        let file = match &self.loads {
            Some(path) => {
                let path = std::fs::canonicalize(path).with_context(|| format!("--loads {}", path.display()))?;
                Some(("loads.file".to_string(), path.display().to_string()))
            }
            None => None,
        };
        let period = self.period.parameter(self.loads.as_deref())?;
        let params: crate::params::Params = params.chain(file).chain(period).chain(self.params.resolve()?).collect();
        Ok(Setup {
            gamma: beam.gamma()?,
            // The paper's rounded roots belong to its bare boom; a real one has numerical modes.
            paper_roots: !beam.exact_roots && !params.iter().any(|(n, v)| generalises(n, v)),
            rotor: self.rotor_load(own),
            q_inf: self.q_inf,
            s_f: self.s_f,
            zeta: self.zeta,
            modes: self.modes,
            rotor_f: self.rotor_f,
            duration: self.duration,
            step,
            params,
            record: Vec::new(),
        })
    }

    pub fn open_fmu(&self) -> Result<Fmu> {
        match &self.fmu {
            Some(path) => Fmu::open(path, false),
            None => Fmu::open(Path::new("target/fmu/TailBoom.fmu"), true),
        }
    }
}

/// Whether setting `name` to `value` makes the boom more than the paper's
/// (tapered, loaded with masses, or flexibly held in pitch).
pub fn generalises(name: &str, value: &str) -> bool {
    let structural =
        name == "taper" || name == "root.compliance" || name.starts_with("mass[") && !name.ends_with(".Jx");
    let zero = matches!(value.trim(), "0" | "0.0" | "false") || value.trim().parse::<f64>().is_ok_and(|v| v == 0.0);
    structural && !name.ends_with(".x") && !zero
}

pub fn run(args: &SimulateArgs) -> Result<()> {
    if args.rotor_wake {
        return crate::wake_sweep::simulate(&args.flight, &args.wake_run, &args.out.out);
    }
    let mut loads = args.load.as_deref().map(LoadHistory::read).transpose()?;
    let random = args.random.random.is_some();
    let mut setup = args.run.setup(&args.beam, loads.is_some() || random)?;
    if random {
        loads = random_load::for_simulate(&args.random, loads.is_some(), &args.beam, &setup, &args.out.out)?;
    }
    if args.tail_rotor {
        // The FMU's own tail rotor, integrated exactly; before --set, which may still turn it off.
        setup.params.insert(0, ("tailRotor.enabled".into(), "true".into()));
    }
    setup.record.extend(THREE_AXES.iter().map(|a| a.0.to_string()));
    args.metrics.check(setup.duration)?;
    let fmu = args.run.open_fmu()?;
    let curve = args.metrics.sn.curve()?;
    let progress = &mut Progress::new("simulate");
    let (trace, metrics) = metrics::run_case(&fmu, &setup, loads.as_ref(), &args.metrics, &curve, progress)?;
    // Every number printed comes from t ≥ --settle, as metrics.csv's do.
    let window = metrics::settled(&trace, args.metrics.settle)?;
    let measured = window.as_ref().unwrap_or(&trace);

    std::fs::create_dir_all(&args.out.out).with_context(|| format!("creating {}", args.out.out.display()))?;
    let csv_path = args.out.out.join("simulate.csv");
    write_csv(&trace, &csv_path)?;
    let metrics_path = args.out.out.join("metrics.csv");
    write_metrics(&args.metrics.columns(), &metrics.fields, &metrics_path)?;
    let file = setup.params.iter().rev().find(|(n, _)| n == "modes.file").map(|(_, v)| v).filter(|v| !v.is_empty());
    let boom = match file {
        // a file's boom has its own modes: no variant, γ or roots of the paper's
        Some(file) => format!("the boom of {file}"),
        None => format!(
            "{}, {}, {} modes",
            args.beam.label()?,
            beam::roots_name(if setup.paper_roots { tailboom::Roots::Paper } else { tailboom::Roots::Exact }),
            setup.modes
        ),
    };
    let title = format!(
        "TailBoom.fmu: {boom}{}",
        match (&args.load, random, setup.rotor) {
            (_, true, true) => ", random loads + rotor".to_string(),
            (_, true, false) => ", random loads".to_string(),
            (Some(_), _, true) => ", load history + rotor".to_string(),
            (Some(_), _, false) => ", load history".to_string(),
            (None, _, rotor) => format!(", {}", crate::loads::periodic_name(rotor, args.run.loads.is_some())),
        } + if args.tail_rotor { " + tail rotor" } else { "" }
            + match args.run.start {
                Start::Rest => "",
                Start::Static => ", static start",
                Start::Periodic => ", periodic start",
            }
    );
    let png_path = args.out.out.join("simulate.png");
    plot_trace(&trace, &title, &png_path)?;
    summary(measured, &title, args.metrics.settle)?;
    println!("wrote {}\nwrote {}\nwrote {}", csv_path.display(), png_path.display(), metrics_path.display());
    if args.fatigue {
        let output = metrics::fatigue_output(measured, &args.metrics)?;
        let series = measured.series(&output).context("the fatigue output was not recorded")?;
        match &args.metrics.fatigue_output {
            Some(_) => println!("fatigue output: {output} (--fatigue-output)"),
            None => println!("fatigue output: {output}, the governing strain (--fatigue-output to count another)"),
        }
        crate::fatigue::report(series, Some(measured.duration()), &curve, &args.out.out, &output)?;
    }
    Ok(())
}

/// The one-row metrics.csv: the columns of a `sweep` row, from the same code.
fn write_metrics(columns: &[String], fields: &[String], path: &Path) -> Result<()> {
    let mut w = csv::Writer::from_path(path).with_context(|| format!("writing {}", path.display()))?;
    w.write_record(columns)?;
    w.write_record(fields)?;
    w.flush().with_context(|| format!("writing {}", path.display()))
}

fn write_csv(trace: &Trace, path: &Path) -> Result<()> {
    let mut w = csv::Writer::from_path(path).with_context(|| format!("writing {}", path.display()))?;
    let header = ["time_s", "tip_w_mm", "tip_acc_m_s2", "root_M_Nm", "root_strain_ue", "tip_rel_deflection"];
    w.write_record(header.iter().chain(THREE_AXES.iter().map(|a| &a.1)))?;
    let axes: Vec<&[f64]> = THREE_AXES.iter().map(|a| trace.series(a.0).unwrap_or(&[])).collect();
    let scale = THREE_AXES.map(|a| a.2);
    for k in 0..trace.time.len() {
        let mut row = vec![
            trace.time[k].to_string(),
            (1e3 * trace.tip_w[k]).to_string(),
            trace.tip_acc[k].to_string(),
            trace.root_m[k].to_string(),
            (1e6 * trace.root_strain[k]).to_string(),
            trace.rel_deflection[k].to_string(),
        ];
        row.extend(axes.iter().zip(scale).map(|(s, c)| s.get(k).map_or(String::new(), |v| (c * v).to_string())));
        w.write_record(&row)?;
    }
    w.flush().with_context(|| format!("writing {}", path.display()))
}

/// The tip responses of the families that moved — vertical, lateral,
/// torsional — and the root strains, one panel each.
fn plot_trace(trace: &Trace, title: &str, path: &Path) -> Result<()> {
    let named = |name: &str| trace.series(name).unwrap_or(&[]);
    let moved = |name: &str| metrics::moved(named(name));
    let (lateral, torsion) = (moved("tip.v"), moved("tip.phi"));
    let x = 0.0..*trace.time.last().unwrap_or(&1.0);
    let series = |values: &[f64], scale: f64| -> Vec<(f64, f64)> {
        trace.time.iter().zip(values).map(|(&t, &v)| (t, scale * v)).collect()
    };
    let line = |label: &str, points, color| Line { label: label.into(), points, color, dashed: false };
    let panel = |title: &str, y_label: &str, lines: Vec<Line>| Panel {
        title: title.into(),
        x_label: "time [s]".into(),
        y_label: y_label.into(),
        x: x.clone(),
        y: plot::padded(lines.iter().flat_map(|l| l.points.iter().map(|p| p.1))),
        legend: (lines.len() > 1).then_some(plot::SeriesLabelPosition::UpperRight),
        lines,
        markers: Vec::new(),
        log_y: false,
    };
    let mut panels = vec![panel(
        "Tip deflection w(L, t)",
        "tip deflection [mm]",
        vec![line("", series(&trace.tip_w, 1e3), PALETTE[0])],
    )];
    if lateral {
        panels.push(panel(
            "Lateral tip deflection v(L, t)",
            "v tip [mm]",
            vec![line("", series(named("tip.v"), 1e3), PALETTE[2])],
        ));
    }
    if torsion {
        panels.push(panel(
            "Tip twist φ(L, t)",
            "φ tip [mrad]",
            vec![line("", series(named("tip.phi"), 1e3), PALETTE[4])],
        ));
    }
    let mut strains = vec![line("vertical, bottom fibre", series(&trace.root_strain, 1e6), PALETTE[1])];
    if lateral {
        strains.push(line("lateral, −y fibre", series(named("root.strain_lat"), 1e6), PALETTE[2]));
        strains.push(line("peak round the section", series(named("root.strain_max"), 1e6), PALETTE[7]));
    }
    if !metrics::absent(&trace.root_strain) {
        panels.push(panel("Root bending strain (tension +)", "root strain [µε]", strains));
    }
    let root = plot::canvas(path, (1400, 120 + 440 * panels.len() as u32))?;
    let root = root.titled(title, ("sans-serif", 28)).map_err(|e| anyhow::anyhow!("{e}"))?;
    for (area, p) in root.split_evenly((panels.len(), 1)).iter().zip(&panels) {
        plot::draw(area, p, 18)?;
    }
    plot::save(&root, path)
}

/// What the trace says, over t ≥ `settle` when given (`trace` is that part).
fn summary(trace: &Trace, title: &str, settle: Option<f64>) -> Result<()> {
    let mm = |m: f64| 1e3 * m;
    let peak = metrics::max_abs(&trace.tip_w);
    let p2p = analysis::peak_to_peak(&trace.tip_w);
    println!("{title}");
    if let Some(t) = settle {
        println!("  settled: every number below is over t ≥ {t} s (simulate.csv holds the whole run)");
    }
    println!("  natural frequencies f[n] from the FMU: {}", hz_list(&trace.frequencies));
    println!("  NΩ̄ = {:.4}", trace.n_omega_bar);
    println!("  peak |tip deflection|   {:.4} mm", mm(peak));
    println!("  peak-to-peak            {:.4} mm (amplitude = half of it: {:.4} mm)", mm(p2p), mm(0.5 * p2p));
    // The paper's "microstrain": peak-to-peak tip deflection over L.
    let relative = analysis::peak_to_peak(&trace.rel_deflection);
    println!("  relative deviation      {:.1}e-6 peak to peak (w(L)/L, the paper's \"microstrain\")", 1e6 * relative);
    let strain = metrics::max_abs(&trace.root_strain);
    let moment = metrics::max_abs(&trace.root_m);
    match metrics::absent_strains(trace) {
        Some(absent) => println!("  peak |root M| {moment:.2} N·m; {absent}"),
        None => println!("  peak |root strain|      {:.3} µε, peak |root M| {:.2} N·m", 1e6 * strain, moment),
    }
    println!("  {:<26} {:>14} {:>14}", "every output that moved", "peak |x|", "peak-to-peak");
    for (name, scale, unit) in metrics::AXES {
        let series = trace.series(name).with_context(|| format!("the run did not record {name}"))?;
        if !metrics::moved(series) {
            continue;
        }
        let (peak, p2p) = (scale * metrics::max_abs(series), scale * analysis::peak_to_peak(series));
        println!("    {name:<24} {:>14} {:>14} {unit}", significant(peak), significant(p2p));
    }
    let governing = metrics::governing_strain(trace)?;
    let why = if metrics::absent(&trace.root_strain) {
        "absent: no section"
    } else if governing == "root.strain_max" {
        "the lateral plane moves: the peak bending strain round the section"
    } else {
        "the lateral plane is at rest: the vertical bending strain"
    };
    println!("  governing strain        {governing} ({why})");
    let dominant = analysis::dominant_frequencies(&trace.tip_w, trace.step, 3);
    println!("  dominant frequencies    {}", hz_list(&dominant));
    let Some(&f2) = trace.frequencies.get(1) else {
        println!("  beat period             needs f[2]: run with --modes 2 or more");
        return Ok(());
    };
    match trace.beat_period(f2) {
        Some(beat) => println!("  beat period             {beat:.3} s (envelope of the band around f[2] = {f2:.2} Hz)"),
        None => println!("  beat period             none (steady or non-repeating amplitude around f[2] = {f2:.2} Hz)"),
    }
    Ok(())
}

/// `v` to 7 significant digits, in plain decimals.
fn significant(v: f64) -> String {
    let decimals = if v == 0.0 || !v.is_finite() { 0 } else { (6 - v.abs().log10().floor() as i32).max(0) as usize };
    format!("{v:.decimals$}")
}

pub fn hz_list(f: &[f64]) -> String {
    f.iter().map(|f| format!("{f:.2}")).collect::<Vec<_>>().join(", ") + " Hz"
}
