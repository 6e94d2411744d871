#!/usr/bin/env bash
# Sets up, builds the test suite (Debug, assertions on) and runs it with ctest.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake -S . -B build-test -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g" \
  -DCGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE=TRUE -DFEATURE_LINES_DATA_DIR="$PWD/data" >/dev/null
cmake --build build-test -j2
ctest --test-dir build-test --output-on-failure -j2
