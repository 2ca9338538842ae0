//! `cargo run --release -p fmu-build`: builds the TailBoom cdylib in release
//! mode, checks that it exports every FMI 2.0 Co-Simulation function, and
//! packs target/fmu/TailBoom.fmu and target/fmu/RotorLoad.fmu (the same
//! library, which serves both models). With `--update-description` it also
//! rewrites the committed descriptions in modelDescription/.

use anyhow::{bail, Context, Result};
use object::{Object, ObjectSymbol};
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::Command;
use tailboom::fmi::model::{Model, MODELS};

/// Every function of the FMI 2.0 common and Co-Simulation interfaces.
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
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).parent().context("workspace root")?.to_path_buf();
    if std::env::args().any(|a| a == "--update-description") {
        for model in MODELS {
            let path = root.join(committed_description(model));
            std::fs::create_dir_all(path.parent().expect("has a parent"))?;
            std::fs::write(&path, model.description_xml())?;
            println!("wrote {}", path.display());
        }
    }
    let library = build_library(&root)?;
    check_exports(&library)?;
    for model in MODELS {
        let fmu = pack(&root, &library, model)?;
        println!("packed {}", fmu.display());
    }
    Ok(())
}

/// Where a model's description is committed, relative to the workspace.
fn committed_description(model: &Model) -> String {
    match model.identifier {
        "TailBoom" => "modelDescription/modelDescription.xml".into(),
        other => format!("modelDescription/{other}.xml"),
    }
}

fn build_library(root: &Path) -> Result<PathBuf> {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let status = Command::new(cargo)
        .current_dir(root)
        .args(["build", "--release", "--lib", "-p", "tailboom"])
        .status()
        .context("running cargo build")?;
    if !status.success() {
        bail!("cargo build of the tailboom cdylib failed");
    }
    let target = std::env::var_os("CARGO_TARGET_DIR").map(PathBuf::from).unwrap_or_else(|| root.join("target"));
    Ok(target.join("release/libtailboom.so"))
}

fn check_exports(library: &Path) -> Result<()> {
    let bytes = std::fs::read(library).with_context(|| format!("reading {}", library.display()))?;
    let elf = object::File::parse(&*bytes).context("parsing the shared library")?;
    let exported: Vec<&str> =
        elf.dynamic_symbols().filter(|s| s.is_definition() && s.is_global()).filter_map(|s| s.name().ok()).collect();
    let missing: Vec<&&str> = REQUIRED.iter().filter(|f| !exported.contains(f)).collect();
    if !missing.is_empty() {
        bail!("{} does not export {missing:?}", library.display());
    }
    println!("{}: all {} fmi2 functions exported", library.display(), REQUIRED.len());
    Ok(())
}

fn pack(root: &Path, library: &Path, model: &Model) -> Result<PathBuf> {
    let id = model.identifier;
    let dir = root.join("target/fmu");
    std::fs::create_dir_all(&dir)?;
    let path = dir.join(format!("{id}.fmu"));
    let mut zip = zip::ZipWriter::new(std::fs::File::create(&path)?);
    let options = zip::write::SimpleFileOptions::default().compression_method(zip::CompressionMethod::Deflated);
    zip.start_file("modelDescription.xml", options)?;
    zip.write_all(model.description_xml().as_bytes())?;
    zip.start_file(format!("binaries/linux64/{id}.so"), options.unix_permissions(0o755))?;
    zip.write_all(&std::fs::read(library)?)?;
    zip.finish()?;
    Ok(path)
}
