#!/usr/bin/env bash
# Installs what gsx needs to build and test, from Debian 12's packages. Safe to run again.
# Usage: scripts/install-deps.sh [--peers | --fuzz]   (--peers adds the tools benchmarks compare
# against; --fuzz adds clang with libFuzzer and its OpenMP for scripts/fuzz.sh)
set -euo pipefail
packages=(build-essential cmake g++ clang-format pkg-config
  libeigen3-dev nlohmann-json3-dev libsqlite3-dev sqlite3 libboost-graph-dev
  libspdlog-dev libfmt-dev libcli11-dev libgtest-dev libgmock-dev libbenchmark-dev
  libcairo2-dev python3 python3-pandas python3-vtk9)
if [[ "${1:-}" == "--peers" ]]; then
  packages+=(liggghts python3-networkx python3-igraph)
elif [[ "${1:-}" == "--fuzz" ]]; then
  packages+=(clang libclang-rt-14-dev libomp-14-dev)
fi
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
