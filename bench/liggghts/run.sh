#!/usr/bin/env bash
# gsx beside LIGGGHTS on the same sheared layer (7996 grains of 90-150 um + two plates, Y = 65 GPa,
# dt = 15 ns, skin 20 um, 500 kPa), in one run: prints both times per particle-step and ratios.
# Usage: bench/liggghts/run.sh [BUILD_DIR] [STEPS] [ROUNDS]
#   (default build/release, 2000 LIGGGHTS steps, 3 rounds)
# The machine is shared and noisy: each round runs LIGGGHTS, then gsx at 1 and 2 threads, and the
# ratios are of each engine's best round (the least disturbed), with every round printed too.
# The serial runs (LIGGGHTS, gsx at 1 thread) are pinned to the same core: the cores of a
# shared virtual machine can differ in speed by a quarter.
# Installs Debian's liggghts if it is missing. The consolidated layer is cached in BUILD_DIR.
set -euo pipefail
cd "$(dirname "$0")/../.."
build="$(realpath "${1:-build/release}")"
steps="${2:-2000}"
rounds="${3:-3}"
if ! command -v liggghts >/dev/null; then
  sudo=""; [[ $(id -u) -ne 0 ]] && sudo="sudo"
  export DEBIAN_FRONTEND=noninteractive
  $sudo apt-get update -qq
  $sudo apt-get install -y -qq --no-install-recommends liggghts
fi
for tool in dem_layer_bench dem_layer_to_liggghts; do
  [[ -x "$build/bench/dem/$tool" ]] || { echo "missing $build/bench/dem/$tool (build with GSX_BUILD_BENCH=ON)" >&2; exit 1; }
done
work="$build/bench/liggghts_run"
mkdir -p "$work"
export GSX_BENCH_LAYER="$build/bench/dem/layer_bench_7996.ckpt"
"$build/bench/dem/dem_layer_to_liggghts" "$work/layer.data" "$work/layer.vars"

pin=""
command -v taskset >/dev/null && pin="taskset -c 0"
# Per round: LIGGGHTS, one process (serial), then gsx at 1 and 2 threads, back to back.
for round in $(seq 1 "$rounds"); do
  (cd "$work" && $pin liggghts -in "$OLDPWD/bench/liggghts/sheared_layer.in" -log none -echo none \
    -var data layer.data -var vars layer.vars -var steps "$steps" > "liggghts.$round.out")
  $pin "$build/bench/dem/dem_layer_bench" --benchmark_filter='/1/' --benchmark_format=json \
    > "$work/gsx.$round.1.json"
  "$build/bench/dem/dem_layer_bench" --benchmark_filter='/2/' --benchmark_format=json \
    > "$work/gsx.$round.2.json"
done

python3 - "$work" "$rounds" <<'PY'
import json, re, sys
work, rounds = sys.argv[1], int(sys.argv[2])
liggghts, gsx = [], {}
for r in range(1, rounds + 1):
    text = open(f"{work}/liggghts.{r}.out").read()
    m = re.search(r"Loop time of ([0-9.eE+-]+) on (\d+) procs for (\d+) steps with (\d+) atoms", text)
    if not m:
        sys.exit(f"no 'Loop time' line in LIGGGHTS output {work}/liggghts.{r}.out")
    seconds, procs, steps, atoms = float(m[1]), int(m[2]), int(m[3]), int(m[4])
    liggghts.append(seconds / (steps * atoms) * 1e9)
    for threads in (1, 2):
        for b in json.load(open(f"{work}/gsx.{r}.{threads}.json"))["benchmarks"]:
            gsx.setdefault(int(b["threads"]), []).append(b)
rounds_text = lambda values: " ".join(f"{v:.1f}" for v in values)
best = min(liggghts)
print(f"LIGGGHTS  {procs} proc:   {best:7.1f} ns per particle-step ({atoms} atoms, {steps} steps;"
      f" rounds: {rounds_text(liggghts)})")
gsx_best = {}
for t in sorted(gsx):
    ns = [b["ns_per_particle_step"] for b in gsx[t]]
    gsx_best[t] = min(ns)
    b = gsx[t][0]
    print(f"gsx       {t} thread{'s' if t > 1 else ' '}: {gsx_best[t]:7.1f} ns per particle-step"
          f" ({int(b['particles'])} particles, {b['bytes_per_particle']:.0f} bytes/particle;"
          f" rounds: {rounds_text(ns)})")
print(f"LIGGGHTS serial / gsx 1 thread:  {best / gsx_best[1]:.2f}x   (goal >= 2)")
if 2 in gsx_best:
    print(f"gsx 1 thread / gsx 2 threads:    {gsx_best[1] / gsx_best[2]:.2f}x   (goal >= 1.8)")
PY
