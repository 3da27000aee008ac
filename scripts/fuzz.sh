#!/usr/bin/env bash
# Fuzzes what gsx reads from users with libFuzzer (Debian's clang), under ASan and UBSan: the
# experiment parser, the scene parsers and the contact-file readers, each for a fixed budget,
# from a seed corpus of the project's own files (shipped experiments and scenes, the corpora of bad
# experiments and scenes, fuzz/corpus/). A finding stops the script with the input that caused it
# in build/fuzz/findings/. Usage: scripts/fuzz.sh [seconds per target, default 60] [target ...]
# (targets: experiment scene contacts; default all three, one after the other). New inputs the
# fuzzer finds are kept in build/fuzz/corpus/<target> and reused by the next run.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-60}"
targets=("${@:2}")
((${#targets[@]})) || targets=(experiment scene contacts)
scripts/install-deps.sh --fuzz
scripts/build.sh fuzz

build=build/fuzz
seeds="$build/seeds"
rm -rf "$seeds"
mkdir -p "$seeds"/{experiment,scene,contacts} "$build/findings"
cp experiments/*.json "$seeds/experiment/"
cp experiments/scenes/*.json "$seeds/scene/"
# The corpora of bad input hold the document under a key; the fuzzers read it bare.
python3 - "$seeds" <<'PY'
import json, pathlib, sys
seeds = pathlib.Path(sys.argv[1])
for key, source, target in [("experiment", "tests/unit/pipeline/bad_experiments", "experiment"),
                            ("scene", "tests/integration/bad_scenes", "scene")]:
    for path in sorted(pathlib.Path(source).glob("*.json")):
        document = json.loads(path.read_text())[key]
        (seeds / target / path.name).write_text(json.dumps(document, ensure_ascii=False))
PY
cp fuzz/corpus/contacts/* "$seeds/contacts/"
head -c 4000 tests/fixtures/network/slab_N1999.contacts.csv >"$seeds/contacts/slab_head.csv"

for target in "${targets[@]}"; do
  echo "fuzz: ${target}_fuzzer for ${seconds} s"
  log="$build/${target}_fuzzer.log"
  status=0
  mkdir -p "$build/corpus/$target"
  ASAN_OPTIONS=detect_leaks=0 "$build/fuzz/${target}_fuzzer" "$build/corpus/$target" "$seeds/$target" \
    -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=65536 \
    -artifact_prefix="$build/findings/${target}-" -print_final_stats=1 >"$log" 2>&1 || status=$?
  grep -E "^(Done [0-9]+ runs|stat::number_of_executed_units|stat::new_units_added|stat::peak_rss_mb)" \
    "$log" || true
  if ((status != 0)); then
    grep -E "ERROR|SUMMARY|Test unit written|uncaught exception|what\(\)" "$log" | head -20 >&2 || true
    echo "fuzz: ${target}_fuzzer failed (exit $status); log $log, inputs in $build/findings/" >&2
    exit 1
  fi
done
echo "fuzz: no findings"
