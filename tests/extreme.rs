//! The stiff and extreme cases (CI sizes): each runs to its end with every invariant holding, or stops with the
//! error it must give. `granular stress` runs the long versions.

use granular_app::studies::extreme::{Outcome, cases, run_case};
use rayon::prelude::*;

#[test]
fn every_extreme_case_ends_as_it_must() {
    let out = std::env::temp_dir().join(format!("granular-extreme-{}", std::process::id()));
    let outcomes: Vec<Outcome> = cases(false).par_iter().map(|c| run_case(c, &out).unwrap()).collect();
    eprintln!("{}", Outcome::header());
    for o in &outcomes {
        eprintln!("{}", o.row());
    }
    let failed: Vec<String> =
        outcomes.iter().filter(|o| !o.passed).map(|o| format!("{}: {}", o.name, o.failure)).collect();
    assert!(failed.is_empty(), "{}", failed.join("\n"));
    std::fs::remove_dir_all(&out).ok();
}
