"""A rotor load fed through TailBoom's inputs converges to the built-in exact
load as the communication step shrinks: first order with the load held
(zero-order hold), second order with its derivative (first-order hold)."""
import math
import pathlib
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[2] / "examples" / "python"))
from rotor_coupling import sampling_errors  # noqa: E402


def test_sampling_error_orders(fmu):
    errors = sampling_errors(fmu, degrees=(1, 5))
    (zoh1, foh1, peak), (zoh5, foh5, _) = errors[1], errors[5]
    assert foh1 < zoh1 and foh5 < zoh5
    assert abs(math.log(zoh5 / zoh1) / math.log(5) - 1) < 0.3, (zoh1, zoh5)
    assert abs(math.log(foh5 / foh1) / math.log(5) - 2) < 0.3, (foh1, foh5)
    assert foh1 < 0.01 * peak
