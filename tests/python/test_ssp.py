"""The SSP system RotorLoad -> TailBoom (examples/ssp) runs in fmpy's SSP
master and in libcosim; its tip trace converges to the built-in exact load
as the step shrinks (first order: the load is held over each step)."""
import math
import pathlib
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[2] / "examples" / "python"))
from ssp_coupling import coupling_errors, tail_rotor_response  # noqa: E402

import numpy as np


def test_ssp_in_fmpy_and_libcosim_converges_to_the_exact_load(fmu):
    errors = coupling_errors(degrees=(1, 5), seconds=2.0)
    (fmpy1, cosim1, peak), (fmpy5, cosim5, _) = errors[1], errors[5]
    for a, b in [(fmpy1, cosim1), (fmpy5, cosim5)]:
        assert abs(a - b) < 0.1 * max(a, b), "both masters hold the load over the step alike"
    assert fmpy1 < 0.1 * peak and cosim1 < 0.1 * peak
    assert abs(math.log(cosim5 / cosim1) / math.log(5) - 1) < 0.3, (cosim1, cosim5)


def test_the_tail_rotor_thrust_bends_and_twists_the_boom_as_statics_say(fmu):
    # Mean thrust 2 kN at the tip, 1.2 m above the axis: the damped boom settles
    # about T0 L^3/(3 EI) laterally and -h T0 L/GJ in twist (uniform boom, variant 3),
    # the twist as its 4 quarter-wave modes sum it: (8/pi^2) sum 1/(2n-1)^2 of it.
    t, v, phi = tail_rotor_response(seconds=3.0)
    late = t > 2.0
    d = (0.546 + 0.346) / 2 * (1 - 0.02914)
    inertia = math.pi / 64 * (d**4 - (d - 0.001) ** 4) + 10 / 8 * d * d * 0.003 * 0.015
    lateral = 2000.0 * 4.0**3 / (3 * 72e9 * inertia)
    truncation = 8 / math.pi**2 * sum(1 / (2 * n - 1) ** 2 for n in range(1, 5))
    twist = -1.2 * 2000.0 * 4.0 / (27e9 * math.pi / 4 * d**3 * 0.001) * truncation
    assert abs(v[late].mean() / lateral - 1) < 0.01, (v[late].mean(), lateral)
    assert abs(phi[late].mean() / twist - 1) < 0.01, (phi[late].mean(), twist)
    assert np.ptp(v[late]) > 1e-3 * lateral, "the blade-passage harmonics shake it"
