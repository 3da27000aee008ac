#!/usr/bin/env bash
# README's second command: installs dependencies, builds, runs every test (unit, physics,
# integration). Usage: scripts/test.sh [preset]   (release by default; sanitize for ASan+UBSan)
set -euo pipefail
cd "$(dirname "$0")/.."
preset="${1:-release}"
scripts/install-deps.sh
scripts/build.sh "$preset"
ctest --preset "$preset" -j "$(nproc)"
