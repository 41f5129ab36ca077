#!/usr/bin/env bash
# Installs the Debian packages jointload needs, only those missing; prints nothing when none is.
set -euo pipefail
packages=(build-essential cmake pkg-config git
          libeigen3-dev libceres-dev libyaml-cpp-dev libcli11-dev libboost-math-dev
          libgtest-dev libbenchmark-dev libplplot-dev plplot-driver-cairo nettle-dev libfcl-dev
          libsimbody-dev libpng-dev)  # test-only: libsimbody-dev, the independent engine of
          # tests/dynamics; libpng-dev, the figure tests read the PNGs they render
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
