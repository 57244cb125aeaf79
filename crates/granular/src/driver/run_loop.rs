//! The loop over one simulation: the schedule of samples, snapshots and checkpoints, the audits, the signal
//! poll and progress, and the summary at the end.

use super::*;

/// The loop over one simulation.
pub(super) struct Loop<'a, 'p> {
    pub(super) run: &'a Run<'a>,
    pub(super) progress: &'p mut dyn Progress,
    /// The loop's state from a checkpoint.
    pub(super) resume: Option<DriverState>,
}

/// The run loop's own state.
#[derive(Clone, Serialize, Deserialize)]
pub(super) struct DriverState {
    /// The state of the scalars, then of each observer in scene order.
    pub(super) observers: Vec<Vec<u8>>,
    pub(super) next_sample: u64,
    pub(super) next_snap: u64,
    pub(super) next_progress: u64,
    pub(super) next_checkpoint: u64,
    pub(super) initial_energy: f64,
    /// Wall seconds spent before this process (earlier segments of a resumed run).
    pub(super) wall_before: f64,
    /// The audits so far, when the run audits at its samples.
    pub(super) audits: Option<AuditRecord>,
}

/// The scalars and the scene's observers, set up for `sim` (and restored from `saved` states).
fn observers(
    scene: &Scene,
    sim: &dyn crate::engine::SimView,
    saved: Option<&[Vec<u8>]>,
) -> Result<(Scalars, Vec<Box<dyn Observer>>), RunError> {
    let mut scalars = Scalars::default();
    let mut list = scene.run.observers()?;
    for o in &mut list {
        o.setup(sim);
    }
    if let Some(states) = saved {
        let bad = |what: String| ConfigError::invalid("checkpoint", "(observer states)", what);
        if states.len() != list.len() + 1 {
            return Err(bad(format!("{} observer states, found {}", list.len() + 1, states.len())).into());
        }
        scalars.load_state(&states[0]).map_err(|e| bad(e.to_string()))?;
        for (o, s) in list.iter_mut().zip(&states[1..]) {
            o.load_state(s).map_err(|e| bad(e.to_string()))?;
        }
    }
    Ok((scalars, list))
}

impl WithSimulation for Loop<'_, '_> {
    type Output = Result<Outcome, RunError>;

    fn run<F: FreeFlight>(self, mut sim: Simulation<F>) -> Self::Output {
        let Loop { run: this, progress, resume } = self;
        let run = &this.scene.run;
        let t_end = run.time.unwrap_or(f64::INFINITY);
        let max_events = run.events.unwrap_or(u64::MAX);
        // Sampling by time, or by event chunks when only an event budget is known.
        let sample_dt = run.sample_every.or(run.time.map(|t| t / DEFAULT_SAMPLES as f64));
        let chunk = sample_dt.is_none().then(|| (max_events / DEFAULT_SAMPLES).max(1));
        // In event-chunk mode, sample k is due after k chunks.
        let chunk_due = |k: u64| chunk.map_or(u64::MAX, |c| k.saturating_mul(c));
        let (mut scalars, mut observers) = observers(this.scene, &sim, resume.as_ref().map(|s| &s.observers[..]))?;
        let state = match resume {
            Some(s) => s,
            None => fresh_state(&sim, &mut scalars, this.checkpointing.audit_at_samples),
        };
        let DriverState {
            mut next_sample,
            mut next_snap,
            mut next_progress,
            mut next_checkpoint,
            initial_energy,
            wall_before,
            mut audits,
            ..
        } = state;
        let progress_every = t_end.is_finite().then(|| t_end / 10.0);
        let checkpoint_at = |k: u64| this.checkpointing.every.map_or(f64::INFINITY, |c| k as f64 * c);
        let stop_at = this.checkpointing.stop_at.unwrap_or(f64::INFINITY);
        let snap_at = |k: u64| run.snapshot_every.map_or(f64::INFINITY, |s| k as f64 * s);
        let sample_at = |k: u64| sample_dt.map_or(f64::INFINITY, |s| k as f64 * s);
        let started = Instant::now();
        loop {
            if snap_at(next_snap) <= sim.time() {
                this.snapshot(&sim, next_snap)?;
                next_snap += 1;
            }
            let target = sample_at(next_sample)
                .min(snap_at(next_snap))
                .min(checkpoint_at(next_checkpoint))
                .min(stop_at)
                .min(t_end);
            let audit_due = this.checkpointing.audit_every.map_or(u64::MAX, |a| {
                let e = sim.counters().events();
                a - e % a
            });
            let budget = (max_events.min(chunk_due(next_sample)) - sim.counters().events())
                .min(audit_due)
                .min(interrupt::POLL_EVENTS);
            let halt = sim.run(target, budget);
            if this.checkpointing.audit_every.is_some_and(|a| sim.counters().events() % a == 0)
                && let Some(failure) = audit_failure(&sim)
            {
                this.write_series(&scalars)?;
                return Err(RunError::AuditFailed(failure));
            }
            if matches!(halt, Halt::Stalled | Halt::Fault) {
                progress.finish();
                return Err(this.stalled(&sim, &mut scalars, audits.as_ref()));
            }
            let done = sim.time() >= t_end || sim.counters().events() >= max_events || halt == Halt::Exhausted;
            let events = sim.counters().events();
            if sample_at(next_sample) <= sim.time() || chunk_due(next_sample) <= events || done {
                scalars.sample(&sim);
                for o in &mut observers {
                    o.sample(&sim);
                }
                if let Some(a) = audits.as_mut() {
                    a.add(&sim.audit(), sim.time());
                }
                while sample_at(next_sample) <= sim.time() || chunk_due(next_sample) <= events {
                    next_sample += 1;
                }
            }
            progress.tick(sim.time(), t_end);
            if let Some(p) = progress_every.filter(|&p| sim.time() >= next_progress as f64 * p && !done) {
                next_progress = (sim.time() / p) as u64 + 1;
                progress.milestone(sim.time(), t_end, sim.counters().events(), started.elapsed().as_secs_f64());
            }
            if done {
                break;
            }
            let signal = progress.interrupted();
            let stopping = sim.time() >= stop_at || signal.is_some();
            if checkpoint_at(next_checkpoint) <= sim.time() || stopping {
                while checkpoint_at(next_checkpoint) <= sim.time() {
                    next_checkpoint += 1;
                }
                // Samples so far are on disk at every checkpoint, so an interruption loses none of them.
                this.write_series(&scalars)?;
                let mut states = vec![scalars.save_state()];
                states.extend(observers.iter().map(|o| o.save_state()));
                let driver = DriverState {
                    observers: states,
                    next_sample,
                    next_snap,
                    next_progress,
                    next_checkpoint,
                    initial_energy,
                    wall_before: wall_before + started.elapsed().as_secs_f64(),
                    audits,
                };
                this.checkpoint(&sim, driver)?;
                if stopping {
                    progress.finish();
                    let line = this.stop_line(&sim, signal);
                    return match signal {
                        Some(signal) => Err(RunError::Interrupted { signal, line }),
                        None => Ok(Outcome { line, summary: None }),
                    };
                }
            }
        }
        progress.finish();
        let wall = wall_before + started.elapsed().as_secs_f64();
        this.finish(&sim, &scalars, &observers, (initial_energy, wall), audits, next_snap)
    }
}

/// A run's state at its start: the scalars take their first sample now; the observers see theirs at the first
/// sampling time.
fn fresh_state<F: FreeFlight>(sim: &Simulation<F>, scalars: &mut Scalars, audit_at_samples: bool) -> DriverState {
    scalars.sample(sim);
    DriverState {
        observers: vec![],
        next_sample: 1,
        next_snap: 0,
        next_progress: 1,
        next_checkpoint: 1,
        initial_energy: sim.kinetic_energy() + sim.potential_energy(),
        wall_before: 0.0,
        audits: audit_at_samples.then(AuditRecord::default),
    }
}

/// What is wrong with the live state (an overlap or a wall penetration beyond [`OVERLAP_TOLERANCE`], a
/// non-finite value), or `None`.
fn audit_failure<F: FreeFlight>(sim: &Simulation<F>) -> Option<String> {
    let audit = sim.audit();
    let ok = audit.finite && audit.max_overlap <= OVERLAP_TOLERANCE && audit.max_penetration <= OVERLAP_TOLERANCE;
    (!ok).then(|| {
        format!(
            "audit after event {} (t = {:.9e}) failed: largest overlap {:.3e} σ, largest wall penetration {:.3e} σ, {}",
            sim.counters().events(),
            sim.time(),
            audit.max_overlap,
            audit.max_penetration,
            if audit.finite { "all values finite" } else { "non-finite values" }
        )
    })
}

impl Run<'_> {
    /// A stall or fault: the last sample and the audits so far on disk, and the error that says why.
    fn stalled<F: FreeFlight>(
        &self,
        sim: &Simulation<F>,
        scalars: &mut Scalars,
        audits: Option<&AuditRecord>,
    ) -> RunError {
        scalars.sample(sim);
        let written = self.write_series(scalars).and_then(|()| audits.map_or(Ok(()), |a| self.write_audits(a)));
        if let Err(e) = written {
            return e;
        }
        let why = sim.stop_reason().unwrap_or_default();
        RunError::Stalled(format!("{why} (samples up to this point are in {})", self.out.join("samples.csv").display()))
    }

    /// The line of a run that checkpointed and stopped (at `--stop-at`, or on `signal`).
    fn stop_line<F: FreeFlight>(&self, sim: &Simulation<F>, signal: Option<i32>) -> String {
        format!(
            "{} at t = {:.6} after {} events; checkpoint in {} (continue with `granular resume {}`)",
            signal.map_or("stopped".into(), |s| format!("interrupted by {}", interrupt::name(s))),
            sim.time(),
            sim.counters().events(),
            self.out.join(CHECKPOINT_FILE).display(),
            self.out.display()
        )
    }

    /// The end of a run: the last snapshot, samples.csv, the observers' files and summary.json.
    fn finish<F: FreeFlight>(
        &self,
        sim: &Simulation<F>,
        scalars: &Scalars,
        observers: &[Box<dyn Observer>],
        (initial_energy, wall): (f64, f64),
        audits: Option<AuditRecord>,
        next_snap: u64,
    ) -> Result<Outcome, RunError> {
        if self.scene.run.snapshot_every.is_some() {
            self.snapshot(sim, next_snap)?;
        }
        self.write_series(scalars)?;
        let mut summary = summarise(sim, self.scene, self.scene_path, scalars, initial_energy, wall);
        summary.audits = audits;
        for o in observers {
            summary.observables.observers.extend(o.summarise(self.scene.run.equilibrate, sim));
            for (name, text) in o.files(self.scene.run.equilibrate) {
                write(&self.out.join(name), text.as_bytes())?;
            }
        }
        write(&self.out.join("summary.json"), summary.to_json().as_bytes())?;
        let line = format!(
            "{} {}, t = {:.6}, {} events in {:.3} s ({:.3e} events/s); summary in {}",
            sim.len(),
            crate::types::math::PARTICLES,
            sim.time(),
            sim.counters().events(),
            wall,
            sim.counters().events() as f64 / wall.max(1e-12),
            self.out.join("summary.json").display()
        );
        Ok(Outcome { line, summary: Some(summary) })
    }
}

impl Run<'_> {
    /// The audit record of a run that stopped (`audits.json`; a finished run has it in its summary).
    pub(super) fn write_audits(&self, audits: &AuditRecord) -> Result<(), RunError> {
        write(&self.out.join("audits.json"), serde_json::to_string_pretty(audits).expect("serialises").as_bytes())
    }

    /// The series so far (`samples.csv`), written at every checkpoint, stall and end.
    pub(super) fn write_series(&self, scalars: &Scalars) -> Result<(), RunError> {
        write(&self.out.join("samples.csv"), scalars.csv().as_bytes())
    }
}

fn summarise<F: FreeFlight>(
    sim: &Simulation<F>,
    scene: &Scene,
    scene_path: &Path,
    scalars: &Scalars,
    initial_energy: f64,
    wall: f64,
) -> Summary {
    let c = sim.counters();
    let report = scalars.report(scene.run.equilibrate, sim);
    let audit = sim.audit();
    let energy = sim.energy_identity(initial_energy);
    let total = c.events();
    Summary {
        scene: scene_path.display().to_string(),
        seed: scene.seed,
        particles: sim.len(),
        sim_time: sim.time(),
        events: EventTotals { total, pair: c.pair, boundary: c.boundary, cell: c.cell, stale: c.stale },
        wall_seconds: wall,
        events_per_second: total as f64 / wall.max(1e-12),
        collisions_per_second: c.pair as f64 / wall.max(1e-12),
        kinetic_energy: sim.kinetic_energy(),
        potential_energy: sim.potential_energy(),
        temperature: report.temperature.mean,
        temperature_stderr: report.temperature.stderr,
        temperature_tau_int: report.temperature.tau_int,
        compressibility: report.compressibility.map(|z| z.mean),
        max_overlap: audit.max_overlap.max(0.0),
        max_penetration: audit.max_penetration.max(0.0),
        finite: audit.finite,
        bytes_per_particle: sim.bytes_per_disc(),
        energy_balance: EnergyBalance {
            initial: initial_energy,
            final_energy: energy.final_energy,
            injected_by_boundaries: c.boundary_energy.clone(),
            dissipated_in_collisions: c.dissipated,
            residual: energy.residual,
            relative_residual: energy.relative_residual,
        },
        impulse_by_boundaries: c.boundary_impulse.clone(),
        hits_by_boundaries: c.boundary_hits.clone(),
        observables: Observables {
            averaged_from_time: scene.run.equilibrate,
            scalars: report,
            observers: Default::default(),
        },
        audits: None,
    }
}
