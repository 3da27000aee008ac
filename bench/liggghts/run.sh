#!/usr/bin/env bash
# gsx beside LIGGGHTS on the same sheared layer (7996 grains of 90-150 um + two plates, Y = 65 GPa,
# dt = 15 ns, skin 20 um, 500 kPa), in one run: prints both times per particle-step and ratios.
# Usage: bench/liggghts/run.sh [BUILD_DIR] [STEPS]   (default build/release, 2000 LIGGGHTS steps)
# Installs Debian's liggghts if it is missing. The consolidated layer is cached in BUILD_DIR.
set -euo pipefail
cd "$(dirname "$0")/../.."
build="$(realpath "${1:-build/release}")"
steps="${2:-2000}"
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

# LIGGGHTS, one process (serial), then gsx at 1 and 2 threads, back to back.
(cd "$work" && liggghts -in "$OLDPWD/bench/liggghts/sheared_layer.in" -log none -echo none \
  -var data layer.data -var vars layer.vars -var steps "$steps" > liggghts.out)
"$build/bench/dem/dem_layer_bench" --benchmark_format=json > "$work/gsx.json"

python3 - "$work/liggghts.out" "$work/gsx.json" <<'PY'
import json, re, sys
text = open(sys.argv[1]).read()
m = re.search(r"Loop time of ([0-9.eE+-]+) on (\d+) procs for (\d+) steps with (\d+) atoms", text)
if not m:
    sys.exit("no 'Loop time' line in LIGGGHTS output " + sys.argv[1])
seconds, procs, steps, atoms = float(m[1]), int(m[2]), int(m[3]), int(m[4])
liggghts_ns = seconds / (steps * atoms) * 1e9
runs = {int(b["threads"]): b for b in json.load(open(sys.argv[2]))["benchmarks"]}
print(f"LIGGGHTS  {procs} proc:   {liggghts_ns:7.1f} ns per particle-step ({atoms} atoms, {steps} steps)")
for t in sorted(runs):
    b = runs[t]
    print(f"gsx       {t} thread{'s' if t > 1 else ' '}: {b['ns_per_particle_step']:7.1f} ns per particle-step"
          f" ({int(b['particles'])} particles, {b['bytes_per_particle']:.0f} bytes/particle)")
one = runs[1]["ns_per_particle_step"]
print(f"LIGGGHTS serial / gsx 1 thread:  {liggghts_ns / one:.2f}x   (goal >= 2)")
if 2 in runs:
    print(f"gsx 1 thread / gsx 2 threads:    {one / runs[2]['ns_per_particle_step']:.2f}x   (goal >= 1.8)")
PY
