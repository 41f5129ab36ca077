#!/usr/bin/env bash
# Builds the libFuzzer harnesses of fuzz/ in build-fuzz/ (clang++, AddressSanitizer and
# UndefinedBehaviorSanitizer) and runs each for SECONDS (default 10), one after another.
#   scripts/fuzz.sh [SECONDS] [HARNESS...]      e.g. scripts/fuzz.sh 600, scripts/fuzz.sh 60 csv
# Each harness starts from a copy of its seeds (fuzz/corpus/<name>/) in build-fuzz/corpus/<name>/,
# which keeps what the run found interesting for the next run; a crash, hang (> 10 s on one input),
# leak or sanitizer report is saved under build-fuzz/findings/<name>/ and fails the script.
# Environment: JOBS (build parallelism, default 2), FUZZ_FLAGS (extra libFuzzer flags).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-10}"
shift || true
if ! [[ "$seconds" =~ ^[0-9]+$ ]] || [ "$seconds" -lt 1 ]; then
  echo "usage: scripts/fuzz.sh [SECONDS] [HARNESS...]" >&2
  exit 2
fi

launcher=()
if command -v ccache >/dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
cmake -S . -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DJOINTLOAD_FUZZ=ON -DJOINTLOAD_BUILD_TESTS=OFF -DJOINTLOAD_BUILD_BENCH=OFF "${launcher[@]}" \
  >/dev/null
cmake --build build-fuzz -j"${JOBS:-2}" --target fuzz_all

if [ "$#" -gt 0 ]; then
  harnesses=("$@")
else
  harnesses=()
  for source in fuzz/*.cpp; do harnesses+=("$(basename "$source" .cpp)"); done
fi

failed=()
for name in "${harnesses[@]}"; do
  corpus="build-fuzz/corpus/$name"
  findings="build-fuzz/findings/$name"
  mkdir -p "$corpus" "$findings"
  cp -n fuzz/corpus/"$name"/* "$corpus"/ 2>/dev/null || true
  echo "== fuzz_$name: ${seconds} s"
  # shellcheck disable=SC2086  # FUZZ_FLAGS is a list of flags
  if ! build-fuzz/fuzz/fuzz_"$name" "$corpus" -max_total_time="$seconds" -timeout=10 \
      -rss_limit_mb=2048 -max_len=16384 -print_final_stats=1 -artifact_prefix="$findings/" \
      ${FUZZ_FLAGS:-} 2>"build-fuzz/fuzz_$name.log"; then
    failed+=("$name")
    tail -n 40 "build-fuzz/fuzz_$name.log" >&2
  fi
  grep -E "^stat::number_of_executed_units|^#[0-9]+.*DONE" "build-fuzz/fuzz_$name.log" | tail -n 2 || true
done

if [ "${#failed[@]}" -gt 0 ]; then
  echo "fuzz.sh: findings in: ${failed[*]} (inputs under build-fuzz/findings/)" >&2
  exit 1
fi
echo "fuzz.sh: ${#harnesses[@]} harnesses ran clean for ${seconds} s each"
