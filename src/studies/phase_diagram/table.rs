//! The phase diagram's table: one typed row per point (`phase_diagram.csv`'s columns; the Python module's
//! DataFrame).

use super::PointResult;
use std::fmt::Write as _;

/// One point of `phase_diagram.csv` (its columns, in order; NaN where a replica-mean is undefined).
#[derive(Clone, Debug, serde::Serialize)]
pub struct PhaseRow {
    /// ε.
    pub epsilon: f64,
    /// Nσ.
    pub n_sigma: f64,
    /// e.
    pub restitution: f64,
    /// Replicas read.
    pub replicas: usize,
    /// Mean and standard error of the separated fraction, regions, order parameter and roll count.
    pub separated_fraction: f64,
    #[allow(missing_docs)]
    pub separated_fraction_stderr: f64,
    #[allow(missing_docs)]
    pub regions: f64,
    #[allow(missing_docs)]
    pub regions_stderr: f64,
    #[allow(missing_docs)]
    pub order_parameter: f64,
    #[allow(missing_docs)]
    pub order_parameter_stderr: f64,
    #[allow(missing_docs)]
    pub rolls: f64,
    #[allow(missing_docs)]
    pub rolls_stderr: f64,
    /// Replica-mean χ²/column of the circulation and of the net sideways flux.
    pub circulation_chi2: f64,
    #[allow(missing_docs)]
    pub net_flux_chi2: f64,
    /// separated, convecting or uniform.
    pub phase: &'static str,
}

impl PointResult {
    /// The point's row of the table.
    pub fn row(&self) -> PhaseRow {
        let (f, g, o, k) = (self.separated(), self.regions(), self.order(), self.roll_count());
        PhaseRow {
            epsilon: self.point.epsilon,
            n_sigma: self.point.n_sigma,
            restitution: self.restitution,
            replicas: self.replicas.len(),
            separated_fraction: f.mean,
            separated_fraction_stderr: f.stderr,
            regions: g.mean,
            regions_stderr: g.stderr,
            order_parameter: o.mean,
            order_parameter_stderr: o.stderr,
            rolls: k.mean,
            rolls_stderr: k.stderr,
            circulation_chi2: self.circulation_chi2().mean,
            net_flux_chi2: self.net_flux_chi2().mean,
            phase: self.phase().name(),
        }
    }
}

pub(super) fn table(rows: &[PhaseRow]) -> String {
    let mut s = String::from(
        "epsilon,n_sigma,restitution,replicas,separated_fraction,separated_fraction_stderr,regions,regions_stderr,\
         order_parameter,order_parameter_stderr,rolls,rolls_stderr,circulation_chi2,net_flux_chi2,phase\n",
    );
    for r in rows {
        let _ = writeln!(
            s,
            "{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}",
            r.epsilon,
            r.n_sigma,
            r.restitution,
            r.replicas,
            r.separated_fraction,
            r.separated_fraction_stderr,
            r.regions,
            r.regions_stderr,
            r.order_parameter,
            r.order_parameter_stderr,
            r.rolls,
            r.rolls_stderr,
            r.circulation_chi2,
            r.net_flux_chi2,
            r.phase
        );
    }
    s
}
