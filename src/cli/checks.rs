//! The study commands' shared flag checks: each refuses a value with the flag's name, the value and what is
//! allowed.

use granular::driver::RunError;

/// `lateral-eos`'s own values: positive Nσ, at least two replicas (an error across replicas), a positive width.
pub(super) fn check_lateral(n_sigma: &[f64], replicas: Option<usize>, width: Option<f64>) -> Result<(), RunError> {
    use granular::types::check_positive;
    for n in n_sigma {
        check_positive("--n-sigma", *n)?;
    }
    check_replicas(replicas)?;
    if let Some(w) = width {
        check_positive("--width", w)?;
    }
    Ok(())
}

/// `--replicas`, where given: at least 2 (the error bars are across replicas).
pub(super) fn check_replicas(replicas: Option<usize>) -> Result<(), granular::types::ConfigError> {
    match replicas.filter(|&r| r < 2) {
        Some(r) => Err(granular::types::ConfigError::invalid(
            "--replicas",
            r,
            "2 or more (the error bars are across replicas)",
        )),
        None => Ok(()),
    }
}

/// `--restitution`, where given: strictly between 0 and 1.
pub(super) fn check_restitution(restitution: Option<f64>) -> Result<(), granular::types::ConfigError> {
    match restitution.filter(|e| !(*e > 0.0 && *e < 1.0)) {
        Some(e) => Err(granular::types::ConfigError::invalid("--restitution", e, "between 0 and 1, both excluded")),
        None => Ok(()),
    }
}
