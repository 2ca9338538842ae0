#!/usr/bin/env bash
# Memcheck of a native co-simulation: builds libtailboom.so and the
# examples/memcheck_driver master (release), and runs the driver under
# valgrind. Fails on any memory error and on any definitely or indirectly
# lost block.
set -euo pipefail
cd "$(dirname "$0")/.."

if ! command -v valgrind >/dev/null; then
  echo "valgrind.sh: valgrind is not installed (scripts/setup.sh installs it)" >&2
  exit 1
fi

cargo build --release --lib -p tailboom
cargo build --release --example memcheck_driver

target="${CARGO_TARGET_DIR:-target}"
lib="$target/release/libtailboom.so"
driver="$target/release/examples/memcheck_driver"
log="$(mktemp -t tailboom-valgrind.XXXXXX)"
trap 'rm -f "$log"' EXIT

echo "valgrind.sh: memcheck of $driver on $lib"
status=0
valgrind --error-exitcode=1 --leak-check=full --show-leak-kinds=definite,indirect \
  --errors-for-leak-kinds=definite,indirect --track-origins=yes --keep-debuginfo=yes --num-callers=30 \
  --log-file="$log" "$driver" "$lib" || status=$?

# The verdict lines, then the whole report if it failed.
grep -E "== +(definitely lost|indirectly lost|possibly lost|still reachable):|ERROR SUMMARY|All heap blocks" "$log" \
  | sed 's/^==[0-9]*== */valgrind: /'
if [ "$status" -ne 0 ]; then
  cat "$log" >&2
  echo "valgrind.sh: FAILED (exit $status)" >&2
  exit 1
fi
if ! grep -q "ERROR SUMMARY: 0 errors" "$log"; then
  cat "$log" >&2
  echo "valgrind.sh: FAILED: errors reported" >&2
  exit 1
fi
echo "valgrind.sh: OK"
