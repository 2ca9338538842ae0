"""TailBoom.fmu in the Python masters: fmpy (validate, simulate_fmu),
libcosimpy and fmutool; results against the Rust physics core."""
import subprocess
import sys
import pathlib

import numpy as np
from fmpy import simulate_fmu
from fmpy.validation import validate_fmu

from conftest import H_DEG
from instances import start

VARIANT3 = {"gamma": -0.02914, "paperRoots": True, "rotor.enabled": True}


def test_fmpy_validate_finds_no_problem(fmu):
    assert validate_fmu(fmu) == []
    cli = pathlib.Path(sys.executable).with_name("fmpy")
    out = subprocess.run([str(cli), "validate", fmu], capture_output=True, text=True)
    assert out.returncode == 0 and "No problems found" in out.stdout, out.stdout + out.stderr


def test_fmutool_check_reports_nothing(fmu):
    cli = pathlib.Path(sys.executable).with_name("fmutool")
    out = subprocess.run([str(cli), "-input", fmu, "-check"], capture_output=True, text=True)
    assert out.returncode == 0, out.stdout + out.stderr
    assert "ERROR" not in out.stdout


def test_fmpy_rotor_trace_is_the_physics_core(fmu, core_trace):
    steps = 3000
    r = simulate_fmu(fmu, start_time=0.0, stop_time=steps * H_DEG, output_interval=H_DEG,
                     fmi_type="CoSimulation", start_values=VARIANT3, output=["tip.w"])
    t, w = core_trace(-0.02914, steps, H_DEG)
    n = min(len(r), len(w))
    assert n >= steps
    assert np.allclose(r["time"][:n], t[:n], rtol=0, atol=1e-9)
    err = np.max(np.abs(r["tip.w"][:n] - w[:n]))
    assert err < 1e-12 * 5e-4, f"max |fmpy - core| = {err:e} m"
    assert 0.3e-3 < np.max(np.abs(w)) < 0.7e-3  # the paper's ~0.5 mm


def test_constant_load_result_does_not_depend_on_the_step(fmu):
    def at_one_second(h):
        inp = np.array([(0.0, 1500.0), (1.0, 1500.0)], dtype=[("time", np.float64), ("F_z", np.float64)])
        r = simulate_fmu(fmu, stop_time=1.0, output_interval=h, start_values={"zeta": 0.02},
                         input=inp, output=["tip.w", "root.M"])
        assert abs(r["time"][-1] - 1.0) < 1e-9
        return r[-1]

    fine, coarse = at_one_second(1e-3), at_one_second(1e-2)
    for name in ["tip.w", "root.M"]:
        assert abs(fine[name] - coarse[name]) <= 1e-12 * abs(fine[name]), name


def test_input_derivatives_make_a_ramp_exact(fmu):
    # F_z = 2000 t held linear over each step (fmi2SetRealInputDerivatives):
    # exact for a ramp, so a coarse and a fine step give the same answer.
    # (fmpy 0.3.32's simulate_fmu(set_input_derivatives=True) fails on its
    # own array shapes, hence the low-level API.)
    def final(h):
        inst, vr, _, _ = start(fmu, f"ramp{h}")
        n = int(round(1.0 / h))
        for k in range(n):
            inst.setReal([vr["F_z"]], [2000.0 * k * h])
            inst.setRealInputDerivatives([vr["F_z"]], [1], [2000.0])
            inst.doStep(k * h, h)
        w, f = inst.getReal([vr["tip.w"], vr["F_z"]])
        inst.terminate()
        inst.freeInstance()
        assert abs(f - 2000.0) < 1e-9, "the held input ends the step at its ramp value"
        return w

    a, b = final(1e-3), final(0.05)
    assert abs(a - b) <= 1e-11 * abs(a), (a, b)
    held = final_without_derivatives(fmu)
    assert abs(held - a) > 1e-4 * abs(a), "zero-order hold differs: the derivatives were used"


def final_without_derivatives(fmu):
    inst, vr, _, _ = start(fmu, "zoh")
    h = 0.05
    for k in range(20):
        inst.setReal([vr["F_z"]], [2000.0 * k * h])
        inst.doStep(k * h, h)
    (w,) = inst.getReal([vr["tip.w"]])
    inst.freeInstance()
    return w


def cosim_tip_trace(fmu, steps, h):
    from libcosimpy.CosimEnums import CosimVariableType
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver
    from libcosimpy.CosimSlave import CosimLocalSlave

    log_output_level(CosimLogLevel.WARNING)
    ex = CosimExecution.from_step_size(step_size=int(round(h * 1e9)))
    slave = CosimLocalSlave(fmu_path=fmu, instance_name="boom")
    assert slave.ptr()
    boom = ex.add_local_slave(local_slave=slave)
    vr = {v.name.decode(): v.reference for v in ex.slave_variables(slave_index=boom)}
    assert ex.real_initial_value(boom, vr["gamma"], -0.02914)
    assert ex.boolean_initial_value(boom, vr["paperRoots"], True)
    assert ex.boolean_initial_value(boom, vr["rotor.enabled"], True)
    series = CosimObserver.create_time_series()
    assert ex.add_observer(observer=series)
    assert series.start_time_series(boom, vr["tip.w"], CosimVariableType.REAL)
    assert ex.step(step_count=steps)
    times, _, values = series.time_series_real_samples(boom, vr["tip.w"], from_step=1, sample_count=steps)
    return np.array(times) * 1e-9, np.array(values)


def test_libcosim_agrees_with_fmpy(fmu):
    h, steps = 1e-3, 2000  # libcosim counts time in whole nanoseconds
    t_c, w_c = cosim_tip_trace(fmu, steps, h)
    r = simulate_fmu(fmu, stop_time=steps * h, output_interval=h, start_values=VARIANT3, output=["tip.w"])
    by_time = dict(zip(np.round(r["time"] / h).astype(int), r["tip.w"]))
    pairs = [(by_time[k], w) for k, w in zip(np.round(t_c / h).astype(int), w_c) if k in by_time]
    assert len(pairs) >= steps - 1
    a, b = np.array(pairs).T
    assert np.max(np.abs(a - b)) <= 1e-12 * np.max(np.abs(a)), np.max(np.abs(a - b))
