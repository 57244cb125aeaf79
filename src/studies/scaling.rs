//! `granular scaling`: a vibrated bed's centre-of-mass rise and energy against the base's velocity amplitude
//! v₀ = aω and the number of layers N_ℓ, as discs and as spheres, beside two published scaling laws:
//!
//! - **Yang & Candela** (arXiv cond-mat/0001115, a three-dimensional bed of mustard seeds imaged by NMR): at
//!   Γ = aω²/g ≫ 1 the rise of the centre of mass scales as v₀^α / N^β with α = 1.0 ± 0.2 and β = 0.5 ± 0.1
//!   (their abstract; one dimension gave α = 2, two dimensions 1.3–1.5, as they cite).
//! - **McNamara & Luding** (Phys. Rev. E 58, 813 (1998)): the bed's energy grows as E ∝ V^δ with δ = 2 for dilute
//!   material and δ ≈ 1.5 for dense (their abstract, summarising earlier simulations and experiments).
//!
//! The bed is the `vibrated_box` scenario with the exact sinusoidal base, its parameters set so that the paper's
//! mapping gives exactly the plan's e, aω = v₀ and ω ([`bed`]): N_ℓ grains per σ of base (discs) or per σ² (spheres,
//! a periodic depth D), elastic side walls, elastic base, the TC guard of the scenario (t_c = 10⁻⁴).
//!
//! **Measured**: per run, after equilibration, the mean centre-of-mass height z_cm (the potential energy per grain,
//! m = g = 1) and kinetic energy per grain K, block-averaged, then pooled across replicas
//! ([`granular::stats::pooled`]). The rise is Δz = z_cm − z_rest with z_rest = ½ N_ℓ h, the centre of a bed at rest
//! packed at random close packing (h = (π/4)/0.82 σ for discs, (π/6)/0.64 σ for spheres): Yang & Candela subtract
//! their bed at rest, which no event-driven run can hold (an inelastic bed at rest collapses), so the packed
//! column stands in for it. The energy is E = K + Δz per grain (kinetic plus potential above rest).
//!
//! **The criteria** (fixed before the runs): α and β are the weighted least-squares fit of ln Δz = c + α ln v₀ −
//! β ln N_ℓ over every point of one dimension (errors scaled up by √(χ²/dof) when above 1); beside them the local
//! α at each N_ℓ and β at each v₀ (one power law holds only if these agree with one another); δ is the weighted
//! slope of ln E against ln v₀ at each N_ℓ, "dilute" at the plan's fewest layers and "dense" at its most. A
//! measured exponent *agrees* with a published one when they differ by at most two combined standard errors,
//! the published error being its stated ± (Yang & Candela) or 0.1 where the paper gives "≈" (McNamara & Luding;
//! a reading of "≈", stated here before the runs); δ = 2 (dilute) is the dilute theory's exact value, given
//! the same 0.1. In two dimensions α is set beside the 1.3–1.5 Yang & Candela cite (1.4 ± 0.1) and β beside
//! nothing (no published value found).
//!
//! **δ's two factors** (their criterion written after the first runs' δ verdicts, before P was measured): in a
//! steady state the power P the base injects is the power the collisions dissipate, a function of the bed's state,
//! so along v₀ at one N_ℓ δ = p/q with P ∝ v₀^p (`input_dilute`, `input_dense`) and P ∝ E^q (`loss_dilute`,
//! `loss_dense`), each the weighted log–log slope at the fewest or the most layers. The dilute theory (a
//! Maxwellian layer at the base of density n₀ = N_ℓ g/T: P_in ∝ n₀ √T v₀², P_loss ∝ (1 − e²) n₀² T^{3/2} · T/g)
//! gives p = 1, q = ½ and δ = 2. A factor departs from that theory, or from the other dimension's, when the two
//! differ by more than two combined standard errors; the dense δ's difference between discs and spheres is
//! carried by the factor that departs between the dimensions.
//!
//! **The setups**: Yang & Candela's grains (mustard seeds), Γ ≫ 1 and N counted in grains are from their abstract;
//! their frequency, Γ range, container and the seeds' restitution were not found here (their group's later paper,
//! Huan et al., Phys. Rev. E 69, 041302 (2004), drove mustard seeds at 50 Hz, Γ = 15 and 18, N_ℓ ≤ 4 layers, which
//! this plan's ω, Γ and N_ℓ bracket). McNamara & Luding's box, N and restitutions were not found: the plan's discs
//! are the same bed as the spheres'.

use super::{Print, depth, seed_of};
use granular::config::{Run, Scene};
use granular::driver::{Job, RunError, run_jobs, write};
use granular::observe::{Sample, Scalars};
use granular::output::svg::{self, Scale, Series};
use granular::scenarios::VibratedBox;
use granular::stats::{Estimate, across, block_average, pooled, power_law, weighted_line};
use std::f64::consts::{PI, SQRT_2};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// Yang & Candela's α and β with their errors (three dimensions).
pub const YANG_CANDELA: [(f64, f64); 2] = [(1.0, 0.2), (0.5, 0.1)];
/// α in two dimensions as Yang & Candela cite it, 1.3–1.5: its middle and half-width.
pub const TWO_D_ALPHA: (f64, f64) = (1.4, 0.1);
/// McNamara & Luding's δ, dilute and dense, and the error this study reads into their "≈".
pub const MCNAMARA_LUDING: [f64; 2] = [2.0, 1.5];
/// The error read into "δ ≈".
pub const APPROXIMATE: f64 = 0.1;
/// z_rest's factor in the fit that shows the exponents' dependence on it (`alpha_taller_rest`, `beta_taller_rest`).
pub const TALLER_REST: f64 = 1.1;
/// Combined standard errors within which a measured exponent agrees with a published one.
pub const AGREE_WITHIN: f64 = 2.0;

/// The runs: dimensions, layers, base speeds, the frequency and restitution, the box, replicas and length.
#[derive(Clone, Debug)]
pub struct Plan {
    /// 2 (discs), 3 (spheres) or both.
    pub dims: Vec<usize>,
    /// Layers N_ℓ (grains per σ, or per σ², of base), ascending.
    pub layers: Vec<f64>,
    /// Base velocity amplitudes v₀ = aω, ascending.
    pub speeds: Vec<f64>,
    /// The base's radian frequency ω (units of √(g/σ)).
    pub omega: f64,
    /// Grain–grain restitution e.
    pub restitution: f64,
    /// Box width (σ) for discs, and the side of the square base (width and periodic depth) for spheres.
    pub widths: (f64, f64),
    /// Independent replicas per point.
    pub replicas: usize,
    /// Run length, equilibration and sampling interval.
    pub time: (f64, f64, f64),
}

impl Plan {
    /// The plan: N_ℓ = 1.5, 3, 6; v₀ = 2, 3, 4.5, 6.75 at ω = 4.25 (Γ = 8.5 to 28.7; ω√(σ/g) = 4.25 is 50 Hz for
    /// grains of 1.8 mm); e = 0.9; discs in W = 60, spheres on a 10 × 10 base; 4 replicas of 4000 time units
    /// (averages after 500), or with `quick` 2 replicas of 1000 (after 250). Given lists and values replace the
    /// defaults.
    pub fn new(quick: bool, dims: Vec<usize>, layers: Vec<f64>, speeds: Vec<f64>, replicas: Option<usize>) -> Plan {
        let sorted = super::sorted_or;
        let mut dims = if dims.is_empty() { vec![2, 3] } else { dims };
        dims.sort();
        dims.dedup();
        Plan {
            dims,
            layers: sorted(layers, &[1.5, 3.0, 6.0]),
            speeds: sorted(speeds, &[2.0, 3.0, 4.5, 6.75]),
            omega: 4.25,
            restitution: 0.9,
            widths: (60.0, 10.0),
            replicas: replicas.unwrap_or(if quick { 2 } else { 4 }),
            time: if quick { (1000.0, 250.0, 1.0) } else { (4000.0, 500.0, 1.0) },
        }
    }
}

/// The height of one layer at rest, h: a grain's area (volume) over random close packing, 0.82 for discs and
/// 0.64 for spheres.
pub fn layer_height(dim: usize) -> f64 {
    if dim == 2 { PI / 4.0 / 0.82 } else { PI / 6.0 / 0.64 }
}

/// The `vibrated_box` whose mapping gives exactly e, aω = `speed` and ω at `layers` grains per σ of base in
/// `width` (and a periodic `depth` for spheres): ε = π Nσ (1 − e²)/(2√2), T_ref = v₀²/ε, ν° = π Nσ/(4 T_ref),
/// (g/√T_ref)/ω = 1/(ω √T_ref) (the module documentation of `vibrated_box`, inverted).
pub fn bed(plan: &Plan, layers: f64, speed: f64, width: f64, depth: Option<f64>) -> VibratedBox {
    driven_bed((plan.restitution, plan.omega), layers, speed, width, depth)
}

/// [`bed`] at a given (restitution e, radian frequency ω) rather than a plan's.
pub fn driven_bed(
    (restitution, omega): (f64, f64),
    layers: f64,
    speed: f64,
    width: f64,
    depth: Option<f64>,
) -> VibratedBox {
    let epsilon = PI * layers * (1.0 - restitution.powi(2)) / (2.0 * SQRT_2);
    let t_ref = speed * speed / epsilon;
    VibratedBox {
        n_sigma: layers,
        epsilon,
        nu0: PI * layers / (4.0 * t_ref),
        frequency_ratio: 1.0 / (omega * t_ref.sqrt()),
        width,
        depth,
        ..VibratedBox::default()
    }
}

/// One point: a dimension, N_ℓ and v₀, pooled over its replicas.
#[derive(Clone, Debug)]
pub struct Point {
    /// 2 or 3.
    pub dim: usize,
    /// N_ℓ.
    pub layers: f64,
    /// v₀ = aω.
    pub speed: f64,
    /// Grains in the box.
    pub particles: usize,
    /// ⟨z_cm⟩.
    pub z_cm: Estimate,
    /// z_rest, the centre of the bed packed at rest.
    pub rest: f64,
    /// Δz = ⟨z_cm⟩ − z_rest.
    pub rise: Estimate,
    /// Kinetic energy per grain.
    pub kinetic: Estimate,
    /// E = K + Δz per grain.
    pub energy: Estimate,
    /// The power the base injects per grain, P (the energy balance's injected energy over the whole run,
    /// equilibration included, per grain and time unit).
    pub power: Estimate,
    /// The largest |E_final − E_initial| / injected over the replicas: how far the whole run's P is from the
    /// steady state's.
    pub transient: f64,
}

impl Point {
    /// Γ = aω²/g = v₀ ω.
    pub fn gamma(&self, omega: f64) -> f64 {
        self.speed * omega
    }
}

/// An exponent with its standard error, the published value it is set beside and the verdict.
#[derive(Clone, Debug)]
pub struct Exponent {
    /// 2 or 3.
    pub dim: usize,
    /// "alpha", "beta" (over every point), "alpha_taller_rest", "beta_taller_rest" (the same with z_rest × 1.1),
    /// "alpha_local" (at one N_ℓ), "beta_local" (at one v₀), "delta_dilute", "delta_dense", and δ's factors
    /// "input_dilute", "loss_dilute", "input_dense", "loss_dense".
    pub name: &'static str,
    /// The layers it is measured at (local α, δ) or NaN.
    pub layers: f64,
    /// The speed it is measured at (local β) or NaN.
    pub speed: f64,
    /// The fit.
    pub value: f64,
    /// Its standard error.
    pub stderr: f64,
    /// χ²/dof of the fit.
    pub chi2_per_dof: f64,
    /// The published value and its error (none: β in two dimensions).
    pub published: Option<(f64, f64)>,
}

impl Exponent {
    /// The criterion: within [`AGREE_WITHIN`] combined standard errors (none without a published value).
    pub fn agrees(&self) -> Option<bool> {
        self.published.map(|(p, e)| (self.value - p).abs() <= AGREE_WITHIN * self.stderr.hypot(e))
    }
}

/// A run of the study: its length, samples, one snapshot at the end, no observer beyond the scalars.
fn scalars_run((time, equilibrate, every): (f64, f64, f64)) -> Run {
    Run { time: Some(time), equilibrate, sample_every: Some(every), snapshot_every: Some(time), ..Run::default() }
}

fn name_of(dim: usize, layers: f64, speed: f64, k: usize) -> String {
    format!("d{dim}/n_{layers}/v_{speed}/r{k}")
}

/// Every run of one dimension, point by point (layers, then speeds, then replicas), in `out`.
fn run_dimension(plan: &Plan, dim: usize, out: &Path) -> Result<Vec<PathBuf>, RunError> {
    let run = scalars_run(plan.time);
    let mut names = vec![];
    for &n in &plan.layers {
        for &v in &plan.speeds {
            names.extend((0..plan.replicas).map(|k| (n, v, name_of(dim, n, v, k))));
        }
    }
    if dim == 2 {
        let jobs = names
            .iter()
            .map(|(n, v, name)| {
                let scene =
                    Scene::from_scenario(seed_of(name), &bed(plan, *n, *v, plan.widths.0, None), run.clone(), name)?;
                Ok(Job {
                    scene,
                    scene_path: PathBuf::from(name),
                    marker: serde_json::json!({ "run": name }),
                    dir: out.join(name),
                    label: name.clone(),
                    checkpointing: Default::default(),
                })
            })
            .collect::<Result<Vec<_>, RunError>>()?;
        run_jobs(&jobs)?;
    } else {
        let side = plan.widths.1;
        let jobs = names
            .iter()
            .map(|(n, v, name)| depth::job(&bed(plan, *n, *v, side, Some(side)), &run, out, name))
            .collect::<Result<Vec<_>, _>>()?;
        granular3d::driver::run_jobs(&jobs).map_err(super::from_spheres)?;
    }
    Ok(names.iter().map(|(_, _, name)| out.join(name)).collect())
}

/// One replica's grains, block-averaged [z_cm, K, E], and (P, transient).
type Replica = (usize, [Estimate; 3], (f64, f64));

/// One replica: grains, block-averaged z_cm, K and E from its samples.csv, and (P, transient) from its energy
/// balance.
fn replica(dir: &Path, equilibrate: f64, rest: f64) -> Result<Replica, RunError> {
    let samples: Vec<Sample> = Scalars::read(&dir.join("samples.csv"))
        .map_err(|e| RunError::CheckFailed(format!("{}: {e}", dir.display())))?
        .into_iter()
        .filter(|s| s.time >= equilibrate)
        .collect();
    let value: serde_json::Value = serde_json::from_slice(
        &std::fs::read(dir.join("summary.json"))
            .map_err(|e| RunError::CheckFailed(format!("{}: {e}", dir.display())))?,
    )
    .map_err(|e| RunError::CheckFailed(e.to_string()))?;
    // A run of spheres' summary read as the disc library's type (both write the same keys).
    let summary = super::disc_summary(value).map_err(|e| RunError::CheckFailed(format!("{}: {e}", dir.display())))?;
    let n = summary.particles;
    if n == 0 || samples.len() < 2 {
        return Err(RunError::CheckFailed(format!("{}: no samples after t = {equilibrate}", dir.display())));
    }
    let z: Vec<f64> = samples.iter().map(|s| s.potential_energy / n as f64).collect();
    let k: Vec<f64> = samples.iter().map(|s| s.kinetic_energy / n as f64).collect();
    let e: Vec<f64> = z.iter().zip(&k).map(|(z, k)| k + z - rest).collect();
    let balance = &summary.energy_balance;
    let injected: f64 = balance.injected_by_boundaries.iter().sum();
    let change = (balance.final_energy - balance.initial).abs();
    let time = summary.sim_time;
    Ok((
        n,
        [block_average(&z), block_average(&k), block_average(&e)],
        (injected / (n as f64 * time), change / injected),
    ))
}

/// The points of one dimension from its run folders (in [`run_dimension`]'s order).
fn points(plan: &Plan, dim: usize, dirs: &[PathBuf]) -> Result<Vec<Point>, RunError> {
    let mut out = vec![];
    let mut dirs = dirs.iter();
    for &layers in &plan.layers {
        let rest = 0.5 * layers * layer_height(dim);
        for &speed in &plan.speeds {
            let mut got = vec![];
            for dir in dirs.by_ref().take(plan.replicas) {
                got.push(replica(dir, plan.time.1, rest)?);
            }
            let pool = |i: usize| pooled(&got.iter().map(|g| g.1[i]).collect::<Vec<_>>());
            let z_cm = pool(0);
            out.push(Point {
                dim,
                layers,
                speed,
                particles: got[0].0,
                rest,
                rise: Estimate { mean: z_cm.mean - rest, ..z_cm },
                z_cm,
                kinetic: pool(1),
                energy: pool(2),
                power: across(got.iter().map(|g| g.2.0)),
                transient: got.iter().map(|g| g.2.1).fold(0.0, f64::max),
            });
        }
    }
    Ok(out)
}

/// The exponents of one dimension's points: α and β over all, α at each N_ℓ and β at each v₀ (whether one power
/// law holds), δ at the fewest and the most layers.
pub fn exponents(plan: &Plan, points: &[Point]) -> Vec<Exponent> {
    let Some(dim) = points.first().map(|p| p.dim) else { return vec![] };
    let alpha = Some(if dim == 2 { TWO_D_ALPHA } else { YANG_CANDELA[0] });
    let beta = if dim == 2 { None } else { Some(YANG_CANDELA[1]) };
    let v: Vec<f64> = points.iter().map(|p| p.speed).collect();
    let n: Vec<f64> = points.iter().map(|p| p.layers).collect();
    let rise: Vec<Estimate> = points.iter().map(|p| p.rise).collect();
    let ((a, a_se), (minus_b, b_se), chi2) = power_law(&v, &n, &rise);
    let of = |name, (layers, speed), (value, stderr, chi2_per_dof), published| Exponent {
        dim,
        name,
        layers,
        speed,
        value,
        stderr,
        chi2_per_dof,
        published,
    };
    let none = (f64::NAN, f64::NAN);
    let mut out = vec![];
    // One law over all needs two speeds and two layer counts.
    if plan.layers.len() > 1 && plan.speeds.len() > 1 && a.is_finite() && minus_b.is_finite() {
        out.extend([of("alpha", none, (a, a_se, chi2), alpha), of("beta", none, (-minus_b, b_se, chi2), beta)]);
        // The same fit with the bed at rest 10% taller: how much the exponents lean on z_rest.
        let taller: Vec<Estimate> =
            points.iter().map(|p| Estimate { mean: p.z_cm.mean - TALLER_REST * p.rest, ..p.z_cm }).collect();
        let ((a, a_se), (minus_b, b_se), chi2) = power_law(&v, &n, &taller);
        out.extend([
            of("alpha_taller_rest", none, (a, a_se, chi2), alpha),
            of("beta_taller_rest", none, (-minus_b, b_se, chi2), beta),
        ]);
    }
    // A log–log slope through the points with a positive y: (slope, its error, χ²/dof).
    let slope = |at: &[&Point], x: &dyn Fn(&Point) -> f64, y: &dyn Fn(&Point) -> Estimate| {
        let at: Vec<&&Point> = at.iter().filter(|p| y(p).mean > 0.0).collect();
        if at.len() < 2 {
            return None;
        }
        let lx: Vec<f64> = at.iter().map(|p| x(p).ln()).collect();
        let ly: Vec<f64> = at.iter().map(|p| y(p).mean.ln()).collect();
        let le: Vec<f64> = at.iter().map(|p| y(p).stderr / y(p).mean).collect();
        let line = weighted_line(&lx, &ly, &le);
        Some((line.slope, line.slope_stderr, line.chi2_per_dof))
    };
    for &layers in &plan.layers {
        let at: Vec<&Point> = points.iter().filter(|p| p.layers == layers).collect();
        if let Some(fit) = slope(&at, &|p| p.speed, &|p| p.rise) {
            out.push(of("alpha_local", (layers, f64::NAN), fit, alpha));
        }
    }
    for &speed in &plan.speeds {
        let at: Vec<&Point> = points.iter().filter(|p| p.speed == speed).collect();
        if let Some((b, se, chi2)) = slope(&at, &|p| p.layers, &|p| p.rise) {
            out.push(of("beta_local", (f64::NAN, speed), (-b, se, chi2), beta));
        }
    }
    let ends = [
        (plan.layers.first(), "delta_dilute", MCNAMARA_LUDING[0]),
        (plan.layers.last(), "delta_dense", MCNAMARA_LUDING[1]),
    ];
    for (k, (layers, name, published)) in ends.into_iter().enumerate() {
        let Some(&layers) = layers.filter(|_| k == 0 || plan.layers.len() > 1) else { continue };
        let at: Vec<&Point> = points.iter().filter(|p| p.layers == layers).collect();
        if let Some(fit) = slope(&at, &|p| p.speed, &|p| p.energy) {
            out.push(of(name, (layers, f64::NAN), fit, Some((published, APPROXIMATE))));
        }
        // δ's two factors: P ∝ v₀^p (the input) and P ∝ E^q (the loss), δ = p/q.
        let (input, loss) = if k == 0 { ("input_dilute", "loss_dilute") } else { ("input_dense", "loss_dense") };
        if let Some(fit) = slope(&at, &|p| p.speed, &|p| p.power) {
            out.push(of(input, (layers, f64::NAN), fit, None));
        }
        if let Some(fit) = slope(&at, &|p| p.energy.mean, &|p| p.power) {
            out.push(of(loss, (layers, f64::NAN), fit, None));
        }
    }
    out
}

/// Run (or continue: finished runs are read back) every dimension of the plan and write `scaling.csv`,
/// `exponents.csv`, `scaling.svg` and `scaling.md` to `out`.
pub fn scaling(plan: &Plan, out: &Path, print: Print) -> Result<(Vec<Point>, Vec<Exponent>), RunError> {
    let (mut all, mut fits) = (vec![], vec![]);
    for &dim in &plan.dims {
        let runs = plan.layers.len() * plan.speeds.len() * plan.replicas;
        print(&format!("{}: {runs} runs", if dim == 2 { "discs" } else { "spheres" }));
        let dirs = run_dimension(plan, dim, out)?;
        let points = points(plan, dim, &dirs)?;
        for p in &points {
            print(&format!(
                "  N_ℓ = {}, v₀ = {} (Γ = {:.2}): Δz = {}, K = {}, E = {}",
                p.layers,
                p.speed,
                p.gamma(plan.omega),
                pm(&p.rise),
                pm(&p.kinetic),
                pm(&p.energy)
            ));
        }
        let e = exponents(plan, &points);
        for x in &e {
            print(&format!(
                "  {}{}: {:.3} ± {:.3} (published {}): {}",
                x.name,
                at(x),
                x.value,
                x.stderr,
                published(x),
                verdict(x)
            ));
        }
        all.extend(points);
        fits.extend(e);
    }
    write_files(plan, &all, &fits, out)?;
    print(&format!("wrote {}/scaling.csv, exponents.csv, scaling.svg, scaling.md", out.display()));
    Ok((all, fits))
}

fn pm(e: &Estimate) -> String {
    format!("{:.4} ± {:.4}", e.mean, e.stderr)
}

/// Where a local exponent is measured: " at N_ℓ = n" or " at v₀ = v" (empty for the global ones).
fn at(x: &Exponent) -> String {
    match (x.name, x.layers.is_nan(), x.speed.is_nan()) {
        ("alpha" | "beta" | "alpha_taller_rest" | "beta_taller_rest", _, _) => String::new(),
        (_, false, _) => format!(" at N_ℓ = {}", x.layers),
        (_, _, false) => format!(" at v₀ = {}", x.speed),
        _ => String::new(),
    }
}

fn published(x: &Exponent) -> String {
    x.published.map_or("—".into(), |(p, e)| format!("{p} ± {e}"))
}

/// The verdict's words.
pub fn verdict(x: &Exponent) -> &'static str {
    match x.agrees() {
        Some(true) => "agrees",
        Some(false) => "differs",
        None => "—",
    }
}

/// The columns of `scaling.csv`, in order.
pub const COLUMNS: &str = "dim,layers,speed,gamma,particles,z_cm,z_cm_stderr,rise,rise_stderr,kinetic,kinetic_stderr,\
energy,energy_stderr,power,power_stderr,transient";
/// The columns of `exponents.csv`, in order.
pub const EXPONENT_COLUMNS: &str = "dim,name,layers,speed,value,stderr,chi2_per_dof,published,published_error,agrees";

fn write_files(plan: &Plan, points: &[Point], fits: &[Exponent], out: &Path) -> Result<(), RunError> {
    let mut csv = format!("{COLUMNS}\n");
    for p in points {
        let _ = writeln!(
            csv,
            "{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}",
            p.dim,
            p.layers,
            p.speed,
            p.gamma(plan.omega),
            p.particles,
            p.z_cm.mean,
            p.z_cm.stderr,
            p.rise.mean,
            p.rise.stderr,
            p.kinetic.mean,
            p.kinetic.stderr,
            p.energy.mean,
            p.energy.stderr,
            p.power.mean,
            p.power.stderr,
            p.transient
        );
    }
    write(&out.join("scaling.csv"), csv.as_bytes())?;
    let mut ex = format!("{EXPONENT_COLUMNS}\n");
    for x in fits {
        let (p, e) = x.published.unwrap_or((f64::NAN, f64::NAN));
        let agrees = x.agrees().map_or("NA".to_string(), |a| a.to_string());
        let _ = writeln!(
            ex,
            "{},{},{},{},{},{},{},{},{},{agrees}",
            x.dim, x.name, x.layers, x.speed, x.value, x.stderr, x.chi2_per_dof, p, e
        );
    }
    write(&out.join("exponents.csv"), ex.as_bytes())?;
    write(&out.join("scaling.svg"), plot(plan, points).as_bytes())?;
    write(&out.join("scaling.md"), markdown(plan, points, fits).as_bytes())
}

fn plot(plan: &Plan, points: &[Point]) -> String {
    let mut data = vec![];
    for &dim in &plan.dims {
        for &n in &plan.layers {
            let at: Vec<&Point> = points.iter().filter(|p| p.dim == dim && p.layers == n).collect();
            let name = format!("{} N_ℓ = {n}", if dim == 2 { "discs" } else { "spheres" });
            let x: Vec<f64> = at.iter().map(|p| p.speed).collect();
            let y: Vec<f64> = at.iter().map(|p| p.rise.mean).collect();
            let e: Vec<f64> = at.iter().map(|p| p.rise.stderr).collect();
            data.push((name, x, y, e));
        }
    }
    let series: Vec<Series> = data.iter().map(|(n, x, y, e)| Series::with_err(n, x, y, e)).collect();
    svg::line_plot(
        "Rise of the centre of mass against the base's velocity amplitude",
        "v₀ = aω (√(gσ))",
        "Δz = z_cm − z_rest (σ)",
        &series,
        Scale::Log,
        Scale::Log,
    )
}

fn markdown(plan: &Plan, points: &[Point], fits: &[Exponent]) -> String {
    let (time, equilibrate, every) = plan.time;
    let mut md = format!(
        "# A vibrated bed's rise and energy against v₀ and N_ℓ\n\nω = {}, e = {}, discs in W = {}, spheres on a {} × {} \
         base (periodic depth); {} replicas of {time} time units (averages after {equilibrate}, samples every {every}).\n\n\
         | dim | N_ℓ | v₀ | Γ | grains | Δz | K | E | P |\n|---|---|---|---|---|---|---|---|---|\n",
        plan.omega, plan.restitution, plan.widths.0, plan.widths.1, plan.widths.1, plan.replicas
    );
    for p in points {
        let _ = writeln!(
            md,
            "| {} | {} | {} | {:.2} | {} | {} | {} | {} | {} |",
            p.dim,
            p.layers,
            p.speed,
            p.gamma(plan.omega),
            p.particles,
            pm(&p.rise),
            pm(&p.kinetic),
            pm(&p.energy),
            pm(&p.power)
        );
    }
    md.push_str(
        "\n| dim | exponent | where | measured | χ²/dof | published | verdict |\n|---|---|---|---|---|---|---|\n",
    );
    for x in fits {
        let place = at(x);
        let place =
            if place.is_empty() { "every point".to_string() } else { place.trim_start_matches(" at ").to_string() };
        let _ = writeln!(
            md,
            "| {} | {} | {place} | {:.3} ± {:.3} | {:.2} | {} | {} |",
            x.dim,
            x.name,
            x.value,
            x.stderr,
            x.chi2_per_dof,
            published(x),
            verdict(x)
        );
    }
    md
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_bed_maps_to_the_plans_drive_exactly() {
        let plan = Plan::new(true, vec![], vec![], vec![], None);
        for &(n, v) in &[(1.5, 2.0), (6.0, 6.75)] {
            let d = bed(&plan, n, v, 60.0, None).derive().unwrap();
            assert!((d.restitution - 0.9).abs() < 1e-12, "{}", d.restitution);
            assert!((d.wall_speed - v).abs() < 1e-12 && (d.omega - 4.25).abs() < 1e-12);
            assert_eq!(d.discs, (60.0 * n).round() as u64);
        }
    }
}
