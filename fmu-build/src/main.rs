//! `cargo run --release -p fmu-build`: builds the TailBoom cdylib in release
//! mode, checks that it exports every FMI 2.0 and FMI 3.0 function, and packs
//! target/fmu/TailBoom.fmu and target/fmu/RotorLoad.fmu (FMI 2.0), and
//! target/fmu/fmi3/TailBoom.fmu and target/fmu/fmi3/RotorLoad.fmu (FMI 3.0):
//! the same library, which serves both models in both versions. With
//! `--update-description` it also rewrites the committed descriptions in
//! modelDescription/. Each `--defaults FILE.json` also packs a variant of a
//! model with other start values, target/fmu/NAME.fmu and
//! target/fmu/fmi3/NAME.fmu, the file in its resources/ (docs/variants.md).
//! Each `--modes FILE.json --name NAME` packs TailBoom with its boom from a
//! modal model file (docs/modes-file.md) the same way: the file goes into
//! resources/ under its base name, and `modes.file` starts at it. Each
//! `--loads FILE.csv [--period revolution|blade-passage] --name NAME` packs
//! TailBoom under a periodic load file (docs/loads-file.md) alike:
//! `loads.file` starts at it (and `loads.period` at the period given).
//! `--modes F --loads G --name NAME` packs one variant with both files.

use anyhow::{bail, Context, Result};
use object::{Object, ObjectSymbol};
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::Command;
use tailboom::fmi::defaults::{self, Defaults};
use tailboom::fmi::model::{Model, MODELS};
use tailboom::fmi::packed::Packed;
use tailboom::loads::table::Period;

/// Every function of FMI 3.0 (fmi3Functions.h), whitespace-separated.
const REQUIRED3: &str = "
    fmi3ActivateModelPartition fmi3CompletedIntegratorStep fmi3DeserializeFMUState fmi3DoStep
    fmi3EnterConfigurationMode fmi3EnterContinuousTimeMode fmi3EnterEventMode
    fmi3EnterInitializationMode fmi3EnterStepMode fmi3EvaluateDiscreteStates fmi3ExitConfigurationMode
    fmi3ExitInitializationMode fmi3FreeFMUState fmi3FreeInstance fmi3GetAdjointDerivative fmi3GetBinary
    fmi3GetBoolean fmi3GetClock fmi3GetContinuousStateDerivatives fmi3GetContinuousStates
    fmi3GetDirectionalDerivative fmi3GetEventIndicators fmi3GetFMUState fmi3GetFloat32 fmi3GetFloat64
    fmi3GetInt16 fmi3GetInt32 fmi3GetInt64 fmi3GetInt8 fmi3GetIntervalDecimal fmi3GetIntervalFraction
    fmi3GetNominalsOfContinuousStates fmi3GetNumberOfContinuousStates fmi3GetNumberOfEventIndicators
    fmi3GetNumberOfVariableDependencies fmi3GetOutputDerivatives fmi3GetShiftDecimal
    fmi3GetShiftFraction fmi3GetString fmi3GetUInt16 fmi3GetUInt32 fmi3GetUInt64 fmi3GetUInt8
    fmi3GetVariableDependencies fmi3GetVersion fmi3InstantiateCoSimulation fmi3InstantiateModelExchange
    fmi3InstantiateScheduledExecution fmi3Reset fmi3SerializeFMUState fmi3SerializedFMUStateSize
    fmi3SetBinary fmi3SetBoolean fmi3SetClock fmi3SetContinuousStates fmi3SetDebugLogging
    fmi3SetFMUState fmi3SetFloat32 fmi3SetFloat64 fmi3SetInt16 fmi3SetInt32 fmi3SetInt64 fmi3SetInt8
    fmi3SetIntervalDecimal fmi3SetIntervalFraction fmi3SetShiftDecimal fmi3SetShiftFraction
    fmi3SetString fmi3SetTime fmi3SetUInt16 fmi3SetUInt32 fmi3SetUInt64 fmi3SetUInt8 fmi3Terminate
    fmi3UpdateDiscreteStates
";

/// Every function of the FMI 2.0 common, Co-Simulation and Model Exchange interfaces.
const REQUIRED: &[&str] = &[
    "fmi2GetTypesPlatform",
    "fmi2GetVersion",
    "fmi2SetDebugLogging",
    "fmi2Instantiate",
    "fmi2FreeInstance",
    "fmi2SetupExperiment",
    "fmi2EnterInitializationMode",
    "fmi2ExitInitializationMode",
    "fmi2Terminate",
    "fmi2Reset",
    "fmi2GetReal",
    "fmi2GetInteger",
    "fmi2GetBoolean",
    "fmi2GetString",
    "fmi2SetReal",
    "fmi2SetInteger",
    "fmi2SetBoolean",
    "fmi2SetString",
    "fmi2GetFMUstate",
    "fmi2SetFMUstate",
    "fmi2FreeFMUstate",
    "fmi2SerializedFMUstateSize",
    "fmi2SerializeFMUstate",
    "fmi2DeSerializeFMUstate",
    "fmi2GetDirectionalDerivative",
    "fmi2SetRealInputDerivatives",
    "fmi2GetRealOutputDerivatives",
    "fmi2DoStep",
    "fmi2CancelStep",
    "fmi2GetStatus",
    "fmi2GetRealStatus",
    "fmi2GetIntegerStatus",
    "fmi2GetBooleanStatus",
    "fmi2GetStringStatus",
    "fmi2EnterEventMode",
    "fmi2NewDiscreteStates",
    "fmi2EnterContinuousTimeMode",
    "fmi2CompletedIntegratorStep",
    "fmi2SetTime",
    "fmi2SetContinuousStates",
    "fmi2GetDerivatives",
    "fmi2GetEventIndicators",
    "fmi2GetContinuousStates",
    "fmi2GetNominalsOfContinuousStates",
];

fn main() -> Result<()> {
    let (root, target) = workspace()?;
    if std::env::args().any(|a| a == "--update-description") {
        for model in MODELS {
            let path = root.join(committed_description(model));
            std::fs::create_dir_all(path.parent().expect("has a parent"))?;
            std::fs::write(&path, model.description_xml())?;
            println!("wrote {}", path.display());
            let path = root.join(committed_description(model).replace("modelDescription/", "modelDescription/fmi3/"));
            std::fs::create_dir_all(path.parent().expect("has a parent"))?;
            std::fs::write(&path, model.description_xml3())?;
            println!("wrote {}", path.display());
        }
    }
    let args: Vec<String> = std::env::args().collect();
    let mut variants = variants(&args)?;
    variants.extend(file_variants(&args)?);
    for (k, variant) in variants.iter().enumerate() {
        if variants[..k].iter().any(|v| v.model.name == variant.model.name) {
            bail!("two variants are named {}: each needs a name of its own", variant.model.name);
        }
    }
    let library = build_library(&root, &target)?;
    check_exports(&library)?;
    let packs = MODELS.into_iter().map(|m| (m, &[][..])).chain(variants.iter().map(|v| (&v.model, &v.resources[..])));
    for (model, resources) in packs {
        for version in [Fmi::V2, Fmi::V3] {
            let fmu = pack(&target, &library, model, resources, version)?;
            println!("packed {}", fmu.display());
        }
    }
    Ok(())
}

/// A variant to pack: its model, and the files of its resources/ (name, bytes).
struct Variant {
    model: Model,
    resources: Vec<(String, Vec<u8>)>,
}

/// The variants the `--defaults FILE` arguments describe, each with its file.
fn variants(args: &[String]) -> Result<Vec<Variant>> {
    if args.last().is_some_and(|a| a == "--defaults") {
        bail!("--defaults needs a FILE.json");
    }
    let files = args.windows(2).filter(|w| w[0] == "--defaults").map(|w| PathBuf::from(&w[1]));
    let read = |path: PathBuf| -> Result<Variant> {
        let text = std::fs::read_to_string(&path).with_context(|| format!("reading {}", path.display()))?;
        let model = Defaults::variant_of(&text).map_err(|e| anyhow::anyhow!("{}: {e}", path.display()))?;
        Ok(Variant { model, resources: vec![(defaults::FILE.into(), text.into_bytes())] })
    };
    files.map(read).collect()
}

/// The flags a packed variant's files take, each once before its `--name NAME`.
const FILE_FLAGS: [&str; 3] = ["--modes", "--loads", "--period"];
const USAGE: &str = "--modes FILE.json and/or --loads FILE.csv [--period revolution|blade-passage], then --name NAME";

/// The variants of TailBoom the runs of `--modes FILE` (a modal model
/// file, docs/modes-file.md), `--loads FILE` (a periodic load file,
/// docs/loads-file.md) and `--period P` (its rows' period, loads.period)
/// describe, each run ended by `--name NAME`: the files in resources/ under
/// their base names, checked as an instance checks them, beside the defaults that name them.
fn file_variants(args: &[String]) -> Result<Vec<Variant>> {
    let (mut variants, mut run) = (Vec::new(), Vec::<(&str, &str)>::new());
    let mut k = 0;
    while k < args.len() {
        let flag = args[k].as_str();
        if flag != "--name" && !FILE_FLAGS.contains(&flag) {
            k += 1;
            continue;
        }
        let Some(value) = args.get(k + 1) else { bail!("{flag} needs a value: {USAGE}") };
        if flag == "--name" {
            variants.push(file_variant(&run, value)?);
            run.clear();
        } else if run.iter().any(|(f, _)| *f == flag) {
            bail!("{flag} twice before a --name: one of each a variant ({USAGE})");
        } else {
            run.push((flag, value));
        }
        k += 2;
    }
    if !run.is_empty() {
        bail!("give each variant a name: {USAGE}");
    }
    Ok(variants)
}

/// The variant named `name` of one run of file flags.
fn file_variant(run: &[(&str, &str)], name: &str) -> Result<Variant> {
    let value = |flag: &str| run.iter().find(|(f, _)| *f == flag).map(|(_, v)| *v);
    let read = |flag: &str| -> Result<Option<(PathBuf, String, String)>> {
        let Some(file) = value(flag).map(PathBuf::from) else { return Ok(None) };
        let base = file.file_name().and_then(|n| n.to_str()).with_context(|| format!("{flag} FILE: a file name"))?;
        let base = base.to_string();
        if base == defaults::FILE {
            bail!("{flag} {}: the FMU's resources hold its {base} already: rename the file", file.display());
        }
        let text = std::fs::read_to_string(&file).with_context(|| format!("reading {}", file.display()))?;
        Ok(Some((file, base, text)))
    };
    let (modes, loads) = (read("--modes")?, read("--loads")?);
    if modes.is_none() && loads.is_none() {
        bail!("--name {name}: of which file? {USAGE}");
    }
    if let (Some((a, base, _)), Some((b, same, _))) = (&modes, &loads) {
        if base == same {
            bail!("--modes {} and --loads {}: one name in resources/, {base}: rename one", a.display(), b.display());
        }
    }
    let period = match value("--period") {
        None => None,
        Some(_) if loads.is_none() => bail!("--period goes with --loads FILE.csv: {USAGE}"),
        Some(p) => Some(Period::from_slug(p).with_context(|| format!("--period {p}: revolution or blade-passage"))?),
    };
    let files = [&modes, &loads].into_iter().flatten();
    let at = files.clone().map(|(file, ..)| file.display().to_string()).collect::<Vec<_>>().join(" and ");
    fn pair(f: &Option<(PathBuf, String, String)>) -> Option<(&str, &str)> {
        f.as_ref().map(|(_, base, text)| (base.as_str(), text.as_str()))
    }
    let packed = Packed { modes: pair(&modes), loads: pair(&loads), period };
    let made = Defaults::of_files(name, &packed).and_then(|d| Ok((d.variant()?, d)));
    let (model, made) = made.map_err(|e| anyhow::anyhow!("{at}: {e}"))?;
    let json = serde_json::to_string_pretty(&made)? + "\n";
    let mut resources = vec![(defaults::FILE.to_string(), json.into_bytes())];
    resources.extend(files.map(|(_, base, text)| (base.clone(), text.clone().into_bytes())));
    Ok(Variant { model, resources })
}

/// Where a model's description is committed, relative to the workspace.
fn committed_description(model: &Model) -> String {
    match model.identifier {
        "TailBoom" => "modelDescription/modelDescription.xml".into(),
        other => format!("modelDescription/{other}.xml"),
    }
}

/// The workspace this command runs in and its target directory, as cargo
/// sees them from the current directory: not the one fmu-build was compiled
/// in, so that a copied checkout packs its own sources into its own target/.
fn workspace() -> Result<(PathBuf, PathBuf)> {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let out = Command::new(cargo)
        .args(["metadata", "--format-version", "1", "--no-deps", "--offline"])
        .output()
        .context("running cargo metadata")?;
    if !out.status.success() {
        bail!(
            "cargo metadata failed here ({}): run fmu-build inside the TailBoom checkout",
            String::from_utf8_lossy(&out.stderr).trim()
        );
    }
    let meta: serde_json::Value = serde_json::from_slice(&out.stdout).context("reading cargo metadata")?;
    let path = |key: &str| meta[key].as_str().map(PathBuf::from).with_context(|| format!("cargo metadata: no {key}"));
    let root = path("workspace_root")?;
    if !root.join("fmu-build").is_dir() {
        bail!("{} is not a TailBoom checkout: run fmu-build inside one", root.display());
    }
    Ok((root, path("target_directory")?))
}

fn build_library(root: &Path, target: &Path) -> Result<PathBuf> {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let status = Command::new(cargo)
        .current_dir(root)
        .args(["build", "--release", "--lib", "-p", "tailboom"])
        .status()
        .context("running cargo build")?;
    if !status.success() {
        bail!("cargo build of the tailboom cdylib failed");
    }
    Ok(target.join("release/libtailboom.so"))
}

fn check_exports(library: &Path) -> Result<()> {
    let bytes = std::fs::read(library).with_context(|| format!("reading {}", library.display()))?;
    let elf = object::File::parse(&*bytes).context("parsing the shared library")?;
    let exported: Vec<&str> =
        elf.dynamic_symbols().filter(|s| s.is_definition() && s.is_global()).filter_map(|s| s.name().ok()).collect();
    let required: Vec<&str> = REQUIRED.iter().copied().chain(REQUIRED3.split_whitespace()).collect();
    let missing: Vec<&&str> = required.iter().filter(|f| !exported.contains(f)).collect();
    if !missing.is_empty() {
        bail!("{} does not export {missing:?}", library.display());
    }
    println!("{}: all {} fmi2 and fmi3 functions exported", library.display(), required.len());
    Ok(())
}

#[derive(Clone, Copy)]
enum Fmi {
    V2,
    V3,
}

/// Packs `model` for FMI `version`: FMI 2.0 in target/fmu, 3.0 in
/// target/fmu/fmi3, a variant with its `resources` files (its defaults, its
/// modal model). The FMU is written beside its place and renamed into it, so
/// that a reader never sees half an FMU.
fn pack(
    target: &Path,
    library: &Path,
    model: &Model,
    resources: &[(String, Vec<u8>)],
    version: Fmi,
) -> Result<PathBuf> {
    let id = model.identifier;
    let (dir, description, platform) = match version {
        Fmi::V2 => (target.join("fmu"), model.description_xml(), "linux64"),
        Fmi::V3 => (target.join("fmu/fmi3"), model.description_xml3(), "x86_64-linux"),
    };
    std::fs::create_dir_all(&dir)?;
    let path = dir.join(format!("{}.fmu", model.name));
    let partial = path.with_extension(format!("fmu.{}.part", std::process::id())); // one per concurrent build
    let mut zip = zip::ZipWriter::new(std::fs::File::create(&partial)?);
    let options = zip::write::SimpleFileOptions::default().compression_method(zip::CompressionMethod::Deflated);
    zip.start_file("modelDescription.xml", options)?;
    zip.write_all(description.as_bytes())?;
    zip.start_file(format!("binaries/{platform}/{id}.so"), options.unix_permissions(0o755))?;
    zip.write_all(&std::fs::read(library)?)?;
    for (name, bytes) in resources {
        zip.start_file(format!("resources/{name}"), options)?;
        zip.write_all(bytes)?;
    }
    zip.finish()?;
    std::fs::rename(&partial, &path)?;
    Ok(path)
}
