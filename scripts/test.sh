#!/usr/bin/env bash
# README's second command: installs dependencies, builds, runs every test (unit, physics,
# integration, and the SLURM executor's against a real one-node cluster on 127.0.0.1, started
# here and stopped after unless one was already up). Needs root for the cluster (Debian 12).
# Usage: scripts/test.sh [preset]   (release by default; sanitize for ASan+UBSan)
set -euo pipefail
cd "$(dirname "$0")/.."
preset="${1:-release}"
scripts/install-deps.sh --tests
echo "== $(date -u +%H:%M:%S) building $preset"
scripts/build.sh "$preset"
if ! scripts/slurm-local.sh status >/dev/null 2>&1; then
  scripts/slurm-local.sh start
  trap 'scripts/slurm-local.sh stop' EXIT
fi
export GSX_REQUIRE_SLURM=1  # the SLURM tests fail instead of skipping without a cluster
export GSX_REQUIRE_LIGGGHTS=1  # and the LIGGGHTS ones without liggghts (installed above)
echo "== $(date -u +%H:%M:%S) testing $preset"
ctest --preset "$preset" -j "$(nproc)"
