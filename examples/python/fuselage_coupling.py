"""A fuselage coupled to TailBoom both ways: motion in (root.a_z), load out (root.Q).

The fuselage is a mass-spring-damper in heave, M z'' + c z' + k z = Q, where Q =
root.Q is the force the boom applies to it. A small Python master couples it to
TailBoom.fmu (the real boom: tapered, a 30 kg tail rotor and gearbox at the tip, a
10 kg intermediate gearbox) in two ways:

- explicit: the fuselage's acceleration from the boom's last root.Q, held over the
  next step (one boom step per communication step);
- iterated: each step is repeated from a saved FMU state until the fuselage's
  trapezoidal (Newmark average-acceleration) update and the boom's root.Q agree,
  the acceleration fed as a ramp through fmi2SetRealInputDerivatives.

It prints the coupled heave frequency beside the fuselage's alone and beside
k/(M + m_total) (the boom moving as a rigid body, its own f1 being far above),
and how the two couplings converge as the step shrinks.

    .venv/bin/python examples/python/fuselage_coupling.py
"""
import math
import sys
import pathlib

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

ROOT = pathlib.Path(__file__).resolve().parents[2]
FMU = str(ROOT / "target" / "fmu" / "TailBoom.fmu")
REAL_BOOM = {"taper": True, "mass[1].m": 30.0, "mass[1].J": 3.0, "mass[2].m": 10.0, "mass[2].x": 2.6,
             "mass[2].J": 0.2, "zeta": 0.02}
FUSELAGE_MASS = 600.0  # kg: the share of the airframe that heaves with the boom root
FUSELAGE_HZ = 2.0  # its heave frequency alone
Z0 = 0.01  # m, released from rest


class Boom:
    def __init__(self, fmu, name):
        md = read_model_description(fmu)
        self.vr = {v.name: v.valueReference for v in md.modelVariables}
        self.fmu = FMU2Slave(guid=md.guid, unzipDirectory=extract(fmu), modelIdentifier="TailBoom",
                             instanceName=name)
        self.fmu.instantiate()
        self.fmu.setupExperiment(startTime=0.0)
        self.fmu.enterInitializationMode()
        for k, v in REAL_BOOM.items():
            (self.fmu.setBoolean if isinstance(v, bool) else self.fmu.setReal)([self.vr[k]], [v])
        self.fmu.exitInitializationMode()

    def get(self, *names):
        return self.fmu.getReal([self.vr[n] for n in names])

    def set_accel(self, a, rate=None):
        self.fmu.setReal([self.vr["root.a_z"]], [a])
        if rate is not None:
            self.fmu.setRealInputDerivatives([self.vr["root.a_z"]], [1], [rate])

    def close(self):
        self.fmu.terminate()
        self.fmu.freeInstance()


def fuselage():
    k = FUSELAGE_MASS * (2 * math.pi * FUSELAGE_HZ) ** 2
    return FUSELAGE_MASS, 0.0, k


def accel(z, v, q):
    m, c, k = fuselage()
    return (q - c * v - k * z) / m


def consistent_accel(boom, z, v):
    """Solves the feedthrough loop a = (Q(a) - c v - k z)/M at one instant (Q is affine in a)."""
    boom.set_accel(0.0)
    (q0,) = boom.get("root.Q")
    boom.set_accel(1.0)
    (q1,) = boom.get("root.Q")
    m, c, k = fuselage()
    a = (q0 - c * v - k * z) / (m - (q1 - q0))
    boom.set_accel(a)
    return a


def explicit(fmu, h, duration):
    boom = Boom(fmu, f"explicit{h}")
    z, v = Z0, 0.0
    a = consistent_accel(boom, z, v)
    zs = [z]
    for n in range(int(round(duration / h))):
        boom.set_accel(a)
        boom.fmu.doStep(n * h, h)
        v += h * a  # semi-implicit Euler on the fuselage, the boom's load lagging one step
        z += h * v
        (q,) = boom.get("root.Q")
        a = accel(z, v, q)
        zs.append(z)
    boom.close()
    return np.array(zs)


def iterated(fmu, h, duration, tol=1e-12, max_iter=50):
    boom = Boom(fmu, f"iterated{h}")
    z, v = Z0, 0.0
    a = consistent_accel(boom, z, v)
    zs, iterations = [z], []
    for n in range(int(round(duration / h))):
        saved = boom.fmu.getFMUstate()
        a_next = a
        for it in range(max_iter):
            boom.fmu.setFMUstate(saved)
            boom.set_accel(a, rate=(a_next - a) / h)
            boom.fmu.doStep(n * h, h)
            v1 = v + 0.5 * h * (a + a_next)
            z1 = z + h * v + 0.25 * h * h * (a + a_next)
            (q,) = boom.get("root.Q")
            new = accel(z1, v1, q)
            if abs(new - a_next) <= tol * max(1.0, abs(new)):
                break
            a_next = new
        boom.fmu.freeFMUstate(saved)
        iterations.append(it + 1)
        z, v, a = z1, v1, a_next
        zs.append(z)
    boom.close()
    return np.array(zs), float(np.mean(iterations))


def frequency(z, h):
    """Mean frequency from the upward zero crossings (linear interpolation)."""
    s = z - np.mean(z)
    idx = np.nonzero((s[:-1] < 0) & (s[1:] >= 0))[0]
    t = (idx + s[idx] / (s[idx] - s[idx + 1])) * h
    return (len(t) - 1) / (t[-1] - t[0])


def boom_data(fmu):
    boom = Boom(fmu, "data")
    m_total, f1 = boom.get("m_total", "f[1]")
    boom.close()
    return m_total, f1


def main(fmu=FMU):
    m_total, f1 = boom_data(fmu)
    m, _, k = fuselage()
    rigid = math.sqrt(k / (m + m_total)) / (2 * math.pi)
    print(f"boom: m_total = {m_total:.2f} kg, f1 = {f1:.3f} Hz; fuselage alone {FUSELAGE_HZ:.3f} Hz, "
          f"with the boom as a rigid mass {rigid:.4f} Hz")
    duration = 4.0
    results = {}
    print("   h [s]     f explicit [Hz]  f iterated [Hz]  max |z_explicit - z_iterated| [mm]  iterations/step")
    for h in [4e-3, 2e-3, 1e-3, 5e-4]:
        ze = explicit(fmu, h, duration)
        zi, iters = iterated(fmu, h, duration)
        results[h] = (frequency(ze, h), frequency(zi, h), float(np.max(np.abs(ze - zi))), iters)
        fe, fi, diff, iters = results[h]
        print(f"  {h:<9.1e} {fe:<16.5f} {fi:<16.5f} {1e3 * diff:<35.4e} {iters:.1f}")
    return {"rigid": rigid, "alone": FUSELAGE_HZ, "f1": f1, "m_total": m_total, "runs": results}


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else FMU)
