#!/usr/bin/env bash
# Regenerates docs/depth/ from the current code (docs/depth.md quotes its numbers, tests/depth_page.rs checks
# them): `granular depth` on the paper's point (scenes/paper.toml) at D = 1.2, 2, 5 and 20σ, the separation verdict
# at W against the uniform bed at the same W and D, and d ln P / d ln N at the scene's Nσ in W = 52. Resumable (the
# run folders stay in WORK_DIR), then the same at the paper's W = 624. With --quick (W = 156, short runs: a look,
# not a verdict) about fifteen minutes on 2 cores; the full study (W = 624, 2 × 10⁴ time units) several hours, most of them at D = 20.
#
#   docs/depth/make.sh [--quick] [WORK_DIR]
set -euo pipefail
cd "$(dirname "$0")/../.."
quick=()
if [ "${1:-}" = --quick ]; then
    quick=(--quick)
    shift
fi
work=${1:-out/depth}
cargo build --release --quiet
./target/release/granular depth scenes/paper.toml "${quick[@]}" --out "$work" | grep -v '^\[' | tee "$work.txt"
for f in depth.csv depth.md depth.svg; do
    cp "$work/$f" docs/depth/
done
# The paper's own width, W = 624 (with --quick: its short runs).
./target/release/granular depth scenes/paper.toml "${quick[@]}" --width 624 --out "$work-w624" | grep -v '^\[' |
    tee "$work-w624.txt"
mkdir -p docs/depth/w624
for f in depth.csv depth.md depth.svg; do
    cp "$work-w624/$f" docs/depth/w624/
done
echo "${quick[*]:-full}" > docs/depth/plan.txt
# The scaling laws against the experiments, the monolayer, the quasi-2D layer and the spinodal per depth.
docs/depth/studies.sh "${quick[@]}" "$work-studies"
