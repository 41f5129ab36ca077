#!/usr/bin/env bash
# Installs the Debian packages jointload needs, only those missing; prints nothing when none is.
#   scripts/install-deps.sh               what building and testing need (the quick start)
#   scripts/install-deps.sh --sanitizers  also clang and its runtime libraries (libFuzzer, ASan),
#                                         for scripts/sanitize.sh and scripts/fuzz.sh (CI)
set -euo pipefail
packages=(build-essential cmake pkg-config git
          libeigen3-dev libceres-dev libyaml-cpp-dev libcli11-dev libboost-math-dev
          libgtest-dev libbenchmark-dev libplplot-dev plplot-driver-cairo nettle-dev libfcl-dev
          libsimbody-dev libpng-dev)  # test-only: libsimbody-dev, the independent engine of
          # tests/dynamics; libpng-dev, the figure tests read the PNGs they render
case "${1:-}" in
  "") ;;
  --sanitizers) packages+=(clang libclang-rt-dev) ;;
  *) echo "usage: scripts/install-deps.sh [--sanitizers]" >&2; exit 2 ;;
esac
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0
echo "jointload: installing ${missing[*]}" >&2
SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
