#!/usr/bin/env bash
# The sanitizer build that CI (.ci/run) runs after scripts/test.sh: every target (library tests,
# examples, the tool) Debug -O1 with AddressSanitizer and UBSan, then the whole suite with ctest.
# Any sanitizer report (memory error, leak, undefined behaviour) fails its test.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g" \
  -DCGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE=TRUE -DFEATURE_LINES_DATA_DIR="$PWD/data" \
  -DFEATURE_LINES_SANITIZE=ON -DFEATURE_LINES_SHARED_INSTANCES=ON >/dev/null
cmake --build build-sanitize -j2
export ASAN_OPTIONS="detect_leaks=1:${ASAN_OPTIONS:-}"
export UBSAN_OPTIONS="print_stacktrace=1:${UBSAN_OPTIONS:-}"
ctest --test-dir build-sanitize --output-on-failure -j2
