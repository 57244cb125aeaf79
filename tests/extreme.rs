//! The stiff and extreme cases (CI sizes): each runs to its end with every invariant holding, or stops with the
//! error it must give. `granular stress` runs the long versions.

use granular::extreme::{Outcome, cases, run_case};
use rayon::prelude::*;

#[test]
fn every_extreme_case_ends_as_it_must() {
    let outcomes: Vec<Outcome> = cases(false).par_iter().map(run_case).collect();
    for o in &outcomes {
        eprintln!(
            "{:<62} {:>6} {:>10} events t = {:<11.4e} {:>7.2} s overlap {:.1e} penetration {:.1e} energy {:+.1e} {} {}",
            o.name,
            if o.passed { "ok" } else { "FAILED" },
            o.events,
            o.sim_time,
            o.wall_seconds,
            o.max_overlap,
            o.max_penetration,
            o.energy_residual,
            o.detail,
            if o.status == "completed" { String::new() } else { format!("[stopped: {}]", o.status) }
        );
    }
    let failed: Vec<String> =
        outcomes.iter().filter(|o| !o.passed).map(|o| format!("{}: {}", o.name, o.failure)).collect();
    assert!(failed.is_empty(), "{}", failed.join("\n"));
}
