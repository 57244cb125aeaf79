//! `granular work-precision`: the approximations against the exact reference, on one bed, in one report.
//!
//! The bed is the paper's box (`vibrated_box` scenario, Nσ = 1, ε = 0.75) at width 104, with replicas in parallel.
//! Across wall frequencies (frequency ratio (g/√T)/ω from 0.04 to 0.0025 at fixed aω) the small-amplitude and the
//! flux-weighted stochastic bases are compared with the exact vibrating base; across t_c the TC guard is compared
//! with the smallest t_c. Each row gives the bed temperature and the order parameter with their standard errors
//! (over replicas), their deviation from the reference in units of the combined error, and the wall time per unit
//! of simulated time. The contact-time root finders have no tolerance to trade: they are exact to roundoff.

use super::Print;
use granular::boundary::base_named;
use granular::config::{Run, Scene};
use granular::driver::{Job, RunError, run_jobs};
use granular::output::write_atomic;
use granular::scenarios::VibratedBox;
use granular::stats::{Estimate, independent};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

struct Config {
    group: &'static str,
    label: String,
    /// The drive the base group's reference shares: the frequency ratio (discs), ω at fixed aω (spheres).
    ratio: f64,
    /// The base model's type.
    base: &'static str,
    t_c: f64,
}

struct Measured {
    temperature: Estimate,
    /// The observable beside the temperature: the order parameter (the paper's box), the mean height (spheres).
    second: Estimate,
    /// Wall seconds per unit of simulated time, mean over replicas.
    cost: f64,
}

/// Each configuration's replicas (temperature, second observable, wall seconds per unit time) as estimates.
fn measure(per: &[Vec<(f64, f64, f64)>]) -> Vec<Measured> {
    per.iter()
        .map(|rows| Measured {
            temperature: independent(&rows.iter().map(|r| r.0).collect::<Vec<_>>()),
            second: independent(&rows.iter().map(|r| r.1).collect::<Vec<_>>()),
            cost: rows.iter().map(|r| r.2).sum::<f64>() / rows.len() as f64,
        })
        .collect()
}

fn configs() -> Vec<Config> {
    let mut v = vec![];
    for ratio in [0.04, 0.01, 0.0025] {
        for (base, name) in [
            ("vibrating_base", "exact"),
            ("vibrating_base_small_amplitude", "small-amplitude"),
            ("stochastic_base", "stochastic (flux)"),
        ] {
            v.push(Config { group: "base", label: format!("{name} at ratio {ratio}"), ratio, base, t_c: 1e-4 });
        }
    }
    for t_c in [1e-6, 1e-5, 1e-4, 1e-3, 1e-2] {
        v.push(Config { group: "tc", label: format!("t_c = {t_c:e}"), ratio: 0.01, base: "vibrating_base", t_c });
    }
    v
}

/// The paper's box's report: its bed, and the order parameter beside the temperature.
fn box_heading(replicas: usize, time: f64, equilibrate: f64) -> String {
    format!(
        "# Work–precision of the approximations\n\nBed: the paper's box (Nσ = 1, ε = 0.75, W = 104), {replicas} \
         replicas per row, t = {time} (averages after {equilibrate}). Errors are standard errors over replicas; Δ is \
         the deviation from the row's reference in units of the combined standard error. Cost is wall seconds per \
         unit of simulated time on one core.\n\n"
    )
}

/// `work_precision.md` (its heading and table) and `work_precision.csv`: each configuration against its group's
/// reference (the exact base at the same frequency ratio, or the smallest t_c), in combined standard errors;
/// `second` names the observable beside the temperature (table heading, CSV column prefix).
fn tables(configs: &[Config], measured: &[Measured], heading: String, second: [&str; 2]) -> (String, String) {
    let [long, short] = second;
    let mut md = heading;
    let mut csv = format!(
        "group,configuration,reference,temperature,temperature_stderr,{short},{short}_stderr,\
         temperature_error,temperature_sigma,{short}_error,{short}_sigma,wall_per_time\n",
    );
    let _ = writeln!(
        md,
        "| configuration | reference | T | T − T_ref (σ) | {long} | {short} − ref (σ) | cost (s per unit time) |\n\
         |---|---|---|---|---|---|---|"
    );
    for (k, cfg) in configs.iter().enumerate() {
        // Reference: the exact base at the same ratio, or the smallest t_c.
        let reference = configs
            .iter()
            .position(|c| {
                c.group == cfg.group
                    && if cfg.group == "base" { c.ratio == cfg.ratio && c.label.starts_with("exact") } else { true }
            })
            .expect("each group has its reference first");
        let (m, r) = (&measured[k], &measured[reference]);
        let dev = |a: &Estimate, b: &Estimate| {
            let d = a.mean - b.mean;
            (d, d / a.stderr.hypot(b.stderr))
        };
        let (dt, st) = dev(&m.temperature, &r.temperature);
        let (dor, so) = dev(&m.second, &r.second);
        let same = k == reference;
        let _ = writeln!(
            md,
            "| {} | {} | {:.3} ± {:.3} | {} | {:.3} ± {:.3} | {} | {:.2e} |",
            cfg.label,
            if same { "(reference)".to_string() } else { configs[reference].label.clone() },
            m.temperature.mean,
            m.temperature.stderr,
            if same { "—".into() } else { format!("{dt:+.3} ({st:+.1})") },
            m.second.mean,
            m.second.stderr,
            if same { "—".into() } else { format!("{dor:+.3} ({so:+.1})") },
            m.cost
        );
        let _ = writeln!(
            csv,
            "{},{},{},{},{},{},{},{},{},{},{},{}",
            cfg.group,
            cfg.label,
            configs[reference].label,
            m.temperature.mean,
            m.temperature.stderr,
            m.second.mean,
            m.second.stderr,
            dt,
            st,
            dor,
            so,
            m.cost
        );
    }
    (md, csv)
}

/// Run every configuration with its replicas and write the report; `print` gets the report.
pub fn work_precision(out: &Path, quick: bool, print: Print) -> Result<(), RunError> {
    let (time, equilibrate, replicas) = if quick { (1500.0, 300.0, 2) } else { (20_000.0, 2000.0, 8) };
    let configs = configs();
    let mut jobs = vec![];
    for (c, cfg) in configs.iter().enumerate() {
        for r in 0..replicas {
            let scenario = VibratedBox {
                width: 104.0,
                frequency_ratio: cfg.ratio,
                t_c: cfg.t_c,
                base: base_named("work-precision base", cfg.base)?,
                ..VibratedBox::default()
            };
            let run = Run { time: Some(time), equilibrate, sample_every: Some(2.0), ..Run::default() };
            jobs.push((
                c,
                Job {
                    label: format!("{} replica {r}", cfg.label),
                    scene: Scene::from_scenario(1000 + r as u64, &scenario, run, &cfg.label)?,
                    dir: out.join(format!("case{c:02}_replica{r}")),
                    scene_path: PathBuf::from(&cfg.label),
                    marker: serde_json::json!({ "configuration": cfg.label, "replica": r }),
                    checkpointing: Default::default(),
                },
            ));
        }
    }
    let (index, jobs): (Vec<usize>, Vec<Job>) = jobs.into_iter().unzip();
    let mut per: Vec<Vec<(f64, f64, f64)>> = vec![vec![]; configs.len()];
    for (&c, s) in index.iter().zip(run_jobs(&jobs)?) {
        let order = s.box_results().map_or(f64::NAN, |b| b.order_parameter.mean);
        per[c].push((s.temperature, order, s.wall_seconds / time));
    }
    let measured = measure(&per);
    let (mut md, csv) =
        tables(&configs, &measured, box_heading(replicas, time, equilibrate), ["order parameter", "order"]);
    md.push_str(
        "\nRoot finding: the pair, wall and shape contact times are closed forms or safeguarded Newton–bisection \
         to roundoff, and the exact base's search stops at roundoff of the clearance; none has a tolerance a user \
         could loosen for speed, so there is no work–precision trade-off to report for them.\n",
    );
    let write = |p: PathBuf, bytes: &[u8]| {
        write_atomic(&p, bytes).map_err(|source| RunError::Write { path: p.clone(), source })
    };
    write(out.join("work_precision.md"), md.as_bytes())?;
    write(out.join("work_precision.csv"), csv.as_bytes())?;
    print(md.trim_end());
    Ok(())
}

/// The 3D bed of `examples/vibrated_bed_3d.toml` (200 spheres, e = 0.57, exact base at aω ≈ 3.91, ω = 31.3).
const BED_3D: &str = include_str!("../../examples/vibrated_bed_3d.toml");

/// The sphere bed's configurations: the three bases at ω = 31.3, 125.2 and 500.8 (aω fixed), and the TC guard
/// (inner: the scene's e = 0.57) on the exact base at ω = 31.3 across t_c.
fn sphere_configs() -> Vec<Config> {
    let mut v = vec![];
    for omega in [31.3, 125.2, 500.8] {
        for (base, name) in [
            ("vibrating_base", "exact"),
            ("vibrating_base_small_amplitude", "small-amplitude"),
            ("stochastic_base", "stochastic (flux)"),
        ] {
            v.push(Config { group: "base", label: format!("{name} at ω = {omega}"), ratio: omega, base, t_c: 0.0 });
        }
    }
    for t_c in [1e-6, 1e-5, 1e-4, 1e-3, 1e-2] {
        v.push(Config { group: "tc", label: format!("t_c = {t_c:e}"), ratio: 31.3, base: "vibrating_base", t_c });
    }
    v
}

/// The registered base `kind` facing +z (its default), driven at amplitude `a` and frequency `omega`.
fn sphere_base(kind: &str, a: f64, omega: f64) -> Result<Box<dyn granular3d::boundary::Boundary>, RunError> {
    let mut base =
        granular3d::boundary::base_named("work-precision base", kind).map_err(|e| super::from_spheres(e.into()))?;
    let drive = granular3d::boundary::Drive { amplitude: a, omega, temperature: (a * omega).powi(2) };
    base.as_base_mut().expect("base_named gives a base").take_drive(&drive);
    Ok(base)
}

/// The work–precision report for spheres: the 3D bed on each base and across t_c, the bed's temperature and the
/// mean height of its spheres (potential energy per sphere, g = 1) against each group's reference, in
/// `work_precision_spheres.md` and `.csv`.
pub fn work_precision_spheres(out: &Path, quick: bool, print: Print) -> Result<(), RunError> {
    use granular3d::driver as d3;
    let (time, equilibrate, replicas) = if quick { (300.0, 100.0, 2) } else { (4000.0, 400.0, 8) };
    let configs = sphere_configs();
    let speed = 0.125 * 31.3;
    let bed = granular3d::config::Scene::parse(BED_3D, "examples/vibrated_bed_3d.toml", &[])
        .map_err(|e| super::from_spheres(e.into()))?;
    let mut jobs = vec![];
    for (c, cfg) in configs.iter().enumerate() {
        for r in 0..replicas {
            let mut scene = bed.clone();
            scene.seed = 1000 + r as u64;
            scene.run = granular3d::config::Run {
                time: Some(time),
                equilibrate,
                sample_every: Some(1.0),
                ..granular3d::config::Run::default()
            };
            scene.boundary[0] = sphere_base(cfg.base, speed / cfg.ratio, cfg.ratio)?;
            if cfg.t_c > 0.0 {
                let inner = Box::new(granular3d::collision::Constant { restitution: 0.57 });
                scene.collision = Box::new(granular3d::collision::Tc { t_c: cfg.t_c, inner });
            }
            jobs.push((
                c,
                d3::Job {
                    label: format!("{} replica {r}", cfg.label),
                    scene,
                    dir: out.join(format!("spheres{c:02}_replica{r}")),
                    scene_path: PathBuf::from("examples/vibrated_bed_3d.toml"),
                    marker: serde_json::json!({ "configuration": cfg.label, "replica": r, "spheres": true }),
                    checkpointing: Default::default(),
                },
            ));
        }
    }
    let (index, jobs): (Vec<usize>, Vec<d3::Job>) = jobs.into_iter().unzip();
    let mut per: Vec<Vec<(f64, f64, f64)>> = vec![vec![]; configs.len()];
    for ((&c, s), job) in index.iter().zip(d3::run_jobs(&jobs).map_err(super::from_spheres)?).zip(&jobs) {
        let samples = granular::observe::Scalars::read(&job.dir.join("samples.csv"))?;
        let kept: Vec<f64> =
            samples.iter().filter(|x| x.time >= equilibrate).map(|x| x.potential_energy / s.particles as f64).collect();
        let height = kept.iter().sum::<f64>() / kept.len().max(1) as f64;
        per[c].push((s.temperature, height, s.wall_seconds / time));
    }
    let measured = measure(&per);
    let heading = format!(
        "# Work–precision of the approximations, spheres\n\nBed: examples/vibrated_bed_3d.toml (200 spheres, \
         40 × 5 base, e = 0.57, aω = {speed}), {replicas} replicas per row, t = {time} (averages after \
         {equilibrate}); the base's ω varied at fixed aω, the TC guard on the exact base at ω = 31.3. Errors are \
         standard errors over replicas; Δ is the deviation from the row's reference in units of the combined \
         standard error. Cost is wall seconds per unit of simulated time on one core.\n\n"
    );
    let (md, csv) = tables(&configs, &measured, heading, ["mean height", "height"]);
    let write = |p: PathBuf, bytes: &[u8]| {
        write_atomic(&p, bytes).map_err(|source| RunError::Write { path: p.clone(), source })
    };
    write(out.join("work_precision_spheres.md"), md.as_bytes())?;
    write(out.join("work_precision_spheres.csv"), csv.as_bytes())?;
    print(md.trim_end());
    Ok(())
}
