//! The disc walls' contact times against hand-worked cases and brute force.

use super::*;
use plane::{PolylineWall, SegmentWall};

fn domain() -> DomainInfo {
    DomainInfo { origin: [0.0; 2], length: [10.0; 2], periodic: [false; 2], gravity: [0.0, -1.0], ..Default::default() }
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
    let points: Vec<[f64; 2]> = (0..=10_000).map(|k| [k as f64 * 0.1, if k % 2 == 0 { 0.0 } else { 0.05 }]).collect();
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
        assert!((fast - brute).abs() <= 1e-12 * brute.abs().max(1.0) || fast == brute, "case {k}: {fast} vs {brute}");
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
