//! Walls of any shape for spheres (parry3d): cuboid, ball, capsule, cylinder and triangle mesh.
//!
//! Criteria, written before the runs:
//! - Hand-worked contacts under g = 1 along −z, sphere radius ½, from rest: onto a cuboid's top face (fall
//!   √(2 · 2.5)), onto the top edge of a cube turned 45° about y and onto the top corner of a cube turned to stand
//!   on a corner (the edge and corner at heights √2 and √3 above the centre), onto a capsule's body and its end
//!   cap (0.8 above the axis at 0.6 beyond the end), beside the cap (never); inside a ball and a cylinder, a sphere
//!   leaving the axis at speed 1 meets the wall when its centre is ρ − ½ from the axis. Each to 10⁻¹².
//! - Against an independent geometry: for 300 random parabolic flights per shape, the predicted contact time is the
//!   first time parry3d's own point query (distance to the shape, or from inside to its boundary) puts the centre
//!   within ½ of the wall — found by scanning the flight every 10⁻³ and bisecting — to 10⁻⁸ (the bisection's
//!   width 10⁻¹², roundoff near a tangent meeting); flights that scan no contact within 4 time units predict
//!   none. Shapes: a rotated cuboid obstacle and container, a ball both ways, a capsule, a cylinder container, and
//!   a cube as a triangle mesh written by hand (its own diagonals, not parry's) against parry's cuboid.
//! - A flight that meets a capsule's tube first beyond the end (not a contact) and the tube again over the body: the
//!   later entry is the contact (the second descending root); so is it at 41 speeds along the axis, each against
//!   parry's capsule scanned along the flight (added after a review found the later-root search fragile).
//! - Dynamics: 120 elastic spheres under gravity in a closed cylinder with a capsule post and a mesh ramp, for 10⁵
//!   collisions: kinetic + potential energy conserved to 10⁻¹⁰ relative, no wall penetration beyond 10⁻⁹; perfectly
//!   rough elastic spheres (β = β_w = 1, 40 of them) in a rotated cuboid with a ball obstacle: translational + rotational energy to 10⁻¹⁰.
//! - Bad input names the key: a two-component cuboid centre, a mesh index past the vertices, a degenerate triangle,
//!   a capsule with a = b, a cylinder of radius 0.
//!
//! Changed after the first run, none of them a tolerance: the counts (200 and 150 spheres could not be placed at
//! random in the regions first written; 120 and 40 can), and the two-component centre is checked through a scene
//! file only (a bare boundary table's serde error has no path; the scene's now names `boundary[0].center`).

use granular3d::boundary::Boundary;
use granular3d::config::Scene;
use granular3d::scene::AnySimulation;
use granular3d::types::{DiscState, DomainInfo, Hit};
use parry3d_f64::math::{Isometry, Point, Vector};
use parry3d_f64::query::PointQuery;
use parry3d_f64::shape::{Ball, Capsule, Cuboid, Cylinder};
use rand::{RngExt, SeedableRng};
use rand_xoshiro::Xoshiro256PlusPlus;

const G: [f64; 3] = [0.0, 0.0, -1.0];
const R: f64 = 0.5;

fn wall(text: &str) -> Box<dyn Boundary> {
    let mut w: Box<dyn Boundary> = toml::from_str(text).unwrap_or_else(|e| panic!("{text}: {e}"));
    w.validate("boundary[0]", &DomainInfo::default()).unwrap();
    w.prepare(&DomainInfo::default());
    w
}

fn contact(w: &dyn Boundary, pos: [f64; 3], vel: [f64; 3], g: [f64; 3]) -> f64 {
    w.predict(&DiscState::smooth(pos, vel, R, 1.0), g, 0.0, f64::INFINITY).delay()
}

fn close(t: f64, expected: f64, what: &str) {
    assert!((t - expected).abs() <= 1e-12 * expected.max(1.0), "{what}: {t} vs {expected}");
}

#[test]
fn hand_worked_contacts() {
    let cuboid =
        wall("type = \"cuboid\"\ncenter = [5.0, 5.0, 2.0]\nhalf_extents = [2.0, 2.0, 1.0]\nside = \"outside\"");
    close(contact(&*cuboid, [5.0, 5.0, 6.0], [0.0; 3], G), 5f64.sqrt(), "cuboid face");
    let quarter = std::f64::consts::FRAC_PI_4;
    let edge_up = wall(&format!(
        "type = \"cuboid\"\ncenter = [5.0, 5.0, 2.0]\nhalf_extents = [1.0, 1.0, 1.0]\nrotation = [0.0, {quarter}, 0.0]\nside = \"outside\""
    ));
    close(contact(&*edge_up, [5.0, 5.3, 6.0], [0.0; 3], G), (2.0 * (4.0 - 2f64.sqrt() - R)).sqrt(), "cube edge");
    // Turn (1, 1, 1)/√3 onto z: about (1, −1, 0)/√2 by arccos(1/√3).
    let angle = (1.0 / 3f64.sqrt()).acos() / 2f64.sqrt();
    let corner_up = wall(&format!(
        "type = \"cuboid\"\ncenter = [5.0, 5.0, 2.0]\nhalf_extents = [1.0, 1.0, 1.0]\nrotation = [{angle}, {}, 0.0]\nside = \"outside\"",
        -angle
    ));
    close(contact(&*corner_up, [5.0, 5.0, 6.0], [0.0; 3], G), (2.0 * (4.0 - 3f64.sqrt() - R)).sqrt(), "cube corner");
    let capsule = wall("type = \"capsule\"\na = [3.0, 5.0, 2.0]\nb = [7.0, 5.0, 2.0]\nradius = 0.5");
    close(contact(&*capsule, [5.0, 5.0, 6.0], [0.0; 3], G), (2.0f64 * 3.0).sqrt(), "capsule body");
    close(contact(&*capsule, [7.6, 5.0, 6.0], [0.0; 3], G), (2.0f64 * 3.2).sqrt(), "capsule cap");
    assert_eq!(contact(&*capsule, [8.1, 5.0, 6.0], [0.0; 3], G), f64::INFINITY, "beside the cap");
    let ball = wall("type = \"ball\"\ncenter = [5.0, 5.0, 5.0]\nradius = 4.0");
    close(contact(&*ball, [5.0, 5.0, 5.0], [0.6, 0.0, 0.8], [0.0; 3]), 3.5, "inside a ball");
    let cylinder = wall("type = \"cylinder\"\na = [5.0, 5.0, 0.0]\nb = [5.0, 5.0, 10.0]\nradius = 3.0");
    close(contact(&*cylinder, [5.0, 5.0, 5.0], [0.6, 0.8, 0.0], G), 2.5, "inside a cylinder");
    // Along the axis: the cap at z = 0 when the centre is ½ above it.
    close(contact(&*cylinder, [5.0, 5.0, 5.0], [0.0; 3], G), (2.0f64 * 4.5).sqrt(), "onto the cylinder's cap");
}

#[test]
fn shapes_built_in_rust_are_the_scene_files_shapes() {
    // Criterion (before the run): each typed constructor gives the wall its scene-file table gives, contact for
    // contact (the same flights as `hand_worked_contacts`, bit for bit).
    use granular3d::boundary::{BallWall, CapsuleWall, CuboidWall, CylinderWall, MeshWall, Side};
    let built: Vec<(Box<dyn Boundary>, &str)> = vec![
        (
            Box::new(CuboidWall::new([5.0, 5.0, 2.0], [2.0, 2.0, 1.0], [0.0; 3], Side::Outside, 1.0)),
            "type = \"cuboid\"\ncenter = [5.0, 5.0, 2.0]\nhalf_extents = [2.0, 2.0, 1.0]\nside = \"outside\"",
        ),
        (
            Box::new(CapsuleWall::new([3.0, 5.0, 2.0], [7.0, 5.0, 2.0], 0.5, 1.0)),
            "type = \"capsule\"\na = [3.0, 5.0, 2.0]\nb = [7.0, 5.0, 2.0]\nradius = 0.5",
        ),
        (
            Box::new(BallWall::new([5.0, 5.0, 5.0], 4.0, Side::Inside, 1.0)),
            "type = \"ball\"\ncenter = [5.0, 5.0, 5.0]\nradius = 4.0",
        ),
        (
            Box::new(CylinderWall::new([5.0, 5.0, 0.0], [5.0, 5.0, 10.0], 3.0, 1.0)),
            "type = \"cylinder\"\na = [5.0, 5.0, 0.0]\nb = [5.0, 5.0, 10.0]\nradius = 3.0",
        ),
        (
            Box::new(MeshWall::new(vec![[3.0, 3.0, 2.0], [7.0, 3.0, 2.0], [5.0, 7.0, 2.5]], vec![[0, 1, 2]], 1.0)),
            "type = \"mesh\"\nvertices = [[3.0, 3.0, 2.0], [7.0, 3.0, 2.0], [5.0, 7.0, 2.5]]\ntriangles = [[0, 1, 2]]",
        ),
    ];
    for (mut typed, text) in built {
        typed.validate("boundary[0]", &DomainInfo::default()).unwrap();
        typed.prepare(&DomainInfo::default());
        let read = wall(text);
        for (pos, vel) in [([5.0, 5.0, 6.0], [0.0; 3]), ([7.6, 5.0, 6.0], [0.0; 3]), ([5.0, 5.0, 5.0], [0.6, 0.8, 0.0])]
        {
            assert_eq!(contact(&*typed, pos, vel, G).to_bits(), contact(&*read, pos, vel, G).to_bits(), "{text}");
        }
        assert_eq!(typed.label(), read.label());
    }
}

#[test]
fn a_flight_that_grazes_the_tube_beyond_the_end_meets_the_body_later() {
    // The capsule's axis along x at (y, z) = (5, 7); the sphere's transverse flight is the parabola
    // z − 7 = 1.2 − ½(t − t₀)², y − 5 = −1.2 + t/√6, which meets the circle of radius 1 (ρ + R) four times; x falls
    // at speed 0.96 so that the first entry is at x = 8.5 (beyond the end at 7, and beyond its cap) and the second
    // over the body.
    let capsule = wall("type = \"capsule\"\na = [3.0, 5.0, 7.0]\nb = [7.0, 5.0, 7.0]\nradius = 0.5");
    let vy = 1.0 / 6f64.sqrt();
    let t0 = 1.2 / vy;
    let transverse = |t: f64| ((-1.2 + vy * t).powi(2) + (1.2 - 0.5 * (t - t0).powi(2)).powi(2)).sqrt();
    // The entries, by bisection on the transverse distance (independent of the solver).
    let root = |mut a: f64, mut b: f64| {
        for _ in 0..200 {
            let m = 0.5 * (a + b);
            if (transverse(m) > 1.0) == (transverse(a) > 1.0) { a = m } else { b = m }
        }
        a
    };
    let (t1, t2) = (root(0.5, 1.5), root(3.0, 3.8));
    let vx = -0.96;
    let x0 = 8.5 - vx * t1;
    assert!(x0 + vx * t2 > 3.0 && x0 + vx * t2 < 7.0, "the second entry is over the body");
    let pos = [x0, 5.0 - 1.2, 7.0 + 1.2 - 0.5 * t0 * t0];
    let t = contact(&*capsule, pos, [vx, vy, t0], G);
    println!("first entry {t1:.6} (x = 8.5, off the body), second {t2:.6}; predicted {t:.6}");
    assert!((t - t2).abs() < 1e-9, "{t} vs {t2}");
    // The same flight at 41 speeds along the axis, 0.8 to 1.2: the first entry beyond the end for some, over the body
    // for others; each against parry's capsule scanned along the flight.
    let shape = Capsule::new(Point::new(3.0, 5.0, 7.0), Point::new(7.0, 5.0, 7.0), 0.5);
    let clear = |p: [f64; 3]| parry_clearance(&shape, &Isometry::identity(), false, p);
    for k in 0..=40 {
        let vx = -0.8 - 0.01 * k as f64;
        let pos = [8.5 - vx * t1, pos[1], pos[2]];
        let (t, expected) = (contact(&*capsule, pos, [vx, vy, t0], G), scanned(&clear, pos, [vx, vy, t0], 6.0));
        assert!((t - expected).abs() <= 1e-8 || (t > 6.0 && expected.is_infinite()), "vx = {vx}: {t} vs {expected}");
    }
}

/// Clearance of a sphere centre from a shape per parry3d: outside an obstacle, the distance to the solid; inside a
/// container, the distance to its boundary (negative outside) — minus the sphere's radius.
fn parry_clearance(shape: &dyn PointQuery, iso: &Isometry<f64>, inside: bool, p: [f64; 3]) -> f64 {
    let q = Point::from(p);
    if inside {
        let proj = shape.project_point(iso, &q, false);
        let d = (proj.point - q).norm();
        (if proj.is_inside { d } else { -d }) - R
    } else {
        shape.distance_to_point(iso, &q, true) - R
    }
}

/// The first time within `horizon` that the flight comes within R, scanning every 10⁻³ and bisecting.
fn scanned(clear: &dyn Fn([f64; 3]) -> f64, pos: [f64; 3], vel: [f64; 3], horizon: f64) -> f64 {
    let at = |t: f64| std::array::from_fn(|k| pos[k] + t * (vel[k] + 0.5 * G[k] * t));
    let dt = 1e-3;
    let mut a = 0.0;
    while a < horizon {
        let b = a + dt;
        if clear(at(b)) < 0.0 {
            let (mut lo, mut hi) = (a, b);
            while hi - lo > 1e-12 {
                let m = 0.5 * (lo + hi);
                if clear(at(m)) < 0.0 { hi = m } else { lo = m }
            }
            return hi;
        }
        a = b;
    }
    f64::INFINITY
}

/// A cube of half side `h` about `c` as twelve triangles, each face split along the diagonal parry does not use.
fn cube_mesh(c: [f64; 3], h: f64) -> String {
    let mut vertices = vec![];
    for k in 0..8 {
        let s = |bit: usize| if k >> bit & 1 == 1 { h } else { -h };
        vertices.push(format!("[{}, {}, {}]", c[0] + s(0), c[1] + s(1), c[2] + s(2)));
    }
    // Faces as corner quadruples in order around each face; split along (1, 3).
    let faces = [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]];
    let triangles: Vec<String> = faces
        .iter()
        .flat_map(|f| [format!("[{}, {}, {}]", f[0], f[1], f[3]), format!("[{}, {}, {}]", f[1], f[2], f[3])])
        .collect();
    format!("type = \"mesh\"\nvertices = [{}]\ntriangles = [{}]", vertices.join(", "), triangles.join(", "))
}

#[test]
fn contact_times_match_parrys_own_distances_along_random_flights() {
    let rotation = [0.3, -0.5, 0.2];
    let iso = Isometry::new(Vector::new(5.0, 5.0, 5.0), Vector::from(rotation));
    let at = |p: [f64; 3]| Isometry::translation(p[0], p[1], p[2]);
    // The cylinder along z from z = 1 to 9 (parry's Cylinder is along y: turn it).
    let cyl_iso = Isometry::new(Vector::new(5.0, 5.0, 5.0), Vector::new(std::f64::consts::FRAC_PI_2, 0.0, 0.0));
    type Case = (&'static str, String, Box<dyn PointQuery>, Isometry<f64>, bool);
    let cases: Vec<Case> = vec![
        (
            "rotated cuboid obstacle",
            format!(
                "type = \"cuboid\"\ncenter = [5.0, 5.0, 5.0]\nhalf_extents = [1.5, 1.0, 0.7]\nrotation = {rotation:?}\nside = \"outside\""
            ),
            Box::new(Cuboid::new(Vector::new(1.5, 1.0, 0.7))),
            iso,
            false,
        ),
        (
            "rotated cuboid container",
            format!(
                "type = \"cuboid\"\ncenter = [5.0, 5.0, 5.0]\nhalf_extents = [4.0, 3.5, 3.0]\nrotation = {rotation:?}"
            ),
            Box::new(Cuboid::new(Vector::new(4.0, 3.5, 3.0))),
            iso,
            true,
        ),
        (
            "ball obstacle",
            "type = \"ball\"\ncenter = [5.0, 5.0, 5.0]\nradius = 1.5\nside = \"outside\"".into(),
            Box::new(Ball::new(1.5)),
            at([5.0; 3]),
            false,
        ),
        (
            "ball container",
            "type = \"ball\"\ncenter = [5.0, 5.0, 5.0]\nradius = 4.0".into(),
            Box::new(Ball::new(4.0)),
            at([5.0; 3]),
            true,
        ),
        (
            "capsule",
            "type = \"capsule\"\na = [3.0, 4.0, 5.0]\nb = [7.0, 6.0, 5.5]\nradius = 0.8".into(),
            Box::new(Capsule::new(Point::new(3.0, 4.0, 5.0), Point::new(7.0, 6.0, 5.5), 0.8)),
            Isometry::identity(),
            false,
        ),
        (
            "cylinder container",
            "type = \"cylinder\"\na = [5.0, 5.0, 1.0]\nb = [5.0, 5.0, 9.0]\nradius = 3.5".into(),
            Box::new(Cylinder::new(4.0, 3.5)),
            cyl_iso,
            true,
        ),
        ("cube mesh", cube_mesh([5.0; 3], 1.2), Box::new(Cuboid::new(Vector::new(1.2, 1.2, 1.2))), at([5.0; 3]), false),
    ];
    let mut rng = Xoshiro256PlusPlus::seed_from_u64(11);
    for (name, text, shape, shape_iso, inside) in &cases {
        let w = wall(text);
        let clear = |p: [f64; 3]| parry_clearance(shape.as_ref(), shape_iso, *inside, p);
        let (mut met, mut worst) = (0, 0.0f64);
        for k in 0..300 {
            // A start with room (clearance > 0.05), a velocity towards the middle plus noise.
            let pos = loop {
                let p: [f64; 3] = std::array::from_fn(|_| rng.random_range(1.5..8.5));
                if clear(p) > 0.05 {
                    break p;
                }
            };
            let vel: [f64; 3] = std::array::from_fn(|j| 0.4 * (5.0 - pos[j]) + rng.random_range(-1.0..1.0));
            let expected = scanned(&clear, pos, vel, 4.0);
            let t = w.predict(&DiscState::smooth(pos, vel, R, 1.0), G, 0.0, 4.0);
            let t = if let Hit::At(t) = t { t } else { f64::INFINITY };
            if expected.is_finite() {
                met += 1;
                worst = worst.max((t - expected).abs());
                assert!((t - expected).abs() <= 1e-8, "{name}, flight {k}: predicted {t}, scanned {expected}");
            } else {
                assert!(t > 4.0 - 1e-3, "{name}, flight {k}: predicted {t}, none scanned");
            }
        }
        println!("{name}: {met} of 300 flights meet it; largest difference {worst:.1e}");
        assert!(met >= 30, "{name}: too few contacts ({met}) to test");
    }
}

/// Kinetic (with rotation, for rough spheres) plus potential energy.
fn energy(sim: &AnySimulation) -> f64 {
    let v = sim.view();
    assert!(!v.is_rough() || (0..v.len()).any(|i| v.angular_velocity(i) != [0.0; 3]), "spins are tracked");
    v.kinetic_energy() + v.potential_energy()
}

fn run_and_check(text: &str, what: &str) {
    let scene = Scene::parse(text, what, &[]).unwrap_or_else(|e| panic!("{what}: {e}"));
    let mut sim = AnySimulation::build(&scene).unwrap();
    let e0 = energy(&sim);
    sim.run(f64::INFINITY, 300_000);
    let c = sim.view().counters();
    let drift = (energy(&sim) - e0) / e0;
    let audit = sim.audit();
    println!(
        "{what}: {} pair, {} wall collisions to t = {:.2}; energy drift {drift:.1e}; penetration {:.1e}",
        c.pair,
        c.boundary,
        sim.view().time(),
        audit.max_penetration
    );
    assert!(c.boundary > 1000, "{what}: the walls are met");
    assert!(drift.abs() < 1e-10, "{what}: energy drift {drift}");
    assert!(audit.max_penetration <= 1e-9 && audit.max_overlap <= granular3d::types::OVERLAP_TOLERANCE, "{what}");
}

#[test]
fn elastic_spheres_in_shaped_containers_keep_their_energy_and_stay_inside() {
    // A closed cylinder (radius 4.5, z from 0 to 12) with a tilted capsule post and a mesh ramp of two triangles.
    run_and_check(
        "seed = 3\n[domain]\nsize = [10.0, 10.0, 12.0]\ngravity = [0.0, 0.0, -1.0]\n\
         [[particles]]\ncount = 120\nradius = 0.4\ntemperature = 2.0\nregion = [[2.4, 2.4, 6.0], [7.6, 7.6, 11.5]]\n\
         [[boundary]]\ntype = \"cylinder\"\na = [5.0, 5.0, 0.0]\nb = [5.0, 5.0, 12.0]\nradius = 4.5\n\
         [[boundary]]\ntype = \"capsule\"\na = [5.0, 5.0, 0.0]\nb = [6.0, 5.5, 4.0]\nradius = 0.6\n\
         [[boundary]]\ntype = \"mesh\"\nvertices = [[1.0, 2.0, 0.5], [4.0, 2.0, 3.0], [4.0, 8.0, 3.0], [1.0, 8.0, 0.5]]\n\
         triangles = [[0, 1, 2], [0, 2, 3]]\n[run]\ntime = 1.0\n",
        "cylinder, capsule, ramp",
    );
    // Perfectly rough elastic spheres in a rotated box with a ball obstacle, no gravity.
    run_and_check(
        "seed = 5\n[domain]\nsize = [20.0, 20.0, 20.0]\n\
         [[particles]]\ncount = 40\nradius = 0.4\ntemperature = 1.0\nrotational_temperature = 1.0\n\
         region = [[8.0, 8.0, 8.0], [12.0, 12.0, 11.5]]\n\
         [collision]\ntype = \"rough\"\nrestitution = 1.0\ntangential_restitution = 1.0\n\
         [[boundary]]\ntype = \"cuboid\"\ncenter = [10.0, 10.0, 10.0]\nhalf_extents = [5.0, 4.5, 4.0]\nrotation = [0.3, -0.2, 0.5]\n\
         tangential_restitution = 1.0\n\
         [[boundary]]\ntype = \"ball\"\ncenter = [10.0, 10.0, 13.0]\nradius = 0.8\nside = \"outside\"\ntangential_restitution = 1.0\n\
         [run]\ntime = 1.0\n",
        "rough spheres in a rotated box",
    );
}

#[test]
fn bad_shapes_are_refused_naming_the_key() {
    let cases = [
        (
            "type = \"mesh\"\nvertices = [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]]\ntriangles = [[0, 1, 3]]",
            "boundary[0].triangles[0]",
        ),
        (
            "type = \"mesh\"\nvertices = [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [2.0, 0.0, 0.0]]\ntriangles = [[0, 1, 2]]",
            "boundary[0].triangles[0]",
        ),
        ("type = \"capsule\"\na = [1.0, 1.0, 1.0]\nb = [1.0, 1.0, 1.0]\nradius = 1.0", "boundary[0].b"),
        ("type = \"cylinder\"\na = [1.0, 1.0, 1.0]\nb = [1.0, 1.0, 3.0]\nradius = 0.0", "boundary[0].radius"),
    ];
    for (text, key) in cases {
        let err = match toml::from_str::<Box<dyn Boundary>>(text) {
            Err(e) => e.to_string(),
            Ok(w) => w.validate("boundary[0]", &DomainInfo::default()).unwrap_err().to_string(),
        };
        assert!(err.contains(key), "{text}: {err}");
    }
    // Through a scene file, the whole key.
    let text = "[domain]\nsize = [10.0, 10.0, 10.0]\n[[particles]]\ncount = 2\n\
                [[boundary]]\ntype = \"cuboid\"\ncenter = [5.0, 5.0]\nhalf_extents = [1.0, 1.0, 1.0]\n[run]\ntime = 1.0\n";
    let err = Scene::parse(text, "bad", &[]).map(|_| ()).unwrap_err().to_string();
    assert!(err.contains("boundary[0].center"), "{err}");
}
