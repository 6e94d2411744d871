#!/usr/bin/env bash
# Sets up, builds (Release) and runs the main job on the default mesh, CGAL's fandisk.off.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DFEATURE_LINES_DATA_DIR="$PWD/data" >/dev/null
cmake --build build -j2 --target feature_lines
input="${1:-data/meshes/fandisk.off}"
build/examples/Feature_lines/feature_lines "$input" -o fandisk.polylines.txt
