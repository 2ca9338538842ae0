#!/usr/bin/env bash
# Sweep throughput: CASES (default 4,000) variant-3 cases of 2 s at 1 degree of azimuth (step
# 1/(360*6.023) s), distinct by their damping zeta = k*1e-6.
#   1. `tailboom sweep --jobs 2`;
#   2. examples/python/dask_sweep.py against a scheduler and two workers (`dask scheduler`,
#      `dask worker --nthreads 1`, tcp on 127.0.0.1) already running: the same binary and FMU, shipped
#      by the client, run each chunk;
# interleaved REPEAT times (default 5: this VM's speed drifts, so compare medians); then
#   3. the Dask path on a LocalCluster of 2 workers, once, with its start-up.
# Every Dask sweep.csv is checked to equal the native one byte for byte. Run it on an otherwise idle
# machine; NO_BUILD=1 measures the binaries already built.
set -euo pipefail
cd "$(dirname "$0")/.."
if [ -z "${NO_BUILD:-}" ]; then
  [ -f target/fmu/TailBoom.fmu ] || cargo run --release -p fmu-build  # repack to measure the current tree
  cargo build --release -p tailboom-cli
fi
py=.venv/bin/python
cases=${CASES:-4000}
work=$(mktemp -d)
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill -- -"$p" 2>/dev/null || true; done
  rm -rf "$work"
}
trap cleanup EXIT
python3 -c "print('zeta'); [print(k * 1e-6) for k in range($cases)]" >"$work/cases.csv"

start() {  # start NAME CMD...: in its own process group, so that cleanup ends it and what it started
  # (job control, not setsid: a new session is a new autogroup, which the kernel would give its own
  # share of a busy machine, and the Dask processes would outrun the native sweep unfairly)
  set -m
  "${@:2}" >"$work/$1.log" 2>&1 &
  pids+=($!)
  set +m
}
start scheduler .venv/bin/dask scheduler --host 127.0.0.1 --port 0 --no-dashboard --scheduler-file "$work/scheduler.json"
for _ in $(seq 100); do [ -s "$work/scheduler.json" ] && break; sleep 0.1; done
sleep 0.2
address=$($py -c "import json, sys; print(json.load(open(sys.argv[1]))['address'])" "$work/scheduler.json")
for k in 1 2; do
  start "worker$k" .venv/bin/dask worker "$address" --host 127.0.0.1 --nthreads 1 --no-dashboard \
    --local-directory "$work/w$k"
done
$py -c "from distributed import Client; Client('$address', timeout=60).wait_for_workers(2, timeout=60)"

native() {
  rm -rf "$work/native"
  target/release/tailboom sweep --cases "$work/cases.csv" --duration 2 --jobs 2 --out "$work/native" | grep -v wrote
}
on_dask() {  # on_dask DIR OPTIONS...: one fresh Dask sweep, timed end to end, checked against the native rows
  local dir=$work/$1 t0
  rm -rf "$dir"
  t0=$(date +%s.%N)
  $py examples/python/dask_sweep.py --cases "$work/cases.csv" --duration 2 --quiet --out "$dir" "${@:2}" | grep -v wrote
  $py -c "print(f'end to end (python start to sweep.csv): {$cases / ($(date +%s.%N) - $t0):.1f} cases/s')"
  cmp -s "$dir/sweep.csv" "$work/native/sweep.csv" || { echo "bench: $dir/sweep.csv differs from the native one"; exit 1; }
}

echo "== load average before: $(cut -d' ' -f1-3 /proc/loadavg) (on $(nproc) cores: above 0.3 or so, others share this machine)"
native >/dev/null
echo "== warm-up: the first sweep ships the binary and the FMU to the workers"
on_dask warm --scheduler "$address"
for k in $(seq "${REPEAT:-5}"); do
  echo "== run $k: tailboom sweep --jobs 2"; native
  echo "== run $k: Dask, scheduler and 2 workers from the dask CLI"; on_dask cluster --scheduler "$address"
done | tee "$work/runs.txt"
echo "== Dask LocalCluster, 2 workers (start-up included end to end, and printed apart)"
on_dask local --workers 2 | tee "$work/local.txt"
python3 - "$work/runs.txt" "$work/local.txt" <<'PY'
import re, statistics, sys
text, local = open(sys.argv[1]).read(), open(sys.argv[2]).read()
natives = [float(m[1]) for m in re.finditer(r"on 2 threads: ([\d.]+) cases/s", text)]
sweeps = [float(m[1]) for m in re.finditer(r"on the cluster: ([\d.]+) cases/s", text)]
e2es = [float(m[1]) for m in re.finditer(r"end to end .*: ([\d.]+) cases/s", text)]
native, sweep, e2e = map(statistics.median, (natives, sweeps, e2es))
# each Dask run against the native run just before it: the drift of this VM cancels
paired = statistics.median(d / n for d, n in zip(sweeps, natives))
paired_e2e = statistics.median(d / n for d, n in zip(e2es, natives))
lsweep = float(re.search(r"on the cluster: ([\d.]+) cases/s", local)[1])
lstart = float(re.search(r"([\d.]+) s to start or reach the cluster", local)[1])
le2e = float(re.search(r"end to end .*: ([\d.]+) cases/s", local)[1])
print(f"== median: tailboom sweep --jobs 2 {native:.0f} cases/s; Dask CLI cluster {sweep:.0f} cases/s "
      f"(x{sweep / native:.2f}), end to end {e2e:.0f} cases/s (x{e2e / native:.2f}); "
      f"LocalCluster {lsweep:.0f} cases/s (x{lsweep / native:.2f}), {lstart:.1f} s start-up, "
      f"end to end {le2e:.0f} cases/s (x{le2e / native:.2f})")
print(f"== median of the paired ratios (each Dask run / the native run before it): sweep x{paired:.2f}, "
      f"end to end x{paired_e2e:.2f}; native runs from {min(natives):.0f} to {max(natives):.0f} cases/s")
PY
echo "== load average after: $(cut -d' ' -f1-3 /proc/loadavg)"
