"""Coupling a rotor load model to TailBoom through its inputs, against the
FMU's built-in exact rotor load: how much does sampling the load at the
communication step cost?

The "rotor model" here is the paper's eq. (2): the total load on the boom is
F(t) = q_inf S_F alpha1 g(t), g = 1 + alpha2 [1 + alpha3 cos(phi + N Omega t)]^N,
spread as the paper's half-sine (TailBoom's loadShape = 1). The master feeds
F_z held over each step (zero-order hold), or with its exact time derivative
(fmi2SetRealInputDerivatives, first-order hold). The built-in load
(rotor.enabled) integrates the same load exactly. Usage:

    .venv/bin/python examples/python/rotor_coupling.py [path/to/TailBoom.fmu]
"""
import math
import pathlib
import sys

from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

F_ROTOR, BLADES, A1, A2, A3, PHASE = 6.023, 4, 0.0189, -0.329, 0.7891, 0.15
Q_INF_S_F = 653.7 * 4.269
VARIANT3 = -0.02914
DURATION = 5.0


def rotor_load(t):
    """Total load F(t) [N] and its rate dF/dt [N/s] of eq. (2)."""
    w = BLADES * 2 * math.pi * F_ROTOR
    theta = PHASE + w * t
    base = 1 + A3 * math.cos(theta)
    scale = Q_INF_S_F * A1
    force = scale * (1 + A2 * base**BLADES)
    rate = scale * A2 * BLADES * base ** (BLADES - 1) * (-A3 * math.sin(theta)) * w
    return force, rate


def run(fmu, h, mode):
    """Tip trace at the communication points; mode: 'builtin', 'zoh' or 'foh'."""
    md = read_model_description(fmu)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    inst = FMU2Slave(guid=md.guid, unzipDirectory=extract(fmu), modelIdentifier="TailBoom", instanceName=mode)
    inst.instantiate()
    inst.setupExperiment(startTime=0.0)
    inst.setReal([vr["gamma"]], [VARIANT3])
    inst.setBoolean([vr["paperRoots"], vr["rotor.enabled"]], [True, mode == "builtin"])
    inst.enterInitializationMode()
    inst.exitInitializationMode()
    trace, n = [], int(round(DURATION / h))
    for k in range(n):
        t = k * h
        if mode != "builtin":
            force, rate = rotor_load(t)
            inst.setReal([vr["F_z"]], [force])
            if mode == "foh":
                inst.setRealInputDerivatives([vr["F_z"]], [1], [rate])
        inst.doStep(t, h)
        trace.append(inst.getReal([vr["tip.w"]])[0])
    inst.terminate()
    inst.freeInstance()
    return trace


def sampling_errors(fmu, degrees=(1, 5, 10)):
    """{deg: (max |zoh - exact|, max |foh - exact|, peak |exact|)} in metres."""
    out = {}
    for deg in degrees:
        h = deg / (360 * F_ROTOR)
        exact = run(fmu, h, "builtin")
        errors = [max(abs(a - b) for a, b in zip(run(fmu, h, mode), exact)) for mode in ("zoh", "foh")]
        out[deg] = (*errors, max(abs(x) for x in exact))
    return out


def main():
    default = pathlib.Path(__file__).resolve().parents[2] / "target" / "fmu" / "TailBoom.fmu"
    fmu = sys.argv[1] if len(sys.argv) > 1 else str(default)
    print(f"variant 3, {DURATION} s: tip deflection of sampled eq. (2) input vs the built-in exact load")
    print(" step      zero-order hold          first-order hold")
    for deg, (zoh, foh, peak) in sampling_errors(fmu).items():
        print(f"{deg:3d} deg   {zoh * 1e3:.2e} mm ({zoh / peak:6.1%})   {foh * 1e3:.2e} mm ({foh / peak:6.1%})")


if __name__ == "__main__":
    main()
