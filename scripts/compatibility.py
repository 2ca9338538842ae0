"""TailBoom's compatibility information in the layout of the FMI Cross-Check
repository: the test FMUs with their reference results under fmus/, and what
each importer that runs here made of them under results/.

    python scripts/compatibility.py OUT        assemble OUT (scripts/compatibility.sh)
    python scripts/compatibility.py --update-references
                                               rewrite compatibility/*/<Model>_ref.csv

A model is a folder compatibility/<Model>/: `defaults.json` (the start values
that make it a variant of TailBoom, packed by `fmu-build --defaults`),
`<Model>_ref.opt`, `<Model>_ref.csv` (its header names the outputs compared),
`<Model>_in.csv` where it takes inputs, and `ReadMe.md`. The references are
the exporter's own run: the model instance stepped in Rust with no C ABI
(`cross_check reference`). Each FMU is tested in FMI 2.0 and 3.0, as
Co-Simulation and Model Exchange, by fmpy, libcosim (FMI 2.0 Co-Simulation,
all it runs) and the `fmi` crate (Co-Simulation: it has no ODE solver).
A result is `passed` when fmpy's cross-check validation accepts it; its
log also gives the largest deviation from the reference.
"""
import argparse
import importlib.metadata
import pathlib
import shutil
import subprocess
import sys
import tomllib

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[1]
MODELS_DIR = ROOT / "compatibility"
CROSS_CHECK = ROOT / "target" / "release" / "examples" / "cross_check"
PLATFORM = {"2.0": "linux64", "3.0": "x86_64-linux"}
PACKED = {"2.0": ROOT / "target" / "fmu", "3.0": ROOT / "target" / "fmu" / "fmi3"}
EXPORTER = "TailBoom"


def exporter_version():
    return tomllib.loads((ROOT / "Cargo.toml").read_text())["package"]["version"]


def fmi_crate_version():
    lock = tomllib.loads((ROOT / "Cargo.lock").read_text())
    return next(p["version"] for p in lock["package"] if p["name"] == "fmi")


def models():
    return sorted(p.name for p in MODELS_DIR.iterdir() if (p / "defaults.json").is_file())


def files(model):
    """The model's reference files: (ref.csv, ref.opt, in.csv or None)."""
    d = MODELS_DIR / model
    inputs = d / f"{model}_in.csv"
    return d / f"{model}_ref.csv", d / f"{model}_ref.opt", inputs if inputs.is_file() else None


def read_csv(path):
    from fmpy.cross_check.validate_vendor_repo import read_csv as read
    return read(str(path))


def outputs(model):
    ref, _, _ = files(model)
    return ref.read_text().splitlines()[0].split(",")[1:]


def options(model):
    from fmpy.util import read_ref_opt_file
    return read_ref_opt_file(str(files(model)[1]))


def update_references():
    for model in models():
        ref, opt, inputs = files(model)
        cmd = [str(CROSS_CHECK), "reference", str(MODELS_DIR / model / "defaults.json"), str(opt),
               str(inputs) if inputs else "-", ",".join(outputs(model)), str(ref)]
        subprocess.run(cmd, check=True)
        print(f"wrote {ref.relative_to(ROOT)}")


# ---- the importers: each returns the path of its _out.csv and the command that made it

def run_fmpy(fmu, model, interface, out):
    from fmpy import simulate_fmu
    from fmpy.util import write_csv
    opts, (_, _, inputs) = options(model), files(model)
    result = simulate_fmu(
        str(fmu), fmi_type="CoSimulation" if interface == "cs" else "ModelExchange",
        start_time=opts["StartTime"], stop_time=opts["StopTime"], output_interval=opts["StepSize"],
        step_size=opts["StepSize"], relative_tolerance=opts["RelTol"], solver="CVode",
        input=read_csv(inputs) if inputs else None, output=outputs(model))
    write_csv(str(out), result)
    return (f"fmpy.simulate_fmu({fmu.name!r}, fmi_type={'CoSimulation' if interface == 'cs' else 'ModelExchange'!r}, "
            f"solver='CVode', relative_tolerance={opts['RelTol']}, output_interval={opts['StepSize']}, "
            f"input={f'<{model}_in.csv>' if inputs else None})")


def run_libcosim(fmu, model, interface, out):
    from libcosimpy.CosimEnums import CosimVariableType
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimManipulator import CosimManipulator
    from libcosimpy.CosimObserver import CosimObserver
    from libcosimpy.CosimSlave import CosimLocalSlave

    log_output_level(CosimLogLevel.WARNING)
    opts, (_, _, inputs), names = options(model), files(model), outputs(model)
    h = opts["StepSize"]
    steps = int(round((opts["StopTime"] - opts["StartTime"]) / h))
    ex = CosimExecution.from_step_size(step_size=int(round(h * 1e9)))
    slave = CosimLocalSlave(fmu_path=str(fmu), instance_name="boom")
    boom = ex.add_local_slave(local_slave=slave)
    vr = {v.name.decode(): v.reference for v in ex.slave_variables(slave_index=boom)}
    series = CosimObserver.create_time_series(buffer_size=steps + 2)  # by default it keeps 1,000
    manipulator = CosimManipulator.create_override()
    assert ex.add_observer(observer=series) and ex.add_manipulator(manipulator=manipulator)
    for n in names:
        assert series.start_time_series(boom, vr[n], CosimVariableType.REAL)
    signals = read_csv(inputs) if inputs else None
    in_names = list(signals.dtype.names[1:]) if signals is not None else []
    for k in range(steps):
        if in_names:  # an override holds from the next step on, as a master's set does
            values = [float(np.interp(k * h, signals["time"], signals[n])) for n in in_names]
            manipulator.slave_real_values(boom, [vr[n] for n in in_names], values)
        assert ex.step(step_count=1), f"libcosim step {k}"
    columns = []
    for n in names:  # step 0 is the state after initialisation
        # libcosimpy 0.0.6 returns one sample too few from step 0: it comes apart from the rest
        t0, _, first = series.time_series_real_samples(boom, vr[n], from_step=0, sample_count=2)
        t1, _, rest = series.time_series_real_samples(boom, vr[n], from_step=1, sample_count=steps)
        times, values = [*t0[:1], *t1], [*first[:1], *rest]
        assert len(values) == steps + 1, f"libcosim returned {len(values)} samples of {n}"
        columns.append(values)
    write_rows(out, names, zip(np.array(times) * 1e-9, *columns))
    return f"libcosimpy {importlib.metadata.version('libcosimpy')}: step_size {h}, one step at a time, inputs by override"


def run_fmi_crate(fmu, model, interface, out):
    _, opt, inputs = files(model)
    cmd = [str(CROSS_CHECK), "fmi", str(fmu), str(opt), str(inputs) if inputs else "-", ",".join(outputs(model)),
           str(out)]
    subprocess.run(cmd, check=True)
    return " ".join(["cross_check fmi", fmu.name, opt.name, inputs.name if inputs else "-", ",".join(outputs(model)),
                     out.name])


def write_rows(path, names, rows):
    with open(path, "w") as f:
        f.write(",".join(["time"] + names) + "\n")
        for row in rows:
            f.write(",".join(repr(float(x)) for x in row) + "\n")


IMPORTERS = [
    # name, version, the (FMI version, interface) pairs it runs, runner
    ("fmpy", lambda: importlib.metadata.version("fmpy"),
     [("2.0", "cs"), ("2.0", "me"), ("3.0", "cs"), ("3.0", "me")], run_fmpy),
    ("libcosim", lambda: importlib.metadata.version("libcosimpy"), [("2.0", "cs")], run_libcosim),
    ("fmi-rs", fmi_crate_version, [("2.0", "cs"), ("3.0", "cs")], run_fmi_crate),
]


def deviation(result_csv, reference):
    """The largest |result - reference| over the common samples, relative to each signal's peak."""
    result = read_csv(result_csv)
    t_ref = reference["time"]
    worst = 0.0
    for name in reference.dtype.names[1:]:
        y = np.interp(t_ref, result["time"], result[name])
        peak = np.max(np.abs(reference[name])) or 1.0
        keep = t_ref >= result["time"][0]
        worst = max(worst, float(np.max(np.abs(y[keep] - reference[name][keep])) / peak))
    return worst


def assemble(out):
    from fmpy.cross_check import validate_result
    shutil.rmtree(out, ignore_errors=True)
    out.mkdir(parents=True)
    shutil.copy(MODELS_DIR / "ReadMe.md", out / "ReadMe.md")
    version = exporter_version()
    failures, summary = [], []
    for model in models():
        ref, opt, inputs = files(model)
        reference, opts = read_csv(ref), options(model)
        for fmi in ("2.0", "3.0"):
            fmu = PACKED[fmi] / f"{model}.fmu"
            assert fmu.is_file(), f"{fmu} is not packed: run scripts/compatibility.sh"
            for interface in ("cs", "me"):
                d = out / "fmus" / fmi / interface / PLATFORM[fmi] / EXPORTER / version / model
                d.mkdir(parents=True)
                for f in [fmu, ref, opt, inputs, MODELS_DIR / model / "ReadMe.md"]:
                    if f is not None:
                        shutil.copy(f, d / f.name)
        for importer, importer_version, pairs, runner in IMPORTERS:
            for fmi, interface in pairs:
                r = (out / "results" / fmi / interface / PLATFORM[fmi] / importer / importer_version() / EXPORTER
                     / version / model)
                r.mkdir(parents=True)
                result = r / f"{model}_out.csv"
                fmu = out / "fmus" / fmi / interface / PLATFORM[fmi] / EXPORTER / version / model / f"{model}.fmu"
                try:
                    command = runner(fmu, model, interface, result)
                    problem = validate_result(read_csv(result), reference, opts["StartTime"], opts["StopTime"])
                    worst = deviation(result, reference)
                except Exception as e:  # an importer that fails is a result too: not passed
                    command, problem, worst = "(failed)", f"{type(e).__name__}: {e}", float("nan")
                verdict = "passed" if problem is None else f"failed: {problem}"
                (r / f"{model}_cc.log").write_text(
                    f"{importer} {importer_version()} on {model}.fmu (FMI {fmi}, {interface})\n{command}\n"
                    f"largest deviation from {model}_ref.csv: {worst:.3e} of the signal's peak\n{verdict}\n")
                if problem is None:
                    (r / "passed").touch()
                else:
                    failures.append(f"{importer} FMI {fmi} {interface} {model}: {problem}")
                summary.append((model, fmi, interface, importer, verdict, worst))
    width = max(len(s[0]) for s in summary)
    for model, fmi, interface, importer, verdict, worst in summary:
        print(f"{model:<{width}}  FMI {fmi} {interface}  {importer:<9} {worst:9.2e}  {verdict}")
    return failures


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("out", nargs="?", type=pathlib.Path, help="the folder to write")
    parser.add_argument("--update-references", action="store_true")
    args = parser.parse_args()
    if args.update_references:
        return update_references()
    if args.out is None:
        parser.error("give the folder to write")
    failures = assemble(args.out.resolve())
    for f in failures:
        print(f"NOT PASSED: {f}", file=sys.stderr)
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
