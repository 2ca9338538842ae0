"""The FMI 3.0 TailBoom.fmu (target/fmu/fmi3/TailBoom.fmu) in fmpy: validation,
simulate_fmu as Co-Simulation against the FMI 2.0 FMU, as Model Exchange
(CVode) against its own Co-Simulation, the low-level FMU3Slave with array
inputs and outputs, and the FMU state round trip."""
import pathlib
import subprocess
import sys
import zipfile
from xml.etree import ElementTree

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu
from fmpy.validation import validate_fmu

from conftest import H_DEG, ROOT
from instances import start

FMU3 = ROOT / "target" / "fmu" / "fmi3" / "TailBoom.fmu"
VARIANT3 = {"gamma": -0.02914, "paperRoots": True, "rotor.enabled": True}
STATES = 60
STRIPS = 20
MODES = 10


@pytest.fixture(scope="session")
def fmu3():
    assert FMU3.exists(), "build it first: cargo run --release -p fmu-build (packs target/fmu/fmi3/TailBoom.fmu)"
    return str(FMU3)


# (a) validation


def test_fmpy_validate_finds_no_problem(fmu3):
    assert validate_fmu(fmu3) == []
    cli = pathlib.Path(sys.executable).with_name("fmpy")
    out = subprocess.run([str(cli), "validate", fmu3], capture_output=True, text=True)
    assert out.returncode == 0 and "No problems found" in out.stdout, out.stdout + out.stderr


def test_model_description_declares_both_interfaces_and_the_arrays(fmu3, fmu):
    md = read_model_description(fmu3)
    assert md.fmiVersion.startswith("3.0"), md.fmiVersion
    assert md.coSimulation is not None and md.modelExchange is not None
    # the capability flags from the XML itself: fmpy 0.3.32 keeps only the FMI 2
    # spelling providesDirectionalDerivative on its interface objects
    with zipfile.ZipFile(fmu3) as zf:
        root = ElementTree.fromstring(zf.read("modelDescription.xml"))
        files = zf.namelist()
    assert "binaries/x86_64-linux/TailBoom.so" in files, files
    cs, me = root.find("CoSimulation"), root.find("ModelExchange")
    assert cs.get("modelIdentifier") == me.get("modelIdentifier") == "TailBoom"
    assert cs.get("hasEventMode") in (None, "false")
    assert cs.get("canHandleVariableCommunicationStepSize") == "true"
    assert cs.get("maxOutputDerivativeOrder") == "2"
    for it in (cs, me):
        for flag in ["canGetAndSetFMUState", "canSerializeFMUState", "providesDirectionalDerivatives",
                     "providesAdjointDerivatives"]:
            assert it.get(flag) == "true", (it.tag, flag, it.get(flag))
    assert md.numberOfContinuousStates == STATES
    v3 = {v.name: v for v in md.modelVariables}
    v2 = {v.name: v for v in read_model_description(fmu).modelVariables}
    for name, n in [("q_z", STRIPS), ("w", STRIPS), ("q", MODES), ("f", MODES), ("der(q)", MODES)]:
        assert v3[name].type == "Float64" and v3[name].shape == (n,), (name, v3[name].type, v3[name].shape)
        first = f"der({name[4:-1]}[1])" if name.startswith("der(") else f"{name}[1]"
        assert v3[name].valueReference == v2[first].valueReference, name
    for name in ["F_z", "tip.w", "tip.w_dot", "root.M", "root.strain", "rotor.enabled", "nModes", "gauge[1].M"]:
        assert v3[name].shape == (), name
        assert v3[name].valueReference == v2[name].valueReference, name
    assert v3["rotor.enabled"].type == "Boolean" and v3["nModes"].type == "Int32"
    assert [v.causality for v in md.modelVariables].count("independent") == 1


# (b) simulate_fmu, Co-Simulation, FMI 3 against FMI 2

CS_OUTPUTS = ["tip.w", "root.M", "root.strain"]


def test_fmi3_cosimulation_equals_fmi2(fmu3, fmu):
    common = dict(stop_time=0.5, output_interval=H_DEG, fmi_type="CoSimulation",
                  start_values={"rotor.enabled": True}, output=CS_OUTPUTS)
    r3 = simulate_fmu(fmu3, **common)
    r2 = simulate_fmu(fmu, **common)
    assert len(r3) == len(r2) and len(r3) > 0.99 * 0.5 / H_DEG
    assert np.array_equal(r3["time"], r2["time"])
    for name in CS_OUTPUTS:
        peak = np.max(np.abs(r2[name]))
        assert peak > 0, name
        err = np.max(np.abs(r3[name] - r2[name]))
        assert err <= 1e-12 * peak, f"{name}: max |FMI3 - FMI2| = {err:e} of peak {peak:e}"


def test_simulate_fmu_records_the_w_array(fmu3, fmu):
    common = dict(stop_time=0.1, output_interval=H_DEG, start_values={"rotor.enabled": True})
    r3 = simulate_fmu(fmu3, output=["w"], **common)
    r2 = simulate_fmu(fmu, output=[f"w[{i}]" for i in range(1, STRIPS + 1)], **common)
    assert r3["w"].shape == (len(r3), STRIPS), r3["w"].shape
    w2 = np.column_stack([r2[f"w[{i}]"] for i in range(1, STRIPS + 1)])
    assert np.max(np.abs(w2)) > 0
    assert np.array_equal(r3["w"], w2), np.max(np.abs(r3["w"] - w2))


# (c) Model Exchange with CVode against the exact steps: test_model_exchange.py, for both versions


# (d) low-level FMU3Slave: the q_z array in, the w array out, against FMI 2


def rotor_on(path, name):
    inst, vr, _, _ = start(path, name, {"rotor.enabled": True})
    return inst, vr


def loads(k):
    """Strip loads of step k [N/m]: a ramp along the boom, scaled in time."""
    return list((40.0 * np.sin(0.021 * k) + 10.0) * np.arange(1, STRIPS + 1) / STRIPS)


def test_array_input_and_output_equal_fmi2_elementwise(fmu3, fmu):
    s3, vr3 = rotor_on(fmu3, "arrays3")
    s2, vr2 = rotor_on(fmu, "arrays2")
    qz2 = [vr2[f"q_z[{i}]"] for i in range(1, STRIPS + 1)]
    w2 = [vr2[f"w[{i}]"] for i in range(1, STRIPS + 1)]
    q2 = [vr2[f"q[{i}]"] for i in range(1, MODES + 1)]
    moved = False
    for k in range(300):
        s3.setFloat64([vr3["q_z"]], loads(k))
        for vr, value in zip(qz2, loads(k)):
            s2.setReal([vr], [value])
        s3.doStep(k * H_DEG, H_DEG)
        s2.doStep(k * H_DEG, H_DEG)
        w3 = s3.getFloat64([vr3["w"]], nValues=STRIPS)
        q3 = s3.getFloat64([vr3["q"]], nValues=MODES)
        assert len(w3) == STRIPS and len(q3) == MODES
        assert w3 == s2.getReal(w2), f"step {k}: w"
        assert q3 == s2.getReal(q2), f"step {k}: q"
        # the array read back, and one element of it through the scalar getter
        assert s3.getFloat64([vr3["q_z"]], nValues=STRIPS) == loads(k)
        assert s3.getFloat64([vr3["tip.w"], vr3["root.M"]]) == s2.getReal([vr2["tip.w"], vr2["root.M"]])
        moved = moved or any(x != 0.0 for x in w3)
    assert moved
    for s in (s3, s2):
        s.terminate()
        s.freeInstance()


# (e) FMU state: get, serialize, deserialize, set


def test_fmu_state_round_trip_is_bit_identical(fmu3):
    s, vr = rotor_on(fmu3, "state")
    out = [vr["tip.w"], vr["root.M"], vr["root.strain"]]

    def run(start, n=100):
        rows = []
        for k in range(start, start + n):
            s.setFloat64([vr["q_z"]], loads(k))
            s.doStep(k * H_DEG, H_DEG, noSetFMUStatePriorToCurrentPoint=False)
            rows.append(s.getFloat64(out) + s.getFloat64([vr["w"]], nValues=STRIPS))
        return rows

    run(0)
    state = s.getFMUState()
    data = s.serializeFMUState(state)
    assert isinstance(data, bytes) and len(data) > 0
    first = run(100)
    assert s.serializeFMUState(state) == data, "the saved state changed when the FMU moved on"

    s.setFMUState(state)
    assert run(100) == first, "continuation after setFMUState"

    restored = s.deserializeFMUState(data)
    assert s.serializeFMUState(restored) == data, "deserialize -> serialize changed the bytes"
    s.setFMUState(restored)
    assert run(100) == first, "continuation after deserializeFMUState + setFMUState"
    assert first[-1][0] != 0.0

    s.freeFMUState(restored)
    s.freeFMUState(state)
    s.terminate()
    s.freeInstance()


# (f) RotorLoad for FMI 3.0: its q_z array drives TailBoom's, as in FMI 2


def test_rotorload_fmi3_drives_tailboom_as_fmi2_does(fmu3, fmu):
    rotor3, rotor2 = FMU3.with_name("RotorLoad.fmu"), pathlib.Path(fmu).with_name("RotorLoad.fmu")
    assert validate_fmu(str(rotor3)) == []
    (r3, rv3, _, _), (b3, bv3, _, _) = start(rotor3, "r3", model="RotorLoad"), start(fmu3, "b3")
    (r2, rv2, _, _), (b2, bv2, _, _) = start(rotor2, "r2", model="RotorLoad"), start(fmu, "b2")
    strips2 = [f"q_z[{i}]" for i in range(1, STRIPS + 1)]
    peak = 0.0
    for k in range(200):
        q_z3 = r3.getFloat64([rv3["q_z"]], nValues=STRIPS)
        q_z2 = r2.getReal([rv2[n] for n in strips2])
        assert q_z3 == q_z2, f"step {k}: RotorLoad's q_z"
        b3.setFloat64([bv3["q_z"]], q_z3)
        b2.setReal([bv2[n] for n in strips2], q_z2)
        for s in (r3, r2, b3, b2):
            s.doStep(k * H_DEG, H_DEG)
        w3, w2 = b3.getFloat64([bv3["tip.w"], bv3["root.M"]]), b2.getReal([bv2["tip.w"], bv2["root.M"]])
        assert w3 == w2, f"step {k}: tip.w, root.M"
        peak = max(peak, abs(w3[0]))
    assert peak > 0.0, "the rotor load moved the boom"
    for s in (r3, r2, b3, b2):
        s.terminate()
        s.freeInstance()
