//! `granular leidenfrost`: the granular Leidenfrost state — a dense layer floating on a dilute, hot gas — and its
//! boundaries in the plane of the drive S and the number of layers F, in the engine and in the project's
//! hydrodynamic column, beside Eshuis, van der Weele, van der Meer & Lohse (Phys. Rev. Lett. 95, 258001 (2005)).
//!
//! **What could be read of the paper**: its abstract (PubMed 16384510) and the group's abstract for the Newton
//! Institute's 2006 programme: glass beads (d = 4.0 mm) in a vertically vibrated quasi-2D container; above a
//! critical shaking strength, and for enough beads, a crystalline cluster is lifted and carried by a dilute layer of
//! fast beads; a hydrodynamic model with three control parameters, the energy input S, the number of layers F and
//! the inelasticity; the (S, F) phase diagram, the Leidenfrost state between the solid and the gas. The boundary's
//! values, the box, the frequencies and the beads' restitution were not found, so this study sets no published
//! number beside its boundaries: it measures them, in the engine and in the theory, with the criterion below.
//!
//! **The bed** (choices, stated): discs — the monolayer study found the disc bed and spheres between plates the same
//! in every in-plane observable — F layers (F·W discs) in a box W wide with elastic side walls, e = 0.9, on the
//! exact sinusoidal base at ω = 20 √(g/σ) with aω = √S (S = a²ω²/(gσ), Eshuis's energy input): the amplitude
//! a = √S/ω is at most 0.45σ up to S = 81, so the base's own excursion stays inside the first layer's bins and
//! the drive is set by S alone, as in a hydrodynamic model whose base enters through (aω)². The parameters come
//! from [`scaling::driven_bed`] (the `vibrated_box` mapping inverted).
//!
//! **The criterion** (fixed before the runs), on a replica's time-averaged area fraction φ(z) = (π/4) n(z) in the
//! box observer's 0.5σ bins above the base's mean plane: φ_max is the profile's largest value, z_max its height, and
//! φ_under the largest value in the bins below [`UNDER_TOP`] = 1.5σ (where the first layer of a bed resting on the
//! base sits). The replica is
//! - **gas** when φ_max < [`DENSE`] = 0.5 (no dense layer anywhere),
//! - **Leidenfrost** when φ_max ≥ 0.5 and φ_under ≤ [`INVERSION`] · φ_max = φ_max/2 (a dense layer over one at most
//!   half as dense),
//! - **dense** otherwise (a dense bed on the base: Eshuis's solid, or bouncing, bed).
//!
//! A point's state is the state of more than half its replicas, "mixed" without one. Per F the onset of the
//! Leidenfrost state is bracketed between the first Leidenfrost S and the grid's S below it, and the gas likewise
//! (the first gas S above the onset). The theory ([`granular::theory::column`], the same bed through
//! `theory::column_of`) is classified by the same rule on its φ(z), its heights shifted by the contact height
//! 0.5σ into the simulation's; a column it cannot solve is "unsolved". Eshuis's convection (wide boxes) is not
//! looked for: W is narrow and no criterion for rolls is set.

use super::{Print, box_run, scaling, seed_of, theory};
use granular::config::Scene;
use granular::driver::{Job, RunError, Summary, run_jobs, write};
use granular::observe::bed::BoxReport;
use granular::output::svg;
use granular::scenarios::VibratedBox;
use granular::stats::{Estimate, across};
use granular::theory::column::solve;
use std::f64::consts::PI;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// Area fraction from which a layer is dense.
pub const DENSE: f64 = 0.5;
/// The bins below this height (σ above the base's mean plane) are "under" the bed.
pub const UNDER_TOP: f64 = 1.5;
/// A dense layer is floating when what is under it is at most this fraction of its area fraction.
pub const INVERSION: f64 = 0.5;

/// The runs: layers F, drives S, the base's frequency, the restitution, the box, replicas and length.
#[derive(Clone, Debug)]
pub struct Plan {
    /// Layers F (discs per σ of base), ascending.
    pub layers: Vec<f64>,
    /// Drives S = (aω)²/(gσ), ascending.
    pub strengths: Vec<f64>,
    /// The base's radian frequency ω (√(g/σ)).
    pub omega: f64,
    /// Disc–disc restitution e.
    pub restitution: f64,
    /// Box width W (σ).
    pub width: f64,
    /// Independent replicas per point.
    pub replicas: usize,
    /// Run length, equilibration and sampling interval.
    pub time: (f64, f64, f64),
}

impl Plan {
    /// F = 2, 4, 6, 8, 12, 16, 24; S = 1, 4, 9, 16, 25, 36, 49, 64, 81; ω = 20, e = 0.9, W = 100, 3 replicas of 2000 time
    /// units (averages after 500); with `quick` F = 4, 8, 16, S = 4, 16, 36, 64, W = 50, 2 replicas of 600 (after
    /// 200). Given lists replace the defaults.
    pub fn new(quick: bool, layers: Vec<f64>, strengths: Vec<f64>, replicas: Option<usize>) -> Plan {
        let sorted = |v: Vec<f64>, full: &[f64], short: &[f64]| super::sorted_or(v, if quick { short } else { full });
        Plan {
            layers: sorted(layers, &[2.0, 4.0, 6.0, 8.0, 12.0, 16.0, 24.0], &[4.0, 8.0, 16.0]),
            strengths: sorted(
                strengths,
                &[1.0, 4.0, 9.0, 16.0, 25.0, 36.0, 49.0, 64.0, 81.0],
                &[4.0, 16.0, 36.0, 64.0],
            ),
            omega: 20.0,
            restitution: 0.9,
            width: if quick { 50.0 } else { 100.0 },
            replicas: replicas.unwrap_or(if quick { 2 } else { 3 }),
            time: if quick { (600.0, 200.0, 1.0) } else { (2000.0, 500.0, 1.0) },
        }
    }

    /// The bed at F layers and drive S.
    pub fn bed(&self, layers: f64, strength: f64) -> VibratedBox {
        scaling::driven_bed((self.restitution, self.omega), layers, strength.sqrt(), self.width, None)
    }
}

/// A profile's state.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum State {
    /// A dense bed on the base.
    Dense,
    /// A dense layer floating over a dilute one.
    Leidenfrost,
    /// No dense layer.
    Gas,
    /// No state held by more than half the replicas.
    Mixed,
    /// The theory found no column.
    Unsolved,
}

impl State {
    /// The word in the files.
    pub fn word(self) -> &'static str {
        match self {
            State::Dense => "dense",
            State::Leidenfrost => "leidenfrost",
            State::Gas => "gas",
            State::Mixed => "mixed",
            State::Unsolved => "unsolved",
        }
    }

    /// The figure's mark.
    fn letter(self) -> &'static str {
        match self {
            State::Dense => "D",
            State::Leidenfrost => "L",
            State::Gas => "G",
            State::Mixed => "M",
            State::Unsolved => "–",
        }
    }
}

/// A profile's three numbers: φ_max, its height, φ under the bed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Shape {
    /// The largest area fraction.
    pub phi_max: f64,
    /// Its height (σ above the base's mean plane).
    pub z_max: f64,
    /// The largest area fraction below [`UNDER_TOP`].
    pub phi_under: f64,
}

impl Shape {
    /// No profile (an unsolved column): every number NaN.
    pub const UNKNOWN: Shape = Shape { phi_max: f64::NAN, z_max: f64::NAN, phi_under: f64::NAN };

    /// The shape of φ at heights `z` (ascending); NaN entries are skipped.
    pub fn of(z: &[f64], phi: &[f64]) -> Shape {
        let (mut phi_max, mut z_max, mut phi_under) = (f64::NAN, f64::NAN, 0.0_f64);
        for (&h, &p) in z.iter().zip(phi) {
            if !p.is_finite() {
                continue;
            }
            if phi_max.is_nan() || p > phi_max {
                (phi_max, z_max) = (p, h);
            }
            if h < UNDER_TOP {
                phi_under = phi_under.max(p);
            }
        }
        Shape { phi_max, z_max, phi_under }
    }

    /// The criterion of the module documentation.
    pub fn state(&self) -> State {
        if self.phi_max.is_nan() || self.phi_max < DENSE {
            State::Gas
        } else if self.phi_under <= INVERSION * self.phi_max {
            State::Leidenfrost
        } else {
            State::Dense
        }
    }
}

/// One point (F, S): its replicas' states and shapes, and the theory's.
#[derive(Clone, Debug)]
pub struct Point {
    /// F.
    pub layers: f64,
    /// S.
    pub strength: f64,
    /// Discs in the box.
    pub particles: usize,
    /// Replicas that were dense, Leidenfrost, gas.
    pub counts: [usize; 3],
    /// The point's state.
    pub state: State,
    /// φ_max, z_max, φ_under across the replicas.
    pub shape: [Estimate; 3],
    /// The replicas' mean profile: (height, φ, its standard error across replicas).
    pub profile: Vec<(f64, Estimate)>,
    /// The theory's shape (none where the column has no solution).
    pub theory: Option<Shape>,
    /// The theory's φ at the profile's heights (NaN where unsolved).
    pub theory_profile: Vec<f64>,
}

impl Point {
    /// The theory's state: its shape's, or unsolved.
    pub fn theory_state(&self) -> State {
        self.theory.map_or(State::Unsolved, |t| t.state())
    }
}

fn name_of(layers: f64, strength: f64, k: usize) -> String {
    format!("f_{layers}/s_{strength}/r{k}")
}

/// Run (or continue) every point and write `leidenfrost.csv`, `leidenfrost_boundary.csv`,
/// `leidenfrost_profiles.csv`, `leidenfrost.md` and `leidenfrost.svg` to `out`.
pub fn leidenfrost(plan: &Plan, out: &Path, print: Print) -> Result<Vec<Point>, RunError> {
    let (time, equilibrate, every) = plan.time;
    let run = box_run(time, equilibrate, every);
    let mut names = vec![];
    for &f in &plan.layers {
        for &s in &plan.strengths {
            names.extend((0..plan.replicas).map(|k| (f, s, name_of(f, s, k))));
        }
    }
    print(&format!("Leidenfrost study: {} runs", names.len()));
    let jobs = names
        .iter()
        .map(|(f, s, name)| {
            Ok(Job {
                scene: Scene::from_scenario(seed_of(name), &plan.bed(*f, *s), run.clone(), name)?,
                scene_path: PathBuf::from(name),
                marker: serde_json::json!({ "run": name }),
                dir: out.join(name),
                label: name.clone(),
                checkpointing: Default::default(),
            })
        })
        .collect::<Result<Vec<_>, RunError>>()?;
    let runs = run_jobs(&jobs)?;
    let mut points = vec![];
    let r = plan.replicas;
    for (k, chunk) in runs.chunks(r).enumerate() {
        let (f, s, _) = &names[k * r];
        let dirs: Vec<PathBuf> = jobs[k * r..(k + 1) * r].iter().map(|j| j.dir.clone()).collect();
        let p = point(plan, *f, *s, chunk, &dirs)?;
        print(&format!(
            "  F = {f}, S = {s}: {} ({} dense, {} Leidenfrost, {} gas); φ_max {}, z_max {}, φ_under {}; theory {}",
            p.state.word(),
            p.counts[0],
            p.counts[1],
            p.counts[2],
            pm(&p.shape[0]),
            pm(&p.shape[1]),
            pm(&p.shape[2]),
            p.theory_state().word()
        ));
        points.push(p);
    }
    let bounds = boundaries(plan, &points);
    for b in &bounds {
        print(&format!("  F = {}: {}", b.layers, b.sentence()));
    }
    write_files(plan, &points, &bounds, out)?;
    print(&format!(
        "wrote {}/leidenfrost.csv, leidenfrost_boundary.csv, leidenfrost_profiles.csv, leidenfrost.md, leidenfrost.svg",
        out.display()
    ));
    Ok(points)
}

/// One point from its replicas' box reports, and the theory at the same bed.
fn point(plan: &Plan, layers: f64, strength: f64, runs: &[Summary], dirs: &[PathBuf]) -> Result<Point, RunError> {
    let mut profiles = vec![];
    let mut heights = vec![];
    for (s, dir) in runs.iter().zip(dirs) {
        let b = s.box_results().ok_or_else(|| RunError::CheckFailed(format!("{}: no box entry", dir.display())))?;
        let report = BoxReport::read(dir, &b)?;
        let phi: Vec<f64> = report.profiles.density.iter().map(|n| PI / 4.0 * n).collect();
        heights = report.profiles.height;
        profiles.push(phi);
    }
    let shapes: Vec<Shape> = profiles.iter().map(|phi| Shape::of(&heights, phi)).collect();
    let mut counts = [0; 3];
    for s in &shapes {
        counts[match s.state() {
            State::Dense => 0,
            State::Leidenfrost => 1,
            _ => 2,
        }] += 1;
    }
    let state = match counts.iter().position(|&c| 2 * c > shapes.len()) {
        Some(0) => State::Dense,
        Some(1) => State::Leidenfrost,
        Some(_) => State::Gas,
        None => State::Mixed,
    };
    let spread = |f: &dyn Fn(&Shape) -> f64| across(shapes.iter().map(f));
    let profile = (0..heights.len()).map(|b| (heights[b], across(profiles.iter().map(|p| p[b])))).collect();
    let column = theory::column_of(&plan.bed(layers, strength)).map(|c| solve(&c).ok())?;
    let (theory, theory_profile) = match column {
        Some(c) => {
            let z: Vec<f64> = c.z.iter().map(|z| z + theory::CONTACT).collect();
            let at = heights.iter().map(|&h| c.at(h - theory::CONTACT).map_or(0.0, |(n, _)| PI / 4.0 * n)).collect();
            (Some(Shape::of(&z, &c.phi)), at)
        }
        None => (None, vec![f64::NAN; heights.len()]),
    };
    Ok(Point {
        layers,
        strength,
        particles: runs[0].particles,
        counts,
        state,
        shape: [spread(&|s| s.phi_max), spread(&|s| s.z_max), spread(&|s| s.phi_under)],
        profile,
        theory,
        theory_profile,
    })
}

/// Per F, where the Leidenfrost state begins and where the gas does, each bracketed by two grid values of S
/// (NaN below the grid's first S, or where the state never appears), in the engine and in the theory.
#[derive(Clone, Debug, PartialEq)]
pub struct Boundary {
    /// F.
    pub layers: f64,
    /// The engine's onset of the Leidenfrost state and of the gas: (S below, S at).
    pub engine: [(f64, f64); 2],
    /// The theory's.
    pub theory: [(f64, f64); 2],
}

/// A bracket's words: "S in (lo, hi]", "at or below S = hi", or "not on the grid".
pub fn bracket((lo, hi): (f64, f64)) -> String {
    if hi.is_nan() {
        "not on the grid".to_string()
    } else if lo.is_nan() {
        format!("at or below S = {hi}")
    } else {
        format!("S in ({lo}, {hi}]")
    }
}

impl Boundary {
    /// The report's words.
    pub fn sentence(&self) -> String {
        format!(
            "Leidenfrost from {}, gas from {} (theory: {}, {})",
            bracket(self.engine[0]),
            bracket(self.engine[1]),
            bracket(self.theory[0]),
            bracket(self.theory[1])
        )
    }
}

/// The first S at which `states` (one per S, ascending) reach `target` after `from` (an index), bracketed.
fn first(strengths: &[f64], states: &[State], target: State, from: usize) -> ((f64, f64), usize) {
    match (from..states.len()).find(|&k| states[k] == target) {
        Some(k) => ((if k == 0 { f64::NAN } else { strengths[k - 1] }, strengths[k]), k),
        None => ((f64::NAN, f64::NAN), from),
    }
}

/// The boundaries of every F.
pub fn boundaries(plan: &Plan, points: &[Point]) -> Vec<Boundary> {
    plan.layers
        .iter()
        .map(|&f| {
            let row: Vec<&Point> = points.iter().filter(|p| p.layers == f).collect();
            let of = |states: Vec<State>| {
                let (onset, k) = first(&plan.strengths, &states, State::Leidenfrost, 0);
                let (gas, _) = first(&plan.strengths, &states, State::Gas, if onset.1.is_nan() { 0 } else { k });
                [onset, gas]
            };
            Boundary {
                layers: f,
                engine: of(row.iter().map(|p| p.state).collect()),
                theory: of(row.iter().map(|p| p.theory_state()).collect()),
            }
        })
        .collect()
}

fn pm(e: &Estimate) -> String {
    format!("{:.4} ± {:.4}", e.mean, e.stderr)
}

/// The columns of `leidenfrost.csv`, in order.
pub const COLUMNS: &str = "layers,strength,speed,amplitude,gamma,particles,dense,leidenfrost,gas,state,phi_max,\
phi_max_stderr,z_max,z_max_stderr,phi_under,phi_under_stderr,theory_state,theory_phi_max,theory_z_max,theory_phi_under";
/// The columns of `leidenfrost_boundary.csv`, in order.
pub const BOUNDARY_COLUMNS: &str = "layers,leidenfrost_low,leidenfrost_high,gas_low,gas_high,theory_leidenfrost_low,\
theory_leidenfrost_high,theory_gas_low,theory_gas_high";

fn write_files(plan: &Plan, points: &[Point], bounds: &[Boundary], out: &Path) -> Result<(), RunError> {
    let mut csv = format!("{COLUMNS}\n");
    for p in points {
        let v = p.strength.sqrt();
        let t = p.theory.unwrap_or(Shape::UNKNOWN);
        let _ = writeln!(
            csv,
            "{},{},{v},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}",
            p.layers,
            p.strength,
            v / plan.omega,
            v * plan.omega,
            p.particles,
            p.counts[0],
            p.counts[1],
            p.counts[2],
            p.state.word(),
            p.shape[0].mean,
            p.shape[0].stderr,
            p.shape[1].mean,
            p.shape[1].stderr,
            p.shape[2].mean,
            p.shape[2].stderr,
            p.theory_state().word(),
            t.phi_max,
            t.z_max,
            t.phi_under
        );
    }
    write(&out.join("leidenfrost.csv"), csv.as_bytes())?;
    let mut b = format!("{BOUNDARY_COLUMNS}\n");
    for x in bounds {
        let [(a, bb), (c, d)] = x.engine;
        let [(e, f), (g, h)] = x.theory;
        let _ = writeln!(b, "{},{a},{bb},{c},{d},{e},{f},{g},{h}", x.layers);
    }
    write(&out.join("leidenfrost_boundary.csv"), b.as_bytes())?;
    let mut prof = String::from("layers,strength,height,phi,phi_stderr,theory_phi\n");
    for p in points {
        for ((h, e), t) in p.profile.iter().zip(&p.theory_profile) {
            let _ = writeln!(prof, "{},{},{h},{},{},{t}", p.layers, p.strength, e.mean, e.stderr);
        }
    }
    write(&out.join("leidenfrost_profiles.csv"), prof.as_bytes())?;
    write(&out.join("leidenfrost.svg"), plot(plan, points).as_bytes())?;
    write(&out.join("leidenfrost.md"), markdown(plan, points, bounds).as_bytes())
}

/// The phase map: a cell per (S, F), shaded by the fraction of Leidenfrost replicas, marked engine/theory.
fn plot(plan: &Plan, points: &[Point]) -> String {
    let x: Vec<String> = plan.strengths.iter().map(|s| s.to_string()).collect();
    let y: Vec<String> = plan.layers.iter().map(|f| f.to_string()).collect();
    let (mut values, mut marks) = (vec![], vec![]);
    for &f in &plan.layers {
        let row: Vec<&Point> = points.iter().filter(|p| p.layers == f).collect();
        values.push(row.iter().map(|p| p.counts[1] as f64 / plan.replicas as f64).collect());
        marks.push(row.iter().map(|p| format!("{}/{}", p.state.letter(), p.theory_state().letter())).collect());
    }
    svg::category_grid(
        "Engine / theory states (D dense, L Leidenfrost, G gas, M mixed)",
        "S = (aω)²/(gσ)",
        "F (layers)",
        &x,
        &y,
        &values,
        &marks,
        (0.0, 1.0),
        "Leidenfrost replicas",
    )
}

fn markdown(plan: &Plan, points: &[Point], bounds: &[Boundary]) -> String {
    let (time, equilibrate, every) = plan.time;
    let mut md = format!(
        "# The granular Leidenfrost state in the (S, F) plane\n\nDiscs, e = {}, W = {}, elastic side walls, the exact \
         sinusoidal base at ω = {}; {} replicas of {time} time units (averages after {equilibrate}, samples every \
         {every}). Dense: φ_max ≥ {DENSE}; Leidenfrost: also φ_under ≤ {INVERSION} φ_max (φ_under the largest area \
         fraction below {UNDER_TOP}σ); gas: φ_max < {DENSE}.\n\n\
         | F | S | Γ | discs | D/L/G replicas | state | φ_max | z_max | φ_under | theory | theory φ_max | theory z_max | \
         theory φ_under |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|\n",
        plan.restitution, plan.width, plan.omega, plan.replicas
    );
    for p in points {
        let t = p.theory.unwrap_or(Shape::UNKNOWN);
        let _ = writeln!(
            md,
            "| {} | {} | {:.1} | {} | {}/{}/{} | {} | {} | {} | {} | {} | {:.3} | {:.2} | {:.3} |",
            p.layers,
            p.strength,
            p.strength.sqrt() * plan.omega,
            p.particles,
            p.counts[0],
            p.counts[1],
            p.counts[2],
            p.state.word(),
            pm(&p.shape[0]),
            pm(&p.shape[1]),
            pm(&p.shape[2]),
            p.theory_state().word(),
            t.phi_max,
            t.z_max,
            t.phi_under
        );
    }
    let _ = write!(
        md,
        "\n| F \\ S | {} |\n|---|",
        plan.strengths.iter().map(f64::to_string).collect::<Vec<_>>().join(" | ")
    );
    md.push_str(&"---|".repeat(plan.strengths.len()));
    for &f in plan.layers.iter().rev() {
        let row: Vec<String> = points
            .iter()
            .filter(|p| p.layers == f)
            .map(|p| format!("{}/{}", p.state.letter(), p.theory_state().letter()))
            .collect();
        let _ = write!(md, "\n| {f} | {} |", row.join(" | "));
    }
    md.push_str(
        "\n\n| F | Leidenfrost from | gas from | theory: Leidenfrost from | theory: gas from |\n|---|---|---|---|---|\n",
    );
    for b in bounds {
        let [a, c] = b.engine.map(bracket);
        let [t, u] = b.theory.map(bracket);
        let _ = writeln!(md, "| {} | {a} | {c} | {t} | {u} |", b.layers);
    }
    md
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_criterion_tells_a_floating_layer_from_a_resting_bed_and_a_gas() {
        let z: Vec<f64> = (0..20).map(|b| 0.25 + 0.5 * b as f64).collect();
        // A dense layer from 4σ to 7σ over a dilute gas: Leidenfrost.
        let floating: Vec<f64> = z.iter().map(|&h| if (4.0..7.0).contains(&h) { 0.8 } else { 0.1 }).collect();
        let s = Shape::of(&z, &floating);
        assert_eq!(s.state(), State::Leidenfrost);
        assert_eq!((s.phi_max, s.z_max, s.phi_under), (0.8, 4.25, 0.1));
        // The same layer resting on the base: dense.
        let resting: Vec<f64> = z.iter().map(|&h| if (0.5..3.5).contains(&h) { 0.8 } else { 0.1 }).collect();
        assert_eq!(Shape::of(&z, &resting).state(), State::Dense);
        // Exactly half as dense under it is still floating; a dilute gas everywhere is gas.
        let half: Vec<f64> = floating.iter().map(|&p| if p < 0.5 { 0.4 } else { p }).collect();
        assert_eq!(Shape::of(&z, &half).state(), State::Leidenfrost);
        assert_eq!(Shape::of(&z, &[0.3; 20]).state(), State::Gas);
    }

    #[test]
    fn the_boundaries_bracket_the_first_floating_and_the_first_gas_point() {
        let plan = Plan::new(true, vec![4.0], vec![1.0, 4.0, 9.0, 16.0], Some(2));
        let states = [State::Dense, State::Leidenfrost, State::Mixed, State::Gas];
        let points: Vec<Point> = plan
            .strengths
            .iter()
            .zip(states)
            .map(|(&s, state)| Point {
                layers: 4.0,
                strength: s,
                particles: 200,
                counts: [0; 3],
                state,
                shape: [Estimate::default(); 3],
                profile: vec![],
                theory: None,
                theory_profile: vec![],
            })
            .collect();
        let b = &boundaries(&plan, &points)[0];
        assert_eq!(b.engine, [(1.0, 4.0), (9.0, 16.0)]);
        assert!(b.theory.iter().all(|(lo, hi)| lo.is_nan() && hi.is_nan()));
    }

    #[test]
    fn the_drive_is_s_and_the_amplitude_stays_inside_the_first_layer() {
        let plan = Plan::new(false, vec![], vec![], None);
        let d = plan.bed(8.0, 64.0).derive().unwrap();
        assert!((d.wall_speed - 8.0).abs() < 1e-12 && (d.omega - 20.0).abs() < 1e-12);
        assert!((d.restitution - 0.9).abs() < 1e-12 && d.discs == 800);
        assert!(d.wall_speed / d.omega < 0.45);
    }
}
