"""The real boom (taper, masses, flexible root, moving fuselage, gauges) in
fmpy and libcosim: the new inputs' dependencies, a ramped root acceleration
made exact by input derivatives, the frequency-placement warning, and the
two masters agreeing."""
import numpy as np
from fmpy import read_model_description, simulate_fmu

from instances import recorder, start

REAL = {"taper": True, "mass[1].m": 30.0, "mass[1].J": 3.0, "mass[2].m": 10.0, "mass[2].x": 2.6,
        "mass[2].J": 0.2, "root.compliance": 1e-7}


def test_model_structure_lists_the_root_motion_and_gauges(fmu):
    md = read_model_description(fmu)
    by_index = {i + 1: v.name for i, v in enumerate(md.modelVariables)}
    # The inputs each output depends on (the rest of its dependencies are states).
    outputs = {u.variable.name: {d.name for d in u.dependencies if d.causality == "input"} for u in md.outputs}
    for name in ["root.M", "root.Q", "tip.w_ddot", "gauge[1].M", "gauge[4].strain"]:
        assert {"root.a_z", "root.alpha", "F_z", "F_tip_z"} <= outputs[name], name
    assert outputs["tip.w"] == set() and outputs["w[3]"] == set()
    assert len(by_index) == len(md.modelVariables)


def test_a_ramped_root_acceleration_is_exact_with_input_derivatives(fmu):
    rate = 20.0

    def final(h, ramp):
        inst, vr, _, _ = start(fmu, f"ramp{h}{ramp}", {**REAL, "zeta": 0.02})
        for k in range(int(round(0.5 / h))):
            inst.setReal([vr["root.a_z"]], [rate * k * h])
            if ramp:
                inst.setRealInputDerivatives([vr["root.a_z"]], [1], [rate])
            inst.doStep(k * h, h)
        (w,) = inst.getReal([vr["tip.w"]])
        inst.terminate()
        inst.freeInstance()
        return w

    fine, coarse = final(1e-3, True), final(0.05, True)
    assert abs(fine - coarse) <= 1e-10 * abs(fine), (fine, coarse)
    held = final(0.05, False)
    assert abs(held - fine) > 1e-4 * abs(fine), "holding the input differs: the derivatives were used"


def test_a_mode_near_a_rotor_order_is_a_warning_and_initialisation_succeeds(fmu):
    cb, lines = recorder()
    # The paper's boom: f2 = 50.46 Hz lies 4.7 % above 8/rev (48.18 Hz).
    inst, vr, _, status = start(fmu, "placement", log=cb)
    assert status == 0, "a placement warning leaves the status OK"
    warnings = [m for s, c, m in lines if s == 1 and c == "logStatusWarning"]
    # Both bending planes have the same structure: each warns once; torsion is far off.
    assert len(warnings) == 2, lines
    for plane, w in zip(["vertical", "lateral"], warnings):
        assert f"{plane} bending mode 2" in w and "8/rev" in w and "+4.7 %" in w, w
    inst.terminate()
    inst.freeInstance()


def test_libcosim_agrees_with_fmpy_on_the_real_boom(fmu):
    from libcosimpy.CosimEnums import CosimVariableType
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimObserver import CosimObserver
    from libcosimpy.CosimSlave import CosimLocalSlave

    h, steps = 1e-3, 1500
    params = {**REAL, "rotor.enabled": True, "zeta": 0.01}
    ex = CosimExecution.from_step_size(step_size=int(round(h * 1e9)))
    sl = CosimLocalSlave(fmu_path=fmu, instance_name="boom")
    boom = ex.add_local_slave(local_slave=sl)
    vr = {v.name.decode(): v.reference for v in ex.slave_variables(slave_index=boom)}
    for k, v in params.items():
        if isinstance(v, bool):
            assert ex.boolean_initial_value(boom, vr[k], v)
        else:
            assert ex.real_initial_value(boom, vr[k], v)
    series = CosimObserver.create_time_series()
    assert ex.add_observer(observer=series)
    assert series.start_time_series(boom, vr["gauge[2].M"], CosimVariableType.REAL)
    assert ex.step(step_count=steps)
    times, _, values = series.time_series_real_samples(boom, vr["gauge[2].M"], from_step=1, sample_count=steps)
    r = simulate_fmu(fmu, stop_time=steps * h, output_interval=h, start_values=params, output=["gauge[2].M"])
    by_time = dict(zip(np.round(r["time"] / h).astype(int), r["gauge[2].M"]))
    pairs = [(by_time[k], m) for k, m in zip(np.round(np.array(times) * 1e-9 / h).astype(int), values) if k in by_time]
    assert len(pairs) >= steps - 1
    a, b = np.array(pairs).T
    assert np.max(np.abs(a)) > 1.0, "the rotor load bends the boom"
    assert np.max(np.abs(a - b)) <= 1e-12 * np.max(np.abs(a)), np.max(np.abs(a - b))
