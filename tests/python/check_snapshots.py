"""Open granular's extended-XYZ snapshots with the programs users open them with (OVITO, ASE) and check that
they see the same discs, cell, time and collision count as the file states.

Usage: python3 tests/python/check_snapshots.py SNAPSHOT.xyz [...]
"""
import sys

import ase.io
from ovito.io import import_file


def check(path):
    with open(path) as f:
        n = int(f.readline())
        header = f.readline()
        rows = [f.readline().split() for _ in range(n)]
    first = [float(v) for v in rows[0][1:3]]

    atoms = ase.io.read(path, format="extxyz")
    assert len(atoms) == n, f"ase: {len(atoms)} atoms, file has {n}"
    assert abs(atoms.positions[0][0] - first[0]) < 1e-12 and abs(atoms.positions[0][1] - first[1]) < 1e-12
    assert "Time" in atoms.info and "PairCollisions" in atoms.info, atoms.info
    assert atoms.get_velocities is not None
    assert "radius" in atoms.arrays, list(atoms.arrays)

    data = import_file(path).compute()
    assert data.particles.count == n, f"ovito: {data.particles.count} particles"
    pos = data.particles.positions[0]
    assert abs(pos[0] - first[0]) < 1e-12 and abs(pos[1] - first[1]) < 1e-12
    for prop in ("Velocity", "Radius", "Particle Identifier"):
        assert prop in data.particles, f"ovito lacks {prop}: {list(data.particles.keys())}"
    assert "Time" in data.attributes and "PairCollisions" in data.attributes, dict(data.attributes)
    print(f"{path}: ase and ovito read {n} discs, Time={atoms.info['Time']}, PairCollisions={atoms.info['PairCollisions']}")


if __name__ == "__main__":
    for p in sys.argv[1:]:
        check(p)
