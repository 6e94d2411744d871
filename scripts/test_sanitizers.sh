#!/usr/bin/env bash
# The unit tests built Debug -O1 with AddressSanitizer and UBSan (-DFEATURE_LINES_SANITIZE=ON); any
# sanitizer report (memory error, leak, undefined behaviour) fails its test. CI runs it after
# scripts/test.sh. It builds the test executables and the tool they run, not the examples, the
# generic-mesh-type test (the same pipeline instantiated for more mesh types) or the installed-package
# consumer, so that it stays well inside CI's time.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g" \
  -DCGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE=TRUE -DFEATURE_LINES_DATA_DIR="$PWD/data" \
  -DFEATURE_LINES_SANITIZE=ON -DFEATURE_LINES_SHARED_INSTANCES=ON >/dev/null
targets=$(cd test/Feature_lines && ls test_*.cpp | sed 's/\.cpp$//' | grep -v '^test_generic_meshes$')
cmake --build build-sanitize -j2 --target feature_lines $targets
export ASAN_OPTIONS="detect_leaks=1:${ASAN_OPTIONS:-}"
export UBSAN_OPTIONS="print_stacktrace=1:${UBSAN_OPTIONS:-}"
# gtest_discover_tests registers a <target>_NOT_BUILT placeholder for the executables not built here.
ctest --test-dir build-sanitize --output-on-failure -j2 -L unit -E '^test_generic_meshes_NOT_BUILT$'
