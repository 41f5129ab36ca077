#!/usr/bin/env bash
# Builds the libFuzzer harnesses of fuzz/ in build-san/ (scripts/configure-sanitizers.sh: clang++,
# AddressSanitizer and UndefinedBehaviorSanitizer, the tree scripts/sanitize.sh tests in) and runs
# each for SECONDS (default 10), one after another.
#   scripts/fuzz.sh [SECONDS] [HARNESS...]      e.g. scripts/fuzz.sh 600, scripts/fuzz.sh 60 csv
# Each harness starts from a copy of its seeds (fuzz/corpus/<name>/) in build-san/corpus/<name>/,
# which keeps what the run found interesting for the next run; a crash, hang (> 10 s on one input),
# leak or sanitizer report is saved under build-san/findings/<name>/ and fails the script.
# Environment: JOBS (build parallelism, default nproc), FUZZ_FLAGS (extra libFuzzer flags).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-10}"
shift || true
if ! [[ "$seconds" =~ ^[0-9]+$ ]] || [ "$seconds" -lt 1 ]; then
  echo "usage: scripts/fuzz.sh [SECONDS] [HARNESS...]" >&2
  exit 2
fi

scripts/configure-sanitizers.sh
cmake --build build-san -j"${JOBS:-$(nproc)}" --target fuzz_all

if [ "$#" -gt 0 ]; then
  harnesses=("$@")
else
  harnesses=()
  for source in fuzz/*.cpp; do harnesses+=("$(basename "$source" .cpp)"); done
fi

failed=()
for name in "${harnesses[@]}"; do
  corpus="build-san/corpus/$name"
  findings="build-san/findings/$name"
  mkdir -p "$corpus" "$findings"
  cp -n fuzz/corpus/"$name"/* "$corpus"/ 2>/dev/null || true
  echo "== fuzz_$name: ${seconds} s"
  # shellcheck disable=SC2086  # FUZZ_FLAGS is a list of flags
  if ! build-san/fuzz/fuzz_"$name" "$corpus" -max_total_time="$seconds" -timeout=10 \
      -rss_limit_mb=2048 -max_len=16384 -print_final_stats=1 -artifact_prefix="$findings/" \
      ${FUZZ_FLAGS:-} 2>"build-san/fuzz_$name.log"; then
    failed+=("$name")
    tail -n 40 "build-san/fuzz_$name.log" >&2
  fi
  grep -E "^stat::number_of_executed_units|^#[0-9]+.*DONE" "build-san/fuzz_$name.log" | tail -n 2 || true
done

if [ "${#failed[@]}" -gt 0 ]; then
  echo "fuzz.sh: findings in: ${failed[*]} (inputs under build-san/findings/)" >&2
  exit 1
fi
echo "fuzz.sh: ${#harnesses[@]} harnesses ran clean for ${seconds} s each"
