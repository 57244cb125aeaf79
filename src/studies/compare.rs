//! `granular compare-bases`: one scene, each base model in turn, independent replicas in parallel, and a table
//! with error bars.

use super::Print;
use granular::boundary::{Boundary, StochasticBase, Weighting, base_named};
use granular::config::Scene;
use granular::driver::{Job, RunError, Summary, run_jobs};
use granular::stats::{Estimate, independent};
use granular::types::ConfigError;
use std::fmt::Write as _;
use std::path::Path;

/// Every base model, in the default comparison order.
pub const BASES: [&str; 6] = [
    "vibrating_base",
    "vibrating_base_small_amplitude",
    "stochastic_base",
    "stochastic_base_unweighted",
    "thermal_base",
    "sawtooth_base",
];

/// The scene `text` (named `origin` in errors) with its base replaced by `base` (keeping placement and drive),
/// `seed` set before the overrides `set` (so a `--set seed=…` still wins); also the index of the base among the
/// boundaries.
///
/// A `[scenario]` scene gets `scenario.base = { type = … }` (the scenario derives the drive); any other scene has
/// its first base replaced, keeping `point`, `normal` and `restitution`, and the new base takes its parameters from
/// the old one's [`Drive`](granular::boundary::Drive) ([`Base::take_drive`]).
fn with_base(text: &str, origin: &str, base: &str, seed: u64, set: &[String]) -> Result<(Scene, usize), ConfigError> {
    let (kind, weighting) = match base {
        "stochastic_base_unweighted" => ("stochastic_base", Some("none")),
        other => (other, None),
    };
    let mut new: Box<dyn Boundary> = match weighting {
        Some(_) => Box::new(StochasticBase { weighting: Weighting::None, ..StochasticBase::default() }),
        None => base_named("--bases", kind)?,
    };
    let overrides: Vec<String> = std::iter::once(format!("seed={seed}")).chain(set.iter().cloned()).collect();
    let scene = Scene::parse(text, origin, &overrides)?;
    let index =
        |scene: &Scene| {
            scene.boundary.iter().position(|b| b.as_base().is_some()).ok_or_else(|| {
                ConfigError::invalid("boundary", "(no base model)", "a scene with a base boundary to swap")
            })
        };
    if scene.is_from_scenario() {
        // The scenario derives the new base's drive; it puts its base first.
        let weighting = weighting.map(|w| format!(", weighting = \"{w}\"")).unwrap_or_default();
        let swap = format!("scenario.base={{ type = \"{kind}\"{weighting} }}");
        let overrides: Vec<String> =
            overrides.iter().take(1).cloned().chain([swap]).chain(set.iter().cloned()).collect();
        let scene = Scene::parse(text, origin, &overrides)?;
        let at = index(&scene)?;
        return Ok((scene, at));
    }
    let mut scene = scene;
    let at = index(&scene)?;
    let old = &mut scene.boundary[at];
    let drive = old.drive().ok_or_else(|| {
        ConfigError::invalid(
            "boundary.amplitude",
            "(missing)",
            "a base with amplitude and omega to derive the others from",
        )
    })?;
    let (from, to) = (old.as_base_mut().expect("found as a base"), new.as_base_mut().expect("named as a base"));
    to.set_plane(from.plane());
    if let (Some(e), Some(slot)) = (from.restitution_mut().map(|e| *e), to.restitution_mut()) {
        *slot = e;
    }
    to.take_drive(&drive);
    scene.boundary[at] = new;
    scene.validate()?;
    Ok((scene, at))
}

/// One base model's row of the comparison: each quantity as the mean over its replicas ± the standard error.
#[derive(Clone, Debug, serde::Serialize)]
pub struct Row {
    /// The base model (`type`).
    pub base: String,
    /// The bed's temperature.
    pub temperature: Estimate,
    /// The box observer's order parameter (for scenes that have it).
    pub order: Option<Estimate>,
    /// Energy the base gives per impact.
    pub injected_per_hit: Estimate,
    /// Events per wall second (this machine's).
    pub events_per_second: Estimate,
    /// Wall seconds of a run (this machine's).
    pub wall_seconds: Estimate,
}

/// Run the comparison, print and write the table (`compare.md`) and return its rows. Each replica is a run with a
/// done marker: after an interruption the same command continues where it stopped.
pub fn compare_bases(
    scene: &Path,
    bases: &[String],
    replicas: usize,
    out: &Path,
    set: &[String],
    print: Print,
) -> Result<Vec<Row>, RunError> {
    let text =
        std::fs::read_to_string(scene).map_err(|source| ConfigError::Io { path: scene.to_path_buf(), source })?;
    let bases: Vec<String> =
        if bases.is_empty() { BASES.iter().map(|s| s.to_string()).collect() } else { bases.to_vec() };
    if replicas == 0 {
        return Err(ConfigError::invalid("--replicas", 0, "an integer ≥ 1").into());
    }
    let mut jobs = vec![];
    let mut base_index = vec![];
    for (b, base) in bases.iter().enumerate() {
        for r in 0..replicas {
            let (mut loaded, index) = with_base(&text, &scene.display().to_string(), base, 1000 + r as u64, set)?;
            loaded.base_dir = scene.parent().map(Path::to_path_buf).unwrap_or_default();
            jobs.push(Job {
                label: format!("{base} replica {r}"),
                scene: loaded,
                dir: out.join(base).join(format!("replica_{r}")),
                scene_path: scene.to_path_buf(),
                marker: serde_json::json!({ "base": base, "replica": r }),
                checkpointing: Default::default(),
            });
            base_index.push((b, index));
        }
    }
    let summaries = run_jobs(&jobs)?;
    let mut per_base: Vec<Vec<(&Summary, usize)>> = vec![vec![]; bases.len()];
    for (s, &(b, index)) in summaries.iter().zip(&base_index) {
        per_base[b].push((s, index));
    }
    let rows: Vec<Row> = per_base.iter().zip(&bases).map(|(runs, base)| row(base, runs)).collect();
    let table = table(scene, replicas, &rows);
    print(table.trim_end());
    granular::driver::write(&out.join("compare.md"), table.as_bytes())?;
    Ok(rows)
}

/// One base's row: each quantity over its replicas.
fn row(base: &str, runs: &[(&Summary, usize)]) -> Row {
    let col = |f: &dyn Fn(&Summary, usize) -> Option<f64>| {
        independent(&runs.iter().filter_map(|&(s, i)| f(s, i)).collect::<Vec<_>>())
    };
    let order: Vec<f64> = runs.iter().filter_map(|(s, _)| s.box_results().map(|r| r.order_parameter.mean)).collect();
    Row {
        base: base.to_string(),
        temperature: col(&|s, _| Some(s.temperature)),
        order: (!order.is_empty()).then(|| independent(&order)),
        injected_per_hit: col(&|s, b| {
            let e = *s.energy_balance.injected_by_boundaries.get(b)?;
            let hits = *s.hits_by_boundaries.get(b)? as f64;
            (hits > 0.0).then(|| e / hits)
        }),
        events_per_second: col(&|s, _| Some(s.events_per_second)),
        wall_seconds: col(&|s, _| Some(s.wall_seconds)),
    }
}

/// `compare.md`: one row per base.
fn table(scene: &Path, replicas: usize, rows: &[Row]) -> String {
    let pm = |e: &Estimate| {
        if e.stderr.is_finite() { format!("{:.4} ± {:.4}", e.mean, e.stderr) } else { format!("{:.4}", e.mean) }
    };
    let mut table = format!(
        "Scene {}, {replicas} replica(s) per base; mean ± standard error over replicas.\n\n\
         | base | temperature | order parameter | energy injected per base impact | events/s | wall s |\n|---|---|---|---|---|---|\n",
        scene.display()
    );
    for r in rows {
        let _ = writeln!(
            table,
            "| {} | {} | {} | {} | {:.3e} ± {:.1e} | {} |",
            r.base,
            pm(&r.temperature),
            r.order.as_ref().map_or("—".into(), pm),
            pm(&r.injected_per_hit),
            r.events_per_second.mean,
            r.events_per_second.stderr,
            pm(&r.wall_seconds)
        );
    }
    table
}

#[cfg(test)]
mod tests {
    use super::*;

    const BED: &str = r#"
        [domain]
        size = [10.0, 10.0]
        [[particles]]
        count = 2
        [[boundary]]
        type = "wall"
        point = [0.0, 0.0]
        normal = [1.0, 0.0]
        [[boundary]]
        type = "vibrating_base"
        amplitude = 0.5
        omega = 4.0
        restitution = 0.9
        [run]
        time = 1.0
    "#;

    #[test]
    fn swapping_keeps_placement_and_derives_the_drive() {
        let (mut scene, index) = with_base(BED, "bed", "thermal_base", 3, &[]).unwrap();
        assert_eq!((index, scene.seed), (1, 3));
        let b = &mut scene.boundary[1];
        assert_eq!(b.typetag_name(), "thermal_base");
        let base = b.as_base_mut().unwrap();
        assert!(matches!(base.law(), granular::types::BaseLaw::Thermal { temperature } if temperature == 2.0));
        assert!(base.restitution_mut().is_none());
        let (mut scene, _) = with_base(BED, "bed", "stochastic_base_unweighted", 3, &["seed=9".into()]).unwrap();
        assert_eq!(scene.seed, 9, "an override wins over the replica's seed");
        let base = scene.boundary[1].as_base_mut().unwrap();
        let law = base.law();
        assert!(
            matches!(law, granular::types::BaseLaw::Moving { speed, flux_weighted: false, restitution, .. } if speed == 2.0 && restitution == 0.9),
            "{law:?}"
        );
        assert!(with_base(BED, "bed", "trampoline", 3, &[]).unwrap_err().to_string().contains("--bases"));
    }
}
