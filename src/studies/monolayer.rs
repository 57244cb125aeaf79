//! `granular depth SCENE --monolayer`: the paper's bed of discs against the layer it stands for — spheres between
//! plates a gap G apart (default 1.2σ) — at the same drive and the same number of grains per unit width (spheres:
//! Nσ/G per σ² of base, so N = Nσ W in both), each observable of the two side by side with its error.
//!
//! **Observables** (per replica, pooled across replicas; the disc studies' definitions): the horizontal
//! temperature m⟨v_x²⟩ over all grains (the box observer's); the vertical m⟨v_up²⟩ and the mean height, weighted by
//! the height profile (bins of 0.5σ up to 80σ); for spheres the depth's m⟨v_y²⟩ = 3T − T_x − T_up; the fraction of
//! the bed per height bin; the dense fraction and the separation verdict against the uniform bed (ε = 0.1, same
//! W: [`width::Point::separates`]); g(r) at contact in the dense and dilute columns (the box observer's strip below
//! 4σ); the bond order ⟨|ψ₆|⟩ in the plane, ψ₆ᵢ = (1/nᵢ) Σⱼ e^{6iθᵢⱼ} over the neighbours closer than
//! [`NEIGHBOUR_CUT`] in the plane (x, up), averaged over the grains below [`STRIP`] in the dense columns (smoothed
//! Ñ > 0.4) of each of ten snapshots after equilibration.
//!
//! **The criterion** (fixed before the runs): the monolayer *matches* the discs in an observable when the two differ
//! by at most two combined standard errors; for the profile, in every bin holding more than 1% of the discs.

use super::{Print, box_run, depth, from_spheres, lateral_eos, seed_of, width};
use granular::config::{Run, Scene};
use granular::driver::{Job, RunError, Summary, run_jobs, write};
use granular::observe::bed::{BoxObserver, BoxReport, DENSE_THRESHOLD};
use granular::output::svg::{self, Scale, Series};
use granular::scenarios::VibratedBox;
use granular::stats::{Estimate, across, pooled};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// Neighbours of the bond order: closer than this in the plane (σ), about the first minimum of dense discs' g(r).
pub const NEIGHBOUR_CUT: f64 = 1.4;
/// The bond order's strip above the base (σ), the box observer's g(r) strip.
pub const STRIP: f64 = 4.0;
/// Combined standard errors within which the monolayer matches the discs.
pub const MATCH_WITHIN: f64 = 2.0;
/// Snapshots per run after equilibration.
const FRAMES: f64 = 10.0;

/// The runs: the gap, the width, replicas and length.
#[derive(Clone, Debug)]
pub struct Plan {
    /// The plates' gap G (σ).
    pub gap: f64,
    /// Box width W.
    pub width: f64,
    /// ε of the uniform bed.
    pub baseline: f64,
    /// Independent replicas per bed.
    pub replicas: usize,
    /// Length, equilibration and sampling interval.
    pub time: (f64, f64, f64),
}

impl Plan {
    /// W = 624 (or `width`), G = 1.2; 4 replicas of 2 × 10⁴ after 5000, or with `quick` 2 of 3000 after 1000.
    pub fn new(quick: bool, width: Option<f64>, replicas: Option<usize>) -> Plan {
        Plan {
            gap: 1.2,
            width: width.unwrap_or(624.0),
            baseline: 0.1,
            replicas: replicas.unwrap_or(if quick { 2 } else { 4 }),
            time: if quick { (3000.0, 1000.0, 2.0) } else { (20_000.0, 5000.0, 2.0) },
        }
    }
}

/// One bed's observables.
#[derive(Clone, Debug)]
pub struct Side {
    /// Grains.
    pub particles: usize,
    /// m⟨v_x²⟩, m⟨v_up²⟩ and (spheres) m⟨v_y²⟩.
    pub temperatures: [Estimate; 3],
    /// Mean height above the base's mean plane.
    pub mean_height: Estimate,
    /// Fraction of the bed per height bin (centre, fraction), with its error.
    pub profile: Vec<(f64, Estimate)>,
    /// The point and the uniform bed by the width study's measures.
    pub point: width::Point,
    /// The uniform bed.
    pub uniform: width::Point,
    /// g(r) at contact, dense and dilute columns.
    pub contact: [Estimate; 2],
    /// ⟨|ψ₆|⟩ in the dense columns' strip. (In the dilute columns most grains have one neighbour or none within
    /// the cut, for which |ψ₆| is 1 or undefined: a count of neighbours, not an order, so it is not kept.)
    pub bond_order: [Estimate; 1],
}

impl Side {
    /// The separation verdict.
    pub fn separates(&self) -> bool {
        self.point.separates(&self.uniform)
    }
}

/// The comparison's rows: name, discs, spheres.
pub fn rows(discs: &Side, spheres: &Side) -> Vec<(&'static str, Estimate, Estimate)> {
    let pair = |f: &dyn Fn(&Side) -> Estimate| (f(discs), f(spheres));
    let named: [(&'static str, (Estimate, Estimate)); 10] = [
        ("T_x (horizontal)", pair(&|s| s.temperatures[0])),
        ("T_up (vertical)", pair(&|s| s.temperatures[1])),
        ("T_y (across the gap)", pair(&|s| s.temperatures[2])),
        ("mean height", pair(&|s| s.mean_height)),
        ("dense fraction", pair(&|s| s.point.dense_fraction)),
        ("uniform bed's dense fraction", pair(&|s| s.uniform.dense_fraction)),
        ("order parameter", pair(&|s| s.point.order)),
        ("g(σ) dense", pair(&|s| s.contact[0])),
        ("g(σ) dilute", pair(&|s| s.contact[1])),
        ("⟨|ψ₆|⟩ dense", pair(&|s| s.bond_order[0])),
    ];
    named.into_iter().map(|(n, (a, b))| (n, a, b)).collect()
}

/// Differences in combined standard errors.
pub fn in_errors(a: &Estimate, b: &Estimate) -> f64 {
    (a.mean - b.mean).abs() / a.stderr.hypot(b.stderr)
}

/// The spheres' scenario: the reference's drive at Nσ/G per σ² between plates G apart.
fn spheres_of(reference: &VibratedBox, plan: &Plan) -> Result<VibratedBox, RunError> {
    let s = lateral_eos::at_fixed_drive(reference, reference.n_sigma / plan.gap, plan.width)?;
    Ok(VibratedBox { depth: Some(plan.gap), depth_walls: true, ..s })
}

fn run_of(plan: &Plan) -> Run {
    let (time, equilibrate, every) = plan.time;
    Run { snapshot_every: Some((time - equilibrate) / FRAMES), ..box_run(time, equilibrate, every) }
}

/// Run (or continue) both beds and the uniform beds, and write `monolayer.csv`, `monolayer_profile.csv`,
/// `monolayer.md` and `monolayer.svg` to `out`.
pub fn monolayer(reference: &VibratedBox, plan: &Plan, out: &Path, print: Print) -> Result<(Side, Side), RunError> {
    let run = run_of(plan);
    let r = plan.replicas;
    let mut names = vec![];
    for kind in ["point", "uniform"] {
        names.extend((0..r).map(|k| format!("{kind}/r{k}")));
    }
    let uniform = VibratedBox { epsilon: plan.baseline, ..reference.clone() };
    let scenario = |name: &str, r: &VibratedBox| VibratedBox {
        width: plan.width,
        height: None,
        cell_size: None,
        ..if name.starts_with("point") { reference.clone() } else { r.clone() }
    };
    print(&format!("discs and a monolayer {}σ deep: {} runs each", plan.gap, names.len()));
    let discs: Vec<Job> = names
        .iter()
        .map(|n| {
            let name = format!("discs/{n}");
            Ok(Job {
                scene: Scene::from_scenario(seed_of(&name), &scenario(n, &uniform), run.clone(), &name)?,
                scene_path: PathBuf::from(&name),
                marker: serde_json::json!({ "run": name }),
                dir: out.join(&name),
                label: name,
                checkpointing: Default::default(),
            })
        })
        .collect::<Result<_, RunError>>()?;
    let disc_runs = run_jobs(&discs)?;
    let spheres: Vec<granular3d::driver::Job> = names
        .iter()
        .map(|n| depth::job(&spheres_of(&scenario(n, &uniform), plan)?, &run, out, &format!("spheres/{n}")))
        .collect::<Result<_, _>>()?;
    let sphere_runs = depth::disc_summaries(&granular3d::driver::run_jobs(&spheres).map_err(from_spheres)?)?;
    let disc_dirs: Vec<PathBuf> = discs.iter().map(|j| j.dir.clone()).collect();
    let sphere_dirs: Vec<PathBuf> = spheres.iter().map(|j| j.dir.clone()).collect();
    let disc_side = side(reference, plan, 2, &disc_runs, &disc_dirs)?;
    let sphere_side = side(reference, plan, 3, &sphere_runs, &sphere_dirs)?;
    for (name, a, b) in rows(&disc_side, &sphere_side) {
        print(&format!("  {name}: discs {}, spheres {} ({:.1} s.e.)", pm(&a), pm(&b), in_errors(&a, &b)));
    }
    write_files(plan, &disc_side, &sphere_side, out)?;
    print(&format!("wrote {}/monolayer.csv, monolayer_profile.csv, monolayer.md, monolayer.svg", out.display()));
    Ok((disc_side, sphere_side))
}

/// One bed's side from its runs (the point's replicas, then the uniform bed's).
fn side(
    reference: &VibratedBox,
    plan: &Plan,
    dim: usize,
    runs: &[Summary],
    dirs: &[PathBuf],
) -> Result<Side, RunError> {
    let r = plan.replicas;
    let point = width::point(reference.epsilon, plan.width, &runs[..r], &dirs[..r])?;
    let uniform = width::point(plan.baseline, plan.width, &runs[r..], &dirs[r..])?;
    let (mut per, mut heights) = (vec![], vec![]);
    for (s, dir) in runs[..r].iter().zip(&dirs[..r]) {
        let b = s.box_results().ok_or_else(|| RunError::CheckFailed(format!("{}: no box entry", dir.display())))?;
        let report = BoxReport::read(dir, &b)?;
        let n = &report.profiles.density;
        let total: f64 = n.iter().filter(|v| v.is_finite()).sum();
        let weighted = |f: &dyn Fn(usize) -> f64| {
            let (mut sum, mut weight) = (0.0, 0.0);
            for (k, &w) in n.iter().enumerate() {
                let v = f(k);
                if w.is_finite() && w > 0.0 && v.is_finite() {
                    sum += w * v;
                    weight += w;
                }
            }
            sum / weight
        };
        let up = report.components.as_ref().map_or(f64::NAN, |c| weighted(&|k| c.temperature_yy[k]));
        let x = b.horizontal_temperature.mean;
        let gap = if dim == 3 { 3.0 * s.temperature - x - up } else { f64::NAN };
        let height = weighted(&|k| report.profiles.height[k]);
        let fractions: Vec<f64> = n.iter().map(|v| v / total).collect();
        let order = bond_order(dir, dim, plan.width, s.particles, plan.time.1)?;
        per.push(([x, up, gap], height, fractions, [b.g_contact_dense, b.g_contact_dilute], order));
        heights = report.profiles.height;
    }
    let spread = |f: &dyn Fn(usize) -> f64| across((0..per.len()).map(f));
    let bins = per[0].2.len();
    Ok(Side {
        particles: runs[0].particles,
        temperatures: [0, 1, 2].map(|c| spread(&|k| per[k].0[c])),
        mean_height: spread(&|k| per[k].1),
        profile: (0..bins).map(|b| (heights[b], spread(&|k| per[k].2[b]))).collect(),
        point,
        uniform,
        contact: [0, 1].map(|c| pooled(&per.iter().map(|p| p.3[c]).collect::<Vec<_>>())),
        bond_order: [pooled(&per.iter().map(|p| p.4).collect::<Vec<_>>())],
    })
}

/// ⟨|ψ₆|⟩ in the dense columns' strip of one run's snapshots after `from`, each frame one sample.
fn bond_order(dir: &Path, dim: usize, width: f64, n: usize, from: f64) -> Result<Estimate, RunError> {
    let per: Vec<f64> = frames(dir, dim, from, 2)?
        .iter()
        .map(|plane| frame_bond_order(plane, width, n))
        .filter(|v| v.is_finite())
        .collect();
    Ok(granular::stats::independent(&per))
}

/// The positions of one run's snapshots (time ≥ `from`, in file order) in a plane: (x, y) for discs, (x, the
/// axis `second`) for spheres — 2 for the vertical plane of a bed, 1 for a horizontal layer.
pub(super) fn frames(dir: &Path, dim: usize, from: f64, second: usize) -> Result<Vec<Vec<[f64; 2]>>, RunError> {
    let mut paths: Vec<PathBuf> = std::fs::read_dir(dir.join("snapshots"))
        .map_err(|e| RunError::CheckFailed(format!("{}: {e}", dir.display())))?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "xyz"))
        .collect();
    paths.sort();
    let mut out = vec![];
    for path in paths {
        let bad = |e: String| RunError::CheckFailed(format!("{}: {e}", path.display()));
        let (time, plane): (Option<f64>, Vec<[f64; 2]>) = if dim == 2 {
            let f = granular::output::xyz::read(&path).map_err(|e| bad(e.to_string()))?;
            (f.time, f.pos.iter().map(|p| [p[0], p[1]]).collect())
        } else {
            let f = granular3d::output::xyz::read(&path).map_err(|e| bad(e.to_string()))?;
            (f.time, f.pos.iter().map(|p| [p[0], p[second]]).collect())
        };
        if time.is_some_and(|t| t >= from) {
            out.push(plane);
        }
    }
    Ok(out)
}

/// One frame's ⟨|ψ₆|⟩ over the grains in the dense columns' strip (NaN where the frame has none).
pub fn frame_bond_order(plane: &[[f64; 2]], width: f64, n: usize) -> f64 {
    let observer = BoxObserver::new(width, n, 0.0, vec![]);
    let smooth = BoxObserver::smoothed(&observer.scaled_columns(plane.iter().map(|p| p[0])));
    let (mut sum, mut grains) = (0.0, 0usize);
    for (i, p) in
        plane.iter().enumerate().filter(|(_, p)| p[1] < STRIP && smooth[observer.bin_of(p[0])] > DENSE_THRESHOLD)
    {
        let (mut re, mut im, mut count) = (0.0, 0.0, 0);
        for (j, q) in plane.iter().enumerate() {
            let (dx, dy) = (q[0] - p[0], q[1] - p[1]);
            if j != i && dx * dx + dy * dy < NEIGHBOUR_CUT * NEIGHBOUR_CUT {
                let theta = dy.atan2(dx);
                re += (6.0 * theta).cos();
                im += (6.0 * theta).sin();
                count += 1;
            }
        }
        if count > 0 {
            sum += re.hypot(im) / count as f64;
            grains += 1;
        }
    }
    if grains > 0 { sum / grains as f64 } else { f64::NAN }
}

fn pm(e: &Estimate) -> String {
    format!("{:.4} ± {:.4}", e.mean, e.stderr)
}

/// The columns of `monolayer.csv`, in order.
pub const COLUMNS: &str = "observable,discs,discs_stderr,spheres,spheres_stderr,difference_in_stderr,matches";

fn write_files(plan: &Plan, discs: &Side, spheres: &Side, out: &Path) -> Result<(), RunError> {
    let mut csv = format!("{COLUMNS}\n");
    let (time, equilibrate, every) = plan.time;
    let mut md = format!(
        "# The disc bed against a monolayer of spheres between plates\n\nW = {}, plates {}σ apart, {} discs and {} \
         spheres; {} replicas of {time} time units (averages after {equilibrate}, samples every {every}); the uniform \
         bed at ε = {}.\n\n| observable | discs | monolayer | difference (s.e.) | matches |\n|---|---|---|---|---|\n",
        plan.width, plan.gap, discs.particles, spheres.particles, plan.replicas, plan.baseline
    );
    for (name, a, b) in rows(discs, spheres) {
        let d = in_errors(&a, &b);
        let matches = if d.is_finite() { (d <= MATCH_WITHIN).to_string() } else { "NA".into() };
        let _ = writeln!(csv, "{name},{},{},{},{},{d},{matches}", a.mean, a.stderr, b.mean, b.stderr);
        let shown = |e: &Estimate| if e.mean.is_finite() { pm(e) } else { "—".into() };
        let words = match matches.as_str() {
            "true" => "yes",
            "false" => "no",
            _ => "—",
        };
        let cell = name.replace('|', "\\|");
        let d_shown = if d.is_finite() { format!("{d:.1}") } else { "—".into() };
        let _ = writeln!(md, "| {cell} | {} | {} | {d_shown} | {words} |", shown(&a), shown(&b));
    }
    let verdict = |s: &Side| if s.separates() { "separates" } else { "does not separate" };
    let worst = profile_worst(discs, spheres);
    let _ = writeln!(
        md,
        "\nSeparation verdict: discs {}, monolayer {}. Height profile: the largest difference over the bins holding more \
         than 1% of the discs is {:.1} combined standard errors (at {}σ).",
        verdict(discs),
        verdict(spheres),
        worst.1,
        worst.0
    );
    let _ = writeln!(
        csv,
        "separates,{},NaN,{},NaN,NaN,{}",
        discs.separates(),
        spheres.separates(),
        discs.separates() == spheres.separates()
    );
    let _ = writeln!(csv, "profile_worst_bin,{},NaN,NaN,NaN,{},{}", worst.0, worst.1, worst.1 <= MATCH_WITHIN);
    write(&out.join("monolayer.csv"), csv.as_bytes())?;
    write(&out.join("monolayer.md"), md.as_bytes())?;
    let mut profile = String::from("height,discs,discs_stderr,spheres,spheres_stderr\n");
    for ((h, a), (_, b)) in discs.profile.iter().zip(&spheres.profile) {
        let _ = writeln!(profile, "{h},{},{},{},{}", a.mean, a.stderr, b.mean, b.stderr);
    }
    write(&out.join("monolayer_profile.csv"), profile.as_bytes())?;
    let h: Vec<f64> = discs.profile.iter().map(|p| p.0).collect();
    let series: Vec<(&str, Vec<f64>, Vec<f64>)> = [("discs", discs), ("monolayer", spheres)]
        .iter()
        .map(|(n, s)| {
            (*n, s.profile.iter().map(|p| p.1.mean).collect(), s.profile.iter().map(|p| p.1.stderr).collect())
        })
        .collect();
    let plot: Vec<Series> = series.iter().map(|(n, y, e)| Series::with_err(n, &h, y, e)).collect();
    let svg = svg::line_plot(
        "The bed's height profile",
        "height above the base (σ)",
        "fraction of the bed per 0.5σ",
        &plot,
        Scale::Linear,
        Scale::Linear,
    );
    write(&out.join("monolayer.svg"), svg.as_bytes())
}

/// The profile's largest difference in combined standard errors over the bins holding more than 1% of the discs:
/// (bin centre, difference).
pub fn profile_worst(discs: &Side, spheres: &Side) -> (f64, f64) {
    discs
        .profile
        .iter()
        .zip(&spheres.profile)
        .filter(|((_, a), _)| a.mean > 0.01)
        .map(|((h, a), (_, b))| (*h, in_errors(a, b)))
        .filter(|(_, d)| d.is_finite())
        .fold((f64::NAN, 0.0), |best, x| if x.1 > best.1 { x } else { best })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_triangular_lattice_has_bond_order_one_and_a_square_one_none() {
        // Exact identities: every bond of a triangular lattice lies at a multiple of 60°, so |ψ₆| = 1 for every
        // grain; a square lattice's bonds give e^{6iθ} = 1 (horizontal) and −1 (vertical), so a grain with 4
        // neighbours has 0, one with 3 has 1/3, a corner (2) has 0: over 3 rows of 40, (2·38 + 2)/3 / 120 = 26/120.
        // The whole strip is dense (Ñ = 2).
        let (width, rows) = (40.0, 3);
        let mut tri = vec![];
        let mut square = vec![];
        for r in 0..rows {
            for c in 0..40 {
                let shift = if r % 2 == 0 { 0.0 } else { 0.5 };
                tri.push([c as f64 + shift, 0.5 + r as f64 * 3f64.sqrt() / 2.0]);
                square.push([c as f64 + 0.5, 0.5 + r as f64]);
            }
        }
        let t = frame_bond_order(&tri, width, 40);
        let s = frame_bond_order(&square, width, 40);
        assert!((t - 1.0).abs() < 1e-12, "{t}");
        assert!((s - 26.0 / 120.0).abs() < 1e-12, "{s}");
    }
}
