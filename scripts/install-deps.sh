#!/usr/bin/env bash
# Installs the Debian 12 packages softgl needs to build, test and benchmark.
# As root it runs apt-get; otherwise it prints the exact command and stops (exit 1).
# Only missing packages are installed, so a second run is quick and changes nothing.
set -euo pipefail

packages=(
  # build
  cmake ninja-build g++ pkg-config clang-format
  # fuzzing (make fuzz): clang and its libFuzzer runtime
  clang libclang-rt-14-dev
  # libraries (see README "Libraries")
  libglm-dev libassimp-dev libspng-dev libjpeg-dev libcli11-dev libtbb-dev libhwy-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  # fonts and text for labelled pictures
  libfreetype-dev fonts-dejavu-core
  # reference renderer (Mesa OSMesa) used by differential tests
  libosmesa6-dev mesa-common-dev
  # test data: real model files in many formats
  assimp-testmodels glmark2-data
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed'; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

cmd="apt-get install -y --no-install-recommends ${missing[*]}"
if [ "$(id -u)" -ne 0 ]; then
  echo "softgl: missing Debian packages: ${missing[*]}" >&2
  echo "softgl: run as root:  apt-get update && $cmd" >&2
  exit 1
fi

echo "softgl: installing ${missing[*]}" >&2
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
# shellcheck disable=SC2086
apt-get install -y -qq --no-install-recommends "${missing[@]}"
