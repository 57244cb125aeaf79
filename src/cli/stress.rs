//! `granular stress`: the stiff and extreme cases at full length (or the CI sizes with `--quick`), a table and JSON.

use crate::studies::extreme::{Outcome, cases, run_case};
use granular::driver::{RunError, write};
use rayon::prelude::*;
use std::path::Path;

/// Run the cases whose name contains `filter`, in parallel, into `out`; print each outcome and write them to
/// `json`. Fails if any case does not end as it must. Interrupted, the same command continues the cases.
pub fn stress(quick: bool, filter: Option<&str>, json: Option<&Path>, out: &Path) -> Result<(), RunError> {
    let selected: Vec<_> = cases(!quick).into_iter().filter(|c| filter.is_none_or(|f| c.name.contains(f))).collect();
    eprintln!("{} case(s), {} version, runs in {}", selected.len(), if quick { "CI" } else { "long" }, out.display());
    let outcomes: Vec<Result<Outcome, RunError>> = selected
        .par_iter()
        .map(|c| {
            let o = run_case(c, out)?;
            eprintln!("  {} {} ({:.1} s)", if o.passed { "ok    " } else { "FAILED" }, o.name, o.wall_seconds);
            Ok(o)
        })
        .collect();
    let outcomes = outcomes.into_iter().collect::<Result<Vec<_>, _>>()?;
    println!("{}", Outcome::header());
    for o in &outcomes {
        println!("{}", o.row());
    }
    if let Some(path) = json {
        write(path, serde_json::to_string_pretty(&outcomes).expect("outcomes serialise").as_bytes())?;
    }
    let failed = outcomes.iter().filter(|o| !o.passed).count();
    if failed > 0 {
        return Err(RunError::CheckFailed(format!("{failed} extreme case(s) did not end as they must")));
    }
    Ok(())
}
