//! The report's plots: each a function of the runs that returns its SVG and CSV, `plots` writes them all.

use super::claims;
use super::{Done, Kind, Reading};
use granular::driver::{RunError, write};
use granular::output::svg::{Scale, Series, heat_map, heat_map_csv, line_plot, power_map, series_csv};
use granular::stats::{Estimate, across};
use granular::theory::mapping::{PAPER_NU0, PAPER_WIDTH, reference_temperature};
use std::path::Path;

/// Replicas' curves mirrored so that the denser side is on the left (c₁ > 0), then mean ± standard error.
fn mirrored(d: &Done, curve: impl Fn(&super::Replica) -> Vec<f64>) -> (Vec<f64>, Vec<f64>) {
    let modes = claims::first_modes(d);
    let curves: Vec<Vec<f64>> = d
        .replicas
        .iter()
        .zip(modes)
        .map(|(r, c1)| {
            let mut v = curve(r);
            if c1 < 0.0 {
                v.reverse();
            }
            v
        })
        .collect();
    let n = curves.first().map_or(0, Vec::len);
    (0..n).map(|k| across(curves.iter().map(|c| c[k]))).map(|e: Estimate| (e.mean, e.stderr)).unzip()
}

fn per_bin(d: &Done, curve: impl Fn(&super::Replica) -> &Vec<f64>) -> (Vec<f64>, Vec<f64>) {
    let n = curve(&d.replicas[0]).len();
    (0..n)
        .map(|k| across(d.replicas.iter().map(|r| curve(r).get(k).copied().unwrap_or(f64::NAN))))
        .map(|e| (e.mean, e.stderr))
        .unzip()
}

/// One plot: its file stem, the SVG and the CSV of its series.
type Plot = (&'static str, String, String);

/// A line plot and its CSV.
fn line_file(name: &'static str, title: &str, xl: &str, yl: &str, series: &[Series], xs: Scale, ys: Scale) -> Plot {
    (name, line_plot(title, xl, yl, series, xs, ys), series_csv(xl, yl, series))
}

/// Every plot of one reading, each `.svg` beside its `.csv`, into `dir` (`out` holds the run folders).
pub(super) fn plots(dir: &Path, out: &Path, r: &Reading) -> Result<(), RunError> {
    std::fs::create_dir_all(dir).map_err(|source| RunError::Write { path: dir.to_path_buf(), source })?;
    let reference = r.case(&Kind::Reference).expect("ran");
    let mut files = profile_plots(r, reference);
    files.extend(homogeneous_plots(r));
    files.extend(distribution_plots(r, reference));
    files.extend(spectrum_and_flux_plots(r, reference));
    files.extend(width_plots(r, reference));
    files.extend(maps(out, r, reference)?);
    for (name, svg, csv) in files {
        write(&dir.join(format!("{name}.svg")), svg.as_bytes())?;
        write(&dir.join(format!("{name}.csv")), csv.as_bytes())?;
    }
    Ok(())
}

/// Ñ(x) at two widths (the paper's Fig. 2), and the order parameter and separated fraction against ε.
fn profile_plots(r: &Reading, reference: &Done) -> Vec<Plot> {
    let mut files = vec![];
    // Ñ(x) for W = 624 and the widest other width, against x/W (the paper's Fig. 2).
    let widths = claims::width_scan(r);
    let other = widths.iter().rev().find(|(w, _)| *w != PAPER_WIDTH).map(|w| w.1);
    let profile = |d: &Done| {
        let (m, e) = mirrored(d, |x| x.report.columns.scaled_density.clone());
        let x: Vec<f64> = d.replicas[0].report.columns.x.iter().map(|x| x / d.case.width).collect();
        (x, m, e)
    };
    let (x0, m0, e0) = profile(reference);
    let second = other.map(profile);
    let n0 = format!("W = {}", reference.case.width);
    let n1 = other.map_or(String::new(), |d| format!("W = {}", d.case.width));
    let mut series = vec![Series::with_err(&n0, &x0, &m0, &e0)];
    if let Some((x, m, e)) = &second {
        series.push(Series::with_err(&n1, x, m, e));
    }
    files.push(line_file(
        "scaled_density",
        "Ñ(x), ε = 0.75 (replicas mirrored: denser side left; band ±1 s.e.)",
        "x / W",
        "Ñ",
        &series,
        Scale::Linear,
        Scale::Linear,
    ));
    // Order parameter and separated fraction against ε.
    let scan = claims::epsilon_scan(r);
    let eps: Vec<f64> = scan.iter().map(|s| s.0).collect();
    let est = |f: &dyn Fn(&super::Replica) -> f64| -> (Vec<f64>, Vec<f64>) {
        scan.iter().map(|(_, d)| across(d.replicas.iter().map(f))).map(|e| (e.mean, e.stderr)).unzip()
    };
    let (om, oe) = est(&|x| x.report.summary.order_parameter.mean);
    let (fm, fe) = est(&|x| x.report.summary.separated_fraction.mean);
    files.push(line_file(
        "order_vs_epsilon",
        "Order parameter and separated fraction against ε (W = 624)",
        "ε",
        "value",
        &[
            Series::with_err("order parameter", &eps, &om, &oe),
            Series::with_err("fraction of samples with a dense region", &eps, &fm, &fe),
        ],
        Scale::Linear,
        Scale::Linear,
    ));
    files
}

/// The uniform bed (ε = 0.2) against the dilute and hydrostatic profiles (row 12).
fn homogeneous_plots(r: &Reading) -> Vec<Plot> {
    let mut files = vec![];
    // The uniform bed against kinetic theory (row 12).
    if let Some(d) = r.case(&Kind::Epsilon(0.2)) {
        let t_ref = reference_temperature(1.0, PAPER_NU0);
        let h = claims::homogeneous(d, t_ref);
        let top = h.z.iter().position(|&z| z > 4.0 * t_ref).unwrap_or(h.z.len());
        let z = &h.z[..top];
        files.push(line_file(
            "homogeneous_profile",
            "Uniform bed (ε = 0.2): area fraction against height",
            "z / σ",
            "area fraction ν",
            &[
                Series::with_err("measured", z, &h.nu.0[..top], &h.nu.1[..top]),
                Series::new("dilute: ν° exp(−gz/T_ref)", z, &h.dilute[..top]),
                Series::new("hydrostatic: n T(z) Z(φ) = weight above", z, &h.hydrostatic[..top]),
            ],
            Scale::Linear,
            Scale::Log,
        ));
        files.push(line_file(
            "homogeneous_temperature",
            "Uniform bed (ε = 0.2): temperature against height",
            "z / σ",
            "T / T_ref",
            &[Series::with_err(
                "measured",
                z,
                &h.temperature.0[..top].iter().map(|t| t / t_ref).collect::<Vec<_>>(),
                &h.temperature.1[..top].iter().map(|t| t / t_ref).collect::<Vec<_>>(),
            )],
            Scale::Linear,
            Scale::Linear,
        ));
    }
    files
}

/// g(r) and f(u) of the dense and dilute regions, with the elastic boxes at their area fractions.
fn distribution_plots(r: &Reading, reference: &Done) -> Vec<Plot> {
    let mut files = vec![];
    // g(r).
    let rr = reference.replicas[0].report.pair.r.clone();
    let (gd, ed) = per_bin(reference, |x| &x.report.pair.g_dense);
    let (gl, el) = per_bin(reference, |x| &x.report.pair.g_dilute);
    let mut gs = vec![Series::with_err("dense", &rr, &gd, &ed), Series::with_err("dilute", &rr, &gl, &el)];
    let labels: Vec<String> = r
        .equilibrium
        .iter()
        .zip(["dense", "dilute"])
        .map(|(e, n)| e.as_ref().map_or(String::new(), |e| format!("elastic, φ = {:.3} ({n})", e.area_fraction)))
        .collect();
    for (e, label) in r.equilibrium.iter().zip(&labels) {
        if let Some(e) = e {
            gs.push(Series::with_err(label, &e.r, &e.g, &e.stderr));
        }
    }
    files.push(line_file(
        "pair_distribution",
        "g(r) within 4σ of the base, 0.05σ bins",
        "r / σ",
        "g(r)",
        &gs,
        Scale::Linear,
        Scale::Linear,
    ));
    // f(u).
    let u = reference.replicas[0].report.velocity.u.clone();
    let (fd, fde) = per_bin(reference, |x| &x.report.velocity.f_dense);
    let (fl, fle) = per_bin(reference, |x| &x.report.velocity.f_dilute);
    let gauss: Vec<f64> = u.iter().map(|u| (-0.5 * u * u).exp() / std::f64::consts::TAU.sqrt()).collect();
    files.push(line_file(
        "velocity_distribution",
        "f(u), u = u_x / √⟨u_x²⟩",
        "u",
        "f(u)",
        &[
            Series::with_err("dense", &u, &fd, &fde),
            Series::with_err("dilute", &u, &fl, &fle),
            Series::new("Gaussian", &u, &gauss),
        ],
        Scale::Linear,
        Scale::Log,
    ));
    files
}

/// The Welch spectrum with its fitted background, and the side-wall flux against Nσ.
fn spectrum_and_flux_plots(r: &Reading, reference: &Done) -> Vec<Plot> {
    let mut files = vec![];
    // The Welch spectrum with its fitted background.
    let spec = claims::spectrum(reference);
    let k0 = 1.min(spec.omega.len());
    let (w, p, pe) = (&spec.omega[k0..], &spec.power[k0..], &spec.stderr[k0..]);
    let background: Vec<f64> =
        spec.peak.map_or(vec![f64::NAN; w.len()], |pk| w.iter().map(|&x| pk.background.at(x)).collect());
    files.push(line_file(
        "spectrum",
        "Welch spectrum of Ñ(x, t) summed over x (band ±1 s.e. over replicas)",
        "radian frequency",
        "power",
        &[Series::with_err("power", w, p, pe), Series::new("fitted red-noise background", w, &background)],
        Scale::Log,
        Scale::Log,
    ));
    // The flux series.
    let fs = claims::flux_series(r);
    let ns: Vec<f64> = fs.iter().map(|f| f.0).collect();
    let est_f = |f: &dyn Fn(f64, &super::Replica) -> f64| -> (Vec<f64>, Vec<f64>) {
        fs.iter().map(|(n, d)| across(d.replicas.iter().map(|x| f(*n, x)))).map(|e| (e.mean, e.stderr)).unzip()
    };
    let (fm, fe) = est_f(&|_, x| x.report.summary.side_wall_flux.map_or(f64::NAN, |e| e.mean));
    let (dm, de) = est_f(&|n, x| n * (x.report.summary.horizontal_temperature.mean / std::f64::consts::TAU).sqrt());
    let (em, ee) = est_f(&|_, x| claims::eos_flux(x));
    files.push(line_file(
        "flux",
        "Side-wall collision rate against Nσ (W = 52, fixed e and drive)",
        "Nσ",
        "collisions per unit time",
        &[
            Series::with_err("measured", &ns, &fm, &fe),
            Series::with_err("dilute theory N√(T_x/2π)", &ns, &dm, &de),
            Series::with_err("hydrostatic + hard-disc EOS", &ns, &em, &ee),
        ],
        Scale::Log,
        Scale::Log,
    ));
    files
}

/// Regions per sample and their width against W, the region count over time, and the interface over time.
fn width_plots(r: &Reading, reference: &Done) -> Vec<Plot> {
    let widths = claims::width_scan(r);
    let mut files = vec![];
    // Regions per sample against W.
    let ws: Vec<f64> = widths.iter().map(|w| w.0).collect();
    let (rm, re): (Vec<f64>, Vec<f64>) = widths
        .iter()
        .map(|(_, d)| across(d.replicas.iter().map(|x| x.report.summary.regions.mean)))
        .map(|e| (e.mean, e.stderr))
        .unzip();
    let (wm, we): (Vec<f64>, Vec<f64>) = widths
        .iter()
        .map(|(_, d)| {
            across(d.replicas.iter().map(|x| x.report.summary.region_width.map_or(f64::NAN, |e| e.mean / 100.0)))
        })
        .map(|e| (e.mean, e.stderr))
        .unzip();
    files.push(line_file(
        "regions_vs_width",
        "Dense regions per sample and their mean width against W (ε = 0.75)",
        "W",
        "value",
        &[
            Series::with_err("regions per sample", &ws, &rm, &re),
            Series::with_err("mean region width / 100σ", &ws, &wm, &we),
        ],
        Scale::Log,
        Scale::Linear,
    ));
    // Dense regions per sample over time, first replica of W = 624 and of the widest box.
    let over_time = |d: &Done| -> (Vec<f64>, Vec<f64>) {
        d.replicas[0].report.series.iter().map(|x| (x.time, x.dense_regions)).unzip()
    };
    let (t0, c0) = over_time(reference);
    let widest = widths.last().map(|w| w.1).filter(|d| d.case.width != PAPER_WIDTH);
    let (t1, c1) = widest.map_or((vec![], vec![]), over_time);
    let widest_name = widest.map_or(String::new(), |d| format!("W = {}", d.case.width));
    let mut counts = vec![Series::new("W = 624", &t0, &c0)];
    if widest.is_some() {
        counts.push(Series::new(&widest_name, &t1, &c1));
    }
    files.push(line_file(
        "regions_over_time",
        "Dense regions per sample, first replica (ε = 0.75)",
        "t",
        "dense regions",
        &counts,
        Scale::Linear,
        Scale::Linear,
    ));
    // The interface of the first replica over time.
    let first = &reference.replicas[0].report;
    let t: Vec<f64> = first.series.iter().map(|x| x.time).collect();
    let xi: Vec<f64> = first.series.iter().map(|x| x.interface).collect();
    files.push(line_file(
        "interface",
        "Interface position, first replica (ε = 0.75, W = 624)",
        "t",
        "x",
        &[Series::new("interface", &t, &xi)],
        Scale::Linear,
        Scale::Linear,
    ));
    files
}

/// Heat maps: Ñ(x, t) of the first replica, and the Welch power over (x, ω) mirrored and averaged.
fn maps(out: &Path, r: &Reading, reference: &Done) -> Result<Vec<Plot>, RunError> {
    let first = &reference.replicas[0].report;
    let mut files = vec![];
    let rows: Vec<Vec<f64>> = {
        let path = out.join(r.reading.name()).join(&reference.case.name).join("r0").join("spacetime.csv");
        let text = std::fs::read_to_string(&path).map_err(|source| RunError::Write { path: path.clone(), source })?;
        let all: Vec<Vec<f64>> =
            text.lines().skip(1).map(|l| l.split(',').skip(1).filter_map(|v| v.parse().ok()).collect()).collect();
        let step = all.len().div_ceil(200).max(1);
        all.iter()
            .step_by(step)
            .map(|r| r.chunks(3).map(|c| c.iter().sum::<f64>() / c.len() as f64).collect())
            .collect()
    };
    let width = reference.case.width;
    let t_range = (0.0, reference.replicas[0].summary.sim_time);
    let map_title = "Ñ(x, t), ε = 0.75, first replica (red dense, blue dilute)";
    files.push((
        "spacetime",
        heat_map(map_title, "x", "t", (0.0, width), t_range, &rows, "Ñ(x, t)"),
        heat_map_csv("x", "t", (0.0, width), t_range, &rows),
    ));
    let bins = first.welch_map.len().min(64);
    let wmap: Vec<Vec<f64>> = (1..bins)
        .map(|k| {
            let (m, _) = mirrored(reference, |x| x.report.welch_map.get(k).cloned().unwrap_or_default());
            m
        })
        .collect();
    let top = first.welch.omega.get(bins.saturating_sub(1)).copied().unwrap_or(1.0);
    let bottom = first.welch.omega.get(1).copied().unwrap_or(0.0);
    files.push((
        "welch_map",
        power_map(
            "Welch power of Ñ over (x, ω), replicas mirrored (the paper's Fig. 5)",
            "x",
            "radian frequency",
            (0.0, width),
            (bottom, top),
            &wmap,
        ),
        heat_map_csv("x", "radian frequency", (0.0, width), (bottom, top), &wmap),
    ));
    Ok(files)
}
