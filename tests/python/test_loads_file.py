"""loads.file in fmpy: a uniform load that is the same at every azimuth (the
mean alone) holds the boom in its static equilibrium from a static start
(initialState = 2), its root moment f L^2/2 and its shear f L, in both
planes, given per length or as the paper's coefficient; and hostile files
(one over the size limit, a NaN, binary garbage), each probed in a child
process so that a crash would show as the child's death, are refused with
fmi2Error and one line naming the file, and the instance goes on; and in
FMI 3.0, loads.period gives a file without its period line the period the
line gives, and a bare file without it, or a disagreeing one, is refused."""
import json
import pathlib
import random
import subprocess
import sys

import pytest
from fmpy import extract, read_model_description
from fmpy.fmi1 import FMICallException

from instances import Slave as Instance

HERE = pathlib.Path(__file__).resolve().parent
ERROR = 3
MAX_BYTES = 64 << 20  # src/loads/table.rs: a larger file is refused unread


def starts(fmu):
    """name -> start value of every variable that has one."""
    return {v.name: v.start for v in read_model_description(fmu).modelVariables if v.start is not None}


def uniform_file(path, length, columns):
    """A revolution of two azimuths, stations at the root and the tip, each column one value everywhere."""
    names = ", ".join(name for name, _ in columns)
    rows = [f"{psi}, {x!r}, " + ", ".join(repr(v) for _, v in columns) for psi in (0, 180) for x in (0.0, length)]
    path.write_text("# period = revolution\nazimuth [deg], x [m], " + names + "\n" + "\n".join(rows) + "\n")
    return path


@pytest.mark.parametrize("given", ["per length", "coefficient"])
def test_a_uniform_mean_load_holds_the_static_root_moment_and_shear(fmu, tmp_path, given):
    start = starts(fmu)
    length, q_inf, s_f = (float(start[n]) for n in ("L", "q_inf", "S_F"))
    f, g = 120.0, -45.0  # [N/m]: up, and towards -y
    if given == "per length":
        columns = [("q_z [N/m]", f), ("q_y [N/m]", g)]
    else:  # q = q_inf S_F c / L
        columns = [("c_z [1]", f * length / (q_inf * s_f)), ("c_y [1]", g * length / (q_inf * s_f))]
    path = uniform_file(tmp_path / "uniform.csv", length, columns)
    inst = Instance(fmu, f"uniform-{given}")
    inst.fmu.setString([inst.vr["loads.file"]], [str(path)])
    inst.fmu.setInteger([inst.vr["initialState"]], [2])
    inst.fmu.exitInitializationMode()
    want = [f * length**2 / 2, f * length, g * length**2 / 2, g * length]
    outputs = ["root.M", "root.Q", "root.M_lat", "root.Q_lat"]
    h = 1e-3
    for k in range(200):
        got = inst.get(*outputs)
        for name, x, y in zip(outputs, got, want):
            assert abs(x - y) <= 1e-9 * abs(y), (k, name, x, y)
        inst.fmu.doStep(k * h, h)
    tip = inst.get("tip.w", "tip.v")
    assert tip[0] > 0 > tip[1], tip  # the boom bent up and towards -y, held there
    inst.fmu.freeInstance()


# A child's probe: set loads.file to the hostile file, then to a good one, and run.
PROBE = """
import json, sys
sys.path.insert(0, sys.argv[1])
from fmpy.fmi1 import FMICallException
from instances import Slave

fmu, hostile, good = sys.argv[2:5]
inst = Slave(fmu, "hostile")
status = 0
try:
    inst.fmu.setString([inst.vr["loads.file"]], [hostile])
except FMICallException as e:
    status = e.status
refused = inst.messages(3)
kept = inst.fmu.getString([inst.vr["loads.file"]])[0].decode()
inst.fmu.setString([inst.vr["loads.file"]], [good])
inst.fmu.exitInitializationMode()
inst.fmu.doStep(0.0, 1e-3)
(tip,) = inst.get("tip.w")
inst.fmu.terminate()
inst.fmu.freeInstance()
print(json.dumps({"status": status, "refused": refused, "kept": kept, "tip": tip}))
"""


def huge(path):
    with open(path, "wb") as f:
        f.write(b"# period = revolution\nazimuth [deg], x [m], q_z [N/m]\n")
        f.truncate(MAX_BYTES + 1)  # sparse: no 64 MiB written


def nan(path):
    path.write_text("# period = revolution\nazimuth [deg], x [m], q_z [N/m]\n0, 0, 1\n0, 4, NaN\n180, 0, 1\n180, 4, 1\n")


def garbage(path):
    draw = random.Random(28)
    path.write_bytes(bytes(draw.randrange(256) for _ in range(4096)))


def ascii_garbage(path):
    """Bytes below 128 (valid UTF-8, NUL and control characters among them): refused by the parser."""
    draw = random.Random(29)
    path.write_bytes(bytes(draw.randrange(128) for _ in range(4096)))


def long_line(path):
    """A header of one 8 MiB cell: refused, and the refusal quotes 60 characters of it."""
    path.write_text("# period = revolution\nazimuth [deg], x [m], " + "q" * (8 << 20) + " [N/m]\n")


HOSTILE = [
    ("huge", huge, [f"{MAX_BYTES + 1} bytes, more than a load file holds ({MAX_BYTES})"]),
    ("nan", nan, ["line 4: q_z = NaN: must be finite"]),
    ("garbage", garbage, ["stream did not contain valid UTF-8"]),
    ("ascii-garbage", ascii_garbage, ["line "]),
    ("long-line", long_line, ['line 2: column "' + "q" * 60 + f'"… ({(8 << 20) + 6} bytes): no such column']),
]


@pytest.mark.parametrize("case, make, needles", HOSTILE, ids=[h[0] for h in HOSTILE])
def test_a_hostile_file_is_refused_with_an_error_and_the_instance_goes_on(fmu, tmp_path, case, make, needles):
    hostile = tmp_path / f"{case}.csv"
    make(hostile)
    length = float(starts(fmu)["L"])
    good = uniform_file(tmp_path / "good.csv", length, [("q_z [N/m]", 100.0)])
    child = subprocess.run([sys.executable, "-c", PROBE, str(HERE), fmu, str(hostile), str(good)],
                           capture_output=True, text=True, timeout=120)
    assert child.returncode == 0, f"the child died ({child.returncode}): {child.stderr}"
    out = json.loads(child.stdout.splitlines()[-1])
    assert out["status"] == ERROR, out
    assert len(out["refused"]) == 1, out
    line = out["refused"][0]
    assert line.startswith(f'fmi2SetString: loads.file "{hostile}": '), line
    for needle in needles:
        assert needle in line, (needle, line)
    assert len(line) < 500, f"a refusal of {len(line)} characters"
    assert out["kept"] == "", "the refused name is not kept"
    assert out["tip"] > 0, "the good file set after the refusal loads the boom"


def test_the_nan_refusal_leaves_the_file_before_in_place(fmu, tmp_path):
    length = float(starts(fmu)["L"])
    good = uniform_file(tmp_path / "good.csv", length, [("q_z [N/m]", 100.0)])
    bad = tmp_path / "nan.csv"
    nan(bad)
    inst = Instance(fmu, "nan-after-good")
    inst.fmu.setString([inst.vr["loads.file"]], [str(good)])
    with pytest.raises(FMICallException, match="fmi2SetString failed with status 3"):
        inst.fmu.setString([inst.vr["loads.file"]], [str(bad)])
    assert inst.fmu.getString([inst.vr["loads.file"]])[0].decode() == str(good)
    inst.fmu.setInteger([inst.vr["initialState"]], [2])
    inst.fmu.exitInitializationMode()
    (moment,) = inst.get("root.M")
    assert abs(moment - 100.0 * length**2 / 2) <= 1e-9 * 100.0 * length**2 / 2, moment
    inst.fmu.freeInstance()


def fmi3_run(fmu3, name, file, period=None):
    """An FMI 3.0 Co-Simulation run of `file` under loads.period = `period` (None: left at 0): tip.w, tip.v per step,
    or None when ExitInitializationMode is refused."""
    from fmpy.fmi3 import FMU3Slave

    md = read_model_description(fmu3)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    inst = FMU3Slave(guid=md.guid, unzipDirectory=extract(fmu3), modelIdentifier="TailBoom", instanceName=name)
    inst.instantiate()
    inst.enterInitializationMode(startTime=0.0)
    inst.setString([vr["loads.file"]], [str(file)])
    if period is not None:
        inst.setInt32([vr["loads.period"]], [period])
    inst.setInt32([vr["initialState"]], [3])
    try:
        inst.exitInitializationMode()
    except FMICallException:
        inst.freeInstance()
        return None
    h, out = 1e-3, []
    for k in range(200):
        inst.doStep(k * h, h)
        out.append(tuple(inst.getFloat64([vr["tip.w"], vr["tip.v"]])))
    inst.freeInstance()
    return out


def test_fmi3_loads_period_gives_a_bare_file_its_period_as_its_header_line_does(fmu, tmp_path):
    fmu3 = str(pathlib.Path(fmu).parent / "fmi3" / "TailBoom.fmu")
    wake = (HERE.parents[1] / "tests" / "data" / "loads" / "wake_lag.csv").read_text()
    bare = tmp_path / "bare.csv"
    bare.write_text("".join(l for l in wake.splitlines(keepends=True) if not l.startswith("# period")))
    with_line = tmp_path / "wake.csv"
    with_line.write_text(wake)
    want = fmi3_run(fmu3, "header", with_line)
    assert want is not None and any(v != 0.0 for v in want[-1]), want and want[-1]
    assert fmi3_run(fmu3, "parameter", bare, period=1) == want, "loads.period = 1 is the header's revolution"
    assert fmi3_run(fmu3, "no-period", bare) is None, "a bare file under loads.period = 0 is refused"
    assert fmi3_run(fmu3, "disagree", with_line, period=2) is None, "a header and a parameter that disagree"
