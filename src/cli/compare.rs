//! `granular compare-bases`: one scene, each base model in turn, independent replicas in parallel, and a table
//! with error bars.

use super::run::{RunError, run_loaded};
use crate::config::{ConfigError, Scene};
use crate::observe::{Estimate, independent};
use crate::output::write_atomic;
use rayon::prelude::*;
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

/// The scene text with its base replaced by `base` (keeping placement and drive), and `seed` set; also the index
/// of the base among the boundaries.
///
/// A `[scenario]` scene gets `scenario.base = { type = … }` (the scenario derives the drive); any other scene has
/// its first `*_base` boundary replaced, keeping `point`, `normal`, `restitution`, `amplitude` and `omega`; a
/// thermal base then gets T_w = ½(aω)² (the wall's mean square velocity) and a sawtooth base V = aω.
fn with_base(text: &str, base: &str, seed: u64) -> Result<(toml::Table, usize), ConfigError> {
    let mut table: toml::Table =
        toml::from_str(text).map_err(|e| ConfigError::Parse { path: "scene".into(), message: e.to_string() })?;
    let (kind, weighting) = match base {
        "stochastic_base_unweighted" => ("stochastic_base", Some("none")),
        other => (other, None),
    };
    let mut new = toml::Table::new();
    new.insert("type".into(), toml::Value::String(kind.into()));
    if let Some(w) = weighting {
        new.insert("weighting".into(), toml::Value::String(w.into()));
    }
    table.insert("seed".into(), toml::Value::Integer(seed as i64));
    if let Some(toml::Value::Table(scenario)) = table.get_mut("scenario") {
        scenario.insert("base".into(), toml::Value::Table(new));
        // The scenario puts its base first.
        return Ok((table, 0));
    }
    let Some(toml::Value::Array(boundaries)) = table.get_mut("boundary") else {
        return Err(ConfigError::invalid("boundary", "(none)", "a scene with a base boundary to swap"));
    };
    let index = boundaries
        .iter()
        .position(|b| b.get("type").and_then(|t| t.as_str()).is_some_and(|t| t.ends_with("_base")))
        .ok_or_else(|| ConfigError::invalid("boundary", "(no *_base entry)", "a scene with a base boundary to swap"))?;
    let slot = &mut boundaries[index];
    let old = slot.as_table().cloned().unwrap_or_default();
    let get = |k: &str| old.get(k).and_then(|v| v.as_float().or(v.as_integer().map(|i| i as f64)));
    let drive = get("amplitude").zip(get("omega")).map(|(a, w)| a * w);
    for key in ["point", "normal"] {
        if let Some(v) = old.get(key) {
            new.insert(key.into(), v.clone());
        }
    }
    if kind != "thermal_base" {
        if let Some(v) = old.get("restitution") {
            new.insert("restitution".into(), v.clone());
        }
    }
    let need_drive = || {
        drive.ok_or_else(|| {
            ConfigError::invalid(
                "boundary.amplitude",
                "(missing)",
                "a base with amplitude and omega to derive the others from",
            )
        })
    };
    match kind {
        "vibrating_base" | "vibrating_base_small_amplitude" | "stochastic_base" => {
            need_drive()?;
            for key in ["amplitude", "omega"] {
                new.insert(key.into(), old[key].clone());
            }
        }
        "thermal_base" => {
            new.insert("temperature".into(), toml::Value::Float(0.5 * need_drive()?.powi(2)));
        }
        "sawtooth_base" => {
            new.insert("speed".into(), toml::Value::Float(need_drive()?));
        }
        other => {
            return Err(ConfigError::invalid("--bases", other, format!("one of {}", BASES.join(", "))));
        }
    }
    *slot = toml::Value::Table(new);
    Ok((table, index))
}

struct Row {
    base: String,
    temperature: Estimate,
    order: Option<Estimate>,
    injected_per_hit: Estimate,
    events_per_second: Estimate,
    wall_seconds: Estimate,
}

/// Run the comparison and print (and write) the table.
pub fn compare_bases(
    scene: &Path,
    bases: &[String],
    replicas: usize,
    out: &Path,
    set: &[String],
) -> Result<(), RunError> {
    let text =
        std::fs::read_to_string(scene).map_err(|source| ConfigError::Io { path: scene.to_path_buf(), source })?;
    let bases: Vec<String> =
        if bases.is_empty() { BASES.iter().map(|s| s.to_string()).collect() } else { bases.to_vec() };
    for b in &bases {
        if !BASES.contains(&b.as_str()) {
            return Err(
                ConfigError::invalid("--bases", b, format!("a comma-separated list of {}", BASES.join(", "))).into()
            );
        }
    }
    if replicas == 0 {
        return Err(ConfigError::invalid("--replicas", 0, "an integer ≥ 1").into());
    }
    let jobs: Vec<(usize, usize)> = (0..bases.len()).flat_map(|b| (0..replicas).map(move |r| (b, r))).collect();
    let results: Vec<Result<(usize, serde_json::Value), RunError>> = jobs
        .par_iter()
        .map(|&(b, r)| {
            let (table, base_index) = with_base(&text, &bases[b], 1000 + r as u64)?;
            let scene_text = toml::to_string(&table).expect("a table serialises");
            let mut loaded = Scene::parse(&scene_text, &scene.display().to_string(), set)?;
            loaded.base_dir = scene.parent().map(Path::to_path_buf).unwrap_or_default();
            let dir = out.join(&bases[b]).join(format!("replica_{r}"));
            let outcome = run_loaded(&loaded, &dir, scene)?;
            eprintln!("{} replica {r}: {}", bases[b], outcome.line);
            let mut summary = outcome.summary;
            summary["base_index"] = base_index.into();
            Ok((b, summary))
        })
        .collect();
    let mut per_base: Vec<Vec<serde_json::Value>> = vec![vec![]; bases.len()];
    for r in results {
        let (b, s) = r?;
        per_base[b].push(s);
    }
    let rows: Vec<Row> = per_base
        .iter()
        .enumerate()
        .map(|(b, runs)| {
            let col = |f: &dyn Fn(&serde_json::Value) -> Option<f64>| {
                independent(&runs.iter().filter_map(f).collect::<Vec<_>>())
            };
            let order: Vec<f64> =
                runs.iter().filter_map(|s| s["observables"]["box"]["order_parameter"]["mean"].as_f64()).collect();
            Row {
                base: bases[b].clone(),
                temperature: col(&|s| s["temperature"].as_f64()),
                order: (!order.is_empty()).then(|| independent(&order)),
                injected_per_hit: col(&|s| {
                    let b = s["base_index"].as_u64()? as usize;
                    let e = s["energy_balance"]["injected_by_boundaries"][b].as_f64()?;
                    let hits = s["hits_by_boundaries"][b].as_f64()?;
                    (hits > 0.0).then(|| e / hits)
                }),
                events_per_second: col(&|s| s["events_per_second"].as_f64()),
                wall_seconds: col(&|s| s["wall_seconds"].as_f64()),
            }
        })
        .collect();
    let pm = |e: &Estimate| {
        if e.stderr.is_finite() { format!("{:.4} ± {:.4}", e.mean, e.stderr) } else { format!("{:.4}", e.mean) }
    };
    let mut table = format!(
        "Scene {}, {replicas} replica(s) per base; mean ± standard error over replicas.\n\n\
         | base | temperature | order parameter | energy injected per base impact | events/s | wall s |\n|---|---|---|---|---|---|\n",
        scene.display()
    );
    for r in &rows {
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
    print!("{table}");
    let path = out.join("compare.md");
    write_atomic(&path, table.as_bytes()).map_err(|source| RunError::Write { path, source })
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
        let (t, index) = with_base(BED, "thermal_base", 3).unwrap();
        assert_eq!(index, 1);
        let b = t["boundary"].as_array().unwrap()[1].as_table().unwrap();
        assert_eq!(b["type"].as_str(), Some("thermal_base"));
        assert_eq!(b["temperature"].as_float(), Some(2.0));
        assert!(b.get("restitution").is_none());
        let (t, _) = with_base(BED, "stochastic_base_unweighted", 3).unwrap();
        let b = t["boundary"].as_array().unwrap()[1].as_table().unwrap();
        assert_eq!((b["weighting"].as_str(), b["omega"].as_float()), (Some("none"), Some(4.0)));
        assert_eq!(t["seed"].as_integer(), Some(3));
        assert!(with_base(BED, "trampoline", 3).unwrap_err().to_string().contains("--bases"));
    }
}
