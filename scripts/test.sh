#!/usr/bin/env bash
# Sets up, builds the test suite (Debug -O1, assertions on, AddressSanitizer and UBSan) and runs it
# with ctest. Any sanitizer report (memory error, leak, undefined behaviour) fails its test.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake -S . -B build-test -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g" \
  -DCGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE=TRUE -DFEATURE_LINES_DATA_DIR="$PWD/data" \
  -DFEATURE_LINES_SANITIZE=ON >/dev/null
cmake --build build-test -j2
export ASAN_OPTIONS="detect_leaks=1:${ASAN_OPTIONS:-}"
export UBSAN_OPTIONS="print_stacktrace=1:${UBSAN_OPTIONS:-}"
ctest --test-dir build-test --output-on-failure -j2
