#!/usr/bin/env bash
# What two cores of this machine allow, beside what gsx gets from them: per round, the 1-thread
# sheared-layer benchmark alone on each core, then two independent copies at once (one per core),
# then the 2-thread benchmark. Two copies share nothing but the machine (caches, memory bandwidth,
# the host's other tenants), so their combined rate bounds any 2-thread speed-up of the same work.
# Usage: bench/dem/core_ceiling.sh [BUILD_DIR] [ROUNDS]   (default build/release, 3 rounds)
# Needs taskset and the consolidated layer that bench/liggghts/run.sh caches in BUILD_DIR (the
# benchmark builds it on its first run otherwise).
set -euo pipefail
cd "$(dirname "$0")/../.."
build="$(realpath "${1:-build/release}")"
rounds="${2:-3}"
bench="$build/bench/dem/dem_layer_bench"
[[ -x "$bench" ]] || { echo "missing $bench (build with GSX_BUILD_BENCH=ON)" >&2; exit 1; }
command -v taskset >/dev/null || { echo "core_ceiling.sh needs taskset (util-linux)" >&2; exit 1; }
export GSX_BENCH_LAYER="$build/bench/dem/layer_bench_7996.ckpt"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

# ns per particle-step of one benchmark run: ns_per_step FILTER [taskset CPU]
ns_per_step() {
  local pin=()
  [[ $# -gt 1 ]] && pin=(taskset -c "$2")
  "${pin[@]}" "$bench" --benchmark_filter="$1" --benchmark_min_time=2 --benchmark_format=json |
    python3 -c 'import json, sys; print(json.load(sys.stdin)["benchmarks"][0]["ns_per_particle_step"])'
}

for _ in $(seq 1 "$rounds"); do
  alone0=$(ns_per_step /1/ 0)
  alone1=$(ns_per_step /1/ 1)
  ns_per_step /1/ 0 > "$work/together0" &
  ns_per_step /1/ 1 > "$work/together1"
  wait
  two_threads=$(ns_per_step /2/)
  echo "$alone0 $alone1 $(cat "$work/together0") $(cat "$work/together1") $two_threads" >> "$work/rows"
done
python3 -c '
import sys
print("ns per particle-step: 1 thread alone on cpu 0, on cpu 1 | two copies at once | 2 threads")
for line in sys.stdin:
    a0, a1, t0, t1, two = map(float, line.split())
    alone = min(a0, a1)
    # The combined rate of the two copies over the rate of the faster core alone.
    ceiling = alone * (1 / t0 + 1 / t1)
    print(f"{a0:6.1f} {a1:6.1f} | {t0:6.1f} {t1:6.1f} | {two:6.1f}   "
          f"ceiling {ceiling:.2f}x, 2 threads {alone / two:.2f}x over the faster core alone")
' < "$work/rows"
