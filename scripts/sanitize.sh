#!/usr/bin/env bash
# The test suite built with AddressSanitizer + UndefinedBehaviorSanitizer (clang, build-san/,
# scripts/configure-sanitizers.sh): a sanitizer report aborts the test that caused it, which
# fails, and so does the script.
#   scripts/sanitize.sh all        the whole suite (what .ci/run runs), and the fuzz harnesses
#   scripts/sanitize.sh            the input-boundary libraries' tests only (quicker)
#   scripts/sanitize.sh FOLDER...  the tests of these folders, e.g. scripts/sanitize.sh lowerlimb
# The input boundary (CMakeLists.txt, JOINTLOAD_INPUT_BOUNDARY): common (CSV and YAML readers,
# output paths), kinematics_input (registration tables, .sto/.mot, subjects, fitted kinematics,
# C3D, TRC, coordinate maps), model (model descriptions), forces (parameter checks, meshes), and
# the numerics and kane code they call.
# Environment: JOBS (parallelism, default nproc); ASAN_OPTIONS, UBSAN_OPTIONS replace the defaults.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/configure-sanitizers.sh
jobs="${JOBS:-$(nproc)}"
if [ "$#" -eq 0 ]; then
  cmake --build build-san -j"$jobs" --target input_boundary_tests
  select=(-L "$(cat build-san/input_boundary_labels.txt)")
elif [ "$1" = all ]; then
  cmake --build build-san -j"$jobs"
  select=(-E '^install_consumer$')  # the installed tree is checked by the ordinary build
else
  targets=()
  for folder in "$@"; do targets+=("test_$folder"); done
  [[ " $* " == *" app "* ]] && targets+=(jointload)
  cmake --build build-san -j"$jobs" --target "${targets[@]}"
  select=(-L "^($(IFS='|'; echo "$*"))\$")
fi

# abort_on_error and halt_on_error: a report ends the test process, never a line in a passing test.
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
# System libraries' process-lifetime allocations (fontconfig, libltdl under PLplot): scripts/lsan.supp.
export LSAN_OPTIONS="${LSAN_OPTIONS:-suppressions=$(pwd)/scripts/lsan.supp:print_suppressions=0}"
ctest --test-dir build-san "${select[@]}" -j"$jobs" --output-on-failure
echo "sanitize.sh: ${*:-input boundary}: clean under AddressSanitizer + UBSan"
