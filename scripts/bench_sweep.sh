#!/usr/bin/env bash
# Sweep throughput: 1,000 variant-3 cases of 2 s at 1 degree of azimuth
# (step 1/(360*6.023) s), distinct by their damping zeta = k*1e-5.
# `tailboom sweep` serial (1 thread) and on 2 threads, interleaved REPEAT
# times (default 5: this VM's speed drifts, so compare medians); then fmpy
# serial and a Dask LocalCluster of 2 workers, once. The sweeps print the
# cost per case of the FMU's set-up and stepping beside the analysis and the
# rest. Run it on an otherwise idle machine; NO_BUILD=1 measures the
# binaries already built.
set -euo pipefail
cd "$(dirname "$0")/.."
if [ -z "${NO_BUILD:-}" ]; then
  [ -f target/fmu/TailBoom.fmu ] || cargo run --release -p fmu-build  # repack to measure the current tree
  cargo build --release -p tailboom-cli
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
python3 -c "print('zeta'); [print(k * 1e-5) for k in range(1000)]" >"$work/cases.csv"

sweep() {  # sweep JOBS: one fresh sweep (a reused --out would resume and skip everything)
  rm -rf "$work/out"
  target/release/tailboom sweep --cases "$work/cases.csv" --duration 2 --jobs "$1" --out "$work/out" | grep -v wrote
}

head -501 "$work/cases.csv" >"$work/half1.csv"
{ echo zeta; tail -n +502 "$work/cases.csv"; } >"$work/half2.csv"
pair() {  # the machine's own 2-core ceiling: two independent serial sweeps of 500 cases at once
  rm -rf "$work/h1" "$work/h2"
  local t0; t0=$(date +%s.%N)
  target/release/tailboom sweep --cases "$work/half1.csv" --duration 2 --jobs 1 --out "$work/h1" >/dev/null &
  target/release/tailboom sweep --cases "$work/half2.csv" --duration 2 --jobs 1 --out "$work/h2" >/dev/null
  wait
  python3 -c "print(f'1000 cases in two processes: {1000 / ($(date +%s.%N) - $t0):.1f} cases/s (pair)')"
}

for k in $(seq "${REPEAT:-5}"); do
  echo "== run $k: tailboom sweep, 1 thread (serial)"; sweep 1
  echo "== run $k: tailboom sweep, 2 threads"; sweep 2
  echo "== run $k: two serial sweeps side by side"; pair
done | tee "$work/rust.txt"
python3 - "$work/rust.txt" <<'PY'
import re, statistics, sys
text = open(sys.argv[1]).read()
rates = {1: [], 2: []}
for m in re.finditer(r"on (\d) threads: ([\d.]+) cases/s", text):
    rates[int(m[1])].append(float(m[2]))
pair = statistics.median(float(m[1]) for m in re.finditer(r"([\d.]+) cases/s \(pair\)", text))
one, two = statistics.median(rates[1]), statistics.median(rates[2])
print(f"== median: serial {one:.0f} cases/s, 2 threads {two:.0f} cases/s (x{two / one:.2f}), "
      f"two serial processes {pair:.0f} cases/s (x{pair / one:.2f})")
PY

echo "== fmpy, serial in one process (the Dask task code, no Dask)"
.venv/bin/python - "$work/cases.csv" <<'PY'
import sys, time
sys.path.insert(0, "examples/python")
import dask_sweep as d
cols, rows = d.read_cases(sys.argv[1])
t0 = time.perf_counter()
d.run_chunk("target/fmu/TailBoom.fmu", cols, rows, 2.0, 1.0 / (360 * 6.023))
dt = time.perf_counter() - t0
print(f"{len(rows)} cases in {dt:.2f} s: {len(rows) / dt:.1f} cases/s")
PY
echo "== Dask LocalCluster, 2 workers (cluster start-up not timed)"
.venv/bin/python examples/python/dask_sweep.py "$work/cases.csv" --duration 2 --workers 2 --chunk 25 \
  --out "$work/dask" | grep -v wrote
