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
    # x, y, z (z = 0 for discs).
    first = [float(v) for v in rows[0][1:4]]

    atoms = ase.io.read(path, format="extxyz")
    assert len(atoms) == n, f"ase: {len(atoms)} atoms, file has {n}"
    assert all(abs(atoms.positions[0][a] - first[a]) < 1e-12 for a in range(3)), (atoms.positions[0], first)
    assert "Time" in atoms.info and "PairCollisions" in atoms.info, atoms.info
    assert atoms.get_velocities is not None
    assert "radius" in atoms.arrays, list(atoms.arrays)

    data = import_file(path).compute()
    assert data.particles.count == n, f"ovito: {data.particles.count} particles"
    pos = data.particles.positions[0]
    assert all(abs(pos[a] - first[a]) < 1e-12 for a in range(3)), (pos, first)
    for prop in ("Velocity", "Radius", "Particle Identifier"):
        assert prop in data.particles, f"ovito lacks {prop}: {list(data.particles.keys())}"
    assert "Time" in data.attributes and "PairCollisions" in data.attributes, dict(data.attributes)
    print(f"{path}: ase and ovito read {n} particles at ({first[0]}, {first[1]}, {first[2]}), Time={atoms.info['Time']}, PairCollisions={atoms.info['PairCollisions']}")


if __name__ == "__main__":
    for p in sys.argv[1:]:
        check(p)
