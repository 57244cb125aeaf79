//! `granular compare-rough`: a vibrated box with smooth discs against the same box with rough ones (each tangential
//! restitution asked for), paired replicas (the same seeds, so the same initial discs), and the reproduction's own
//! separation criterion applied to each: does the separation survive friction?
//!
//! Criterion (the reproduction's, unchanged): a replica separates when at least half its samples hold a dense
//! region (`separated_fraction` ≥ 0.5); a variant separates when at least ¾ of its replicas do, is uniform when at
//! most ¼ do, and is mixed otherwise.

use super::Print;
use super::lateral_eos::scenario_of;
use super::reproduce::claims::THRESHOLDS;
use granular::config::Scene;
use granular::driver::{Job, RunError, Summary, run_jobs};
use granular::scenarios::{RoughBox, VibratedBox};
use granular::stats::{Estimate, independent};
use granular::types::{ConfigError, check_range};
use std::fmt::Write as _;
use std::path::Path;

/// One variant's row: the bed, its spin and its separation, over the replicas.
#[derive(Clone, Debug, serde::Serialize)]
pub struct RoughRow {
    /// `smooth`, or `rough β = …` (with the walls' β_w when given).
    pub variant: String,
    /// The pair collisions' tangential restitution (−1 for smooth discs).
    pub tangential_restitution: f64,
    /// The bed's translational temperature.
    pub temperature: Estimate,
    /// T_rot/T (rough discs).
    pub rotation_ratio: Option<Estimate>,
    /// The box observer's order parameter.
    pub order: Option<Estimate>,
    /// Fraction of samples holding a dense region.
    pub separated_fraction: Option<Estimate>,
    /// Replicas that separate, by the reproduction's criterion.
    pub separating: usize,
    /// Replicas run.
    pub replicas: usize,
    /// `separates`, `uniform` or `mixed`.
    pub verdict: &'static str,
}

/// The scenario with rough discs of tangential restitution `beta` (walls at `wall`), or smooth ones (`None`).
fn variant(reference: &VibratedBox, beta: Option<f64>, wall: Option<f64>) -> VibratedBox {
    let rough = beta.map(|b| RoughBox { tangential_restitution: b, wall_tangential_restitution: wall, inertia: 0.5 });
    VibratedBox { rough, ..reference.clone() }
}

/// Run smooth discs and rough discs at each of `betas` (walls at `wall`, or smooth), `replicas` paired replicas
/// each; print and write `compare_rough.md` and return the rows. Resumable like every many-run command.
pub fn compare_roughness(
    scene: &Path,
    betas: &[f64],
    wall: Option<f64>,
    replicas: usize,
    out: &Path,
    set: &[String],
    print: Print,
) -> Result<Vec<RoughRow>, RunError> {
    let reference = scenario_of(scene, set)?;
    let run = Scene::load(scene, set)?.run;
    if replicas == 0 {
        return Err(ConfigError::invalid("--replicas", 0, "an integer ≥ 1").into());
    }
    for &b in betas {
        check_range("--tangential-restitution", b, -1.0, 1.0)?;
    }
    if let Some(w) = wall {
        check_range("--wall-tangential-restitution", w, -1.0, 1.0)?;
    }
    let variants: Vec<Option<f64>> = std::iter::once(None).chain(betas.iter().map(|&b| Some(b))).collect();
    let name = |beta: Option<f64>| match (beta, wall) {
        (None, _) => "smooth".to_string(),
        (Some(b), None) => format!("rough β = {b}"),
        (Some(b), Some(w)) => format!("rough β = {b}, walls β_w = {w}"),
    };
    let folder = |beta: Option<f64>| beta.map_or("smooth".to_string(), |b| format!("beta_{b}"));
    let mut jobs = vec![];
    for &beta in &variants {
        for r in 0..replicas {
            let origin = scene.display().to_string();
            let loaded = Scene::from_scenario(1000 + r as u64, &variant(&reference, beta, wall), run.clone(), &origin)?;
            jobs.push(Job {
                label: format!("{} replica {r}", name(beta)),
                scene: loaded,
                dir: out.join(folder(beta)).join(format!("replica_{r}")),
                scene_path: scene.to_path_buf(),
                marker: serde_json::json!({ "variant": folder(beta), "replica": r }),
                checkpointing: Default::default(),
            });
        }
    }
    let summaries = run_jobs(&jobs)?;
    let rows: Vec<RoughRow> = variants
        .iter()
        .zip(summaries.chunks(replicas))
        .map(|(&beta, runs)| row(name(beta), beta.unwrap_or(-1.0), runs))
        .collect();
    let table = table(scene, replicas, &rows);
    print(table.trim_end());
    granular::driver::write(&out.join("compare_rough.md"), table.as_bytes())?;
    Ok(rows)
}

/// One variant's row over its replicas.
fn row(variant: String, tangential_restitution: f64, runs: &[Summary]) -> RoughRow {
    let over = |f: &dyn Fn(&Summary) -> Option<f64>| {
        let v: Vec<f64> = runs.iter().filter_map(f).collect();
        (!v.is_empty()).then(|| independent(&v))
    };
    let fractions: Vec<f64> = runs.iter().filter_map(|s| s.box_results().map(|b| b.separated_fraction.mean)).collect();
    let separating = fractions.iter().filter(|&&f| f >= THRESHOLDS.replica_fraction).count();
    let n = runs.len();
    let verdict = if separating as f64 >= THRESHOLDS.case_separates * n as f64 {
        "separates"
    } else if separating as f64 <= THRESHOLDS.case_uniform * n as f64 {
        "uniform"
    } else {
        "mixed"
    };
    RoughRow {
        variant,
        tangential_restitution,
        temperature: independent(&runs.iter().map(|s| s.temperature).collect::<Vec<_>>()),
        rotation_ratio: over(&|s| s.observables.scalars.rotation_ratio.map(|r| r.mean)),
        order: over(&|s| s.box_results().map(|b| b.order_parameter.mean)),
        separated_fraction: (!fractions.is_empty()).then(|| independent(&fractions)),
        separating,
        replicas: n,
        verdict,
    }
}

/// `compare_rough.md`: one row per variant.
fn table(scene: &Path, replicas: usize, rows: &[RoughRow]) -> String {
    let pm = |e: &Estimate| format!("{:.4} ± {:.4}", e.mean, e.stderr);
    let opt = |e: &Option<Estimate>| e.as_ref().map_or("—".into(), pm);
    let mut table = format!(
        "Scene {}, {replicas} paired replica(s) per variant (the same seeds); mean ± standard error over replicas. A \
         replica separates when at least half its samples hold a dense region; a variant separates when ¾ of its \
         replicas do, is uniform when ¼ or fewer do.\n\n\
         | discs | temperature | T_rot/T | order parameter | separated fraction | separating replicas | verdict |\n\
         |---|---|---|---|---|---|---|\n",
        scene.display()
    );
    for r in rows {
        let _ = writeln!(
            table,
            "| {} | {} | {} | {} | {} | {} of {} | {} |",
            r.variant,
            pm(&r.temperature),
            opt(&r.rotation_ratio),
            opt(&r.order),
            opt(&r.separated_fraction),
            r.separating,
            r.replicas,
            r.verdict
        );
    }
    table
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_variant_sets_the_rough_table_and_a_smooth_one_clears_it() {
        let reference = VibratedBox {
            rough: Some(RoughBox { tangential_restitution: 0.1, wall_tangential_restitution: None, inertia: 1.0 }),
            ..VibratedBox::default()
        };
        assert_eq!(variant(&reference, None, Some(0.3)).rough, None);
        let rough = variant(&reference, Some(0.5), Some(0.3)).rough.unwrap();
        assert_eq!(
            (rough.tangential_restitution, rough.wall_tangential_restitution, rough.inertia),
            (0.5, Some(0.3), 0.5)
        );
    }
}
