#!/usr/bin/env bash
# Sweep throughput: 1,000 variant-3 cases of 2 s at 1 degree of azimuth
# (step 1/(360*6.023) s), distinct by their damping zeta = k*1e-5.
# Serial, `tailboom sweep` on 2 threads, fmpy serial and a Dask LocalCluster
# of 2 workers. Each prints its cases/s; the sweeps also print the cost of
# stepping the FMU beside the rest per case. Run it on an idle machine.
set -euo pipefail
cd "$(dirname "$0")/.."
[ -f target/fmu/TailBoom.fmu ] || cargo run --release -p fmu-build  # repack to measure the current tree
cargo build --release -p tailboom-cli
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
python3 -c "print('zeta'); [print(k * 1e-5) for k in range(1000)]" >"$work/cases.csv"

wall() { local t0; t0=$(date +%s.%N); "$@"; python3 -c "print(f'  wall {($(date +%s.%N) - $t0):.2f} s (process start included)')"; }

echo "== tailboom sweep, 1 thread (serial)"
wall target/release/tailboom sweep --cases "$work/cases.csv" --duration 2 --jobs 1 --out "$work/serial" | grep -v wrote
echo "== tailboom sweep, 2 threads"
wall target/release/tailboom sweep --cases "$work/cases.csv" --duration 2 --jobs 2 --out "$work/two" | grep -v wrote
echo "== fmpy, serial in one process (the Dask task code, no Dask)"
wall .venv/bin/python - "$work/cases.csv" <<'PY'
import csv, sys, time
sys.path.insert(0, "examples/python")
import dask_sweep as d
cols, rows = d.read_cases(sys.argv[1])
t0 = time.perf_counter()
d.run_chunk("target/fmu/TailBoom.fmu", cols, rows, 2.0, 1.0 / (360 * 6.023))
dt = time.perf_counter() - t0
print(f"{len(rows)} cases in {dt:.2f} s: {len(rows) / dt:.1f} cases/s")
PY
echo "== Dask LocalCluster, 2 workers"
wall .venv/bin/python examples/python/dask_sweep.py "$work/cases.csv" --duration 2 --workers 2 --chunk 25 \
  --out "$work/dask" | grep -v wrote
