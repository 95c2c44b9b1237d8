#!/usr/bin/env bash
# Set-up, build (with warnings as errors), then every test of the suite.
set -euo pipefail
cd "$(dirname "$0")/.."
SINERGIA_CMAKE_ARGS="-DSINERGIA_WERROR=ON ${SINERGIA_CMAKE_ARGS:-}" bash scripts/setup.sh
cd build
ctest --output-on-failure -j"$(nproc)" --timeout 600
