//! `granular heated-strip`: the lateral relaxation length ℓ of a `vibrated_box` scene's uniform bed, from a strip
//! heated steadily in its middle — the scale over which lateral heat conduction evens out a column that is hotter
//! than its neighbours (Khain, Meerson & Sasorov, PRE 70, 051310, 2004, make it the length that suppresses the
//! separation in narrow boxes).
//!
//! **The protocol** (fixed before any run of this study). Each replica runs two beds of the scene's point (its e
//! and drive) in a box of width W (312 unless given: uniform at the paper's point, below its W_c = 624), from the
//! same seed: a *control* bed, and a *heated* bed in which, every `every` time units, the velocity of every disc
//! whose centre lies in the strip |x − W/2| < H/2 is multiplied by √F (its kinetic energy by F; the heating
//! power is (F − 1) × the strip's kinetic energy per `every`). After `equilibrate`, both record every `every`
//! (the heated bed just before its kick) the kinetic energy and the disc count of each column bin; T(x) is the
//! bin's kinetic energy per disc (the mean over samples of the energy over the mean count; its standard error by
//! block averaging, [`granular::stats::block_average`], of the linearised series). The response is
//! δT(x) = T_heated(x) − T_control(x), folded about W/2 (the strip is in the middle, so the two sides are
//! replicas of each other), and likewise the column density δn(x).
//!
//! **The length.** ℓ is the decay length of δT away from the strip: a weighted fit of ln δT against the distance
//! d from W/2 over the bins wholly outside the strip, up to the first bin at which δT has fallen below its value
//! at the strip's edge × e^{−2} or below twice its error ([`granular::stats::decay_rate`]; ℓ = 1/rate). A
//! diffusive relaxation (conduction D against a local loss rate Γ₀) gives δT ∝ e^{−d/ℓ} with ℓ = √(D/Γ₀) for
//! d ≪ W/2 − ℓ; the fit's χ² says whether the profile is exponential at all. Each replica gives its own ℓ; the
//! result is their mean ± the standard error across replicas.
//!
//! A kick rebuilds the simulation from its discs' states ([`AnySimulation::build_with`]), the base's clock carried
//! over by [`Base::shift_clock`](granular::boundary::Base::shift_clock), each rebuild seeded anew from
//! the replica's name and the kick's number; the control bed is rebuilt at the same times without the kick, so
//! the two beds differ by the heating alone.

use super::{Print, seed_of};
use granular::config::{Run, Scene};
use granular::driver::{RunError, interrupt, write};
use granular::engine::Halt;
use granular::output::svg::{self, Scale, Series};
use granular::scenarios::VibratedBox;
use granular::scene::AnySimulation;
use granular::stats::decay_rate;
use granular::stats::{Estimate, across, block_average};
use granular::types::ConfigError;
use granular::types::{DiscInit, DiscState};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use std::fmt::Write as _;
use std::path::Path;

/// The runs: box, strip, heating and lengths.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Plan {
    /// Box width W.
    pub width: f64,
    /// Width H of the heated strip, centred at W/2.
    pub strip: f64,
    /// The factor F on the strip's kinetic energy at each kick.
    pub factor: f64,
    /// Independent replicas (each a heated and a control bed).
    pub replicas: usize,
    /// Time before the averages (heating on).
    pub equilibrate: f64,
    /// Averaged time after it.
    pub time: f64,
    /// Interval between kicks, and between samples.
    pub every: f64,
    /// Width of a column bin.
    pub bin: f64,
}

impl Plan {
    /// The full plan (W = 312, H = 32, F = 1.1 every 2 time units, 4 replicas of 3 × 10⁴ after 2000) or the
    /// `--quick` one (W = 156, 2 replicas of 2000 after 500); the options replace the defaults.
    pub fn new(
        quick: bool,
        width: Option<f64>,
        strip: Option<f64>,
        time: Option<f64>,
        replicas: Option<usize>,
    ) -> Plan {
        Plan {
            width: width.unwrap_or(if quick { 156.0 } else { 312.0 }),
            strip: strip.unwrap_or(32.0),
            factor: 1.1,
            replicas: replicas.unwrap_or(if quick { 2 } else { 4 }),
            equilibrate: if quick { 500.0 } else { 2000.0 },
            time: time.unwrap_or(if quick { 2000.0 } else { 30_000.0 }),
            every: 2.0,
            bin: 4.0,
        }
    }

    /// Check the plan, naming the option that is wrong.
    pub fn check(&self) -> Result<(), ConfigError> {
        granular::types::check_positive("--width", self.width)?;
        granular::types::check_range("--strip", self.strip, self.bin, 0.5 * self.width)?;
        granular::types::check_range("--factor", self.factor, 1.0, 10.0)?;
        granular::types::check_range("--time", self.time, 64.0 * self.every, f64::MAX)?;
        if self.replicas < 2 {
            return Err(ConfigError::invalid(
                "--replicas",
                self.replicas,
                "at least 2 (the errors are across replicas)",
            ));
        }
        Ok(())
    }

    /// Column bins: an even number, so that W/2 is a bin edge and the fold pairs whole bins.
    fn bins(&self) -> usize {
        (2 * ((0.5 * self.width / self.bin).round() as usize)).max(2)
    }
}

/// One bed's per-sample series: kinetic energy and disc count of every bin.
#[derive(Clone, Debug, Default, Serialize, Deserialize)]
pub struct Samples {
    energy: Vec<Vec<f64>>,
    count: Vec<Vec<f64>>,
}

/// One bed's profile: T(x) and the column density n(x) (discs per unit width) per bin, with errors.
#[derive(Clone, Debug, Default, Serialize, Deserialize)]
pub struct Profile {
    /// Kinetic energy per disc, per bin.
    pub temperature: Vec<Estimate>,
    /// Discs per unit width, per bin.
    pub density: Vec<Estimate>,
    /// The bed's kinetic energy per disc.
    pub mean_temperature: f64,
}

impl Samples {
    fn profile(&self, plan: &Plan) -> Profile {
        let width = plan.width / plan.bins() as f64;
        let (mut temperature, mut density) = (vec![], vec![]);
        for (e, n) in self.energy.iter().zip(&self.count) {
            let count = granular::stats::mean(n.iter().copied());
            let t = granular::stats::mean(e.iter().copied()) / count;
            let linear: Vec<f64> = e.iter().zip(n).map(|(e, n)| (e - t * n) / count).collect();
            temperature.push(Estimate { mean: t, ..block_average(&linear) });
            let d = block_average(n);
            density.push(Estimate { mean: d.mean / width, stderr: d.stderr / width, ..d });
        }
        let all_e: f64 = self.energy.iter().map(|e| e.iter().sum::<f64>()).sum();
        let all_n: f64 = self.count.iter().map(|n| n.iter().sum::<f64>()).sum();
        Profile { temperature, density, mean_temperature: all_e / all_n }
    }
}

/// Kinetic energy and disc count per column bin, now.
fn sample(sim: &AnySimulation, plan: &Plan, into: &mut Samples) {
    let view = sim.view();
    let origin = view.domain().origin[0];
    let bins = plan.bins();
    let width = plan.width / bins as f64;
    let (mut e, mut n) = (vec![0.0; bins], vec![0.0; bins]);
    for i in 0..view.len() {
        let DiscState { pos: p, vel: v, .. } = view.state_of(i);
        let (_, m) = view.radius_mass(i);
        let b = (((p[0] - origin) / width).floor().max(0.0) as usize).min(bins - 1);
        e[b] += 0.5 * m * (v[0] * v[0] + v[1] * v[1]);
        n[b] += 1.0;
    }
    for b in 0..bins {
        into.energy[b].push(e[b]);
        into.count[b].push(n[b]);
    }
}

/// Advance to absolute simulated time `until` (the simulation's own clock plus `offset`), or say why not.
fn advance(sim: &mut AnySimulation, offset: f64, until: f64) -> Result<(), RunError> {
    if let Some(signal) = interrupt::requested() {
        return Err(RunError::Interrupted {
            signal,
            line: "heated-strip interrupted: finished replicas are kept (rK.json); the same command runs the rest"
                .into(),
        });
    }
    match sim.run(until - offset, u64::MAX) {
        Halt::Time => Ok(()),
        other => Err(RunError::CheckFailed(format!(
            "heated-strip: the run stopped at t = {} ({other:?}): {}",
            offset + sim.view().time(),
            sim.stop_reason().unwrap_or_default()
        ))),
    }
}

/// The scenario in the plan's box with every derived base key written out (so that its clock can be shifted).
fn boxed(reference: &VibratedBox, plan: &Plan) -> Result<VibratedBox, ConfigError> {
    let scenario = VibratedBox { width: plan.width, height: None, cell_size: None, ..reference.clone() };
    let base = scenario.driven_base()?;
    Ok(VibratedBox { base, ..scenario })
}

/// Run one bed of replica `k` (heated or not): its series after equilibration.
fn bed(reference: &VibratedBox, plan: &Plan, k: usize, heated: bool) -> Result<Samples, RunError> {
    let scenario = boxed(reference, plan)?;
    let run = Run { time: Some(plan.time), ..Run::default() };
    let name = format!("r{k}");
    let mut sim = AnySimulation::build(&Scene::from_scenario(seed_of(&name), &scenario, run.clone(), &name)?)?;
    let bins = plan.bins();
    let mut series = Samples { energy: vec![vec![]; bins], count: vec![vec![]; bins] };
    let centre = sim.view().domain().origin[0] + 0.5 * plan.width;
    let scale = if heated { plan.factor.sqrt() } else { 1.0 };
    let kicks = ((plan.equilibrate + plan.time) / plan.every).round() as usize;
    let first = (plan.equilibrate / plan.every).round() as usize;
    let mut offset = 0.0;
    for kick in 1..=kicks {
        let now = kick as f64 * plan.every;
        advance(&mut sim, offset, now)?;
        if kick > first {
            sample(&sim, plan, &mut series);
        }
        let view = sim.view();
        let discs: Vec<DiscInit> = (0..view.len())
            .map(|i| {
                let DiscState { pos, vel, .. } = view.state_of(i);
                let (radius, mass) = view.radius_mass(i);
                let f = if (pos[0] - centre).abs() < 0.5 * plan.strip { scale } else { 1.0 };
                DiscInit { pos, vel: [f * vel[0], f * vel[1]], radius, mass }
            })
            .collect();
        let mut base = scenario.base.clone();
        scenario.base_of(&mut base)?.shift_clock(now);
        let label = format!("{name}/kick{kick}");
        let shifted = VibratedBox { base, ..scenario.clone() };
        let scene = Scene::from_scenario(seed_of(&label), &shifted, run.clone(), &label)?;
        sim = AnySimulation::build_with(&scene, &discs)?;
        offset = now;
    }
    Ok(series)
}

/// One replica's profiles and its response folded about W/2 (index 0: the bin next to W/2).
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Replica {
    /// The heated bed.
    pub heated: Profile,
    /// The control bed.
    pub control: Profile,
    /// δT by distance from W/2.
    pub excess_temperature: Vec<Estimate>,
    /// δn by distance from W/2.
    pub excess_density: Vec<Estimate>,
    /// The decay rate 1/ℓ of δT with its fit error (NaN without enough points).
    pub rate: Estimate,
    /// The fit's χ²/dof.
    pub chi2_per_dof: f64,
}

fn fold(heated: &[Estimate], control: &[Estimate]) -> Vec<Estimate> {
    let bins = heated.len();
    (0..bins / 2)
        .map(|j| {
            let (right, left) = (bins / 2 + j, bins / 2 - 1 - j);
            let mean = 0.5 * ((heated[right].mean - control[right].mean) + (heated[left].mean - control[left].mean));
            let var = [heated[right], heated[left], control[right], control[left]]
                .iter()
                .map(|e| e.stderr.powi(2))
                .sum::<f64>();
            Estimate { mean, stderr: 0.5 * var.sqrt(), tau_int: f64::NAN, samples: heated[right].samples }
        })
        .collect()
}

/// Distances from W/2 of the folded bins' centres.
fn distances(plan: &Plan) -> Vec<f64> {
    let width = plan.width / plan.bins() as f64;
    (0..plan.bins() / 2).map(|j| (j as f64 + 0.5) * width).collect()
}

fn replica(reference: &VibratedBox, plan: &Plan, k: usize) -> Result<Replica, RunError> {
    let beds: Vec<Samples> =
        [true, false].into_par_iter().map(|heated| bed(reference, plan, k, heated)).collect::<Result<_, _>>()?;
    let (heated, control) = (beds[0].profile(plan), beds[1].profile(plan));
    let excess_temperature = fold(&heated.temperature, &control.temperature);
    let excess_density = fold(&heated.density, &control.density);
    let bin = plan.width / plan.bins() as f64;
    let outside = 0.5 * plan.strip + 0.5 * bin;
    let (rate, chi2_per_dof) = decay_rate(&distances(plan), &excess_temperature, outside)
        .unwrap_or((Estimate { mean: f64::NAN, stderr: f64::NAN, ..Default::default() }, f64::NAN));
    Ok(Replica { heated, control, excess_temperature, excess_density, rate, chi2_per_dof })
}

/// The study's result.
#[derive(Clone, Debug)]
pub struct HeatedStrip {
    /// Per replica.
    pub replicas: Vec<Replica>,
    /// ℓ across replicas.
    pub length: Estimate,
    /// δT and δn by distance, across replicas.
    pub excess_temperature: Vec<Estimate>,
    /// δn by distance, across replicas.
    pub excess_density: Vec<Estimate>,
    /// The beds' temperatures across replicas: heated, control.
    pub mean_temperature: [Estimate; 2],
}

/// Run the study (each replica saved as `rK.json` in `out` and reused when the rest of its plan is the same), write its files
/// and return the result.
pub fn heated_strip(reference: &VibratedBox, plan: &Plan, out: &Path, print: Print) -> Result<HeatedStrip, RunError> {
    plan.check()?;
    std::fs::create_dir_all(out).map_err(|source| RunError::Write { path: out.to_path_buf(), source })?;
    print(&format!(
        "heated-strip: W = {}, strip {}σ, kinetic energy × {} every {}, {} replicas of {} after {}",
        plan.width, plan.strip, plan.factor, plan.every, plan.replicas, plan.time, plan.equilibrate
    ));
    let replicas: Vec<Replica> = (0..plan.replicas)
        .into_par_iter()
        .map(|k| {
            let path = out.join(format!("r{k}.json"));
            let saved = std::fs::read(&path).ok().and_then(|b| serde_json::from_slice::<(Plan, Replica)>(&b).ok());
            match saved {
                // A replica does not depend on how many others there are.
                Some((p, r)) if Plan { replicas: plan.replicas, ..p } == *plan => Ok(r),
                _ => {
                    let r = replica(reference, plan, k)?;
                    write(&path, &serde_json::to_vec(&(plan, &r)).expect("a replica serialises"))?;
                    Ok(r)
                }
            }
        })
        .collect::<Result<_, RunError>>()?;
    let over = |f: &dyn Fn(&Replica) -> f64| across(replicas.iter().map(f).filter(|v| v.is_finite()));
    let folded = plan.bins() / 2;
    let result = HeatedStrip {
        length: over(&|r| 1.0 / r.rate.mean),
        excess_temperature: (0..folded).map(|j| over(&|r| r.excess_temperature[j].mean)).collect(),
        excess_density: (0..folded).map(|j| over(&|r| r.excess_density[j].mean)).collect(),
        mean_temperature: [over(&|r| r.heated.mean_temperature), over(&|r| r.control.mean_temperature)],
        replicas,
    };
    write_files(&result, reference, plan, out)?;
    print(&format!("ℓ = {}σ (in {})", pm(&result.length), out.join("heated_strip.md").display()));
    Ok(result)
}

fn pm(e: &Estimate) -> String {
    format!("{:.3} ± {:.3}", e.mean, e.stderr)
}

/// heated_strip.csv (by distance from W/2), heated_strip_replicas.csv, heated_strip.svg and heated_strip.md.
fn write_files(r: &HeatedStrip, reference: &VibratedBox, plan: &Plan, out: &Path) -> Result<(), RunError> {
    let d = distances(plan);
    let mut csv = String::from(
        "distance,excess_temperature,excess_temperature_stderr,excess_density,excess_density_stderr,\
         control_temperature,control_density\n",
    );
    let control = |j: usize, f: fn(&Profile) -> &Vec<Estimate>| {
        granular::stats::mean(r.replicas.iter().map(|x| f(&x.control)[plan.bins() / 2 + j].mean))
    };
    for (j, x) in d.iter().enumerate() {
        let (t, n) = (r.excess_temperature[j], r.excess_density[j]);
        let _ = writeln!(
            csv,
            "{x},{},{},{},{},{},{}",
            t.mean,
            t.stderr,
            n.mean,
            n.stderr,
            control(j, |p| &p.temperature),
            control(j, |p| &p.density)
        );
    }
    write(&out.join("heated_strip.csv"), csv.as_bytes())?;
    let mut csv = String::from(
        "replica,decay_rate,decay_rate_stderr,points,chi2_per_dof,length,heated_temperature,control_temperature\n",
    );
    for (k, x) in r.replicas.iter().enumerate() {
        let _ = writeln!(
            csv,
            "{k},{},{},{},{},{},{},{}",
            x.rate.mean,
            x.rate.stderr,
            x.rate.samples,
            x.chi2_per_dof,
            1.0 / x.rate.mean,
            x.heated.mean_temperature,
            x.control.mean_temperature
        );
    }
    write(&out.join("heated_strip_replicas.csv"), csv.as_bytes())?;
    let keep: Vec<usize> = (0..d.len()).filter(|&j| r.excess_temperature[j].mean > 0.0).collect();
    let pick =
        |f: &dyn Fn(&Estimate) -> f64| -> Vec<f64> { keep.iter().map(|&j| f(&r.excess_temperature[j])).collect() };
    let (x, y, e) = (keep.iter().map(|&j| d[j]).collect::<Vec<_>>(), pick(&|v| v.mean), pick(&|v| v.stderr));
    let fit: Vec<f64> = {
        let j0 = d.iter().position(|&x| x >= 0.5 * plan.strip).unwrap_or(0);
        let at = r.excess_temperature[j0].mean;
        x.iter().map(|&x| at * (-(x - d[j0]) / r.length.mean).exp()).collect()
    };
    let plot = svg::line_plot(
        &format!("Heated strip: δT against the distance from the strip's centre (ℓ = {:.1}σ)", r.length.mean),
        "distance from W/2 (σ)",
        "δT = T_heated − T_control",
        &[Series::with_err("δT, across replicas", &x, &y, &e), Series::new("e^(−d/ℓ) from the strip's edge", &x, &fit)],
        Scale::Linear,
        Scale::Log,
    );
    write(&out.join("heated_strip.svg"), plot.as_bytes())?;
    write(&out.join("heated_strip.md"), report(r, reference, plan).as_bytes())
}

fn report(r: &HeatedStrip, reference: &VibratedBox, plan: &Plan) -> String {
    let mut s = format!(
        "# A heated strip in the uniform bed: the lateral relaxation length\n\nThe bed of Nσ = {}, ε = {} ({:?} reading) in a box \
         of W = {}, {} replicas, each a heated and a control bed of {} time units after {}: every {} time units the discs \
         within {}σ of x = W/2 have their kinetic energy multiplied by {} (`granular heated-strip`; the protocol is in its \
         documentation). Bed temperature (kinetic energy per disc): heated {}, control {}.\n\n",
        reference.n_sigma,
        reference.epsilon,
        reference.wall_velocity,
        plan.width,
        plan.replicas,
        plan.time,
        plan.equilibrate,
        plan.every,
        0.5 * plan.strip,
        plan.factor,
        pm(&r.mean_temperature[0]),
        pm(&r.mean_temperature[1]),
    );
    let _ = writeln!(s, "| replica | 1/ℓ (fit) | points | χ²/dof | ℓ (σ) |\n|---|---|---|---|---|");
    for (k, x) in r.replicas.iter().enumerate() {
        let _ = writeln!(
            s,
            "| {k} | {:.5} ± {:.5} | {} | {:.2} | {:.2} |",
            x.rate.mean,
            x.rate.stderr,
            x.rate.samples,
            x.chi2_per_dof,
            1.0 / x.rate.mean
        );
    }
    let d = distances(plan);
    let t: Vec<f64> = r.excess_temperature.iter().map(|e| e.mean).collect();
    let last = d.len() - 1;
    let _ = writeln!(
        s,
        "\n**ℓ = {}σ** across replicas. δT changes sign at d = {} (W/2 = {}); next to the side walls (d = {:.1}) δT = {} \
         and δn = {} discs/σ against the control bed's T = {:.3}, n = {:.4}.\n",
        pm(&r.length),
        granular::stats::level_crossing(&d, &t, 0.0, false).map_or("— (it does not)".into(), |x| format!("{x:.1}σ")),
        0.5 * plan.width,
        d[last],
        pm(&r.excess_temperature[last]),
        pm(&r.excess_density[last]),
        granular::stats::mean(r.replicas.iter().map(|x| x.control.temperature[0].mean)),
        granular::stats::mean(r.replicas.iter().map(|x| x.control.density[0].mean)),
    );
    let _ = writeln!(s, "| distance from W/2 (σ) | δT | δn (discs/σ) |\n|---|---|---|");
    for ((x, t), n) in d.iter().zip(&r.excess_temperature).zip(&r.excess_density) {
        let _ = writeln!(s, "| {x:.1} | {} | {:.4} ± {:.4} |", pm(t), n.mean, n.stderr);
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    fn est(mean: f64, stderr: f64) -> Estimate {
        Estimate { mean, stderr, tau_int: f64::NAN, samples: 1 }
    }

    /// A planted response symmetric about W/2 comes back by distance, bin for bin, with the four profiles'
    /// errors combined; the bins are even in number, so that W/2 is a bin edge.
    #[test]
    fn the_fold_pairs_bins_at_equal_distances_from_the_strip() {
        let plan = Plan::new(false, Some(310.0), None, None, None);
        let bins = plan.bins();
        assert_eq!(bins % 2, 0);
        let d = distances(&plan);
        let response = |b: usize| {
            let x = (b as f64 + 0.5) * plan.width / bins as f64;
            3.0 * (-(x - 0.5 * plan.width).abs() / 40.0).exp()
        };
        let control: Vec<Estimate> = (0..bins).map(|b| est(10.0 + 0.01 * b as f64, 0.2)).collect();
        let heated: Vec<Estimate> = (0..bins).map(|b| est(control[b].mean + response(b), 0.2)).collect();
        let folded = fold(&heated, &control);
        assert_eq!(folded.len(), bins / 2);
        for (j, f) in folded.iter().enumerate() {
            let want = 3.0 * (-d[j] / 40.0).exp();
            assert!((f.mean - want).abs() < 1e-12, "bin {j}: {} against {want}", f.mean);
            assert!((f.stderr - 0.2).abs() < 1e-12, "½√(4 × 0.2²) = 0.2");
        }
    }
}
