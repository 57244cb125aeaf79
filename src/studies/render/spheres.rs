//! Spheres in `granular render`: the two axes a picture shows, and a snapshot of spheres projected onto them —
//! depth-sorted, the farthest first — within a slab.

use super::{Options, Snapshot};
use granular::output::xyz;
use granular::types::ConfigError;

/// What a projection of spheres keeps beside the projected frame.
pub(super) struct Projected {
    pub(super) axes: Axes,
    pub(super) ids: Vec<usize>,
    pub(super) speed: Option<Vec<f64>>,
    pub(super) total: usize,
}

/// Which two axes a picture of spheres shows — across and up — and so the one it is seen along (`--axes`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Axes {
    /// Across (the picture's horizontal).
    pub across: usize,
    /// Up (the picture's vertical).
    pub up: usize,
}

impl Default for Axes {
    /// A side view: x across, z up, seen along y.
    fn default() -> Axes {
        Axes { across: 0, up: 2 }
    }
}

impl Axes {
    /// The axes of `--axes`: two different letters of x, y, z, across then up.
    pub fn parse(text: &str) -> Result<Axes, ConfigError> {
        let index = |c: char| "xyz".find(c);
        let letters: Vec<char> = text.chars().collect();
        if let [a, b] = letters[..]
            && let (Some(across), Some(up)) = (index(a), index(b))
            && across != up
        {
            return Ok(Axes { across, up });
        }
        Err(ConfigError::invalid(
            "--axes",
            format!("\"{text}\""),
            "two different axes of x, y, z, across then up (xz: a side view with z up; xy: seen from above)",
        ))
    }

    /// The axis the picture is seen along.
    pub(super) fn depth(self) -> usize {
        3 - self.across - self.up
    }

    pub(super) fn name(a: usize) -> char {
        ['x', 'y', 'z'][a]
    }
}

/// Spheres seen along `axes.depth()` from its low end: those with their centre in `slab` (all without one), the
/// farthest first, projected.
pub(super) fn project(f: granular3d::output::xyz::Frame, time: f64, options: &Options) -> Snapshot {
    let axes = options.axes.unwrap_or_default();
    let d = axes.depth();
    let mut ids: Vec<usize> =
        (0..f.pos.len()).filter(|&i| options.slab.is_none_or(|w| (w.x0..=w.x1).contains(&f.pos[i][d]))).collect();
    ids.sort_by(|&i, &j| f.pos[j][d].total_cmp(&f.pos[i][d]).then(i.cmp(&j)));
    let pick = |v: [f64; 3]| [v[axes.across], v[axes.up]];
    let speed = f.vel.as_ref().map(|v| ids.iter().map(|&i| granular3d::types::math::norm(v[i])).collect());
    let frame = xyz::Frame {
        pos: ids.iter().map(|&i| pick(f.pos[i])).collect(),
        vel: f.vel.as_ref().map(|v| ids.iter().map(|&i| pick(v[i])).collect()),
        radius: Some(ids.iter().map(|&i| f.radius.as_ref().map_or(0.5, |r| r[i])).collect()),
        omega: None,
        time: Some(time),
    };
    Snapshot { frame, time, spheres: Some(Projected { axes, ids, speed, total: f.pos.len() }) }
}
