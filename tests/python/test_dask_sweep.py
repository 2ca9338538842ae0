"""examples/python/dask_sweep.py on a LocalCluster of 2 workers equals
`tailboom sweep` on the same 20 cases to 1e-12, a refused case included."""
import csv
import math
import pathlib
import subprocess
import sys

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
CLI = ROOT / "target" / "release" / "tailboom"
SCRIPT = ROOT / "examples" / "python" / "dask_sweep.py"
DURATION = "6"  # long enough for the ~2 s beat of variant 3 to repeat in the trace


def read(path):
    with open(path) as f:
        rows = list(csv.reader(f))
    return rows[0], rows[1:]


@pytest.fixture(scope="module")
def sweeps(tmp_path_factory, fmu):
    assert CLI.exists(), "build it first: cargo build --release -p tailboom-cli"
    d = tmp_path_factory.mktemp("dask")
    cases = d / "cases.csv"
    rows = [(g, z) for g in (-0.045, -0.0374, -0.03, -0.02914, -0.02) for z in (0, 0.001, 0.003, 0.01)]
    rows[5] = (rows[5][0], 2)  # zeta = 2: refused by the FMU
    cases.write_text("gamma,zeta\n" + "".join(f"{g},{z}\n" for g, z in rows))
    subprocess.run([str(CLI), "sweep", "--cases", str(cases), "--duration", DURATION, "--out", str(d / "local")],
                   check=True, capture_output=True)
    subprocess.run([sys.executable, str(SCRIPT), str(cases), "--fmu", fmu, "--duration", DURATION,
                    "--workers", "2", "--chunk", "3", "--out", str(d / "dask")], check=True, capture_output=True)
    return read(d / "local" / "sweep.csv"), read(d / "dask" / "sweep.csv")


def test_dask_rows_equal_the_local_sweep(sweeps):
    (local_header, local), (dask_header, dask) = sweeps
    assert local_header == dask_header
    assert len(local) == len(dask) == 20
    text = {"margin_order", "error"}
    for a, b in zip(local, dask):
        assert a[:2] == b[:2]
        assert bool(a[-1]) == bool(b[-1]), (a, b)
        for name, x, y in zip(local_header[2:-1], a[2:-1], b[2:-1]):
            if name in text or x == "" or y == "":
                assert x == y, (name, a, b)
            else:
                assert math.isclose(float(x), float(y), rel_tol=1e-12, abs_tol=0.0), (name, x, y)


def test_the_comparison_covers_every_metric(sweeps):
    (header, local), _ = sweeps
    ran = [r for r in local if not r[-1]]
    assert len(ran) == 19 and "zeta" in local[5][-1]
    col = {name: k for k, name in enumerate(header)}
    assert sum(r[col["beat_period"]] != "" for r in ran) >= 3  # beats found and compared
    assert all(float(r[col["damage_per_hour"]]) > 0 for r in ran)
    assert len({r[col["peak_tip_w"]] for r in ran}) == 19
