#!/usr/bin/env bash
# Configures build-san/, the one sanitizer tree of scripts/sanitize.sh and scripts/fuzz.sh: clang++
# with AddressSanitizer + UndefinedBehaviorSanitizer (-DJOINTLOAD_SANITIZE=ON, -O1 -g1) and the
# libFuzzer coverage instrumentation (-DJOINTLOAD_FUZZ=ON), so the same object files serve the test
# suite and the fuzz harnesses (one build in CI, not two). Installs clang if missing.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh --sanitizers
launcher=()
if command -v ccache >/dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
cmake -S . -B build-san -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1" -DJOINTLOAD_SANITIZE=ON -DJOINTLOAD_FUZZ=ON \
  -DJOINTLOAD_BUILD_BENCH=OFF "${launcher[@]}" >/dev/null
