"""Shared fixtures: the packed FMU and the physics core's reference traces."""
import os
import pathlib
import subprocess

import numpy as np
import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
FMU = ROOT / "target" / "fmu" / "TailBoom.fmu"
H_DEG = 1.0 / (360 * 6.023)  # one degree of rotor azimuth [s]


@pytest.fixture(scope="session")
def fmu():
    assert FMU.exists(), "build it first: cargo run --release -p fmu-build"
    return str(FMU)


@pytest.fixture(scope="session")
def core_trace():
    """physics_trace(gamma, steps, h) -> (time, tip.w) from the Rust physics core."""
    exe = ROOT / "target" / "release" / "examples" / "physics_trace"
    assert exe.exists(), "build it first: cargo build --release --example physics_trace"

    def run(gamma, steps, h):
        out = subprocess.run([str(exe), str(gamma), str(steps), repr(h)], check=True, capture_output=True, text=True)
        data = np.loadtxt(out.stdout.splitlines()[1:], delimiter=",")
        return data[:, 0], data[:, 1]

    return run
