//! The disc-only walls: segments, polylines and compounds of segments, polylines and circles (parry2d).

use super::parry::math::Point;
use super::parry::shape::Polyline;
use super::{Geometry, Piece, check_point, shape_wall};
use crate::boundary::wall::check_tangential;
use crate::boundary::{Boundary, DiscState, DomainInfo, Hit};
use crate::types::math::Vector;
use crate::types::{ConfigError, SimRng, check_positive, check_range};
use serde::{Deserialize, Serialize};

fn check_polyline(key: &str, points: &[[f64; 2]], closed: bool) -> Result<(), ConfigError> {
    let need = if closed { 3 } else { 2 };
    if points.len() < need {
        return Err(ConfigError::invalid(
            format!("{key}.points"),
            format!("{} point(s)", points.len()),
            format!("at least {need} points"),
        ));
    }
    for (k, p) in points.iter().enumerate() {
        check_point(&format!("{key}.points[{k}]"), *p)?;
        if k > 0 && *p == points[k - 1] {
            return Err(ConfigError::invalid(
                format!("{key}.points[{k}]"),
                format!("{p:?}"),
                "a point distinct from the previous one",
            ));
        }
    }
    Ok(())
}

fn polyline_pieces(points: &[[f64; 2]], closed: bool) -> Vec<Piece> {
    let vertices: Vec<Point<f64>> = points.iter().map(|p| Point::new(p[0], p[1])).collect();
    let n = vertices.len() as u32;
    let mut indices: Vec<[u32; 2]> = (0..n - 1).map(|k| [k, k + 1]).collect();
    if closed {
        indices.push([n - 1, 0]);
    }
    Polyline::new(vertices, Some(indices)).segments().map(|s| Piece::segment([s.a.x, s.a.y], [s.b.x, s.b.y])).collect()
}

/// Whether `p` is inside the convex polygon `v` (counter-clockwise or clockwise).
pub(super) fn inside_convex(v: &[[f64; 2]], p: [f64; 2]) -> bool {
    let cross = |a: [f64; 2], b: [f64; 2]| (b[0] - a[0]) * (p[1] - a[1]) - (b[1] - a[1]) * (p[0] - a[0]);
    let signs: Vec<f64> = (0..v.len()).map(|k| cross(v[k], v[(k + 1) % v.len()])).collect();
    signs.iter().all(|&s| s >= 0.0) || signs.iter().all(|&s| s <= 0.0)
}

shape_wall!(SegmentWall, "segment", "A straight wall from `a` to `b` (two-sided).", {
    /// First end.
    pub a: [f64; 2],
    /// Second end.
    pub b: [f64; 2],
}, |s| vec![Piece::segment(s.a, s.b)], |_, _| false, |s, key| {
    check_point(&format!("{key}.a"), s.a)?;
    check_point(&format!("{key}.b"), s.b)?;
    if s.a == s.b {
        return Err(ConfigError::invalid(format!("{key}.b"), format!("{:?}", s.b), "a point distinct from `a`"));
    }
    Ok(())
});

shape_wall!(PolylineWall, "polyline", "A chain of straight walls through `points` (two-sided), closed if `closed`.", {
    /// Vertices in order (at least two).
    pub points: Vec<[f64; 2]>,
    /// Join the last vertex back to the first (default false).
    #[serde(default)]
    pub closed: bool,
}, |s| polyline_pieces(&s.points, s.closed), |_, _| false, |s, key| check_polyline(key, &s.points, s.closed));

/// One part of a compound wall.
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(tag = "shape", rename_all = "lowercase", deny_unknown_fields)]
pub enum Part {
    /// A straight wall from `a` to `b`.
    Segment {
        /// First end.
        a: [f64; 2],
        /// Second end.
        b: [f64; 2],
    },
    /// A chain of straight walls through `points`.
    Polyline {
        /// Vertices in order (at least two).
        points: Vec<[f64; 2]>,
        /// Join the last vertex back to the first.
        #[serde(default)]
        closed: bool,
    },
    /// A circle; both sides reflect.
    Ball {
        /// Centre.
        center: [f64; 2],
        /// Radius (> 0).
        radius: f64,
    },
}

shape_wall!(CompoundWall, "compound", "Several shapes acting as one wall (one restitution, one hierarchy).", {
    /// The shapes, each a table with `shape` = `segment`, `polyline` or `ball` and that shape's keys.
    pub parts: Vec<Part>,
}, |c| {
    c.parts.iter().flat_map(|p| match p {
        Part::Segment { a, b } => vec![Piece::segment(*a, *b)],
        Part::Polyline { points, closed } => polyline_pieces(points, *closed),
        Part::Ball { center, radius } => vec![Piece::Circle { center: *center, radius: *radius }],
    }).collect()
}, |_, _| false, |c, key| {
    if c.parts.is_empty() {
        return Err(ConfigError::invalid(format!("{key}.parts"), "[]", "at least one part"));
    }
    for (k, p) in c.parts.iter().enumerate() {
        let pk = format!("{key}.parts[{k}]");
        match p {
            Part::Segment { a, b } => check_polyline(&pk, &[*a, *b], false)?,
            Part::Polyline { points, closed } => check_polyline(&pk, points, *closed)?,
            Part::Ball { center, radius } => {
                check_point(&format!("{pk}.center"), *center)?;
                check_positive(&format!("{pk}.radius"), *radius)?;
            }
        }
    }
    Ok(())
});

/// A compound wall built in Rust (the geometry is made by `prepare`).
impl CompoundWall {
    /// A smooth compound wall of `parts` with restitution `restitution`.
    pub fn new(parts: Vec<Part>, restitution: f64) -> Self {
        CompoundWall { parts, restitution, tangential_restitution: None, geometry: Geometry::default() }
    }
}
