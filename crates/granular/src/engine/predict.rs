//! Prediction: a disc's earliest cell crossing (its shell exit with neighbour lists), boundary contact and pair
//! contact, and putting it in the queue.

use super::{Around, FreeFlight, NO_CROSSING, NeighbourLists, Next, Simulation, outward_crossing};
use crate::kernels::{pair_contact_time_before, pair_contact_time_near_before};
use crate::types::Hit;
use crate::types::math::{Vector, dot, sub};

impl<F: FreeFlight> Simulation<F> {
    /// Disc `i`'s next cell crossing: time from now and encoded direction.
    #[inline(always)]
    pub(super) fn next_crossing(&self, i: usize) -> (f64, u8) {
        if let Some(lists) = &self.core.lists {
            return self.shell_crossing(i, lists);
        }
        let g = self.flight.gravity();
        let d = &self.core.discs[i];
        let cell = self.core.grid.cell_of(i);
        let mut best = f64::INFINITY;
        let mut dir = NO_CROSSING;
        for (axis, &ga) in g.iter().enumerate() {
            let (lo, hi) = self.core.grid.faces(cell, axis);
            if lo > f64::NEG_INFINITY {
                let t = outward_crossing(d.pos[axis] - lo, d.vel[axis], ga);
                if t < best {
                    best = t;
                    dir = 2 * axis as u8;
                }
            }
            if hi < f64::INFINITY {
                let t = outward_crossing(hi - d.pos[axis], -d.vel[axis], -ga);
                if t < best {
                    best = t;
                    dir = 2 * axis as u8 + 1;
                }
            }
        }
        (best, dir)
    }

    /// Disc `i`'s shell exit with neighbour lists: time from now (the direction is unused).
    #[inline(never)]
    fn shell_crossing(&self, i: usize, lists: &NeighbourLists) -> (f64, u8) {
        let d = &self.core.discs[i];
        let (c, shell) = (lists.centre(i), lists.shell());
        if lists.round() {
            return (shell_exit(d.pos, d.vel, c, shell), 0);
        }
        let g = self.flight.gravity();
        let mut best = f64::INFINITY;
        for (axis, &ga) in g.iter().enumerate() {
            best = best.min(outward_crossing(d.pos[axis] - (c[axis] - shell), d.vel[axis], ga));
            best = best.min(outward_crossing(c[axis] + shell - d.pos[axis], -d.vel[axis], -ga));
        }
        (best, 0)
    }

    /// Earliest contact of disc `i` before `best` (time from now) with the boundaries `which` (indices), looking
    /// no further than `horizon`.
    #[inline(always)]
    pub(super) fn scan_boundaries(
        &self,
        i: usize,
        which: impl Iterator<Item = usize>,
        horizon: f64,
        best: &mut f64,
        next: &mut Next,
    ) {
        if self.boundaries.is_empty() {
            return;
        }
        let g = self.flight.gravity();
        let state = self.disc_state(i);
        for b in which {
            let wall = &self.boundaries[b];
            let (t, recheck) = match wall.predict(&state, g, self.core.now, horizon.min(*best)) {
                Hit::At(t) => (t, false),
                Hit::Recheck(t) => (t, true),
                Hit::Never => continue,
            };
            if t < *best {
                *best = t;
                *next = Next::Boundary { index: b as u32, recheck };
            }
        }
    }

    /// Earliest contact of disc `i` before `best` (time from now) with the members of the stencil cells.
    #[inline(always)]
    pub(super) fn scan_pairs(&self, i: usize, cells: Around, best: &mut f64, next: &mut Next) {
        let d = &self.core.discs;
        let (pi, vi, ri) = (d[i].pos, d[i].vel, d[i].radius);
        let (grid, flight, now) = (&self.core.grid, self.flight, self.core.now);
        cells.for_each(|c, shift| {
            grid.for_each_member(c, d, |j, dj| {
                if j == i {
                    return;
                }
                let (pj, vj) = flight.advance(dj.pos, dj.vel, now - dj.t);
                let r: Vector = std::array::from_fn(|a| pi[a] - pj[a] - shift[a]);
                let v = sub(vi, vj);
                let t = pair_contact_time_before(r, v, ri + dj.radius, *best);
                if t < *best {
                    *best = t;
                    *next = Next::Pair { partner: j as u32, stamp: dj.collisions };
                }
            });
        });
    }

    /// Earliest contact of disc `i` before `best` (time from now) with its listed neighbours; contacts after the
    /// shell exit `exit` are passed over before their root, since leaving the shell predicts the disc afresh.
    #[inline(always)]
    pub(super) fn scan_neighbours(&self, i: usize, lists: &NeighbourLists, exit: f64, best: &mut f64, next: &mut Next) {
        let d = &self.core.discs;
        let (pi, vi, ri) = (d[i].pos, d[i].vel, d[i].radius);
        let (flight, now) = (self.flight, self.core.now);
        // The horizon: the earlier of the shell exit and the earliest contact so far.
        let mut horizon = if exit < *best { exit } else { *best };
        for (j, shift) in lists.of(i) {
            let dj = &d[j];
            let (pj, vj) = flight.advance(dj.pos, dj.vel, now - dj.t);
            let r: Vector = std::array::from_fn(|a| pi[a] - pj[a] - shift[a]);
            let v = sub(vi, vj);
            let t = pair_contact_time_near_before(r, v, ri + dj.radius, horizon);
            if t < *best {
                *best = t;
                if t < horizon {
                    horizon = t;
                }
                *next = Next::Pair { partner: j as u32, stamp: dj.collisions };
            }
        }
    }

    /// Put disc `i`'s earliest event into the queue.
    #[inline(always)]
    pub(super) fn schedule(&mut self, i: usize, crossing: f64, dir: u8) {
        if self.core.event_time[i].is_nan() && self.fault.is_none() {
            self.fault = Some(format!(
                "the prediction for disc {i} at t = {:.9e} gave a NaN event time ({:?})",
                self.time(),
                self.core.next[i]
            ));
        }
        self.core.crossing[i] = dir;
        self.core.queue.update(i, self.core.event_time[i].min(self.core.now + crossing));
    }

    /// Predict disc `i`'s earliest events from scratch; its stored state must be at the current time.
    pub(super) fn predict(&mut self, i: usize) {
        let (crossing, dir) = self.next_crossing(i);
        let mut best = f64::INFINITY;
        let mut next = Next::None;
        // Pairs first: the boundaries then search only up to the earliest pair contact, which spares the exact
        // base's root search whenever a collision comes first.
        match &self.core.lists {
            Some(lists) => self.scan_neighbours(i, lists, crossing, &mut best, &mut next),
            None => self.scan_pairs(i, self.core.grid.around(self.core.grid.cell_of(i)), &mut best, &mut next),
        }
        self.scan_boundaries(i, 0..self.boundaries.len(), crossing, &mut best, &mut next);
        self.core.next[i] = next;
        self.core.event_time[i] = self.core.now + best;
        self.schedule(i, crossing, dir);
    }

    /// Re-predict disc `i` after it crossed into a new cell along `axis`: its pair or boundary event stays valid
    /// (every pair in the cells it keeps was examined when that event was found), so only the cells that entered
    /// its stencil and the boundaries whose search was cut at the crossing are examined.
    pub(super) fn predict_after_crossing(&mut self, i: usize, axis: usize, up: bool) {
        if matches!(self.core.next[i], Next::Boundary { recheck: true, .. }) {
            return self.predict(i);
        }
        let (crossing, dir) = self.next_crossing(i);
        let mut best = self.core.event_time[i] - self.core.now;
        let mut next = Next::None;
        let entering = self.core.grid.entering(self.core.grid.cell_of(i), axis, up);
        self.scan_pairs(i, Around::Listed(entering), &mut best, &mut next);
        self.scan_boundaries(i, self.cut_by_horizon.iter().copied(), crossing, &mut best, &mut next);
        if next != Next::None {
            self.core.next[i] = next;
            self.core.event_time[i] = self.core.now + best;
        }
        self.schedule(i, crossing, dir);
    }
}

/// Time from now at which a disc at `pos` moving at `vel` in straight flight leaves the ball of radius `shell`
/// about `centre` (∞ at rest): the positive root of |pos − centre + vel t|² = shell².
#[inline(always)]
fn shell_exit(pos: Vector, vel: Vector, centre: Vector, shell: f64) -> f64 {
    let d: Vector = std::array::from_fn(|a| pos[a] - centre[a]);
    let (a, b, c) = (dot(vel, vel), dot(d, vel), dot(d, d) - shell * shell);
    if a == 0.0 {
        return f64::INFINITY;
    }
    // c ≤ 0 inside; a roundoff outside (c > 0) leaves at once if moving out, else at the far side.
    let root = (b * b - a * c).max(0.0).sqrt();
    if b > 0.0 { (-c / (b + root)).max(0.0) } else { (root - b) / a }
}
