//! `granular theory cooling`: the critical box sides of the homogeneous cooling state ([`granular::theory::cooling`])
//! for every restitution × area fraction asked, from the 3 × 3 modes and from the bed's Chebyshev/QZ operator.

use super::super::Print;
use granular::driver::{RunError, write};
use granular::theory::cooling::{collocation_critical_wavenumbers, critical_side, homogeneous_critical_wavenumbers};
use granular::types::check_range;
use std::path::Path;

/// One (α, φ): the critical periodic box sides in σ (NaN: stable at every size), both solvers.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CoolingRow {
    /// Restitution α.
    pub restitution: f64,
    /// Area fraction φ.
    pub area_fraction: f64,
    /// L⊥ = 2π/k⊥, the shear mode's critical side.
    pub l_shear: f64,
    /// L∥ = 2π/k∥, the clustering (longitudinal) mode's critical side.
    pub l_cluster: f64,
    /// L⊥ from the Chebyshev/QZ operator of the bed.
    pub l_shear_collocation: f64,
    /// L∥ from the Chebyshev/QZ operator of the bed.
    pub l_cluster_collocation: f64,
}

/// The header of `cooling.csv`.
pub const COOLING_COLUMNS: &str =
    "restitution,area_fraction,l_shear,l_cluster,l_shear_collocation,l_cluster_collocation";

/// A side for the CSV: empty where the mode is stable at every size.
fn cell(x: f64) -> String {
    if x.is_finite() { format!("{x}") } else { String::new() }
}

/// Every α × φ: check them (α ∈ [0, 1], φ ∈ (0, 0.7]), solve, print a line each and write `out/cooling.csv`.
pub fn cooling_command(
    restitution: &[f64],
    area_fraction: &[f64],
    out: &Path,
    print: Print,
) -> Result<Vec<CoolingRow>, RunError> {
    for &a in restitution {
        check_range("--restitution", a, 0.0, 1.0)?;
    }
    for &f in area_fraction {
        check_range("--area-fraction", f, 1e-9, 0.7)?;
    }
    let mut rows = vec![];
    let mut csv = format!("{COOLING_COLUMNS}\n");
    for &alpha in restitution {
        for &phi in area_fraction {
            let (shear, cluster) = homogeneous_critical_wavenumbers(alpha, phi)?;
            let (c_shear, c_cluster) = collocation_critical_wavenumbers(alpha, phi)?;
            let row = CoolingRow {
                restitution: alpha,
                area_fraction: phi,
                l_shear: critical_side(shear),
                l_cluster: critical_side(cluster),
                l_shear_collocation: critical_side(c_shear),
                l_cluster_collocation: critical_side(c_cluster),
            };
            let ratio = |x: f64| if x.is_finite() { format!("{x:.4}") } else { "—".into() };
            let side = |x: f64| if x.is_finite() { format!("{x:.3}σ") } else { "stable at every size".into() };
            print(&format!(
                "α = {alpha}, φ = {phi}: L⊥ (shear) = {}, L∥ (clustering) = {}, L∥/L⊥ = {}; Chebyshev/QZ: {}, {}",
                side(row.l_shear),
                side(row.l_cluster),
                ratio(row.l_cluster / row.l_shear),
                side(row.l_shear_collocation),
                side(row.l_cluster_collocation)
            ));
            let cells = [row.l_shear, row.l_cluster, row.l_shear_collocation, row.l_cluster_collocation].map(cell);
            csv += &format!("{alpha},{phi},{}\n", cells.join(","));
            rows.push(row);
        }
    }
    std::fs::create_dir_all(out).map_err(|source| RunError::Write { path: out.to_path_buf(), source })?;
    write(&out.join("cooling.csv"), csv.as_bytes())?;
    Ok(rows)
}
