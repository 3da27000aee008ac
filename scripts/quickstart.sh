#!/usr/bin/env bash
# README's first command: installs dependencies, builds gsx, runs experiments/quickstart.json
# into runs/quickstart (resumes if it was interrupted: run it again) and says where the database
# and the figures are. Usage: scripts/quickstart.sh   (GSX_WORKDIR=... to choose the workdir)
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh release gsx  # only what the quickstart needs; scripts/test.sh builds the rest
gsx=build/release/pipeline/gsx
workdir="${GSX_WORKDIR:-runs/quickstart}"
"$gsx" run experiments/quickstart.json --workdir "$workdir"
"$gsx" status --workdir "$workdir"
"$gsx" report --workdir "$workdir"
echo
echo "Results database: $workdir/gsx.sqlite"
echo "Figures:          $workdir/figures/index.html (every figure, SVG and PNG, with its SQL)"
echo "Try:"
echo "  $gsx query --workdir $workdir \"SELECT event_index, t_start, mu_drop, b_mean_before, b_mean_peak FROM run_slip_events\""
