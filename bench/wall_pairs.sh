#!/usr/bin/env bash
# Wall-time table of two builds measured in the same hour: `granular bench --quick` run alternately by OLD and NEW
# (old, new, old, new, ...) PAIRS times, and the full bench's elastic φ = 0.5, N = 10⁶ workload BIG_PAIRS times;
# per workload the medians of both builds and the median of the pairwise ratios new/old (with their range). On a
# machine whose speed drifts within minutes only the paired ratio is worth quoting; instruction counts
# (bench/instructions.sh) decide changes.
#
#   bench/wall_pairs.sh OLD_BINARY NEW_BINARY [PAIRS] [BIG_PAIRS] [OUT_DIR]
#
# Prints one Markdown table row per workload: workload | old | new (pair + boundary events/s, and collisions/s of
# the new build) | ratio (range).
set -euo pipefail
old=$(realpath "$1")
new=$(realpath "$2")
pairs=${3:-8}
big=${4:-3}
out=${5:-$(mktemp -d)}
mkdir -p "$out"
for i in $(seq "$pairs"); do
    "$old" bench --quick --json "$out/old_$i.json" > /dev/null
    "$new" bench --quick --json "$out/new_$i.json" > /dev/null
done
for i in $(seq "$big"); do
    "$old" bench --filter "phi=0.5 N=1000000" --json "$out/old_big_$i.json" > /dev/null
    "$new" bench --filter "phi=0.5 N=1000000" --json "$out/new_big_$i.json" > /dev/null
done
python3 - "$out" "$pairs" "$big" <<'EOF'
import json, statistics, sys

out, pairs, big = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
runs = {"old": [], "new": []}
for build in runs:
    runs[build] = [json.load(open(f"{out}/{build}_{i}.json")) for i in range(1, pairs + 1)]
    runs[build] += [json.load(open(f"{out}/{build}_big_{i}.json")) for i in range(1, big + 1)]
names = [w["workload"] for w in runs["new"][0]] + [runs["new"][-1][0]["workload"]]
print("| workload | pair + boundary events/s (10⁶), before → after | collisions/s (10⁶), after | after / before, "
      "paired (range) |")
print("|---|---|---|---|")
for name in names:
    rate = {b: [w["pair_and_boundary_per_second"] for run in runs[b] for w in run if w["workload"] == name]
            for b in runs}
    coll = [w["collisions_per_second"] for run in runs["new"] for w in run if w["workload"] == name]
    ratios = sorted(n / o for o, n in zip(rate["old"], rate["new"]))
    print(f"| {name} | {statistics.median(rate['old']) / 1e6:.3f} → {statistics.median(rate['new']) / 1e6:.3f} | "
          f"{statistics.median(coll) / 1e6:.3f} | {statistics.median(ratios):.3f} ({ratios[0]:.2f}–{ratios[-1]:.2f}) |")
EOF
