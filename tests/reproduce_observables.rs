//! The reproduction's observables on data with known answers: planted dense regions, the interface, the net
//! horizontal flux of an equilibrium box (synthetic and simulated), a planted drift, and the hard-disc g(r) of
//! the `pair_distribution` observer against the Kolafa–Rottner contact value.

use granular::observe::bed::{BoxObserver, MIN_REGION_BINS, SMOOTH_BINS};
use granular::theory::kolafa_rottner;
use granular::types::SimRng;
use rand::{RngExt, SeedableRng};
use std::path::Path;
use std::process::Command;

/// The synthetic data's draws, from the crate's seeded generator.
struct Draws(SimRng);
impl Draws {
    fn new(seed: u64) -> Draws {
        Draws(SimRng::seed_from_u64(seed))
    }
    /// Uniform in (0, 1).
    fn uniform(&mut self) -> f64 {
        (self.0.random::<f64>() * (1u64 << 53) as f64 + 0.5) / (1u64 << 53) as f64
    }
    fn normal(&mut self) -> f64 {
        (-2.0 * self.uniform().ln()).sqrt() * (std::f64::consts::TAU * self.uniform()).cos()
    }
}

/// `n` discs with x drawn from a density ∝ 1 + Ñ(x) (piecewise constant over `profile`'s columns), barometric
/// heights, Gaussian velocities of unit variance plus `drift` in x below y = 4.
fn bed(rng: &mut Draws, width: f64, n: usize, profile: &[f64], drift: f64) -> Vec<([f64; 2], [f64; 2])> {
    let weights: Vec<f64> = profile.iter().map(|v| 1.0 + v).collect();
    let total: f64 = weights.iter().sum();
    let bw = width / profile.len() as f64;
    (0..n)
        .map(|_| {
            let mut u = rng.uniform() * total;
            let mut j = 0;
            while u > weights[j] && j + 1 < weights.len() {
                u -= weights[j];
                j += 1;
            }
            let x = (j as f64 + rng.uniform()) * bw;
            let y = -rng.uniform().ln() * 5.0;
            let vx = rng.normal() + if y < 4.0 { drift } else { 0.0 };
            ([x, y], [vx, rng.normal()])
        })
        .collect()
}

/// Ñ = +1 on the planted columns, and the level elsewhere that conserves mass.
fn planted(bins: usize, regions: &[(usize, usize)]) -> Vec<f64> {
    let dense: usize = regions.iter().map(|(a, b)| b - a).sum();
    let low = -(dense as f64) / (bins - dense) as f64;
    (0..bins).map(|j| if regions.iter().any(|&(a, b)| j >= a && j < b) { 1.0 } else { low }).collect()
}

#[test]
fn two_planted_regions_are_found_with_their_edges() {
    let profile = planted(312, &[(40, 90), (200, 250)]);
    let found = BoxObserver::dense_regions(&profile);
    assert_eq!(found.len(), 2, "{found:?}");
    for ((a, b), (pa, pb)) in found.iter().zip([(40, 90), (200, 250)]) {
        // The ±SMOOTH_BINS boxcar moves the threshold crossing by at most its half-width.
        assert!(a.abs_diff(pa) <= SMOOTH_BINS / 2 && (b + 1).abs_diff(pb) <= SMOOTH_BINS / 2, "{a}–{b} vs {pa}–{pb}");
    }
    // A stretch narrower than the minimum is not a region.
    let narrow = planted(312, &[(100, 100 + MIN_REGION_BINS / 2)]);
    assert!(BoxObserver::dense_regions(&narrow).is_empty());
}

#[test]
fn sampled_beds_count_their_planted_regions_and_uniform_beds_rarely_show_one() {
    let (width, n) = (624.0, 624);
    let mut rng = Draws::new(3);
    let mut two = BoxObserver::new(width, n, 0.0, vec![]);
    let mut uniform = BoxObserver::new(width, n, 0.0, vec![]);
    let profile = planted(312, &[(40, 90), (200, 250)]);
    for k in 0..400 {
        two.record(k as f64, &bed(&mut rng, width, n, &profile, 0.0), 0);
        uniform.record(k as f64, &bed(&mut rng, width, n, &vec![0.0; 312], 0.0), 0);
    }
    let (two, uniform) = (two.report(0.0).summary, uniform.report(0.0).summary);
    assert!(two.separated_fraction.mean == 1.0 && (two.regions.mean - 2.0).abs() < 0.05, "{:?}", two.regions);
    let width = two.region_width.unwrap().mean;
    assert!((width - 100.0).abs() < 10.0, "planted regions are 100σ wide, measured {width}");
    // Poisson columns at N = 1: the smoothed Ñ has s.d. ≈ 0.15, and +0.4 over 20σ is rare.
    assert!(uniform.separated_fraction.mean < 0.1, "uniform bed: {:?}", uniform.separated_fraction);
}

#[test]
fn the_interface_is_the_inner_edge_of_a_region_at_a_wall() {
    let bin = 2.0;
    assert_eq!(BoxObserver::interface_of(&[(0, 49)], 312, bin), 100.0);
    assert_eq!(BoxObserver::interface_of(&[(262, 311)], 312, bin), 524.0);
    // The largest region decides; a region filling the box has no interface.
    assert_eq!(BoxObserver::interface_of(&[(0, 9), (200, 311)], 312, bin), 400.0);
    assert!(BoxObserver::interface_of(&[(0, 311)], 312, bin).is_nan());
    assert!(BoxObserver::interface_of(&[], 312, bin).is_nan());
}

#[test]
fn an_equilibrium_bed_has_zero_net_flux_and_a_planted_drift_is_measured() {
    let (width, n) = (200.0, 400);
    let mut rng = Draws::new(11);
    let (mut still, mut drifting) = (BoxObserver::new(width, n, 0.0, vec![]), BoxObserver::new(width, n, 0.0, vec![]));
    for k in 0..4000 {
        still.record(k as f64, &bed(&mut rng, width, n, &vec![0.0; 100], 0.0), 0);
        drifting.record(k as f64, &bed(&mut rng, width, n, &vec![0.0; 100], 0.3), 0);
    }
    let (still, drifting) = (still.report(0.0), drifting.report(0.0));
    // Per sample, a 2σ column holds Poisson(2 × 2 × p) discs of the band (p = 1 − e^{−4/5} below y = 4, its
    // complement above), each with ⟨v_x²⟩ = 1: Var(Σ v_x / 2) = 2p/2 = p per sample, independent samples.
    let p_low = 1.0 - (-0.8f64).exp();
    let exact = |p: f64| (p / 4000.0).sqrt();
    let expected = 0.3 * (n as f64 / width) * p_low;
    for j in (5..100).step_by(10) {
        for (f, e, p) in [
            (still.flux.flux_low[j], still.flux.flux_low_stderr[j], p_low),
            (still.flux.flux_high[j], still.flux.flux_high_stderr[j], 1.0 - p_low),
        ] {
            // 20 values: some |z| > 4 by chance has p ≈ 1.3 × 10⁻³.
            assert!(f.abs() < 4.0 * exact(p), "column {j}: {f} (exact error {}) in an equilibrium bed", exact(p));
            // The block error (20 blocks: ±16 % by itself) estimates the exact one.
            assert!((e / exact(p) - 1.0).abs() < 0.5, "column {j}: block error {e}, exact {}", exact(p));
        }
        let f = drifting.flux.flux_low[j];
        assert!((f - expected).abs() < 4.0 * exact(p_low), "column {j}: {f}, planted {expected}");
        assert!(f > 10.0 * exact(p_low));
    }
}

fn granular(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_granular")).args(args).output().unwrap()
}

fn columns(path: &Path) -> Vec<Vec<f64>> {
    let text = std::fs::read_to_string(path).unwrap();
    text.lines().skip(1).map(|l| l.split(',').map(|v| v.parse().unwrap()).collect()).collect()
}

#[test]
fn an_elastic_bed_over_a_thermal_base_has_no_net_flux_at_any_height() {
    // ε = 0 is e = 1: an elastic gas over a thermal base in equilibrium, no circulation anywhere.
    let dir = std::env::temp_dir().join(format!("granular-flux-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let scene = dir.join("scene.toml");
    std::fs::write(
        &scene,
        "seed = 4\n[scenario]\ntype = \"vibrated_box\"\nepsilon = 0.0\nwidth = 104.0\n\
         base = { type = \"thermal_base\", temperature = 10.0 }\n[run]\ntime = 10000.0\nequilibrate = 500.0\nsample_every = 2.0\n",
    )
    .unwrap();
    let o = granular(&["run", scene.to_str().unwrap(), "--out", dir.join("out").to_str().unwrap()]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let rows = columns(&dir.join("out/flux.csv"));
    let mut worst: f64 = 0.0;
    for row in &rows {
        for (f, e) in [(row[1], row[2]), (row[3], row[4])] {
            assert!(e > 0.0, "{row:?}");
            worst = worst.max((f / e).abs());
        }
    }
    // 104 values (52 columns, two bands), each error from ≈ 24 blocks: for a Student t with 23 degrees of freedom
    // P(|t| > 5) ≈ 5 × 10⁻⁵, so some value beyond 5 by chance has p ≈ 5 × 10⁻³.
    assert!(worst < 5.0, "largest |flux| / stderr = {worst}");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn hard_disc_g_at_contact_matches_kolafa_rottner() {
    // Z = 1 + 2φ g(σ) in 2D; the first two 0.05σ bins extrapolated to r = σ.
    let dir = std::env::temp_dir().join(format!("granular-gr-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let scene = dir.join("scene.toml");
    let phi = 0.3;
    std::fs::write(
        &scene,
        format!(
            "seed = 2\n[scenario]\ntype = \"equilibrium\"\ncount = 1024\narea_fraction = {phi}\n[run]\ntime = 150.0\n\
             equilibrate = 20.0\nsample_every = 0.5\nobservables = [\"pair_distribution\"]\n"
        ),
    )
    .unwrap();
    let o = granular(&["run", scene.to_str().unwrap(), "--out", dir.join("out").to_str().unwrap()]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let rows = columns(&dir.join("out/pair_distribution.csv"));
    let first = rows.iter().position(|r| r[0] > 1.0).unwrap();
    let (g0, g1) = (rows[first][1], rows[first + 1][1]);
    let contact = 1.5 * g0 - 0.5 * g1;
    let expected = (kolafa_rottner(phi) - 1.0) / (2.0 * phi);
    // Inside the core g = 0; far out g → 1.
    assert!(rows[..first - 1].iter().all(|r| r[1] == 0.0), "pairs closer than σ");
    let tail: Vec<f64> = rows.iter().filter(|r| r[0] > 4.0).map(|r| r[1]).collect();
    let tail_mean = tail.iter().sum::<f64>() / tail.len() as f64;
    assert!((tail_mean - 1.0).abs() < 0.01, "g beyond 4σ averages {tail_mean}");
    // Error of the extrapolated contact value: ≈ 1 % from 260 samples of 1024 discs; the curvature of g over
    // the two bins adds < 1 %.
    assert!((contact / expected - 1.0).abs() < 0.03, "g(σ) = {contact}, Kolafa–Rottner {expected}");
    std::fs::remove_dir_all(&dir).unwrap();
}
