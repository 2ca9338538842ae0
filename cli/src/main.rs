//! `tailboom`: runs the packed TailBoom.fmu as an FMI 2.0 co-simulation
//! master and reproduces the paper's Table 3, Fig. 12 and Fig. 14.

mod add_section;
mod beam;
mod campbell;
mod cases;
mod export;
mod fatigue;
mod frf;
mod heatmap;
mod load_history;
mod loads;
mod master;
mod metrics;
mod modes;
mod paper;
mod params;
mod plot;
mod progress;
mod random_load;
mod sample;
mod shake;
mod simulate;
mod spectra;
mod sweep;
mod sweep_map;
mod table3;
mod uff;
mod variants;
mod wake;
mod wake_sweep;

use clap::{Args, Parser, Subcommand};
use std::path::PathBuf;

#[derive(Parser)]
#[command(
    name = "tailboom",
    version,
    about = "Helicopter tail-boom vibrations: the TailBoom FMU and the paper's results"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Run one case through TailBoom.fmu; write simulate.csv and simulate.png.
    Simulate(simulate::SimulateArgs),
    /// Table 3 recomputed from the section formulas, beside the paper's rows.
    Table3(table3::Table3Args),
    /// Natural frequencies (exact and paper roots) and the mode shapes of Fig. 12.
    Modes(modes::ModesArgs),
    /// Campbell diagram: natural frequencies against rotor frequency or γ.
    Campbell(campbell::CampbellArgs),
    /// All seven variants through the FMU (Fig. 14): amplitudes and beat periods.
    Variants(variants::VariantsArgs),
    /// Rainflow cycles of a CSV column, Miner damage per flight hour and life.
    ///
    /// Writes DIR/fatigue_cycles.csv, one row per counted cycle with the columns range, mean, count
    /// (0.5 for a half cycle), start and end (the rows of its reversals); and fatigue_matrix.png
    /// (range–mean heat map) and fatigue_histogram.png. The default S–N curve, aluminium 7075-T6
    /// from Dowling, Mechanical Behavior of Materials (4th ed.), is an illustration, not design
    /// allowables.
    Fatigue(fatigue::FatigueArgs),
    /// Many cases of TailBoom.fmu in parallel, one row each in DIR/sweep.csv.
    ///
    /// A row holds the case's columns, then peak_tip_w [m], peak_root_strain, beat_period [s] (empty
    /// where there is none), dominant_frequency [Hz], rotor_margin, margin_mode, margin_order,
    /// damage_per_hour, life_hours [h]; the peaks and peak-to-peaks of every axis (peak_tip_v,
    /// peak_tip_phi, peak_root_strain_lat, peak_root_strain_max, peak_root_tau, p2p_…),
    /// governing_strain and fatigue_output; and error (empty where the case ran). Also draws
    /// DIR/sweep_map.png. Cases already in DIR/sweep.csv are skipped. The cases come from --cases,
    /// --grid, or --sample N with --dist NAME=normal(MEAN,SD) / NAME=uniform(LO,HI) (seeded, --lhs).
    /// As in simulate, --loads turns the built-in rotor load, eq. (2), off unless --rotor.
    Sweep(sweep::SweepArgs),
    /// FRFs of the exact modal model: every chosen output per unit of every chosen load input.
    ///
    /// Writes DIR/frf.csv (frequency_hz, then OUTPUT/INPUT.re and .im), DIR/frf.uff (UFF dataset 58,
    /// one record per FRF) and DIR/frf_bode.png. With --psd, also the response PSDs to random loads
    /// (DIR/response_psd.csv, response_psd.png) and DIR/spectral.csv: RMS, spectral moments, rates of
    /// zero crossings and peaks, and for strains the damage per flight hour by narrow band, Dirlik and
    /// Tovo–Benasciutti; --rainflow SECONDS adds a run of the FMU under those loads and its rainflow damage.
    Frf(frf::FrfArgs),
    /// The boom under the main rotor's wake, coupled both ways, over airspeed: DIR/wake_sweep.csv
    /// (mean and peak-to-peak load, peak root strain, tip amplitudes, each mode's aerodynamic damping
    /// ratio) and DIR/wake_sweep.png.
    WakeSweep(wake_sweep::WakeSweepArgs),
    /// A periodic load file's harmonics per axis, the residual of those kept, and its load map
    /// (station against azimuth) beside the map they rebuild: DIR/loads_<column>.png.
    Loads(loads::LoadsArgs),
}

/// Which equivalent boom: a Table 3 variant or any γ, and which ā_n.
#[derive(Args, Clone, Debug)]
pub struct BeamArgs {
    /// Table 3 variant 1…7 (γ = 0.224, 0, −0.02914, −0.0374 resonant, −0.04484, −0.06502, −0.225)
    #[arg(long, default_value_t = 3, value_parser = clap::value_parser!(u8).range(1..=7))]
    pub variant: u8,
    /// Equivalent-diameter parameter γ; overrides --variant
    #[arg(long, allow_negative_numbers = true)]
    pub gamma: Option<f64>,
    /// Exact roots of cos a·cosh a = −1 instead of the paper's rounded ā_n
    #[arg(long)]
    pub exact_roots: bool,
}

/// Where results go.
#[derive(Args, Clone, Debug)]
pub struct OutArgs {
    /// Output directory
    #[arg(long, default_value = "out")]
    pub out: PathBuf,
}

fn main() -> std::process::ExitCode {
    // Die quietly when the reader goes away (`tailboom modes | head`), as a
    // Unix filter does, instead of panicking in println!.
    // SAFETY: restoring the default action of a signal, before any thread starts.
    unsafe { libc::signal(libc::SIGPIPE, libc::SIG_DFL) };
    let result = match Cli::parse().command {
        Command::Simulate(args) => simulate::run(&args),
        Command::Table3(args) => table3::run(&args),
        Command::Modes(args) => modes::run(&args),
        Command::Campbell(args) => campbell::run(&args),
        Command::Variants(args) => variants::run(&args),
        Command::Fatigue(args) => fatigue::run(&args),
        Command::Sweep(args) => sweep::run(&args),
        Command::Frf(args) => frf::run(&args),
        Command::WakeSweep(args) => wake_sweep::run(&args),
        Command::Loads(args) => loads::run(&args),
    };
    match result {
        Ok(()) => std::process::ExitCode::SUCCESS,
        Err(e) => {
            // the whole cause chain on one line, no backtrace: these are user errors
            eprintln!("error: {e:#}");
            std::process::ExitCode::FAILURE
        }
    }
}
