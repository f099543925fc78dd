#!/usr/bin/env bash
# Installs every build and runtime dependency of foresight from Debian 12 packages.
# Called by scripts/main.sh, scripts/test.sh and .ci/run. Does nothing when all are present.
set -euo pipefail
PACKAGES=(
  build-essential cmake ninja-build pkg-config git ca-certificates
  libmujoco-dev libqhull-dev libosmesa6-dev libegl1 libegl-mesa0
  libtorch-dev libopenblas0-pthread
  libeigen3-dev libyaml-cpp-dev libcli11-dev nlohmann-json3-dev libstb-dev
  libhdf5-dev libsentencepiece-dev zlib1g-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  ffmpeg gnuplot-nox
)
missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
if [ ${#missing[@]} -eq 0 ]; then exit 0; fi
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
echo "install_deps: installing ${#missing[@]} Debian packages: ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
echo "install_deps: done"
