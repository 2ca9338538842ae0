#!/usr/bin/env bash
# The main job: packs TailBoom.fmu and co-simulates it with the tailboom CLI
# (an FMI 2.0 master) on the paper's default case, variant 3 (γ = −0.02914,
# built-in rotor load, 10 s at 1° of rotor azimuth). Leaves out/simulate.csv
# and out/simulate.png. Any arguments go to `tailboom simulate`
# (e.g. --variant 5, --duration 4, --load loads.csv; --help lists them).
set -euo pipefail
cd "$(dirname "$0")/.."

scripts/setup.sh
cargo run --release -p fmu-build
cargo run --release -p tailboom-cli -- simulate "$@"
