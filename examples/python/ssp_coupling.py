"""RotorLoad.fmu -> TailBoom.fmu as an SSP system (examples/ssp), run in
fmpy's SSP master and in libcosim, against TailBoom's built-in exact rotor
load: what coupling the load through the 20 strip inputs costs, per step;
and the tail rotor's thrust and torque reaching the boom's tip.

Both masters are Jacobi: each step the boom sees the rotor load of the step
start, held over the step (and zero over the very first step in fmpy).

    .venv/bin/python examples/python/ssp_coupling.py
"""
import pathlib
import shutil
import tempfile
import zipfile

import numpy as np
from fmpy import simulate_fmu
from fmpy.ssp.simulation import simulate_ssp
from fmpy.ssp.ssd import Parameter, ParameterSet

ROOT = pathlib.Path(__file__).resolve().parents[2]
FMUS = ROOT / "target" / "fmu"
F_ROTOR = 6.023
VARIANT3 = {"gamma": -0.02914, "paperRoots": True}


def pack(workdir):
    """The SSP as a folder (libcosim) and as an .ssp zip (fmpy)."""
    folder = pathlib.Path(workdir) / "RotorBoom"
    (folder / "resources").mkdir(parents=True, exist_ok=True)
    shutil.copy(ROOT / "examples" / "ssp" / "SystemStructure.ssd", folder)
    for fmu in ("RotorLoad.fmu", "TailBoom.fmu"):
        shutil.copy(FMUS / fmu, folder / "resources" / fmu)
    archive = pathlib.Path(workdir) / "RotorBoom.ssp"
    with zipfile.ZipFile(archive, "w") as z:
        for f in folder.rglob("*"):
            z.write(f, f.relative_to(folder).as_posix())
    return folder, archive


def builtin(h, steps):
    """The exact reference: TailBoom's own rotor load, tip at t = h, 2h, ..."""
    r = simulate_fmu(str(FMUS / "TailBoom.fmu"), stop_time=steps * h, output_interval=h,
                     start_values={**VARIANT3, "rotor.enabled": True}, output=["tip.w"])
    return r["tip.w"][1:steps + 1]


def fmpy_ssp(archive, h, steps):
    """fmpy's rows hold the values after each step, stamped with its start."""
    params = ParameterSet(parameters=[Parameter(name=f"boom.{k}", value=v) for k, v in VARIANT3.items()])
    r = simulate_ssp(str(archive), stop_time=steps * h, step_size=h, parameter_set=params)
    return np.asarray(r["boom.tip.w"][:steps])


def libcosim_ssp(folder, h_ns, steps):
    from libcosimpy.CosimEnums import CosimVariableType
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver

    log_output_level(CosimLogLevel.WARNING)
    ex = CosimExecution.from_ssp_file(ssp_path=str(folder), step_size=h_ns)
    boom = {s.name.decode(): s.index for s in ex.slave_infos()}["boom"]
    tip = {v.name.decode(): v.reference for v in ex.slave_variables(boom)}["tip.w"]
    series = CosimObserver.create_time_series()
    assert ex.add_observer(observer=series)
    assert series.start_time_series(boom, tip, CosimVariableType.REAL)
    assert ex.step(step_count=steps)
    _, _, values = series.time_series_real_samples(boom, tip, from_step=1, sample_count=steps)
    return np.asarray(values)


def coupling_errors(degrees=(1, 5, 10), seconds=4.0):
    """{deg: (fmpy max error, libcosim max error, peak)} against the exact load.
    (libcosim's time-series observer keeps 10,000 samples: 4 s at 1° fits.)"""
    out = {}
    with tempfile.TemporaryDirectory() as tmp:
        folder, archive = pack(tmp)
        for deg in degrees:
            h = deg / (360 * F_ROTOR)
            steps = int(round(seconds / h))
            h_ns = int(round(h * 1e9))  # libcosim counts whole nanoseconds
            exact, exact_ns = builtin(h, steps), builtin(h_ns * 1e-9, steps)
            err_fmpy = np.max(np.abs(fmpy_ssp(archive, h, steps) - exact))
            err_cosim = np.max(np.abs(libcosim_ssp(folder, h_ns, steps) - exact_ns))
            out[deg] = (err_fmpy, err_cosim, np.max(np.abs(exact)))
    return out


def tail_rotor_response(seconds=3.0, deg=1, zeta=0.05):
    """fmpy's SSP run with damping: time, the boom's lateral tip deflection and tip twist."""
    h = deg / (360 * F_ROTOR)
    with tempfile.TemporaryDirectory() as tmp:
        _, archive = pack(tmp)
        values = {**VARIANT3, "zeta": zeta}
        params = ParameterSet(parameters=[Parameter(name=f"boom.{k}", value=v) for k, v in values.items()])
        r = simulate_ssp(str(archive), stop_time=seconds, step_size=h, parameter_set=params)
    return np.asarray(r["time"]), np.asarray(r["boom.tip.v"]), np.asarray(r["boom.tip.phi"])


def main():
    t, v, phi = tail_rotor_response()
    late = t > t[-1] - 1.0
    print(f"tail-rotor thrust through the SSP: tip.v {1e3 * v[late].mean():.3f} mm mean, "
          f"{1e3 * (v[late].max() - v[late].min()):.4f} mm peak to peak; "
          f"tip.phi {1e3 * phi[late].mean():.4f} mrad mean")
    print("RotorLoad -> TailBoom over 20 strips vs the built-in exact load, variant 3, 4 s")
    print(" step     fmpy simulate_ssp        libcosim")
    for deg, (a, b, peak) in coupling_errors().items():
        print(f"{deg:3d} deg  {a * 1e3:.3e} mm ({a / peak:6.1%})  {b * 1e3:.3e} mm ({b / peak:6.1%})")


if __name__ == "__main__":
    main()
