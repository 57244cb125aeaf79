//! A disc dropped into a polyline funnel never leaves the inside of the walls over 10⁶ events: after every event,
//! the whole parabolic flight since the previous event is sampled and its distance to every wall segment checked
//! with an independent point–segment distance.

use granular::config::Scene;
use granular::engine::Gravity;
use granular::scene::build;
use granular::types::DiscState;

const ARMS: [[[f64; 2]; 3]; 2] = [[[0.0, 20.0], [9.0, 10.0], [9.0, 8.0]], [[20.0, 20.0], [11.0, 10.0], [11.0, 8.0]]];

fn distance_to_segment(p: [f64; 2], a: [f64; 2], b: [f64; 2]) -> f64 {
    let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
    let u = (((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / (dx * dx + dy * dy)).clamp(0.0, 1.0);
    (p[0] - a[0] - u * dx).hypot(p[1] - a[1] - u * dy)
}

#[test]
fn disc_in_a_funnel_never_crosses_a_wall() {
    let arm = |k: usize| format!("{:?}", ARMS[k].to_vec());
    let text = format!(
        r#"
        seed = 9
        [domain]
        size = [20.0, 30.0]
        gravity = [0.0, -1.0]
        [[particles]]
        count = 1
        placement = {{ xyz = "unused" }}
        [[boundary]]
        type = "polyline"
        points = {}
        [[boundary]]
        type = "polyline"
        points = {}
        [[boundary]]
        type = "wall"
        point = [0.0, 0.0]
        normal = [1.0, 0.0]
        [[boundary]]
        type = "wall"
        point = [20.0, 0.0]
        normal = [-1.0, 0.0]
        [[boundary]]
        type = "thermal_base"
        temperature = 6.0
        [run]
        time = 1.0
    "#,
        arm(0),
        arm(1)
    );
    let dir = std::env::temp_dir().join(format!("granular-funnel-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("drop.xyz"), "1\nProperties=pos:R:2:velo:R:2\n6.3 25.0 0.7 0.0\n").unwrap();
    let mut scene = Scene::parse(&text.replace("unused", "drop.xyz"), "funnel", &[]).unwrap();
    scene.base_dir = dir.clone();
    let mut sim = build(&scene, Gravity { g: [0.0, -1.0] }).unwrap();
    let (r, _) = sim.radius_mass(0);
    let (mut t_prev, DiscState { pos: mut p_prev, vel: mut v_prev, .. }) = (sim.time(), sim.state_of(0));
    let mut worst = f64::INFINITY;
    let mut worst_at_events: f64 = 0.0;
    let mut through_spout = 0;
    for _ in 0..1_000_000 {
        sim.step().expect("the disc always has an event");
        let (t, DiscState { pos: p, vel: v, .. }) = (sim.time(), sim.state_of(0));
        worst_at_events = worst_at_events.max(sim.audit().max_penetration);
        let dt = t - t_prev;
        for k in 0..=8 {
            let s = dt * k as f64 / 8.0;
            let q = [p_prev[0] + v_prev[0] * s, p_prev[1] + v_prev[1] * s - 0.5 * s * s];
            for arm in ARMS {
                for seg in arm.windows(2) {
                    worst = worst.min(distance_to_segment(q, seg[0], seg[1]) - r);
                }
            }
            assert!(q[0] >= r - 1e-9 && q[0] <= 20.0 - r + 1e-9 && q[1] >= r - 1e-9, "left the box at {q:?}");
        }
        if (p_prev[1] >= 8.0) != (p[1] >= 8.0) {
            through_spout += 1;
        }
        (t_prev, p_prev, v_prev) = (t, p, v);
    }
    eprintln!(
        "closest approach to a funnel wall: {worst:.3e} σ between events, penetration {worst_at_events:.3e} σ at \
         events; spout passages: {through_spout}; t = {:.1}",
        sim.time()
    );
    // Between events the samples are built from absolute times (ulp ≈ 3e-11 at t ≈ 2e5, times |v| ≲ 10).
    assert!(worst > -1e-9, "the disc crossed a funnel wall by {worst}");
    assert!(worst_at_events < 1e-12, "penetration {worst_at_events} at an event");
    assert!(through_spout >= 10, "the disc must actually pass through the spout ({through_spout} passages)");
    std::fs::remove_dir_all(dir).unwrap();
}
