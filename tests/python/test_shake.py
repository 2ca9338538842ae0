"""A shake test from a UFF file, end to end: a UFF written with pyuff (node
coordinates, dataset 15, and mode shapes, dataset 55) from an exported
model's own shapes at accelerometer stations, with known frequencies and
damping; scripts/uff_to_csv.py turns it into the test CSV, and `tailboom
modes --file --test --export` puts it in the model. The updated file must
carry the UFF's frequency and damping on the right modes and the model's
shapes unchanged."""
import json
import pathlib
import subprocess
import sys

import numpy as np
import pytest

pyuff = pytest.importorskip("pyuff", reason="pyuff is not installed (scripts/setup.sh --python installs it)")

ROOT = pathlib.Path(__file__).resolve().parents[2]
SCRIPT = ROOT / "scripts" / "uff_to_csv.py"
# a tapered boom with an offset tip mass: all three planes in each mode
BOOM = ["--set", "taper=true", "--set", "nModes=3", "--set", "nModesTorsion=2", "--set", "mass[1].m=15",
        "--set", "mass[1].z=0.6", "--set", "mass[1].y=0.2", "--set", "mass[1].Jx=0.5"]
# accelerometer stations [m]: on the export's stations (200 intervals of 4 m), so the shapes are the file's values
STATIONS = [0.6, 1.2, 2.0, 2.8, 3.4, 4.0]
# the UFF's modes: (model mode, 0-based; frequency factor; viscous damping ratio), shuffled
MODES = [(4, 1.03, 0.012), (0, 0.98, 0.020), (7, 1.02, 0.031), (2, 0.97, 0.008), (6, 1.01, 0.015),
         (1, 1.04, 0.018), (5, 0.99, 0.025), (3, 1.00, 0.011)]


def cli():
    """The built tailboom: the newer of the release and debug builds."""
    built = [p for p in (ROOT / "target" / b / "tailboom" for b in ("release", "debug")) if p.exists()]
    assert built, "build it first: cargo build -p tailboom-cli"
    return str(max(built, key=lambda p: p.stat().st_mtime))


def run(args, **kw):
    return subprocess.run(args, capture_output=True, text=True, cwd=ROOT, **kw)


@pytest.fixture(scope="module")
def model(tmp_path_factory):
    """The exported model: (its path, the file as JSON)."""
    out = tmp_path_factory.mktemp("shake")
    path = out / "m.json"
    p = run([cli(), "modes", *BOOM, "--out", str(out), "--export", str(path)])
    assert p.returncode == 0, p.stderr
    m = json.loads(path.read_text())
    assert len(m["modes"]) == 8
    return path, m


def at_stations(m, mode, key):
    index = [m["stations"].index(x) for x in STATIONS]
    return np.array([mode[key][k] for k in index])


def node_set(scale=1.0):
    nodes = list(range(101, 101 + len(STATIONS)))
    # off-axis nodes would measure a twist in w and v: the model's are on the axis
    return nodes, {"type": 15, "node_nums": nodes, "x": [x / scale for x in STATIONS], "y": [0.0] * len(nodes),
                   "z": [0.0] * len(nodes)}


def mode_set(m, number, j, factor, zeta, nodes, scale=1.0):
    """Dataset 55, a normal mode with rotations: r1..r3 translations, r4..r6
    rotations about x, y, z (θy = −w′, θz = v′), in the file's length unit."""
    mode = m["modes"][j]
    shape = {k: at_stations(m, mode, k) for k in ("w", "w_slope", "v", "v_slope", "phi")}
    sign = -1.0 if number % 2 else 1.0  # a test's scaling: MAC does not see it
    return {"type": 55, "analysis_type": 2, "data_ch": 3, "spec_data_type": 8, "model_type": 1, "load_case": 1,
            "mode_n": number, "freq": factor * mode["frequency_hz"], "modal_m": 1.0, "modal_damp_vis": zeta,
            "modal_damp_his": 0.0, "node_nums": nodes, "r1": np.zeros(len(nodes)),
            "r2": sign * shape["v"] / scale, "r3": sign * shape["w"] / scale, "r4": sign * shape["phi"],
            "r5": -sign * shape["w_slope"], "r6": sign * shape["v_slope"]}


def write_uff(path, sets):
    uff = pyuff.UFF(str(path))
    uff.write_sets(sets, mode="overwrite")


def convert(uff, csv, *extra):
    return run([sys.executable, str(SCRIPT), str(uff), str(csv), *extra])


@pytest.mark.parametrize("unit", ["m", "mm"])
def test_a_uff_shake_test_updates_the_models_frequencies_and_damping(model, tmp_path, unit):
    m_path, m = model
    scale = 1.0 if unit == "m" else 1e-3
    nodes, d15 = node_set(scale)
    sets = [d15] + [mode_set(m, k + 1, j, f, z, nodes, scale) for k, (j, f, z) in enumerate(MODES)]
    write_uff(tmp_path / "test.uff", sets)
    p = convert(tmp_path / "test.uff", tmp_path / "test.csv", *(["--scale", "0.001"] if unit == "mm" else []))
    assert p.returncode == 0, p.stderr
    header = (tmp_path / "test.csv").read_text().splitlines()[0].split(",")
    assert header[:3] == ["mode", "frequency_hz", "damping"]
    assert header[3:6] == ["w@0.6", "v@0.6", "phi@0.6"], header
    u_path = tmp_path / "u.json"
    p = run([cli(), "modes", "--file", str(m_path), "--test", str(tmp_path / "test.csv"), "--export", str(u_path)])
    assert p.returncode == 0, p.stderr
    assert "8 of 8 model modes take the test's frequency and damping" in p.stdout, p.stdout
    u = json.loads(u_path.read_text())
    assert u["source"].endswith("; frequencies and damping from shake test test.csv (8 modes paired by MAC)")
    frequencies = [mode["frequency_hz"] for mode in u["modes"]]
    assert frequencies == sorted(frequencies)
    for number, (j, factor, zeta) in enumerate(MODES, start=1):
        model_mode = m["modes"][j]
        same = [mode for mode in u["modes"] if all(mode[k] == model_mode[k] for k in
                                                   ("w", "w_slope", "v", "v_slope", "phi", "phi_slope",
                                                    "generalised_mass"))]
        assert len(same) == 1, f"test mode {number}: the model's mode {j + 1}, shapes unchanged"
        # the UFF holds 6 significant digits (E13.5)
        assert same[0]["frequency_hz"] == pytest.approx(factor * model_mode["frequency_hz"], rel=1e-5)
        assert same[0]["damping"] == pytest.approx(zeta, rel=1e-5)
    # and the row of each pair says MAC ≈ 1
    rows = [line.split() for line in p.stdout.split("Model beside shake test")[1].splitlines()]
    macs = [float(r[7]) for r in rows if len(r) == 8 and r[0].isdigit()]
    assert len(macs) == 8 and min(macs) > 0.999, p.stdout


def test_what_was_not_measured_is_left_out(model, tmp_path):
    """UFF writes 0 for the values a node did not measure: a one-axis (z)
    accelerometer at the first station, no rotation gauges. Those columns
    are not in the CSV, so that no 0 that was not measured weighs in a MAC."""
    m_path, m = model
    nodes, d15 = node_set()
    sets = [d15]
    for k, (j, f, z) in enumerate(MODES):
        d55 = mode_set(m, k + 1, j, f, z, nodes)
        d55["r2"][0], d55["r4"][:] = 0.0, 0.0
        sets.append(d55)
    write_uff(tmp_path / "t.uff", sets)
    p = convert(tmp_path / "t.uff", tmp_path / "t.csv")
    assert p.returncode == 0, p.stderr
    assert "w at 6 nodes, v at 5, phi at 0" in p.stdout, p.stdout
    header = (tmp_path / "t.csv").read_text().splitlines()[0].split(",")
    assert header[3:6] == ["w@0.6", "w@1.2", "v@1.2"], header
    assert not any(c.startswith("phi@") for c in header), header
    p = run([cli(), "modes", "--file", str(m_path), "--test", str(tmp_path / "t.csv")])
    assert p.returncode == 0, p.stderr
    assert "MAC over 11 measured values: w at 6 stations, v at 5, phi at 0" in p.stdout, p.stdout


def test_complex_modes_are_turned_real_and_take_the_eigenvalues_frequency_and_damping(model, tmp_path):
    m_path, m = model
    nodes, d15 = node_set()
    sets = [d15]
    for k, (j, factor, zeta) in enumerate(MODES[:3], start=1):
        mode = m["modes"][j]
        omega = 2 * np.pi * factor * mode["frequency_hz"]
        turn = np.exp(1j * (0.4 + k))  # a complex shape: a real one at one phase
        sets.append({"type": 55, "analysis_type": 3, "data_ch": 2, "spec_data_type": 8, "model_type": 1,
                     "load_case": 1, "mode_n": k, "eig": complex(-zeta * omega, omega * np.sqrt(1 - zeta ** 2)),
                     "modal_a": 0j, "modal_b": 0j, "node_nums": nodes, "r1": np.zeros(len(nodes)) * turn,
                     "r2": at_stations(m, mode, "v") * turn, "r3": at_stations(m, mode, "w") * turn})
    write_uff(tmp_path / "c.uff", sets)
    p = convert(tmp_path / "c.uff", tmp_path / "c.csv")
    assert p.returncode == 0, p.stderr
    lines = (tmp_path / "c.csv").read_text().splitlines()
    assert not any("phi@" in c for c in lines[0].split(",")), "3 values per node: no twist"
    for line, (j, factor, zeta) in zip(lines[1:], MODES[:3]):
        values = [float(v) for v in line.split(",")]
        assert values[1] == pytest.approx(factor * m["modes"][j]["frequency_hz"], rel=1e-5)
        assert values[2] == pytest.approx(zeta, rel=1e-4)
        # w at each node, real and up to one real factor the model's
        w = np.array(values[3::2])
        expected = at_stations(m, m["modes"][j], "w")
        ratio = w @ expected / (expected @ expected)
        assert np.allclose(w, ratio * expected, rtol=0, atol=1e-4 * np.abs(expected).max()), (w, expected)
    u_path = tmp_path / "u.json"
    p = run([cli(), "modes", "--file", str(m_path), "--test", str(tmp_path / "c.csv"), "--export", str(u_path)])
    assert p.returncode == 0, p.stderr
    assert "3 of 8 model modes take the test's frequency and damping" in p.stdout, p.stdout


def one_line_error(p, path):
    assert p.returncode == 2, (p.returncode, p.stdout, p.stderr)
    assert len(p.stderr.strip().splitlines()) == 1, p.stderr
    assert str(path) in p.stderr, p.stderr
    return p.stderr


def test_a_node_without_coordinates_is_refused(model, tmp_path):
    _, m = model
    nodes, d15 = node_set()
    d15 = dict(d15, node_nums=nodes[1:], x=d15["x"][1:], y=d15["y"][1:], z=d15["z"][1:])
    write_uff(tmp_path / "t.uff", [d15, mode_set(m, 1, 0, 1.0, 0.01, nodes)])
    err = one_line_error(convert(tmp_path / "t.uff", tmp_path / "t.csv"), tmp_path / "t.uff")
    assert f"node {nodes[0]} has a mode shape and no coordinates" in err


def test_a_record_that_is_no_mode_shape_is_refused(model, tmp_path):
    _, m = model
    nodes, d15 = node_set()
    response = {"type": 55, "analysis_type": 5, "data_ch": 2, "spec_data_type": 12, "model_type": 1,
                "load_case": 1, "freq_step_n": 1, "freq": 10.0, "node_nums": nodes,
                "r1": np.zeros(len(nodes)), "r2": np.ones(len(nodes)), "r3": np.ones(len(nodes))}
    write_uff(tmp_path / "t.uff", [d15, mode_set(m, 1, 0, 1.0, 0.01, nodes), response])
    err = one_line_error(convert(tmp_path / "t.uff", tmp_path / "t.csv"), tmp_path / "t.uff")
    assert "analysis type 5 is not a mode shape" in err


def test_a_file_without_mode_shapes_is_refused(tmp_path):
    _, d15 = node_set()
    write_uff(tmp_path / "t.uff", [d15])
    err = one_line_error(convert(tmp_path / "t.uff", tmp_path / "t.csv"), tmp_path / "t.uff")
    assert "no dataset 55" in err
