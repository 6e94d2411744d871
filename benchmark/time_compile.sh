#!/usr/bin/env bash
# Compiler launcher that logs each compilation's CPU time (user+sys) and peak memory, for the build-cost
# table of benchmark/README.md. CPU time, unlike wall time, hardly changes on a busy machine.
#   cmake ... -DCMAKE_CXX_COMPILER_LAUNCHER="$PWD/benchmark/time_compile.sh" ; BUILD_COST_LOG=cost.txt cmake --build ...
# Lines: <CPU s> <peak MB> <last argument: the source, or the output of a link>.
log=${BUILD_COST_LOG:-/dev/stderr}
tmp=$(mktemp)
/usr/bin/time -f "%U %S %M" -o "$tmp" "$@"; rc=$?
read -r u s m <"$tmp"; rm -f "$tmp"
for a in "$@"; do last=$a; done
awk -v u="$u" -v s="$s" -v m="$m" -v f="${last##*/}" 'BEGIN{printf "%7.1f %6.0f %s\n", u+s, m/1024, f}' >>"$log"
exit $rc
