#!/usr/bin/env bash
# Installs the Debian packages homotopath needs, only those that are missing.
# Usage: scripts/install-deps.sh [--test]   (--test adds the test-suite tools)
set -euo pipefail

packages=(build-essential cmake pkg-config nlohmann-json3-dev libyaml-cpp-dev libpng-dev
          libcli11-dev libcairo2-dev libgtest-dev libbenchmark-dev)
if [[ "${1:-}" == "--test" ]]; then
  packages+=(python3 clang libclang-rt-dev clang-format
             gcc-arm-none-eabi libnewlib-arm-none-eabi libstdc++-arm-none-eabi-newlib qemu-system-arm
             libompl-dev
             python3-dev python3-numpy pybind11-dev python3-pybind11 python3-pytest
             python3-matplotlib python3-setuptools python3-wheel python3-venv python3-pip
             libmrpt-kinematics-dev
             ros-core-dev libroscpp-dev libnav-msgs-dev libgeometry-msgs-dev libtf2-ros-dev
             python3-rospy python3-nav-msgs python3-geometry-msgs
             emscripten chromium)
fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]} == 0)); then
  echo "install-deps: all packages present"
  exit 0
fi
echo "install-deps: installing ${missing[*]}"
sudo_cmd=()
if [[ $(id -u) -ne 0 ]]; then sudo_cmd=(sudo); fi
"${sudo_cmd[@]}" apt-get update
DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y --no-install-recommends "${missing[@]}"
