#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Installs, from Debian 12's packages, everything hovcov needs to build, test and render.
# Idempotent: packages already present are left alone. Run as root (or with sudo).
set -euo pipefail
packages=(
  g++ cmake ninja-build ccache pkg-config python3
  libcgal-dev libgmp-dev libmpfr-dev libeigen3-dev libboost-dev libboost-math-dev libtbb-dev
  libyaml-cpp-dev nlohmann-json3-dev libcli11-dev
  libosmesa6-dev libpng-dev libfreetype-dev fonts-dejavu-core
  # figures: Cairo for PDF, FFmpeg's libraries for MP4/GIF animations; rsvg-convert and
  # pdftoppm render the vector figures back to pixels in tests/unit/render
  libcairo2-dev libavcodec-dev libavformat-dev libswscale-dev librsvg2-bin poppler-utils
  libgtest-dev libgmock-dev libbenchmark-dev
  libjemalloc-dev  # hovcov-sim's and hovcov-bench's allocator (cmake/HovcovDependencies.cmake)
  doxygen
  universal-ctags  # scripts/check-function-length.sh (a ctest case)
  time  # /usr/bin/time: peak memory in scripts/partition-vs-build.sh
  # the Python package (python/, tests/python): pybind11, Debian's numpy and the test oracles;
  # python3-build and python3-venv for the wheel and the quick start's virtual environment
  python3-dev python3-venv python3-pip python3-build pybind11-dev python3-pybind11
  python3-numpy python3-pandas python3-distributed python3-pytest python3-scipy python3-shapely
  python3-matplotlib
  # the sanitizer and fuzz stages (scripts/ci-stages.sh): clang with its ASan/UBSan/TSan and
  # libFuzzer runtimes
  clang libclang-rt-14-dev
  # the tsan stage builds Debian's oneTBB source package with TSan (scripts/build-tsan-tbb.sh)
  dpkg-dev
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "install-deps: installing ${missing[*]}" >&2
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq "${missing[@]}" >&2
fi
