//! The pieces a wall is cut into, each with the exact earliest contact of a particle in parabolic flight.
//!
//! Discs: straight segments (two-sided; a disc meets the segment's capsule of radius R: its faces give
//! quadratics in t, its end vertices quartics) and circles (quartics). Spheres: triangles and flat round caps
//! (two-sided faces: quadratics), edges (a sphere meets a segment's tube of radius R + ρ: |d × e|² is a quartic),
//! points and balls (quartics), and the inside of a cylinder's side (a quartic).

use super::parry::bounding_volume::Aabb;
#[cfg(feature = "dim3")]
use super::parry::bounding_volume::BoundingVolume;
use super::parry::math::Point;
#[cfg(not(feature = "dim3"))]
use super::parry::query::PointQuery;
#[cfg(not(feature = "dim3"))]
use super::parry::shape::Segment;
use crate::boundary::wall::dot;
use crate::kernels::{earliest_descending_root, outward_crossing};
use crate::types::DiscState;
use crate::types::math::{DIM, Vector, norm, sub};
#[cfg(feature = "dim3")]
use crate::types::math::{add, cross, scale};

/// One piece of a wall.
#[derive(Clone, Copy, Debug)]
pub(super) enum Piece {
    /// Straight segment a → b, with unit tangent, unit normal and length.
    #[cfg(not(feature = "dim3"))]
    Segment { a: Vector, b: Vector, tangent: Vector, normal: Vector, length: f64 },
    /// Circle (sphere: ball surface) of centre c and radius ρ, thin: particles may sit inside or outside. A
    /// sphere's mesh vertex is one of radius 0.
    Circle { center: Vector, radius: f64 },
    /// Flat triangle (two-sided face; its edges and corners are pieces of their own), with unit normal and, per
    /// edge k (from corner k to k + 1), the in-plane normal pointing into the triangle.
    #[cfg(feature = "dim3")]
    Triangle { corners: [Vector; 3], normal: Vector, inward: [Vector; 3] },
    /// Flat round face of centre c, unit normal and radius ρ (two-sided; a cylinder's end cap).
    #[cfg(feature = "dim3")]
    Disc { center: Vector, normal: Vector, radius: f64 },
    /// The tube of radius ρ about the segment a → a + length · tangent, met from outside (a mesh edge: ρ = 0; a
    /// capsule's body). Its ends are `Circle` pieces.
    #[cfg(feature = "dim3")]
    Edge { a: Vector, tangent: Vector, length: f64, radius: f64 },
    /// The inside of the infinite cylinder of radius ρ about the line through a along `axis` (a container's side).
    #[cfg(feature = "dim3")]
    Tube { a: Vector, axis: Vector, radius: f64, reach: [Vector; 2] },
}

/// A point of parry's from our vector.
pub(super) fn point(p: Vector) -> Point<f64> {
    Point::from(p)
}

impl Piece {
    #[cfg(not(feature = "dim3"))]
    pub(super) fn segment(a: Vector, b: Vector) -> Piece {
        let d = [b[0] - a[0], b[1] - a[1]];
        let length = d[0].hypot(d[1]);
        let tangent = [d[0] / length, d[1] / length];
        Piece::Segment { a, b, tangent, normal: [-tangent[1], tangent[0]], length }
    }

    #[cfg(feature = "dim3")]
    pub(super) fn triangle(corners: [Vector; 3]) -> Piece {
        let n = cross(sub(corners[1], corners[0]), sub(corners[2], corners[0]));
        let normal = scale(1.0 / norm(n), n);
        let inward = std::array::from_fn(|k| {
            let m = cross(normal, sub(corners[(k + 1) % 3], corners[k]));
            scale(1.0 / norm(m), m)
        });
        Piece::Triangle { corners, normal, inward }
    }

    #[cfg(feature = "dim3")]
    pub(super) fn edge(a: Vector, b: Vector, radius: f64) -> Piece {
        let length = norm(sub(b, a));
        Piece::Edge { a, tangent: scale(1.0 / length, sub(b, a)), length, radius }
    }

    /// The box the piece lies in.
    pub(super) fn aabb(&self) -> Aabb {
        let around = |c: Vector, r: f64| Aabb::new(point(c.map(|x| x - r)), point(c.map(|x| x + r)));
        match *self {
            #[cfg(not(feature = "dim3"))]
            Piece::Segment { a, b, .. } => Segment::new(point(a), point(b)).local_aabb(),
            Piece::Circle { center, radius } => around(center, radius),
            #[cfg(feature = "dim3")]
            Piece::Triangle { corners, .. } => Aabb::from_points(corners.iter().map(|&c| point(c))),
            #[cfg(feature = "dim3")]
            Piece::Disc { center, radius, .. } => around(center, radius),
            #[cfg(feature = "dim3")]
            Piece::Edge { a, tangent, length, radius } => {
                around(a, radius).merged(&around(add(a, scale(length, tangent)), radius))
            }
            #[cfg(feature = "dim3")]
            Piece::Tube { reach, .. } => Aabb::new(point(reach[0]), point(reach[1])),
        }
    }

    /// Distance from the particle's centre to the piece's surface (a tube's: to its side, from inside).
    pub(super) fn distance(&self, p: Vector) -> f64 {
        match *self {
            #[cfg(not(feature = "dim3"))]
            Piece::Segment { a, b, .. } => Segment::new(point(a), point(b)).distance_to_local_point(&point(p), true),
            Piece::Circle { center, radius } => (norm(sub(p, center)) - radius).abs(),
            #[cfg(feature = "dim3")]
            _ => norm(sub(p, self.nearest_point(p))),
        }
    }

    /// Unit normal at the point of the piece closest to `p`, pointing towards `p`. On a face this is the face
    /// normal with the sign `hit` uses, so prediction and impact agree bit for bit on v·n.
    pub(super) fn normal_towards(&self, p: Vector) -> Vector {
        let q = match *self {
            #[cfg(not(feature = "dim3"))]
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
                let d = sub(p, center);
                let l = norm(d);
                std::array::from_fn(|k| center[k] + radius * d[k] / l)
            }
            #[cfg(feature = "dim3")]
            _ => {
                if let Some(n) = self.face_normal_over(p) {
                    return n;
                }
                self.nearest_point(p)
            }
        };
        let d = sub(p, q);
        let l = norm(d);
        d.map(|x| x / l)
    }

    /// Earliest contact of a particle (radius R, parabolic flight under `g`) with this piece, within `horizon`.
    pub(super) fn hit(&self, disc: &DiscState, g: Vector, horizon: f64) -> f64 {
        let (p, v, r) = (disc.pos, disc.vel, disc.radius);
        match *self {
            #[cfg(not(feature = "dim3"))]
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
                    if reach.is_some_and(|bx| !bx.contains_local_point(&point(vertex))) {
                        continue;
                    }
                    best = best.min(point_hit(p, v, g, vertex, r, false, horizon.min(best)));
                }
                best
            }
            Piece::Circle { center, radius } => {
                let inside = norm(sub(p, center)) < radius;
                let contact = if inside { radius - r } else { radius + r };
                point_hit(p, v, g, center, contact, inside, horizon)
            }
            #[cfg(feature = "dim3")]
            Piece::Triangle { corners: [a, ..], normal, .. } | Piece::Disc { center: a, normal, .. } => {
                let s0 = dot(sub(p, a), normal);
                let side = if s0 >= 0.0 { 1.0 } else { -1.0 };
                let t = outward_crossing(side * s0 - r, side * dot(v, normal), side * dot(g, normal));
                if t <= horizon && self.face_normal_over(flight(p, v, g, t)).is_some() { t } else { f64::INFINITY }
            }
            #[cfg(feature = "dim3")]
            Piece::Edge { a, tangent, length, radius } => {
                let h = line_clearance(sub(p, a), v, g, tangent, radius + r, 1.0);
                later_root(&h, horizon, |t| {
                    let u = dot(sub(flight(p, v, g, t), a), tangent);
                    (0.0..=length).contains(&u)
                })
            }
            #[cfg(feature = "dim3")]
            Piece::Tube { a, axis, radius, .. } => {
                earliest_descending_root(&line_clearance(sub(p, a), v, g, axis, radius - r, -1.0), horizon).delay()
            }
        }
    }

    /// On a face, ± its normal (towards `p`) when `p` lies over the face; `None` off it or for other pieces.
    #[cfg(feature = "dim3")]
    fn face_normal_over(&self, p: Vector) -> Option<Vector> {
        let (origin, normal, over) = match *self {
            Piece::Triangle { corners, normal, inward } => {
                (corners[0], normal, (0..3).all(|k| dot(sub(p, corners[k]), inward[k]) >= 0.0))
            }
            Piece::Disc { center, normal, radius } => {
                let d = sub(p, center);
                let s = dot(d, normal);
                (center, normal, dot(d, d) - s * s <= radius * radius)
            }
            _ => return None,
        };
        let side = if dot(sub(p, origin), normal) >= 0.0 { 1.0 } else { -1.0 };
        over.then(|| scale(side, normal))
    }

    /// The point of the piece nearest to `p` (of a tube's side, from inside).
    #[cfg(feature = "dim3")]
    fn nearest_point(&self, p: Vector) -> Vector {
        let on_line = |a: Vector, e: Vector, lo: f64, hi: f64| add(a, scale(dot(sub(p, a), e).clamp(lo, hi), e));
        match *self {
            Piece::Circle { center, radius } => {
                let d = sub(p, center);
                add(center, scale(radius / norm(d), d))
            }
            Piece::Triangle { corners, .. } => {
                if let Some(n) = self.face_normal_over(p) {
                    return sub(p, scale(dot(sub(p, corners[0]), n), n));
                }
                let mut best = corners[0];
                for k in 0..3 {
                    let (a, b) = (corners[k], corners[(k + 1) % 3]);
                    let l = norm(sub(b, a));
                    let q = on_line(a, scale(1.0 / l, sub(b, a)), 0.0, l);
                    if norm(sub(p, q)) < norm(sub(p, best)) {
                        best = q;
                    }
                }
                best
            }
            Piece::Disc { center, normal, radius } => {
                let d = sub(p, center);
                let planar = sub(d, scale(dot(d, normal), normal));
                let l = norm(planar);
                if l <= radius { add(center, planar) } else { add(center, scale(radius / l, planar)) }
            }
            Piece::Edge { a, tangent, length, radius } => {
                let q = on_line(a, tangent, 0.0, length);
                let d = sub(p, q);
                add(q, scale(radius / norm(d), d))
            }
            Piece::Tube { a, axis, radius, .. } => {
                let q = on_line(a, axis, f64::NEG_INFINITY, f64::INFINITY);
                let d = sub(p, q);
                add(q, scale(radius / norm(d), d))
            }
        }
    }
}

/// Where a centre in parabolic flight from p (velocity v, acceleration g) is after t.
#[cfg(feature = "dim3")]
fn flight(p: Vector, v: Vector, g: Vector, t: f64) -> Vector {
    std::array::from_fn(|k| p[k] + t * (v[k] + 0.5 * g[k] * t))
}

/// Earliest time the centre (r(t) = p + v t + ½ g t²) comes to distance `s` from `c`: h(t) = |r − c|² − s²
/// (from outside) or s² − |r − c|² (from inside), a quartic under gravity.
pub(super) fn point_hit(p: Vector, v: Vector, g: Vector, c: Vector, s: f64, inside: bool, horizon: f64) -> f64 {
    let d = sub(p, c);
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

/// sign · (|d⊥(t)|² − s²), d(t) = d + v t + ½ g t² and d⊥ its part normal to the unit `e`: the clearance of a
/// centre from the tube of radius s about a line (from outside, sign 1; from inside, −1), a quartic.
#[cfg(feature = "dim3")]
fn line_clearance(d: Vector, v: Vector, g: Vector, e: Vector, s: f64, sign: f64) -> [f64; 5] {
    let (x0, x1, x2) = (dot(d, e), dot(v, e), 0.5 * dot(g, e));
    [
        sign * (dot(d, d) - x0 * x0 - s * s),
        sign * (2.0 * dot(d, v) - 2.0 * x0 * x1),
        sign * (dot(v, v) + dot(d, g) - (x1 * x1 + 2.0 * x0 * x2)),
        sign * (dot(v, g) - 2.0 * x1 * x2),
        sign * (0.25 * dot(g, g) - x2 * x2),
    ]
}

/// h(t₀ + τ) as a polynomial in τ (a Taylor shift of a quartic).
#[cfg(feature = "dim3")]
fn shifted(h: &[f64; 5], t0: f64) -> [f64; 5] {
    let binomial = [
        [1.0, 0.0, 0.0, 0.0, 0.0],
        [1.0, 1.0, 0.0, 0.0, 0.0],
        [1.0, 2.0, 1.0, 0.0, 0.0],
        [1.0, 3.0, 3.0, 1.0, 0.0],
        [1.0, 4.0, 6.0, 4.0, 1.0],
    ];
    std::array::from_fn(|k| (k..5).map(|j| binomial[j][k] * h[j] * t0.powi((j - k) as i32)).sum())
}

/// The earliest descending root of the quartic clearance `h` within `horizon` at which `valid` holds: where the
/// first lies off the piece (a tube met beyond its segment's end), the next one is tried — a quartic has at most
/// two.
#[cfg(feature = "dim3")]
fn later_root(h: &[f64; 5], horizon: f64, valid: impl Fn(f64) -> bool) -> f64 {
    let mut t = earliest_descending_root(h, horizon).delay();
    for _ in 0..2 {
        if !t.is_finite() || valid(t) {
            return t;
        }
        // Out of the tube again (h rises through 0), then the next entry.
        let below = shifted(h, t).map(|c| -c);
        let up = t + earliest_descending_root(&below, horizon - t).delay();
        if !up.is_finite() {
            return f64::INFINITY;
        }
        t = up + earliest_descending_root(&shifted(h, up), horizon - up).delay();
    }
    if t.is_finite() && valid(t) { t } else { f64::INFINITY }
}

/// Box the particle's centre can reach within [0, t], grown by `margin`.
pub(super) fn swept_box(p: Vector, v: Vector, g: Vector, t: f64, margin: f64) -> Aabb {
    let mut lo = [0.0; DIM];
    let mut hi = [0.0; DIM];
    for k in 0..DIM {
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
    Aabb::new(point(lo), point(hi))
}
