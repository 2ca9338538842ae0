"""Are two builds of TailBoom.fmu the same to the bit? Runs each through fmpy
on seven configurations × 400 steps and compares every output, calculated
parameter and Model Exchange state, as IEEE bit patterns.

    .venv/bin/python scripts/bitcheck.py OLD.fmu NEW.fmu

The configurations: the default boom under a varying F_z; variant 3 with the
built-in rotor load; the real boom (taper, masses, flexible root) under
strip loads and root motion; three axes with 10 modes of each family under
lateral and torsion loads; both rotors' loads on a boom whose offset mass
couples its three planes, started periodic; input derivatives (first-order
hold); and a CFD or
rotor master's step, the 20 strip loads q_z[1..20] all new every step, set
in one call, with 10 modes. Prints
the number of values compared and the number that differ (and the first
few), and exits 1 if any does.
"""
import math
import sys

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

H = 1.0 / (360 * 6.023)
STEPS = 400
CONFIGS = {
    "default": ({}, lambda k: {"F_z": 500.0 * math.sin(0.05 * k)}, False),
    "variant 3, rotor": ({"gamma": -0.02914, "paperRoots": True, "rotor.enabled": True}, lambda k: {}, False),
    "real boom": ({"taper": True, "mass[1].m": 30.0, "mass[1].J": 3.0, "mass[2].m": 10.0, "mass[2].x": 2.6,
                   "root.compliance": 1e-7, "zeta": 0.02, "rotor.enabled": True},
                  lambda k: {"q_z[3]": 40.0 * math.cos(0.03 * k), "root.a_z": 0.5 * math.sin(0.02 * k),
                             "root.alpha": 0.1 * math.cos(0.01 * k)}, False),
    "three axes, 10 modes": ({"nModes": 10, "nModesTorsion": 10, "zeta": 0.01, "mass[1].m": 20.0, "mass[1].Jx": 2.0},
                             lambda k: {"F_y": 300.0 * math.sin(0.04 * k), "F_tip_y": 2000.0, "T_tip": -2400.0,
                                        "t_x[5]": 10.0 * math.cos(0.02 * k), "root.alpha_x": 0.2}, False),
    "input derivatives": ({"zeta": 0.02}, lambda k: {"F_z": 10.0 * k, "F_tip_y": 5.0 * k}, True),
    "both rotors, coupled, periodic start": ({"rotor.enabled": True, "tailRotor.enabled": True, "mass[1].m": 25.0,
                                              "mass[1].y": 0.3, "mass[1].z": 0.4, "mass[1].Jx": 2.0, "zeta": 0.02,
                                              "nModes": 6, "nModesTorsion": 4, "initialState": 3},
                                             lambda k: {"F_z": 200.0 * math.cos(0.02 * k)}, False),
    "20 strips every step": ({"nModes": 10, "zeta": 0.01},
                             lambda k: {f"q_z[{i}]": 30.0 * math.sin(0.03 * k + 0.4 * i) + 2.0 * i for i in range(1, 21)},
                             False),
}
# Configurations whose inputs are set in one call, as an array (the others one at a time).
ONE_CALL = {"20 strips every step"}


def trace(path, params, inputs, ramps, one_call=False):
    md = read_model_description(path)
    var = {v.name: v for v in md.modelVariables}
    read = [v.name for v in md.modelVariables
            if v.causality in ("output", "calculatedParameter") or v.name.startswith(("q_dot", "q_lat", "q_tor"))]
    slave = FMU2Slave(guid=md.guid, unzipDirectory=extract(path), modelIdentifier="TailBoom", instanceName="bits")
    slave.instantiate()
    slave.setupExperiment(startTime=0.0)
    slave.enterInitializationMode()
    for name, value in params.items():
        vr = [var[name].valueReference]
        if isinstance(value, bool):
            slave.setBoolean(vr, [value])
        elif var[name].type == "Integer":
            slave.setInteger(vr, [value])
        else:
            slave.setReal(vr, [value])
    slave.exitInitializationMode()
    vrs = [var[n].valueReference for n in read]
    rows = []
    for k in range(STEPS):
        if one_call:
            now = inputs(k)
            slave.setReal([var[n].valueReference for n in now], list(now.values()))
        for name, value in ([] if one_call else inputs(k).items()):
            slave.setReal([var[name].valueReference], [value])
            if ramps:
                rate = (inputs(k + 1)[name] - value) / H
                slave.setRealInputDerivatives([var[name].valueReference], [1], [rate])
        slave.doStep(k * H, H)
        rows.append(slave.getReal(vrs))
    slave.terminate()
    slave.freeInstance()
    return read, np.array(rows)


def main():
    old, new = sys.argv[1:3]
    compared, differ = 0, []
    for label, (params, inputs, ramps) in CONFIGS.items():
        one_call = label in ONE_CALL
        names_a, a = trace(old, params, inputs, ramps, one_call)
        names_b, b = trace(new, params, inputs, ramps, one_call)
        common = [n for n in names_a if n in names_b]
        ia, ib = [names_a.index(n) for n in common], [names_b.index(n) for n in common]
        bits_a, bits_b = a[:, ia].view(np.uint64), b[:, ib].view(np.uint64)
        compared += bits_a.size
        for step, col in zip(*np.nonzero(bits_a != bits_b)):
            differ.append(f"{label}: {common[col]} at step {step}: {a[step, ia[col]]!r} vs {b[step, ib[col]]!r}")
        print(f"{label}: {len(common)} values × {STEPS} steps")
    print(f"{compared} values compared, {len(differ)} differ")
    for line in differ[:10]:
        print("  " + line)
    sys.exit(1 if differ else 0)


if __name__ == "__main__":
    main()
