//! An FMI 2.0 co-simulation master for the packed TailBoom.fmu, through the
//! `fmi` crate: the CLI runs the artifact users ship, not the library behind it.

use crate::load_history::LoadHistory;
use crate::progress::Progress;
use anyhow::{anyhow, bail, Context, Result};
use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common, InstanceCS};
use fmi::traits::FmiImport;
use std::path::{Path, PathBuf};
use std::process::Command;
use tailboom_analysis as analysis;

/// Parameters and experiment of one run.
#[derive(Clone, Debug)]
pub struct Setup {
    pub gamma: f64,
    pub paper_roots: bool,
    pub rotor: bool,
    pub q_inf: f64,
    pub s_f: f64,
    pub zeta: f64,
    pub modes: i32,
    pub rotor_f: f64,
    pub duration: f64,
    pub step: f64,
}

/// Outputs sampled at every communication point, t = 0 included.
pub struct Trace {
    pub step: f64,
    pub time: Vec<f64>,
    pub tip_w: Vec<f64>,
    pub tip_acc: Vec<f64>,
    pub root_m: Vec<f64>,
    pub root_strain: Vec<f64>,
    pub rel_deflection: Vec<f64>,
    /// The FMU's f[1]…f[nModes] [Hz].
    pub frequencies: Vec<f64>,
    pub n_omega_bar: f64,
}

const OUTPUTS: [&str; 5] = ["tip.w", "tip.w_ddot", "root.M", "root.strain", "tip.relDeflection"];

pub struct Fmu {
    import: Fmi2Import,
}

impl Fmu {
    /// Loads `path`; when it is missing and `build_if_missing`, packs it first.
    pub fn open(path: &Path, build_if_missing: bool) -> Result<Fmu> {
        let path = if !path.exists() && build_if_missing { build(path)? } else { path.to_path_buf() };
        if !path.exists() {
            bail!("{} not found (pack TailBoom.fmu with `cargo run --release -p fmu-build`)", path.display());
        }
        let _ = log::set_logger(&FMU_LOGGER).map(|()| log::set_max_level(log::LevelFilter::Warn));
        let import =
            fmi::import::from_path::<Fmi2Import>(&path).with_context(|| format!("loading {}", path.display()))?;
        Ok(Fmu { import })
    }

    fn vr(&self, name: &str) -> Result<u32> {
        let var = self.import.model_description().model_variable_by_name(name);
        Ok(var.map_err(|_| anyhow!("the FMU has no variable {name}"))?.value_reference)
    }

    pub fn run(&self, setup: &Setup, loads: Option<&LoadHistory>, progress: &mut Progress) -> Result<Trace> {
        if !(setup.step > 0.0 && setup.duration > 0.0) {
            bail!("step ({} s) and duration ({} s) must be > 0", setup.step, setup.duration);
        }
        let mut inst = self.import.instantiate_cs("tailboom-cli", false, false).context("instantiating")?;
        inst.setup_experiment(None, 0.0, None).context("fmi2SetupExperiment")?;
        self.set_parameters(&mut inst, setup)?;
        inst.enter_initialization_mode().context("fmi2EnterInitializationMode")?;
        inst.exit_initialization_mode().context("fmi2ExitInitializationMode (parameters rejected?)")?;

        let inputs = match loads {
            Some(h) => h.columns().iter().map(|c| self.vr(c)).collect::<Result<Vec<_>>>()?,
            None => Vec::new(),
        };
        let outputs = OUTPUTS.iter().map(|n| self.vr(n)).collect::<Result<Vec<_>>>()?;
        let n_modes = setup.modes.max(0) as usize;
        let derived = std::iter::once("NomegaBar".to_string()).chain((1..=n_modes).map(|n| format!("f[{n}]")));
        let derived_vrs = derived.map(|n| self.vr(&n)).collect::<Result<Vec<_>>>()?;
        let mut derived = vec![0.0; derived_vrs.len()];
        inst.get_real(&derived_vrs, &mut derived).context("reading f[n]")?;

        let steps = (setup.duration / setup.step).round().max(1.0) as usize;
        let mut trace = Trace::with_capacity(setup.step, steps + 1, derived[0], derived[1..].to_vec());
        let mut values = vec![0.0; inputs.len()];
        let mut out = [0.0; OUTPUTS.len()];
        let mut feed = |inst: &mut InstanceCS, t: f64| -> Result<()> {
            if let Some(h) = loads {
                h.sample(t, &mut values);
                inst.set_real(&inputs, &values).with_context(|| format!("setting load inputs at t = {t} s"))?;
            }
            Ok(())
        };
        feed(&mut inst, 0.0)?;
        inst.get_real(&outputs, &mut out).context("reading outputs")?;
        trace.push(0.0, &out);
        progress.start(steps as u64);
        for k in 0..steps {
            let t = k as f64 * setup.step;
            // The FMU holds inputs over a step; the step mean of a linearly
            // interpolated load is its midpoint value.
            feed(&mut inst, t + 0.5 * setup.step)?;
            inst.do_step(t, setup.step, true).with_context(|| format!("fmi2DoStep at t = {t} s"))?;
            // Root loads feed through: read them with the load at the output time.
            let t_next = (k + 1) as f64 * setup.step;
            feed(&mut inst, t_next)?;
            inst.get_real(&outputs, &mut out).context("reading outputs")?;
            trace.push(t_next, &out);
            progress.inc(1);
        }
        inst.terminate().context("fmi2Terminate")?;
        Ok(trace)
    }

    fn set_parameters(&self, inst: &mut InstanceCS, s: &Setup) -> Result<()> {
        let reals = [("gamma", s.gamma), ("q_inf", s.q_inf), ("S_F", s.s_f), ("zeta", s.zeta), ("rotor.f", s.rotor_f)];
        for (name, value) in reals {
            inst.set_real(&[self.vr(name)?], &[value]).with_context(|| format!("setting {name} = {value}"))?;
        }
        let bools = [("paperRoots", s.paper_roots), ("rotor.enabled", s.rotor)];
        for (name, value) in bools {
            inst.set_boolean(&[self.vr(name)?], &[i32::from(value)]).with_context(|| format!("setting {name}"))?;
        }
        let n = s.modes;
        inst.set_integer(&[self.vr("nModes")?], &[n]).with_context(|| format!("setting nModes = {n}"))?;
        Ok(())
    }
}

impl Trace {
    /// Beat period of the tip motion around `carrier` Hz (None if steady).
    pub fn beat_period(&self, carrier: f64) -> Option<f64> {
        analysis::beat_period(&self.tip_w, self.step, carrier)
    }

    fn with_capacity(step: f64, n: usize, n_omega_bar: f64, frequencies: Vec<f64>) -> Trace {
        let v = || Vec::with_capacity(n);
        Trace {
            step,
            time: v(),
            tip_w: v(),
            tip_acc: v(),
            root_m: v(),
            root_strain: v(),
            rel_deflection: v(),
            frequencies,
            n_omega_bar,
        }
    }

    fn push(&mut self, t: f64, out: &[f64; OUTPUTS.len()]) {
        self.time.push(t);
        self.tip_w.push(out[0]);
        self.tip_acc.push(out[1]);
        self.root_m.push(out[2]);
        self.root_strain.push(out[3]);
        self.rel_deflection.push(out[4]);
    }
}

/// Packs the FMU with fmu-build in the workspace this CLI was built from.
fn build(requested: &Path) -> Result<PathBuf> {
    let workspace = Path::new(env!("CARGO_MANIFEST_DIR")).parent().context("workspace root")?;
    eprintln!(
        "{} is missing: packing it with `cargo run --release -p fmu-build` in {}",
        requested.display(),
        workspace.display()
    );
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let status = Command::new(cargo)
        .current_dir(workspace)
        .args(["run", "--release", "-p", "fmu-build"])
        .status()
        .context("running cargo for fmu-build")?;
    if !status.success() {
        bail!("fmu-build failed ({status})");
    }
    let packed = workspace.join("target/fmu/TailBoom.fmu");
    Ok(if requested.exists() { requested.to_path_buf() } else { packed })
}

/// Forwards the FMU's logger messages (warnings and errors: they name the
/// offending variable and value) to stderr.
struct FmuLogger;
static FMU_LOGGER: FmuLogger = FmuLogger;

impl log::Log for FmuLogger {
    fn enabled(&self, meta: &log::Metadata) -> bool {
        meta.level() <= log::Level::Warn
    }
    fn log(&self, record: &log::Record) {
        if self.enabled(record.metadata()) {
            eprintln!("TailBoom.fmu {}: {}", record.level(), record.args());
        }
    }
    fn flush(&self) {}
}
