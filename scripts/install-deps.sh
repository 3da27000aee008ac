#!/usr/bin/env bash
# Installs what gsx needs to build and test, from Debian 12's packages. Safe to run again.
# Usage: scripts/install-deps.sh [--tests] [--peers] [--fuzz]   (--tests adds what the tests read
# gsx's files with or compare against: Debian's LIGGGHTS, networkx, VTK, pandas; --peers also the
# tools benchmarks compare against; --fuzz clang with libFuzzer and its OpenMP for scripts/fuzz.sh)
set -euo pipefail
packages=(build-essential cmake g++ clang-format pkg-config
  libeigen3-dev nlohmann-json3-dev libsqlite3-dev sqlite3 libboost-graph-dev
  libspdlog-dev libfmt-dev libcli11-dev libgtest-dev libgmock-dev libbenchmark-dev
  libcairo2-dev libssl-dev python3)
tests=(liggghts python3-networkx python3-pandas python3-vtk9)
for option in "$@"; do
  case "$option" in
    --tests) packages+=("${tests[@]}") ;;
    --peers) packages+=("${tests[@]}" python3-igraph) ;;
    --fuzz) packages+=(clang libclang-rt-14-dev libomp-14-dev) ;;
    *) echo "install-deps.sh: unknown option $option" >&2; exit 2 ;;
  esac
done
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  sudo=""; [[ $(id -u) -ne 0 ]] && sudo="sudo"
  export DEBIAN_FRONTEND=noninteractive
  $sudo apt-get update -qq
  $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
