//! VTK XML output for ParaView: one file per snapshot as PolyData (`.vtp`, discs as vertices) and as an
//! UnstructuredGrid of vertex cells (`.vtu`, which meshio and every VTK reader also open), and a `.pvd` collection
//! that lists the `.vtp` files with their times. Point data: `id`, `radius`, `mass`, `velocity`, and for rough discs
//! `omega` (the angular velocity, counter-clockwise positive; a sphere's three components).

use crate::types::math::{Spin, Vector, spin_components};
use std::fmt::Write as _;

/// One disc: position, velocity, radius, mass.
pub type DiscRow = (Vector, Vector, f64, f64);

fn arrays(rows: &[DiscRow], omega: &[Spin]) -> (String, String) {
    let mut points = String::with_capacity(rows.len() * 48);
    let mut data = String::with_capacity(rows.len() * 96);
    for (p, _, _, _) in rows {
        super::triple(&mut points, p);
    }
    let _ = write!(data, "<DataArray type=\"Int64\" Name=\"id\" format=\"ascii\">");
    for i in 0..rows.len() {
        let _ = write!(data, "{i} ");
    }
    data.push_str("</DataArray>\n");
    for (name, pick) in [("radius", 2usize), ("mass", 3)] {
        let _ = write!(data, "<DataArray type=\"Float64\" Name=\"{name}\" format=\"ascii\">");
        for r in rows {
            let _ = write!(data, "{:.17e} ", if pick == 2 { r.2 } else { r.3 });
        }
        data.push_str("</DataArray>\n");
    }
    data.push_str("<DataArray type=\"Float64\" Name=\"velocity\" NumberOfComponents=\"3\" format=\"ascii\">");
    for (_, v, _, _) in rows {
        super::triple(&mut data, v);
    }
    data.push_str("</DataArray>\n");
    if !omega.is_empty() {
        let components = spin_components(&omega[0]).len();
        if components == 1 {
            let _ = write!(data, "<DataArray type=\"Float64\" Name=\"omega\" format=\"ascii\">");
        } else {
            let _ = write!(
                data,
                "<DataArray type=\"Float64\" Name=\"omega\" NumberOfComponents=\"{components}\" format=\"ascii\">"
            );
        }
        for w in omega.iter().flat_map(spin_components) {
            let _ = write!(data, "{w:.17e} ");
        }
        data.push_str("</DataArray>\n");
    }
    (points, data)
}

fn cells(n: usize) -> (String, String) {
    let mut conn = String::with_capacity(n * 8);
    let mut offs = String::with_capacity(n * 8);
    for i in 0..n {
        let _ = write!(conn, "{i} ");
        let _ = write!(offs, "{} ", i + 1);
    }
    (conn, offs)
}

/// A `.vtp` PolyData file of the discs at `time`.
///
/// ```
/// use granular::output::vtk::{collection, polydata};
///
/// let rows = [([1.0, 2.0], [0.5, 0.0], 0.5, 1.0), ([3.0, 2.0], [-0.5, 0.0], 0.5, 1.0)];
/// let vtp = polydata(0.25, &rows);
/// assert!(vtp.contains("<Piece NumberOfPoints=\"2\""));
/// let pvd = collection(&[(0.25, "snap_000000.vtp".into())]);
/// assert!(pvd.contains("timestep=\"2.50000000000000000e-1\"") && pvd.contains("file=\"snap_000000.vtp\""));
/// ```
pub fn polydata(time: f64, rows: &[DiscRow]) -> String {
    polydata_with_spin(time, rows, &[])
}

/// [`polydata`] with an `omega` point array of each disc's angular velocity (none when `omega` is empty).
pub fn polydata_with_spin(time: f64, rows: &[DiscRow], omega: &[Spin]) -> String {
    let n = rows.len();
    let (points, data) = arrays(rows, omega);
    let (conn, offs) = cells(n);
    format!(
        "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" \
         header_type=\"UInt64\">\n<PolyData>\n<FieldData><DataArray type=\"Float64\" Name=\"TimeValue\" \
         NumberOfTuples=\"1\" format=\"ascii\">{time:.17e}</DataArray></FieldData>\n\
         <Piece NumberOfPoints=\"{n}\" NumberOfVerts=\"{n}\" NumberOfLines=\"0\" NumberOfStrips=\"0\" \
         NumberOfPolys=\"0\">\n<Points><DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">{points}\
         </DataArray></Points>\n<PointData Scalars=\"radius\" Vectors=\"velocity\">\n{data}</PointData>\n<Verts>\n\
         <DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">{conn}</DataArray>\n\
         <DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">{offs}</DataArray>\n</Verts>\n</Piece>\n\
         </PolyData>\n</VTKFile>\n"
    )
}

/// A `.vtu` UnstructuredGrid file of the discs at `time`, one vertex cell (VTK type 1) per disc.
pub fn unstructured(time: f64, rows: &[DiscRow]) -> String {
    unstructured_with_spin(time, rows, &[])
}

/// [`unstructured`] with an `omega` point array (none when `omega` is empty).
pub fn unstructured_with_spin(time: f64, rows: &[DiscRow], omega: &[Spin]) -> String {
    let n = rows.len();
    let (points, data) = arrays(rows, omega);
    let (conn, offs) = cells(n);
    let types = "1 ".repeat(n);
    format!(
        "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" \
         header_type=\"UInt64\">\n<UnstructuredGrid>\n<FieldData><DataArray type=\"Float64\" Name=\"TimeValue\" \
         NumberOfTuples=\"1\" format=\"ascii\">{time:.17e}</DataArray></FieldData>\n\
         <Piece NumberOfPoints=\"{n}\" NumberOfCells=\"{n}\">\n<Points><DataArray type=\"Float64\" \
         NumberOfComponents=\"3\" format=\"ascii\">{points}</DataArray></Points>\n\
         <PointData Scalars=\"radius\" Vectors=\"velocity\">\n{data}</PointData>\n<Cells>\n\
         <DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">{conn}</DataArray>\n\
         <DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">{offs}</DataArray>\n\
         <DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">{types}</DataArray>\n</Cells>\n</Piece>\n\
         </UnstructuredGrid>\n</VTKFile>\n"
    )
}

/// A `.pvd` collection of (time, file name) entries, for ParaView's time series.
pub fn collection(entries: &[(f64, String)]) -> String {
    let mut s = String::from(
        "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"1.0\" byte_order=\"LittleEndian\">\n\
         <Collection>\n",
    );
    for (t, file) in entries {
        let _ = writeln!(s, "<DataSet timestep=\"{t:.17e}\" group=\"\" part=\"0\" file=\"{file}\"/>");
    }
    s.push_str("</Collection>\n</VTKFile>\n");
    s
}
