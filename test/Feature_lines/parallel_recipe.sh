#!/usr/bin/env bash
# The GNU parallel recipe of the manual ("Batch runs"), checked on a few small meshes of CGAL's data
# set plus a truncated file: one record per input, the truncated one failed, an output file for each
# other one and none for it.
#   parallel_recipe.sh TOOL WORK_DIR DATA_DIR
# Exits 77 (ctest's SKIP_RETURN_CODE) when GNU parallel (Debian: parallel) is not installed.
set -euo pipefail
tool=$1 work=$2 data=$3
command -v parallel > /dev/null || { echo "GNU parallel is not installed: skipped"; exit 77; }
rm -rf "$work"
mkdir -p "$work/meshes" "$work/out"
cp "$data"/meshes/{tetrahedron,cube,octahedron}.off "$work/meshes/"
printf 'OFF\n4 4 0\n0 0 0\n1 0' > "$work/meshes/truncated.off"
cd "$work"

# The recipe: one run per input, its record on stdout; parallel's exit status is the number of failed runs.
failed=0
ls meshes/*.off | parallel --jobs 2 "$tool" {} -o out/{/.}.polylines.txt --record --quiet --refinement 0.05 > records.jsonl || failed=$?

fail() { echo "parallel_recipe: $*"; cat records.jsonl; exit 1; }
[ "$failed" -eq 1 ] || fail "parallel's exit status is $failed, expected 1 (the truncated file)"
[ "$(wc -l < records.jsonl)" -eq 4 ] || fail "expected 4 records"
for m in tetrahedron cube octahedron; do
  grep -q "^{\"input\": \"meshes/$m.off\", .*\"status\": \"ok\", \"error\": \"\"}$" records.jsonl || fail "no ok record of $m"
  [ -s "out/$m.polylines.txt" ] || fail "no output of $m"
done
grep -q '^{"input": "meshes/truncated.off", .*"status": "failed", "error": "[^"]' records.jsonl || fail "no failed record of truncated.off"
[ "$(ls out)" = "$(printf 'cube.polylines.txt\noctahedron.polylines.txt\ntetrahedron.polylines.txt')" ] \
  || fail "out/ holds more than the three outputs: $(ls out)"
echo "parallel_recipe: ok"
