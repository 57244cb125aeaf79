#!/usr/bin/env bash
# Regenerates docs/depth/{scaling,monolayer,quasi2d,quasi2d_gap1.4,quasi2d_gap1.2,spinodal,spinodal_quick,phase,
# scaling_e0.8,scaling_e0.95,leidenfrost}/ from the current code (docs/depth.md quotes their numbers, tests/depth_page.rs checks them):
#   scaling         `granular scaling`: the bed's rise and energy against v₀ and N_ℓ, beside Yang & Candela and
#                   McNamara & Luding (about 8 minutes on 2 cores);
#   monolayer       `granular depth --monolayer`: the disc bed against spheres between plates 1.2σ apart (15 min);
#   quasi2d         `granular quasi2d`: a driven quasi-2D layer against equilibrium hard discs (1 min);
#   quasi2d_gap1.4, quasi2d_gap1.2   the same with the plates 1.4σ and 1.2σ apart (2 minutes each);
#   spinodal        `granular depth --spinodal`: the lateral slope along ε at D = 1.2, 2, 5σ, the full curve plan
#                   (about an hour);
#   spinodal_quick  the same at D = 1.2, 2, 5, 20σ on the --quick curves (4 minutes);
#   phase           `granular depth --phase`: the separation verdict at ε = 0.5 … 1 and every depth, W = 156,
#                   --quick runs (8 minutes);
#   scaling_e0.8, scaling_e0.95   `granular scaling --dims 3` at e = 0.8 and 0.95: whether the spheres' β follows
#                   the dissipation (5 minutes each);
#   leidenfrost     `granular leidenfrost`: the Leidenfrost state's boundaries in the (S, F) plane (25 minutes).
# Resumable (the run folders stay in WORK_DIR). With --quick every study runs its --quick plan.
#
#   docs/depth/studies.sh [--quick] [WORK_DIR]
set -euo pipefail
cd "$(dirname "$0")/../.."
quick=()
if [ "${1:-}" = --quick ]; then
    quick=(--quick)
    shift
fi
work=${1:-out/depth-studies}
cargo build --release --quiet
mkdir -p "$work"
# study NAME FILES -- ARGS: run `granular ARGS --out WORK/NAME`, then copy FILES to docs/depth/NAME/.
study() {
    local name=$1 files=()
    shift
    while [ "$1" != -- ]; do
        files+=("$1")
        shift
    done
    shift
    ./target/release/granular "$@" --out "$work/$name" | grep -v '^\[' | tee "$work/$name.txt"
    mkdir -p "docs/depth/$name"
    for f in "${files[@]}"; do
        cp "$work/$name/$f" "docs/depth/$name/"
    done
    echo "${quick[*]:-full}" > "docs/depth/$name/plan.txt"
}
study scaling scaling.csv exponents.csv scaling.md scaling.svg -- scaling "${quick[@]}"
study monolayer monolayer.csv monolayer_profile.csv monolayer.md monolayer.svg -- \
    depth scenes/paper.toml --monolayer "${quick[@]}"
study quasi2d quasi2d.csv quasi2d_gr.csv quasi2d.md quasi2d.svg -- quasi2d "${quick[@]}"
for h in 1.4 1.2; do
    study "quasi2d_gap$h" quasi2d.csv quasi2d_gr.csv quasi2d.md quasi2d.svg -- quasi2d --gap "$h" "${quick[@]}"
done
spinodal=(spinodal.csv spinodal_line.csv spinodal.md spinodal.svg)
study spinodal "${spinodal[@]}" -- depth scenes/paper.toml --depths 1.2,2,5 --spinodal 0.4,0.45,0.5,0.6 "${quick[@]}"
study spinodal_quick "${spinodal[@]}" -- depth scenes/paper.toml --quick --spinodal 0.2,0.3,0.4,0.5,0.75
echo quick > docs/depth/spinodal_quick/plan.txt
study phase phase.csv phase.md -- depth scenes/paper.toml --quick --depths 1.2,2,5,20 --phase 0.5,0.6,0.65,0.7,0.75,1.0
echo quick > docs/depth/phase/plan.txt
for e in 0.8 0.95; do
    study "scaling_e$e" scaling.csv exponents.csv scaling.md -- scaling --dims 3 --restitution "$e" "${quick[@]}"
done
study leidenfrost leidenfrost.csv leidenfrost_boundary.csv leidenfrost_profiles.csv leidenfrost.md leidenfrost.svg -- \
    leidenfrost "${quick[@]}"
