//! The two Rust runs of a compatibility model (scripts/compatibility.sh):
//!
//! - `cross_check reference DEFAULTS.json|MODEL OPT IN.csv OUTPUTS OUT.csv`:
//!   the exporter's own result, the instance of a packed variant (or of a
//!   model by its identifier) stepped in Rust, with no C ABI and no importer;
//! - `cross_check fmi FMU OPT IN.csv OUTPUTS OUT.csv`: the packed FMU (FMI
//!   2.0 or 3.0, Co-Simulation) run by the `fmi` crate.
//!
//! OPT is a cross-check `_ref.opt` (StartTime, StopTime, StepSize); IN.csv
//! the input signals, linear between their samples ("-" for none); OUTPUTS a
//! comma-separated list. Both write `time` and the outputs at the start and
//! after each step, in the cross-check CSV format.

use anyhow::{bail, Context, Result};
use fmi::fmi2::import::Fmi2Import;
use fmi::fmi3::import::Fmi3Import;
use std::path::Path;
use tailboom::fmi::calls::Version;
use tailboom::fmi::defaults::Defaults;
use tailboom::fmi::instance::{Instance, Interface};
use tailboom::fmi::model::{Model, MODELS};

/// One communication step of a master: inputs in, a step, outputs out.
trait Slave {
    fn set(&mut self, inputs: &[f64]) -> Result<()>;
    fn step(&mut self, t: f64, h: f64) -> Result<()>;
    fn get(&mut self, out: &mut [f64]) -> Result<()>;
}

fn main() -> Result<()> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let [mode, source, opt, input, outputs, out] = &args[..] else {
        bail!("usage: cross_check reference|fmi DEFAULTS.json|FMU OPT IN.csv|- OUTPUTS OUT.csv");
    };
    let span = read_opt(Path::new(opt))?;
    let inputs = if input == "-" { Signals::default() } else { Signals::read(Path::new(input))? };
    let outputs: Vec<&str> = outputs.split(',').collect();
    let rows = match mode.as_str() {
        "reference" => {
            let mut reference = Reference::new(Path::new(source), &inputs, &outputs, span.0)?;
            run(&mut reference, outputs.len(), &inputs, span)
        }
        "fmi" => run_fmu(Path::new(source), &inputs, &outputs, span),
        other => bail!("{other}: neither reference nor fmi"),
    }?;
    let mut csv = csv::Writer::from_path(out).with_context(|| format!("writing {out}"))?;
    csv.write_record(std::iter::once("time").chain(outputs.iter().copied()))?;
    for row in rows {
        // {:?} writes the shortest text that reads back to the same f64
        csv.write_record(row.iter().map(|x| format!("{x:?}")))?;
    }
    Ok(csv.flush()?)
}

/// StartTime, StopTime and StepSize of a `_ref.opt` file.
fn read_opt(path: &Path) -> Result<(f64, f64, f64)> {
    let text = std::fs::read_to_string(path).with_context(|| format!("reading {}", path.display()))?;
    let value = |key: &str| -> Result<f64> {
        let line = text.lines().find_map(|l| l.split_once(',').filter(|(k, _)| k.trim() == key));
        let (_, v) = line.with_context(|| format!("{}: no {key}", path.display()))?;
        v.trim().parse().with_context(|| format!("{}: {key} = {v}", path.display()))
    };
    Ok((value("StartTime")?, value("StopTime")?, value("StepSize")?))
}

/// Input signals: their names and samples (time first).
#[derive(Default)]
struct Signals {
    names: Vec<String>,
    rows: Vec<Vec<f64>>,
}

impl Signals {
    fn read(path: &Path) -> Result<Signals> {
        let mut csv = csv::Reader::from_path(path).with_context(|| format!("reading {}", path.display()))?;
        let names = csv.headers()?.iter().skip(1).map(String::from).collect();
        let parse = |r: csv::StringRecord| r.iter().map(|x| x.trim().parse::<f64>()).collect::<Result<Vec<_>, _>>();
        let rows = csv.records().map(|r| Ok(parse(r?)?)).collect::<Result<Vec<_>>>()?;
        Ok(Signals { names, rows })
    }

    /// The inputs at `t`, linear between samples and held past the ends.
    fn at(&self, t: f64) -> Vec<f64> {
        let Some(last) = self.rows.last() else { return Vec::new() };
        let k = self.rows.partition_point(|r| r[0] <= t);
        if k == 0 || k == self.rows.len() {
            return (if k == 0 { &self.rows[0] } else { last })[1..].to_vec();
        }
        let (a, b) = (&self.rows[k - 1], &self.rows[k]);
        let s = (t - a[0]) / (b[0] - a[0]);
        a[1..].iter().zip(&b[1..]).map(|(x, y)| x + s * (y - x)).collect()
    }
}

/// Steps from `start` to `stop`, recording time and outputs before the first step and after each.
fn run(slave: &mut dyn Slave, n: usize, inputs: &Signals, (start, stop, h): (f64, f64, f64)) -> Result<Vec<Vec<f64>>> {
    let steps = ((stop - start) / h).round() as usize;
    let mut rows = Vec::with_capacity(steps + 1);
    let record = |slave: &mut dyn Slave, t: f64, rows: &mut Vec<Vec<f64>>, n: usize| -> Result<()> {
        let mut row = vec![t; n + 1];
        slave.get(&mut row[1..])?;
        rows.push(row);
        Ok(())
    };
    slave.set(&inputs.at(start))?;
    record(slave, start, &mut rows, n)?;
    for k in 0..steps {
        let t = start + k as f64 * h;
        slave.set(&inputs.at(t))?;
        slave.step(t, h)?;
        record(slave, start + (k + 1) as f64 * h, &mut rows, n)?;
    }
    Ok(rows)
}

/// The model instance itself, in Rust.
struct Reference {
    inst: Instance,
    inputs: Vec<u32>,
    outputs: Vec<u32>,
}

impl Reference {
    fn new(defaults: &Path, inputs: &Signals, outputs: &[&str], start: f64) -> Result<Reference> {
        let model: &'static Model = match MODELS.into_iter().find(|m| Path::new(m.identifier) == defaults) {
            Some(model) => model,
            None => {
                let text =
                    std::fs::read_to_string(defaults).with_context(|| format!("reading {}", defaults.display()))?;
                let model = Defaults::variant_of(&text).map_err(|e| anyhow::anyhow!("{}: {e}", defaults.display()))?;
                Box::leak(Box::new(model))
            }
        };
        let sink = Box::new(|_, _: &str, message: &str| eprintln!("{message}"));
        // a variant's modal model file, if it has one, lies beside its defaults, as in resources/
        let resources = defaults.parent().map(Path::to_path_buf);
        let kind = (Interface::CoSimulation, Version::Fmi2);
        let mut inst = Instance::new("reference".into(), model, kind, resources, sink, false);
        let vr = |name: &str| model.by_name(name).map(|v| v.vr).with_context(|| format!("no variable {name}"));
        let vrs: Vec<u32> = inputs.names.iter().map(|n| vr(n)).collect::<Result<_>>()?;
        let outputs = outputs.iter().map(|n| vr(n)).collect::<Result<_>>()?;
        let refused = |r: tailboom::fmi::instance::Refusal| anyhow::anyhow!("{}", r.message);
        inst.read_start_file().map_err(refused)?;
        inst.setup_experiment(start, None).map_err(refused)?;
        inst.enter_initialization_mode().map_err(refused)?;
        inst.set_reals(&vrs, &inputs.at(start)).map_err(refused)?; // a static or periodic start is theirs
        inst.exit_initialization_mode().map_err(refused)?;
        let inputs = vrs;
        Ok(Reference { inst, inputs, outputs })
    }
}

impl Slave for Reference {
    fn set(&mut self, inputs: &[f64]) -> Result<()> {
        self.inst.set_reals(&self.inputs, inputs).map_err(|r| anyhow::anyhow!("{}", r.message))
    }

    fn step(&mut self, t: f64, h: f64) -> Result<()> {
        self.inst.do_step(t, h).map_err(|r| anyhow::anyhow!("{}", r.message))
    }

    fn get(&mut self, out: &mut [f64]) -> Result<()> {
        self.inst.get_reals(&self.outputs, out).map_err(|r| anyhow::anyhow!("{}", r.message))
    }
}

/// The packed FMU in the `fmi` crate, in whichever version it is.
fn run_fmu(fmu: &Path, inputs: &Signals, outputs: &[&str], span: (f64, f64, f64)) -> Result<Vec<Vec<f64>>> {
    let start = span.0;
    let md = zip::ZipArchive::new(std::fs::File::open(fmu)?)?.by_name("modelDescription.xml").map(|mut f| {
        let mut text = String::new();
        std::io::Read::read_to_string(&mut f, &mut text).map(|_| text)
    })??;
    if md.contains(r#"fmiVersion="3.0""#) {
        use fmi::fmi3::{Common as _, Fmi3Model as _};
        let import: Fmi3Import = fmi::import::from_path(fmu).context("importing the FMI 3.0 FMU")?;
        let vr = |name: &str| vr3(&import, name);
        let (ins, outs) = (names(&inputs.names, vr)?, names(outputs, vr)?);
        let mut inst = import.instantiate_cs("cross-check", false, true, false, false, &[])?;
        inst.enter_initialization_mode(None, start, None)?;
        inst.set_float64(&ins, &inputs.at(start))?;
        inst.exit_initialization_mode()?;
        run(&mut Fmi3 { inst, ins, outs }, outputs.len(), inputs, span)
    } else {
        use fmi::fmi2::instance::Common as _;
        use fmi::traits::FmiImport as _;
        let import: Fmi2Import = fmi::import::from_path(fmu).context("importing the FMI 2.0 FMU")?;
        let vr = |name: &str| Ok(import.model_description().model_variable_by_name(name)?.value_reference);
        let (ins, outs) = (names(&inputs.names, vr)?, names(outputs, vr)?);
        let mut inst = import.instantiate_cs("cross-check", false, true)?;
        inst.setup_experiment(None, start, None)?;
        inst.enter_initialization_mode()?;
        inst.set_real(&ins, &inputs.at(start))?;
        inst.exit_initialization_mode()?;
        run(&mut Fmi2 { inst, ins, outs }, outputs.len(), inputs, span)
    }
}

fn names<S: AsRef<str>>(names: &[S], vr: impl Fn(&str) -> Result<u32>) -> Result<Vec<u32>> {
    names.iter().map(|n| vr(n.as_ref()).with_context(|| format!("no variable {}", n.as_ref()))).collect()
}

/// The value reference of Float64 variable `name` (every input and output is one).
fn vr3(import: &Fmi3Import, name: &str) -> Result<u32> {
    use fmi::fmi3::schema::{AbstractVariableTrait as _, Variable};
    use fmi::traits::FmiImport as _;
    let vars = &import.model_description().model_variables.variables;
    let vr = vars.iter().find_map(|v| match v {
        Variable::Float64(x) if x.name() == name => Some(x.value_reference()),
        _ => None,
    });
    vr.with_context(|| format!("no Float64 variable {name}"))
}

struct Fmi2 {
    inst: fmi::fmi2::instance::InstanceCS,
    ins: Vec<u32>,
    outs: Vec<u32>,
}

use fmi::fmi2::instance::{CoSimulation as _, Common as _};

impl Slave for Fmi2 {
    fn set(&mut self, inputs: &[f64]) -> Result<()> {
        Ok(self.inst.set_real(&self.ins, inputs).map(drop)?)
    }

    fn step(&mut self, t: f64, h: f64) -> Result<()> {
        Ok(self.inst.do_step(t, h, true).map(drop)?)
    }

    fn get(&mut self, out: &mut [f64]) -> Result<()> {
        Ok(self.inst.get_real(&self.outs, out).map(drop)?)
    }
}

struct Fmi3 {
    inst: fmi::fmi3::instance::InstanceCS,
    ins: Vec<u32>,
    outs: Vec<u32>,
}

use fmi::fmi3::{CoSimulation as _, GetSet as _};

impl Slave for Fmi3 {
    fn set(&mut self, inputs: &[f64]) -> Result<()> {
        Ok(self.inst.set_float64(&self.ins, inputs).map(drop)?)
    }

    fn step(&mut self, t: f64, h: f64) -> Result<()> {
        let (mut event, mut terminate, mut early, mut last) = (false, false, false, 0.0);
        Ok(self.inst.do_step(t, h, true, &mut event, &mut terminate, &mut early, &mut last).map(drop)?)
    }

    fn get(&mut self, out: &mut [f64]) -> Result<()> {
        Ok(self.inst.get_float64(&self.outs, out).map(drop)?)
    }
}
