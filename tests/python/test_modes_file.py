"""modes.file in fmpy: the String parameter set and read back, every broken
modal model file refused with one error line naming the file, the field and
its value while the instance keeps its file and goes on, the warning for a
structure parameter set beside a file, FMU states refused across models, and
a packed `fmu-build --modes` FMU that fmpy validates and simulates as the
parametric FMU it was exported from."""
import json
import pathlib
import subprocess
import sys

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu
from fmpy.fmi1 import FMICallException
from fmpy.validation import validate_fmu

from instances import Slave

ROOT = pathlib.Path(__file__).resolve().parents[2]
CLI = ROOT / "target" / "release" / "tailboom"
ERROR = 3


@pytest.fixture(scope="module")
def exported(tmp_path_factory):
    """Variant 3's boom (the CLI's default) with exact roots (the FMU's), by `tailboom modes --export`."""
    assert CLI.exists(), "build it first: cargo build --release -p tailboom-cli"
    path = tmp_path_factory.mktemp("modes") / "boom.json"
    subprocess.run([str(CLI), "modes", "--exact-roots", "--export", str(path)], check=True, capture_output=True)
    return path


@pytest.fixture(scope="module")
def packed(exported):
    """target/fmu/PyModesBoom.fmu and its FMI 3.0 twin, packed from the exported file."""
    subprocess.run(["cargo", "run", "--quiet", "--release", "-p", "fmu-build", "--",
                    "--modes", str(exported), "--name", "PyModesBoom"], cwd=ROOT, check=True)
    return ROOT / "target" / "fmu" / "PyModesBoom.fmu", ROOT / "target" / "fmu" / "fmi3" / "PyModesBoom.fmu"


class Instance(Slave):
    """A slave in initialization mode, with modes.file at hand."""

    def set_file(self, name):
        self.fmu.setString([self.vr["modes.file"]], [str(name)])

    def file(self):
        return self.fmu.getString([self.vr["modes.file"]])[0].decode()


def text_of(exported, edit):
    model = json.loads(exported.read_text())
    edit(model)
    return json.dumps(model)


def set_key(key, value):
    def edit(model):
        target = model
        for k in key[:-1]:
            target = target[k]
        target[key[-1]] = value
    return edit


def pop_shape(model):
    model["modes"][0]["w"].pop()


def swap_stations(model):
    s = model["stations"]
    s[4], s[5] = s[5], s[4]


BROKEN = [
    ("not-the-format", lambda e: "a modal model? no", ["(the JSON) = line 1 column 1", "not a tailboom-modes file"]),
    ("format", lambda e: text_of(e, set_key(["format"], "nastran")), ['format = "nastran"']),
    ("version", lambda e: text_of(e, set_key(["version"], 2)), ["version = 2", "version 1 only"]),
    ("stations", lambda e: text_of(e, swap_stations), ["stations[5] = ", "must increase strictly"]),
    ("shape", lambda e: text_of(e, pop_shape), ["modes[0].w = 200 values", "one value per station (201)"]),
    ("non-finite", lambda e: text_of(e, set_key(["length"], 4.0)).replace('"length": 4.0', '"length": 1e999'),
     ["(the JSON) = line 1", "number out of range"]),
    ("frequency", lambda e: text_of(e, set_key(["modes", 0, "frequency_hz"], 0.0)),
     ["modes[0].frequency_hz = 0", "must be finite and > 0 [Hz]"]),
    ("generalised-mass", lambda e: text_of(e, set_key(["modes", 2, "generalised_mass"], -1.0)),
     ["modes[2].generalised_mass = -1", "must be finite and > 0"]),
    ("damping", lambda e: text_of(e, set_key(["modes", 1, "damping"], 1.5)), ["modes[1].damping = 1.5", "[0, 1)"]),
    ("length", lambda e: text_of(e, set_key(["length"], -4.0)), ["length = -4", "must be finite and > 0 [m]"]),
]


@pytest.mark.parametrize("case, make, needles", BROKEN, ids=[b[0] for b in BROKEN])
def test_a_broken_file_is_refused_by_file_field_and_value(fmu, exported, tmp_path, case, make, needles):
    inst = Instance(fmu, f"broken-{case}")
    inst.set_file(exported)
    bad = tmp_path / f"{case}.json"
    bad.write_text(make(exported))
    before = len(inst.messages(ERROR))
    with pytest.raises(FMICallException, match="fmi2SetString failed with status 3"):
        inst.set_file(bad)
    new = inst.messages(ERROR)[before:]
    assert len(new) == 1, new
    assert new[0].startswith(f'fmi2SetString: modes.file "{bad}": '), new[0]
    for needle in needles:
        assert needle in new[0], (needle, new[0])
    assert inst.file() == str(exported), "the file before is kept"
    inst.fmu.exitInitializationMode()
    inst.fmu.doStep(0.0, 1e-3)
    inst.fmu.freeInstance()


def test_a_name_found_nowhere_says_where_it_looked(fmu):
    inst = Instance(fmu, "nowhere")
    with pytest.raises(FMICallException):
        inst.set_file("nope.json")
    (line,) = inst.messages(ERROR)
    assert line.startswith('fmi2SetString: modes.file "nope.json": no such file (looked in '), line
    assert "resources" in line and str(pathlib.Path.cwd()) in line, line
    assert inst.file() == ""
    inst.fmu.freeInstance()


def test_the_name_reads_back_and_a_set_structure_parameter_draws_a_warning(fmu, exported):
    inst = Instance(fmu, "warned")
    assert inst.file() == ""
    inst.fmu.setReal([inst.vr["D1"], inst.vr["zeta"]], [0.5, 0.01])
    inst.set_file(exported)
    assert inst.file() == str(exported)
    inst.fmu.exitInitializationMode()
    warnings = [m for m in inst.messages(1) if "has no effect" in m]
    assert warnings == [f'D1 has no effect: the boom\'s structure comes from modes.file "{exported}"'], warnings
    with pytest.raises(FMICallException):
        inst.set_file("")  # fixed
    assert "modes.file is a fixed parameter" in inst.messages(ERROR)[-1]
    inst.fmu.freeInstance()


def test_an_fmu_state_is_refused_by_an_instance_of_another_model(fmu, exported):
    with_file, plain = Instance(fmu, "state-file"), Instance(fmu, "state-plain")
    with_file.set_file(exported)
    for inst in (with_file, plain):
        inst.fmu.setReal([inst.vr["F_tip_z"]], [1000.0])
        inst.fmu.exitInitializationMode()
        inst.fmu.doStep(0.0, 1e-3)
    state = with_file.fmu.getFMUstate()
    restored = plain.fmu.deSerializeFMUstate(with_file.fmu.serializeFMUstate(state))
    (tip_before,) = plain.fmu.getReal([plain.vr["tip.w"]])
    with pytest.raises(FMICallException, match="fmi2SetFMUstate failed with status 3"):
        plain.fmu.setFMUstate(restored)
    line = plain.messages(ERROR)[-1]
    assert f'the FMU state is of modes.file "{exported}" (sha256 ' in line, line
    assert "this instance uses the parametric boom (no modes.file)" in line, line
    assert plain.fmu.getReal([plain.vr["tip.w"]]) == [tip_before], "unchanged"
    plain.fmu.doStep(1e-3, 1e-3)
    with_file.fmu.setFMUstate(state)  # its own model: fine
    for inst in (with_file, plain):
        inst.fmu.freeInstance()


def test_the_packed_fmu_validates_and_runs_as_the_parametric_one(fmu, packed):
    fmu2, fmu3 = packed
    assert validate_fmu(str(fmu2)) == []
    assert validate_fmu(str(fmu3)) == []
    md = read_model_description(str(fmu2))
    assert md.description.startswith("TailBoom of ") and "(model sha256 " in md.description
    start = {"rotor.enabled": True, "zeta": 0.01}
    h = 1.0 / (360 * 6.023)
    run = dict(stop_time=1.0, step_size=h, output_interval=h, start_values=start,
               output=["tip.w", "root.strain", "root.M"])
    # `tailboom modes --export` writes variant 3 by default: gamma is in the file
    want = simulate_fmu(fmu, **{**run, "start_values": {**start, "gamma": -0.02914}})
    got = simulate_fmu(str(fmu2), **run)
    for name in ["tip.w", "root.strain", "root.M"]:
        signal = np.max(np.abs(want[name]))
        assert signal > 0
        assert np.max(np.abs(got[name] - want[name])) <= 1e-7 * signal, name
    got3 = simulate_fmu(str(fmu3), **run)
    assert np.max(np.abs(got3["tip.w"] - want["tip.w"])) <= 1e-7 * np.max(np.abs(want["tip.w"]))


def test_fmutool_checks_the_packed_fmu_clean(packed):
    cli = pathlib.Path(sys.executable).with_name("fmutool")
    for fmu in packed:
        out = subprocess.run([str(cli), "-input", str(fmu), "-check"], capture_output=True, text=True)
        assert out.returncode == 0, out.stdout + out.stderr
        assert "ERROR" not in out.stdout, out.stdout


def test_model_exchange_runs_the_packed_fmu_as_the_parametric_one(fmu, packed):
    # A tip load and base motion on the same boom, once from its parameters and once from its file,
    # integrated by CVode in Model Exchange (FMI 2.0 and 3.0): the same trajectory to the solver's tolerance.
    start = {"F_tip_z": 100.0, "F_tip_y": 50.0, "T_tip": 20.0, "root.a_z": 3.0, "zeta": 0.02}
    run = dict(fmi_type="ModelExchange", solver="CVode", relative_tolerance=1e-10, stop_time=0.2,
               output_interval=1e-3, output=["tip.w", "tip.v", "tip.phi", "root.M", "root.T"])
    want = simulate_fmu(fmu, **{**run, "start_values": {**start, "gamma": -0.02914}})
    for packed_fmu in packed:
        got = simulate_fmu(str(packed_fmu), **{**run, "start_values": start})
        for name in run["output"]:
            signal = np.max(np.abs(want[name]))
            assert signal > 0, name
            assert np.max(np.abs(got[name] - want[name])) <= 1e-6 * signal, (packed_fmu.name, name)


def test_a_short_booms_file_runs_on_the_default_fmu_with_its_gauges_on_it(fmu):
    """The repository's 0.254 m test rod on the default FMU, no gauge set: the gauges sit at 1/8, 1/4, 1/2
    and 3/4 of its L (the default boom's are at 0.5 to 3 m, off it), and read back there."""
    rod = ROOT / "tests" / "data" / "nastran" / "beam_modes.json"
    length = json.loads(rod.read_text())["length"]
    gauges = [f"gauge[{k}].x" for k in range(1, 5)]
    result = simulate_fmu(fmu, stop_time=0.01, output_interval=1e-4, start_values={"modes.file": str(rod)},
                          output=["tip.w", "gauge[1].M"])
    assert np.all(np.isfinite(result["tip.w"]))
    inst = Instance(fmu, "short rod")
    inst.set_file(rod)
    placed = inst.fmu.getReal([inst.vr[g] for g in gauges])
    assert placed == pytest.approx([length / 8, length / 4, length / 2, 3 * length / 4], rel=1e-15)
    inst.fmu.exitInitializationMode()
    assert inst.fmu.getReal([inst.vr[g] for g in gauges]) == placed
    inst.fmu.terminate()
    inst.fmu.freeInstance()
