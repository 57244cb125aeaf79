//! Static walls of any shape drawn with parry: for discs (parry2d) segment, polyline, cuboid, ball and compounds
//! of these; for spheres (parry3d) cuboid, ball, capsule, cylinder and triangle mesh. The half-space is `wall`.
//!
//! Every wall is decomposed into pieces (`pieces`: faces, edges, corners, round surfaces), each with an exact
//! contact time, held in a parry bounding-volume hierarchy. A prediction only examines the pieces whose boxes meet
//! the region the particle can reach before its next other event, so a polyline of 10⁴ segments or a mesh of 10⁴
//! triangles costs little more than one piece.

use super::wall::{check_tangential, dot, reflect, rub};
use super::{Boundary, DiscState, DomainInfo, Hit};
use crate::types::math::{Vector, ZERO};
use crate::types::{ConfigError, SimRng, check_finite_vector, check_positive, check_range};
#[cfg(feature = "dim3")]
use pieces::point;
use pieces::{Piece, swept_box};
use serde::{Deserialize, Serialize};

use parry::bounding_volume::Aabb;
use parry::math::{Isometry, Vector as ParryVector};
use parry::partitioning::{Bvh, BvhBuildStrategy};
use parry::shape::Cuboid;
#[cfg(not(feature = "dim3"))]
use parry2d_f64 as parry;
#[cfg(feature = "dim3")]
use parry3d_f64 as parry;

mod pieces;
#[cfg(not(feature = "dim3"))]
mod plane;
#[cfg(feature = "dim3")]
mod solid;
#[cfg(not(feature = "dim3"))]
pub use plane::{CompoundWall, Part, PolylineWall, SegmentWall};
#[cfg(feature = "dim3")]
pub use solid::{CapsuleWall, CylinderWall, MeshWall};

/// Pieces plus their bounding-volume hierarchy; built by `prepare`.
#[derive(Clone, Default)]
pub(crate) struct Geometry {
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

    fn predict(&self, disc: &DiscState, g: Vector, horizon: f64) -> Hit {
        let mut best = f64::INFINITY;
        let region = horizon.is_finite().then(|| swept_box(disc.pos, disc.vel, g, horizon, disc.radius));
        self.pieces_in(region, |k| best = best.min(self.pieces[k].hit(disc, g, horizon.min(best))));
        if best.is_finite() { Hit::At(best) } else { Hit::Never }
    }

    /// The piece nearest to `p` among those within `reach` of it (all pieces without a hierarchy).
    fn nearest(&self, p: Vector, reach: f64) -> Option<(usize, f64)> {
        let mut best: Option<(usize, f64)> = None;
        self.pieces_in(Some(swept_box(p, ZERO, ZERO, 0.0, reach)), |k| {
            let d = self.pieces[k].distance(p);
            if best.is_none_or(|(_, b)| d < b) {
                best = Some((k, d));
            }
        });
        best
    }

    /// Reflect off the piece the particle is hitting: among the pieces it touches (within roundoff of contact),
    /// the one it approaches fastest. In a concave corner it touches two pieces and leaves one of them.
    fn collide(&self, disc: &mut DiscState, restitution: f64, tangential: Option<f64>) {
        let (p, r) = (disc.pos, disc.radius);
        let touch = 1e-9 * p.iter().fold(1.0 + r, |s, x| s + x.abs());
        let mut best: Option<(Vector, f64)> = None;
        self.pieces_in(Some(swept_box(p, ZERO, ZERO, 0.0, r + touch)), |k| {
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

    /// Clearance from the nearest piece; a particle farther than one radius from every piece reports that lower bound.
    fn clearance(&self, pos: Vector, radius: f64) -> f64 {
        self.nearest(pos, 2.0 * radius).map_or(radius, |(_, d)| (d - radius).min(radius))
    }
}

/// Which side of a closed wall the particles live on.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Side {
    /// A container: particles inside.
    #[default]
    Inside,
    /// An obstacle: particles outside.
    Outside,
}

/// The fields and trait methods every shape shares; `$pieces` turns the shape's parameters into pieces, and
/// `$wrong_side` tells (for closed shapes) whether a particle's centre is on the side the particles may not be.
macro_rules! shape_wall {
    ($ty:ident, $name:literal, $doc:literal, { $($field:tt)* }, $pieces:expr, $wrong_side:expr, $check:expr) => {
        #[doc = $doc]
        #[derive(Clone, Debug, Serialize, Deserialize)]
        #[serde(deny_unknown_fields)]
        pub struct $ty {
            $($field)*
            /// Restitution e_w of particle–wall impacts.
            #[serde(default = "crate::types::one")]
            pub restitution: f64,
            /// Rough particles: tangential restitution β_w ∈ [−1, 1] of an impact (absent: smooth). Needs a rough
            /// rule.
            #[serde(default, skip_serializing_if = "Option::is_none")]
            pub tangential_restitution: Option<f64>,
            #[serde(skip)]
            pub(crate) geometry: $crate::boundary::shapes::Geometry,
        }

        #[typetag::serde(name = $name)]
        impl Boundary for $ty {
            fn predict(&self, disc: &DiscState, gravity: Vector, _now: f64, horizon: f64) -> Hit {
                self.geometry.predict(disc, gravity, horizon)
            }

            fn collide(&mut self, disc: &mut DiscState, _now: f64, _rng: &mut SimRng) {
                self.geometry.collide(disc, self.restitution, self.tangential_restitution)
            }

            fn is_rough(&self) -> bool {
                self.tangential_restitution.is_some()
            }

            fn clearance(&self, pos: Vector, radius: f64, _now: f64) -> f64 {
                let c = self.geometry.clearance(pos, radius);
                let wrong: fn(&$ty, Vector) -> bool = $wrong_side;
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
                self.geometry = $crate::boundary::shapes::Geometry::new(pieces(self));
            }

            fn label(&self) -> String {
                format!("{} ({} pieces)", $name, self.geometry.pieces.len())
            }
        }
    };
}
use shape_wall;

fn check_point(key: &str, p: Vector) -> Result<(), ConfigError> {
    check_finite_vector(key, p)
}

/// A rotation: an angle in radians for discs, a rotation vector (axis × angle, radians) for spheres.
#[cfg(not(feature = "dim3"))]
pub type Rotation = f64;
/// A rotation: an angle in radians for discs, a rotation vector (axis × angle, radians) for spheres.
#[cfg(feature = "dim3")]
pub type Rotation = [f64; 3];

/// The cuboid's placement.
fn cuboid_isometry(c: &CuboidWall) -> Isometry<f64> {
    #[cfg(not(feature = "dim3"))]
    let rotation = c.rotation;
    #[cfg(feature = "dim3")]
    let rotation = ParryVector::from(c.rotation);
    Isometry::new(ParryVector::from(c.center), rotation)
}

/// The cuboid's pieces: its four sides (discs); its twelve triangles, twelve edges and eight corners (spheres).
fn cuboid_pieces(c: &CuboidWall) -> Vec<Piece> {
    let shape = Cuboid::new(ParryVector::from(c.half_extents));
    #[cfg(not(feature = "dim3"))]
    {
        let v = cuboid_vertices(c, &shape);
        (0..v.len()).map(|k| Piece::segment(v[k], v[(k + 1) % v.len()])).collect()
    }
    #[cfg(feature = "dim3")]
    {
        let (vertices, triangles) = shape.to_trimesh();
        let iso = cuboid_isometry(c);
        let vertices: Vec<Vector> = vertices.iter().map(|p| (iso * p).coords.into()).collect();
        solid::mesh_pieces(&vertices, &triangles)
    }
}

/// The rectangle's corners in order.
#[cfg(not(feature = "dim3"))]
fn cuboid_vertices(c: &CuboidWall, shape: &Cuboid) -> Vec<Vector> {
    let iso = cuboid_isometry(c);
    shape
        .to_polyline()
        .into_iter()
        .map(|p| {
            let q = iso * p;
            [q.x, q.y]
        })
        .collect()
}

/// Whether `p` is inside the cuboid.
fn inside_cuboid(c: &CuboidWall, p: Vector) -> bool {
    #[cfg(not(feature = "dim3"))]
    {
        plane::inside_convex(&cuboid_vertices(c, &Cuboid::new(ParryVector::from(c.half_extents))), p)
    }
    #[cfg(feature = "dim3")]
    {
        let local = cuboid_isometry(c).inverse_transform_point(&point(p));
        (0..3).all(|k| local[k].abs() <= c.half_extents[k])
    }
}

shape_wall!(CuboidWall, "cuboid", "A rectangle (spheres: a box) of half extents `half_extents` about `center`, rotated by `rotation` (discs: an angle in radians; spheres: a rotation vector, axis × angle); particles live `inside` it (a box) or `outside` (an obstacle).", {
    /// Centre of the cuboid.
    pub center: Vector,
    /// Half extents along the cuboid's own axes (all > 0).
    pub half_extents: Vector,
    /// Rotation about the centre (default none): an angle in radians for discs, a rotation vector for spheres.
    #[serde(default)]
    pub rotation: Rotation,
    /// Which side the particles live on: `inside` (default, a box) or `outside` (an obstacle).
    #[serde(default)]
    pub side: Side,
}, cuboid_pieces, |c, p| inside_cuboid(c, p) != (c.side == Side::Inside), |c, key| {
    check_point(&format!("{key}.center"), c.center)?;
    for (k, &h) in c.half_extents.iter().enumerate() {
        check_positive(&format!("{key}.half_extents[{k}]"), h)?;
    }
    #[cfg(not(feature = "dim3"))]
    {
        check_range(&format!("{key}.rotation"), c.rotation, -1e6, 1e6)
    }
    #[cfg(feature = "dim3")]
    {
        check_finite_vector(&format!("{key}.rotation"), c.rotation)
    }
});

shape_wall!(BallWall, "ball", "A circle (spheres: a sphere) of `radius` about `center`: a round container (`inside`) or obstacle (`outside`).", {
    /// Centre.
    pub center: Vector,
    /// Radius (> 0).
    pub radius: f64,
    /// Which side the particles live on: `inside` (default, a container) or `outside` (an obstacle).
    #[serde(default)]
    pub side: Side,
}, |b| vec![Piece::Circle { center: b.center, radius: b.radius }], |b, p| {
    (crate::types::math::norm(crate::types::math::sub(p, b.center)) < b.radius) != (b.side == Side::Inside)
}, |b, key| {
    check_point(&format!("{key}.center"), b.center)?;
    check_positive(&format!("{key}.radius"), b.radius)
});

/// The shapes of both dimensions built in Rust (the geometry is made by `prepare`), smooth; set
/// `tangential_restitution` for a rough wall.
impl CuboidWall {
    /// A box (`Side::Inside`) or obstacle of `half_extents` about `center`, turned by `rotation`.
    pub fn new(center: Vector, half_extents: Vector, rotation: Rotation, side: Side, restitution: f64) -> Self {
        CuboidWall {
            center,
            half_extents,
            rotation,
            side,
            restitution,
            tangential_restitution: None,
            geometry: Geometry::default(),
        }
    }
}

impl BallWall {
    /// A round container (`Side::Inside`) or obstacle of `radius` about `center`.
    pub fn new(center: Vector, radius: f64, side: Side, restitution: f64) -> Self {
        BallWall { center, radius, side, restitution, tangential_restitution: None, geometry: Geometry::default() }
    }
}

#[cfg(all(test, not(feature = "dim3")))]
mod tests;
