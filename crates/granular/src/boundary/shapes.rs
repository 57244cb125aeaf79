//! Static walls of any shape drawn with parry2d: segment, polyline, cuboid, ball, and compounds of these.
//!
//! Every wall is decomposed into pieces — straight segments, which are two-sided (a disc meets the segment's
//! capsule of radius R: its faces give quadratics in t, its end vertices quartics) and circles (quartics) — held
//! in a parry bounding-volume hierarchy. A prediction only examines the pieces whose boxes meet the region the disc
//! can reach before its next other event, so a polyline of 10⁴ segments costs little more than one segment.

use super::wall::{check_tangential, dot, reflect, rub};
use super::{Boundary, DiscState, DomainInfo, Hit};
use crate::kernels::{earliest_descending_root, outward_crossing};
use crate::types::{ConfigError, SimRng, check_finite_vector, check_positive, check_range};
use parry2d_f64::bounding_volume::Aabb;
use parry2d_f64::math::{Isometry, Point, Vector};
use parry2d_f64::partitioning::{Bvh, BvhBuildStrategy};
use parry2d_f64::query::PointQuery;
use parry2d_f64::shape::{Cuboid, Polyline, Segment};
use serde::{Deserialize, Serialize};

/// One piece of a wall.
#[derive(Clone, Copy, Debug)]
enum Piece {
    /// Straight segment a → b, with unit tangent, unit normal and length.
    Segment { a: [f64; 2], b: [f64; 2], tangent: [f64; 2], normal: [f64; 2], length: f64 },
    /// Circle of centre c and radius ρ (thin: discs may sit inside or outside).
    Circle { center: [f64; 2], radius: f64 },
}

impl Piece {
    fn segment(a: [f64; 2], b: [f64; 2]) -> Piece {
        let d = [b[0] - a[0], b[1] - a[1]];
        let length = d[0].hypot(d[1]);
        let tangent = [d[0] / length, d[1] / length];
        Piece::Segment { a, b, tangent, normal: [-tangent[1], tangent[0]], length }
    }

    fn aabb(&self) -> Aabb {
        match *self {
            Piece::Segment { a, b, .. } => Segment::new(Point::new(a[0], a[1]), Point::new(b[0], b[1])).local_aabb(),
            Piece::Circle { center, radius } => Aabb::new(
                Point::new(center[0] - radius, center[1] - radius),
                Point::new(center[0] + radius, center[1] + radius),
            ),
        }
    }

    /// Distance from the disc centre to the piece.
    fn distance(&self, p: [f64; 2]) -> f64 {
        match *self {
            Piece::Segment { a, b, .. } => Segment::new(Point::new(a[0], a[1]), Point::new(b[0], b[1]))
                .distance_to_local_point(&Point::new(p[0], p[1]), true),
            Piece::Circle { center, radius } => ((p[0] - center[0]).hypot(p[1] - center[1]) - radius).abs(),
        }
    }

    /// Unit normal at the point of the piece closest to `p`, pointing towards `p`. On a segment's face this is
    /// the face normal with the sign `hit` uses, so prediction and impact agree bit for bit on v·n.
    fn normal_towards(&self, p: [f64; 2]) -> [f64; 2] {
        let q = match *self {
            Piece::Segment { a, tangent, normal, length, .. } => {
                let u = dot([p[0] - a[0], p[1] - a[1]], tangent);
                if u > 0.0 && u < length {
                    let side = if dot([p[0] - a[0], p[1] - a[1]], normal) >= 0.0 { 1.0 } else { -1.0 };
                    return [side * normal[0], side * normal[1]];
                }
                let u = u.clamp(0.0, length);
                [a[0] + u * tangent[0], a[1] + u * tangent[1]]
            }
            Piece::Circle { center, radius } => {
                let d = [p[0] - center[0], p[1] - center[1]];
                let l = d[0].hypot(d[1]);
                [center[0] + radius * d[0] / l, center[1] + radius * d[1] / l]
            }
        };
        let d = [p[0] - q[0], p[1] - q[1]];
        let l = d[0].hypot(d[1]);
        [d[0] / l, d[1] / l]
    }

    /// Earliest contact of a disc (radius R, parabolic flight under `g`) with this piece, within `horizon`.
    fn hit(&self, disc: &DiscState, g: [f64; 2], horizon: f64) -> f64 {
        let (p, v, r) = (disc.pos, disc.vel, disc.radius);
        match *self {
            Piece::Segment { a, b, tangent, normal, length } => {
                let s0 = dot([p[0] - a[0], p[1] - a[1]], normal);
                let side = if s0 >= 0.0 { 1.0 } else { -1.0 };
                let mut best = f64::INFINITY;
                let t = outward_crossing(side * s0 - r, side * dot(v, normal), side * dot(g, normal));
                if t <= horizon {
                    let at = [p[0] + t * (v[0] + 0.5 * g[0] * t), p[1] + t * (v[1] + 0.5 * g[1] * t)];
                    let u = dot([at[0] - a[0], at[1] - a[1]], tangent);
                    if (0.0..=length).contains(&u) {
                        best = t;
                    }
                }
                let reach = horizon.is_finite().then(|| swept_box(p, v, g, horizon.min(best), r));
                for vertex in [a, b] {
                    if reach.is_some_and(|bx| !bx.contains_local_point(&Point::new(vertex[0], vertex[1]))) {
                        continue;
                    }
                    best = best.min(point_hit(p, v, g, vertex, r, false, horizon.min(best)));
                }
                best
            }
            Piece::Circle { center, radius } => {
                let inside = (p[0] - center[0]).hypot(p[1] - center[1]) < radius;
                let contact = if inside { radius - r } else { radius + r };
                point_hit(p, v, g, center, contact, inside, horizon)
            }
        }
    }
}

/// Earliest time the centre (r(t) = p + v t + ½ g t²) comes to distance `s` from `c`: h(t) = |r − c|² − s²
/// (from outside) or s² − |r − c|² (from inside), a quartic under gravity.
fn point_hit(p: [f64; 2], v: [f64; 2], g: [f64; 2], c: [f64; 2], s: f64, inside: bool, horizon: f64) -> f64 {
    let d = [p[0] - c[0], p[1] - c[1]];
    let sign = if inside { -1.0 } else { 1.0 };
    let h = [
        sign * (dot(d, d) - s * s),
        sign * 2.0 * dot(d, v),
        sign * (dot(v, v) + dot(d, g)),
        sign * dot(v, g),
        sign * 0.25 * dot(g, g),
    ];
    earliest_descending_root(&h, horizon).delay()
}

/// Box the disc centre can reach within [0, t], grown by `margin`.
fn swept_box(p: [f64; 2], v: [f64; 2], g: [f64; 2], t: f64, margin: f64) -> Aabb {
    let mut lo = [0.0; 2];
    let mut hi = [0.0; 2];
    for k in 0..2 {
        let at = |s: f64| p[k] + s * (v[k] + 0.5 * g[k] * s);
        let (mut a, mut b) = (p[k].min(at(t)), p[k].max(at(t)));
        if g[k] != 0.0 {
            let apex = -v[k] / g[k];
            if apex > 0.0 && apex < t {
                a = a.min(at(apex));
                b = b.max(at(apex));
            }
        }
        lo[k] = a - margin;
        hi[k] = b + margin;
    }
    Aabb::new(Point::new(lo[0], lo[1]), Point::new(hi[0], hi[1]))
}

/// Pieces plus their bounding-volume hierarchy; built by `prepare`.
#[derive(Clone, Default)]
struct Geometry {
    pieces: Vec<Piece>,
    bvh: Option<Bvh>,
}

impl std::fmt::Debug for Geometry {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "Geometry({} pieces)", self.pieces.len())
    }
}

/// Pieces closer than this many: test all, skipping the hierarchy.
const BVH_MIN_PIECES: usize = 8;

impl Geometry {
    fn new(pieces: Vec<Piece>) -> Geometry {
        let bvh = (pieces.len() >= BVH_MIN_PIECES).then(|| {
            let boxes: Vec<Aabb> = pieces.iter().map(Piece::aabb).collect();
            Bvh::from_leaves(BvhBuildStrategy::default(), &boxes)
        });
        Geometry { pieces, bvh }
    }

    /// Visit the pieces whose boxes meet `region` (every piece without a hierarchy, or for an unbounded region).
    fn pieces_in(&self, region: Option<Aabb>, mut visit: impl FnMut(usize)) {
        match (&self.bvh, region) {
            (Some(bvh), Some(region)) => bvh.intersect_aabb(&region).for_each(|k| visit(k as usize)),
            _ => (0..self.pieces.len()).for_each(visit),
        }
    }

    fn predict(&self, disc: &DiscState, g: [f64; 2], horizon: f64) -> Hit {
        let mut best = f64::INFINITY;
        let region = horizon.is_finite().then(|| swept_box(disc.pos, disc.vel, g, horizon, disc.radius));
        self.pieces_in(region, |k| best = best.min(self.pieces[k].hit(disc, g, horizon.min(best))));
        if best.is_finite() { Hit::At(best) } else { Hit::Never }
    }

    /// The piece nearest to `p` among those within `reach` of it (all pieces without a hierarchy).
    fn nearest(&self, p: [f64; 2], reach: f64) -> Option<(usize, f64)> {
        let mut best: Option<(usize, f64)> = None;
        self.pieces_in(Some(swept_box(p, [0.0; 2], [0.0; 2], 0.0, reach)), |k| {
            let d = self.pieces[k].distance(p);
            if best.is_none_or(|(_, b)| d < b) {
                best = Some((k, d));
            }
        });
        best
    }

    /// Reflect off the piece the disc is hitting: among the pieces it touches (within roundoff of contact), the
    /// one it approaches fastest. In a concave corner the disc touches two pieces and leaves one of them.
    fn collide(&self, disc: &mut DiscState, restitution: f64, tangential: Option<f64>) {
        let (p, r) = (disc.pos, disc.radius);
        let touch = 1e-9 * (1.0 + r + p[0].abs() + p[1].abs());
        let mut best: Option<([f64; 2], f64)> = None;
        self.pieces_in(Some(swept_box(p, [0.0; 2], [0.0; 2], 0.0, r + touch)), |k| {
            let piece = &self.pieces[k];
            if piece.distance(p) - r <= touch {
                let n = piece.normal_towards(p);
                let vn = dot(disc.vel, n);
                if best.is_none_or(|(_, b)| vn < b) {
                    best = Some((n, vn));
                }
            }
        });
        if let Some((n, _)) = best {
            reflect(disc, n, 0.0, restitution);
            rub(disc, n, tangential);
        }
    }

    /// Clearance from the nearest piece; a disc farther than one radius from every piece reports that lower bound.
    fn clearance(&self, pos: [f64; 2], radius: f64) -> f64 {
        self.nearest(pos, 2.0 * radius).map_or(radius, |(_, d)| (d - radius).min(radius))
    }
}

/// Which side of a closed wall the discs live on.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Side {
    /// A container: discs inside.
    #[default]
    Inside,
    /// An obstacle: discs outside.
    Outside,
}

/// The fields and trait methods every shape shares; `$pieces` turns the shape's parameters into pieces, and
/// `$wrong_side` tells (for closed shapes) whether a disc centre is on the side the discs may not be.
macro_rules! shape_wall {
    ($ty:ident, $name:literal, $doc:literal, { $($field:tt)* }, $pieces:expr, $wrong_side:expr, $check:expr) => {
        #[doc = $doc]
        #[derive(Clone, Debug, Serialize, Deserialize)]
        #[serde(deny_unknown_fields)]
        pub struct $ty {
            $($field)*
            /// Restitution e_w of disc–wall impacts.
            #[serde(default = "crate::types::one")]
            pub restitution: f64,
            /// Rough discs: tangential restitution β_w ∈ [−1, 1] of an impact (absent: smooth). Needs a rough rule.
            #[serde(default, skip_serializing_if = "Option::is_none")]
            pub tangential_restitution: Option<f64>,
            #[serde(skip)]
            geometry: Geometry,
        }

        #[typetag::serde(name = $name)]
        impl Boundary for $ty {
            fn predict(&self, disc: &DiscState, gravity: [f64; 2], _now: f64, horizon: f64) -> Hit {
                self.geometry.predict(disc, gravity, horizon)
            }

            fn collide(&mut self, disc: &mut DiscState, _now: f64, _rng: &mut SimRng) {
                self.geometry.collide(disc, self.restitution, self.tangential_restitution)
            }

            fn is_rough(&self) -> bool {
                self.tangential_restitution.is_some()
            }

            fn clearance(&self, pos: [f64; 2], radius: f64, _now: f64) -> f64 {
                let c = self.geometry.clearance(pos, radius);
                let wrong: fn(&$ty, [f64; 2]) -> bool = $wrong_side;
                if wrong(self, pos) { -(c + 2.0 * radius) } else { c }
            }

            fn validate(&self, key: &str, _domain: &DomainInfo) -> Result<(), ConfigError> {
                check_range(&format!("{key}.restitution"), self.restitution, 0.0, 1.0)?;
                check_tangential(key, self.tangential_restitution)?;
                let check: fn(&$ty, &str) -> Result<(), ConfigError> = $check;
                check(self, key)
            }

            fn prepare(&mut self, _domain: &DomainInfo) {
                let pieces: fn(&$ty) -> Vec<Piece> = $pieces;
                self.geometry = Geometry::new(pieces(self));
            }

            fn label(&self) -> String {
                format!("{} ({} pieces)", $name, self.geometry.pieces.len())
            }
        }
    };
}

fn check_point(key: &str, p: [f64; 2]) -> Result<(), ConfigError> {
    check_finite_vector(key, p)
}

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

fn cuboid_vertices(c: &CuboidWall) -> Vec<[f64; 2]> {
    let iso = Isometry::new(Vector::new(c.center[0], c.center[1]), c.rotation);
    Cuboid::new(Vector::new(c.half_extents[0], c.half_extents[1]))
        .to_polyline()
        .into_iter()
        .map(|p| {
            let q = iso * p;
            [q.x, q.y]
        })
        .collect()
}

/// Whether `p` is inside the convex polygon `v` (counter-clockwise or clockwise).
fn inside_convex(v: &[[f64; 2]], p: [f64; 2]) -> bool {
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

shape_wall!(CuboidWall, "cuboid", "A rectangle of half extents `half_extents` about `center`, rotated by `rotation` (rad); discs live `inside` it (a box) or `outside` (an obstacle).", {
    /// Centre of the rectangle.
    pub center: [f64; 2],
    /// Half width and half height (both > 0).
    pub half_extents: [f64; 2],
    /// Rotation about the centre in radians (default 0).
    #[serde(default)]
    pub rotation: f64,
    /// Which side the discs live on: `inside` (default, a box) or `outside` (an obstacle).
    #[serde(default)]
    pub side: Side,
}, |c| {
    let v = cuboid_vertices(c);
    (0..v.len()).map(|k| Piece::segment(v[k], v[(k + 1) % v.len()])).collect()
}, |c, p| inside_convex(&cuboid_vertices(c), p) != (c.side == Side::Inside), |c, key| {
    check_point(&format!("{key}.center"), c.center)?;
    check_positive(&format!("{key}.half_extents[0]"), c.half_extents[0])?;
    check_positive(&format!("{key}.half_extents[1]"), c.half_extents[1])?;
    check_range(&format!("{key}.rotation"), c.rotation, -1e6, 1e6)
});

shape_wall!(BallWall, "ball", "A circle of `radius` about `center`: a round container (`inside`) or obstacle (`outside`).", {
    /// Centre of the circle.
    pub center: [f64; 2],
    /// Radius (> 0).
    pub radius: f64,
    /// Which side the discs live on: `inside` (default, a container) or `outside` (an obstacle).
    #[serde(default)]
    pub side: Side,
}, |b| vec![Piece::Circle { center: b.center, radius: b.radius }], |b, p| {
    ((p[0] - b.center[0]).hypot(p[1] - b.center[1]) < b.radius) != (b.side == Side::Inside)
}, |b, key| {
    check_point(&format!("{key}.center"), b.center)?;
    check_positive(&format!("{key}.radius"), b.radius)
});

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

#[cfg(test)]
mod tests {
    use super::*;

    fn domain() -> DomainInfo {
        DomainInfo {
            origin: [0.0; 2],
            length: [10.0; 2],
            periodic: [false; 2],
            gravity: [0.0, -1.0],
            ..Default::default()
        }
    }

    fn disc(pos: [f64; 2], vel: [f64; 2]) -> DiscState {
        DiscState::smooth(pos, vel, 0.5, 1.0)
    }

    #[test]
    fn falling_disc_meets_a_segment_face_and_misses_past_its_end() {
        let mut s = SegmentWall {
            a: [0.0, 0.0],
            b: [4.0, 0.0],
            restitution: 1.0,
            tangential_restitution: None,
            geometry: Geometry::default(),
        };
        s.prepare(&domain());
        // Rim 2 above the face: t = 2.
        let t = s.predict(&disc([1.0, 2.5], [0.0, 0.0]), [0.0, -1.0], 0.0, f64::INFINITY).delay();
        assert!((t - 2.0).abs() < 1e-14, "{t}");
        // Falling beside the end at x = 4.6: misses the capsule (needs x < 4.5).
        assert_eq!(s.predict(&disc([4.6, 2.5], [0.0, 0.0]), [0.0, -1.0], 0.0, f64::INFINITY), Hit::Never);
        // At x = 4.3 the end vertex is hit: height of contact √(0.25 − 0.09) = 0.4, so the fall is 2.1.
        let t = s.predict(&disc([4.3, 2.5], [0.0, 0.0]), [0.0, -1.0], 0.0, f64::INFINITY).delay();
        assert!((t - (2.0f64 * 2.1).sqrt()).abs() < 1e-12, "{t}");
        // From below, the other face.
        let t = s.predict(&disc([1.0, -2.5], [0.0, 2.0]), [0.0, 0.0], 0.0, f64::INFINITY).delay();
        assert!((t - 1.0).abs() < 1e-14);
    }

    #[test]
    fn disc_inside_a_round_container_hits_the_rim() {
        let mut b = BallWall {
            center: [0.0, 0.0],
            radius: 5.0,
            side: Side::Inside,
            restitution: 1.0,
            tangential_restitution: None,
            geometry: Geometry::default(),
        };
        b.prepare(&domain());
        // Centre moving at 1 from the middle: contact at distance 4.5.
        let t = b.predict(&disc([0.0, 0.0], [1.0, 0.0]), [0.0, 0.0], 0.0, f64::INFINITY).delay();
        assert!((t - 4.5).abs() < 1e-12, "{t}");
        assert!(b.clearance([0.0, 0.0], 0.5, 0.0) > 0.0);
        assert!(b.clearance([6.0, 0.0], 0.5, 0.0) < 0.0, "outside a container is on the wrong side");
        let mut d = disc([4.5, 0.0], [1.0, 1.0]);
        b.collide(&mut d, 0.0, &mut rand::SeedableRng::seed_from_u64(0));
        assert!((d.vel[0] + 1.0).abs() < 1e-15 && (d.vel[1] - 1.0).abs() < 1e-15);
    }

    #[test]
    fn rotated_cuboid_obstacle() {
        let mut c = CuboidWall {
            center: [0.0, 0.0],
            half_extents: [1.0, 1.0],
            rotation: std::f64::consts::FRAC_PI_4,
            side: Side::Outside,
            restitution: 1.0,
            tangential_restitution: None,
            geometry: Geometry::default(),
        };
        c.prepare(&domain());
        // A corner points up at height √2: a disc falling onto it from rest at height 3 touches at √2 + 0.5.
        let t = c.predict(&disc([0.0, 3.0], [0.0, 0.0]), [0.0, -1.0], 0.0, f64::INFINITY).delay();
        let fall: f64 = 3.0 - (2f64.sqrt() + 0.5);
        assert!((t - (2.0 * fall).sqrt()).abs() < 1e-9, "{t}");
        assert!(c.clearance([0.0, 0.0], 0.5, 0.0) < 0.0);
    }

    #[test]
    fn long_polyline_uses_the_hierarchy_and_agrees_with_brute_force() {
        // A zig-zag floor of 10⁴ segments.
        let points: Vec<[f64; 2]> =
            (0..=10_000).map(|k| [k as f64 * 0.1, if k % 2 == 0 { 0.0 } else { 0.05 }]).collect();
        let mut p = PolylineWall {
            points,
            closed: false,
            restitution: 1.0,
            tangential_restitution: None,
            geometry: Geometry::default(),
        };
        p.prepare(&domain());
        assert!(p.geometry.bvh.is_some());
        for k in 0..50 {
            let d = disc([13.7 * k as f64 + 0.31, 1.0 + 0.01 * k as f64], [0.3, -1.0]);
            let fast = p.predict(&d, [0.0, -1.0], 0.0, 2.0).delay();
            let mut brute = f64::INFINITY;
            for piece in &p.geometry.pieces {
                brute = brute.min(piece.hit(&d, [0.0, -1.0], 2.0));
            }
            assert!(
                (fast - brute).abs() <= 1e-12 * brute.abs().max(1.0) || fast == brute,
                "case {k}: {fast} vs {brute}"
            );
        }
    }

    #[test]
    fn bad_shapes_are_refused() {
        let p = PolylineWall {
            points: vec![[0.0, 0.0]],
            closed: false,
            restitution: 1.0,
            tangential_restitution: None,
            geometry: Geometry::default(),
        };
        assert!(p.validate("boundary[1]", &domain()).unwrap_err().to_string().contains("boundary[1].points"));
        let s = SegmentWall {
            a: [1.0, 1.0],
            b: [1.0, 1.0],
            restitution: 1.0,
            tangential_restitution: None,
            geometry: Geometry::default(),
        };
        assert!(s.validate("boundary[0]", &domain()).unwrap_err().to_string().contains("boundary[0].b"));
    }
}
