"""The published compatibility information (scripts/compatibility.sh writes
target/compatibility/ before the tests run): the folder is a valid vendor
repository in fmpy's cross-check rules, every model is there for both FMI
versions and both interfaces with a passed result from each importer that
runs it, and today's FMUs still reproduce the committed references."""
import sys
import zipfile

import numpy as np
import pytest
from fmpy import simulate_fmu
from fmpy.cross_check.validate_vendor_repo import validate_cross_check_result, validate_repo, validate_test_fmu

from conftest import ROOT

sys.path.insert(0, str(ROOT / "scripts"))
import compatibility  # noqa: E402

OUT = ROOT / "target" / "compatibility"
MODELS = compatibility.models()


@pytest.fixture(scope="module")
def repo():
    assert (OUT / "fmus").is_dir(), "run scripts/compatibility.sh first"
    return OUT


def test_three_models_are_published():
    assert MODELS == ["PaperBoom", "RealBoom", "ThreeAxes"]


def test_fmpy_validates_the_vendor_repository(repo):
    fmus, results, problems = validate_repo(str(repo))
    assert problems == []
    assert (fmus, results) == (12, 21), "validate_repo counts both versions' folders; it checks FMI 2.0's"


def test_fmi3_folders_pass_the_same_checks(repo):
    """fmpy's validate_repo skips FMI 3.0 folders; its per-folder checks run on them here."""
    fmus = sorted(repo.glob("fmus/3.0/*/*/*/*/*"))
    results = sorted(repo.glob("results/3.0/*/*/*/*/*/*/*"))
    assert len(fmus) == 6 and len(results) == 9
    for d in fmus:
        assert validate_test_fmu(str(d)) == [], d
    for d in results:
        assert validate_cross_check_result(str(d)) == [], d


@pytest.mark.parametrize("model", MODELS)
def test_every_importer_passed_every_model(repo, model):
    version = compatibility.exporter_version()
    for fmi in ("2.0", "3.0"):
        for interface in ("cs", "me"):
            d = repo / "fmus" / fmi / interface / compatibility.PLATFORM[fmi] / "TailBoom" / version / model
            present = {p.name for p in d.iterdir()}
            assert {f"{model}.fmu", f"{model}_ref.csv", f"{model}_ref.opt", "ReadMe.md"} <= present, d
            assert (f"{model}_in.csv" in present) == (model != "PaperBoom"), d
    for importer, _, pairs, _ in compatibility.IMPORTERS:
        for fmi, interface in pairs:
            found = list(repo.glob(f"results/{fmi}/{interface}/*/{importer}/*/TailBoom/{version}/{model}"))
            assert len(found) == 1, (importer, fmi, interface)
            log = (found[0] / f"{model}_cc.log").read_text()
            assert (found[0] / "passed").is_file(), log


@pytest.mark.parametrize("fmi", ["2.0", "3.0"])
def test_the_models_carry_todays_library(fmi):
    """The models' FMUs are repacked with today's library, not left from an older build."""
    binary = {"2.0": "binaries/linux64/TailBoom.so", "3.0": "binaries/x86_64-linux/TailBoom.so"}[fmi]
    today = zipfile.ZipFile(compatibility.PACKED[fmi] / "TailBoom.fmu").read(binary)
    for model in MODELS:
        packed = zipfile.ZipFile(compatibility.PACKED[fmi] / f"{model}.fmu").read(binary)
        assert packed == today, f"{model}.fmu is stale: run scripts/compatibility.sh"


@pytest.mark.parametrize("model", MODELS)
@pytest.mark.parametrize("fmi", ["2.0", "3.0"])
def test_todays_fmu_reproduces_the_committed_reference(model, fmi):
    """Co-Simulation steps exactly: the packed FMU in fmpy gives the committed
    reference to the .opt's relative tolerance of each signal's peak."""
    ref_csv, _, inputs = compatibility.files(model)
    reference, opts = compatibility.read_csv(ref_csv), compatibility.options(model)
    fmu = compatibility.PACKED[fmi] / f"{model}.fmu"
    names = list(reference.dtype.names[1:])
    r = simulate_fmu(str(fmu), start_time=opts["StartTime"], stop_time=opts["StopTime"],
                     output_interval=opts["StepSize"], output=names,
                     input=compatibility.read_csv(inputs) if inputs else None)
    assert len(r) == len(reference)
    for name in names:
        peak = np.max(np.abs(reference[name]))
        assert peak > 0, f"{name} does not move in the reference"
        err = np.max(np.abs(r[name] - reference[name]))
        assert err <= opts["RelTol"] * peak, f"{model} FMI {fmi} {name}: {err:.3e} of peak {peak:.3e}"
