#!/usr/bin/env bash
# Installs what DropLab needs from Debian's packages (only what is missing), then configures and
# builds it in build/ (Release). Safe to run again: it does nothing that is already done.
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(cmake g++ make pkg-config clang libclang-rt-14-dev libeigen3-dev libtomlplusplus-dev libcli11-dev libgtest-dev libbenchmark-dev
  libosmesa6-dev libstb-dev libavcodec-dev libavformat-dev libswscale-dev libavutil-dev
  libimgui-dev libcairo2-dev libglfw3-dev
  pybind11-dev python3-dev python3-numpy python3-matplotlib)
scripts/install-packages.sh "${packages[@]}"

cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$(nproc)"
