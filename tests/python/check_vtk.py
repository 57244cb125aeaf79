"""Open granular's VTK snapshots with meshio (the .vtu twin of each snapshot) and check the .vtp and the .pvd
collection as VTK XML: same discs, positions, velocities and radii as the extended-XYZ file of the same snapshot.

Usage: python3 tests/python/check_vtk.py SNAPSHOTS_DIR
"""
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import meshio


def xyz_rows(path):
    with open(path) as f:
        n = int(f.readline())
        f.readline()
        return [[float(v) for v in f.readline().split()] for _ in range(n)]


def check(folder):
    folder = Path(folder)
    pvd = ET.parse(folder / "snapshots.pvd").getroot()
    sets = pvd.find("Collection").findall("DataSet")
    assert sets, "empty .pvd collection"
    times = [float(d.get("timestep")) for d in sets]
    assert times == sorted(times), times
    for d in sets:
        vtp = folder / d.get("file")
        rows = xyz_rows(vtp.with_suffix(".xyz"))
        n = len(rows)
        piece = ET.parse(vtp).getroot().find("PolyData").find("Piece")
        assert int(piece.get("NumberOfPoints")) == n and int(piece.get("NumberOfVerts")) == n, vtp
        names = [a.get("Name") for a in piece.find("PointData").findall("DataArray")]
        assert {"id", "radius", "mass", "velocity"} <= set(names), names

        mesh = meshio.read(vtp.with_suffix(".vtu"))
        assert mesh.points.shape == (n, 3), mesh.points.shape
        assert mesh.cells[0].type == "vertex" and len(mesh.cells[0].data) == n
        for i in (0, n // 2, n - 1):
            # x, y, z and the velocity's three components (z = 0 for discs).
            assert all(abs(mesh.points[i][a] - rows[i][1 + a]) < 1e-12 for a in range(3)), (mesh.points[i], rows[i])
            assert all(abs(mesh.point_data["velocity"][i][a] - rows[i][4 + a]) < 1e-12 for a in range(3))
            assert abs(mesh.point_data["radius"][i] - rows[i][7]) < 1e-15
        print(f"{vtp.name}: meshio reads {n} particles from the .vtu twin; .vtp and .pvd are valid VTK XML")


if __name__ == "__main__":
    for p in sys.argv[1:]:
        check(p)
