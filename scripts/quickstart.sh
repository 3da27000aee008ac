#!/usr/bin/env bash
# README's first command: installs dependencies, builds gsx, runs experiments/quickstart.json
# into runs/quickstart (resumes if it was interrupted) and says where the results are.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh release
workdir="${GSX_WORKDIR:-runs/quickstart}"
build/release/pipeline/gsx run experiments/quickstart.json --workdir "$workdir"
echo
echo "Results database: $workdir/gsx.sqlite   Figures: $workdir/figures/"
echo "Try: build/release/pipeline/gsx query --workdir $workdir \"SELECT * FROM runs\""
