#!/usr/bin/env bash
# Regenerates docs/depth/ from the current code (docs/depth.md quotes its numbers, tests/depth_page.rs checks
# them): `granular depth` on the paper's point (scenes/paper.toml) at D = 1.2, 2, 5 and 20σ, the separation verdict
# at W against the uniform bed at the same W and D, and d ln P / d ln N at the scene's Nσ in W = 52. Resumable (the
# run folders stay in WORK_DIR).
#   --quick  W = 156 (docs/depth/) and the paper's W = 624 (docs/depth/w624/) with short runs: a look, not a
#            verdict; about fifteen minutes on 2 cores.
#   full     the full plan (2 × 10⁴ time units, the slope from five N) at the paper's W = 624 (docs/depth/full/;
#            about two hours on 2 cores, most of it at D = 20), then at W = 2496 (docs/depth/full/w2496/; four
#            times as long: stop it and rerun to continue).
# Then the studies of docs/depth/studies.sh with the same plan.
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
# depth WIDTH_ARGS -- RUN_DIR DOCS_DIR: one `granular depth` run and its three files copied to DOCS_DIR.
depth() {
    local args=()
    while [ "$1" != -- ]; do
        args+=("$1")
        shift
    done
    ./target/release/granular depth scenes/paper.toml "${quick[@]}" "${args[@]}" --out "$2" | grep -v '^\[' | tee "$2.txt"
    mkdir -p "$3"
    for f in depth.csv regions.csv depth.md depth.svg; do
        cp "$2/$f" "$3/"
    done
    echo "${quick[*]:-full}" > "$3/plan.txt"
}
if [ ${#quick[@]} -gt 0 ]; then
    depth -- "$work" docs/depth
    depth --width 624 -- "$work-w624" docs/depth/w624
else
    depth -- "$work-full" docs/depth/full
    depth --width 2496 -- "$work-full-w2496" docs/depth/full/w2496
fi
# The scaling laws against the experiments, the monolayer, the quasi-2D layer and the spinodal per depth.
docs/depth/studies.sh "${quick[@]}" "$work-studies"
