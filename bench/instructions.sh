#!/usr/bin/env bash
# Instructions per event of every single-thread `granular bench --quick` workload, counted by callgrind on the timed
# part alone (the function `measured_events`; set-up and warm-up are not counted). Counts are deterministic: the same
# binary and arguments give the same figures on any machine with the same CPU features, so they decide whether a
# change to the engine is kept, where a wall time on a drifting machine cannot.
#
#   bench/instructions.sh [FILTER] [EVENTS] [TOP]
#
# FILTER: only workloads whose name contains it (default: all; the 2-thread ensemble is always left out).
# EVENTS: timed events per workload (default 200000). TOP: functions listed per workload (default 8).
# Prints, per workload: instructions per event (pair + boundary + cell crossing), per pair collision, per pair or
# boundary event, and the functions with the largest own counts per event. GRANULAR=path selects a binary (default:
# a release build of this checkout); OUT=dir keeps the callgrind files (default: a temporary folder).
set -euo pipefail
cd "$(dirname "$0")/.."
filter=${1:-}
events=${2:-200000}
top=${3:-8}
if ! command -v valgrind >/dev/null; then
    if [ "$(id -u)" = 0 ] && command -v apt-get >/dev/null; then
        apt-get install -y -qq valgrind >/dev/null
    else
        echo "error: valgrind is not installed (Debian: apt-get install valgrind)" >&2
        exit 1
    fi
fi
bin=${GRANULAR:-}
if [ -z "$bin" ]; then
    cargo build --release --quiet
    bin=target/release/granular
fi
out=${OUT:-$(mktemp -d)}
mkdir -p "$out"
filter_args=()
[ -n "$filter" ] && filter_args=(--filter "$filter")
# One valgrind run for every workload: collection is on only inside measured_events, and a dump follows each call,
# so dump k holds workload k alone, in the order of the JSON.
valgrind --tool=callgrind --toggle-collect='*measured_events*' --dump-after='granular_app::studies::bench::measured_events' \
    --callgrind-out-file="$out/callgrind.out.%p" \
    "$bin" bench --quick --events "$events" "${filter_args[@]}" --json "$out/bench.json" >"$out/bench.txt" 2>"$out/valgrind.txt"
python3 - "$out" "$top" <<'EOF'
import glob, json, re, subprocess, sys

out, top = sys.argv[1], int(sys.argv[2])
runs = [m for m in json.load(open(f"{out}/bench.json")) if not m["workload"].startswith("ensemble")]
dumps = sorted(glob.glob(f"{out}/callgrind.out.*.*"), key=lambda p: int(p.rsplit(".", 1)[1]))
if len(dumps) < len(runs):
    sys.exit(f"error: {len(dumps)} callgrind dumps for {len(runs)} workloads (see {out}/valgrind.txt)")
for m, dump in zip(runs, dumps):
    text = subprocess.run(["callgrind_annotate", "--threshold=100", dump], capture_output=True, text=True,
                          check=True).stdout
    total = int(re.search(r"^([\d,]+) \(100\.0%\)\s+PROGRAM TOTALS", text, re.M).group(1).replace(",", ""))
    events = m["events_timed"]
    pairs = m["collisions_per_second"] * m["wall_seconds"]
    pair_bnd = m["pair_and_boundary_per_second"] * m["wall_seconds"]
    print(f"{m['workload']}: {total / events:.0f} instructions per event, {total / pairs:.0f} per pair collision, "
          f"{total / pair_bnd:.0f} per pair or boundary event ({events} events, "
          f"{m['cell_crossings_per_collision']:.2f} crossings per collision)")
    # Own counts per function; the code of an inlined callee is listed under its own source file. A dump taken
    # while functions are open also lists those frames with the whole count: they are left out.
    rows = re.findall(r"^\s*([\d,]+) \(\s*[\d.]+%\)\s+(\S.*)$", text.split("file:function", 1)[1], re.M)
    rows = [(int(c.replace(",", "")), n) for c, n in rows if int(c.replace(",", "")) < total]
    for count, name in rows[:top]:
        path, function = re.match(r"^(\S*?):(.*?)(?: \[[^\]]*\])?$", name).groups()
        function = re.sub(r"<impl [\w:]*::(\w+)(<[^<>]*>)?>", r"\1", function)
        function = function.replace("granular_app::", "").replace("granular::", "")
        print(f"    {count / events:8.0f}  {path.rsplit('/', 1)[-1]}: {function[:100]}")
EOF
