//! `granular quasi2d`: the driven quasi-two-dimensional layer of Reis, Ingale & Shattuck (Phys. Rev. Lett. 96,
//! 258001 (2006), arXiv cond-mat/0603408) against equilibrium hard discs at the same area fraction. Their abstract:
//! the layer's radial distribution function and bond order (with the Lindemann criterion and the topological
//! statistics, not measured here) "are the same as those found in simulations of equilibrium hard disks".
//!
//! **The layer**: spheres (σ = m = g = 1) in a square periodic cell of side L between two horizontal plates a gap
//! h = 1.6σ apart that vibrate together (z = a sin ωt; the lid at phase π along its downward normal), gravity −z,
//! e = 0.9 between spheres (the TC guard t_c = 10⁻⁴), elastic plates; N = φ L² / (π/4) at in-plane area fraction φ,
//! started as a square layer on the mid-plane and melted by the drive.
//! ω = 3.46 √(g/σ) (50 Hz for spheres of 1.19 mm) and Γ = aω²/g = 4. Of their setup, the gap of 1.6 diameters and
//! vertical vibration of both plates are from their paper's description as recalled, not re-read here; the
//! frequency, Γ, the spheres' size and restitution, and the plates' roughness were not found, and are this plan's
//! choices. **The reference**: elastic hard discs of the same N in the same periodic square, grown to σ from a
//! random start.
//!
//! **Measured** in the plane (x, y) of each snapshot after equilibration, with the minimum image: g(r) in bins of
//! [`BIN`] up to [`R_MAX`] (pairs over the ideal gas's N(N − 1)/2 · 2πr dr / L²), its first peak's height (the
//! largest g over 0.8σ ≤ r ≤ 1.5σ) and the bond order ⟨|ψ₆|⟩ (ψ₆ᵢ over the neighbours closer than 1.4σ). Errors:
//! the frames of each run in five consecutive blocks, the blocks of every replica as independent samples.
//!
//! **The criterion** (fixed before the runs): the layer's structure *is* that of equilibrium discs at φ when its
//! first peak and its ⟨|ψ₆|⟩ each differ from the discs' by at most two combined standard errors.

use super::monolayer::{self, NEIGHBOUR_CUT};
use super::{Print, depth, from_spheres, seed_of};
use granular::driver::{Job, RunError, run_jobs, write};
use granular::output::svg::{self, Scale, Series};
use granular::stats::{Estimate, independent};
use granular::types::minimum_image;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// g(r)'s bin width (σ).
pub const BIN: f64 = 0.02;
/// g(r)'s range (σ).
pub const R_MAX: f64 = 4.0;
/// The first peak's window (σ).
pub const PEAK: (f64, f64) = (0.8, 1.5);
/// Consecutive blocks of frames per run.
const BLOCKS: usize = 5;
/// Combined standard errors within which the layer matches the discs.
pub const MATCH_WITHIN: f64 = 2.0;

/// The runs.
#[derive(Clone, Debug)]
pub struct Plan {
    /// In-plane area fractions φ, ascending.
    pub fractions: Vec<f64>,
    /// The cell's side L (σ).
    pub side: f64,
    /// The plates' gap h (σ).
    pub gap: f64,
    /// ω (√(g/σ)) and Γ = aω²/g.
    pub drive: (f64, f64),
    /// Sphere–sphere restitution.
    pub restitution: f64,
    /// Replicas per φ and kind.
    pub replicas: usize,
    /// The layer's length, equilibration and snapshot interval.
    pub layer_time: (f64, f64, f64),
    /// The discs' length, equilibration and snapshot interval.
    pub disc_time: (f64, f64, f64),
}

impl Plan {
    /// φ = 0.4, 0.55, 0.65, 0.7 in L = 30, 2 replicas, the layer 1500 time units (snapshots every 10 after 300),
    /// the discs 300 (every 2 after 50); `quick`: φ = 0.55, 0.7 in L = 20, the layer 500 (every 5 after 100), the
    /// discs 120 (every 1 after 20). `fractions` and `replicas` replace the defaults when given.
    pub fn new(quick: bool, fractions: Vec<f64>, replicas: Option<usize>) -> Plan {
        let mut fractions = if !fractions.is_empty() {
            fractions
        } else if quick {
            vec![0.55, 0.7]
        } else {
            vec![0.4, 0.55, 0.65, 0.7]
        };
        fractions.sort_by(f64::total_cmp);
        fractions.dedup();
        Plan {
            fractions,
            side: if quick { 20.0 } else { 30.0 },
            gap: 1.6,
            drive: (3.46, 4.0),
            restitution: 0.9,
            replicas: replicas.unwrap_or(2),
            layer_time: if quick { (500.0, 100.0, 5.0) } else { (1500.0, 300.0, 10.0) },
            disc_time: if quick { (120.0, 20.0, 1.0) } else { (300.0, 50.0, 2.0) },
        }
    }

    /// Grains at φ: N = φ L² / (π/4).
    pub fn count(&self, phi: f64) -> u64 {
        (phi * self.side * self.side / (std::f64::consts::PI / 4.0)).round() as u64
    }
}

fn run((time, equilibrate, every): (f64, f64, f64)) -> granular::config::Run {
    granular::config::Run {
        time: Some(time),
        equilibrate,
        sample_every: Some(every),
        snapshot_every: Some(every),
        ..Default::default()
    }
}

/// The layer at φ: spheres between plates that vibrate together.
pub fn layer_scene(plan: &Plan, phi: f64, seed: u64) -> Result<granular3d::config::Scene, RunError> {
    use granular3d::boundary::VibratingBase;
    use granular3d::collision::{Constant, Tc};
    use granular3d::config::{Axis, Domain, Particles, Placement, Scene};
    let (omega, gamma) = plan.drive;
    let a = gamma / (omega * omega);
    let (l, h) = (plan.side, plan.gap);
    let plate = |z: f64, up: f64, phase: f64| -> Box<dyn granular3d::boundary::Boundary> {
        Box::new(VibratingBase {
            point: [0.0, 0.0, z],
            normal: [0.0, 0.0, up],
            amplitude: a,
            omega,
            phase,
            ..VibratingBase::default()
        })
    };
    let t = plan.layer_time;
    let r = run(t);
    let scene = Scene {
        seed,
        domain: Domain {
            size: [l, l, h + 2.0 * a],
            origin: [0.0, 0.0, -a],
            gravity: [0.0, 0.0, -1.0],
            periodic: vec![Axis::X, Axis::Y],
            ..Domain::default()
        },
        particles: vec![Particles {
            count: plan.count(phi),
            // One square layer on the mid-plane (a cubic lattice one spacing deep), melted by the drive.
            region: Some([[0.0, 0.0, 0.5 * h - 0.5], [l, l, 0.5 * h + 0.5]]),
            placement: Placement::Lattice,
            temperature: 1.0,
            ..Particles::default()
        }],
        collision: Box::new(Tc { t_c: 1e-4, inner: Box::new(Constant { restitution: plan.restitution }) }),
        boundary: vec![plate(0.0, 1.0, 0.0), plate(h, -1.0, std::f64::consts::PI)],
        run: depth::in_spheres(depth::as_value(&r)?)?,
        ..Scene::default()
    };
    Ok(scene)
}

/// Elastic hard discs of the layer's N in the same periodic square.
pub fn disc_scene(plan: &Plan, phi: f64, seed: u64) -> granular::config::Scene {
    use granular::config::{Axis, Domain, Grow, Particles, Scene};
    let l = plan.side;
    Scene {
        seed,
        domain: Domain { size: [l, l], periodic: vec![Axis::X, Axis::Y], gravity: [0.0, 0.0], ..Domain::default() },
        particles: vec![Particles { count: plan.count(phi), temperature: 1.0, ..Particles::default() }],
        run: run(plan.disc_time),
        grow: Some(Grow { from: 0.5, melt: 10.0, settle: 1.0, steps: 1000 }),
        ..Scene::default()
    }
}

/// One φ and kind: the first peak, its position, ⟨|ψ₆|⟩ and the mean g(r).
#[derive(Clone, Debug)]
pub struct Structure {
    /// φ.
    pub fraction: f64,
    /// Grains.
    pub particles: u64,
    /// The first peak's height.
    pub peak: Estimate,
    /// Where it is (σ), over the blocks.
    pub peak_at: Estimate,
    /// ⟨|ψ₆|⟩.
    pub bond_order: Estimate,
    /// Neighbours per grain closer than σ in the plane (none for discs; a layer's grains pass over one another).
    pub close: Estimate,
    /// g(r) per bin, over the blocks.
    pub g: Vec<Estimate>,
}

/// One frame in the plane of a periodic `sides[0]` × `sides[1]` cell: the pair histogram (counts per bin, i < j)
/// and the frame's ⟨|ψ₆|⟩.
pub fn frame(plane: &[[f64; 2]], sides: [f64; 2]) -> (Vec<f64>, f64) {
    let bins = (R_MAX / BIN).round() as usize;
    let mut counts = vec![0.0; bins];
    let mut phasor = vec![(0.0, 0.0, 0usize); plane.len()];
    for i in 0..plane.len() {
        for j in i + 1..plane.len() {
            let dx = minimum_image(plane[j][0] - plane[i][0], sides[0], true);
            let dy = minimum_image(plane[j][1] - plane[i][1], sides[1], true);
            let r = dx.hypot(dy);
            if r < R_MAX {
                counts[((r / BIN) as usize).min(bins - 1)] += 1.0;
            }
            if r < NEIGHBOUR_CUT {
                let theta = dy.atan2(dx);
                let (c, s) = ((6.0 * theta).cos(), (6.0 * theta).sin());
                // The bond seen from j points the other way: 6(θ + π) gives the same phase.
                for k in [i, j] {
                    phasor[k].0 += c;
                    phasor[k].1 += s;
                    phasor[k].2 += 1;
                }
            }
        }
    }
    let with: Vec<f64> = phasor.iter().filter(|p| p.2 > 0).map(|p| p.0.hypot(p.1) / p.2 as f64).collect();
    let order = if with.is_empty() { f64::NAN } else { with.iter().sum::<f64>() / plane.len() as f64 };
    (counts, order)
}

/// g(r) from summed pair counts over `frames` frames of `n` grains in a square of `side`.
pub fn normalise(counts: &[f64], frames: usize, n: usize, side: f64) -> Vec<f64> {
    let pairs = (n * (n - 1)) as f64 / 2.0;
    counts
        .iter()
        .enumerate()
        .map(|(k, c)| {
            let (lo, hi) = (k as f64 * BIN, (k + 1) as f64 * BIN);
            let ideal = pairs * std::f64::consts::PI * (hi * hi - lo * lo) / (side * side);
            c / (frames as f64 * ideal)
        })
        .collect()
}

/// The structure of one φ and kind from its runs' folders.
fn structure(plan: &Plan, phi: f64, dim: usize, dirs: &[PathBuf], from: f64) -> Result<Structure, RunError> {
    let (mut peaks, mut at, mut orders, mut gs, mut close) = (vec![], vec![], vec![], vec![], vec![]);
    for dir in dirs {
        let all = monolayer::frames(dir, dim, from, 1)?;
        if all.len() < BLOCKS {
            return Err(RunError::CheckFailed(format!("{}: {} frames, {BLOCKS} needed", dir.display(), all.len())));
        }
        let per = all.len() / BLOCKS;
        for block in all.chunks(per).take(BLOCKS) {
            let mut counts = vec![0.0; (R_MAX / BIN).round() as usize];
            let mut order = 0.0;
            for f in block {
                let (c, o) = frame(f, [plan.side; 2]);
                counts.iter_mut().zip(&c).for_each(|(a, b)| *a += b);
                order += o;
            }
            let n = block[0].len();
            let inside = (1.0 / BIN).round() as usize;
            close.push(2.0 * counts[..inside].iter().sum::<f64>() / (block.len() * n) as f64);
            let g = normalise(&counts, block.len(), n, plan.side);
            let (peak, r) = g
                .iter()
                .enumerate()
                .map(|(k, &v)| (v, (k as f64 + 0.5) * BIN))
                .filter(|(_, r)| (PEAK.0..=PEAK.1).contains(r))
                .fold((f64::NEG_INFINITY, f64::NAN), |best, x| if x.0 > best.0 { x } else { best });
            peaks.push(peak);
            at.push(r);
            orders.push(order / block.len() as f64);
            gs.push(g);
        }
    }
    let bins = gs[0].len();
    Ok(Structure {
        fraction: phi,
        particles: plan.count(phi),
        peak: independent(&peaks),
        peak_at: independent(&at),
        bond_order: independent(&orders),
        close: independent(&close),
        g: (0..bins).map(|k| independent(&gs.iter().map(|g| g[k]).collect::<Vec<_>>())).collect(),
    })
}

/// Run (or continue) the layer and the discs at every φ and write `quasi2d.csv`, `quasi2d_gr.csv`, `quasi2d.md`
/// and `quasi2d.svg` to `out`.
pub fn quasi2d(plan: &Plan, out: &Path, print: Print) -> Result<Vec<(Structure, Structure)>, RunError> {
    let mut layers = vec![];
    let mut discs = vec![];
    for &phi in &plan.fractions {
        for k in 0..plan.replicas {
            let name = format!("layer/phi_{phi}/r{k}");
            layers.push(granular3d::driver::Job {
                scene: layer_scene(plan, phi, seed_of(&name))?,
                scene_path: PathBuf::from(&name),
                marker: serde_json::json!({ "run": name }),
                dir: out.join(&name),
                label: name,
                checkpointing: Default::default(),
            });
            let name = format!("discs/phi_{phi}/r{k}");
            discs.push(Job {
                scene: disc_scene(plan, phi, seed_of(&name)),
                scene_path: PathBuf::from(&name),
                marker: serde_json::json!({ "run": name }),
                dir: out.join(&name),
                label: name,
                checkpointing: Default::default(),
            });
        }
    }
    print(&format!("the layer and equilibrium discs at φ = {:?}: {} runs each", plan.fractions, layers.len()));
    run_jobs(&discs)?;
    granular3d::driver::run_jobs(&layers).map_err(from_spheres)?;
    let r = plan.replicas;
    let mut rows = vec![];
    for (i, &phi) in plan.fractions.iter().enumerate() {
        let dirs = |jobs: &[PathBuf]| jobs[i * r..(i + 1) * r].to_vec();
        let layer_dirs: Vec<PathBuf> = layers.iter().map(|j| j.dir.clone()).collect();
        let disc_dirs: Vec<PathBuf> = discs.iter().map(|j| j.dir.clone()).collect();
        let a = structure(plan, phi, 3, &dirs(&layer_dirs), plan.layer_time.1)?;
        let b = structure(plan, phi, 2, &dirs(&disc_dirs), plan.disc_time.1)?;
        print(&format!(
            "  φ = {phi}: first peak {} (layer) against {} (discs); ⟨|ψ₆|⟩ {} against {}; neighbours closer than σ \
             in the plane {} (layer)",
            pm(&a.peak),
            pm(&b.peak),
            pm(&a.bond_order),
            pm(&b.bond_order),
            pm(&a.close)
        ));
        rows.push((a, b));
    }
    write_files(plan, &rows, out)?;
    print(&format!("wrote {}/quasi2d.csv, quasi2d_gr.csv, quasi2d.md, quasi2d.svg", out.display()));
    Ok(rows)
}

fn pm(e: &Estimate) -> String {
    format!("{:.4} ± {:.4}", e.mean, e.stderr)
}

/// Differences in combined standard errors, and the criterion.
pub fn matches(a: &Estimate, b: &Estimate) -> (f64, bool) {
    let d = (a.mean - b.mean).abs() / a.stderr.hypot(b.stderr);
    (d, d <= MATCH_WITHIN)
}

/// The columns of `quasi2d.csv`, in order.
pub const COLUMNS: &str = "fraction,particles,layer_peak,layer_peak_stderr,disc_peak,disc_peak_stderr,layer_peak_at,\
disc_peak_at,layer_bond_order,layer_bond_order_stderr,disc_bond_order,disc_bond_order_stderr,peak_difference,\
bond_order_difference,same_structure,layer_close,layer_close_stderr";

fn write_files(plan: &Plan, rows: &[(Structure, Structure)], out: &Path) -> Result<(), RunError> {
    let mut csv = format!("{COLUMNS}\n");
    let (omega, gamma) = plan.drive;
    let mut md = format!(
        "# A driven quasi-2D layer against equilibrium hard discs\n\nSpheres between plates {}σ apart vibrating \
         together at ω = {omega}, Γ = {gamma}, e = {}, in a periodic {} × {} cell; elastic discs of the same N in the same \
         square; {} replicas each.\n\n| φ | N | first peak: layer | discs | (s.e.) | ⟨\\|ψ₆\\|⟩: layer | discs | (s.e.) | same | closer than σ: layer |\n\
         |---|---|---|---|---|---|---|---|---|---|\n",
        plan.gap, plan.restitution, plan.side, plan.side, plan.replicas
    );
    for (a, b) in rows {
        let (dp, mp) = matches(&a.peak, &b.peak);
        let (dq, mq) = matches(&a.bond_order, &b.bond_order);
        let _ = writeln!(
            csv,
            "{},{},{},{},{},{},{},{},{},{},{},{},{dp},{dq},{},{},{}",
            a.fraction,
            a.particles,
            a.peak.mean,
            a.peak.stderr,
            b.peak.mean,
            b.peak.stderr,
            a.peak_at.mean,
            b.peak_at.mean,
            a.bond_order.mean,
            a.bond_order.stderr,
            b.bond_order.mean,
            b.bond_order.stderr,
            mp && mq,
            a.close.mean,
            a.close.stderr
        );
        let _ = writeln!(
            md,
            "| {} | {} | {} | {} | {dp:.1} | {} | {} | {dq:.1} | {} | {} |",
            a.fraction,
            a.particles,
            pm(&a.peak),
            pm(&b.peak),
            pm(&a.bond_order),
            pm(&b.bond_order),
            if mp && mq { "yes" } else { "no" },
            pm(&a.close)
        );
    }
    write(&out.join("quasi2d.csv"), csv.as_bytes())?;
    write(&out.join("quasi2d.md"), md.as_bytes())?;
    let mut gr = String::from("r");
    for (a, _) in rows {
        let _ = write!(gr, ",layer_{0},layer_{0}_stderr,discs_{0},discs_{0}_stderr", a.fraction);
    }
    gr.push('\n');
    let r: Vec<f64> = (0..rows[0].0.g.len()).map(|k| (k as f64 + 0.5) * BIN).collect();
    for (k, x) in r.iter().enumerate() {
        let _ = write!(gr, "{x}");
        for (a, b) in rows {
            let _ = write!(gr, ",{},{},{},{}", a.g[k].mean, a.g[k].stderr, b.g[k].mean, b.g[k].stderr);
        }
        gr.push('\n');
    }
    write(&out.join("quasi2d_gr.csv"), gr.as_bytes())?;
    let data: Vec<(String, Vec<f64>)> = rows
        .iter()
        .flat_map(|(a, b)| {
            [(format!("layer φ = {}", a.fraction), a), (format!("discs φ = {}", b.fraction), b)]
                .map(|(n, s)| (n, s.g.iter().map(|e| e.mean).collect()))
        })
        .collect();
    let series: Vec<Series> = data.iter().map(|(n, y)| Series::new(n, &r, y)).collect();
    let svg = svg::line_plot("g(r) in the plane", "r (σ)", "g(r)", &series, Scale::Linear, Scale::Linear);
    write(&out.join("quasi2d.svg"), svg.as_bytes())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_ideal_gas_has_g_one_and_a_triangular_crystal_bond_order_one() {
        // An ideal gas (independent uniform points, a fixed xorshift stream): the pairs in each annulus are the
        // pairs times its area over L², so g averages 1; over 1 ≤ r < 4 and 20 frames of 2000 points there are
        // about 4 × 10⁵ pairs, a relative error of 0.16%: 1% is six of them.
        let (n, side) = (2000usize, 60.0);
        let mut state: u64 = 0x2545_F491_4F6C_DD1D;
        let mut uniform = || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            (state >> 11) as f64 / (1u64 << 53) as f64 * side
        };
        let mut counts = vec![0.0; (R_MAX / BIN).round() as usize];
        for _ in 0..20 {
            let gas: Vec<[f64; 2]> = (0..n).map(|_| [uniform(), uniform()]).collect();
            let (c, _) = frame(&gas, [side; 2]);
            counts.iter_mut().zip(&c).for_each(|(a, b)| *a += b);
        }
        let g = normalise(&counts, 20, n, side);
        let shell: Vec<f64> = (0..g.len()).filter(|&k| k as f64 * BIN >= 1.0).map(|k| g[k]).collect();
        let mean = shell.iter().sum::<f64>() / shell.len() as f64;
        assert!((mean - 1.0).abs() < 0.01, "{mean}");
        // A triangular lattice tiling its periodic cell: every bond at a multiple of 60°, |ψ₆| = 1 for every grain.
        let (cols, rows) = (20, 24);
        let dy = 3f64.sqrt() / 2.0;
        let tri: Vec<[f64; 2]> = (0..cols * rows)
            .map(|k| {
                let (c, r) = (k % cols, k / cols);
                [c as f64 + if r % 2 == 1 { 0.5 } else { 0.0 }, r as f64 * dy]
            })
            .collect();
        let (_, order) = frame(&tri, [cols as f64, rows as f64 * dy]);
        assert!((order - 1.0).abs() < 1e-12, "{order}");
    }
}
