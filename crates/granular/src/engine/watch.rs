//! Watchdogs: the initial-state check, the collapse watch, the geometric audit and the energy identity.

use super::{Audit, BuildError, EnergyIdentity, FreeFlight, Simulation};
use crate::types::DiscState;
use crate::types::math::{Vector, ZERO, dot, norm, spin_is_finite};
use serde::{Deserialize, Serialize};

/// Relative overlap at the start that still counts as touching (roundoff of lattice placement).
const TOUCH_TOLERANCE: f64 = 1e-10;

/// Collapse watch: a window of `STALL_EVENTS_PER_DISC` N + `STALL_EVENTS_MIN` events that spans less than
/// `STALL_RATIO` of the time the same number took at the reference rate is a stall. The reference rate may fall
/// by at most `STALL_REFERENCE_DRIFT` per window, so a collapse cannot become the reference.
pub(super) const STALL_EVENTS_PER_DISC: u64 = 10;
pub(super) const STALL_EVENTS_MIN: u64 = 10_000;
const STALL_RATIO: f64 = 1e-6;
const STALL_REFERENCE_DRIFT: f64 = 1e-2;

/// An inelastic collapse: a window of events in which time all but stopped.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Collapse {
    /// Absolute time at detection.
    pub time: f64,
    /// Events in the window and the simulated time they spanned.
    pub events: u64,
    /// The simulated time the window's events spanned.
    pub span: f64,
    /// The time the same number of events took before (the reference rate).
    pub expected: f64,
    /// Discs that collided within the window (up to 8), and how many did.
    pub discs: Vec<usize>,
    /// How many distinct discs collided within the window.
    pub involved: usize,
}

impl std::fmt::Display for Collapse {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "inelastic collapse at t = {:.9e}: {} events took {:.3e} time units, against {:.3e} at the earlier rate; \
             {} disc(s) keep colliding ({:?}{}). Guard the collision rule with the TC model \
             ([collision] type = \"tc\", t_c = a small time such as 1e-4, inner = {{ your rule }}) or use a \
             velocity-dependent restitution, so that e → 1 for frequent or gentle impacts",
            self.time,
            self.events,
            self.span,
            self.expected,
            self.involved,
            self.discs,
            if self.involved > self.discs.len() { ", …" } else { "" }
        )
    }
}

impl<F: FreeFlight> Simulation<F> {
    /// Total kinetic energy Σ ½ m v² + Σ ½ I ω² (the second sum only for rough discs).
    pub fn kinetic_energy(&self) -> f64 {
        let translation: f64 = (0..self.len())
            .map(|i| {
                let v = self.state_of(i).vel;
                0.5 * self.core.mass[i] * dot(v, v)
            })
            .sum();
        translation + self.rotational_energy()
    }

    /// Total potential energy −Σ m g·r.
    pub fn potential_energy(&self) -> f64 {
        let g = self.flight.gravity();
        if g == ZERO {
            return 0.0;
        }
        (0..self.len())
            .map(|i| {
                let p = self.state_of(i).pos;
                -self.core.mass[i] * dot(g, p)
            })
            .sum()
    }

    pub(super) fn check_initial_state(&self) -> Result<(), BuildError> {
        let mut err = None;
        self.for_each_close_pair(|i, j, distance, contact| {
            // Touching within roundoff is contact, which the engine handles; anything deeper is an overlap.
            if err.is_none() && distance < contact * (1.0 - TOUCH_TOLERANCE) {
                err = Some(BuildError::Overlap { i, j, overlap: contact - distance, distance, contact });
            }
        });
        if let Some(e) = err {
            return Err(e);
        }
        for i in 0..self.len() {
            let pos = self.core.discs[i].pos;
            for b in &self.boundaries {
                let c = b.clearance(pos, self.core.discs[i].radius, 0.0);
                if c < 0.0 {
                    return Err(BuildError::OutsideWall {
                        i,
                        x: pos[0],
                        y: pos[1],
                        #[cfg(feature = "dim3")]
                        z: pos[2],
                        boundary: b.label(),
                        depth: -c,
                    });
                }
            }
        }
        Ok(())
    }

    /// End of a collapse-watch window: compare its span with the reference rate.
    pub(super) fn watch_for_collapse(&mut self) {
        let events = self.core.window_events;
        let span = self.core.now - self.core.window_start;
        let expected = self.core.time_per_event * events as f64;
        if expected.is_finite() && expected > 0.0 && span < STALL_RATIO * expected {
            let start = self.core.window_start;
            let colliding: Vec<usize> = (0..self.len())
                .filter(|&i| self.core.discs[i].last_collision.max(self.core.last_boundary[i]) >= start)
                .collect();
            self.core.collapse = Some(Collapse {
                time: self.time(),
                events,
                span,
                expected,
                discs: colliding.iter().copied().take(8).collect(),
                involved: colliding.len(),
            });
        }
        let measured = span / events as f64;
        self.core.time_per_event = if self.core.time_per_event.is_finite() && self.core.time_per_event > 0.0 {
            measured.max(self.core.time_per_event * STALL_REFERENCE_DRIFT)
        } else {
            measured
        };
        self.core.window_start = self.core.now;
        self.core.window_events = 0;
    }

    /// Visit every pair of discs closer than one cell stencil, once, with their distance and contact distance.
    pub(super) fn for_each_close_pair(&self, mut visit: impl FnMut(usize, usize, f64, f64)) {
        for i in 0..self.len() {
            let pi = self.state_of(i).pos;
            self.core.grid.stencil(self.core.grid.cell_of(i)).for_each(|c, _| {
                self.core.grid.for_each_member(c, &self.core.discs, |j, dj| {
                    if j <= i {
                        return;
                    }
                    let pj = self.state_of(j).pos;
                    let r: Vector = std::array::from_fn(|a| self.core.grid.minimum_image(a, pi[a] - pj[a]));
                    visit(i, j, norm(r), self.core.discs[i].radius + dj.radius);
                });
            });
        }
    }

    /// The energy identity since a start where kinetic + potential energy was `initial`.
    pub fn energy_identity(&self, initial: f64) -> EnergyIdentity {
        let c = &self.core.counters;
        let final_energy = self.kinetic_energy() + self.potential_energy();
        let injected: f64 = c.boundary_energy.iter().fold(0.0, |a, b| a + b);
        let residual = (final_energy - initial) - (injected - c.dissipated);
        let scale = initial.abs().max(final_energy.abs()).max(c.dissipated).max(f64::MIN_POSITIVE);
        EnergyIdentity { final_energy, injected, residual, relative_residual: residual / scale }
    }

    /// Overlaps, penetrations and finiteness of the current state.
    pub fn audit(&self) -> Audit {
        let mut audit = Audit { finite: true, ..Audit::default() };
        self.for_each_close_pair(|_, _, distance, contact| {
            audit.max_overlap = audit.max_overlap.max(contact - distance);
        });
        for i in 0..self.len() {
            let DiscState { pos: p, vel: v, .. } = self.state_of(i);
            audit.finite &= p.iter().chain(&v).all(|x| x.is_finite());
            for b in &self.boundaries {
                audit.max_penetration =
                    audit.max_penetration.max(-b.clearance(p, self.core.discs[i].radius, self.core.now));
            }
        }
        audit.finite &= self.core.spin.iter().all(|&w| spin_is_finite(w));
        audit
    }

    /// The event that produced a non-finite value and stopped the run, if one did.
    pub fn fault(&self) -> Option<&str> {
        self.fault.as_deref()
    }

    /// Why the run stopped early, for an error message: a fault or a collapse.
    pub fn stop_reason(&self) -> Option<String> {
        self.fault.clone().or_else(|| self.core.collapse.as_ref().map(|c| c.to_string()))
    }

    /// The inelastic collapse that stopped the run, if one did.
    pub fn collapse(&self) -> Option<&Collapse> {
        self.core.collapse.as_ref()
    }
}
