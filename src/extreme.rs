//! Stiff and extreme cases: each runs to its end with time advancing, no NaN, no overlap or wall penetration beyond
//! 10⁻⁹ σ and the energy identity holding, or stops at once with an error that says what happened and what to
//! change. `tests/extreme.rs` runs the CI-sized set, `granular stress` the long one.

use crate::collision::Elastic;
use crate::config::Scene;
use crate::engine::{DiscInit, FreeFlight, Gravity, Halt, Simulation};
use crate::scene::{WithSimulation, build_and};
use serde::Serialize;
use std::time::Instant;

pub use crate::types::OVERLAP_TOLERANCE;
/// Largest relative residual of the energy identity accepted.
pub const ENERGY_TOLERANCE: f64 = 1e-9;

/// What a case must do.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub enum Expect {
    /// Run to the end with every invariant holding.
    Complete,
    /// Stop with an error containing this text.
    Stop(&'static str),
}

/// One extreme case.
#[derive(Clone, Debug)]
pub struct Case {
    /// Name, unique within [`cases`].
    pub name: &'static str,
    /// What counts as success.
    pub expect: Expect,
    kind: Kind,
}

#[derive(Clone, Debug)]
enum Kind {
    /// A scene (TOML), run until its `run.time` / `run.events`, audited at `audits` points; `check` looks at the
    /// end state.
    Scene { toml: String, audits: u32, check: Check },
    /// A hexagonal crystal of `n` discs at increasing area fractions: the pressure must grow towards close packing
    /// as free-volume theory says.
    Compression { n: usize, fractions: Vec<f64>, events_per_stage: u64 },
    /// One disc bouncing on an elastic floor until `until`: bounce times against the exact period.
    LongClock { until: f64 },
    /// A scene whose disc 0 is launched upwards at 10⁶ × the thermal speed of the second group.
    Launched { toml: String, audits: u32 },
}

#[derive(Clone, Copy, Debug)]
enum Check {
    None,
    /// Kinetic energy at the end at most this fraction of the initial.
    ComesToRest(f64),
}

/// How a case ended.
#[derive(Clone, Debug, Serialize)]
pub struct Outcome {
    /// The case's name.
    pub name: String,
    /// What counted as success.
    pub expect: Expect,
    /// Whether the case met its expectation.
    pub passed: bool,
    /// "completed", or the error that stopped the run.
    pub status: String,
    /// Why the case failed its expectation (empty if it passed).
    pub failure: String,
    /// Events processed.
    pub events: u64,
    /// Simulated time reached.
    pub sim_time: f64,
    /// Wall-clock seconds.
    pub wall_seconds: f64,
    /// Largest overlap found by the audits, in σ.
    pub max_overlap: f64,
    /// Largest wall penetration found by the audits, in σ.
    pub max_penetration: f64,
    /// |E_end − E_start − injected + dissipated| / E_start (exact energy identity).
    pub energy_residual: f64,
    /// Case-specific measurement.
    pub detail: String,
}

impl Outcome {
    /// Header of the table [`Outcome::row`] fills.
    pub fn header() -> String {
        format!(
            "{:<62} {:<7} {:>11} {:>12} {:>8} {:>9} {:>9} {:>10}  detail",
            "case", "result", "events", "sim time", "wall s", "overlap", "penetr.", "energy"
        )
    }

    /// One table row: result, events, time, invariants, detail, and the error that stopped the case if any.
    pub fn row(&self) -> String {
        format!(
            "{:<62} {:<7} {:>11} {:>12.4e} {:>8.2} {:>9.1e} {:>9.1e} {:>+10.1e}  {}{}{}",
            self.name,
            if self.passed { "ok" } else { "FAILED" },
            self.events,
            self.sim_time,
            self.wall_seconds,
            self.max_overlap,
            self.max_penetration,
            self.energy_residual,
            self.detail,
            if self.status == "completed" { String::new() } else { format!(" [stopped: {}]", self.status) },
            if self.passed { String::new() } else { format!("\n    failure: {}", self.failure) }
        )
    }
}

fn elastic_gas(n: u64, phi: f64, events: u64) -> String {
    let l = (n as f64 * std::f64::consts::PI / (4.0 * phi)).sqrt();
    format!(
        "seed = 11\n[domain]\nsize = [{l}, {l}]\nperiodic = [\"x\", \"y\"]\n[[particles]]\ncount = {n}\n\
         placement = \"lattice\"\n[collision]\ntype = \"elastic\"\n[run]\nevents = {events}\n"
    )
}

fn cooling_gas(n: u64, phi: f64, rule: &str, events: u64) -> String {
    let l = (n as f64 * std::f64::consts::PI / (4.0 * phi)).sqrt();
    format!(
        "seed = 5\n[domain]\nsize = [{l}, {l}]\nperiodic = [\"x\", \"y\"]\n[[particles]]\ncount = {n}\n\
         placement = \"lattice\"\n[collision]\n{rule}\n[run]\nevents = {events}\n"
    )
}

/// Discs dropped on an inelastic floor between elastic side walls, no driving.
fn settling_bed(rule: &str, time: f64) -> String {
    format!(
        "seed = 2\n[domain]\nsize = [40.0, 20.0]\ngravity = [0.0, -1.0]\n[[particles]]\ncount = 30\n\
         region = [[0.0, 0.0], [40.0, 10.0]]\ntemperature = 2.0\n[collision]\n{rule}\n\
         [[boundary]]\ntype = \"wall\"\npoint = [0.0, 0.0]\nnormal = [0.0, 1.0]\nrestitution = 0.5\n\
         [[boundary]]\ntype = \"wall\"\npoint = [0.0, 0.0]\nnormal = [1.0, 0.0]\n\
         [[boundary]]\ntype = \"wall\"\npoint = [40.0, 0.0]\nnormal = [-1.0, 0.0]\n[run]\ntime = {time}\n"
    )
}

/// A bed of `n` discs over a vibrating base with amplitude `a` and frequency `omega`.
fn vibrated(n: u64, a: f64, omega: f64, temperature: f64, time: f64) -> String {
    format!(
        "seed = 4\n[domain]\nsize = [20.0, 20.0]\nperiodic = [\"x\"]\ngravity = [0.0, -1.0]\n[[particles]]\n\
         count = {n}\nregion = [[0.0, 1.0], [20.0, 8.0]]\ntemperature = {temperature}\n[collision]\n\
         type = \"constant\"\nrestitution = 0.9\n[[boundary]]\ntype = \"vibrating_base\"\namplitude = {a:e}\n\
         omega = {omega:e}\n[run]\ntime = {time}\n"
    )
}

/// The cases; `long` gives the versions of `granular stress` (longer runs, larger systems).
///
/// ```
/// use granular::extreme::{cases, run_case};
///
/// let all = cases(false);
/// let single = all.iter().find(|c| c.name.contains("single")).expect("a single-disc case");
/// let outcome = run_case(single);
/// assert!(outcome.passed, "{}", outcome.failure);
/// ```
pub fn cases(long: bool) -> Vec<Case> {
    let scale = |ci: u64, stress: u64| if long { stress } else { ci };
    let scene = |name, expect, toml: String, check| Case {
        name,
        expect,
        kind: Kind::Scene { toml, audits: if long { 100 } else { 20 }, check },
    };
    let tc = "type = \"tc\"\nt_c = 1e-3\ninner = { type = \"constant\", restitution = 0.3 }";
    let e03 = "type = \"constant\"\nrestitution = 0.3";
    let tc_bed = "type = \"tc\"\nt_c = 1e-2\ninner = { type = \"constant\", restitution = 0.5 }";
    let e05 = "type = \"constant\"\nrestitution = 0.5";
    vec![
        scene(
            "inelastic collapse: cooling at e = 0.3, φ = 0.4, no guard",
            Expect::Stop("inelastic collapse"),
            cooling_gas(scale(400, 4000), 0.4, e03, scale(20_000_000, 200_000_000)),
            Check::None,
        ),
        scene(
            "inelastic collapse guarded: TC model, t_c = 1e-3",
            Expect::Complete,
            cooling_gas(scale(400, 4000), 0.4, tc, scale(2_000_000, 50_000_000)),
            Check::None,
        ),
        scene(
            "bed at rest: inelastic floor under gravity, TC guard",
            Expect::Complete,
            settling_bed(tc_bed, if long { 2000.0 } else { 300.0 }),
            Check::ComesToRest(1e-4),
        ),
        scene(
            "bed at rest without a guard",
            Expect::Stop("inelastic collapse"),
            settling_bed(e05, if long { 2000.0 } else { 300.0 }),
            Check::None,
        ),
        scene(
            "vibrating base: ω = 10⁴ (bed frequency 1), a = 10⁻⁶ σ",
            Expect::Complete,
            vibrated(20, 1e-6, 1e4, 1.0, if long { 500.0 } else { 50.0 }),
            Check::None,
        ),
        scene(
            "vibrating base: Γ = aω²/g = 10⁵ (a = 0.1, ω = 10³)",
            Expect::Complete,
            vibrated(20, 0.1, 1e3, 1.0, if long { 50.0 } else { 5.0 }),
            Check::None,
        ),
        scene(
            "vibrating base much faster than the discs (aω = 10, T = 10⁻⁴)",
            Expect::Complete,
            vibrated(20, 1e-2, 1e3, 1e-4, if long { 200.0 } else { 20.0 }),
            Check::None,
        ),
        scene(
            "elastic discs, periodic, energy drift",
            Expect::Complete,
            elastic_gas(1000, 0.5, scale(2_000_000, 100_000_000)),
            Check::None,
        ),
        scene(
            "dense crystal φ = 0.85 (hexagonal lattice)",
            Expect::Complete,
            crystal(400, 0.85, scale(1_000_000, 20_000_000)),
            Check::None,
        ),
        Case {
            name: "compression towards close packing: crystal φ = 0.85 → 0.905",
            expect: Expect::Complete,
            kind: Kind::Compression {
                n: 400,
                fractions: vec![0.85, 0.88, 0.89, 0.90, 0.905],
                events_per_stage: scale(400_000, 10_000_000),
            },
        },
        scene(
            "polydisperse: size ratio 10",
            Expect::Complete,
            format!(
                "seed = 6\n[domain]\nsize = [100.0, 100.0]\nperiodic = [\"x\", \"y\"]\n[[particles]]\ncount = 20\n\
                 radius = 5.0\n[[particles]]\ncount = 1500\nradius = 0.5\n[collision]\ntype = \"elastic\"\n\
                 [run]\nevents = {}\n",
                scale(500_000, 20_000_000)
            ),
            Check::None,
        ),
        scene(
            "a single disc, periodic",
            Expect::Complete,
            "seed = 1\n[domain]\nsize = [5.0, 5.0]\nperiodic = [\"x\", \"y\"]\n[[particles]]\ncount = 1\n\
             [collision]\ntype = \"elastic\"\n[run]\ntime = 10000.0\n"
                .into(),
            Check::None,
        ),
        Case {
            name: "a disc launched at 10⁶ × the thermal speed under gravity",
            expect: Expect::Complete,
            kind: Kind::Launched {
                audits: if long { 100 } else { 20 },
                toml: format!(
                    "seed = 8\n[domain]\nsize = [30.0, 30.0]\nperiodic = [\"x\"]\ngravity = [0.0, -1.0]\n\
                 cell_size = 4.0\n[[particles]]\ncount = 1\nregion = [[10.0, 1.0], [20.0, 3.0]]\n[[particles]]\ncount = 20\n\
                 temperature = {}\nregion = [[0.0, 4.0], [10.0, 8.0]]\n[collision]\ntype = \"elastic\"\n[[boundary]]\n\
                 type = \"wall\"\npoint = [0.0, 0.0]\nnormal = [0.0, 1.0]\n[run]\ntime = {}\n",
                    if long { "0.01" } else { "1e-4" },
                    if long { 2.1e5 } else { 2.1e4 }
                ),
            },
        },
        Case {
            name: "a long clock: t up to 10⁸",
            expect: Expect::Complete,
            kind: Kind::LongClock { until: 1e8 + 1000.0 },
        },
    ]
}

struct Drive {
    audits: u32,
    check: Check,
    until: f64,
    events: u64,
}

struct Tally {
    status: Result<(), String>,
    failure: Vec<String>,
    events: u64,
    sim_time: f64,
    max_overlap: f64,
    max_penetration: f64,
    energy_residual: f64,
    detail: String,
}

impl Tally {
    fn new() -> Self {
        Tally {
            status: Ok(()),
            failure: vec![],
            events: 0,
            sim_time: 0.0,
            max_overlap: 0.0,
            max_penetration: 0.0,
            energy_residual: 0.0,
            detail: String::new(),
        }
    }

    fn failed(why: String) -> Self {
        Tally { status: Err(why), ..Tally::new() }
    }

    fn absorb(&mut self, other: Tally) {
        self.failure.extend(other.failure);
        if self.status.is_ok() {
            self.status = other.status;
        }
        self.events += other.events;
        self.sim_time = other.sim_time;
        self.max_overlap = self.max_overlap.max(other.max_overlap);
        self.max_penetration = self.max_penetration.max(other.max_penetration);
        if other.energy_residual.abs() > self.energy_residual.abs() {
            self.energy_residual = other.energy_residual;
        }
    }
}

impl WithSimulation for Drive {
    type Output = Tally;
    fn run<F: FreeFlight>(self, mut sim: Simulation<F>) -> Tally {
        drive_to(&mut sim, self.audits, self.check, self.until, self.events)
    }
}

/// Relative residual of (ΔKE + ΔPE) − (injected − dissipated).
fn energy_residual<F: FreeFlight>(sim: &Simulation<F>, initial: f64) -> f64 {
    let c = sim.counters();
    let e = sim.kinetic_energy() + sim.potential_energy();
    let injected: f64 = c.boundary_energy.iter().sum();
    let scale = initial.abs().max(e.abs()).max(c.dissipated).max(f64::MIN_POSITIVE);
    ((e - initial) - (injected - c.dissipated)) / scale
}

/// Run `sim` to absolute time `until` or `events` events, auditing at `audits` evenly spaced points.
fn drive_to<F: FreeFlight>(sim: &mut Simulation<F>, audits: u32, check: Check, until: f64, events: u64) -> Tally {
    let initial = sim.kinetic_energy() + sim.potential_energy();
    let ke0 = sim.kinetic_energy();
    let mut t = Tally::new();
    let start_events = sim.counters().events();
    for k in 1..=audits {
        let before = (sim.time(), sim.counters().events());
        let target_time = if until.is_finite() { until * k as f64 / audits as f64 } else { f64::INFINITY };
        let target_events = if events < u64::MAX { start_events + events * k as u64 / audits as u64 } else { u64::MAX };
        let budget = target_events.saturating_sub(sim.counters().events());
        let halt = sim.run(target_time, budget);
        let audit = sim.audit();
        t.max_overlap = t.max_overlap.max(audit.max_overlap);
        t.max_penetration = t.max_penetration.max(audit.max_penetration);
        if matches!(halt, Halt::Stalled | Halt::Fault) {
            t.status = Err(sim.stop_reason().unwrap_or_default());
            break;
        }
        if !audit.finite {
            t.status = Err(format!("a non-finite position or velocity at t = {}", sim.time()));
            break;
        }
        if halt == Halt::Exhausted {
            t.failure.push(format!("no events left at t = {}", sim.time()));
            break;
        }
        if sim.time() <= before.0 && sim.counters().events() > before.1 {
            t.failure.push(format!(
                "time did not advance over {} events at t = {}",
                sim.counters().events() - before.1,
                before.0
            ));
        }
    }
    t.events = sim.counters().events() - start_events;
    t.sim_time = sim.time();
    t.energy_residual = energy_residual(sim, initial);
    if let Check::ComesToRest(fraction) = check {
        let ke = sim.kinetic_energy();
        t.detail = format!("kinetic energy {ke:.3e} of {ke0:.3e} at the start");
        if t.status.is_ok() && ke > fraction * ke0 {
            t.failure.push(format!("kinetic energy {ke:.3e} is above {fraction:e} of the initial {ke0:.3e}"));
        }
    }
    t
}

/// Run one case and judge it against its expectation.
pub fn run_case(case: &Case) -> Outcome {
    let started = Instant::now();
    let tally = match &case.kind {
        Kind::Scene { toml, audits, check } => run_scene(case.name, toml, *audits, *check),
        Kind::Compression { n, fractions, events_per_stage } => compression(*n, fractions, *events_per_stage),
        Kind::LongClock { until } => long_clock(*until),
        Kind::Launched { toml, audits } => launched(case.name, toml, *audits),
    };
    let wall = started.elapsed().as_secs_f64();
    let mut failure = tally.failure.clone();
    let status = match &tally.status {
        Ok(()) => "completed".to_string(),
        Err(e) => e.clone(),
    };
    match (&case.expect, &tally.status) {
        (Expect::Complete, Ok(())) => {
            if tally.max_overlap > OVERLAP_TOLERANCE {
                failure.push(format!("overlap {:.3e} σ", tally.max_overlap));
            }
            if tally.max_penetration > OVERLAP_TOLERANCE {
                failure.push(format!("wall penetration {:.3e} σ", tally.max_penetration));
            }
            if tally.energy_residual.is_nan() || tally.energy_residual.abs() > ENERGY_TOLERANCE {
                failure.push(format!("energy identity residual {:.3e}", tally.energy_residual));
            }
        }
        (Expect::Complete, Err(e)) => failure.push(format!("stopped: {e}")),
        (Expect::Stop(text), Ok(())) => failure.push(format!("ran to the end; expected a stop with \"{text}\"")),
        (Expect::Stop(text), Err(e)) => {
            if !e.contains(text) {
                failure.push(format!("stopped with \"{e}\"; expected \"{text}\""));
            }
            if !e.contains("t_c") {
                failure.push("the error does not say what to change".into());
            }
        }
    }
    Outcome {
        name: case.name.to_string(),
        expect: case.expect.clone(),
        passed: failure.is_empty(),
        status,
        failure: failure.join("; "),
        events: tally.events,
        sim_time: tally.sim_time,
        wall_seconds: wall,
        max_overlap: tally.max_overlap,
        max_penetration: tally.max_penetration,
        energy_residual: tally.energy_residual,
        detail: tally.detail,
    }
}

fn run_scene(name: &str, toml: &str, audits: u32, check: Check) -> Tally {
    let scene = match Scene::parse(toml, name, &[]) {
        Ok(s) => s,
        Err(e) => return Tally::failed(e.to_string()),
    };
    let until = scene.run.time.unwrap_or(f64::INFINITY);
    let events = scene.run.events.unwrap_or(u64::MAX);
    build_and(&scene, Drive { audits, check, until, events }).unwrap_or_else(|e| Tally::failed(e.to_string()))
}

/// Disc 0 leaves the floor at 10⁶ × the others' thermal speed √T (10⁵ for T = 0.01 in the long version, 10⁴ for
/// T = 10⁻⁴ in CI); it lands after 2 × 10⁵ (2 × 10⁴) and the run goes on a tenth of that.
fn launched(name: &str, toml: &str, audits: u32) -> Tally {
    let scene = match Scene::parse(toml, name, &[]) {
        Ok(s) => s,
        Err(e) => return Tally::failed(e.to_string()),
    };
    let scene = &scene;
    let mut discs = match crate::scene::initial_discs(scene) {
        Ok(d) => d,
        Err(e) => return Tally::failed(e.to_string()),
    };
    discs[0].pos = [20.0, 2.0];
    let thermal = scene.particles[1].temperature.sqrt();
    discs[0].vel = [0.0, 1e6 * thermal];
    let g = Gravity { g: scene.domain.gravity };
    match crate::scene::build_with(scene, g, &discs) {
        Ok(mut sim) => {
            let until = scene.run.time.unwrap_or(f64::INFINITY);
            let mut t = drive_to(&mut sim, audits, Check::None, until, u64::MAX);
            let (p, v) = sim.state_of(0);
            let c = sim.counters();
            t.detail = format!(
                "launched disc at y = {:.6e}, v_y = {:.6e} at t = {:.3e}; {} pair, {} boundary, {} cell events",
                p[1],
                v[1],
                sim.time(),
                c.pair,
                c.boundary,
                c.cell
            );
            t
        }
        Err(e) => Tally::failed(e.to_string()),
    }
}

/// Scene text of a periodic hexagonal crystal of `n` discs (20 per row) at area fraction `phi`.
fn crystal(n: u64, phi: f64, events: u64) -> String {
    // Triangular lattice of spacing a: φ = π / (2√3 a²).
    let a = (std::f64::consts::PI / (2.0 * 3f64.sqrt() * phi)).sqrt();
    let rows = n / 20;
    format!(
        "seed = 3\n[domain]\nsize = [{w}, {h}]\nperiodic = [\"x\", \"y\"]\n[[particles]]\ncount = {n}\n\
         placement = \"hexagonal\"\n[collision]\ntype = \"elastic\"\n[run]\nevents = {events}\n",
        w = 20.0 * a,
        h = rows as f64 * a * 3f64.sqrt() / 2.0
    )
}

struct Pressure {
    events: u64,
}

impl WithSimulation for Pressure {
    type Output = (Tally, f64);
    fn run<F: FreeFlight>(self, mut sim: Simulation<F>) -> (Tally, f64) {
        let events = self.events;
        // Equilibrate a quarter, measure the rest: Z = 1 + Σ r·Δp / (2 N T t) in 2D, T = KE / N.
        sim.run(f64::INFINITY, events / 4);
        let (v0, t0) = (sim.counters().virial, sim.time());
        let tally = drive_to(&mut sim, 4, Check::None, f64::INFINITY, events - events / 4);
        let z = 1.0 + (sim.counters().virial - v0) / (2.0 * sim.kinetic_energy() * (sim.time() - t0));
        (tally, z)
    }
}

/// Crystals at increasing φ: each must run clean, and Z = PA/(NT) must rise and stay within 5% of the free-volume
/// value 1 / (1 − √(φ/φ_cp)) near close packing (φ ≥ 0.88), where that theory becomes exact (Salsburg & Wood 1962:
/// Z → 2/(1 − φ/φ_cp) in 2D).
fn compression(n: usize, fractions: &[f64], events: u64) -> Tally {
    let phi_cp = std::f64::consts::PI / (2.0 * 3f64.sqrt());
    let mut total = Tally::new();
    let mut zs = vec![];
    for &phi in fractions {
        let text = crystal(n as u64, phi, events);
        let scene = match Scene::parse(&text, "crystal", &[]) {
            Ok(s) => s,
            Err(e) => {
                total.status = Err(e.to_string());
                return total;
            }
        };
        match build_and(&scene, Pressure { events }) {
            Ok((stage, z)) => {
                total.absorb(stage);
                zs.push((phi, z));
            }
            Err(e) => {
                total.status = Err(e.to_string());
                return total;
            }
        }
    }
    let mut parts = vec![];
    for (k, &(phi, z)) in zs.iter().enumerate() {
        let free_volume = 1.0 / (1.0 - (phi / phi_cp).sqrt());
        parts.push(format!("φ = {phi}: Z = {z:.2} (free volume {free_volume:.2})"));
        if k > 0 && z <= zs[k - 1].1 {
            total.failure.push(format!("Z fell from {:.2} to {z:.2} at φ = {phi}", zs[k - 1].1));
        }
        if phi >= 0.88 && (z / free_volume - 1.0).abs() > 0.05 {
            total.failure.push(format!("Z = {z:.2} at φ = {phi}, free volume {free_volume:.2}"));
        }
    }
    total.detail = parts.join("; ");
    total
}

/// One disc bouncing elastically on a floor (g = 1), launched at 10³: period 2000. Run to `until` and compare the
/// bounce count and the height with the exact motion.
fn long_clock(until: f64) -> Tally {
    let domain = crate::boundary::DomainInfo {
        origin: [0.0; 2],
        length: [10.0, 10.0],
        periodic: [true, false],
        gravity: [0.0, -1.0],
        cell_size: 0.0,
    };
    let floor: Box<dyn crate::boundary::Boundary> =
        Box::new(crate::boundary::Wall { point: [0.0, 0.0], normal: [0.0, 1.0], restitution: 1.0 });
    let disc = DiscInit { pos: [5.0, 0.5], vel: [0.1, 1e3], radius: 0.5, mass: 1.0 };
    let mut t = Tally::new();
    let mut sim =
        match Simulation::new(Gravity { g: [0.0, -1.0] }, domain, &[disc], Box::new(Elastic {}), vec![floor], 1) {
            Ok(s) => s,
            Err(e) => {
                t.status = Err(e.to_string());
                return t;
            }
        };
    t.absorb(drive_to(&mut sim, 50, Check::None, until, u64::MAX));
    let period = 2000.0;
    let phase = until - period * (until / period).floor();
    let exact = 0.5 + 1e3 * phase - 0.5 * phase * phase;
    let (p, _) = sim.state_of(0);
    let bounces = sim.counters().boundary;
    let expected = (until / period).floor() as u64;
    t.detail = format!("{bounces} bounces (exact {expected}); height {:.9e} against {exact:.9e}", p[1]);
    if bounces != expected {
        t.failure.push(format!("{bounces} bounces, exact {expected}"));
    }
    // Each bounce time carries roundoff of the local clock only (re-basing keeps it at 10⁻¹³ of the period).
    if (p[1] - exact).abs() > 1e-3 {
        t.failure.push(format!("height {} against the exact {exact}", p[1]));
    }
    t
}
