//! Snapshots: each disc's state as extended XYZ, VTK and GSD, and the run's `snapshots/` folder (per snapshot
//! files, their collection, and the GSD trajectory of every snapshot).

use super::*;
use crate::config::SnapshotFormat;
use crate::output::gsd;
use crate::types::DiscState;
use crate::types::math::Spin;

/// The run's GSD trajectory, in `snapshots/`.
pub const TRAJECTORY: &str = "trajectory.gsd";

/// The GSD chunks of snapshot `step` of `sim` (the attributes with the first frame of a file).
fn gsd_frame(sim: &dyn SimView, step: u64, attributes: bool) -> Vec<gsd::Chunk> {
    let (info, rows, omega) = snapshot_rows(sim);
    let spin: Vec<(Spin, f64)> = omega.iter().enumerate().map(|(i, &w)| (w, sim.moment_of_inertia(i))).collect();
    gsd::disc_chunks(&gsd::DiscFrame {
        step,
        time: info.time,
        pair_collisions: info.pair_collisions,
        energies: [sim.kinetic_energy(), sim.potential_energy()],
        origin: info.origin,
        length: info.length,
        discs: &rows,
        spin: &spin,
        attributes,
    })
}

fn io_error(path: &Path) -> impl Fn(std::io::Error) -> RunError + '_ {
    move |source| RunError::Write { path: path.to_path_buf(), source }
}

/// What a snapshot holds: the frame's header and each disc's position, velocity, radius and mass now.
fn snapshot_rows(sim: &dyn SimView) -> (xyz::FrameInfo, Vec<vtk::DiscRow>, Vec<Spin>) {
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
/// `snapshots/`), `.vtp` (VTK polydata), `.vtu` (VTK unstructured grid) or `.gsd` (a GSD file of one frame).
pub fn write_snapshot(path: &Path, sim: &dyn SimView) -> Result<(), RunError> {
    if path.extension().is_some_and(|e| e == "gsd") {
        let frame = gsd_frame(sim, 0, true);
        let mut w = gsd::Writer::create(path, &gsd::names_of(&frame)).map_err(io_error(path))?;
        return w.append(&frame).map_err(io_error(path));
    }
    let (info, rows, omega) = snapshot_rows(sim);
    let text = match path.extension().and_then(|e| e.to_str()) {
        Some("xyz") => xyz::format_frame_with_spin(rows.len(), &info, |i| rows[i], &omega),
        Some("vtp") => vtk::polydata_with_spin(sim.time(), &rows, &omega),
        Some("vtu") => vtk::unstructured_with_spin(sim.time(), &rows, &omega),
        _ => {
            return Err(ConfigError::invalid(
                "snapshot path",
                path.display(),
                "a file name ending in .xyz, .vtp, .vtu or .gsd",
            )
            .into());
        }
    };
    write(path, text.as_bytes())
}

impl Run<'_> {
    /// Snapshot `k` into `snapshots/` in the formats `run.snapshot_format` names: XYZ; VTP, VTU and the
    /// collection listing every snapshot so far; frame k of the GSD trajectory (a resumed run first drops the
    /// frames from k on, written after its checkpoint).
    pub(super) fn snapshot<F: FreeFlight>(&self, sim: &Simulation<F>, k: u64) -> Result<(), RunError> {
        let dir = self.out.join("snapshots");
        let run = &self.scene.run;
        if run.snapshots_in(SnapshotFormat::Gsd) {
            let path = dir.join(TRAJECTORY);
            let io = io_error(&path);
            let open = if k > 0 && path.exists() { Some(gsd::Writer::append_to(&path, k).map_err(&io)?) } else { None };
            let open = open.filter(|w| w.frames() > 0);
            // The file's first frame carries the attributes and names every chunk its frames hold.
            let frame = gsd_frame(sim, k, open.is_none());
            let mut w = match open {
                Some(w) => w,
                None => gsd::Writer::create(&path, &gsd::names_of(&frame)).map_err(&io)?,
            };
            w.append(&frame).map_err(&io)?;
        }
        if !run.snapshots_in(SnapshotFormat::Xyz) && !run.snapshots_in(SnapshotFormat::Vtk) {
            return Ok(());
        }
        let (info, rows, omega) = snapshot_rows(sim);
        if run.snapshots_in(SnapshotFormat::Xyz) {
            let text = xyz::format_frame_with_spin(rows.len(), &info, |i| rows[i], &omega);
            write(&dir.join(format!("snap_{k:06}.xyz")), text.as_bytes())?;
        }
        if !run.snapshots_in(SnapshotFormat::Vtk) {
            return Ok(());
        }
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
