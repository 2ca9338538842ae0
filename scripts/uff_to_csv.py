#!/usr/bin/env python3
"""A shake test's UFF file as the CSV that `tailboom modes --file --test` reads.

    .venv/bin/python scripts/uff_to_csv.py IN.uff OUT.csv [--scale 0.001]

Reads, through pyuff, the node coordinates (dataset 15, or 2411) and the mode
shapes (dataset 55, one record per mode), and writes one row per mode:
mode, frequency_hz, damping, then w@x (from r3, z), v@x (from r2, y) and, when
the records carry rotations, phi@x (from r4, about x) for each node, x being
the node's x coordinate; a column that is 0 in every mode is left out (UFF
writes 0 for what was not measured). The coordinates must be in the boom frame (x along
the axis from the root, y lateral, z up) and in m; --scale multiplies the
coordinates and the translations (0.001 for a file in mm), not the rotations.
Bad input: exit code 2 and one line on stderr naming the file and what is
wrong. docs/modes-file.md, "A shake test", has the rules.
"""
import argparse
import csv
import math
import sys

import numpy as np

NODE_SETS = (15, 2411)
MODE_SET = 55
# dataset 55's analysis types that are modes: normal (real shapes), and
# complex eigenvalue of first and second order
NORMAL, COMPLEX = 2, (3, 7)


class BadInput(Exception):
    """What is wrong with the input, as the one line the user sees."""


def read_sets(path):
    """The file's datasets that this needs: (nodes, mode records)."""
    import pyuff

    try:
        uff = pyuff.UFF(path)
        if not uff.file_exists():
            raise BadInput(f"{path}: no such file")
        types = list(uff.get_set_types())
    except BadInput:
        raise
    except Exception as e:  # pyuff raises bare Exceptions
        raise BadInput(f"{path}: not a readable UFF file ({e})")
    nodes, records = {}, []
    for k, kind in enumerate(types):
        if kind not in NODE_SETS and kind != MODE_SET:
            continue  # function data (58), units (164), headers (151): not needed here
        try:
            dset = uff.read_sets(k)
        except Exception as e:
            raise BadInput(f"{path}: dataset {kind} (the file's set {k + 1}) cannot be read: {e}")
        if kind in NODE_SETS:
            for n, x in zip(dset["node_nums"], dset["x"]):
                nodes[int(n)] = float(x)
        else:
            records.append((k + 1, dset))
    if not records:
        raise BadInput(f"{path}: no dataset 55 (mode shapes at nodes)")
    return nodes, records


def frequency_and_damping(path, at, dset):
    """(f [Hz], viscous damping ratio) of one mode record."""
    if dset["analysis_type"] == NORMAL:
        f, zeta = float(dset["freq"]), float(dset["modal_damp_vis"])
    else:
        # λ = −ζω + iω√(1 − ζ²) [rad/s]: ω = |λ|, ζ = −Re λ / |λ|
        lam = complex(dset["eig"])
        f = abs(lam) / (2 * math.pi)
        zeta = -lam.real / abs(lam) if lam != 0 else 0.0
    if not (math.isfinite(f) and f > 0):
        raise BadInput(f"{path}: {at}: frequency {f} Hz must be > 0")
    if not (0 <= zeta < 1):
        raise BadInput(f"{path}: {at}: damping ratio {zeta} must be in [0, 1)")
    return f, zeta


def real_shape(responses):
    """A complex shape as a real one: turned so that its largest component is
    real and positive, then its real part (exact for a proportionally damped
    structure, whose complex shapes are real ones times one phase)."""
    values = np.concatenate([np.asarray(r) for r in responses])
    if not np.iscomplexobj(values):
        return [np.asarray(r, dtype=float) for r in responses]
    biggest = values[np.argmax(np.abs(values))]
    turn = np.conj(biggest) / abs(biggest) if biggest != 0 else 1.0
    return [np.real(np.asarray(r) * turn) for r in responses]


def scaled(value, scale):
    """value · scale, rounded to 12 digits when scaled (600 mm is w@0.6, not
    w@0.6000000000000001): more than any UFF field holds."""
    return float(value) if scale == 1.0 else float(f"{float(value) * scale:.12g}")


def mode_row(path, at, dset, scale):
    """(mode number, f, ζ, {node: (w, v, phi or None)}) of one mode record."""
    kind = dset["analysis_type"]
    if kind != NORMAL and kind not in COMPLEX:
        raise BadInput(f"{path}: {at}: analysis type {kind} is not a mode shape (2 normal mode, 3 or 7 complex mode)")
    if dset.get("data_ch") not in (2, 3):
        raise BadInput(f"{path}: {at}: data characteristic {dset.get('data_ch')} is no displacement vector (2 or 3)")
    f, zeta = frequency_and_damping(path, at, dset)
    names = ["r2", "r3"] + (["r4"] if "r4" in dset else [])
    responses = real_shape([dset[n] for n in names])
    nodes = [int(n) for n in dset["node_nums"]]
    phi = responses[2] if len(responses) > 2 else [None] * len(nodes)
    v, w = responses[0], responses[1]
    shape = {n: (scaled(w[k], scale), scaled(v[k], scale), phi[k]) for k, n in enumerate(nodes)}
    return int(dset["mode_n"]), f, zeta, shape


def stations(path, nodes, rows, scale):
    """The measured nodes by x, checked: each has coordinates, one node per x."""
    measured = sorted({n for row in rows for n in row[3]})
    missing = [n for n in measured if n not in nodes]
    if missing:
        raise BadInput(f"{path}: node {missing[0]} has a mode shape and no coordinates (dataset 15 or 2411)")
    by_x = sorted(measured, key=lambda n: (nodes[n], n))
    for a, b in zip(by_x, by_x[1:]):
        if nodes[a] == nodes[b]:
            raise BadInput(f"{path}: nodes {a} and {b} are both at x = {scaled(nodes[a], scale)!r}: one node per station")
    return [(n, scaled(nodes[n], scale)) for n in by_x]


COMPONENTS = ("w", "v", "phi")


def value(row, node, c):
    """One component of one mode at a node: 0 where the record leaves the
    node out (UFF: records of all zeros need not appear)."""
    v = row[3].get(node, (0.0, 0.0, 0.0))[c]
    return 0.0 if v is None else float(v)


def columns(at_x, rows, rotations):
    """(node, x, component) of each shape column: a component that is exactly 0
    in every mode is left out, since UFF writes 0 for what was not measured
    (a one-axis accelerometer's other axes, 6 values per node without gauges
    for the rotations), and a 0 that is not measured would bias the MAC."""
    kept = range(3 if rotations else 2)
    out = [(n, x, c) for n, x in at_x for c in kept if any(value(row, n, c) != 0.0 for row in rows)]
    return out


def convert(uff_path, csv_path, scale):
    nodes, records = read_sets(uff_path)
    rows = [mode_row(uff_path, f"dataset 55 (the file's set {k})", d, scale) for k, d in records]
    seen = {}
    for (number, *_), (k, _) in zip(rows, records):
        if number in seen:
            raise BadInput(f"{uff_path}: mode {number} is in the file's sets {seen[number]} and {k}")
        seen[number] = k
    at_x = stations(uff_path, nodes, rows, scale)
    # a twist that one record has and another lacks is not measured as 0
    has = {k: any(phi is not None for (_, _, phi) in row[3].values()) for row, (k, _) in zip(rows, records)}
    if len(set(has.values())) > 1:
        without = min(k for k, r in has.items() if not r)
        raise BadInput(f"{uff_path}: the file's set {without} has no rotations (r4) and other mode records do")
    shape_columns = columns(at_x, rows, any(has.values()))
    if not shape_columns:
        raise BadInput(f"{uff_path}: every mode shape is 0 at every node in y, z and about x")
    with open(csv_path, "w", newline="") as out:
        writer = csv.writer(out, lineterminator="\n")
        writer.writerow(["mode", "frequency_hz", "damping"] + [f"{COMPONENTS[c]}@{x!r}" for _, x, c in shape_columns])
        for row in sorted(rows, key=lambda r: r[0]):
            fields = [row[0], repr(row[1]), repr(row[2])] + [repr(value(row, n, c)) for n, _, c in shape_columns]
            writer.writerow(fields)
    return len(rows), shape_columns


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("uff", help="the shake test's UFF file (datasets 15 or 2411, and 55)")
    parser.add_argument("csv", help="the CSV to write")
    parser.add_argument("--scale", type=float, default=1.0,
                        help="multiplies coordinates and translations into m (0.001 for mm)")
    args = parser.parse_args(argv)
    try:
        if not (math.isfinite(args.scale) and args.scale > 0):
            raise BadInput(f"--scale {args.scale}: must be > 0")
        modes, shape_columns = convert(args.uff, args.csv, args.scale)
    except BadInput as e:
        print(f"uff_to_csv: {e}", file=sys.stderr)
        return 2
    count = {name: sum(1 for *_, c in shape_columns if COMPONENTS[c] == name) for name in COMPONENTS}
    print(f"wrote {args.csv}: {modes} modes; w at {count['w']} nodes, v at {count['v']}, phi at {count['phi']}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
