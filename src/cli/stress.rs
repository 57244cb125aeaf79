//! `granular stress`: the stiff and extreme cases at full length (or the CI sizes with `--quick`), a table and JSON.

use crate::driver::RunError;
use crate::extreme::{Outcome, cases, run_case};
use crate::output::write_atomic;
use rayon::prelude::*;
use std::path::Path;

/// Run the cases whose name contains `filter`, in parallel; print each outcome and write them to `json`.
/// Fails if any case does not end as it must.
pub fn stress(quick: bool, filter: Option<&str>, json: Option<&Path>) -> Result<(), RunError> {
    let selected: Vec<_> = cases(!quick).into_iter().filter(|c| filter.is_none_or(|f| c.name.contains(f))).collect();
    eprintln!("{} case(s), {} version", selected.len(), if quick { "CI" } else { "long" });
    let outcomes: Vec<Outcome> = selected
        .par_iter()
        .map(|c| {
            let o = run_case(c);
            eprintln!("  {} {} ({:.1} s)", if o.passed { "ok    " } else { "FAILED" }, o.name, o.wall_seconds);
            o
        })
        .collect();
    println!("{}", Outcome::header());
    for o in &outcomes {
        println!("{}", o.row());
    }
    if let Some(path) = json {
        let text = serde_json::to_string_pretty(&outcomes).expect("outcomes serialise");
        write_atomic(path, text.as_bytes()).map_err(|source| RunError::Write { path: path.to_path_buf(), source })?;
    }
    let failed = outcomes.iter().filter(|o| !o.passed).count();
    if failed > 0 {
        return Err(RunError::CheckFailed(format!("{failed} extreme case(s) did not end as they must")));
    }
    Ok(())
}
