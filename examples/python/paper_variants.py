"""The paper's variants 2, 3 and 5 (Table 3) through TailBoom.fmu with fmpy.

    pip install fmpy matplotlib      # both in tests/python/requirements.txt (scripts/setup.sh --python)
    python examples/python/paper_variants.py [path/to/TailBoom.fmu]

Writes out/variant{2,3,5}.csv and out/paper_variants.png.
"""
import os
import pathlib
import sys

os.environ.setdefault("MPLBACKEND", "Agg")  # files only: no display needed

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from fmpy import simulate_fmu  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[2]
FMU = sys.argv[1] if len(sys.argv) > 1 else str(ROOT / "target/fmu/TailBoom.fmu")
OUT = pathlib.Path("out")
STEP = 1 / (360 * 6.023)  # 1 degree of rotor azimuth at the paper's 6.023 Hz
GAMMA = {2: 0.0, 3: -0.02914, 5: -0.04484}  # Table 3

OUT.mkdir(exist_ok=True)
traces = {}
for variant, gamma in GAMMA.items():
    r = simulate_fmu(FMU, fmi_type="CoSimulation", stop_time=10.0, output_interval=STEP,
                     start_values={"gamma": gamma, "paperRoots": True, "rotor.enabled": True},
                     output=["tip.w", "root.strain"])
    t, w_mm, strain_ue = r["time"], 1e3 * r["tip.w"], 1e6 * r["root.strain"]
    traces[variant] = (t, w_mm)
    print(f"variant {variant} (gamma = {gamma}): tip amplitude {0.5 * np.ptp(w_mm):.3f} mm "
          f"(half peak-to-peak), peak root strain {np.max(np.abs(strain_ue)):.1f} microstrain")
    np.savetxt(OUT / f"variant{variant}.csv", np.column_stack([t, w_mm, strain_ue]), delimiter=",",
               header="time_s,tip_w_mm,root_strain_ue", comments="")

fig, axes = plt.subplots(len(traces), 1, sharex=True, figsize=(9, 7))
for ax, (variant, (t, w_mm)) in zip(axes, traces.items()):
    ax.plot(t, w_mm, lw=0.4)
    ax.set_title(f"variant {variant}, γ = {GAMMA[variant]}")
    ax.set_ylabel("tip deflection [mm]")
axes[-1].set_xlabel("time [s]")
fig.tight_layout()
fig.savefig(OUT / "paper_variants.png", dpi=120)
print(f"wrote {OUT}/paper_variants.png and CSV")
