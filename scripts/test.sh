#!/usr/bin/env bash
# Sets up, builds the whole suite (tests, examples, the tool) Release with CGAL's assertions on, and runs
# it with ctest. CMake's Release flags are "-O3 -DNDEBUG", and NDEBUG defines CGAL_NDEBUG, which turns
# CGAL_precondition/CGAL_assertion off (and Eigen's asserts): -O2 without NDEBUG keeps them.
# The sanitizer build (ASan + UBSan) is scripts/test_sanitizers.sh; CI runs it after this one.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
# SANITIZE=OFF: an existing build-test folder caches ON from the former sanitizer build.
# SHARED_INSTANCES=ON: the pipeline compiled once for all tests and examples (test/Feature_lines/instances).
cmake -S . -B build-test -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS_RELEASE="-O2" \
  -DFEATURE_LINES_DATA_DIR="$PWD/data" -DFEATURE_LINES_SANITIZE=OFF -DFEATURE_LINES_SHARED_INSTANCES=ON >/dev/null
cmake --build build-test -j2
ctest --test-dir build-test --output-on-failure -j2
