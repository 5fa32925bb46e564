#!/usr/bin/env bash
# Shared set-up for tools/run and tools/test: install missing Debian packages, configure, build.
# Idempotent: a second call only re-runs the incremental build.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
pkgs=(build-essential cmake libcgal-dev libgmp-dev libmpfr-dev libboost-dev libgtest-dev
      libbenchmark-dev nlohmann-json3-dev libeigen3-dev libmuparser-dev libsuitesparse-dev
      clang libclang-rt-14-dev libfuzzer-14-dev)
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "afpack: installing ${missing[*]}" >&2
  sudo_cmd=""; [ "$(id -u)" -eq 0 ] || sudo_cmd="sudo"
  $sudo_cmd apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq "${missing[@]}" >/dev/null
fi
build="$root/build"
if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
else  # 0.3 s; make knows a target added since the last configure only after one
  cmake -S "$root" -B "$build" >/dev/null
fi
jobs="${AFPACK_JOBS:-$(nproc)}"
# AFPACK_SETUP_TARGET (tools/test: afpack_tests) builds one target instead of all.
cmake --build "$build" -j "$jobs" ${AFPACK_SETUP_TARGET:+--target "$AFPACK_SETUP_TARGET"} -- --no-print-directory >&2
