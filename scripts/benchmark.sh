#!/usr/bin/env bash
# Builds the benchmarks (Release) and prints the quality and speed tables of benchmark/README.md.
# About 25 minutes on 2 cores (the CAD-exact cases where gmsh is installed); `--quick` skips the Loop-subdivided rows (150K to 710K vertices).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake -S . -B build-bench -DCMAKE_BUILD_TYPE=Release -DFEATURE_LINES_BUILD_BENCHMARKS=ON \
  -DFEATURE_LINES_DATA_DIR="$PWD/data" >/dev/null
cmake --build build-bench -j2 --target quality_benchmark performance_benchmark baseline_table feature_lines
B=build-bench/benchmark/Feature_lines
M=data/meshes
if /usr/bin/python3 -c "import gmsh" 2>/dev/null; then
  echo "== quality: CAD solids, creases known exactly (benchmark/Feature_lines/cad_cases.py, gmsh)"
  /usr/bin/python3 benchmark/Feature_lines/cad_cases.py build-bench/cad_cases >/dev/null
  $B/quality_benchmark --cad=build-bench/cad_cases
fi
echo "== quality: CGAL meshes (truth: the detector's own histogram rule)"; $B/quality_benchmark $M/fandisk.off $M/anchor.off $M/joint.off
echo "== quality: generated meshes with analytic creases"; $B/quality_benchmark
echo "== speed"; $B/performance_benchmark $M/fandisk.off $M/armadillo.off
echo "== speed: the small meshes of the data set, clean and noisy (benchmark/Feature_lines/small_meshes.py)"
/usr/bin/python3 benchmark/Feature_lines/small_meshes.py $M build-bench/small_meshes build-bench/examples/Feature_lines/feature_lines | grep -v '^{'
if [ "${1:-}" != "--quick" ]; then
  $B/performance_benchmark --loop 2 $M/bunny00.off $M/refined_elephant.off
fi
