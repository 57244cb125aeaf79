//! Event handling: pop the earliest event, resolve it (pair, boundary, cell crossing, or a stale prediction), and
//! keep the clock re-based; `run` drives it to a time or an event budget.

use super::watch::{STALL_EVENTS_MIN, STALL_EVENTS_PER_DISC};
use super::{EventKind, EventQueue, FreeFlight, Halt, Next, REBASE_EVENTS_MIN, REBASE_EVENTS_PER_DISC, Simulation};
use crate::kernels::{impact_geometry, resolve_pair_at};
use crate::types::Impact;
use crate::types::math::{DIM, Vector, dot, spin_is_finite, spin_squared, sub};

impl<F: FreeFlight> Simulation<F> {
    /// Process the earliest event, whatever its time. Returns `None` if no disc has a future event.
    pub fn step(&mut self) -> Option<EventKind> {
        let i = self.core.queue.min();
        let t = self.core.queue.time(i);
        if !t.is_finite() {
            return None;
        }
        self.core.now = t;
        if self.core.event_time[i] > t {
            if self.core.lists.is_some() {
                self.touch(i);
                self.leave_shell(i);
                self.core.counters.cell += 1;
                return Some(self.after_event(EventKind::Cell));
            }
            let dir = self.core.crossing[i];
            let (axis, up) = ((dir >> 1) as usize, dir & 1 == 1);
            self.touch(i);
            let shift = self.core.grid.cross(&mut self.core.discs, i, axis, up);
            if shift != 0.0 {
                self.core.discs[i].pos[axis] += shift;
            }
            self.predict_after_crossing(i, axis, up);
            self.core.counters.cell += 1;
            return Some(self.after_event(EventKind::Cell));
        }
        let kind = match self.core.next[i] {
            Next::Pair { partner, stamp } => {
                let j = partner as usize;
                if self.core.discs[j].collisions != stamp {
                    self.touch(i);
                    self.predict(i);
                    self.core.counters.stale += 1;
                    return Some(EventKind::Stale);
                }
                self.collide_pair(i, j);
                self.predict(i);
                self.predict(j);
                self.core.counters.pair += 1;
                EventKind::Pair
            }
            Next::Boundary { recheck: true, .. } => {
                self.touch(i);
                self.predict(i);
                self.core.counters.recheck += 1;
                return Some(EventKind::Stale);
            }
            Next::Boundary { index, recheck: false } => {
                self.collide_boundary(i, index as usize);
                self.predict(i);
                self.core.counters.boundary += 1;
                EventKind::Boundary
            }
            Next::None => unreachable!("a finite event time always has an event"),
        };
        Some(self.after_event(kind))
    }

    /// Disc `i` (its stored state at the current time) has left its shell: a new shell and list where it is
    /// (brought into the primary box along periodic axes), then a prediction from scratch.
    #[inline(never)]
    fn leave_shell(&mut self, i: usize) {
        let Some(lists) = self.core.lists.as_mut() else { return };
        let dom = &self.core.domain;
        let d = &mut self.core.discs;
        for a in 0..DIM {
            if dom.periodic[a] {
                let (lo, l) = (dom.origin[a], dom.length[a]);
                if d[i].pos[a] < lo {
                    d[i].pos[a] += l;
                } else if d[i].pos[a] >= lo + l {
                    d[i].pos[a] -= l;
                }
            }
        }
        lists.recentre(i, d[i].pos);
        lists.rebuild(&mut self.core.grid, d, |d| d.radius, i);
        self.predict(i);
    }

    #[inline(always)]
    pub(super) fn after_event(&mut self, kind: EventKind) -> EventKind {
        self.core.window_events += 1;
        if self.core.window_events >= STALL_EVENTS_PER_DISC * self.len() as u64 + STALL_EVENTS_MIN {
            self.watch_for_collapse();
        }
        self.core.since_rebase += 1;
        if self.core.since_rebase >= REBASE_EVENTS_PER_DISC * self.len() as u64 + REBASE_EVENTS_MIN {
            self.rebase();
        }
        kind
    }

    pub(super) fn collide_pair(&mut self, i: usize, j: usize) {
        // Rough discs have their own, out of line: a smooth disc's collision is the code it was before spins existed.
        if let Some(q) = self.inertia {
            return self.collide_rough_pair(i, j, q);
        }
        self.touch(i);
        self.touch(j);
        let d = &mut self.core.discs;
        let r: Vector = std::array::from_fn(|a| self.core.grid.minimum_image(a, d[i].pos[a] - d[j].pos[a]));
        let (mut vi, mut vj) = (d[i].vel, d[j].vel);
        // n̂, v_n and |r| once: the rule is asked with the v_n the impulse then uses.
        let (n, vn, dist) = impact_geometry(r, sub(vi, vj));
        let since_last = [self.core.now - d[i].last_collision, self.core.now - d[j].last_collision];
        let e = self.rule.restitution(&Impact { normal_speed: vn, since_last, tangential_speed: 0.0 });
        let out = resolve_pair_at(n, vn, dist, [&mut vi, &mut vj], [self.core.mass[i], self.core.mass[j]], e);
        if !(vi.iter().chain(&vj).all(|v| v.is_finite())) && self.fault.is_none() {
            self.fault = Some(format!(
                "the pair collision of discs {i} and {j} at t = {:.9e} gave non-finite velocities {vi:?}, {vj:?} \
                 (restitution {e} from the collision rule)",
                self.core.epoch + self.core.now
            ));
        }
        self.record_pair([i, j], [vi, vj], out.virial, out.dissipated);
    }

    /// Book a pair collision: the new velocities, both collision counters and times, the virial and the loss.
    #[inline(always)]
    pub(super) fn record_pair(&mut self, [i, j]: [usize; 2], [vi, vj]: [Vector; 2], virial: f64, dissipated: f64) {
        let d = &mut self.core.discs;
        d[i].vel = vi;
        d[j].vel = vj;
        d[i].collisions = d[i].collisions.wrapping_add(1);
        d[j].collisions = d[j].collisions.wrapping_add(1);
        d[i].last_collision = self.core.now;
        d[j].last_collision = self.core.now;
        self.core.counters.virial += virial;
        self.core.counters.dissipated += dissipated;
    }

    pub(super) fn collide_boundary(&mut self, i: usize, b: usize) {
        self.touch(i);
        let mut state = self.disc_state(i);
        if !self.core.spin.is_empty() {
            state.omega = self.core.spin[i];
            state.inertia = self.moment_of_inertia(i);
        }
        // The guard looks at any earlier impact (pair or boundary); a pair's guard looks at pair collisions only,
        // so discs resting on a floor still lose their sideways motion in gentle pair collisions.
        let last = self.core.discs[i].last_collision.max(self.core.last_boundary[i]);
        state.guarded = self.core.now - last < self.rule.guard_window();
        let before = state.vel;
        self.boundaries[b].collide(&mut state, self.core.now, &mut self.core.rng);
        if !state.vel.iter().all(|v| v.is_finite()) && self.fault.is_none() {
            self.fault = Some(format!(
                "the impact of disc {i} on boundary[{b}] ({}) at t = {:.9e} gave a non-finite velocity {:?}",
                self.boundaries[b].label(),
                self.time(),
                state.vel
            ));
        }
        let d = &mut self.core.discs;
        d[i].vel = state.vel;
        d[i].collisions = d[i].collisions.wrapping_add(1);
        self.core.last_boundary[i] = self.core.now;
        let m = state.mass;
        let mut de = 0.5 * m * (dot(state.vel, state.vel) - dot(before, before));
        if !self.core.spin.is_empty() {
            let w = &mut self.core.spin[i];
            de += 0.5 * state.inertia * (spin_squared(state.omega) - spin_squared(*w));
            *w = state.omega;
            if !spin_is_finite(state.omega) && self.fault.is_none() {
                self.fault = Some(format!(
                    "the impact of disc {i} on boundary[{b}] ({}) at t = {:.9e} gave a non-finite spin {:?}",
                    self.boundaries[b].label(),
                    self.time(),
                    state.omega
                ));
            }
        }
        self.core.counters.boundary_energy[b] += de;
        self.core.counters.boundary_hits[b] += 1;
        let imp = &mut self.core.counters.boundary_impulse[b];
        for a in 0..DIM {
            imp[a] += m * (state.vel[a] - before[a]);
        }
    }

    /// Move the clock's zero to the current time so local times stay small (full resolution at any t).
    pub(super) fn rebase(&mut self) {
        let dt = self.core.now;
        for d in &mut self.core.discs {
            d.t -= dt;
            d.last_collision -= dt;
        }
        for t in &mut self.core.last_boundary {
            *t -= dt;
        }
        for t in &mut self.core.event_time {
            *t -= dt;
        }
        self.core.window_start -= dt;
        self.core.queue.shift(dt, EventQueue::width_from_rate(dt, self.core.since_rebase));
        for b in &mut self.boundaries {
            b.rebase(dt);
        }
        self.core.epoch += dt;
        self.core.now = 0.0;
        self.core.since_rebase = 0;
    }

    /// Run until absolute time `until` or until `max_events` more events (pair + boundary + cell) have been
    /// processed, whichever comes first. On `Halt::Time` the current time is exactly `until`.
    pub fn run(&mut self, until: f64, max_events: u64) -> Halt {
        let start = self.core.counters.events();
        loop {
            if self.fault.is_some() {
                return Halt::Fault;
            }
            if self.core.collapse.is_some() {
                return Halt::Stalled;
            }
            if self.core.counters.events() - start >= max_events {
                return Halt::Events;
            }
            let first = self.core.queue.min();
            let next = self.core.queue.time(first);
            if self.core.epoch + next > until {
                if until.is_finite() {
                    self.core.now = until - self.core.epoch;
                    return Halt::Time;
                }
                return Halt::Exhausted;
            }
            if self.step().is_none() {
                return Halt::Exhausted;
            }
        }
    }
}
