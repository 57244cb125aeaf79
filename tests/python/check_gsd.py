"""Open granular's GSD trajectories with the programs users open them with (gsd, freud, OVITO) and check them
against the run's own files. Criteria, fixed before the runs:

- every frame of RUN/snapshots/trajectory.gsd holds the N, box and discs of the XYZ snapshot of the same number:
  positions (stored relative to the box centre, HOOMD's convention) and velocities within 1e-6 of the stored
  value's magnitude (at least 1; single precision rounds at 6e-8 of it), diameters 2R and masses exact in single
  precision, dimensions 2 and Lz = 0 for discs, 3 for spheres;
- freud's g(r) of the frames of the trajectory from `equilibrate` on, against granular's pair_distribution.csv,
  from the same run: every bin from r = 1.05 to r_max where granular's error is finite agrees within
  4 combined standard errors plus 2% (freud samples only the snapshots, granular every sample: the error of
  freud's curve is taken from the spread of its frames);
- OVITO's GSD importer reads N and the first position;
- a trajectory killed with SIGKILL while the run writes frames opens with gsd and holds at least as many
  frames as the XYZ files on disk.

Usage: python3 tests/python/check_gsd.py BINARY SCENE OUT_DIR
"""
import glob
import os
import signal
import subprocess
import sys
import time

import freud
import gsd.hoomd
import numpy as np
from ovito.io import import_file


def xyz_frame(path):
    with open(path) as f:
        n = int(f.readline())
        f.readline()
        rows = np.array([[float(v) for v in f.readline().split()[:9]] for _ in range(n)])
    return rows  # id, x, y, z, vx, vy, vz, radius, mass


def check_frames(run):
    traj = os.path.join(run, "snapshots", "trajectory.gsd")
    with gsd.hoomd.open(traj) as t:
        frames = len(t)
        xyz = sorted(glob.glob(os.path.join(run, "snapshots", "snap_*.xyz")))
        assert frames == len(xyz), f"{frames} GSD frames, {len(xyz)} XYZ snapshots"
        origin = t[0].log["granular/origin"][0]
        d = len(origin)
        for k, path in enumerate(xyz):
            f, rows = t[k], xyz_frame(path)
            box = f.configuration.box
            assert f.configuration.dimensions == d and (d == 3 or box[2] == 0.0), (f.configuration.dimensions, box)
            assert f.particles.N == len(rows), (f.particles.N, len(rows))
            centre = origin + 0.5 * box[:d]
            stored_pos, stored_vel = f.particles.position[:, :d], f.particles.velocity[:, :d]
            for stored, got, want, what in [
                (stored_pos, stored_pos + centre, rows[:, 1:1 + d], "position"),
                (stored_vel, stored_vel, rows[:, 4:4 + d], "velocity"),
            ]:
                err = np.max(np.abs(got - want) / np.maximum(1.0, np.abs(stored)))
                assert err < 1e-6, f"frame {k} {what}: relative error {err}"
            assert np.all(f.particles.diameter == np.float32(2 * rows[:, 7])), f"frame {k} diameter"
            assert np.all(f.particles.mass == np.float32(rows[:, 8])), f"frame {k} mass"
    print(f"{traj}: gsd reads {frames} frames ({d}D), each the XYZ snapshot's N, box, positions and velocities")
    return traj


def check_rdf(run, traj, equilibrate):
    table = np.genfromtxt(os.path.join(run, "pair_distribution.csv"), delimiter=",", names=True)
    r, g, e = table["r"], table["g"], table["stderr"]
    width = r[1] - r[0]
    r_max = r[-1] + 0.5 * width
    curves = []
    with gsd.hoomd.open(traj) as t:
        for f in t:
            if f.log["time"][0] < equilibrate:
                continue
            d = int(f.configuration.dimensions)
            box = freud.box.Box.from_box(f.configuration.box, dimensions=d)
            rdf = freud.density.RDF(bins=len(r), r_max=r_max, normalization_mode="finite_size")
            rdf.compute(system=(box, f.particles.position))
            curves.append(rdf.rdf)
    curves = np.array(curves)
    mean, err = curves.mean(axis=0), curves.std(axis=0, ddof=1) / np.sqrt(len(curves))
    use = (r >= 1.05) & np.isfinite(e)
    dev = np.abs(mean[use] - g[use])
    allowed = 4 * np.sqrt(err[use] ** 2 + e[use] ** 2) + 0.02 * np.abs(g[use])
    worst = np.argmax(dev / allowed)
    assert np.all(dev <= allowed), f"freud g(r) against granular's at r = {r[use][worst]}: {mean[use][worst]} vs {g[use][worst]}"
    print(f"freud g(r) over {len(curves)} frames meets granular's pair_distribution in {use.sum()} bins "
          f"(largest deviation {np.max(dev / allowed):.2f} of the allowed)")


def check_ovito(traj):
    pipeline = import_file(traj)
    with gsd.hoomd.open(traj) as t:
        frames = len(t)
        assert pipeline.source.num_frames == frames, (pipeline.source.num_frames, frames)
        for k in (0, frames - 1):
            data = pipeline.compute(k)
            n, first = t[k].particles.N, t[k].particles.position[0]
            assert data.particles.count == n, f"ovito frame {k}: {data.particles.count} particles, file has {n}"
            assert np.allclose(data.particles.positions[0][:2], first[:2]), (k, data.particles.positions[0], first)
            for prop in ("Velocity", "Radius", "Mass"):
                assert prop in data.particles, f"ovito frame {k} lacks {prop}: {list(data.particles.keys())}"
    print(f"{traj}: ovito reads {frames} frames of {n} particles with velocity, radius and mass")


def check_killed(binary, scene, out):
    proc = subprocess.Popen(
        [binary, "run", scene, "--out", out, "--set", "run.time=20000", "--set", "run.snapshot_every=0.5",
         "--set", 'run.snapshot_format=["xyz", "gsd"]'],
        stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    start = time.time()
    while len(glob.glob(os.path.join(out, "snapshots", "snap_*.xyz"))) < 20 and time.time() - start < 60:
        time.sleep(0.01)
    proc.send_signal(signal.SIGKILL)
    proc.wait()
    xyz = len(glob.glob(os.path.join(out, "snapshots", "snap_*.xyz")))
    with gsd.hoomd.open(os.path.join(out, "snapshots", "trajectory.gsd")) as t:
        frames = len(t)
        assert frames >= xyz >= 20, f"killed: {frames} GSD frames, {xyz} XYZ files"
        assert t[frames - 1].particles.N == t[0].particles.N
    print(f"a run killed with SIGKILL after {xyz} snapshots: its trajectory opens with {frames} frames")


if __name__ == "__main__":
    binary, scene, out = sys.argv[1:4]
    run = os.path.join(out, "gsd_run")
    subprocess.run(
        [binary, "run", scene, "--out", run, "--set", "run.snapshot_every=2",
         "--set", 'run.snapshot_format=["xyz", "gsd"]', "--set", 'run.observables=["pair_distribution"]'],
        check=True, stdout=subprocess.DEVNULL)
    traj = check_frames(run)
    check_rdf(run, traj, equilibrate=20.0)
    check_ovito(traj)
    check_killed(binary, scene, os.path.join(out, "gsd_killed"))
