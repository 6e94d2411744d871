#!/usr/bin/env bash
# Builds the libFuzzer target test/Feature_lines/fuzz/fuzz_pipeline.cpp with clang (ASan + UBSan)
# and fuzzes it for FUZZ_SECONDS (default 60) from the seed corpus. New inputs go to
# build-fuzz/corpus (the committed seeds stay untouched); a crash is saved as build-fuzz/crash-*.
# Usage: bash scripts/fuzz.sh [seconds]
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
for p in clang libclang-rt-dev; do
  dpkg -s "$p" >/dev/null 2>&1 || { $SUDO apt-get update -qq; DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq clang libclang-rt-dev >/dev/null; break; }
done
seconds="${1:-${FUZZ_SECONDS:-60}}"
mkdir -p build-fuzz/corpus
# The flags CGAL::Eigen3_support would add; no TBB: one thread is what the fuzzer drives.
# float-cast-overflow is off: CGAL 5.5's OFF scanner casts a negative index (a double) to size_t,
# then rejects the huge index (the tool's clean error, tested in test_robustness); that is CGAL's.
clang++ -std=c++17 -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined \
  -fno-sanitize=float-cast-overflow \
  -fno-omit-frame-pointer -frounding-math -DCGAL_EIGEN3_ENABLED -Iinclude -I/usr/include/eigen3 \
  test/Feature_lines/fuzz/fuzz_pipeline.cpp -lgmp -lmpfr -o build-fuzz/fuzz_pipeline
cd build-fuzz
ASAN_OPTIONS=allocator_may_return_null=1 ./fuzz_pipeline -max_total_time="$seconds" -timeout=20 -rss_limit_mb=4096 \
  -max_len=4096 -print_final_stats=1 corpus ../test/Feature_lines/fuzz/corpus
