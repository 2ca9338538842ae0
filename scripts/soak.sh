#!/usr/bin/env bash
# Soak test of the physics library: 10^8 undamped steps (examples/soak.rs,
# release) with the relative energy drift reported; fails above 1e-9.
# Usage: scripts/soak.sh [steps] [h]
set -euo pipefail
cd "$(dirname "$0")/.."
cargo run --release --example soak -- "${1:-100000000}" "${2:-1e-4}"
