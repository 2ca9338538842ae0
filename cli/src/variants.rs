//! `tailboom variants`: the seven Table 3 variants through TailBoom.fmu
//! (the paper's Fig. 14), their amplitudes and beat periods beside §5's.

use crate::master::{Setup, Trace};
use crate::paper::{CASES_QUOTE, RESPONSES, VARIANT_GAMMA};
use crate::plot::{self, Line, Panel, PALETTE};
use crate::progress::Progress;
use crate::simulate::RunArgs;
use crate::{BeamArgs, OutArgs};
use anyhow::{Context, Result};
use clap::Args;
use tailboom::RotorLoad;
use tailboom_analysis as analysis;

#[derive(Args, Debug)]
pub struct VariantsArgs {
    /// Exact roots of cos a·cosh a = −1 instead of the paper's rounded ā_n
    #[arg(long)]
    exact_roots: bool,
    #[command(flatten)]
    run: RunArgs,
    #[command(flatten)]
    out: OutArgs,
}

struct VariantRun {
    variant: u8,
    gamma: f64,
    trace: Trace,
    amplitude_mm: f64,
    /// Mode 1 or 2, whichever band (f_n ± 25 %) carries more of the tip motion.
    mode: Option<usize>,
    /// (max − min)/(max + min) of that band's envelope.
    depth: Option<f64>,
    beat: Option<f64>,
    dominant: Option<f64>,
}

pub fn run(args: &VariantsArgs) -> Result<()> {
    let fmu = args.run.open_fmu()?;
    let mut progress = Progress::new("variants");
    let mut results = Vec::new();
    for (i, &gamma) in VARIANT_GAMMA.iter().enumerate() {
        let variant = i as u8 + 1;
        let beam = BeamArgs { variant, gamma: None, exact_roots: args.exact_roots };
        progress.set_message(&format!("variant {variant}"));
        let trace = fmu.run(&args.run.setup(&beam, false)?, None, &mut progress)?;
        let amplitude_mm = 1e3 * analysis::amplitude(&trace.tip_w);
        let mode = dominant_mode(&trace);
        let carrier = mode.map(|n| trace.frequencies[n - 1]);
        let depth = carrier.map(|f| analysis::modulation_depth(&trace.tip_w, trace.step, f));
        // A long period is the modulation of that mode's oscillation; an
        // envelope flat to a few % (the paper's case I) has none.
        let beat = carrier.and_then(|f| trace.beat_period(f));
        let dominant = analysis::dominant_frequencies(&trace.tip_w, trace.step, 1).first().copied();
        results.push(VariantRun { variant, gamma, trace, amplitude_mm, mode, depth, beat, dominant });
    }
    drop(progress);

    std::fs::create_dir_all(&args.out.out)?;
    let setup = args.run.setup(&BeamArgs { variant: 1, gamma: None, exact_roots: args.exact_roots }, false)?;
    print_table(&results, &setup);
    let csv_path = args.out.out.join("variants.csv");
    write_csv(&results, &csv_path)?;
    let png_path = args.out.out.join("variants.png");
    plot_all(&results, load_name(&setup), &png_path)?;
    println!("wrote {}\nwrote {}", csv_path.display(), png_path.display());
    Ok(())
}

/// Which of S1, S2 dominates the tip (the paper's Fig. 13 reading), by the
/// mean envelope of each mode's band.
fn dominant_mode(trace: &Trace) -> Option<usize> {
    let strength = |f: f64| {
        let env = analysis::band_envelope(&trace.tip_w, trace.step, 0.75 * f, 1.25 * f);
        env.iter().sum::<f64>() / env.len().max(1) as f64
    };
    let [f1, f2] = trace.frequencies.get(..2)? else { return None };
    Some(if strength(*f1) >= strength(*f2) { 1 } else { 2 })
}

/// The load the variants run under: eq. (2) unless --loads turned it off (`RunArgs::rotor_load`).
fn load_name(setup: &Setup) -> &'static str {
    let file = setup.params.iter().any(|(name, _)| name == "loads.file");
    crate::loads::periodic_name(setup.rotor, file)
}

fn seconds(s: Option<f64>) -> String {
    s.map_or("—".into(), |s| format!("{s:.3}"))
}

fn print_table(results: &[VariantRun], setup: &Setup) {
    println!(
        "Tip response of the seven variants through TailBoom.fmu ({} s each, step {:.3e} s, {}):",
        setup.duration,
        setup.step,
        load_name(setup)
    );
    println!("  amplitude = half the peak-to-peak tip deflection; mode = S1 or S2, whichever band (f_n ± 25 %)");
    println!("  carries more of the tip motion; depth = modulation depth of that band's envelope; beat = its long");
    println!("  period (none below {:.0} % depth: constant amplitude)\n", 100.0 * analysis::MIN_MODULATION);
    println!("var   γ          f[1]    f[2]   peak at  mode  depth   amplitude [mm]        beat period [s]");
    println!("                 [Hz]    [Hz]     [Hz]          [%]    ours   paper          ours    paper");
    for (r, paper) in results.iter().zip(&RESPONSES) {
        let f = |n: usize| r.trace.frequencies.get(n).map_or("—".into(), |f| format!("{f:.2}"));
        println!(
            "{:>3}  {:<9}  {:>6}  {:>6}  {:>7}   {:>3}  {:>5}   {:>6.3}   {:<13}  {:>6}   {}",
            r.variant,
            r.gamma,
            f(0),
            f(1),
            r.dominant.map_or("—".into(), |f| format!("{f:.2}")),
            r.mode.map_or("—".into(), |n| format!("S{n}")),
            r.depth.map_or("—".into(), |d| format!("{:.1}", 100.0 * d)),
            r.amplitude_mm,
            paper.amplitude,
            seconds(r.beat),
            seconds(paper.beat),
        );
    }
    if let Some(f2) = results.get(3).and_then(|r| r.trace.frequencies.get(1)) {
        let detuning = f2 - 2.0 * f64::from(RotorLoad::default().blades) * setup.rotor_f;
        println!(
            "\nVariant 4 is the resonant row (2NΩ = ω2): f[2] − 2N·f_rotor = {detuning:+.4} Hz, so its envelope grows\n\
             for 1/(2|Δf|) = {:.0} s, far past the run: its \"amplitude\" is where the run stopped. The paper leaves\n\
             it out of Fig. 14.",
            0.5 / detuning.abs()
        );
    }
    println!("{CASES_QUOTE}\n");
}

fn write_csv(results: &[VariantRun], path: &std::path::Path) -> Result<()> {
    let mut w = csv::Writer::from_path(path).with_context(|| format!("writing {}", path.display()))?;
    let header = ["variant", "gamma", "f1_Hz", "f2_Hz", "dominant_mode", "modulation_depth", "amplitude_mm"];
    w.write_record(header.iter().chain(&["paper_amplitude_mm", "beat_s", "paper_beat_s"]))?;
    for (r, paper) in results.iter().zip(&RESPONSES) {
        let f = |n: usize| r.trace.frequencies.get(n).map_or(String::new(), |f| f.to_string());
        let opt = |s: Option<f64>| s.map_or(String::new(), |s| s.to_string());
        w.write_record([
            r.variant.to_string(),
            r.gamma.to_string(),
            f(0),
            f(1),
            r.mode.map_or(String::new(), |n| n.to_string()),
            opt(r.depth),
            r.amplitude_mm.to_string(),
            paper.amplitude.trim_end_matches(" *").into(),
            opt(r.beat),
            opt(paper.beat),
        ])?;
    }
    w.flush().with_context(|| format!("writing {}", path.display()))
}

/// Fig. 14 style: one small panel of tip deflection [mm] per variant.
fn plot_all(results: &[VariantRun], load: &str, path: &std::path::Path) -> Result<()> {
    let root = plot::canvas(path, (1600, 1500))?;
    let root = root
        .titled(&format!("Tip deflection of the seven Table 3 variants (TailBoom.fmu, {load})"), ("sans-serif", 28))
        .map_err(|e| anyhow::anyhow!("{e}"))?;
    let cells = root.split_evenly((4, 2));
    for (r, cell) in results.iter().zip(&cells) {
        let points: Vec<(f64, f64)> = r.trace.time.iter().zip(&r.trace.tip_w).map(|(&t, &w)| (t, 1e3 * w)).collect();
        let resonant = if r.variant == 4 { ", resonant" } else { "" };
        let panel = Panel {
            title: format!("variant {}: γ = {}{resonant}", r.variant, r.gamma),
            x_label: "time [s]".into(),
            y_label: "tip deflection [mm]".into(),
            x: 0.0..*r.trace.time.last().unwrap_or(&1.0),
            y: plot::padded(points.iter().map(|p| p.1)),
            lines: vec![Line { label: String::new(), points, color: PALETTE[0], dashed: false }],
            markers: Vec::new(),
            legend: None,
            log_y: false,
        };
        plot::draw(cell, &panel, 15)?;
    }
    plot::save(&root, path)
}
