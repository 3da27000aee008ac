#!/usr/bin/env bash
# What `gsx run` costs on a finished workdir, against hashing its files once, side by side in one
# invocation (issue 25): the artifacts hashed with coreutils' sha256sum; `gsx run --verify` (every
# artifact hashed, by libcrypto); `gsx run` (artifacts trusted by their stamps, the default); and,
# given an older gsx, its `gsx run` (which hashed every artifact, before the stamps). Each is run
# twice and the second time printed, so that all read from a warm page cache.
# Usage: bench/resume_cost.sh EXPERIMENT WORKDIR [path/to/gsx] [path/to/older/gsx]
#   The workdir must hold the experiment, finished (nothing left to run).
set -euo pipefail
experiment="$1"
workdir="$2"
gsx="${3:-build/release/pipeline/gsx}"
older="${4:-}"

seconds_of() {
  local start
  for _ in 1 2; do
    start=$(date +%s.%N)
    "$@" >/dev/null 2>&1
  done
  echo "$(date +%s.%N) - $start" | bc
}
hash_all() { find "$workdir/stages" -type f -print0 | xargs -0 -r sha256sum; }

bytes=$(du -sb "$workdir/stages" | cut -f1)
files=$(find "$workdir/stages" -type f | wc -l)
echo "workdir: $workdir, $files files, $((bytes / 1000000)) MB"
once=$(seconds_of hash_all)
printf '%-36s %8.2f s\n' "sha256sum of every file" "$once"
verify=$(seconds_of "$gsx" run "$experiment" --workdir "$workdir" --verify --progress log)
printf '%-36s %8.2f s\n' "gsx run --verify" "$verify"
trusted=$(seconds_of "$gsx" run "$experiment" --workdir "$workdir" --progress log)
printf '%-36s %8.2f s  (%.3f of hashing once)\n' "gsx run" "$trusted" \
  "$(echo "$trusted / $once" | bc -l)"
if [[ -n "$older" ]]; then
  before=$(seconds_of "$older" run "$experiment" --workdir "$workdir" --progress log)
  printf '%-36s %8.2f s\n' "older gsx run ($older)" "$before"
fi
