#!/usr/bin/env bash
# granular against Smallenburg's event-driven hard-sphere code (EDMD; F. Smallenburg, Eur. Phys. J. E 45, 22 (2022))
# and, if given, DynamO, on the same state: elastic monodisperse spheres of diameter 1, mass 1, T = 1 in a periodic
# cube, N = 4k³ on an FCC lattice at volume fraction φ, run MELT time units (the crystal melts; every code starts from
# the same lattice, each with its own random velocities), then timed over a fixed number of pair collisions.
#
#   bench/peers/smallenburg.sh SRC_DIR [OUT_FILE]
#
# SRC_DIR is a copy of the peer's repository (https://github.com/FSmallenburg/EDMD, MIT): its Single/ and Cell/
# folders. This script never downloads anything. Each state gets its own build of each variant (the peer's
# parameters are C globals): `initialconfig = 1`, `N`, `packfrac`, `maxtime`, the thermostat off (as granular:
# constant energy), and one added line that prints the wall clock at each of the peer's once-per-time-unit reports,
# so that the peer is timed over its reports from MELT to the end, as granular is over its collisions after MELT.
# Built with the peer's own flags, `gcc -Ofast -funroll-loops -march=native`.
#
# DYNAMO=DIR (optional): a folder holding `dynamod` and `dynarun` built from DynamO's source
# (https://github.com/toastedcrumpets/DynamO, with its `extern/stator` submodule; cmake, Boost and Eigen).
# DynamO packs the same FCC (`dynamod -m 0 -C k -d ρ`), runs MELT time units, then the same number of collisions in
# 10 runs of `dynarun -c`, timed by its own RuntimeSeconds (loading and writing excluded).
#
# granular runs twice per round on the same scene: with cells (the default) and with neighbour lists
# (`--set domain.neighbour_shell=LIST_SHELL`, default 0.3), each through `granular bench --scene`.
#
# Per state, PAIRS rounds of every code in turn. Written to OUT_FILE (and printed): a header line and one
# tab-separated line per state with, per code, collisions per second per core (median of the rounds, min, max) and
# the reduced pressure P* = βPσ³ over its timed part with its standard error (the peer's from its per-time-unit
# reports, DynamO's and granular's from 10 blocks); the faster granular's ratio to Single and to DynamO (median of the
# per-round ratios, min, max); and whether every pressure agrees with granular's (cells) within 3 combined standard
# errors — if not, the comparison is void and the line says so. Columns are named in the header.
#
# Environment: STATES (default "0.3:4000 0.45:4000 0.5:4000 0.3:32000 0.45:32000 0.5:32000"; N = 1000188 = 4·63³
# for the N = 10⁶ states), PAIRS (3), COLLISIONS (timed collisions per state; default 4 × 10⁶, or 10⁷ at N ≥ 10⁶),
# MELT (10 time units; 2 at N ≥ 10⁶), LIST_SHELL (0.3), GRANULAR (a binary; default a release build of this checkout),
# INSTRUCTIONS=1 (also count instructions per collision with callgrind on the first state: the peer's Single and
# granular with cells and with lists; written as extra lines after the table).
set -euo pipefail
cd "$(dirname "$0")/../.."
src=${1:?usage: bench/peers/smallenburg.sh SRC_DIR [OUT_FILE]}
out_file=${2:-}
for v in Single/mdSingle.c Cell/mdCell.c; do
    [ -f "$src/$v" ] || { echo "error: $src/$v not found (SRC_DIR is a copy of FSmallenburg/EDMD)" >&2; exit 1; }
done
dynamo=${DYNAMO:-}
if [ -n "$dynamo" ]; then
    for b in dynamod dynarun; do
        [ -x "$dynamo/$b" ] || { echo "error: DYNAMO=$dynamo has no executable $b" >&2; exit 1; }
    done
fi
states=${STATES:-"0.3:4000 0.45:4000 0.5:4000 0.3:32000 0.45:32000 0.5:32000"}
pairs=${PAIRS:-3}
shell=${LIST_SHELL:-0.3}
bin=${GRANULAR:-}
if [ -z "$bin" ]; then
    cargo build --release --quiet --bin granular
    bin=target/release/granular
fi
bin=$(realpath "$bin")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# A build of variant $1 (Single or Cell) for N = $2, φ = $3, maxtime = $4, in folder $5.
build_peer() {
    local variant=$1 n=$2 phi=$3 maxtime=$4 dir=$5 file
    file=md$variant.c
    mkdir -p "$dir"
    cp "$src/$variant"/*.c "$src/$variant"/*.h "$dir/"
    sed -i -E \
        -e "s/^(double maxtime = )[^;]*;/\1$maxtime;/" \
        -e "s/^(int initialconfig = )[^;]*;/\11;/" \
        -e "s/^(double packfrac = )[^;]*;/\1$phi;/" \
        -e "s/^(int N = )[^;]*;/\1$n;/" \
        -e "s/^(const int usethermostat = )[^;]*;/\10;/" \
        -e "s/^(int makesnapshots = )[^;]*;/\10;/" \
        -e 's/^(#include <string.h>)$/\1\n#include <time.h>\nstatic double wallclock(void) { struct timespec t; clock_gettime(CLOCK_MONOTONIC, \&t); return t.tv_sec + 1e-9 * t.tv_nsec; }/' \
        -e 's/printf\("Simtime: /printf("Wall: %.6f ", wallclock()); printf("Simtime: /' \
        "$dir/$file"
    for key in "maxtime = $maxtime;" "initialconfig = 1;" "packfrac = $phi;" "int N = $n;" "usethermostat = 0;" \
        'printf("Wall: '; do
        grep -qF "$key" "$dir/$file" || { echo "error: could not set '$key' in $variant (the peer's source changed?)" >&2; exit 1; }
    done
    gcc -Wall -Ofast -funroll-loops -march=native ${EXTRA_CFLAGS:-} "$dir/$file" -o "$dir/md" -lm 2>"$dir/build.log" ||
        { cat "$dir/build.log" >&2; exit 1; }
}

# Run the peer in folder $1; print "collisions/s P* stderr collisions seconds" over the reports after $2.
run_peer() {
    local dir=$1 melt=$2
    (cd "$dir" && ./md >run.log)
    awk -v melt="$melt" '
        /^Wall: / {
            w = $2; t = $4 + 0; c = $6 + 0; p = $8 + 0
            if (t >= melt - 1e-9 && !started) { w0 = w; c0 = c; started = 1; next }
            if (started) { w1 = w; c1 = c; n++; s += p; ss += p * p }
        }
        END {
            if (n < 2) { print "error: fewer than two reports after the melt" > "/dev/stderr"; exit 1 }
            m = s / n; v = (ss - n * m * m) / (n - 1); if (v < 0) v = 0
            printf "%.6e %.6f %.6f %d %.6f\n", (c1 - c0) / (w1 - w0), m, sqrt(v / n), c1 - c0, w1 - w0
        }' "$dir/run.log"
}

# DynamO on the state: pack and melt once per state into $1/melted.xml.bz2 (prepare_dynamo), then per round
# "collisions/s P* stderr" over 10 runs of collisions/10 each (run_dynamo).
prepare_dynamo() {
    local dir=$1 n=$2 phi=$3 melt=$4 k rho
    mkdir -p "$dir"
    k=$(python3 -c "print(round(($n / 4) ** (1 / 3)))")
    rho=$(python3 -c "import math; print(repr(6 * $phi / math.pi))")
    (cd "$dir" && "$dynamo/dynamod" -m 0 -C "$k" -d "$rho" -s 1 -o init.xml.bz2 >pack.log 2>&1 &&
        "$dynamo/dynarun" init.xml.bz2 -f "$melt" -o melted.xml.bz2 --out-data-file melt.out.xml.bz2 >melt.log 2>&1)
}
run_dynamo() {
    local dir=$1 collisions=$2 b prev=melted.xml.bz2
    for ((b = 0; b < 10; b++)); do
        (cd "$dir" && "$dynamo/dynarun" "$prev" -c $((collisions / 10)) -o "block$b.xml.bz2" \
            --out-data-file "out$b.xml.bz2" >"block$b.log" 2>&1)
        prev=block$b.xml.bz2
    done
    python3 - "$dir" <<'PY'
import bz2, re, statistics, sys
seconds = events = 0.0
pressures = []
for b in range(10):
    text = bz2.open(f"{sys.argv[1]}/out{b}.xml.bz2", "rt").read()
    seconds += float(re.search(r'RuntimeSeconds="([^"]+)"', text).group(1))
    events += float(re.search(r'TwoParticleEvents="([^"]+)"', text).group(1))
    pressures.append(float(re.search(r'<Pressure Avg="([^"]+)"', text).group(1)))
se = statistics.stdev(pressures) / len(pressures) ** 0.5
print("%.6e %.6f %.6f" % (events / seconds, statistics.mean(pressures), se))
PY
}

# granular on the same state: print "collisions/s P* stderr sim_time" ($5: extra arguments).
run_granular() {
    local scene=$1 melt=$2 collisions=$3 json=$4
    shift 4
    "$bin" bench --scene "$scene" --warmup-time "$melt" --collisions "$collisions" --json "$json" "$@" >/dev/null
    python3 -c 'import json,sys; m=json.load(open(sys.argv[1]))
print("%.6e %.6f %.6f %.6f" % (m["collisions_per_second"], m["reduced_pressure"], m["reduced_pressure_stderr"], m["sim_time_timed"]))' "$json"
}

table=$work/table.tsv
echo "# bench/peers/smallenburg.sh $(date -u +%Y-%m-%dT%H:%MZ), $(nproc) cores, granular $(git rev-parse --short HEAD 2>/dev/null || echo '?'), PAIRS=$pairs, shell $shell" >"$table"
printf 'phi\tN\tcollisions\t%s\tratio_single\tratio_single_min\tratio_single_max\tratio_dynamo\tratio_dynamo_min\tratio_dynamo_max\tpressures\n' \
    "$(for c in single cell dynamo cells lists; do printf '%s\t%s_min\t%s_max\tp_%s\tp_%s_se\t' $c $c $c $c $c; done | sed 's/\t$//')" >>"$table"
extra=()
for state in $states; do
    phi=${state%%:*}
    n=${state##*:}
    if [ "$n" -ge 1000000 ]; then melt=${MELT:-2}; coll=${COLLISIONS:-10000000}; else melt=${MELT:-10}; coll=${COLLISIONS:-4000000}; fi
    k=$(python3 -c "import sys; n=int(sys.argv[1]); k=round((n/4)**(1/3)); print(k if 4*k**3==n else '')" "$n")
    [ -n "$k" ] || { echo "error: N = $n is not 4k³ (the peer's FCC start needs it)" >&2; exit 1; }
    side=$(python3 -c "import math,sys; print('%.12f' % ((int(sys.argv[1]) * math.pi / (6 * float(sys.argv[2]))) ** (1/3)))" "$n" "$phi")
    scene=$work/state.toml
    cat >"$scene" <<EOF
# Elastic hard spheres, N = $n, φ = $phi, FCC start (bench/peers/smallenburg.sh).
seed = 1
[domain]
size = [$side, $side, $side]
periodic = ["x", "y", "z"]
[[particles]]
count = $n
radius = 0.5
placement = "fcc"
temperature = 1.0
[collision]
type = "elastic"
[run]
time = 1.0
EOF
    # The peer runs for the simulated time granular needs for its collisions (measured once), rounded up.
    read -r _ _ _ span < <(run_granular "$scene" "$melt" "$coll" "$work/g.json")
    maxtime=$(python3 -c "import math,sys; print(int(math.ceil(float(sys.argv[1]) + float(sys.argv[2]))) + 1)" "$melt" "$span")
    build_peer Single "$n" "$phi" "$maxtime" "$work/single"
    build_peer Cell "$n" "$phi" "$maxtime" "$work/cell"
    [ -n "$dynamo" ] && prepare_dynamo "$work/dynamo" "$n" "$phi" "$melt"
    : >"$work/rounds"
    for ((r = 1; r <= pairs; r++)); do
        read -r s_rate s_p s_e s_c s_w < <(run_peer "$work/single" "$melt")
        read -r c_rate c_p c_e _ _ < <(run_peer "$work/cell" "$melt")
        d_rate=nan d_p=nan d_e=nan
        [ -n "$dynamo" ] && read -r d_rate d_p d_e < <(run_dynamo "$work/dynamo" "$coll")
        read -r g_rate g_p g_e _ < <(run_granular "$scene" "$melt" "$coll" "$work/g.json")
        read -r l_rate l_p l_e _ < <(run_granular "$scene" "$melt" "$coll" "$work/l.json" --set "domain.neighbour_shell=$shell")
        echo "$s_rate $s_p $s_e $c_rate $c_p $c_e $d_rate $d_p $d_e $g_rate $g_p $g_e $l_rate $l_p $l_e" >>"$work/rounds"
        printf '  phi=%s N=%s round %d: Single %.4g (%d collisions in %.2f s), Cell %.4g, DynamO %.4g, granular %.4g (cells), %.4g (lists) collisions/s\n' \
            "$phi" "$n" "$r" "$s_rate" "$s_c" "$s_w" "$c_rate" "$d_rate" "$g_rate" "$l_rate" >&2
    done
    python3 - "$work/rounds" "$phi" "$n" "$coll" >>"$table" <<'PY'
import math, statistics, sys
rows = [list(map(float, l.split())) for l in open(sys.argv[1])]
out = [sys.argv[2], sys.argv[3], sys.argv[4]]
for k in range(5):
    rates = [r[3 * k] for r in rows]
    last = rows[-1]
    out += ["%.4e" % statistics.median(rates), "%.4e" % min(rates), "%.4e" % max(rates),
            "%.4f" % last[3 * k + 1], "%.4f" % last[3 * k + 2]]
for peer in (0, 2):
    ratios = [max(r[9], r[12]) / r[3 * peer] for r in rows]
    out += ["%.3f" % statistics.median(ratios), "%.3f" % min(ratios), "%.3f" % max(ratios)]
last = rows[-1]
g, ge = last[10], last[11]
agree = all(math.isnan(last[3 * k + 1]) or abs(last[3 * k + 1] - g) <= 3 * math.hypot(last[3 * k + 2], ge)
            for k in (0, 1, 2, 4))
out.append("agree" if agree else "DISAGREE (comparison void)")
print("\t".join(out))
PY
    tail -1 "$table" >&2
    if [ "${INSTRUCTIONS:-0}" = 1 ] && [ "$state" = "${states%% *}" ]; then
        command -v valgrind >/dev/null || { echo "error: valgrind is not installed" >&2; exit 1; }
        # The peer: the whole process to maxtime and to MELT, the difference over the difference in collisions.
        # Valgrind cannot run AVX-512 instructions: these two builds leave them out (-mno-avx512f).
        count() { (cd "$1" && valgrind --tool=callgrind --callgrind-out-file=cg.out ./md >cg.log 2>cg.err)
            awk '/^summary:/ {print $2; exit}' "$1/cg.out"; }
        EXTRA_CFLAGS=-mno-avx512f build_peer Single "$n" "$phi" "$maxtime" "$work/i_long"
        EXTRA_CFLAGS=-mno-avx512f build_peer Single "$n" "$phi" "$melt" "$work/i_short"
        long=$(count "$work/i_long")
        short=$(count "$work/i_short")
        cl=$(awk '/^Wall: / {c=$6} END {print c+0}' "$work/i_long/cg.log")
        cs=$(awk '/^Wall: / {c=$6} END {print c+0}' "$work/i_short/cg.log")
        # granular: only the timed part (measured_events), as bench/instructions.sh counts it.
        granular_count() {
            valgrind --tool=callgrind --toggle-collect='*measured_events*' --callgrind-out-file="$work/g.cg" \
                "$bin" bench --scene "$scene" --warmup-time "$melt" --collisions "$coll" "$@" >/dev/null 2>"$work/g.err"
            awk -v c="$coll" '/^summary:/ {printf "%.0f", $2 / c; exit}' "$work/g.cg"
        }
        gc=$(granular_count)
        gl=$(granular_count --set "domain.neighbour_shell=$shell")
        cp "$work/g.cg" "$work/lists.cg"
        extra+=("$(printf 'instructions per collision at phi=%s N=%s: Single %.0f (%d collisions), granular cells %s, granular lists %s (%d collisions)' \
            "$phi" "$n" "$(python3 -c "print(($long - $short) / ($cl - $cs))")" "$((cl - cs))" "$gc" "$gl" "$coll")")
        echo "${extra[-1]}" >&2
        # Where each spends them: the peer's functions (the difference of its two runs) and granular's with lists
        # (inclusive costs of the engine's parts), per collision.
        profile=$(python3 - "$work/i_long/cg.out" "$work/i_short/cg.out" "$((cl - cs))" "$work/lists.cg" "$coll" <<'PY'
import collections, re, subprocess, sys

def self_costs(path):
    out = subprocess.run(["callgrind_annotate", path], capture_output=True, text=True).stdout
    costs = collections.Counter()
    for line in out.splitlines():
        m = re.match(r"\s*([\d,]+) \([^)]*\)\s+(\S+):(\S+)", line)
        if m:
            costs[m.group(3)] += int(m.group(1).replace(",", ""))
    return costs

def by_file(path):
    out = subprocess.run(["callgrind_annotate", path], capture_output=True, text=True).stdout
    costs = collections.Counter()
    for line in out.splitlines():
        m = re.match(r"\s*([\d,]+) \([^)]*\)\s+([^:\s]+):\S", line)
        if m:
            costs[m.group(2).rsplit("/", 1)[-1]] += int(m.group(1).replace(",", ""))
    return costs

long, short, peer_coll, lists, coll = sys.argv[1], sys.argv[2], int(sys.argv[3]), sys.argv[4], int(sys.argv[5])
diff = self_costs(long)
diff.subtract(self_costs(short))
peer = ", ".join(f"{name} {cost / peer_coll:.0f}" for name, cost in diff.most_common(6))
ours = ", ".join(f"{name} {cost / coll:.0f}" for name, cost in by_file(lists).most_common(8))
print(f"Single, by function: {peer}; granular with lists, by source file (inlined code where it was written): {ours}")
PY
)
        extra+=("instruction profile per collision at phi=$phi N=$n: $profile")
        echo "${extra[-1]}" >&2
    fi
done
for line in "${extra[@]}"; do echo "# $line" >>"$table"; done
cat "$table"
[ -n "$out_file" ] && cp "$table" "$out_file"
exit 0
