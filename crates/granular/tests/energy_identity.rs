//! Exact bookkeeping: energy injected by boundaries − energy dissipated in collisions = change of kinetic +
//! potential energy, to roundoff, for every base model and every collision rule, with gravity on.

use granular::config::Scene;
use granular::engine::Gravity;
use granular::scene::build;

const BASES: [&str; 7] = [
    r#"type = "vibrating_base"
amplitude = 0.05
omega = 40.0
restitution = 0.9"#,
    r#"type = "vibrating_base_small_amplitude"
amplitude = 0.05
omega = 40.0"#,
    r#"type = "stochastic_base"
amplitude = 0.05
omega = 40.0"#,
    r#"type = "stochastic_base"
amplitude = 0.05
omega = 40.0
weighting = "none""#,
    r#"type = "thermal_base"
temperature = 2.0"#,
    r#"type = "sawtooth_base"
speed = 1.5
restitution = 0.8"#,
    r#"type = "wall"
point = [0.0, 0.0]
normal = [0.0, 1.0]"#,
];

const RULES: [&str; 6] = [
    r#"type = "elastic""#,
    r#"type = "constant"
restitution = 0.7"#,
    r#"type = "velocity_dependent"
model = "power_law"
e0 = 0.6
v0 = 1.0"#,
    r#"type = "velocity_dependent"
model = "viscoelastic"
dissipation = 0.05
kappa = 1.0"#,
    r#"type = "tc"
t_c = 1e-3
inner = { type = "constant", restitution = 0.5 }"#,
    r#"type = "tc"
t_c = 1e-3
inner = { type = "velocity_dependent", model = "power_law", e0 = 0.5, v0 = 2.0 }"#,
];

fn scene(base: &str, rule: &str) -> Scene {
    let text = format!(
        r#"
        seed = 3
        [domain]
        size = [20.0, 30.0]
        gravity = [0.0, -1.0]
        [[particles]]
        count = 60
        placement = "random"
        region = [[0.0, 1.0], [20.0, 12.0]]
        temperature = 2.0
        [collision]
        {rule}
        [[boundary]]
        {base}
        [[boundary]]
        type = "wall"
        point = [0.0, 0.0]
        normal = [1.0, 0.0]
        restitution = 0.95
        [[boundary]]
        type = "polyline"
        points = [[20.0, 0.0], [20.0, 15.0], [15.0, 40.0]]
        [run]
        time = 1.0
    "#
    );
    Scene::parse(&text, "identity", &[]).unwrap()
}

#[test]
fn energy_identity_holds_for_every_base_and_rule() {
    for base in BASES {
        for rule in RULES {
            let s = scene(base, rule);
            let mut sim = build(&s, Gravity { g: [0.0, -1.0] }).unwrap();
            let e0 = sim.kinetic_energy() + sim.potential_energy();
            sim.run(f64::INFINITY, 100_000);
            let c = sim.counters();
            let e1 = sim.kinetic_energy() + sim.potential_energy();
            let injected: f64 = c.boundary_energy.iter().sum();
            let scale = e0.abs() + c.dissipated + c.boundary_energy.iter().map(|x| x.abs()).sum::<f64>();
            let residual = ((e1 - e0) - (injected - c.dissipated)).abs() / scale;
            let audit = sim.audit();
            let name = format!("{} / {}", base.lines().next().unwrap(), rule.lines().next().unwrap());
            assert!(sim.time() > 0.1, "{name}: time stalled at {}", sim.time());
            assert!(residual < 1e-11, "{name}: relative residual {residual:e}");
            assert!(audit.finite && audit.max_overlap < 1e-9 && audit.max_penetration < 1e-9, "{name}: {audit:?}");
        }
    }
}
