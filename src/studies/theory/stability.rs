//! `granular theory stability` and `granular theory map`: the linear stability of a scene's base state, and the
//! neutral curve ε_s(Nσ) beside the simulated transition and the lateral-pressure spinodal.

use super::*;

/// Chebyshev nodes of the stability solves (the convergence check adds half as many again).
const NODES: usize = 40;

/// The leading converged mode at each lateral mode number m = 1..=`modes` (k = mπ/W) of the scene's bed.
pub struct Stability {
    /// The solved base state and the height the linear problem is posed up to.
    pub profile: Profile,
    /// Domain height L, the fraction of the mass below it, and the fraction in the Knudsen layer (λ > H/2).
    pub domain: (f64, f64, f64),
    /// (m, k, the leading modes at that k, largest growth rate first).
    pub rows: Vec<(usize, f64, Vec<Mode>)>,
}

impl Stability {
    /// The largest growth rate over the mode numbers, with its m.
    pub fn fastest(&self) -> Option<(usize, &Mode)> {
        self.rows
            .iter()
            .filter_map(|(m, _, modes)| modes.first().map(|x| (*m, x)))
            .max_by(|a, b| a.1.s.0.total_cmp(&b.1.s.0))
    }
}

/// Linear stability of the scene's bed at k = mπ/W, m = 1..=`modes` (in parallel over m).
pub fn stability(scenario: &VibratedBox, modes: usize) -> Result<Stability, RunError> {
    use rayon::prelude::*;
    let col = column_of(scenario)?;
    let profile = solve(&col)?;
    let length = domain_height(&profile);
    let below = 1.0 - profile.p[profile.z.partition_point(|&z| z < length).min(profile.z.len() - 1)] / profile.p[0];
    let rows = (1..=modes)
        .into_par_iter()
        .map(|m| {
            let k = m as f64 * std::f64::consts::PI / scenario.width;
            converged_modes(&col, &profile, k, NODES, length, Top::Free).map(|modes| (m, k, modes))
        })
        .collect::<Result<Vec<_>, _>>()?;
    let knudsen = knudsen_mass(&profile);
    Ok(Stability { profile, domain: (length, below, knudsen), rows })
}

/// `granular theory stability`: growth.csv (the three leading converged modes per k), eigenfunctions.csv (the
/// fastest mode's N, U, W, Θ on the nodes), growth.svg and eigenfunctions.svg in `out`.
pub fn stability_command(
    scenario: &VibratedBox,
    modes: usize,
    out: &Path,
    print: Print,
) -> Result<Stability, RunError> {
    let st = stability(scenario, modes)?;
    std::fs::create_dir_all(out).map_err(|source| RunError::Write { path: out.to_path_buf(), source })?;
    let mut csv = String::from("m,k,rank,growth_rate,frequency,kind,velocity_share,column_mass_share\n");
    let (mut ks, mut lead) = (vec![], vec![]);
    for (m, k, list) in &st.rows {
        for (rank, mode) in list.iter().take(3).enumerate() {
            let _ = writeln!(
                csv,
                "{m},{k},{rank},{},{},{},{},{}",
                mode.s.0,
                mode.s.1,
                mode.kind(),
                mode.velocity_share,
                mode.column_mass_share
            );
        }
        if let Some(first) = list.first() {
            ks.push(*k);
            lead.push(first.s.0);
        }
    }
    write(&out.join("growth.csv"), csv.as_bytes())?;
    let plot = svg::line_plot(
        "Leading growth rate of the bed's linear modes",
        "k = mπ/W",
        "Re s",
        &[Series::new("leading converged mode", &ks, &lead)],
        Scale::Linear,
        Scale::Linear,
    );
    write(&out.join("growth.svg"), plot.as_bytes())?;
    if let Some((m, mode)) = st.fastest() {
        let mut e = String::from("z,density,u,w,temperature\n");
        for i in 0..mode.z.len() {
            let _ =
                writeln!(e, "{},{},{},{},{}", mode.z[i], mode.density[i], mode.u[i], mode.w[i], mode.temperature[i]);
        }
        write(&out.join("eigenfunctions.csv"), e.as_bytes())?;
        let series = [
            Series::new("N (density)", &mode.z, &mode.density),
            Series::new("U (horizontal velocity)", &mode.z, &mode.u),
            Series::new("W (vertical velocity)", &mode.z, &mode.w),
            Series::new("Θ (temperature)", &mode.z, &mode.temperature),
        ];
        let title = format!("Fastest mode, m = {m}: s = {:.3e} {:+.3e}i ({})", mode.s.0, mode.s.1, mode.kind());
        write(
            &out.join("eigenfunctions.svg"),
            svg::line_plot(&title, "z (σ)", "amplitude", &series, Scale::Linear, Scale::Linear).as_bytes(),
        )?;
        print(&format!(
            "stability of the base state up to L = {:.1}σ ({:.1}% of the mass below it; {:.1}% of the mass lies above the height where λ > H/2): fastest mode m = {m} (k = {:.4}), s = {:.4e} {:+.4e}i, {} — {}",
            st.domain.0,
            100.0 * st.domain.1,
            100.0 * st.domain.2,
            m as f64 * std::f64::consts::PI / scenario.width,
            mode.s.0,
            mode.s.1,
            mode.kind(),
            if mode.s.0 > 0.0 { "UNSTABLE" } else { "stable" }
        ));
    }
    Ok(st)
}

/// The integrated pressure P = ∫p dz of the scene's bed at Nσ' = `n_sigma` at the scene's drive (as
/// `lateral-eos` rescales it), from the base-state profile.
fn column_pressure(reference: &VibratedBox, n_sigma: f64) -> Result<f64, RunError> {
    let s = at_fixed_drive(reference, n_sigma, reference.width)?;
    let p = solve(&column_of(&s)?)?;
    Ok((1..p.z.len()).map(|k| 0.5 * (p.p[k] + p.p[k - 1]) * (p.z[k] - p.z[k - 1])).sum())
}

/// One point of the predicted map.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MapPoint {
    /// Nσ and ε.
    pub n_sigma: f64,
    /// ε.
    pub epsilon: f64,
    /// Largest growth rate over m = 1..=modes at W, and at k = π/(10 W) (W → ∞).
    pub growth: f64,
    /// The growth rate as W → ∞.
    pub growth_wide: f64,
    /// Whether the fastest mode at W is a roll.
    pub convection: bool,
    /// d ln P/d ln N of the base state at fixed drive (centred, N(1 ± 0.05)).
    pub log_slope: f64,
}

/// `granular theory map`: the neutral curves over Nσ × ε at the scene's reading and base: linear instability
/// at W and at k = π/(10W), and the long-wave limit W → ∞, where a lateral mode with columns in vertical
/// balance evolves by ∂_t N ∝ ∂_x²P(N) and grows iff dP/dN < 0 (the base state's lateral-pressure spinodal);
/// map.csv, neutral.csv, map.svg.
pub fn map_command(
    reference: &VibratedBox,
    grid: (&[f64], &[f64]),
    modes: usize,
    overlays: &[(String, Vec<(f64, f64)>)],
    out: &Path,
    print: Print,
) -> Result<Vec<MapPoint>, RunError> {
    let (n_sigma, epsilon) = grid;
    use rayon::prelude::*;
    let cases: Vec<(f64, f64)> = n_sigma.iter().flat_map(|&n| epsilon.iter().map(move |&e| (n, e))).collect();
    let solved: Vec<Result<MapPoint, RunError>> = cases
        .par_iter()
        .map(|&(n, e)| map_point(&VibratedBox { n_sigma: n, epsilon: e, ..reference.clone() }, modes))
        .collect();
    // A point whose base state has no solution (strong dissipation: the dilute μ* approaches κ*) stays in the
    // map as NaN, with the reason printed.
    let mut points = vec![];
    for (&(n, e), r) in cases.iter().zip(solved) {
        points.push(r.unwrap_or_else(|err| {
            print(&format!("Nσ = {n}, ε = {e}: no base state ({err})"));
            MapPoint {
                n_sigma: n,
                epsilon: e,
                growth: f64::NAN,
                growth_wide: f64::NAN,
                convection: false,
                log_slope: f64::NAN,
            }
        }));
    }
    std::fs::create_dir_all(out).map_err(|source| RunError::Write { path: out.to_path_buf(), source })?;
    let mut csv = String::from("n_sigma,epsilon,growth_rate,growth_rate_wide,fastest_is_convection,log_slope\n");
    for p in &points {
        let (n, e, g, w, c, l) = (p.n_sigma, p.epsilon, p.growth, p.growth_wide, p.convection as u8, p.log_slope);
        let _ = writeln!(csv, "{n},{e},{g},{w},{c},{l}");
    }
    write(&out.join("map.csv"), csv.as_bytes())?;
    // Neutral curves: each criterion's onset in ε at every Nσ.
    let first = |n: f64, value: &dyn Fn(&MapPoint) -> f64| onset(&points, n, value);
    let mut lines =
        String::from("n_sigma,epsilon_unstable_w,epsilon_unstable_wide,epsilon_spinodal,status_w,status_spinodal\n");
    let (mut a, mut c) = (vec![], vec![]);
    for &n in n_sigma {
        let (w, wide, spinodal) =
            (first(n, &|p| p.growth - GROWING), first(n, &|p| p.growth_wide - GROWING), first(n, &|p| -p.log_slope));
        let _ = writeln!(lines, "{n},{},{},{},{},{}", w.0, wide.0, spinodal.0, w.1, spinodal.1);
        a.push(w.0);
        c.push(spinodal.0);
        let say = |x: (f64, &str)| match x.1 {
            "below" => format!("at every scanned ε (from {})", x.0),
            "none" => "at no scanned ε".to_string(),
            _ => format!("from ε = {:.3}", x.0),
        };
        print(&format!(
            "Nσ = {n}: a converged mode grows (s > {GROWING:e}) at W = {} {}; the long-wave limit (W → ∞), d ln P/d ln N < 0, holds {}",
            reference.width,
            say(w),
            say(spinodal)
        ));
    }
    write(&out.join("neutral.csv"), lines.as_bytes())?;
    let label = format!("linear instability, W = {}", reference.width);
    let mut series = vec![
        Series::new(&label, n_sigma, &a),
        Series::new("long-wave limit W → ∞: d ln P/d ln N = 0 of the base state", n_sigma, &c),
    ];
    let columns: Vec<(Vec<f64>, Vec<f64>)> = overlays.iter().map(|(_, v)| v.iter().copied().unzip()).collect();
    for ((name, _), (x, y)) in overlays.iter().zip(&columns) {
        series.push(Series::new(name, x, y));
    }
    write(
        &out.join("map.svg"),
        svg::line_plot("Predicted onset (hydrodynamic theory)", "Nσ", "ε", &series, Scale::Linear, Scale::Linear)
            .as_bytes(),
    )?;
    Ok(points)
}

/// One point of the map: the scene's fastest converged mode at its width and at W → ∞ (k = π/10W), and the base
/// state's d ln P/d ln N from N = 0.95 and 1.05 Nσ.
fn map_point(s: &VibratedBox, modes: usize) -> Result<MapPoint, RunError> {
    let st = stability(s, modes)?;
    let col = column_of(s)?;
    let k_wide = std::f64::consts::PI / (10.0 * s.width);
    let wide = converged_modes(&col, &st.profile, k_wide, NODES, st.domain.0, Top::Free)?;
    let n = s.n_sigma;
    let (lo, hi) = (column_pressure(s, 0.95 * n)?, column_pressure(s, 1.05 * n)?);
    let fastest = st.fastest();
    Ok(MapPoint {
        n_sigma: n,
        epsilon: s.epsilon,
        growth: fastest.map_or(f64::NAN, |f| f.1.s.0),
        growth_wide: wide.first().map_or(f64::NAN, |m| m.s.0),
        convection: fastest.is_some_and(|f| f.1.kind() == "convection"),
        log_slope: (hi / lo).ln() / (1.05f64 / 0.95).ln(),
    })
}

/// The first ε (ascending) at Nσ = `n` where `value` > 0, linearly interpolated between the scanned points;
/// "below" when it holds already at the first ε, "none" when at no ε.
fn onset(points: &[MapPoint], n: f64, value: &dyn Fn(&MapPoint) -> f64) -> (f64, &'static str) {
    let row: Vec<&MapPoint> = points.iter().filter(|p| p.n_sigma == n && value(p).is_finite()).collect();
    if row.first().is_some_and(|p| value(p) > 0.0) {
        return (row[0].epsilon, "below");
    }
    row.windows(2).find(|w| value(w[0]) <= 0.0 && value(w[1]) > 0.0).map_or((f64::NAN, "none"), |w| {
        let (a, b) = (value(w[0]), value(w[1]));
        (w[0].epsilon + (w[1].epsilon - w[0].epsilon) * (-a) / (b - a), "crossing")
    })
}

/// The (Nσ, ε) pairs of a CSV whose first two columns are Nσ and ε after a header (`spinodal_line.csv` of
/// `lateral-eos --spinodal`), rows with a non-finite ε skipped.
pub fn read_line(key: &str, path: &Path) -> Result<Vec<(f64, f64)>, RunError> {
    let text = std::fs::read_to_string(path).map_err(|source| ConfigError::Io { path: path.to_path_buf(), source })?;
    let mut rows = vec![];
    for line in text.lines().skip(1) {
        let mut cells = line.split(',').map(|v| v.trim().parse::<f64>());
        match (cells.next(), cells.next()) {
            (Some(Ok(n)), Some(Ok(e))) if e.is_finite() => rows.push((n, e)),
            (Some(Ok(_)), Some(Ok(_))) => {}
            _ => {
                return Err(
                    ConfigError::invalid(key, path.display(), "a CSV with Nσ and ε as its first two columns").into()
                );
            }
        }
    }
    Ok(rows)
}
