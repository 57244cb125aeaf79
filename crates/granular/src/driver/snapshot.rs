//! Snapshots: each disc's state as extended XYZ and VTK, and the run's `snapshots/` folder with its collection.

use super::*;
use crate::types::DiscState;

/// What a snapshot holds: the frame's header and each disc's position, velocity, radius and mass now.
fn snapshot_rows(sim: &dyn SimView) -> (xyz::FrameInfo, Vec<vtk::DiscRow>, Vec<f64>) {
    let d = sim.domain();
    let info = xyz::FrameInfo {
        time: sim.time(),
        pair_collisions: sim.counters().pair,
        origin: d.origin,
        length: d.length,
        periodic: d.periodic,
    };
    let rows = (0..sim.len())
        .map(|i| {
            let DiscState { pos: p, vel: v, .. } = sim.state_of(i);
            let (r, m) = sim.radius_mass(i);
            (p, v, r, m)
        })
        .collect();
    let omega = if sim.is_rough() { (0..sim.len()).map(|i| sim.angular_velocity(i)).collect() } else { vec![] };
    (info, rows, omega)
}

/// Write one snapshot of `sim` to `path`, in the format its extension names: `.xyz` (extended XYZ, as in a run's
/// `snapshots/`), `.vtp` (VTK polydata) or `.vtu` (VTK unstructured grid).
pub fn write_snapshot(path: &Path, sim: &dyn SimView) -> Result<(), RunError> {
    let (info, rows, omega) = snapshot_rows(sim);
    let text = match path.extension().and_then(|e| e.to_str()) {
        Some("xyz") => xyz::format_frame_with_spin(rows.len(), &info, |i| rows[i], &omega),
        Some("vtp") => vtk::polydata_with_spin(sim.time(), &rows, &omega),
        Some("vtu") => vtk::unstructured_with_spin(sim.time(), &rows, &omega),
        _ => {
            return Err(ConfigError::invalid(
                "snapshot path",
                path.display(),
                "a file name ending in .xyz, .vtp or .vtu",
            )
            .into());
        }
    };
    write(path, text.as_bytes())
}

impl Run<'_> {
    /// Snapshot `k` into `snapshots/` (XYZ, VTP, VTU) and the collection listing every snapshot so far.
    pub(super) fn snapshot<F: FreeFlight>(&self, sim: &Simulation<F>, k: u64) -> Result<(), RunError> {
        let (info, rows, omega) = snapshot_rows(sim);
        let text = xyz::format_frame_with_spin(rows.len(), &info, |i| rows[i], &omega);
        let dir = self.out.join("snapshots");
        write(&dir.join(format!("snap_{k:06}.xyz")), text.as_bytes())?;
        write(&dir.join(format!("snap_{k:06}.vtp")), vtk::polydata_with_spin(sim.time(), &rows, &omega).as_bytes())?;
        write(
            &dir.join(format!("snap_{k:06}.vtu")),
            vtk::unstructured_with_spin(sim.time(), &rows, &omega).as_bytes(),
        )?;
        // The collection lists every snapshot so far (snapshot k is at k × snapshot_every).
        let every = self.scene.run.snapshot_every.unwrap_or(0.0);
        let entries: Vec<(f64, String)> =
            (0..=k).map(|j| (if j == k { sim.time() } else { j as f64 * every }, format!("snap_{j:06}.vtp"))).collect();
        write(&dir.join("snapshots.pvd"), vtk::collection(&entries).as_bytes())
    }
}
