"""`tailboom fatigue` against the `rainflow` package (ASTM E1049-85, 5.4.4):
on random series, sine sums, series with plateaus and the variant-3 root
strain, every cycle's range, mean, count and reversal indices are equal."""
import csv
import pathlib
import subprocess

import numpy as np
import pytest
import rainflow

ROOT = pathlib.Path(__file__).resolve().parents[2]
CLI = ROOT / "target" / "release" / "tailboom"


@pytest.fixture(scope="module")
def cli():
    assert CLI.exists(), "build it first: cargo build --release -p tailboom-cli"
    return str(CLI)


def tailboom_cycles(cli, series, tmp_path, column="x"):
    """The cycle table `tailboom fatigue` writes for `series`."""
    data = tmp_path / "series.csv"
    with open(data, "w") as f:
        f.write(f"{column}\n" + "".join(f"{float(v)!r}\n" for v in series))
    out = tmp_path / "out"
    subprocess.run([cli, "fatigue", "--csv", str(data), "--column", column, "--out", str(out)],
                   check=True, capture_output=True, text=True)
    with open(out / "fatigue_cycles.csv") as f:
        rows = list(csv.DictReader(f))
    return [(float(r["range"]), float(r["mean"]), float(r["count"]), int(r["start"]), int(r["end"]))
            for r in rows]


def peer_cycles(series):
    return [(rng, mean, count, i, j) for rng, mean, count, i, j in rainflow.extract_cycles(list(series))]


def check(cli, series, tmp_path):
    series = [float(v) for v in series]
    ours, theirs = tailboom_cycles(cli, series, tmp_path), peer_cycles(series)
    assert len(ours) == len(theirs)
    assert ours == theirs  # exactly: same doubles, same order
    return ours


def test_the_astm_example_has_its_table_4_counts(cli, tmp_path):
    cycles = check(cli, [-2, 1, -3, 5, -1, 3, -4, 4, -2], tmp_path)
    counts = {}
    for rng, _, n, _, _ in cycles:
        counts[rng] = counts.get(rng, 0) + n
    assert counts == {3: 0.5, 4: 1.5, 6: 0.5, 8: 1.0, 9: 0.5}


@pytest.mark.parametrize("seed", [1, 2, 3])
def test_random_series(cli, tmp_path, seed):
    rng = np.random.default_rng(seed)
    cycles = check(cli, rng.normal(size=3000) * 10.0 ** rng.uniform(-8, 3), tmp_path)
    assert sum(c[2] == 1.0 for c in cycles) > 500


def test_sine_sums(cli, tmp_path):
    t = np.arange(20000) * 1e-3
    x = np.sin(2 * np.pi * 7.77 * t) + 0.6 * np.sin(2 * np.pi * 48.7 * t + 0.3) + 0.2 * np.cos(2 * np.pi * 24.1 * t)
    check(cli, x, tmp_path)
    check(cli, 1e-4 * np.sin(2 * np.pi * 3 * t) * np.sin(2 * np.pi * 0.25 * t), tmp_path)


@pytest.mark.parametrize("seed", [4, 5])
def test_series_with_plateaus(cli, tmp_path, seed):
    rng = np.random.default_rng(seed)
    levels = rng.integers(-4, 5, size=800).astype(float)  # repeats: equal neighbours and equal peaks
    x = np.repeat(levels, rng.integers(1, 5, size=len(levels)))
    cycles = check(cli, x, tmp_path)
    assert any(j - i > 1 for *_, i, j in cycles)
    check(cli, np.concatenate([[2.0, 2.0, 2.0], x, [x[-1]] * 4]), tmp_path)


@pytest.mark.parametrize("series", [[], [1.0], [1.0, 2.0], [1.0, 1.0, 1.0], [0.0, 3.0, 1.0], [5.0, 5.0, 1.0, 1.0]])
def test_short_and_flat_series(cli, tmp_path, series):
    check(cli, series, tmp_path)


def test_variant_3_root_strain(cli, tmp_path):
    sim = tmp_path / "sim"
    subprocess.run([cli, "simulate", "--duration", "4", "--out", str(sim)], check=True, capture_output=True)
    with open(sim / "simulate.csv") as f:
        strain = [float(r["root_strain_ue"]) for r in csv.DictReader(f)]
    ours = tailboom_cycles(cli, strain, tmp_path, column="root_strain_ue")
    assert ours == peer_cycles(strain)
    assert sum(c[2] for c in ours) > 150  # ~48 Hz over 4 s
