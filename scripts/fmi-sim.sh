#!/usr/bin/env bash
# Runs TailBoom.fmu in a fourth master, fmi-sim (crates.io, the rust-fmi
# project's simulator), on variant 3 with the built-in rotor load, and checks
# its tip trace against the physics core. Not in CI: building fmi-sim (arrow)
# takes minutes. Usage: scripts/fmi-sim.sh [steps]
set -euo pipefail
cd "$(dirname "$0")/.."
steps="${1:-2000}"
h=$(python3 -c "print(repr(1 / (360 * 6.023)))")

tools="target/tools"
if [ ! -x "$tools/bin/fmi-sim" ]; then
  echo "fmi-sim.sh: installing fmi-sim 0.7.0 into $tools"
  cargo install --quiet --locked --root "$tools" fmi-sim --version 0.7.0
fi
[ -f target/fmu/TailBoom.fmu ] || cargo run --release -p fmu-build
cargo build --release --quiet --example physics_trace

out="target/fmi-sim-variant3.csv"
stop=$(python3 -c "print(repr($steps * $h))")
"$tools/bin/fmi-sim" --model target/fmu/TailBoom.fmu -o "$out" cs \
  --init-values gamma=-0.02914 --init-values paperRoots=true --init-values rotor.enabled=true \
  --step "$h" -n 0 -s 0 -f "$stop"
target/release/examples/physics_trace -0.02914 "$steps" "$h" > target/core-variant3.csv

python3 - "$out" target/core-variant3.csv <<'PY'
import csv, sys

def trace(path):
    """{time in ns: tip.w} from a CSV with 'time' and 'tip.w' columns."""
    with open(path) as f:
        rows = list(csv.reader(f))
    names = [n.strip().strip('"') for n in rows[0]]
    t, w = names.index("time"), names.index("tip.w")
    return {round(float(r[t]) * 1e9): float(r[w]) for r in rows[1:] if r}

sim, core = trace(sys.argv[1]), trace(sys.argv[2])
pairs = [(sim[k], core[k]) for k in sim if k in core]
worst = max(abs(a - b) for a, b in pairs)
peak = max(abs(b) for _, b in pairs)
print(f"fmi-sim vs physics core: {len(pairs)} common points, max |difference| = {worst:.3e} m (peak {peak:.3e} m)")
sys.exit(0 if len(pairs) > 100 and worst <= 1e-12 * peak else 1)
PY
