#!/usr/bin/env bash
# Regenerates every figure of the manual (doc/Feature_lines/fig/*.svg, and one POV-Ray render .png)
# from the outputs of the command-line tool and the colour_edges example, on CGAL's data set:
#
#   bash scripts/figures.sh [BUILD_DIR]     (default build-figures; about a minute on 2 cores)
#
# Each figure is `feature_lines MESH --svg FIG.svg` with the parameters listed here and quoted by the
# manual. Meshes above a few ten thousand faces are drawn as outlines to keep the SVGs small.
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=${1:-build-figures}
FIG=doc/Feature_lines/fig
MESHES=data/meshes

[ -f "$MESHES/fandisk.off" ] || bash scripts/setup.sh
cmake -S . -B "$BUILD" -DCMAKE_BUILD_TYPE=Release -DCGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE=TRUE \
      -DFEATURE_LINES_DATA_DIR="$PWD/data" >/dev/null
cmake --build "$BUILD" --target feature_lines colour_edges -j"${JOBS:-2}" >/dev/null
BIN=$(cd "$BUILD/examples/Feature_lines" && pwd)
TOOL=$BIN/feature_lines
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
mkdir -p "$FIG"

# draw NAME MESH [tool options...]: writes $FIG/NAME.svg and prints the tool's summary (its log on failure).
draw() {
  local name=$1 mesh=$2
  shift 2
  if ! "$TOOL" "$mesh" -o "$WORK/$name.polylines.txt" --svg "$FIG/$name.svg" "$@" >"$WORK/$name.log" 2>&1; then
    cat "$WORK/$name.log" >&2
    exit 1
  fi
  echo "$name: $(tail -1 "$WORK/$name.log" | sed 's/; wrote.*//')"
}

start=$(date +%s)
# Introduction and README: the default run.
draw fandisk_default "$MESHES/fandisk.off"

# Fig. 5.1: mean vs Gaussian curvature as u0, default parameters (the paper's beta 12 leaves no line in our units).
for m in mean gaussian; do
  draw "fig5_1_$m" "$MESHES/bull.off" --measure "$m"
done

# Fig. 5.2: contours (ours, and the paper's band (5.1)) and suggestive-like lines (5.2) on the dinosaur,
# camera on its left side, the paper's parameters (beta 0.3, roi 0.05, T 15).
for m in contour contour-band view; do
  draw "fig5_2_$m" "$MESHES/dino.off" --measure "$m" --camera -10,0.7,1.5 --beta 0.3 --roi 0.05 --saliency 15
done

# Fig. 5.5: sharp features of fandisk with mean curvature and the paper's Table 5.1 parameters.
draw fig5_5_fandisk_mean "$MESHES/fandisk.off" --measure mean --alpha 0.2 --beta 0.18 --gamma 0.5 \
     --epsilon 0.5 --roi 0.15 --saliency 15

# Fig. 5.6: the beta series, fine to coarse (paper: 0.1, 1, 18), mean curvature.
for b in 0.1 1 18; do
  draw "fig5_6_beta_$b" "$MESHES/armadillo.off" --measure mean --beta "$b" --camera 0,40,-300 --up 0,1,0 \
       --svg-style outline
done

# Fig. 5.7: a mesh of several hundred thousand vertices: bunny00 after two Loop subdivisions (603,266 vertices),
# a coarse scale (beta 6, T 15; the paper: beta 2 and 3 with mean curvature).
draw fig5_7_bunny "$MESHES/bunny00.off" --loop 2 --beta 6 --saliency 15 --camera -0.6,0.9,2.4 --up 0,1,0

# Colour edges: the lightness of the vertex colours of the colour_edges example's painted sphere.
(cd "$WORK" && "$BIN/colour_edges" >/dev/null)
draw colour_edges "$WORK/painted_sphere.ply" --measure lightness --camera 1.6,-2.4,1.6

# A shaded render (Debian's POV-Ray, headless): fandisk coloured by its canyon function z (orange = 0),
# with the default run's lines as tubes.
command -v povray >/dev/null || { apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq povray >/dev/null; }
"$TOOL" "$MESHES/fandisk.off" -o "$WORK/canyon.polylines.txt" --canyon-out "$WORK/canyon.ply" --quiet
python3 scripts/render_povray.py "$WORK/canyon.ply" "$WORK/canyon.polylines.txt" "$WORK/canyon.pov"
povray -D +W800 +H600 +A0.3 +I"$WORK/canyon.pov" +O"$FIG/fandisk_canyon.png" >"$WORK/povray.log" 2>&1 ||
  { cat "$WORK/povray.log" >&2; exit 1; }

echo "figures: $(ls "$FIG"/*.svg | wc -l) SVGs and $(ls "$FIG"/*.png | wc -l) PNG in $FIG, $(du -ch "$FIG"/*.svg | tail -1 | cut -f1), $(( $(date +%s) - start )) s"
