#!/usr/bin/env bash
# Configures and builds one preset (default: release), all of it or one target.
# Usage: scripts/build.sh [preset] [target]   (e.g. scripts/build.sh release gsx)
set -euo pipefail
cd "$(dirname "$0")/.."
preset="${1:-release}"
target="${2:-}"
cmake --preset "$preset" >/dev/null
cmake --build --preset "$preset" -j "$(nproc)" ${target:+--target "$target"}
