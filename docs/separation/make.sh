#!/usr/bin/env bash
# Regenerates every file of docs/separation/ from the current code (docs/separation.md reads its numbers from
# them): the lateral equation of state P(N) of the paper's bed at its own drive under each reading and base, the
# spinodal scan beside the measured transition, and the separated bed's own lateral pressure. Resumable (the run
# folders stay in $WORK); about an hour on 2 cores.
#
#   docs/separation/make.sh [WORK_DIR]
set -euo pipefail
cd "$(dirname "$0")/../.."
work=${1:-out/separation}
docs=docs/separation
bin=./target/release/granular
cargo build --release --quiet
keep() { # the command's own files, not its run folders
    mkdir -p "$docs/$2"
    for f in "$work/$1"/*.csv "$work/$1"/*.svg "$work/$1"/*.md "$work/$1"/*.json; do
        if [ -e "$f" ]; then cp "$f" "$docs/$2/"; fi
    done
}
curve() { # NAME [--set ...]: the full curve at W = 52
    local name=$1
    shift
    $bin lateral-eos scenes/paper.toml --out "$work/$name" "$@" | grep -v '^\[' | tee "$work/$name.txt"
    keep "$name" "$name"
}
mkdir -p "$work"
# The spinodal at the Nσ where the phase diagram measured a transition (amplitude reading), beside it.
$bin lateral-eos scenes/paper.toml --spinodal --n-sigma 1,2,3,4 \
    --transition docs/phase_diagram/transition.csv --out "$work/spinodal_amplitude" | grep -v '^\[' |
    tee "$work/spinodal_amplitude.txt"
keep spinodal_amplitude spinodal_amplitude
$bin lateral-eos scenes/paper.toml --spinodal --n-sigma 1,2 --set 'scenario.wall_velocity="rms"' \
    --out "$work/spinodal_rms" | grep -v '^\[' | tee "$work/spinodal_rms.txt"
keep spinodal_rms spinodal_rms
curve amplitude
curve rms --set 'scenario.wall_velocity="rms"'
curve thermal_t_ref --set 'scenario.base.type="thermal_base"'
# The thermal base at the wall temperature that gives the vibrated bed's own T (reproduce's calibration).
curve thermal_matched --set 'scenario.base={ type = "thermal_base", temperature = 18.829 }'
curve stochastic --set 'scenario.base.type="stochastic_base"'
# The dilute end in a wider box (W = 52 holds only 3 to 13 discs there).
$bin lateral-eos scenes/paper.toml --n-sigma 0.0625,0.125,0.25,0.5,1 --width 208 --out "$work/dilute_w208" |
    grep -v '^\[' | tee "$work/dilute_w208.txt"
keep dilute_w208 dilute_w208
# The separated bed itself (W = 624, ε = 0.75): its side walls' pressure, which mechanical balance makes uniform.
mkdir -p "$docs/separated"
for k in 1 2 3 4; do
    [ -e "$work/separated_$k/summary.json" ] ||
        $bin run scenes/paper.toml --out "$work/separated_$k" --set seed=$k --set run.time=40000 \
            --set run.equilibrate=10000 --set run.snapshot_every=40000 \
            --set 'run.observables=["box", "lateral_pressure"]' >/dev/null 2>&1
done
python3 - "$work" "$docs/separated/separated.csv" <<'EOF'
import json, sys
work, out = sys.argv[1], sys.argv[2]
rows = ["replica,pressure,pressure_stderr,left,right,temperature,separated_fraction,dense_level,dilute_level"]
for k in (1, 2, 3, 4):
    s = json.load(open(f"{work}/separated_{k}/summary.json"))
    lp, box = s["observables"]["lateral_pressure"], s["observables"]["box"]
    rows.append(",".join(str(v) for v in (k, lp["pressure"]["mean"], lp["pressure"]["stderr"],
        lp["per_wall"][0]["mean"], lp["per_wall"][1]["mean"], s["temperature"],
        box["separated_fraction"]["mean"], box["dense_level"]["mean"], box["dilute_level"]["mean"])))
open(out, "w").write("\n".join(rows) + "\n")
print("\n".join(rows))
EOF
# Quasi-static ramps in ε and waiting times at W = 624 (the bed carried from step to step).
$bin hysteresis scenes/paper.toml --out "$work/hysteresis" | grep -v '^\[' | grep -v '^\(down\|up\|waiting\)/' |
    tee "$work/hysteresis.txt"
keep hysteresis hysteresis
# The region detector's false-alarm rate on a uniform bed (ε = 0.1) at each width: the fraction of samples in which
# it finds a dense region although the bed does not separate.
mkdir -p "$docs/false_alarm"
for w in 156 312 624 1248; do
    for k in 1 2; do
        d="$work/false_alarm/w_${w}_r$k"
        [ -e "$d/summary.json" ] ||
            $bin run scenes/paper.toml --out "$d" --set seed=$k --set scenario.epsilon=0.1 --set scenario.width=$w \
                --set run.time=20000 --set run.equilibrate=2000 --set run.snapshot_every=20000 >/dev/null 2>&1
    done
done
python3 - "$work" "$docs/false_alarm/false_alarm.csv" <<'EOF2'
import json, sys
work, out = sys.argv[1], sys.argv[2]
rows = ["width,replica,separated_fraction,separated_fraction_stderr,order_parameter"]
for w in (156, 312, 624, 1248):
    for k in (1, 2):
        box = json.load(open(f"{work}/false_alarm/w_{w}_r{k}/summary.json"))["observables"]["box"]
        rows.append(f"{w},{k},{box['separated_fraction']['mean']},{box['separated_fraction']['stderr']},{box['order_parameter']['mean']}")
open(out, "w").write("\n".join(rows) + "\n")
print("\n".join(rows))
EOF2
