#!/usr/bin/env python3
"""The vibrated bed in granular and in LAMMPS (soft discs or spheres, GRANULAR package), side by side.

    python3 bench/lammps_vibrated_bed.py [--scene examples/vibrated_bed.toml] [--time 100] [--equilibrate 20]
                                         [--granular-time T]

A scene of spheres (three components in domain.size, gravity along −z, periodic along y, such as
examples/vibrated_bed_3d.toml) runs the same comparison in three dimensions: LAMMPS then runs soft spheres in a box
periodic in y, and the result goes to `bench/out/lammps_comparison_3d.json` (discs: `lammps_comparison.json`).

A scenario scene (`scenes/paper.toml`, the paper's bed A) is expanded with `granular config show` first; its TC
guard (a contact time of 10⁻⁴) has no soft-disc counterpart and is left out of the LAMMPS run, whose contacts
cannot collapse. granular may run longer than LAMMPS (`--granular-time`, default the larger of the LAMMPS time and
2000) so that its start-up is not what is timed; both rates are simulated time per CPU second.

Both codes run the scene's bed for the same simulated time on one core. granular runs it event-driven with hard
discs; LAMMPS runs soft frictionless Hookean discs (`pair_style gran/hooke`, `fix wall/gran ... wiggle` for the
base), with the stiffness chosen so that the largest overlap stays below 1% of σ and the damping chosen so that
the normal restitution equals the scene's. The script reports simulated time per CPU second for both and the bed
temperature T = 2 KE/(d N) each finds (d the dimension: KE/N for discs), with block-averaged standard errors, and
writes `bench/out/lammps_comparison.json` (`lammps_comparison_3d.json` for spheres).

It installs LAMMPS (Debian package `lammps`) when `lmp` is missing, and builds granular with cargo. It is not part
of the test command. Only the Python standard library is used.
"""

import argparse
import json
import math
import os
import resource
import shutil
import subprocess
import sys
import tomllib
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
OUT = ROOT / "bench" / "out"


def cpu_of_children():
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def run_timed(cmd, **kw):
    """Run cmd, return (cpu seconds, completed process)."""
    before = cpu_of_children()
    done = subprocess.run(cmd, check=True, capture_output=True, text=True, **kw)
    return cpu_of_children() - before, done


def block_average(xs, blocks=20):
    """Mean and standard error from `blocks` contiguous blocks (the series is correlated)."""
    n = len(xs) // blocks
    if n == 0:
        return float("nan"), float("nan")
    means = [sum(xs[k * n:(k + 1) * n]) / n for k in range(blocks)]
    m = sum(means) / blocks
    var = sum((b - m) ** 2 for b in means) / (blocks - 1)
    return m, math.sqrt(var / blocks)


def find_lammps():
    for name in ("lmp", "lmp_serial", "lmp_mpi"):
        path = shutil.which(name)
        if path:
            return path
    print("LAMMPS not found: installing the Debian package `lammps` ...", file=sys.stderr)
    sudo = [] if os.geteuid() == 0 else ["sudo"]
    env = dict(os.environ, DEBIAN_FRONTEND="noninteractive")
    subprocess.run(sudo + ["apt-get", "update"], check=True, env=env)
    subprocess.run(sudo + ["apt-get", "install", "-y", "lammps"], check=True, env=env)
    path = shutil.which("lmp")
    if not path:
        sys.exit("error: `apt-get install lammps` did not provide `lmp`")
    return path


def expanded_scene(scene_path, exe):
    """The scene's tables; a scenario is expanded to them by `granular config show`."""
    scene = tomllib.loads(scene_path.read_text())
    if "scenario" in scene:
        shown = subprocess.run([str(exe), "config", "show", str(scene_path)], check=True, capture_output=True,
                               text=True)
        scene = tomllib.loads(shown.stdout)
    return scene


def restitution_of(collision):
    """The constant restitution of a `constant` rule, or of the one a `tc` guard wraps."""
    if collision["type"] == "constant":
        return collision["restitution"]
    if collision["type"] == "tc" and collision.get("inner", {}).get("type") == "constant":
        return collision["inner"]["restitution"]
    return None


def bed_parameters(scene):
    """The bed the scene describes: one species of discs or spheres, a vibrating base, two flat side walls along x,
    gravity along the last axis (y for discs, z for spheres, whose y is the periodic depth)."""
    (species,) = scene["particles"]
    base = [b for b in scene["boundary"] if b["type"] == "vibrating_base"]
    walls = [b for b in scene["boundary"] if b["type"] == "wall"]
    e = restitution_of(scene["collision"])
    if len(base) != 1 or len(walls) != 2 or e is None:
        sys.exit("error: the scene must have one vibrating_base, two walls and a constant restitution "
                 "(optionally inside a tc guard)")
    xs = sorted(w["point"][0] for w in walls)
    size = scene["domain"]["size"]
    dims = len(size)
    if dims == 3 and "y" not in scene["domain"].get("periodic", []):
        sys.exit("error: a scene of spheres must be periodic along y (its depth)")
    return {
        "dims": dims,
        "depth": size[1] if dims == 3 else None,
        "n": species["count"],
        "radius": species.get("radius", 0.5),
        "mass": species.get("mass", 1.0),
        "restitution": e,
        "base_restitution": base[0].get("restitution", 1.0),
        "amplitude": base[0]["amplitude"],
        "omega": base[0]["omega"],
        "g": -scene["domain"]["gravity"][dims - 1],
        "x_lo": xs[0],
        "x_hi": xs[1],
        "height": size[dims - 1],
    }


def damping(e, stiffness, meff):
    """Viscous damping γ (force −m_eff γ v_n) that gives restitution e for a Hookean contact of stiffness k."""
    if e >= 1.0:
        return 0.0
    w0 = math.sqrt(stiffness / meff)
    le = math.log(e)
    return -2.0 * w0 * le / math.sqrt(math.pi**2 + le**2)


def lattice(p):
    """Start positions: a square (discs) or cubic (spheres, y periodic) lattice 1.2 σ apart above the base."""
    d = 2 * p["radius"]
    spacing = 1.2 * d
    per_row = int((p["x_hi"] - p["x_lo"] - d) / spacing)
    per_depth = max(1, int(p["depth"] / spacing)) if p["dims"] == 3 else 1
    sites = []
    for k in range(p["n"]):
        layer, rest = divmod(k, per_row * per_depth)
        row, col = divmod(rest, per_row)
        x = p["x_lo"] + d + col * spacing
        up = p["amplitude"] + d + layer * spacing
        sites.append((x, (row + 0.5) * p["depth"] / per_depth, up) if p["dims"] == 3 else (x, up, 0.0))
    return sites


def lammps_input(p, kn, dt, equilibrate, time, every, seed):
    """Soft frictionless discs (or spheres) in the scene's bed: the base is the plane y = 0 (z = 0), the side walls
    x = x_lo and x_hi; spheres are periodic along y."""
    m = p["mass"]
    gamma_pair = damping(p["restitution"], kn, m / 2)
    gamma_base = damping(p["base_restitution"], kn, m)
    period = 2 * math.pi / p["omega"]
    three = p["dims"] == 3
    kind, up = ("spheres", "z") if three else ("discs", "y")
    box = f"0 {p['depth']} -1 {p['height']}" if three else f"-1 {p['height']} -0.5 0.5"
    lines = [
        f"# Generated by bench/lammps_vibrated_bed.py: soft frictionless {kind} in the granular scene's vibrated bed.",
        "units lj",
        f"dimension {p['dims']}",
        "atom_style sphere",
        "boundary f p fm" if three else "boundary f fm p",
        "comm_modify vel yes",
        f"region box block {p['x_lo'] - 1} {p['x_hi'] + 1} {box}",
        "create_box 1 box",
    ]
    lines += [f"create_atoms 1 single {x} {y} {z}" for x, y, z in lattice(p)]
    lines += [
        f"set type 1 diameter {2 * p['radius']}",
        f"set type 1 mass {m}",
        f"velocity all create 10.0 {seed} dist gaussian",
        *([] if three else ["velocity all set NULL NULL 0.0"]),
        # Kn, Kt, γn, γt, μ, dampflag: no tangential force (smooth grains).
        f"pair_style gran/hooke {kn} 0.0 {gamma_pair} 0.0 0.0 0",
        "pair_coeff * *",
        "neighbor 0.3 bin",
        "neigh_modify delay 0 every 1 check yes",
        f"timestep {dt}",
        *(["fix integrate all nve/sphere"] if three else ["fix integrate all nve/sphere disc", "fix flat all enforce2d"]),
        f"fix gravity all gravity {p['g']} vector {'0 0 -1' if three else '0 -1 0'}",
        f"fix base all wall/gran hooke {kn} 0.0 {gamma_base} 0.0 0.0 0 {up}plane 0.0 NULL "
        f"wiggle {up} {p['amplitude']} {period}",
        f"fix sides all wall/gran hooke {kn} 0.0 0.0 0.0 0.0 0 xplane {p['x_lo']} {p['x_hi']}",
        "compute ke all ke",
        "thermo_style custom step time c_ke",
        "thermo_modify norm no lost error",
        f"thermo {max(1, round(every / dt))}",
        f"run {round(equilibrate / dt)}",
        f"run {round(time / dt)}",
    ]
    return "\n".join(lines) + "\n"


def parse_thermo(log, start_time):
    """(time, KE) rows of the thermo output after `start_time`."""
    rows = []
    for line in log.splitlines():
        parts = line.split()
        if len(parts) == 3:
            try:
                int(parts[0])
                row = tuple(float(x) for x in parts[1:])
            except ValueError:
                continue
            if row[0] >= start_time:
                rows.append(row)
    return rows


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--scene", default=str(ROOT / "examples" / "vibrated_bed.toml"))
    ap.add_argument("--time", type=float, default=100.0, help="simulated time measured (after equilibration)")
    ap.add_argument("--equilibrate", type=float, default=20.0)
    ap.add_argument("--steps-per-contact", type=float, default=50.0, help="LAMMPS time steps per contact time")
    ap.add_argument("--granular-time", type=float, default=None,
                    help="simulated time granular runs (default: the larger of LAMMPS's and 2000)")
    args = ap.parse_args()
    scene = Path(args.scene)
    subprocess.run(["cargo", "build", "--release", "--quiet"], cwd=ROOT, check=True)
    exe = ROOT / "target" / "release" / "granular"
    p = bed_parameters(expanded_scene(scene, exe))
    OUT.mkdir(parents=True, exist_ok=True)
    lmp = find_lammps()
    dims = p["dims"]
    tag = "_3d" if dims == 3 else ""
    kind = "spheres" if dims == 3 else "discs"

    # granular first: its bed temperature sets the impact speeds the soft contacts must resist.
    total = args.equilibrate + args.time
    total_g = args.granular_time if args.granular_time is not None else max(total, 2000.0)
    gdir = OUT / f"granular_run{tag}"
    cpu_g, _ = run_timed([
        str(exe), "run", str(scene), "--out", str(gdir),
        "--set", f"run.time={total_g}", "--set", f"run.equilibrate={args.equilibrate}",
        "--set", "run.sample_every=0.5", "--set", f"run.snapshot_every={total_g}", "--set", "run.observables=[]",
    ])
    summary = json.loads((gdir / "summary.json").read_text())
    t_g = summary["observables"]["temperature"]
    sim_g = summary["sim_time"]

    # Stiffness: the fastest impact (base speed aω plus 6 thermal speeds) compresses a wall contact (m_eff = m,
    # the stiffer requirement) by at most 1% of σ: δ = v √(m/k).
    d = 2 * p["radius"]
    v_max = p["amplitude"] * p["omega"] + 6.0 * math.sqrt(t_g["mean"] / p["mass"])
    kn = p["mass"] * (v_max / (0.01 * d)) ** 2
    t_contact = math.pi * math.sqrt(p["mass"] / 2 / kn)
    dt = t_contact / args.steps_per_contact
    text = lammps_input(p, kn, dt, args.equilibrate, args.time, 0.5, 12345)
    (OUT / f"in.vibrated_bed{tag}").write_text(text)
    env = dict(os.environ, OMP_NUM_THREADS="1")
    cpu_l, done = run_timed([lmp, "-in", f"in.vibrated_bed{tag}", "-log", f"log{tag}.lammps", "-screen", "none"],
                            cwd=OUT, env=env)
    log = (OUT / f"log{tag}.lammps").read_text()
    rows = parse_thermo(log, args.equilibrate)
    if not rows:
        sys.exit(f"error: no thermo output in bench/out/log{tag}.lammps")
    # T = 2 KE / (d N), granular's temperature (the mean over the axes of m v²).
    t_l, se_l = block_average([2.0 * r[1] / (dims * p["n"]) for r in rows])
    sim_l = total

    result = {
        "scene": str(scene.relative_to(ROOT) if scene.is_relative_to(ROOT) else scene),
        **({"discs": p["n"]} if dims == 2 else {}),
        "particles": p["n"],
        "dimensions": dims,
        "simulated_time": total,
        "granular": {
            "simulated_time": sim_g,
            "cpu_seconds": cpu_g,
            "sim_time_per_cpu_second": sim_g / cpu_g,
            "temperature": t_g["mean"],
            "temperature_stderr": t_g["stderr"],
            "events": summary["events"],
        },
        "lammps": {
            "executable": lmp,
            "cpu_seconds": cpu_l,
            "sim_time_per_cpu_second": sim_l / cpu_l,
            "temperature": t_l,
            "temperature_stderr": se_l,
            "stiffness": kn,
            "timestep": dt,
            "steps": round(total / dt),
            "contact_time": t_contact,
            "design_impact_speed": v_max,
            "design_overlap_sigma": 0.01,
        },
    }
    result["speed_ratio"] = result["granular"]["sim_time_per_cpu_second"] / result["lammps"]["sim_time_per_cpu_second"]
    diff = t_g["mean"] - t_l
    sigma = math.hypot(t_g["stderr"], se_l)
    result["temperature_difference"] = diff
    result["temperature_difference_sigma"] = diff / sigma if sigma > 0 else float("nan")
    (OUT / f"lammps_comparison{tag}.json").write_text(json.dumps(result, indent=2) + "\n")
    print(f"scene {result['scene']}: {p['n']} {kind}, {total:g} time units in LAMMPS and {sim_g:g} in granular "
          f"(T averaged after {args.equilibrate:g})")
    print(f"{'code':<10} {'CPU s':>10} {'sim time / CPU s':>18} {'T':>18}")
    for name in ("granular", "lammps"):
        r = result[name]
        print(f"{name:<10} {r['cpu_seconds']:>10.2f} {r['sim_time_per_cpu_second']:>18.4g} "
              f"{r['temperature']:>10.3f} ± {r['temperature_stderr']:.3f}")
    print(f"granular is {result['speed_ratio']:.0f}x faster in simulated time per CPU second; "
          f"T differs by {diff:.3f} ({result['temperature_difference_sigma']:.1f} σ)")
    print(f"LAMMPS: k_n = {kn:.4g}, dt = {dt:.3g} ({args.steps_per_contact:g} steps per contact time), "
          f"{result['lammps']['steps']} steps; an impact at {v_max:.1f} (aω + 6 thermal speeds) overlaps 1% of σ")


if __name__ == "__main__":
    main()
