#!/usr/bin/env bash
# Regenerates the files docs/results.md quotes that are cheap to make, and the page's blocks from them
# (tests/results_page.rs checks the page against these files):
#   docs/results/compare/compare.md   granular compare-bases examples/vibrated_bed.toml (4 replicas per base, ~3 s)
# The phase map (docs/phase_diagram/) is made by `granular phase-diagram --out DIR` (about 1 h 40 min on 2 cores).
#
#   docs/results/make.sh
set -euo pipefail
cd "$(dirname "$0")/../.."
cargo build --release --quiet
bin=target/release/granular
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$bin" compare-bases examples/vibrated_bed.toml --out "$tmp/compare" >/dev/null 2>"$tmp/log" || { cat "$tmp/log"; exit 1; }
mkdir -p docs/results/compare
cp "$tmp/compare/compare.md" docs/results/compare/compare.md
# The page's block between <!-- compare:begin --> and <!-- compare:end --> is the file.
python3 - <<'PY'
import pathlib
page = pathlib.Path("docs/results.md")
text = page.read_text()
begin, end = "<!-- compare:begin -->", "<!-- compare:end -->"
table = pathlib.Path("docs/results/compare/compare.md").read_text().strip()
head, rest = text.split(begin)
_, tail = rest.split(end)
page.write_text(f"{head}{begin}\n{table}\n{end}{tail}")
PY
echo "docs/results/compare/compare.md and docs/results.md's block rewritten"
