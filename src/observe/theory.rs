//! Reference results the observables are compared with (`docs/model.md`).

/// The hard-disc compressibility factor Z = PA/(NT) at area fraction φ: the Kolafa & Rottner fit
/// Z = Σ Cᵢ xⁱ, x = φ/(1 − φ) (Mol. Phys. 104, 3435, 2006).
///
/// ```
/// use granular::observe::theory::kolafa_rottner;
/// assert!((kolafa_rottner(0.3) - 2.06326).abs() < 1e-5);
/// assert!((kolafa_rottner(0.5) - 4.10636).abs() < 1e-5);
/// ```
pub fn kolafa_rottner(phi: f64) -> f64 {
    const C: [(i32, f64); 15] = [
        (0, 1.0),
        (1, 2.0),
        (2, 1.12801775),
        (3, 0.00181895291),
        (4, -0.0526134737),
        (5, 0.0504960168),
        (6, -0.0325537792),
        (7, 0.0134578632),
        (8, 0.00140888182),
        (9, -0.00834273601),
        (10, 0.00694127367),
        (11, -0.00262254723),
        (12, 0.000355746352),
        (22, -5.24672938e-9),
        (57, 5.88054639e-23),
    ];
    let x = phi / (1.0 - phi);
    C.iter().map(|&(i, c)| c * x.powi(i)).sum()
}
