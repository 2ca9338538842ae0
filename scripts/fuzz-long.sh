#!/usr/bin/env bash
# A long run of the FMI call-sequence fuzzer (tests/fuzz_calls.rs) in
# release: TAILBOOM_FUZZ_CASES sequences (default 1,000,000: about 20
# million fmi2 calls, some 3-4 minutes on one core; CI runs 10,000 in
# debug), seeded by TAILBOOM_FUZZ_SEED (default: the CI seed; pass e.g.
# "$(date +%s)" to explore new sequences; the seed is printed, so a failure
# can be replayed with the same two arguments).
# Usage: scripts/fuzz-long.sh [cases] [seed]
set -euo pipefail
cd "$(dirname "$0")/.."
export TAILBOOM_FUZZ_CASES="${1:-${TAILBOOM_FUZZ_CASES:-1000000}}"
if [ -n "${2:-}" ]; then export TAILBOOM_FUZZ_SEED="$2"; fi
echo "fuzz-long.sh: ${TAILBOOM_FUZZ_CASES} sequences, seed ${TAILBOOM_FUZZ_SEED:-default}"
cargo test --release --test fuzz_calls -- --nocapture
