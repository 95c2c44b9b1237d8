#!/usr/bin/env bash
# Installs every Debian package Sinergia needs to build, test and run (as root, or with sudo),
# then configures and builds it in ./build (Release).
set -euo pipefail
cd "$(dirname "$0")/.."

PACKAGES=(
  build-essential cmake ninja-build pkg-config git
  qt6-base-dev qt6-charts-dev libqt6opengl6-dev libgl-dev
  libeigen3-dev libompl-dev libboost-serialization-dev libboost-filesystem-dev libboost-system-dev
  libfcl-dev libassimp-dev libbullet-dev liburdfdom-dev liburdfdom-headers-dev
  libyaml-cpp-dev nlohmann-json3-dev libgtest-dev libgmock-dev libbenchmark-dev
  xvfb xauth libgl1-mesa-dri libglx-mesa0 fonts-dejavu-core
  pybind11-dev python3-dev python3-numpy python3-pytest libcoin-dev
)

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  SUDO=""
  [[ $(id -u) -ne 0 ]] && SUDO="sudo"
  echo "setup: installing ${#missing[@]} Debian packages: ${missing[*]}"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# the Python module and its tests use Debian's interpreter (its numpy and pytest), not one
# that comes first on PATH (pyenv, a virtualenv)
PYTHON_ARGS=()
[[ -x /usr/bin/python3 ]] && PYTHON_ARGS=(-DPython3_EXECUTABLE=/usr/bin/python3)
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release "${PYTHON_ARGS[@]}" ${SINERGIA_CMAKE_ARGS:-}
cmake --build build -j"$(nproc)"
