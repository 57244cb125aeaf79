#!/usr/bin/env bash
# Behaviour unchanged between two builds: every example scene except the sweep (and scenes/paper.toml, shortened) and
# `reproduce --quick` run with each binary, then every summary.json, CSV, report and plot compared byte for byte
# after removing the wall-clock fields (wall_seconds, events_per_second, collisions_per_second, the wall_clock
# observer, the report's run time and commit) and the output folder's own path (render titles).
#
#   bench/same_outputs.sh OLD_BINARY NEW_BINARY [OUT_DIR]
#
# Prints one line per file that differs and exits 1 if any does.
set -euo pipefail
old=$1
new=$2
out=${3:-$(mktemp -d)}
cd "$(dirname "$0")/.."
for side in old new; do
    bin=${!side}
    for scene in examples/*.toml; do
        # sweep.toml is a sweep (`granular sweep`), not a scene.
        [ "$(basename "$scene")" = sweep.toml ] && continue
        # A scene the old build cannot read (one of spheres, before there were any) is new, not a change.
        if ! "$old" config show "$scene" >/dev/null 2>&1; then
            [ "$side" = old ] && echo "new scene, not compared: $scene" >&2
            continue
        fi
        "$bin" run "$scene" --out "$out/$side/$(basename "$scene" .toml)" >/dev/null 2>&1
    done
    "$bin" run scenes/paper.toml --out "$out/$side/paper" --set run.time=2000 >/dev/null 2>&1
    "$bin" reproduce --quick --out "$out/$side/reproduce" >/dev/null 2>&1
done
# Wall-clock fields out of JSON; the wall-time sentence out of the report.
strip() {
    case "$1" in
        *.json) python3 -c '
import json, sys
def drop(v):
    if isinstance(v, dict):
        return {k: drop(x) for k, x in v.items() if k not in ("wall_seconds", "events_per_second", "collisions_per_second", "wall_clock")}
    if isinstance(v, list):
        return [drop(x) for x in v]
    return v
print(json.dumps(drop(json.load(open(sys.argv[1]))), sort_keys=True, indent=1))' "$1" ;;
        *.md) sed -E 's/runs in [0-9.]+ s/runs in … s/; s/[0-9a-f]{12}(\+changes)?/COMMIT/g' "$1" ;;
        *) sed "s|$out/old/|OUT/|g; s|$out/new/|OUT/|g" "$1" ;;
    esac
}
differ=0
files=0
while IFS= read -r f; do
    rel=${f#"$out/old/"}
    files=$((files + 1))
    if [ ! -f "$out/new/$rel" ]; then
        echo "missing in the new build: $rel"
        differ=1
    elif ! cmp -s <(strip "$f") <(strip "$out/new/$rel"); then
        echo "differs: $rel"
        differ=1
    fi
done < <(find "$out/old" -type f \( -name '*.json' -o -name '*.csv' -o -name '*.md' -o -name '*.svg' -o -name '*.xyz' \) | sort)
echo "$files files compared, outputs in $out"
exit $differ
