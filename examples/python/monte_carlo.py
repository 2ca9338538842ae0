"""Monte Carlo: how far variant 3 stays from resonance when its stiffness, equipment mass and damping are
uncertain. Draws the cases with `--sample` (a Latin hypercube, seeded), runs them with dask_sweep.py (the
native engine on Dask workers), and plots the distribution of the resonance margin.

    python examples/python/monte_carlo.py [--sample 2000] [--scheduler tcp://host:8786] [--out out/monte_carlo]

Writes DIR/sweep.csv (one row per draw, as `tailboom sweep --sample` writes it) and DIR/margin.png.
"""
import argparse
import csv
import os
import pathlib
import subprocess
import sys

os.environ.setdefault("MPLBACKEND", "Agg")  # files only: no display needed

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[2]
# E 72 GPa with a 3 % scatter, the equipment mass m_c 30 kg/m with 10 %, damping anywhere in 0.1-1 %
DISTS = ["E=normal(72e9,2.16e9)", "m_c=normal(30,3)", "zeta=uniform(0.001,0.01)"]


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--sample", type=int, default=2000)
    p.add_argument("--seed", default="1")
    p.add_argument("--duration", default="2", help="simulated time per case [s]")
    p.add_argument("--scheduler", help="a running Dask scheduler [default: a LocalCluster]")
    p.add_argument("--out", default="out/monte_carlo")
    a = p.parse_args(argv)
    out = pathlib.Path(a.out)
    cmd = [sys.executable, str(ROOT / "examples/python/dask_sweep.py"), "--sample", str(a.sample), "--lhs",
           "--seed", a.seed, *[x for d in DISTS for x in ("--dist", d)], "--duration", a.duration, "--out", str(out)]
    cmd += ["--scheduler", a.scheduler] if a.scheduler else []
    subprocess.run(cmd, check=True)

    with open(out / "sweep.csv", newline="") as f:
        rows = [r for r in csv.DictReader(f) if not r["error"]]
    margin = 100 * np.array([float(r["rotor_margin"]) for r in rows])
    order = {r["margin_order"] for r in rows}
    peak = 1e3 * np.array([float(r["peak_tip_w"]) for r in rows])
    lo, mid, hi = np.percentile(margin, [5, 50, 95])
    print(f"{len(rows)} draws: resonance margin {mid:+.2f} % (median), 5-95 % range {lo:+.2f} % to {hi:+.2f} %; "
          f"{np.mean(np.abs(margin) < 2):.1%} within 2 % of {'/'.join(sorted(order))}")

    fig, (ax, bx) = plt.subplots(1, 2, figsize=(11, 4.2))
    ax.hist(margin, bins=50, color="#4c72b0")
    for q in (lo, mid, hi):
        ax.axvline(q, color="k", lw=0.8, ls="--" if q != mid else "-")
    ax.set_xlabel(f"resonance margin (f_n - f_order)/f_order [%], order {'/'.join(sorted(order))}")
    ax.set_ylabel("draws")
    ax.set_title(f"{len(rows)} draws (LHS): E, m_c ~ normal, zeta ~ uniform")
    bx.scatter(margin, peak, s=4, c=[float(r["zeta"]) for r in rows], cmap="viridis")
    bx.set_xlabel("resonance margin [%]")
    bx.set_ylabel("peak tip deflection [mm]")
    bx.set_yscale("log")
    bx.set_title("closer to resonance, larger response (colour: zeta)")
    fig.tight_layout()
    fig.savefig(out / "margin.png", dpi=110)
    print(f"wrote {out / 'margin.png'}")


if __name__ == "__main__":
    main()
