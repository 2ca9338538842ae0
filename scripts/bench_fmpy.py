"""Cost per communication step of TailBoom.fmu under fmpy's FMU2Slave, against
an FMU that does nothing (benches/null_fmu, built here with gcc): what the
FMU adds to a Python co-simulation. Run with the test venv:

    .venv/bin/python scripts/bench_fmpy.py [steps]
"""
import pathlib
import subprocess
import sys
import tempfile
import time
import zipfile

import fmpy
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

ROOT = pathlib.Path(__file__).resolve().parents[1]


def null_fmu(workdir):
    src = ROOT / "benches" / "null_fmu"
    lib = workdir / "Null.so"
    headers = pathlib.Path(fmpy.__file__).parent / "c-code"
    subprocess.run(["gcc", "-O2", "-shared", "-fPIC", f"-I{headers}", str(src / "null.c"), "-o", str(lib)], check=True)
    fmu = workdir / "Null.fmu"
    with zipfile.ZipFile(fmu, "w") as z:
        z.write(src / "modelDescription.xml", "modelDescription.xml")
        z.write(lib, "binaries/linux64/Null.so")
    return fmu


def per_step(fmu, inputs, outputs, steps):
    md = read_model_description(str(fmu))
    vr = {v.name: v.valueReference for v in md.modelVariables}
    inst = FMU2Slave(guid=md.guid, unzipDirectory=extract(str(fmu)), modelIdentifier=md.coSimulation.modelIdentifier,
                     instanceName="bench")
    inst.instantiate()
    inst.setupExperiment(startTime=0.0)
    inst.enterInitializationMode()
    inst.exitInitializationMode()
    u, ys, h = [vr[inputs]], [vr[o] for o in outputs], 1e-3
    best, t = float("inf"), 0.0
    for _ in range(5):  # best of five: the least disturbed run
        start = time.perf_counter()
        for k in range(steps):
            inst.setReal(u, [float(k)])
            inst.doStep(t, h)
            inst.getReal(ys)
            t += h
        best = min(best, (time.perf_counter() - start) / steps)
    inst.terminate()
    inst.freeInstance()
    return best


def main():
    steps = int(sys.argv[1]) if len(sys.argv) > 1 else 20000
    with tempfile.TemporaryDirectory() as tmp:
        null = per_step(null_fmu(pathlib.Path(tmp)), "u", ["y"] * 4, steps)
    boom = per_step(ROOT / "target" / "fmu" / "TailBoom.fmu", "F_z", ["tip.w", "tip.w_ddot", "root.M", "root.strain"], steps)
    print(f"fmpy FMU2Slave, set 1 + doStep + get 4, best of 5 x {steps} steps:")
    print(f"  null FMU      {null * 1e6:8.3f} us/step")
    print(f"  TailBoom.fmu  {boom * 1e6:8.3f} us/step  ({(boom / null - 1) * 100:+.1f} % over the null FMU)")


if __name__ == "__main__":
    main()
