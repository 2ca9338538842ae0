"""Where a run starts (initialState) and the built-in tail rotor, through the
packed FMUs in fmpy: the periodic start in Co-Simulation and Model Exchange
and in both FMI versions, an FMU state that keeps it, the refusal at an
exact resonance, and the built-in tail rotor against RotorLoad's load fed
through the inputs as a co-simulation master feeds it."""
import ctypes

import numpy as np
import pytest
from fmpy import simulate_fmu

from conftest import H_DEG, ROOT
from instances import recorder, start

FMU3 = ROOT / "target" / "fmu" / "fmi3" / "TailBoom.fmu"
ROTORS = {"gamma": -0.02914, "zeta": 0.02, "rotor.enabled": True, "tailRotor.enabled": True}
PASSAGE = 4 * 6.023  # the main rotor's blade passage [Hz]
OUTPUTS = ["tip.w", "tip.v", "tip.phi"]


def cs_trace(path, params, steps, h, name="cs"):
    inst, vr, md, _ = start(path, name, params)
    get = inst.getFloat64 if md.fmiVersion.startswith("3") else inst.getReal
    rows = [get([vr[n] for n in OUTPUTS])]
    for k in range(steps):
        inst.doStep(k * h, h)
        rows.append(get([vr[n] for n in OUTPUTS]))
    inst.terminate()
    inst.freeInstance()
    return np.array(rows)


def test_a_periodic_start_repeats_in_both_versions(fmu):
    h = 1.0 / PASSAGE / 100
    periodic = {**ROTORS, "initialState": 3}
    w2, w3 = cs_trace(fmu, periodic, 200, h), cs_trace(FMU3, periodic, 200, h, "cs3")
    assert np.array_equal(w2, w3), "FMI 2.0 and 3.0 give the same numbers"
    peak = np.max(np.abs(w2[:, 0]))
    assert peak > 0 and np.max(np.abs(w2[100:, 0] - w2[:101, 0])) <= 1e-10 * peak, "w(t + T) = w(t)"
    rest = cs_trace(fmu, {**ROTORS, "initialState": 1}, 200, h, "rest")
    assert np.max(np.abs(rest[100:, 0] - rest[:101, 0])) > 1e-3 * peak, "from rest the start-up transient shows"


def test_model_exchange_starts_where_co_simulation_does(fmu):
    for code in (2, 3):
        params = {**ROTORS, "initialState": code}
        cs, vr, md, _ = start(fmu, f"cs{code}", params)
        me, vr_me, _, _ = start(fmu, f"me{code}", params, interface="me")
        names = [d.variable.derivative.name for d in md.derivatives]
        x = (ctypes.c_double * len(names))()
        me.getContinuousStates(x, len(names))
        q_cs = cs.getReal([vr[n] for n in names])
        assert list(x) == q_cs, f"initialState {code}: the ME states are the CS instance's"
        assert any(v != 0.0 for v in q_cs), "the boom does not start at rest"
        for inst in (cs, me):
            inst.terminate()
            inst.freeInstance()
    # and CVode from there follows the exact steps
    params = {**ROTORS, "initialState": 3}
    kw = dict(start_values=params, stop_time=0.2, output_interval=H_DEG, output=OUTPUTS)
    me = simulate_fmu(fmu, fmi_type="ModelExchange", solver="CVode", relative_tolerance=1e-10, **kw)
    cs = simulate_fmu(fmu, **kw)
    n = min(len(me), len(cs))
    for name in OUTPUTS:
        peak = np.max(np.abs(cs[name]))
        assert np.max(np.abs(me[name][:n] - cs[name][:n])) <= 1e-6 * peak, name


def test_an_fmu_state_keeps_the_start(fmu):
    h = 1.0 / PASSAGE / 50
    a, vr, _, _ = start(fmu, "state-a", {**ROTORS, "initialState": 3})
    state = a.serializeFMUstate(a.getFMUstate())
    want = []
    for k in range(50):
        a.doStep(k * h, h)
        want.append(a.getReal([vr[n] for n in OUTPUTS]))
    b, _, _, _ = start(fmu, "state-b")  # the defaults: at rest, no rotor
    b.setFMUstate(b.deSerializeFMUstate(state))
    assert b.getInteger([vr["initialState"]]) == [3]
    got = []
    for k in range(50):
        b.doStep(k * h, h)
        got.append(b.getReal([vr[n] for n in OUTPUTS]))
    assert got == want


def test_an_undamped_exact_resonance_refuses_the_periodic_start(fmu):
    probe, vr, _, _ = start(fmu, "f2", {"gamma": -0.02914})
    (f2,) = probe.getReal([vr["f[2]"]])
    callbacks, lines = recorder()
    with pytest.raises(Exception):
        start(fmu, "resonant", {"gamma": -0.02914, "rotor.enabled": True, "rotor.f": f2 / 8, "initialState": 3},
              log=callbacks)
    assert any("initialState" in m and "mode 2" in m and "harmonic 2" in m for _, _, m in lines), lines


def tail_rotor_fed(fmu, rotor, steps, h, hold_first_order):
    """TailBoom with RotorLoad's F_tip_y and T_tip as its inputs, each held over
    the step (or ramped to the next sample), as a co-simulation master feeds them."""
    boom, vr, _, _ = start(fmu, f"fed{hold_first_order}", {"zeta": 0.02})
    source, rv, _, _ = start(rotor, "rotor", model="RotorLoad")
    inputs = [vr["F_tip_y"], vr["T_tip"]]
    now = source.getReal([rv["F_tip_y"], rv["T_tip"]])
    out = []
    for k in range(steps):
        source.doStep(k * h, h)
        nxt = source.getReal([rv["F_tip_y"], rv["T_tip"]])
        boom.setReal(inputs, now)
        if hold_first_order:
            boom.setRealInputDerivatives(inputs, [1, 1], [(b - a) / h for a, b in zip(now, nxt)])
        boom.doStep(k * h, h)
        out.append(boom.getReal([vr["tip.v"], vr["tip.phi"]]))
        now = nxt
    return np.array(out)


def test_the_built_in_tail_rotor_is_rotorloads_load(fmu):
    rotor = ROOT / "target" / "fmu" / "RotorLoad.fmu"
    steps, h = int(round(2.0 / H_DEG)), H_DEG
    boom, vr, _, _ = start(fmu, "built-in", {"zeta": 0.02, "tailRotor.enabled": True})
    exact = []
    for k in range(steps):
        boom.doStep(k * h, h)
        exact.append(boom.getReal([vr["tip.v"], vr["tip.phi"]]))
    exact = np.array(exact)
    peak = np.max(np.abs(exact), axis=0)
    assert np.all(peak > 0)
    for first_order, bound in ((False, 0.07), (True, 0.003)):
        err = np.max(np.abs(tail_rotor_fed(fmu, rotor, steps, h, first_order) - exact), axis=0) / peak
        assert np.all(err <= bound), f"first-order hold {first_order}: {err} of the peak"
