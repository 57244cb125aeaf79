#!/usr/bin/env bash
# Regenerates every file of docs/separation/ from the current code (docs/separation.md reads its numbers from
# them): the lateral equation of state P(N) of the paper's bed at its own drive under each reading and base, the
# spinodal scan beside the measured transition (also drawn into docs/phase_diagram/transition.svg), the separated
# bed's own lateral pressure, the ramps in ε, the width threshold with each width's uniform bed, and the heated
# strip. Resumable (the run folders stay in $WORK); about two and a half hours on 2 cores.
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
# The spinodal (amplitude reading) at the Nσ where the phase diagram measured a transition, beside it; then
# Nσ = 5 … 8, where the spinodal is expected below ε = 0.2 (Nσ = 4: 0.18), on a grid finer at the low end.
$bin lateral-eos scenes/paper.toml --spinodal --n-sigma 1,2,3,4 \
    --transition docs/phase_diagram/transition.csv --out "$work/spinodal_amplitude" | grep -v '^\[' |
    tee "$work/spinodal_amplitude.txt"
keep spinodal_amplitude spinodal_amplitude
$bin lateral-eos scenes/paper.toml --spinodal --n-sigma 5,6,7,8 --epsilon 0.05,0.1,0.15,0.2,0.3,0.5 \
    --transition docs/phase_diagram/transition.csv --out "$work/spinodal_amplitude_dense" | grep -v '^\[' |
    tee "$work/spinodal_amplitude_dense.txt"
keep spinodal_amplitude_dense spinodal_amplitude_dense
# The phase diagram's transition line gains the spinodal (its own runs are not repeated).
$bin phase-diagram --redraw docs/phase_diagram \
    --spinodal "$docs/spinodal_amplitude/spinodal_line.csv,$docs/spinodal_amplitude_dense/spinodal_line.csv"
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
# The width threshold W_c(ε) at ε = 0.5, 0.6, 0.75, 1 (W = 156 … 4992), each width's uniform bed (ε = 0.1: the
# detectors' false-alarm levels), and the lateral correlation length of every point.
$bin width-threshold scenes/paper.toml --out "$work/width_threshold" | grep -v '^\[' | grep -v '^eps_' |
    tee "$work/width_threshold.txt"
keep width_threshold width_threshold
# Does the wide boxes' transition reach the spinodal ε_s = 0.44? ε = 0.45, inside its band, in the widest boxes.
$bin width-threshold scenes/paper.toml --epsilon 0.45 --widths 2496,4992 --out "$work/width_threshold_045" |
    grep -v '^\[' | grep -v '^eps_' | tee "$work/width_threshold_045.txt"
keep width_threshold_045 width_threshold_045
# Coarsening or a fixed number of regions at ε = 0.5, W = 4992 (several regions within 4 × 10⁴): two runs of
# 1.6 × 10⁵ time units, the regions per sample in four windows after 10⁴.
for k in 1 2; do
    [ -e "$work/coarsening_$k/summary.json" ] ||
        $bin run scenes/paper.toml --out "$work/coarsening_$k" --set seed=$k --set scenario.epsilon=0.5 \
            --set scenario.width=4992 --set run.time=160000 --set run.equilibrate=10000 >/dev/null 2>&1
done
mkdir -p "$docs/coarsening"
python3 docs/separation/coarsening.py 10000 "$work/coarsening_1" "$work/coarsening_2" >"$docs/coarsening/coarsening.csv"
# A strip at W/2 heated steadily in the uniform bed (W = 156, 312, 468 at the paper's point), and a weaker heating
# at W = 312 (F = 1.03 against 1.1) for the linear-response check; about 10 minutes in all.
for w in 156 312 468; do
    $bin heated-strip scenes/paper.toml --width "$w" --out "$work/heated_strip/w_$w" | tee "$work/heated_strip_$w.txt"
    keep "heated_strip/w_$w" "heated_strip/w_$w"
done
$bin heated-strip scenes/paper.toml --width 312 --factor 1.03 --out "$work/heated_strip/w_312_f1.03" |
    tee "$work/heated_strip_312_f1.03.txt"
keep heated_strip/w_312_f1.03 heated_strip/w_312_f1.03
rm -f "$docs"/heated_strip/*/r*.json
# Smooth against rough discs at the paper's point (pair tangential restitution β = 0 and 0.5, smooth walls; four
# paired replicas each, the reproduction's separation criterion): does the separation survive friction? About 20
# minutes.
$bin compare-rough scenes/paper.toml --tangential-restitution 0,0.5 --out "$work/compare_rough" |
    tee "$work/compare_rough.txt"
mkdir -p "$docs/compare_rough"
cp "$work/compare_rough/compare_rough.md" "$docs/compare_rough/"
