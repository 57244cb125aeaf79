//! Studies: the commands made of runs and analysis — the paper's reproduction, base-model comparisons, error
//! against run time, work–precision, sweeps and their collection, benchmarks, snapshot audits. Each runs scenes
//! through the [run driver](granular::driver) and hands the lines it reports to a [`Print`] the caller chooses (the
//! command line prints them); files are written to the output folder.

pub mod audit;
pub mod bench;
pub mod compare;
pub mod compare_rough;
pub mod convergence;
pub mod depth;
pub mod extreme;
pub mod heated_strip;
pub mod hysteresis;
pub mod lateral_eos;
pub mod leidenfrost;
pub mod monolayer;
pub mod phase_diagram;
pub mod quasi2d;
pub mod render;
pub mod reproduce;
pub mod scaling;
pub mod signac;
pub mod sweep;
pub mod theory;
pub mod width;
pub mod work_precision;

/// Where a study's report lines go (one line or block per call, without the final newline).
pub type Print<'a> = &'a mut dyn FnMut(&str);

/// The sphere library's error as the disc library's, for a study that ran spheres: the same variant where both have
/// it (a refused key keeps its key, value and allowed values), the message otherwise.
pub fn from_spheres(e: granular3d::driver::RunError) -> granular::driver::RunError {
    use granular::driver::RunError as R;
    use granular3d::driver::RunError as S;
    match e {
        S::Config(granular3d::types::ConfigError::Invalid { key, value, allowed }) => {
            R::Config(granular::types::ConfigError::invalid(key, value, allowed))
        }
        S::Write { path, source } => R::Write { path, source },
        S::Stalled(m) => R::Stalled(m),
        S::AuditFailed(m) => R::AuditFailed(m),
        S::Interrupted { signal, line } => R::Interrupted { signal, line },
        other => R::CheckFailed(other.to_string()),
    }
}

/// A run of spheres' summary (its summary.json as a value) as the disc library's type: the same keys, but the
/// boundaries' impulses — three components there, and read by no study — are left out.
pub fn disc_summary(mut summary: serde_json::Value) -> Result<granular::driver::Summary, serde_json::Error> {
    summary["impulse_by_boundaries"] = serde_json::json!([]);
    serde_json::from_value(summary)
}

/// A plan's list of values ascending without repeats, or `default` where none was given.
pub fn sorted_or(mut values: Vec<f64>, default: &[f64]) -> Vec<f64> {
    if values.is_empty() {
        values = default.to_vec();
    }
    values.sort_by(f64::total_cmp);
    values.dedup();
    values
}

/// The studies' seeds, in one place: [`seed_of`] for a run named by its folder (every study but the sweep), and
/// [`derive_seed`] for a sweep's (master seed, point, replica). Two functions on purpose: each fixes every
/// trajectory its commands have published, and changing either would move them all.
///
/// A stable seed from a run's folder name, FNV-1a of the path (adding runs never reseeds the others).
pub fn seed_of(path: &str) -> u64 {
    let mut h: u64 = 0xcbf29ce484222325;
    for b in path.bytes() {
        h = (h ^ b as u64).wrapping_mul(0x100000001b3);
    }
    1 + (h >> 34)
}

/// A run's seed: SplitMix64 of the master seed, the point and the replica (independent streams per run, and the
/// same seed for the same run whatever the shard or thread count), kept to 63 bits so that it is a TOML integer.
pub fn derive_seed(master: u64, point: usize, replica: u64) -> u64 {
    let mut z =
        master ^ (point as u64).wrapping_mul(0x9E37_79B9_7F4A_7C15) ^ replica.wrapping_mul(0xD1B5_4A32_D192_ED03);
    z = z.wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    // 63 bits: a TOML integer is signed.
    (z ^ (z >> 31)) >> 1
}

/// The run of a box study: `time` long, averages after `equilibrate`, a sample every `every`, one snapshot at the
/// end, the box observer.
pub fn box_run(time: f64, equilibrate: f64, every: f64) -> granular::config::Run {
    granular::config::Run {
        time: Some(time),
        equilibrate,
        sample_every: Some(every),
        snapshot_every: Some(time),
        observables: vec![granular::config::ObserverSpec::Name("box".into())],
        ..granular::config::Run::default()
    }
}
