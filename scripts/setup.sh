#!/usr/bin/env bash
# Installs what swept needs on Debian 12 (only the packages that are
# missing) and builds it into build/ with warnings as errors. clang-14,
# libfuzzer-14-dev and llvm-14 (llvm-cov, llvm-profdata) are for the fuzz
# targets (scripts/fuzz.sh, docs/fuzzing.md); zsh, fish, man-db and
# bsdextrautils (col) for the tests of the shell completions and the man page;
# python3-dev, python3-numpy and pybind11-dev for the Python module
# (docs/python.md), built for Debian's /usr/bin/python3, python3-pytest for
# its tests and python3-matplotlib for the tutorial's plot;
# libglu1-mesa-dev for the caps (GLU's tessellator), python3-mapbox-earcut as
# the caps tests' independent triangulator; libsisl-dev, libcairo2-dev,
# libocct-foundation-dev and libocct-modeling-data-dev are oracles for the
# tests and benchmarks only (SISL for the oracle tests, cairo for
# swept-flatten-peers, OpenCASCADE for swept-patch-peers), never linked into
# the library or the CLI. nodejs and npm (when there is no node) run the
# interoperability tests (tests/interop/): the npm packages their
# package-lock.json pins are installed into tests/interop/node_modules.
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(g++ cmake make pkg-config clang-format libglm-dev libcli11-dev libtinyobjloader-dev libgtest-dev libbenchmark-dev libhwy-dev
  libegl-dev libegl1-mesa-dev libgl1-mesa-dri libepoxy-dev libglfw3-dev libimgui-dev libstb-dev xvfb xauth
  libtinygltf-dev nlohmann-json3-dev lib3mf-dev libzip-dev
  libfreetype-dev libharfbuzz-dev libfontconfig-dev fonts-dejavu-core fonts-freefont-otf libtinyxml2-dev librsvg2-bin
  python3-dev python3-numpy pybind11-dev python3-pytest python3-matplotlib
  libglu1-mesa-dev libsisl-dev libcairo2-dev libocct-foundation-dev libocct-modeling-data-dev libocct-data-exchange-dev python3-mapbox-earcut clang-14 libfuzzer-14-dev llvm-14 zsh fish man-db bsdextrautils)
command -v node > /dev/null || packages+=(nodejs npm)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  sudo=""
  [ "$(id -u)" -ne 0 ] && sudo=sudo
  echo "setup: installing ${missing[*]}"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# The interoperability tests' loaders and validators, at the lock file's
# versions: installed again whenever the lock file is newer. None of them
# needs an install script, so none is run.
interop=tests/interop
if [ ! -d "$interop/node_modules" ] || [ "$interop/package-lock.json" -nt "$interop/node_modules" ]; then
  echo "setup: installing the npm packages of $interop/package-lock.json"
  npm ci --prefix "$interop" --no-audit --no-fund --ignore-scripts
  touch "$interop/node_modules"
fi

cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DSWEPT_WERROR=ON -DSWEPT_REQUIRE_GL=ON -DSWEPT_REQUIRE_ORACLES=ON \
  -DSWEPT_BUILD_PYTHON=ON -DPython3_EXECUTABLE=/usr/bin/python3 > /dev/null
cmake --build build -j"$(nproc)"
