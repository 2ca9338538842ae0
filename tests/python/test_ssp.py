"""The SSP system RotorLoad -> TailBoom (examples/ssp) runs in fmpy's SSP
master and in libcosim; its tip trace converges to the built-in exact load
as the step shrinks (first order: the load is held over each step)."""
import math
import pathlib
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[2] / "examples" / "python"))
from ssp_coupling import coupling_errors  # noqa: E402


def test_ssp_in_fmpy_and_libcosim_converges_to_the_exact_load(fmu):
    errors = coupling_errors(degrees=(1, 5), seconds=2.0)
    (fmpy1, cosim1, peak), (fmpy5, cosim5, _) = errors[1], errors[5]
    for a, b in [(fmpy1, cosim1), (fmpy5, cosim5)]:
        assert abs(a - b) < 0.1 * max(a, b), "both masters hold the load over the step alike"
    assert fmpy1 < 0.1 * peak and cosim1 < 0.1 * peak
    assert abs(math.log(cosim5 / cosim1) / math.log(5) - 1) < 0.3, (cosim1, cosim5)
