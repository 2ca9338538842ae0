"""A `tailboom sweep` case file on a Dask cluster, through fmpy.

    pip install fmpy "dask[distributed]" rainflow numpy
    python examples/python/dask_sweep.py CASES.csv [--out DIR] [--duration 10] [--step S]
        [--scheduler tcp://host:8786] [--workers 2] [--shared-fmu] [--fmu TailBoom.fmu]

Without --scheduler it starts a LocalCluster of --workers processes. With one,
the FMU travels to the workers with the tasks (or, with --shared-fmu, they
open --fmu at the same path: a shared file system), and this file is
uploaded so that they can import it.

Each case runs exactly as `tailboom sweep` runs it: the same parameters
(variant 3 with the built-in rotor load, then the case's columns), the same
communication steps, and the same metrics, ported from the tailboom-analysis
crate; the rainflow cycles come from the `rainflow` package. DIR/sweep.csv has
the columns of `tailboom sweep`'s and equals it to 1e-12.
"""
import argparse
import csv
import hashlib
import math
import os
import pathlib
import shutil
import sys
import tempfile
import time

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[2]

# What `tailboom sweep` sets before a case's own columns (its defaults).
BASE = {"gamma": -0.02914, "zeta": 0.0, "paperRoots": True, "rotor.enabled": True, "nModes": 4}
BASE_FROM_FMU = ["q_inf", "S_F", "rotor.f"]  # set to the FMU's start values, as the CLI does
# The default S-N curve of `tailboom`: 7075-T6 (Dowling), strain series, Goodman.
SN = {"coefficient": 1466e6, "exponent": -0.143, "ultimate": 578e6, "youngs": 71e9}
METRICS = ["peak_tip_w", "peak_root_strain", "beat_period", "dominant_frequency", "rotor_margin",
           "margin_mode", "margin_order", "damage_per_hour", "life_hours"]
MIN_MODULATION = 0.05


# ---- trace analysis: tailboom_analysis::trace, operation for operation ----

def band_envelope(x, dt, lo, hi):
    n = len(x)
    spectrum = np.fft.fft(np.asarray(x, dtype=float))
    k = np.arange(n)
    f = k / (n * dt)
    keep = (k < (n + 1) // 2) & (f >= lo) & (f <= hi)
    spectrum = np.where(keep, spectrum * (2.0 / n), 0.0)
    return np.abs(np.fft.ifft(spectrum) * n)  # the crate's inverse FFT is unnormalised


def trimmed(env):
    cut = len(env) // 10
    return env[cut:len(env) - cut]


def modulation_depth(x, dt, carrier):
    env = trimmed(band_envelope(x, dt, 0.75 * carrier, 1.25 * carrier))
    lo, hi = min(env, default=math.inf), max(max(env, default=0.0), 0.0)
    return (hi - lo) / (hi + lo) if hi > 0.0 else 0.0


def autocorrelation(x):
    n = len(x)
    size = 1 << (2 * n - 1).bit_length()
    spectrum = np.fft.fft(x, size)
    power = spectrum.real ** 2 + spectrum.imag ** 2
    r = np.fft.ifft(power).real * size
    k = np.arange(n // 2)
    return r[:n // 2] / (size * (n - k))


def beat_period(x, dt, carrier):
    if not modulation_depth(x, dt, carrier) > MIN_MODULATION:
        return None
    env = trimmed(band_envelope(x, dt, 0.75 * carrier, 1.25 * carrier))
    r = autocorrelation(env - sum(env) / max(len(env), 1))
    negative = np.flatnonzero(r < 0.0)
    if len(negative) == 0:
        return None
    first_zero = negative[0]
    best = max(0.0, float(np.max(r[first_zero:])))
    for k in range(first_zero + 1, max(len(r) - 1, 0)):
        if r[k] >= 0.5 * best and r[k] >= r[k - 1] and r[k] >= r[k + 1]:
            return k * dt
    return None


def dominant_frequency(x, dt):
    n = len(x)
    if n < 8:
        return None
    x = np.asarray(x, dtype=float)
    i = np.arange(n)
    hann = 0.5 - 0.5 * np.cos(2 * math.pi * i / (n - 1))
    spectrum = np.fft.fft((x - sum(x) / n) * hann)[:n // 2]
    power = np.maximum(spectrum.real ** 2 + spectrum.imag ** 2, sys.float_info.min)
    peaks = []
    for k in range(1, len(power) - 1):
        if power[k] > power[k - 1] and power[k] >= power[k + 1]:
            a, b, c = math.log(power[k - 1]), math.log(power[k]), math.log(power[k + 1])
            shift = 0.5 * (a - c) / (a - 2.0 * b + c)
            peaks.append(((k + shift) / (n * dt), power[k]))
    return max(peaks, key=lambda p: p[1])[0] if peaks else None


def rotor_margin(frequencies, rotor_f, blades):
    if not rotor_f > 0.0:
        return None
    best = None
    for n, f in enumerate(frequencies, start=1):
        for k, name in ((1.0, "1/rev"), (float(blades), "N/rev"), (2.0 * blades, "2N/rev")):
            order = k * rotor_f
            margin = (f - order) / order
            if best is None or abs(margin) < abs(best[0]):
                best = (margin, n, name)
    return best


def damage(series):
    import rainflow
    e, total = SN["youngs"], 0.0
    for rng, mean, count, _, _ in rainflow.extract_cycles(series):
        amplitude, mean = 0.5 * (e * rng), e * mean
        s_ar = math.inf if mean >= SN["ultimate"] else amplitude / (1.0 - mean / SN["ultimate"])
        cycles = 0.5 * (s_ar / SN["coefficient"]) ** (1.0 / SN["exponent"]) if s_ar > 0 else math.inf
        total += count / cycles if cycles > 0 else math.inf  # a mean past sigma_u fails at once
    return total


# ---- one case through the FMU, as tailboom's master runs it ----

_FMU = {}  # per worker process: sha256 or path -> (unzipped dir, model description, library)


def open_fmu(fmu):
    """`fmu` is a path on a shared file system, or the FMU's bytes."""
    import ctypes
    from fmpy import extract, platform, read_model_description, sharedLibraryExtension
    key = fmu if isinstance(fmu, str) else hashlib.sha256(fmu).hexdigest()
    if key not in _FMU:
        path = fmu
        if not isinstance(fmu, str):
            path = os.path.join(tempfile.mkdtemp(prefix="tailboom-dask-"), "TailBoom.fmu")
            with open(path, "wb") as f:
                f.write(fmu)
        unzipped, md = extract(path), read_model_description(path)
        # Held open: fmpy unloads the library with each instance, and loading
        # it again costs more than a 2 s case.
        library = ctypes.CDLL(os.path.join(unzipped, "binaries", platform,
                                           md.coSimulation.modelIdentifier + sharedLibraryExtension))
        _FMU[key] = (unzipped, md, library)
    return _FMU[key][:2]


def typed(var, text):
    if var.type == "Real":
        return float(text)
    if var.type in ("Integer", "Enumeration"):
        return int(text)
    if var.type == "Boolean":
        if str(text).lower() in ("true", "1"):
            return True
        if str(text).lower() in ("false", "0"):
            return False
        raise ValueError(f"{text!r} is not a boolean (true, false, 1, 0)")
    return str(text)


def set_value(slave, var, value):
    setter = {"Real": slave.setReal, "Integer": slave.setInteger, "Enumeration": slave.setInteger,
              "Boolean": slave.setBoolean, "String": slave.setString}[var.type]
    setter([var.valueReference], [value])


_LOG = {"messages": [], "callbacks": None}


def callbacks():
    """FMI callbacks whose logger keeps the FMU's warnings and errors for the case's error field."""
    from ctypes import byref
    from fmpy.fmi2 import defaultCallbacks, fmi2CallbackFunctions, fmi2CallbackLoggerTYPE
    if _LOG["callbacks"] is None:
        def keep(env, name, status, category, message):
            if status >= 1:  # fmi2Warning and worse, as tailboom keeps them
                _LOG["messages"].append(message.decode("utf-8", "replace"))
        cb = fmi2CallbackFunctions()
        _LOG["logger"] = cb.logger = fmi2CallbackLoggerTYPE(keep)  # referenced: ctypes does not keep it alive
        cb.allocateMemory, cb.freeMemory = defaultCallbacks.allocateMemory, defaultCallbacks.freeMemory
        try:  # fmpy's C proxy formats the message's printf arguments first
            from fmpy.logging import addLoggerProxy
            addLoggerProxy(byref(cb))
        except Exception:  # then the raw format string it is
            pass
        _LOG["callbacks"] = cb
    return _LOG["callbacks"]


def simulate(unzipped, md, params, duration, step):
    """(time span, tip.w, root.strain, f[1..n], rotor.f, rotor.N) of one case."""
    from fmpy.fmi2 import FMU2Slave
    vars_ = {v.name: v for v in md.modelVariables}
    slave = FMU2Slave(guid=md.guid, unzipDirectory=unzipped,
                      modelIdentifier=md.coSimulation.modelIdentifier, instanceName="dask-sweep")
    _LOG["messages"].clear()
    slave.instantiate(callbacks=callbacks())
    try:
        slave.setupExperiment(startTime=0.0)
        settings = dict(BASE, **{n: vars_[n].start for n in BASE_FROM_FMU})
        for name in ["gamma", "q_inf", "S_F", "zeta", "rotor.f", "paperRoots", "rotor.enabled", "nModes"]:
            set_value(slave, vars_[name], typed(vars_[name], settings[name]))
        for name, text in params:
            set_value(slave, vars_[name], typed(vars_[name], text))
        slave.enterInitializationMode()
        slave.exitInitializationMode()
        n_modes = slave.getInteger([vars_["nModes"].valueReference])[0]
        rotor_f = slave.getReal([vars_["rotor.f"].valueReference])[0]
        blades = slave.getInteger([vars_["rotor.N"].valueReference])[0]
        freqs = slave.getReal([vars_[f"f[{n}]"].valueReference for n in range(1, n_modes + 1)])
        out = [vars_["tip.w"].valueReference, vars_["root.strain"].valueReference]
        steps = max(int(math.floor(duration / step + 0.5)), 1)
        tip, strain = [], []
        w, e = slave.getReal(out)
        tip.append(w), strain.append(e)
        for k in range(steps):
            slave.doStep(currentCommunicationPoint=k * step, communicationStepSize=step)
            w, e = slave.getReal(out)
            tip.append(w), strain.append(e)
        slave.terminate()
        return steps * step, tip, strain, list(freqs), rotor_f, blades
    finally:
        slave.freeInstance()


def fmt(v):
    return "" if v is None else repr(float(v)) if isinstance(v, float) else str(v)


def run_case(unzipped, md, columns, row, duration, step):
    """The sweep.csv fields of one case: its metrics and error."""
    params = [(n, v) for n, v in zip(columns, row) if v != ""]
    try:
        span, tip, strain, freqs, rotor_f, blades = simulate(unzipped, md, params, duration, step)
    except Exception as e:  # a refused case is a row with its reason
        said = "; ".join(_LOG["messages"])
        reason = f"TailBoom.fmu: {said}: {e}" if said else f"{type(e).__name__}: {e}"
        return [""] * len(METRICS) + [reason.replace("\n", " ")]
    margin = rotor_margin(freqs, rotor_f, blades)
    dph = damage(strain) * 3600.0 / span
    values = [max(abs(v) for v in tip), max(abs(v) for v in strain),
              beat_period(tip, step, freqs[1]) if len(freqs) > 1 else None,
              dominant_frequency(tip, step),
              margin and margin[0], margin and margin[1], margin and margin[2],
              dph, 1.0 / dph if dph else math.inf]
    return [fmt(v) for v in values] + [""]


def run_chunk(fmu, columns, rows, duration, step):
    unzipped, md = open_fmu(fmu)
    return [row + run_case(unzipped, md, columns, row, duration, step) for row in rows]


# ---- the sweep ----

def read_cases(path):
    with open(path, newline="") as f:
        reader = csv.reader(f)
        columns = [c.strip() for c in next(reader)]
        return columns, [[v.strip() for v in r] for r in reader if r]


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("cases", help="CSV: FMU parameter names as headers, one case per row")
    p.add_argument("--fmu", default=str(ROOT / "target/fmu/TailBoom.fmu"))
    p.add_argument("--out", default="out")
    p.add_argument("--duration", type=float, default=10.0, help="simulated time [s]")
    p.add_argument("--step", type=float, default=None, help="communication step [s] (default 1 deg of azimuth)")
    p.add_argument("--scheduler", help="address of a running scheduler, e.g. tcp://host:8786")
    p.add_argument("--workers", type=int, default=2, help="LocalCluster worker processes")
    p.add_argument("--chunk", type=int, default=10, help="cases per task")
    p.add_argument("--shared-fmu", action="store_true", help="workers open --fmu at its path")
    a = p.parse_args(argv)

    from dask.distributed import Client, LocalCluster
    from fmpy import read_model_description
    # Workers import this module by name (its cache of the unzipped FMU lives there).
    sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
    import dask_sweep
    columns, rows = read_cases(a.cases)
    variables = read_model_description(a.fmu).modelVariables
    rotor_f = float(next(v for v in variables if v.name == "rotor.f").start)
    step = a.step if a.step is not None else 1.0 / (360.0 * rotor_f)  # the CLI's default step

    cluster = None if a.scheduler else LocalCluster(n_workers=a.workers, threads_per_worker=1,
                                                    processes=True, dashboard_address=None)
    client = Client(a.scheduler or cluster)
    try:
        if a.scheduler:
            client.upload_file(__file__)  # the workers import this module by name
        fmu = os.path.abspath(a.fmu) if a.shared_fmu else client.scatter(
            pathlib.Path(a.fmu).read_bytes(), broadcast=True)
        chunks = [rows[i:i + a.chunk] for i in range(0, len(rows), a.chunk)]
        started = time.perf_counter()
        futures = client.map(dask_sweep.run_chunk, [fmu] * len(chunks), [columns] * len(chunks), chunks,
                             [a.duration] * len(chunks), [step] * len(chunks), pure=False)
        results = [row for chunk in client.gather(futures) for row in chunk]
        wall = time.perf_counter() - started
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
    out = pathlib.Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    with open(out / "sweep.csv", "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(columns + METRICS + ["error"])
        w.writerows(results)
    failed = sum(1 for r in results if r[-1])
    print(f"{len(rows)} cases ({failed} failed) in {wall:.2f} s: {len(rows) / wall:.1f} cases/s")
    print(f"wrote {out / 'sweep.csv'}")


if __name__ == "__main__":
    main()
