"""examples/python/fuselage_coupling.py: a mass-spring fuselage coupled to the
real boom through root.a_z -> root.Q, explicit and iterated (state rollback)."""
import importlib.util
import pathlib

EXAMPLE = pathlib.Path(__file__).resolve().parents[2] / "examples" / "python" / "fuselage_coupling.py"


def test_coupled_heave_drops_below_the_rigid_boom_estimate_and_the_couplings_converge(fmu):
    spec = importlib.util.spec_from_file_location("fuselage_coupling", EXAMPLE)
    example = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(example)
    r = example.main(fmu)
    assert 190.0 < r["m_total"] < 200.0 and r["f1"] > 3 * r["alone"]
    runs = [r["runs"][h] for h in sorted(r["runs"], reverse=True)]  # coarse to fine
    for f_explicit, f_iterated, _, iterations in runs:
        # The boom adds its mass (and a little more: it is flexible, and f1 is above the heave).
        assert f_iterated < r["rigid"] < r["alone"], (f_iterated, r["rigid"])
        assert abs(f_iterated / r["rigid"] - 1) < 0.01
        assert abs(f_explicit / f_iterated - 1) < 1e-3
        assert iterations < 20
    diffs = [d for _, _, d, _ in runs]
    for coarse, fine in zip(diffs, diffs[1:]):
        assert 1.6 < coarse / fine < 2.4, diffs  # first order: the explicit coupling lags a step
    # The iterated coupling is the trapezoidal rule on the coupled system: its
    # frequency converges at second order, and both couplings reach one limit.
    f_it = [run[1] for run in runs]
    steps = [a - b for a, b in zip(f_it, f_it[1:])]
    for coarse, fine in zip(steps, steps[1:]):
        assert 3.5 < coarse / fine < 4.5, f_it
    limit = f_it[-1] - steps[-1] / 3  # Richardson
    assert abs(runs[-1][0] / limit - 1) < 2e-5, (runs[-1][0], limit)
