#!/usr/bin/env bash
# Regenerates the files docs/results.md quotes that are cheap to make, and the page's blocks from them
# (tests/results_page.rs checks the page against these files):
#   docs/results/compare/compare.md   granular compare-bases examples/vibrated_bed.toml (4 replicas per base, ~3 s)
# and, with `--report DIR` (the folder of a finished full `granular reproduce --out DIR`, about 1 h 40 min on 2
# cores), the reproduction's report and the default reading's plots:
#   docs/results/report.md            DIR/report.md, whole; the page's reproduce block is it (GRANULAR_BLESS)
#   docs/results/reproduce/*.svg      DIR/*.svg under 200 KB, the plots the report names (the space-time map, the
#                                     Welch map, the spectrum, the interface and regions over time, 0.4–1.7 MB
#                                     each, stay in DIR)
# The phase map (docs/phase_diagram/) is made by `granular phase-diagram --out DIR` (about 1 h 40 min on 2 cores).
#
#   docs/results/make.sh [--report DIR]
set -euo pipefail
report=""
if [ "${1:-}" = "--report" ]; then
    report=${2:?--report needs the folder of a full reproduce run}
    [ -f "$report/report.md" ] || { echo "--report $report: no report.md there (is the run finished?)" >&2; exit 2; }
    grep -q "^Mode: full;" "$report/report.md" || { echo "--report $report: not a full run's report" >&2; exit 2; }
    report=$(cd "$report" && pwd)
elif [ $# -gt 0 ]; then
    echo "usage: docs/results/make.sh [--report DIR]" >&2
    exit 2
fi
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
if [ -n "$report" ]; then
    cp "$report/report.md" docs/results/report.md
    rm -rf docs/results/reproduce
    mkdir -p docs/results/reproduce
    find "$report" -maxdepth 1 -name '*.svg' -size -200k -exec cp {} docs/results/reproduce/ \;
    GRANULAR_BLESS=1 cargo test --release --quiet --test results_page the_reproduction_is_the_last_full_run
    echo "docs/results/report.md, docs/results/reproduce/ and docs/results.md's reproduce block rewritten"
fi
