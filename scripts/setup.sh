#!/usr/bin/env bash
# Installs the Debian 12 packages the package needs and unpacks CGAL's data set
# (Debian's libcgal-demo ships it) into ./data. Safe to run again.
set -euo pipefail
cd "$(dirname "$0")/.."
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
PACKAGES="build-essential cmake ccache libcgal-dev libeigen3-dev libtbb-dev libgtest-dev libbenchmark-dev parallel libopenmesh-dev python3-vtk9 gmsh python3-gmsh"
missing=""
for p in $PACKAGES; do dpkg -s "$p" >/dev/null 2>&1 || missing="$missing $p"; done
if [ -n "$missing" ]; then
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq $missing >/dev/null
fi
if [ ! -f data/meshes/fandisk.off ]; then
  tmp=$(mktemp -d)
  (cd "$tmp" && { apt-get download libcgal-demo >/dev/null 2>&1 || { $SUDO apt-get update -qq && apt-get download libcgal-demo >/dev/null; }; } \
    && dpkg -x libcgal-demo_*.deb x)
  mkdir -p data
  tar xzf "$tmp"/x/usr/share/doc/libcgal-dev/data.tar.gz -C data --strip-components=1
  rm -rf "$tmp"
fi
echo "setup: packages and data/meshes ready"
