//! `granular theory`: the hydrodynamic theory of a scene beside its simulation. `profile` solves the base state
//! of the scene's bed ([`granular::theory::column`]) and, with `--simulate`, runs the scene and compares the two per
//! height; `--grid` does so on the uniform beds Nσ ∈ {1, 2, 4, 8} × ε ∈ {0.1, …, 0.4} and a thermal base at two
//! temperatures, and writes the agreement table.

use super::lateral_eos::at_fixed_drive;
use super::{Print, seed_of};
use granular::boundary::ThermalBase;
use granular::config::{ObserverSpec, Run, Scene};
use granular::driver::{Job, RunError, run_jobs, write};
use granular::observe::bed::BoxReport;
use granular::output::svg::{self, Scale, Series};
use granular::scenarios::VibratedBox;
use granular::stats::weighted_slope;
use granular::theory::column::{Column, Profile, solve};
use granular::theory::stability::{Mode, Top, converged_modes, domain_height, knudsen_mass};
use granular::types::ConfigError;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

mod cooling;
mod kinetic;
mod stability;
mod tables;

pub use kinetic::Headline as KineticHeadline;
pub use tables::{base_layer_table, knudsen_table};

pub use cooling::{COOLING_COLUMNS, CoolingRow, cooling_command};
pub use stability::{MapPoint, Stability, map_command, read_line, stability, stability_command};

/// The equations' source, as `--help` and every file header state it.
pub const SOURCE: &str = "Navier–Stokes hydrodynamics of smooth inelastic discs at the Enskog level: Garzó & Dufty, \
Phys. Rev. E 59, 5895 (1999), d = 2, first Sonine approximation, χ from the Kolafa–Rottner EOS";

/// The scenario's bed as a [`Column`]: its e, Nσ discs per unit width, g = 1, and the law its base model gives
/// for the base table the drive fills.
pub fn column_of(s: &VibratedBox) -> Result<Column, ConfigError> {
    let d = s.derive()?;
    let mut base = s.driven_base()?;
    let law = s.base_of(&mut base)?.law();
    Ok(Column { restitution: d.restitution, discs_per_width: s.n_sigma, gravity: 1.0, base: law, jump: true })
}

/// Height of a disc's centre above the base at contact: the continuum's z = 0 in the simulation's heights.
pub const CONTACT: f64 = 0.5;

/// How long the comparison runs are and how wide their box is.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SimulationPlan {
    /// Box width (a uniform bed: narrower than the paper's 624 so that no region forms).
    pub width: f64,
    /// Run time and the part of it discarded.
    pub time: (f64, f64),
    /// The quick settings (also the kinetic solution's).
    pub quick: bool,
}

impl SimulationPlan {
    /// W = 100, 6000 time units of which 1000 discarded; `quick`: W = 50, 1500 of which 500.
    pub fn new(quick: bool, width: Option<f64>) -> Self {
        let (w, time) = if quick { (50.0, (1500.0, 500.0)) } else { (100.0, (6000.0, 1000.0)) };
        SimulationPlan { width: width.unwrap_or(w), time, quick }
    }
}

/// One height bin of a comparison.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Bin {
    /// Bin centre.
    pub z: f64,
    /// Simulated density and its standard error.
    pub n_sim: (f64, f64),
    /// Simulated temperature and its standard error.
    pub t_sim: (f64, f64),
    /// The theory's density and temperature there.
    pub theory: (f64, f64),
    /// The same equations with the simulation's temperature in the first bin as the base condition (the bulk
    /// hydrodynamics without the base's law).
    pub measured_base: (f64, f64),
    /// The theory's local Knudsen number λ/H there.
    pub knudsen: f64,
    /// Simulated T_xx and T_yy with their standard errors (NaN for a run without `temperature_components.csv`).
    pub components: [(f64, f64); 2],
    /// The kinetic solution's n, T, T_xx and T_yy there (NaN without one).
    pub kinetic: [f64; 4],
}

impl Bin {
    /// Whether the bin is hydrodynamic (λ < H/2 in the theory).
    pub fn hydrodynamic(&self) -> bool {
        granular::theory::column::hydrodynamic(self.knudsen)
    }
}

/// A case compared: the bins with a measured density, and the largest relative deviations in and above the
/// hydrodynamic region.
#[derive(Clone, Debug, PartialEq)]
pub struct Comparison {
    /// Case label (`n_1_eps_0.2`, `thermal_T_10.2`).
    pub label: String,
    /// Nσ, ε and restitution of the case.
    pub n_sigma: f64,
    /// ε of the case.
    pub epsilon: f64,
    /// The bins from z = 1 up, where the simulated density's standard error is below 10%.
    pub bins: Vec<Bin>,
    /// The run's anisotropy T_yy/T − 1 (T_yy = 2T − T_xx over the whole bed): the vertical temperature's excess
    /// over the isotropic one that Navier–Stokes pressure assumes.
    pub anisotropy: f64,
    /// The simulated temperature in the lowest bin (z ≥ 1) with its standard error, and the theory's there (from
    /// the base's own law: no engine input).
    pub base_temperature: ((f64, f64), f64),
    /// The mean height of disc centres above the base over the observer's height range (0–80σ; the mass above
    /// it is not in either), simulated and in the theory.
    pub mean_height: (f64, f64),
    /// The weighted least-squares slope dT/dz over the hydrodynamic bins (λ < H/2): simulated with its standard
    /// error, and the theory's over the same bins and weights (NaN with fewer than 3 such bins).
    pub temperature_slope: ((f64, f64), f64),
    /// The kinetic solution's headline numbers, when it was solved.
    pub kinetic: Option<kinetic::Headline>,
}

impl Comparison {
    /// Largest |theory/simulation − 1| of density and temperature over the bins that are (or are not)
    /// hydrodynamic; NaN when there are none.
    pub fn max_deviation(&self, hydrodynamic: bool) -> (f64, f64) {
        self.deviation(hydrodynamic, |b| b.theory)
    }

    /// [`Comparison::max_deviation`] of the profile solved with the measured base temperature.
    pub fn max_deviation_measured_base(&self, hydrodynamic: bool) -> (f64, f64) {
        self.deviation(hydrodynamic, |b| b.measured_base)
    }

    fn deviation(&self, hydrodynamic: bool, theory: impl Fn(&Bin) -> (f64, f64)) -> (f64, f64) {
        let pick = self.bins.iter().filter(|b| b.hydrodynamic() == hydrodynamic);
        pick.fold((f64::NAN, f64::NAN), |(dn, dt), b| {
            let t = theory(b);
            ((t.0 / b.n_sim.0 - 1.0).abs().max(dn.max(0.0)), (t.1 / b.t_sim.0 - 1.0).abs().max(dt.max(0.0)))
        })
    }

    /// theory/simulation − 1 of the density in the lowest bin, solved with the measured base temperature (signed;
    /// NaN without bins).
    pub fn base_density_excess(&self) -> f64 {
        self.bins.first().map_or(f64::NAN, |b| b.measured_base.0 / b.n_sim.0 - 1.0)
    }

    /// The lowest bin's T_xx (`axis` 0) or T_yy (1) ± s.e., and that component's weighted slope d/dz ± s.e. over
    /// the hydrodynamic bins (NaN with fewer than 3): which component carries the engine's gradient.
    pub fn component(&self, axis: usize) -> ((f64, f64), (f64, f64)) {
        let b: Vec<&Bin> = self.bins.iter().filter(|b| b.hydrodynamic()).collect();
        let (z, (t, e)): (Vec<f64>, (Vec<f64>, Vec<f64>)) = b.iter().map(|b| (b.z, b.components[axis])).unzip();
        let slope = if b.len() < 3 { (f64::NAN, f64::NAN) } else { weighted_slope(&z, &t, &e) };
        (self.bins.first().map_or((f64::NAN, f64::NAN), |b| b.components[axis]), slope)
    }

    /// The height where the hydrodynamic region ends (the first non-hydrodynamic bin), if inside the bins.
    pub fn knudsen_height(&self) -> Option<f64> {
        self.bins.iter().find(|b| !b.hydrodynamic()).map(|b| b.z)
    }
}

/// The theory's profile of a scene, written as `profile.csv` in `out`.
pub fn profile(scenario: &VibratedBox, out: &Path) -> Result<Profile, RunError> {
    let col = column_of(scenario)?;
    let p = solve(&col)?;
    std::fs::create_dir_all(out).map_err(|source| RunError::Write { path: out.to_path_buf(), source })?;
    write(&out.join("profile.csv"), p.csv().as_bytes())?;
    Ok(p)
}

/// The job that simulates `scenario` at the plan's width, writing into `dir` (seeded by `name`).
fn simulation_job(scenario: &VibratedBox, plan: &SimulationPlan, dir: &Path, name: &str) -> Result<Job, RunError> {
    let s = at_fixed_drive(scenario, scenario.n_sigma, plan.width)?;
    let run = Run {
        time: Some(plan.time.0),
        equilibrate: plan.time.1,
        sample_every: Some(1.0),
        observables: vec![ObserverSpec::Name("box".into())],
        ..Run::default()
    };
    Ok(Job {
        scene: Scene::from_scenario(seed_of(name), &s, run, name)?,
        scene_path: PathBuf::from(name),
        marker: serde_json::json!({ "case": name }),
        label: dir.display().to_string(),
        dir: dir.to_path_buf(),
        checkpointing: Default::default(),
    })
}

/// The comparison of a solved profile with a finished run's height profiles in `dir`.
fn compare(
    label: &str,
    scenario: &VibratedBox,
    p: &Profile,
    dir: &Path,
    summary: &granular::driver::Summary,
    kinetic: Option<&granular::theory::enskog::Profile>,
) -> Result<Comparison, RunError> {
    let box_summary =
        summary.box_results().ok_or_else(|| RunError::CheckFailed(format!("{}: no box observer", dir.display())))?;
    let r = BoxReport::read(dir, &box_summary)?;
    let anisotropy = 1.0 - r.summary.horizontal_temperature.mean / summary.temperature;
    let first =
        (0..r.profiles.height.len()).find(|&k| r.profiles.height[k] >= 1.0 && r.profiles.temperature[k].is_finite());
    let measured = first
        .map(|k| r.profiles.temperature[k])
        .ok_or_else(|| RunError::CheckFailed(format!("{}: no temperature above z = 1", dir.display())))?;
    let col = Column {
        base: granular::types::BaseLaw::Thermal { temperature: measured },
        jump: false,
        ..column_of(scenario)?
    };
    let fitted = solve(&col)?;
    let mut bins = vec![];
    for k in 0..r.profiles.height.len() {
        let (z, n, dn, t, dt) = (
            r.profiles.height[k],
            r.profiles.density[k],
            r.profiles.density_stderr[k],
            r.profiles.temperature[k],
            r.profiles.temperature_stderr[k],
        );
        if z < 1.0 || !(n > 0.0 && dn < 0.1 * n && t.is_finite()) {
            continue;
        }
        // Disc centres touch the base 0.5σ above it: the continuum's wall is there.
        if let (Some(theory), Some(measured_base)) =
            (p.at(z - CONTACT), fitted.at(z - r.profiles.height[first.unwrap_or(0)]))
        {
            bins.push(Bin {
                z,
                n_sim: (n, dn),
                t_sim: (t, dt),
                theory,
                measured_base,
                knudsen: p.knudsen(z - CONTACT),
                components: match &r.components {
                    Some(c) => [
                        (c.temperature_xx[k], c.temperature_xx_stderr[k]),
                        (c.temperature_yy[k], c.temperature_yy_stderr[k]),
                    ],
                    None => [(f64::NAN, f64::NAN); 2],
                },
                kinetic: kinetic::at_bin(kinetic, z),
            });
        }
    }
    let (base_temperature, mean_height) = headline(&r, p, first.unwrap_or(0));
    let temperature_slope = slope_over(&bins.iter().filter(|b| b.hydrodynamic()).collect::<Vec<_>>());
    let kinetic = kinetic.map(|k| kinetic::headline(k, &bins, observer_top(&r)));
    Ok(Comparison {
        label: label.into(),
        n_sigma: scenario.n_sigma,
        epsilon: scenario.epsilon,
        bins,
        anisotropy,
        base_temperature,
        mean_height,
        temperature_slope,
        kinetic,
    })
}

/// The lowest bin's simulated temperature (± s.e.) beside the theory's there, and the mean height of the mass
/// inside the observer's height range, simulated and in the theory (both cut at the range's top).
fn headline(r: &BoxReport, p: &Profile, k: usize) -> (((f64, f64), f64), (f64, f64)) {
    let z_first = r.profiles.height[k];
    let base_temperature = (
        (r.profiles.temperature[k], r.profiles.temperature_stderr[k]),
        p.at(z_first - CONTACT).map_or(f64::NAN, |t| t.1),
    );
    let (mut zn, mut nn) = (0.0, 0.0);
    for (z, n) in r.profiles.height.iter().zip(&r.profiles.density) {
        if n.is_finite() {
            zn += z * n;
            nn += n;
        }
    }
    let top = observer_top(r);
    let (mut zt, mut nt) = (0.0, 0.0);
    for j in 1..p.z.len() {
        if p.z[j] + CONTACT > top {
            break;
        }
        let dz = p.z[j] - p.z[j - 1];
        zt += 0.5 * (p.z[j] * p.n[j] + p.z[j - 1] * p.n[j - 1]) * dz;
        nt += 0.5 * (p.n[j] + p.n[j - 1]) * dz;
    }
    (base_temperature, (zn / nn, zt / nt + CONTACT))
}

/// The weighted least-squares slope of T against z over `bins` (weights from the simulation's errors): the
/// simulation's with its standard error, and the theory's under the same weights; NaN below 3 bins.
fn slope_over(bins: &[&Bin]) -> ((f64, f64), f64) {
    (slope_of(bins, |b| b.t_sim.0), slope_of(bins, |b| b.theory.1).0)
}

/// The weighted least-squares slope of `t` against z over `bins`, weighted by the simulation's temperature errors,
/// with its standard error; NaN below 3 bins.
pub(super) fn slope_of(bins: &[&Bin], t: impl Fn(&Bin) -> f64) -> (f64, f64) {
    if bins.len() < 3 {
        return (f64::NAN, f64::NAN);
    }
    let z: Vec<f64> = bins.iter().map(|b| b.z).collect();
    let e: Vec<f64> = bins.iter().map(|b| b.t_sim.1).collect();
    weighted_slope(&z, &bins.iter().map(|b| t(b)).collect::<Vec<_>>(), &e)
}

/// The top of the observer's height range (the upper edge of its last bin; ∞ without two bins).
fn observer_top(r: &BoxReport) -> f64 {
    let h = &r.profiles.height;
    if h.len() > 1 { h[h.len() - 1] + 0.5 * (h[1] - h[0]) } else { f64::INFINITY }
}

/// `comparison.csv` and `profile.svg` of a comparison in `out`.
fn write_comparison(c: &Comparison, p: &Profile, out: &Path) -> Result<(), RunError> {
    let mut csv = String::from(
        "z,n_sim,n_sim_stderr,T_sim,T_sim_stderr,n_theory,T_theory,hydrodynamic,n_theory_measured_base,T_theory_measured_base,knudsen,T_xx_sim,T_xx_sim_stderr,T_yy_sim,T_yy_sim_stderr,n_kinetic,T_kinetic,T_xx_kinetic,T_yy_kinetic\n",
    );
    for b in &c.bins {
        let _ = writeln!(
            csv,
            "{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}",
            b.z,
            b.n_sim.0,
            b.n_sim.1,
            b.t_sim.0,
            b.t_sim.1,
            b.theory.0,
            b.theory.1,
            b.hydrodynamic() as u8,
            b.measured_base.0,
            b.measured_base.1,
            b.knudsen,
            b.components[0].0,
            b.components[0].1,
            b.components[1].0,
            b.components[1].1,
            b.kinetic[0],
            b.kinetic[1],
            b.kinetic[2],
            b.kinetic[3]
        );
    }
    write(&out.join("comparison.csv"), csv.as_bytes())?;
    write(&out.join("profile.svg"), profile_svg(p, Some(c)).as_bytes())
}

/// Density and temperature (over their base values) against height: theory curves, simulation with ±1 s.e.
fn profile_svg(p: &Profile, c: Option<&Comparison>) -> String {
    let top = c.and_then(|c| c.bins.last().map(|b| b.z)).unwrap_or(80.0);
    let k = p.z.partition_point(|&z| z <= top);
    let (z, n, t) = (&p.z[..k], &p.n[..k], &p.t[..k]);
    let z: Vec<f64> = z.iter().map(|z| z + CONTACT).collect();
    let z = &z[..];
    let scale = p.t[0];
    let t_scaled: Vec<f64> = t.iter().map(|t| t / scale).collect();
    let n_scaled: Vec<f64> = n.iter().map(|n| n / p.n[0]).collect();
    let mut series = vec![Series::new("n/n₀, theory", z, &n_scaled), Series::new("T/T₀, theory", z, &t_scaled)];
    let (mut sz, mut sn, mut sne, mut st, mut ste) = (vec![], vec![], vec![], vec![], vec![]);
    if let Some(c) = c {
        for b in &c.bins {
            sz.push(b.z);
            sn.push(b.n_sim.0 / p.n[0]);
            sne.push(b.n_sim.1 / p.n[0]);
            st.push(b.t_sim.0 / scale);
            ste.push(b.t_sim.1 / scale);
        }
        series.push(Series::with_err("n/n₀, simulation", &sz, &sn, &sne));
        series.push(Series::with_err("T/T₀, simulation", &sz, &st, &ste));
    }
    svg::line_plot(
        "Base state: hydrodynamic theory and simulation",
        "height of disc centres (σ)",
        "over the theory's base value",
        &series,
        Scale::Linear,
        Scale::Log,
    )
}

/// The base area fraction ν₀ and scale height h of a least-squares fit ln(πn/4) = ln ν₀ − z/h over the points
/// with 1 ≤ z ≤ `top` (the fit `reproduce`'s criterion 12 makes, with top = 2 T_ref).
pub fn barometric_fit(z: &[f64], n: &[f64], top: f64) -> (f64, f64) {
    let nu: Vec<f64> = n.iter().map(|n| std::f64::consts::FRAC_PI_4 * n).collect();
    granular::stats::exponential_fit(z, &nu, 1.0, top)
}

/// `granular theory profile`: the profile of the scene's bed in `out`, and with `simulate` a run of the scene
/// (`out/run`) and the comparison.
pub fn profile_command(
    scenario: &VibratedBox,
    out: &Path,
    simulate: Option<SimulationPlan>,
    print: Print,
) -> Result<Option<Comparison>, RunError> {
    let p = profile(scenario, out)?;
    print(&format!(
        "theory: T = {:.4} at the base, n = {:.4} (φ = {:.4}); hydrodynamic (λ < H/2) up to z = {:.1}; {} rows in {}",
        p.t[0],
        p.n[0],
        p.phi[0],
        p.z.iter()
            .zip(&p.mean_free_path)
            .zip(&p.scale_height)
            .find(|((_, l), h)| !granular::theory::column::hydrodynamic(**l / **h))
            .map_or(f64::NAN, |((z, _), _)| *z),
        p.z.len(),
        out.join("profile.csv").display()
    ));
    let t_ref = scenario.derive()?.t_ref;
    let shifted: Vec<f64> = p.z.iter().map(|z| z + CONTACT).collect();
    let (nu0, h) = barometric_fit(&shifted, &p.n, 2.0 * t_ref);
    print(&format!(
        "theory's barometric fit over 1 ≤ z ≤ 2 T_ref (disc-centre heights): ν₀ = {nu0:.4}, scale height {h:.2}σ (leading order: ν° = {}, T_ref = {t_ref:.2}σ)",
        scenario.nu0
    ));
    let Some(plan) = simulate else {
        write(&out.join("profile.svg"), profile_svg(&p, None).as_bytes())?;
        return Ok(None);
    };
    let dir = out.join("run");
    let job = simulation_job(scenario, &plan, &dir, "run")?;
    let summary = run_jobs(std::slice::from_ref(&job))?.remove(0);
    let k = kinetic::solve_for(scenario, "run", plan.quick)?;
    write(&out.join("kinetic.csv"), k.csv().as_bytes())?;
    let c = compare("run", scenario, &p, &dir, &summary, Some(&k))?;
    write_comparison(&c, &p, out)?;
    let (zs, ns): (Vec<f64>, Vec<f64>) = c.bins.iter().map(|b| (b.z, b.n_sim.0)).unzip();
    let (nu0, h) = barometric_fit(&zs, &ns, 2.0 * t_ref);
    print(&format!("simulation's barometric fit over the same range: ν₀ = {nu0:.4}, scale height {h:.2}σ"));
    let ((hn, ht), (kn, kt)) = (c.max_deviation(true), c.max_deviation(false));
    print(&format!(
        "largest deviation from the simulation: density {:.1}%, temperature {:.1}% where hydrodynamic; {:.1}%, {:.1}% above (Knudsen layer from z = {})",
        100.0 * hn,
        100.0 * ht,
        100.0 * kn,
        100.0 * kt,
        c.knudsen_height().map_or("—".into(), |z| format!("{z:.1}"))
    ));
    Ok(Some(c))
}

/// The grid's cases: (label, scenario).
fn grid(reference: &VibratedBox) -> Vec<(String, VibratedBox)> {
    let mut cases = vec![];
    for n_sigma in [1.0, 2.0, 4.0, 8.0] {
        for epsilon in [0.1, 0.2, 0.3, 0.4] {
            let s = VibratedBox { n_sigma, epsilon, ..reference.clone() };
            cases.push((format!("n_{n_sigma}_eps_{epsilon}"), s));
        }
    }
    for factor in [1.0, 2.0] {
        let (n_sigma, epsilon) = (1.0, 0.2);
        let t = factor * granular::theory::mapping::reference_temperature(n_sigma, reference.nu0);
        let base = Box::new(ThermalBase { temperature: t, ..ThermalBase::default() });
        let s = VibratedBox { n_sigma, epsilon, base, ..reference.clone() };
        cases.push((format!("thermal_T_{t:.1}"), s));
    }
    cases
}

/// `granular theory profile --grid`: every case of the grid (Nσ ∈ {1, 2, 4, 8} × ε ∈ {0.1, …, 0.4}, thermal bases at T_ref and 2 T_ref) solved, simulated and compared; `agreement.csv` and
/// `agreement.md` in `out`, each case in `out/<label>/`.
pub fn grid_command(
    reference: &VibratedBox,
    plan: SimulationPlan,
    out: &Path,
    print: Print,
) -> Result<Vec<Comparison>, RunError> {
    let cases = grid(reference);
    let mut profiles = vec![];
    let mut jobs = vec![];
    for (label, s) in &cases {
        let dir = out.join(label);
        profiles.push(profile(s, &dir)?);
        jobs.push(simulation_job(s, &plan, &dir.join("run"), &format!("{label}/run"))?);
    }
    print(&format!("{} cases: W = {}, t = {} (first {} discarded)", cases.len(), plan.width, plan.time.0, plan.time.1));
    let summaries = run_jobs(&jobs)?;
    let kinetics = kinetic::solve_all(&cases, plan.quick)?;
    let mut all = vec![];
    for ((((label, s), p), (job, summary)), k) in
        cases.iter().zip(&profiles).zip(jobs.iter().zip(&summaries)).zip(&kinetics)
    {
        write(&out.join(label).join("kinetic.csv"), k.csv().as_bytes())?;
        let c = compare(label, s, p, &job.dir, summary, Some(k))?;
        write_comparison(&c, p, &out.join(label))?;
        all.push(c);
    }
    let mut csv = String::from(
        "case,n_sigma,epsilon,hydrodynamic_bins,density_deviation,temperature_deviation,knudsen_height,knudsen_density_deviation,knudsen_temperature_deviation,measured_base_density_deviation,measured_base_temperature_deviation,anisotropy,measured_base_first_bin_density_excess,base_temperature_sim,base_temperature_sim_stderr,base_temperature_theory,mean_height_sim,mean_height_theory,temperature_slope_sim,temperature_slope_sim_stderr,temperature_slope_theory,base_temperature_xx_sim,base_temperature_xx_sim_stderr,temperature_xx_slope_sim,temperature_xx_slope_sim_stderr,temperature_yy_slope_sim,temperature_yy_slope_sim_stderr,base_temperature_kinetic,base_temperature_kinetic_stderr,mean_height_kinetic,temperature_slope_kinetic\n",
    );
    let mut md = format!("Theory ({SOURCE}) against the simulation, W = {}, t = {}:\n\n", plan.width, plan.time.0);
    md += "| case | Nσ | ε | bins λ < H/2 | max dev. n | max dev. T | Knudsen layer from z | max dev. n above | max dev. T above | measured base T: max dev. n | measured base T: max dev. T | T_yy/T − 1 | measured base T: n excess, lowest bin |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    for c in &all {
        let ((hn, ht), (kn, kt)) = (c.max_deviation(true), c.max_deviation(false));
        let bins = c.bins.iter().filter(|b| b.hydrodynamic()).count();
        let zk = c.knudsen_height().unwrap_or(f64::NAN);
        let (mn, mt) = c.max_deviation_measured_base(true);
        let (an, ex) = (c.anisotropy, c.base_density_excess());
        let (((tb, tb_err), tb_theory), (zs, zt)) = (c.base_temperature, c.mean_height);
        let ((gs, gs_err), gt) = c.temperature_slope;
        let (((xb, xb_err), (xs, xs_err)), (_, (ys, ys_err))) = (c.component(0), c.component(1));
        let (tk, tk_err, zk_mean, gk) = c.kinetic.map_or((f64::NAN, f64::NAN, f64::NAN, f64::NAN), |k| {
            (k.base_temperature.0, k.base_temperature.1, k.mean_height, k.temperature_slope)
        });
        let _ = writeln!(
            csv,
            "{},{},{},{bins},{hn},{ht},{zk},{kn},{kt},{mn},{mt},{an},{ex},{tb},{tb_err},{tb_theory},{zs},{zt},{gs},{gs_err},{gt},{xb},{xb_err},{xs},{xs_err},{ys},{ys_err},{tk},{tk_err},{zk_mean},{gk}",
            c.label, c.n_sigma, c.epsilon
        );
        let _ = writeln!(
            md,
            "| {} | {} | {} | {bins} | {} | {} | {zk:.1} | {} | {} | {} | {} | {:+.3} | {:+.3} |",
            c.label,
            c.n_sigma,
            c.epsilon,
            pct(hn),
            pct(ht),
            pct(kn),
            pct(kt),
            pct(mn),
            pct(mt),
            an,
            ex
        );
    }
    write(&out.join("agreement.csv"), csv.as_bytes())?;
    write(&out.join("agreement.md"), md.as_bytes())?;
    print(&md);
    for (file, (csv, md)) in [("knudsen", knudsen_table(&all)), ("base_layer", base_layer_table(&all))] {
        write(&out.join(format!("{file}.csv")), csv.as_bytes())?;
        write(&out.join(format!("{file}.md")), md.as_bytes())?;
        print(&md);
    }
    Ok(all)
}

/// A relative deviation as a percentage with one decimal ("—" when not finite).
pub(crate) fn pct(x: f64) -> String {
    if x.is_finite() { format!("{:.1}%", 100.0 * x) } else { "—".into() }
}

/// The growth rate above which a converged mode counts as growing in the map: five times the largest drift of a
/// spurious near-neutral mode between 24 and 64 nodes (1.7 × 10⁻⁴, measured on the Nσ = 4, ε = 0.4 bed).
pub const GROWING: f64 = 1e-3;
