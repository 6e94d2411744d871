#!/usr/bin/env bash
# Per-translation-unit compile cost of a configured build folder (CMAKE_EXPORT_COMPILE_COMMANDS=ON):
# CPU seconds (user+sys, which a busy machine inflates much less than wall time) and peak RSS in MB,
# one compiler run per TU, no ccache, object written to a scratch folder.
# Usage: bash benchmark/build_cost.sh BUILD_DIR [JOBS] [REGEX]   (REGEX filters the source paths)
set -euo pipefail
build=$1; jobs=${2:-1}; filter=${3:-.}
scratch=$(mktemp -d)
python3 - "$build/compile_commands.json" "$filter" "$scratch" <<'PY' > "$scratch/cmds"
import json, re, shlex, sys
for e in json.load(open(sys.argv[1])):
    if not re.search(sys.argv[2], e['file']): continue
    args = shlex.split(e['command'])
    if args[0].endswith('ccache'): args = args[1:]
    i = args.index('-o'); name = e['file'].rsplit('/', 1)[-1]
    args[i + 1] = sys.argv[3] + '/' + name + '.o'
    print(name + '\t' + e['directory'] + '\t' + shlex.join(args))
PY
run_one() {  # name, dir, command -> "name cpu_s peak_MB wall_s"
  IFS=$'\t' read -r name dir cmd <<<"$1"
  cd "$dir"
  /usr/bin/time -f "%U %S %M %e" -o "$2/$name.time" bash -c "$cmd" >/dev/null 2>"$2/$name.err" \
    || { echo "$name FAILED"; cat "$2/$name.err"; return; }
  read -r u s m e <"$2/$name.time"
  awk -v n="$name" -v u="$u" -v s="$s" -v m="$m" -v e="$e" \
    'BEGIN{printf "%-32s %7.1f s %6.0f MB %7.1f s wall\n", n, u+s, m/1024, e}'
}
export -f run_one
echo "# $(date -u +%FT%TZ) $build load: $(cut -d' ' -f1-3 /proc/loadavg)"
tr '\n' '\0' <"$scratch/cmds" | xargs -0 -P "$jobs" -I{} bash -c 'run_one "$1" "$2"' _ {} "$scratch"
echo "# done $(date -u +%FT%TZ) load: $(cut -d' ' -f1-3 /proc/loadavg)"
rm -rf "$scratch"
