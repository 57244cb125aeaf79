//! Spectra in time of Ñ(x, t): Welch-averaged per column, the raw summed power, and the space–time record.

use super::*;

impl BoxObserver {
    /// Welch spectra of Ñ(x, t) per column over the kept samples ([`crate::stats::spectral::segment_length`] segments):
    /// the power summed over columns with its standard error over segments, and the first [`MAP_BINS`] bins per
    /// column.
    #[allow(clippy::type_complexity)]
    pub(super) fn welch(&self, keep: &[usize]) -> (Vec<f64>, Vec<f64>, Vec<f64>, usize, Vec<Vec<f64>>) {
        let n = keep.len();
        if n < 20 {
            return (vec![], vec![], vec![], 0, vec![]);
        }
        let dt = (self.samples[keep[n - 1]].row.time - self.samples[keep[0]].row.time) / (n - 1) as f64;
        let l = crate::stats::spectral::segment_length(n);
        let mut omega = vec![];
        let mut totals: Vec<Vec<f64>> = vec![];
        let mut map: Vec<Vec<f64>> = vec![];
        for j in 0..self.bins {
            let series: Vec<f64> = keep.iter().map(|&k| self.spacetime[k][j] as f64).collect();
            let w = crate::stats::spectral::welch(&series, dt, l);
            if totals.is_empty() {
                totals = vec![vec![0.0; w.omega.len()]; w.segments.len()];
                map = vec![vec![0.0; self.bins]; w.omega.len().min(MAP_BINS)];
                omega = w.omega.clone();
            }
            for (t, seg) in totals.iter_mut().zip(&w.segments) {
                for (a, b) in t.iter_mut().zip(seg) {
                    *a += b;
                }
            }
            let mean = w.mean();
            for (row, m) in map.iter_mut().zip(&mean) {
                row[j] = *m;
            }
        }
        let (power, stderr): (Vec<f64>, Vec<f64>) = (0..omega.len())
            .map(|k| {
                let e = crate::stats::independent(&totals.iter().map(|t| t[k]).collect::<Vec<_>>());
                (e.mean, e.stderr)
            })
            .unzip();
        (omega, power, stderr, totals.len(), map)
    }

    /// Power spectrum in time of Ñ at each column (mean removed), summed over columns; the dominant non-zero
    /// radian frequency, and the column where its power peaks.
    pub(super) fn spectrum(&self, keep: &[usize]) -> (Vec<f64>, Vec<f64>, f64, f64) {
        let n = keep.len();
        if n < 8 {
            return (vec![], vec![], f64::NAN, f64::NAN);
        }
        let dt = (self.samples[keep[n - 1]].row.time - self.samples[keep[0]].row.time) / (n - 1) as f64;
        let fft = FftPlanner::<f64>::new().plan_fft_forward(n);
        let half = n / 2;
        let mut total = vec![0.0; half];
        let mut per_column = vec![vec![0.0; half]; self.bins];
        for (j, column) in per_column.iter_mut().enumerate() {
            let series: Vec<f64> = keep.iter().map(|&k| self.spacetime[k][j] as f64).collect();
            let m = series.iter().sum::<f64>() / n as f64;
            let mut buf: Vec<Complex<f64>> = series.iter().map(|v| Complex::new(v - m, 0.0)).collect();
            fft.process(&mut buf);
            for f in 1..half {
                let p = buf[f].norm_sqr() / n as f64;
                total[f] += p;
                column[f] = p;
            }
        }
        let best = (1..half).max_by(|&a, &b| total[a].total_cmp(&total[b])).unwrap_or(1);
        let column = (0..self.bins).max_by(|&a, &b| per_column[a][best].total_cmp(&per_column[b][best])).unwrap_or(0);
        let omega = |f: usize| std::f64::consts::TAU * f as f64 / (n as f64 * dt);
        ((0..half).map(omega).collect(), total, omega(best), (column as f64 + 0.5) * self.width / self.bins as f64)
    }

    /// The space–time record Ñ(x, t) as CSV, at most `rows` rows (evenly thinned).
    pub fn spacetime_csv(&self, rows: usize) -> String {
        let step = self.samples.len().div_ceil(rows.max(1)).max(1);
        let mut s = String::from("time");
        for j in 0..self.bins {
            let _ = write!(s, ",x{:.1}", (j as f64 + 0.5) * self.width / self.bins as f64);
        }
        s.push('\n');
        for k in (0..self.samples.len()).step_by(step) {
            let _ = write!(s, "{}", self.samples[k].row.time);
            for v in &self.spacetime[k] {
                let _ = write!(s, ",{v:.4}");
            }
            s.push('\n');
        }
        s
    }
}
