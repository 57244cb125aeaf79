//! The sphere-only walls (parry3d): a capsule obstacle, a cylindrical container and a triangle mesh.

use super::{Piece, check_point, shape_wall};
use crate::boundary::wall::check_tangential;
use crate::boundary::{Boundary, DiscState, DomainInfo, Hit};
use crate::types::math::{Vector, cross, dot, norm, scale, sub};
use crate::types::{ConfigError, SimRng, check_positive, check_range};
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;

/// Two normals closer to parallel than this make an edge between them flat: no piece of its own.
const FLAT: f64 = 1e-12;

/// A triangle mesh's pieces: every triangle, every edge where the surface bends (or ends), every corner of such an
/// edge. An edge inside a flat region is met only where its faces are, so it is left out, and so is a corner with
/// no bent edge.
pub(super) fn mesh_pieces(vertices: &[Vector], triangles: &[[u32; 3]]) -> Vec<Piece> {
    let mut pieces = Vec::new();
    let mut edges: BTreeMap<(u32, u32), Vec<Vector>> = BTreeMap::new();
    for t in triangles {
        let corners = t.map(|k| vertices[k as usize]);
        let face = Piece::triangle(corners);
        let Piece::Triangle { normal, .. } = face else { unreachable!("a triangle piece") };
        pieces.push(face);
        for k in 0..3 {
            let (i, j) = (t[k], t[(k + 1) % 3]);
            edges.entry((i.min(j), i.max(j))).or_default().push(normal);
        }
    }
    let mut corners = std::collections::BTreeSet::new();
    for ((i, j), normals) in edges {
        let flat = normals.len() == 2 && dot(normals[0], normals[1]).abs() >= 1.0 - FLAT;
        if !flat {
            pieces.push(Piece::edge(vertices[i as usize], vertices[j as usize], 0.0));
            corners.extend([i, j]);
        }
    }
    pieces.extend(corners.into_iter().map(|k| Piece::Circle { center: vertices[k as usize], radius: 0.0 }));
    pieces
}

/// Distance from `p` to the segment a → b.
fn distance_to_segment(p: Vector, a: Vector, b: Vector) -> f64 {
    let e = sub(b, a);
    let u = (dot(sub(p, a), e) / dot(e, e)).clamp(0.0, 1.0);
    norm(sub(p, std::array::from_fn(|k| a[k] + u * e[k])))
}

fn check_axis(key: &str, a: Vector, b: Vector) -> Result<(), ConfigError> {
    check_point(&format!("{key}.a"), a)?;
    check_point(&format!("{key}.b"), b)?;
    if a == b {
        return Err(ConfigError::invalid(format!("{key}.b"), format!("{b:?}"), "a point distinct from `a`"));
    }
    Ok(())
}

shape_wall!(CapsuleWall, "capsule", "An obstacle: the points within `radius` of the segment from `a` to `b` (a post, a rod, a ball when a and b nearly meet); spheres live outside it.", {
    /// One end of the axis.
    pub a: Vector,
    /// The other end.
    pub b: Vector,
    /// Radius (> 0).
    pub radius: f64,
}, |c| vec![
    Piece::edge(c.a, c.b, c.radius),
    Piece::Circle { center: c.a, radius: c.radius },
    Piece::Circle { center: c.b, radius: c.radius },
], |c, p| distance_to_segment(p, c.a, c.b) < c.radius, |c, key| {
    check_axis(key, c.a, c.b)?;
    check_positive(&format!("{key}.radius"), c.radius)
});

/// The cylinder's side and its two end caps.
fn cylinder_pieces(c: &CylinderWall) -> Vec<Piece> {
    let d = sub(c.b, c.a);
    let axis = scale(1.0 / norm(d), d);
    let reach = [
        std::array::from_fn(|k| c.a[k].min(c.b[k]) - c.radius),
        std::array::from_fn(|k| c.a[k].max(c.b[k]) + c.radius),
    ];
    vec![
        Piece::Tube { a: c.a, axis, radius: c.radius, reach },
        Piece::Disc { center: c.a, normal: axis, radius: c.radius },
        Piece::Disc { center: c.b, normal: axis, radius: c.radius },
    ]
}

/// Whether `p` is outside the cylinder.
fn outside_cylinder(c: &CylinderWall, p: Vector) -> bool {
    let d = sub(c.b, c.a);
    let u = dot(sub(p, c.a), d) / dot(d, d);
    let radial = norm(cross(sub(p, c.a), d)) / norm(d);
    !(0.0..=1.0).contains(&u) || radial > c.radius
}

shape_wall!(CylinderWall, "cylinder", "A closed cylindrical container: its axis from the centre of one end cap `a` to the other's `b`, its `radius`; spheres live inside (a vibrated bed's beaker, with a base or the cap as its floor).", {
    /// Centre of one end cap.
    pub a: Vector,
    /// Centre of the other end cap.
    pub b: Vector,
    /// Radius (> 0).
    pub radius: f64,
}, cylinder_pieces, outside_cylinder, |c, key| {
    check_axis(key, c.a, c.b)?;
    check_positive(&format!("{key}.radius"), c.radius)
});

shape_wall!(MeshWall, "mesh", "A surface of triangles (two-sided): `vertices` and `triangles`, each three indices into `vertices` (a floor with a relief, a hopper, a closed polyhedron's surface).", {
    /// The corners, [x, y, z] each.
    pub vertices: Vec<Vector>,
    /// The triangles, three indices into `vertices` each.
    pub triangles: Vec<[u32; 3]>,
}, |m| mesh_pieces(&m.vertices, &m.triangles), |_, _| false, |m, key| {
    for (k, &v) in m.vertices.iter().enumerate() {
        check_point(&format!("{key}.vertices[{k}]"), v)?;
    }
    if m.triangles.is_empty() {
        return Err(ConfigError::invalid(format!("{key}.triangles"), "[]", "at least one triangle"));
    }
    for (k, t) in m.triangles.iter().enumerate() {
        let tk = format!("{key}.triangles[{k}]");
        if let Some(&i) = t.iter().find(|&&i| i as usize >= m.vertices.len()) {
            return Err(ConfigError::invalid(
                tk,
                i.to_string(),
                format!("indices into `vertices` (0 to {})", m.vertices.len().saturating_sub(1)),
            ));
        }
        let [a, b, c] = t.map(|i| m.vertices[i as usize]);
        let area = norm(cross(sub(b, a), sub(c, a)));
        if area <= 1e-12 * dot(sub(b, a), sub(b, a)).max(dot(sub(c, a), sub(c, a))) || !area.is_finite() {
            return Err(ConfigError::invalid(tk, format!("{t:?}"), "three corners not on one line"));
        }
    }
    Ok(())
});

/// The sphere-only walls built in Rust (the geometry is made by `prepare`), smooth; set `tangential_restitution`
/// for a rough wall.
impl CapsuleWall {
    /// An obstacle within `radius` of the segment `a`–`b`, restitution `restitution`.
    pub fn new(a: Vector, b: Vector, radius: f64, restitution: f64) -> Self {
        CapsuleWall { a, b, radius, restitution, tangential_restitution: None, geometry: Default::default() }
    }
}

impl CylinderWall {
    /// A closed cylindrical container with end caps centred at `a` and `b`, restitution `restitution`.
    pub fn new(a: Vector, b: Vector, radius: f64, restitution: f64) -> Self {
        CylinderWall { a, b, radius, restitution, tangential_restitution: None, geometry: Default::default() }
    }
}

impl MeshWall {
    /// A two-sided surface of `triangles` (indices into `vertices`), restitution `restitution`.
    pub fn new(vertices: Vec<Vector>, triangles: Vec<[u32; 3]>, restitution: f64) -> Self {
        MeshWall { vertices, triangles, restitution, tangential_restitution: None, geometry: Default::default() }
    }
}
