//! `tailboom sweep`: many cases through TailBoom.fmu on local cores, one row
//! of metrics per case in DIR/sweep.csv, and a resonance map over two swept
//! parameters. A failing case becomes a row with its error; the rest go on.

use crate::cases::Cases;
use crate::master::{self, Fmu, Setup};
use crate::metrics::{self, MetricArgs};
use crate::progress::Progress;
use crate::sample::{self, Sampling};
use crate::simulate::RunArgs;
use crate::{sweep_map, BeamArgs, OutArgs};
use anyhow::{bail, Context, Result};
use clap::Args;
use indicatif::{ProgressBar, ProgressStyle};
use rayon::prelude::*;
use std::collections::HashSet;
use std::fs::OpenOptions;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::Mutex;
use std::time::{Duration, Instant};
use tailboom_analysis::fatigue::SnCurve;

#[derive(Args, Debug)]
pub struct SweepArgs {
    /// Cases: a CSV file with FMU parameter names as headers, one case per row (an empty cell keeps
    /// the default), or a .toml file of [[case]] tables
    #[arg(long, value_name = "FILE")]
    pub cases: Option<PathBuf>,
    /// A grid axis instead of --cases: NAME=LO:HI:COUNT or NAME=V1,V2,… (repeatable; the product of the axes)
    #[arg(long, value_name = "NAME=SPEC")]
    pub grid: Vec<String>,
    /// Monte Carlo instead of --cases or --grid: N cases drawn from the --dist distributions
    #[arg(long, value_name = "N")]
    pub sample: Option<usize>,
    /// A sampled parameter: NAME=normal(MEAN,SD) or NAME=uniform(LO,HI) (repeatable; with --sample)
    #[arg(long, value_name = "NAME=DIST")]
    pub dist: Vec<String>,
    /// Draw --sample as a Latin hypercube: one draw in each of N equally likely strata per parameter
    #[arg(long)]
    pub lhs: bool,
    /// Seed of --sample's random stream: the same seed draws the same cases
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// Write the cases (from --cases, --grid or --sample, checked against the FMU) as CSV to FILE,
    /// print sweep.csv's header and run nothing
    #[arg(long, value_name = "FILE", hide = true)]
    pub cases_out: Option<PathBuf>,
    /// Run every case and write the header and rows of sweep.csv, in case order, to FILE (- for
    /// stdout) instead of DIR: no resume, no map. The Dask workers' chunk runner.
    #[arg(long, value_name = "FILE", hide = true)]
    pub rows_out: Option<PathBuf>,
    /// Run chunks of cases read from stdin, their rows to stdout, until stdin ends (see `serve`): the
    /// Dask workers' engine, one process for many tasks
    #[arg(long, hide = true)]
    pub serve: bool,
    /// Worker threads, each running its own FMU instance [default: all cores]
    #[arg(long)]
    pub jobs: Option<usize>,
    /// The two parameters of the resonance map (x,y) [default: the first two swept numeric columns]
    #[arg(long, value_name = "X,Y")]
    pub map: Option<String>,
    /// The sweep.csv column drawn in the resonance map
    #[arg(long, default_value = "peak_tip_w")]
    pub map_metric: String,
    #[command(flatten)]
    pub beam: BeamArgs,
    #[command(flatten)]
    pub run: RunArgs,
    #[command(flatten)]
    pub metrics: MetricArgs,
    #[command(flatten)]
    pub out: OutArgs,
}

/// What the workers share.
struct Job<'a> {
    fmu: &'a Fmu,
    base: Setup,
    cases: &'a Cases,
    args: &'a MetricArgs,
    curve: SnCurve,
    /// Summed over the cases that ran: set-up and stepping of the FMU, analysis.
    spent: Mutex<[Duration; 3]>,
}

fn read_cases(args: &SweepArgs, fmu: &Fmu) -> Result<Cases> {
    if args.sample.is_none() && (!args.dist.is_empty() || args.lhs) {
        bail!("--dist and --lhs go with --sample N");
    }
    let cases = match (&args.cases, args.grid.is_empty(), args.sample) {
        (Some(path), true, None) => Cases::read(path)?,
        (None, false, None) => Cases::grid(&args.grid)?,
        (None, true, Some(count)) => {
            sample::cases(&Sampling { count, dists: &args.dist, lhs: args.lhs, seed: args.seed })?
        }
        _ => bail!("give one of --cases FILE, --grid NAME=SPEC axes or --sample N with --dist"),
    };
    // A distribution draws real numbers: an integer or boolean parameter would refuse them.
    for name in cases.columns.iter().filter(|_| args.sample.is_some()) {
        let var = fmu.parameter(name).with_context(|| format!("--dist {name}"))?;
        if !matches!(var.elem, fmi::schema::fmi2::ScalarVariableElement::Real(_)) {
            bail!("--dist {name}: {name} is not a Real parameter, so it cannot be drawn from a distribution");
        }
    }
    check_columns(&cases, fmu)?;
    Ok(cases)
}

/// A misspelt column would fail every case: refuse it before any runs.
fn check_columns(cases: &Cases, fmu: &Fmu) -> Result<()> {
    for name in &cases.columns {
        fmu.parameter(name).with_context(|| format!("case column {name:?}"))?;
    }
    Ok(())
}

pub fn run(args: &SweepArgs) -> Result<()> {
    // A --settle past the run would fail every case: refuse it before any runs.
    args.metrics.check(args.run.duration)?;
    let fmu = args.run.open_fmu()?;
    if args.serve {
        return serve(args, &fmu);
    }
    let cases = read_cases(args, &fmu)?;
    let header = header(&cases, &args.metrics);
    if let Some(path) = &args.cases_out {
        // The run's own options checked too, so that a client learns of a bad one before anything runs.
        args.run.setup(&args.beam, false)?;
        args.metrics.sn.curve()?;
        write_cases(&cases, path)?;
        let mut w = csv::Writer::from_writer(std::io::stdout().lock());
        w.write_record(&header)?; // sweep.csv's header, for the client to check a resumed file against
        return Ok(w.flush()?);
    }
    if let Some(path) = &args.rows_out {
        return run_rows(args, &fmu, &cases, path);
    }
    std::fs::create_dir_all(&args.out.out).with_context(|| format!("creating {}", args.out.out.display()))?;
    let path = args.out.out.join("sweep.csv");
    let done = finished_cases(&path, &header, cases.columns.len())?;
    let pending: Vec<usize> = (0..cases.rows.len()).filter(|&k| !done.contains(&cases.rows[k])).collect();
    if !done.is_empty() {
        let skipped = cases.rows.len() - pending.len();
        println!("{}: {skipped} cases already there, {} to run", path.display(), pending.len());
    }
    master::capture_messages();
    let job = Job {
        fmu: &fmu,
        base: args.run.setup(&args.beam, false)?,
        cases: &cases,
        args: &args.metrics,
        curve: args.metrics.sn.curve()?,
        spent: Mutex::new([Duration::ZERO; 3]),
    };
    let writer = Mutex::new(appender(&path, &header, done.is_empty())?);
    let threads = args.jobs.unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get()));
    let pool = rayon::ThreadPoolBuilder::new().num_threads(threads.max(1)).build()?;
    let bar = bar(pending.len());
    let started = Instant::now();
    let failed: usize = pool.install(|| {
        pending
            .par_iter()
            .map(|&k| job.case(k, &writer, &bar))
            .collect::<Result<Vec<bool>>>()
            .map(|f| f.iter().filter(|&&x| x).count())
    })?;
    let wall = started.elapsed();
    bar.finish_and_clear();
    drop(writer);
    sort_rows(&path, &cases)?;
    timing(pending.len(), failed, threads, wall, *job.spent.lock().expect("timing lock"));
    let absent = absent_strains(&path)?;
    if absent > 0 {
        println!(
            "strains absent in {absent} rows: their boom's modal model file has no section, so every strain metric \
             and damage_per_hour reads NaN"
        );
    }
    let png = args.out.out.join("sweep_map.png");
    // Scattered draws make no grid: a map of a sample only when asked for.
    let map = args.sample.is_none() || args.map.is_some();
    if map && sweep_map::draw(&path, &cases, args.map.as_deref(), &args.map_metric, &png)? {
        println!("wrote {}", png.display());
    }
    println!("wrote {}", path.display());
    Ok(())
}

/// Every case of `cases`, its rows in case order to `path`: what one Dask
/// task runs. The rows are those `run` writes, from the same code.
fn run_rows(args: &SweepArgs, fmu: &Fmu, cases: &Cases, path: &Path) -> Result<()> {
    master::capture_messages();
    let chunk = rows(args, fmu, cases, &pool(args)?)?;
    let mut out: Box<dyn Write> = if path == Path::new("-") {
        Box::new(std::io::stdout().lock())
    } else {
        Box::new(std::fs::File::create(path).with_context(|| format!("creating {}", path.display()))?)
    };
    out.write_all(&chunk.csv).and_then(|()| out.flush()).with_context(|| format!("writing {}", path.display()))?;
    // One line for the client that sizes the chunks: the cases' own work against the process's wall time.
    eprintln!(
        "tailboom rows: {} cases ({} failed), work {:.6} s, wall {:.6} s",
        cases.rows.len(),
        chunk.failed,
        chunk.work,
        chunk.wall
    );
    Ok(())
}

/// `--serve`: chunk after chunk from stdin, each `chunk NBYTES` and then NBYTES of CSV cases (with their
/// header); each answered on stdout by `rows NBYTES CASES FAILED WORK_S WALL_S` and NBYTES of sweep.csv
/// (header and rows, in case order), or by `error NBYTES` and the message. Ends at the end of stdin. One
/// process serves many Dask tasks: the FMU is opened once.
fn serve(args: &SweepArgs, fmu: &Fmu) -> Result<()> {
    master::capture_messages();
    args.run.setup(&args.beam, false)?; // the options' errors now, not once per chunk
    args.metrics.sn.curve()?;
    let pool = pool(args)?;
    let mut input = std::io::BufReader::new(std::io::stdin().lock());
    let mut out = std::io::BufWriter::new(std::io::stdout().lock());
    let mut line = String::new();
    loop {
        line.clear();
        if std::io::BufRead::read_line(&mut input, &mut line)? == 0 {
            return Ok(());
        }
        let size = line.trim_end().strip_prefix("chunk ").and_then(|n| n.parse::<usize>().ok());
        let size = size.with_context(|| format!("--serve: expected `chunk NBYTES`, read {line:?}"))?;
        let mut text = vec![0; size];
        std::io::Read::read_exact(&mut input, &mut text).context("--serve: a chunk cut short")?;
        let reply = Cases::parse_csv(&text).context("a chunk's cases").and_then(|cases| {
            check_columns(&cases, fmu)?;
            Ok((cases.rows.len(), rows(args, fmu, &cases, &pool)?))
        });
        match reply {
            Ok((n, chunk)) => {
                let (failed, work, wall) = (chunk.failed, chunk.work, chunk.wall);
                writeln!(out, "rows {} {n} {failed} {work:.6} {wall:.6}", chunk.csv.len())?;
                out.write_all(&chunk.csv)?;
            }
            Err(e) => {
                let message = format!("{e:#}");
                writeln!(out, "error {}", message.len())?;
                out.write_all(message.as_bytes())?;
            }
        }
        out.flush()?;
    }
}

fn pool(args: &SweepArgs) -> Result<rayon::ThreadPool> {
    let threads = args.jobs.unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get()));
    Ok(rayon::ThreadPoolBuilder::new().num_threads(threads.max(1)).build()?)
}

/// One chunk's part of sweep.csv.
struct Chunk {
    /// The header and the rows, in case order, as `run` writes them.
    csv: Vec<u8>,
    failed: usize,
    /// Seconds: the cases' own work (FMU set-up, stepping, analysis), summed; the chunk's wall time.
    work: f64,
    wall: f64,
}

fn rows(args: &SweepArgs, fmu: &Fmu, cases: &Cases, pool: &rayon::ThreadPool) -> Result<Chunk> {
    let job = Job {
        fmu,
        base: args.run.setup(&args.beam, false)?,
        cases,
        args: &args.metrics,
        curve: args.metrics.sn.curve()?,
        spent: Mutex::new([Duration::ZERO; 3]),
    };
    let started = Instant::now();
    let rows: Vec<(Vec<String>, bool)> =
        pool.install(|| (0..cases.rows.len()).into_par_iter().map(|k| job.row(k)).collect());
    let wall = started.elapsed().as_secs_f64();
    let mut w = csv::Writer::from_writer(Vec::new());
    w.write_record(header(cases, &args.metrics))?;
    for (row, _) in &rows {
        w.write_record(row)?;
    }
    let csv = w.into_inner().map_err(|e| anyhow::anyhow!("{e}"))?;
    let work = job.spent.lock().expect("timing lock").iter().map(Duration::as_secs_f64).sum();
    Ok(Chunk { csv, failed: rows.iter().filter(|(_, f)| *f).count(), work, wall })
}

fn header(cases: &Cases, metrics: &MetricArgs) -> Vec<String> {
    cases.columns.iter().cloned().chain(metrics.columns()).chain(["error".into()]).collect()
}

/// The cases as a CSV case file, the same for `--cases` of it.
fn write_cases(cases: &Cases, path: &Path) -> Result<()> {
    let mut w = csv::Writer::from_path(path).with_context(|| format!("creating {}", path.display()))?;
    w.write_record(&cases.columns)?;
    for row in &cases.rows {
        w.write_record(row)?;
    }
    w.flush().with_context(|| format!("writing {}", path.display()))?;
    Ok(())
}

impl Job<'_> {
    /// Runs case `k` and writes its row; Ok(true) when the case failed.
    fn case(&self, k: usize, writer: &Mutex<csv::Writer<std::fs::File>>, bar: &ProgressBar) -> Result<bool> {
        let (row, failed) = self.row(k);
        let mut w = writer.lock().expect("writer lock");
        w.write_record(&row)?;
        w.flush().context("writing sweep.csv")?; // a killed sweep resumes from here
        bar.inc(1);
        Ok(failed)
    }

    /// Case `k`'s row of sweep.csv, and whether the case failed.
    fn row(&self, k: usize) -> (Vec<String>, bool) {
        let mut setup = self.base.clone();
        setup.params.extend(self.cases.params(k));
        let result = metrics::run_case(self.fmu, &setup, None, self.args, &self.curve, &mut Progress::silent());
        let mut row = self.cases.rows[k].clone();
        let failed = match result {
            Ok((trace, m)) => {
                let mut spent = self.spent.lock().expect("timing lock");
                for (total, t) in spent.iter_mut().zip([trace.initialization, trace.stepping, m.elapsed]) {
                    *total += t;
                }
                drop(spent);
                row.extend(m.fields);
                row.push(String::new());
                false
            }
            Err(e) => {
                row.extend(std::iter::repeat_n(String::new(), self.args.columns().len()));
                row.push(format!("{e:#}").replace(['\n', '\r'], " "));
                true
            }
        };
        (row, failed)
    }
}

fn bar(cases: usize) -> ProgressBar {
    let bar = ProgressBar::new(cases as u64);
    let style = ProgressStyle::with_template("sweep [{bar:40}] {pos}/{len} cases, {per_sec}, {eta} left")
        .expect("static template")
        .progress_chars("=> ");
    bar.set_style(style);
    bar
}

/// The case values of the rows already in `path` (none if it does not exist).
fn finished_cases(path: &Path, header: &[String], width: usize) -> Result<HashSet<Vec<String>>> {
    if !path.exists() {
        return Ok(HashSet::new());
    }
    let mut reader = csv::Reader::from_path(path).with_context(|| format!("reading {}", path.display()))?;
    let found: Vec<String> = reader.headers()?.iter().map(str::to_string).collect();
    if found != header {
        bail!("{} holds another sweep (columns {found:?}): move it or choose another --out", path.display());
    }
    let mut done = HashSet::new();
    for record in reader.records() {
        done.insert(record?.iter().take(width).map(str::to_string).collect());
    }
    Ok(done)
}

fn appender(path: &Path, header: &[String], fresh: bool) -> Result<csv::Writer<std::fs::File>> {
    let file = OpenOptions::new().create(true).append(!fresh).write(true).truncate(fresh).open(path);
    let mut w = csv::Writer::from_writer(file.with_context(|| format!("opening {}", path.display()))?);
    if fresh {
        w.write_record(header)?;
    }
    Ok(w)
}

/// Rewrites `path` in case-file order (rows arrive as workers finish);
/// rows of cases no longer in the file stay, after the others.
fn sort_rows(path: &Path, cases: &Cases) -> Result<()> {
    let mut reader = csv::Reader::from_path(path)?;
    let header = reader.headers()?.clone();
    let mut rows: Vec<csv::StringRecord> = reader.records().collect::<Result<_, _>>()?;
    let width = cases.columns.len();
    let order = |r: &csv::StringRecord| {
        let key: Vec<&str> = r.iter().take(width).collect();
        cases.rows.iter().position(|c| c.iter().map(String::as_str).eq(key.iter().copied())).unwrap_or(usize::MAX)
    };
    rows.sort_by_cached_key(order);
    let tmp = path.with_extension("csv.tmp");
    let mut w = csv::Writer::from_path(&tmp)?;
    w.write_record(&header)?;
    for r in &rows {
        w.write_record(r)?;
    }
    w.flush()?;
    std::fs::rename(&tmp, path).with_context(|| format!("replacing {}", path.display()))
}

/// How many rows of sweep.csv have no strain: NaN, a modal model file's boom without a section.
fn absent_strains(path: &Path) -> Result<usize> {
    let mut reader = csv::Reader::from_path(path)?;
    let Some(col) = reader.headers()?.iter().position(|h| h == "peak_root_strain") else { return Ok(0) };
    let rows: Vec<csv::StringRecord> = reader.records().collect::<Result<_, _>>()?;
    Ok(rows.iter().filter(|r| r.get(col) == Some("NaN")).count())
}

fn timing(cases: usize, failed: usize, threads: usize, wall: Duration, spent: [Duration; 3]) {
    if cases == 0 {
        println!("nothing to run");
        return;
    }
    let per_case = wall.as_secs_f64() * threads as f64 / cases as f64;
    // Per case of all: a failed case costs wall time but records none.
    let [setup, stepping, analysis] = spent.map(|d| 1e3 * d.as_secs_f64() / cases as f64);
    println!(
        "{cases} cases ({failed} failed) in {:.2} s on {threads} threads: {:.1} cases/s",
        wall.as_secs_f64(),
        cases as f64 / wall.as_secs_f64()
    );
    println!(
        "  per case and thread: {:.3} ms = FMU instantiation and initialization {setup:.3} ms + stepping {stepping:.3} ms \
         + analysis {analysis:.3} ms + the rest (CSV, scheduling) {:.3} ms",
        1e3 * per_case,
        1e3 * per_case - setup - stepping - analysis
    );
}
