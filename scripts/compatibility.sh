#!/usr/bin/env bash
# TailBoom's compatibility information in the FMI Cross-Check layout: packs
# the compatibility models (compatibility/*/defaults.json) beside
# TailBoom.fmu, runs each in every importer that runs here (fmpy, libcosim,
# the fmi crate), writes target/compatibility/ and validates it as fmpy
# validates a vendor repository. Fails if a result does not pass.
# --update-references first rewrites compatibility/*/<Model>_ref.csv from
# the model itself (after a deliberate change of the physics).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh --python
defaults=()
for file in compatibility/*/defaults.json; do defaults+=(--defaults "$file"); done
cargo run --release -p fmu-build -- "${defaults[@]}"
cargo build --release --example cross_check
if [ "${1:-}" = "--update-references" ]; then
  .venv/bin/python scripts/compatibility.py --update-references
fi
.venv/bin/python scripts/compatibility.py target/compatibility
.venv/bin/python -m fmpy.cross_check.validate_vendor_repo target/compatibility
