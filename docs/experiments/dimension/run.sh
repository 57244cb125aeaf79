#!/usr/bin/env bash
# Instruction counts (callgrind) of the prototype: the one-source pair kernel at DIM = 2 against the hand-written 2D
# one (10⁷ calls each, same inputs, results checked bit for bit first), the same kernel at DIM = 3, and the
# neighbour-cell stencil walk at DIM = 2 and 3 (10⁶ walks). Prints instructions per call.
set -euo pipefail
cd "$(dirname "$0")"
out=$(mktemp -d)
cargo build --release --quiet --target-dir "$out/t2" && cp "$out/t2/release/dimension-prototype" "$out/d2"
cargo build --release --quiet --features dim3 --target-dir "$out/t3" && cp "$out/t3/release/dimension-prototype" "$out/d3"
"$out/d2" same
count() { # BINARY MODE FUNCTION CALLS
    valgrind --tool=callgrind --callgrind-out-file="$out/cg" "$1" "$2" >/dev/null 2>&1
    local n
    # Every line of the function: code inlined into it from another file is listed under that file.
    n=$(callgrind_annotate "$out/cg" | grep -E "::$3( \[|$)" | awk '{gsub(",", "", $1); s += $1} END {print s}')
    echo "$(basename "$1") $2: $(python3 -c "print(f'{$n / $4:.3f}')") instructions per call of $3"
}
count "$out/d2" current current_contact_time 1e7
count "$out/d2" generic generic_contact_time 1e7
count "$out/d3" generic generic_contact_time 1e7
count "$out/d2" stencil stencil_sum 1e6
count "$out/d3" stencil stencil_sum 1e6
rm -rf "$out"
