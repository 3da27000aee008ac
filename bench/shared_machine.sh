#!/usr/bin/env bash
# The quickstart on a quiet machine and beside one busy process (a CPU-bound shell loop, as a
# colleague's job on a shared login node), one after the other in one invocation: prints both
# wall times and their ratio (issue 15 asks for at most 2.5 on 2 cores; without the engine's
# TeamSizeGovernor it was 3.7-4.1), and checks that both runs stored the same results.
# Usage: bench/shared_machine.sh [path/to/gsx]   (default: build/release/pipeline/gsx)
set -euo pipefail
cd "$(dirname "$0")/.."
gsx="${1:-build/release/pipeline/gsx}"
work="$(mktemp -d)"
busy=""
trap '[[ -n "$busy" ]] && kill "$busy" 2>/dev/null; rm -rf "$work"' EXIT

seconds_of_run() {
  local start
  start=$(date +%s.%N)
  "$gsx" run --workdir "$work/$1" --progress log >"$work/$1.log" 2>&1
  echo "$(date +%s.%N) - $start" | bc
}
results_of() {
  for table in time_series network_measures slip_events; do
    sqlite3 "$work/$1/gsx.sqlite" "SELECT * FROM $table ORDER BY 1, 2"
  done | sha256sum | cut -c1-16
}

quiet=$(seconds_of_run quiet)
(while :; do :; done) &
busy=$!
loaded=$(seconds_of_run loaded)
kill "$busy"
wait "$busy" 2>/dev/null || true
busy=""
printf 'quickstart quiet: %.1f s, beside a busy process: %.1f s, ratio %.2f\n' \
  "$quiet" "$loaded" "$(echo "$loaded / $quiet" | bc -l)"
if [[ "$(results_of quiet)" == "$(results_of loaded)" ]]; then
  echo "results: identical"
else
  echo "results: DIFFER" >&2
  exit 1
fi
