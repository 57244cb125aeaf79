#!/usr/bin/env bash
# Graded cell rows (`domain.cell_rows`) and smaller cells against the default grid, in instructions per pair or
# boundary event (callgrind, deterministic), on four beds of the paper's box (W = 624, Nσ = 1): the uniform bed at
# ε = 0.2 and the separated bed (ε = 0.75 amplitude, ε = 1 rms) under each reading. Each bed is first run
# from its random start (3000 time units uniform, 10⁴ separated) to a snapshot; every variant then runs 300 time
# units from that snapshot with no observer, so the variants differ only in the grid. Per pair or boundary event,
# not per event: finer grids add crossing events, which are part of the cost being compared.
#
#   bench/cell_rows.sh [OUT_DIR]
#
# Prints one line per bed and variant. GRANULAR=path selects a binary (default: a release build of this checkout);
# ONLY=REGEX runs only the variants whose name matches (the default grid is then left out unless it matches).
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-$(mktemp -d)}
mkdir -p "$out"
command -v valgrind >/dev/null || { echo "error: valgrind is not installed (Debian: apt-get install valgrind)" >&2; exit 1; }
bin=${GRANULAR:-}
if [ -z "$bin" ]; then
    cargo build --release --quiet
    bin=target/release/granular
fi
bin=$(realpath "$bin")
python3 - "$bin" "$out" "${ONLY:-}" <<'EOF'
import json, math, re, subprocess, sys

bin, out = sys.argv[1], sys.argv[2]
beds = [
    ("uniform, eps = 0.2, amplitude", ["--set", "scenario.epsilon=0.2"], 3000.0),
    ("separated, eps = 0.75, amplitude", [], 10000.0),
    ("separated, eps = 1, rms", ["--set", "scenario.epsilon=1.0", "--set", 'scenario.wall_velocity="rms"'], 10000.0),
    ("uniform, eps = 0.2, rms", ["--set", "scenario.epsilon=0.2", "--set", 'scenario.wall_velocity="rms"'], 3000.0),
    ("n_sigma = 5, W = 208, eps = 0.75, amplitude", ["--set", "scenario.n_sigma=5.0", "--set", "scenario.width=208.0"],
     3000.0),
]
# Rows: (base, growth, cap); base None is the scene's cell width, cap None the cell width (rows no taller than
# wide), a cap above it lets rows aloft grow taller than wide.
variants = [("default grid", None, None), ("cell_size = 3", None, 3.0), ("cell_size = 1.2", None, 1.2)] + [
    (f"cell_rows = {{ base = {b}, growth = {g} }}", (b, g, None), None)
    for b, g in [(1.0, 1.1), (1.0, 1.25), (1.2, 1.25), (1.5, 1.25), (2.0, 1.25)]
] + [
    (f"cell_rows = {{ base = cell width, growth = {g}, cap = {c} }}", (None, g, c), None)
    for g, c in [(1.1, 1000.0), (1.25, 1000.0), (1.5, 1000.0)]
] + [('cell_rows = "auto"', "auto", None)]
only = sys.argv[3] if len(sys.argv) > 3 else ""
for k, (bed, sets, t0) in enumerate(beds):
    start = f"{out}/bed{k}"
    subprocess.run([bin, "run", "scenes/paper.toml", "--out", start, "--set", f"run.time={t0}", "--set",
                    f"run.snapshot_every={t0}", "--set", "run.equilibrate=0", *sets], check=True, capture_output=True)
    scene = subprocess.run([bin, "config", "show", "scenes/paper.toml", *sets], check=True, capture_output=True,
                           text=True).stdout
    omega = float(re.search(r"^omega = (.*)$", scene, re.M).group(1))
    scene = scene.replace('placement = "random"', f'placement = {{ xyz = "{start}/snapshots/snap_000001.xyz" }}')
    scene = re.sub(r"^region = .*\n", "", scene, flags=re.M)
    # The base where it was at the snapshot's time, so that no disc starts inside it.
    scene = re.sub(r"^phase = .*$", f"phase = {math.fmod(omega * t0, 2 * math.pi)!r}", scene, flags=re.M)
    scene = re.sub(r"\[run\][\s\S]*", "[run]\ntime = 300.0\nobservables = []\n", scene)
    width = float(re.search(r"^cell_size = (.*)$", scene, re.M).group(1))
    # The rows `scenario.cell_rows = "auto"` chooses for this bed.
    chosen = subprocess.run([bin, "config", "show", "scenes/paper.toml", *sets, "--set", 'scenario.cell_rows="auto"'],
                            check=True, capture_output=True, text=True).stdout
    auto = re.search(r"^\[domain\.cell_rows\]\n((?:\w+ = .*\n)+)", chosen, re.M).group(1).strip().replace("\n", ", ")
    for j, (name, rows, cell) in enumerate(variants):
        if only and not re.search(only, name):
            continue
        text = scene
        if cell is not None:
            text = re.sub(r"^cell_size = .*$", f"cell_size = {cell}", text, flags=re.M)
        if rows == "auto":
            text = text.replace("gravity = [0.0, -1.0]\n", f"gravity = [0.0, -1.0]\ncell_rows = {{ {auto} }}\n")
            short = ", ".join(f"{k} {float(v):.4g}" for k, v in (kv.split(" = ") for kv in auto.split(", ")))
            name = f"{name} ({short})"
        elif rows is not None:
            base, growth, cap = rows
            spec = f"base = {width if base is None else base}, growth = {growth}" + (f", cap = {cap}" if cap else "")
            text = text.replace("gravity = [0.0, -1.0]\n", f"gravity = [0.0, -1.0]\ncell_rows = {{ {spec} }}\n")
        tag = f"{out}/bed{k}_variant{j}"
        open(f"{tag}.toml", "w").write(text)
        subprocess.run(["valgrind", "--tool=callgrind", f"--callgrind-out-file={tag}.cg", bin, "run", f"{tag}.toml",
                        "--out", tag], check=True, capture_output=True)
        total = int(re.search(r"^(?:summary|totals): (\d+)", open(f"{tag}.cg").read(), re.M).group(1))
        events = json.load(open(f"{tag}/summary.json"))["events"]
        pair_bnd = events["pair"] + events["boundary"]
        print(f"{bed} | {name}: {total / pair_bnd:.0f} instructions per pair or boundary event "
              f"({pair_bnd} pair and boundary events, {events['cell']} crossings)", flush=True)
EOF
