//! The event-driven engine: lazily updated discs, one scheduled event per disc, a calendar event queue, a cell
//! grid with crossing events, and clock re-basing for long runs.
//!
//! Each disc keeps only its earliest predicted event; a pair event stores the partner's collision counter at
//! prediction time and is re-predicted if the partner has collided since (Smallenburg 2022).

mod cells;
mod flight;
mod queue;
mod view;

pub use cells::{Cell, CellGrid, Member, NIL, Stencil};
pub use crate::kernels::outward_crossing;
pub use crate::types::{BuildError, DiscInit, SimRng};
pub use flight::{Ballistic, FreeFlight, Gravity};
pub use queue::EventQueue;
pub use view::SimView;

use crate::boundary::Boundary;
use crate::collision::CollisionRule;
use crate::kernels::{pair_contact_time, resolve_pair};
use crate::types::{DiscState, DomainInfo, Hit, Impact};
use rand::SeedableRng;
use serde::{Deserialize, Serialize};

/// Hot state of one disc, read together on every neighbour test: position, velocity and time stamp at the disc's
/// last update, radius, its collision count (which invalidates pair events predicted before the last one) and the
/// link to the next disc in its cell. 64 bytes: one cache line.
#[derive(Clone, Copy, Debug, Default, Serialize, Deserialize)]
struct Disc {
    pos: [f64; 2],
    vel: [f64; 2],
    t: f64,
    radius: f64,
    /// Time of the disc's last pair collision, −∞ before the first (boundary impacts are in `last_boundary`).
    last_collision: f64,
    collisions: u32,
    link: u32,
}

impl Member for Disc {
    #[inline(always)]
    fn link(&self) -> u32 {
        self.link
    }
    #[inline(always)]
    fn set_link(&mut self, next: u32) {
        self.link = next;
    }
}

/// No cell crossing ahead (both faces along both axes at infinity).
const NO_CROSSING: u8 = u8::MAX;

/// A disc's earliest pair or boundary event (its cell crossing is kept beside it).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
enum Next {
    None,
    Pair {
        partner: u32,
        stamp: u32,
    },
    /// A boundary contact, or (`recheck`) a time up to which the boundary guarantees no contact.
    Boundary {
        index: u32,
        recheck: bool,
    },
}

/// Kind of a processed event.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum EventKind {
    /// Two discs collided.
    Pair,
    /// A disc hit a boundary.
    Boundary,
    /// A disc crossed into another cell.
    Cell,
    /// A pair event whose partner had collided since prediction, or a boundary recheck: only re-predicted,
    /// not counted as an event.
    Stale,
}

/// Why a run segment stopped.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Halt {
    /// Reached the requested time.
    Time,
    /// Processed the requested number of events.
    Events,
    /// No disc has any future event.
    Exhausted,
    /// Time stalled: an inelastic collapse ([`Simulation::collapse`] says where).
    Stalled,
    /// An event produced a non-finite value ([`Simulation::fault`] names the event).
    Fault,
}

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

/// Running totals of the dynamics.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Counters {
    /// Pair collisions.
    pub pair: u64,
    /// Boundary impacts.
    pub boundary: u64,
    /// Cell crossings.
    pub cell: u64,
    /// Predictions found stale when popped (not counted in [`Counters::events`]).
    pub stale: u64,
    /// Boundary searches cut short and resumed (not counted as events).
    pub recheck: u64,
    /// Σ rᵢⱼ·Δpᵢ over pair collisions (collision virial).
    pub virial: f64,
    /// Kinetic energy lost in pair collisions.
    pub dissipated: f64,
    /// Kinetic energy given by each boundary (negative for a dissipative wall).
    pub boundary_energy: Vec<f64>,
    /// Impulse given by each boundary.
    pub boundary_impulse: Vec<[f64; 2]>,
    /// Impacts on each boundary.
    pub boundary_hits: Vec<u64>,
}

impl Counters {
    /// Pair + boundary + cell events.
    pub fn events(&self) -> u64 {
        self.pair + self.boundary + self.cell
    }
}

/// The exact energy identity ΔE = injected − dissipated since a start (see [`Simulation::energy_identity`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EnergyIdentity {
    /// Kinetic + potential energy now.
    pub final_energy: f64,
    /// Energy given by all boundaries.
    pub injected: f64,
    /// (final − initial) − (injected − dissipated): zero to roundoff.
    pub residual: f64,
    /// The residual over the largest energy involved.
    pub relative_residual: f64,
}

/// Result of a geometric audit of the current state.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Audit {
    /// Largest pair overlap (Rᵢ + Rⱼ − |rᵢⱼ|), 0 if none.
    pub max_overlap: f64,
    /// Largest penetration of a disc into a boundary, 0 if none.
    pub max_penetration: f64,
    /// Whether every position and velocity is finite.
    pub finite: bool,
}

/// The engine's state without its plug-ins (see [`Simulation::save`]).
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct EngineState {
    domain: DomainInfo,
    discs: Vec<Disc>,
    mass: Vec<f64>,
    last_boundary: Vec<f64>,
    grid: CellGrid,
    queue: EventQueue,
    next: Vec<Next>,
    event_time: Vec<f64>,
    crossing: Vec<u8>,
    boundary_states: Vec<Vec<f64>>,
    rng: SimRng,
    epoch: f64,
    now: f64,
    since_rebase: u64,
    counters: Counters,
    window_start: f64,
    window_events: u64,
    time_per_event: f64,
    collapse: Option<Collapse>,
}

impl EngineState {
    /// The simulated time of the saved state.
    pub fn time(&self) -> f64 {
        self.epoch + self.now
    }
}

/// Relative overlap at the start that still counts as touching (roundoff of lattice placement).
const TOUCH_TOLERANCE: f64 = 1e-10;

/// Events between clock re-basings: per disc, plus a floor for tiny systems.
const REBASE_EVENTS_PER_DISC: u64 = 16;
const REBASE_EVENTS_MIN: u64 = 1024;

/// Collapse watch: a window of `STALL_EVENTS_PER_DISC` N + `STALL_EVENTS_MIN` events that spans less than
/// `STALL_RATIO` of the time the same number took at the reference rate is a stall. The reference rate may fall
/// by at most `STALL_REFERENCE_DRIFT` per window, so a collapse cannot become the reference.
const STALL_EVENTS_PER_DISC: u64 = 10;
const STALL_EVENTS_MIN: u64 = 10_000;
const STALL_RATIO: f64 = 1e-6;
const STALL_REFERENCE_DRIFT: f64 = 1e-2;

/// An event-driven simulation of discs under the free flight `F`.
#[derive(Debug)]
pub struct Simulation<F: FreeFlight> {
    flight: F,
    domain: DomainInfo,
    discs: Vec<Disc>,
    /// Masses (cold: read only at collisions).
    mass: Vec<f64>,
    /// Time of each disc's last boundary impact (cold: read only at boundary impacts).
    last_boundary: Vec<f64>,
    grid: CellGrid,
    queue: EventQueue,
    /// Each disc's earliest pair or boundary event and its local time (∞ for none).
    next: Vec<Next>,
    event_time: Vec<f64>,
    /// Each disc's next cell crossing: axis × 2 + (1 if upwards), or `NO_CROSSING`; its time is the queue's when
    /// earlier than `event_time`.
    crossing: Vec<u8>,
    rule: Box<dyn CollisionRule>,
    boundaries: Vec<Box<dyn Boundary>>,
    rng: SimRng,
    /// Absolute time of the local clock's zero.
    epoch: f64,
    /// Local time of the last processed event (or of the last stop).
    now: f64,
    since_rebase: u64,
    counters: Counters,
    /// Collapse watch: local start time and events of the current window, reference time per event.
    window_start: f64,
    window_events: u64,
    time_per_event: f64,
    collapse: Option<Collapse>,
    /// The event that produced a non-finite value, if one did.
    fault: Option<String>,
}

impl<F: FreeFlight> Simulation<F> {
    /// Build a simulation; the initial state must be free of overlaps and inside every boundary.
    ///
    /// Two equal discs head on: they meet at t = (d − σ)/(2v) and, being elastic, swap velocities.
    ///
    /// ```
    /// use granular::boundary::DomainInfo;
    /// use granular::collision::Elastic;
    /// use granular::engine::{Ballistic, DiscInit, Simulation};
    ///
    /// let domain =
    ///     DomainInfo { origin: [0.0; 2], length: [10.0; 2], periodic: [false; 2], gravity: [0.0; 2], cell_size: 0.0 };
    /// let disc = |x: f64, vx: f64| DiscInit { pos: [x, 5.0], vel: [vx, 0.0], radius: 0.5, mass: 1.0 };
    /// let discs = [disc(3.0, 1.0), disc(7.0, -1.0)];
    /// let mut sim = Simulation::new(Ballistic, domain, &discs, Box::new(Elastic {}), vec![], 1)?;
    /// sim.run(2.0, u64::MAX);
    /// assert_eq!(sim.counters().pair, 1);
    /// assert_eq!(sim.state_of(0).1, [-1.0, 0.0]);
    /// assert!((sim.state_of(0).0[0] - 4.0).abs() < 1e-12); // met at t = 1.5 at x = 4.5, then 0.5 back
    /// # Ok::<(), granular::engine::BuildError>(())
    /// ```
    pub fn new(
        flight: F,
        domain: DomainInfo,
        discs: &[DiscInit],
        rule: Box<dyn CollisionRule>,
        mut boundaries: Vec<Box<dyn Boundary>>,
        seed: u64,
    ) -> Result<Self, BuildError> {
        let n = discs.len();
        let mut d: Vec<Disc> = Vec::with_capacity(n);
        let mut mass = Vec::with_capacity(n);
        let mut max_diameter: f64 = 0.0;
        for (i, disc) in discs.iter().enumerate() {
            let finite = disc.pos.iter().chain(&disc.vel).all(|v| v.is_finite());
            if !finite {
                return Err(BuildError::BadDisc { i, what: "position or velocity" });
            }
            if !(disc.radius > 0.0 && disc.radius.is_finite()) {
                return Err(BuildError::BadDisc { i, what: "radius" });
            }
            if !(disc.mass > 0.0 && disc.mass.is_finite()) {
                return Err(BuildError::BadDisc { i, what: "mass" });
            }
            max_diameter = max_diameter.max(2.0 * disc.radius);
            d.push(Disc {
                pos: disc.pos,
                vel: disc.vel,
                t: 0.0,
                radius: disc.radius,
                last_collision: f64::NEG_INFINITY,
                collisions: 0,
                link: NIL,
            });
            mass.push(disc.mass);
        }
        for (a, axis) in ['x', 'y'].into_iter().enumerate() {
            if domain.periodic[a] && domain.length[a] < 3.0 * max_diameter.max(domain.cell_size) {
                return Err(BuildError::PeriodicTooSmall {
                    axis,
                    need: 3.0 * max_diameter.max(domain.cell_size),
                    got: domain.length[a],
                });
            }
        }
        for b in &mut boundaries {
            b.prepare(&domain);
        }
        let width = max_diameter.max(domain.cell_size).max(1e-300);
        let mut grid = CellGrid::new(domain.origin, domain.length, domain.periodic, width, n);
        for i in 0..n {
            // Periodic axes: bring every disc into the primary box.
            for a in 0..2 {
                if domain.periodic[a] {
                    d[i].pos[a] = domain.origin[a] + (d[i].pos[a] - domain.origin[a]).rem_euclid(domain.length[a]);
                }
            }
            let cell = grid.locate(d[i].pos);
            grid.insert(&mut d, i, cell);
        }
        let boundary_count = boundaries.len();
        let mut sim = Simulation {
            flight,
            domain,
            discs: d,
            mass,
            last_boundary: vec![f64::NEG_INFINITY; n],
            grid,
            queue: EventQueue::new(n),
            next: vec![Next::None; n],
            event_time: vec![f64::INFINITY; n],
            crossing: vec![NO_CROSSING; n],
            rule,
            boundaries,
            rng: SimRng::seed_from_u64(seed),
            epoch: 0.0,
            now: 0.0,
            since_rebase: 0,
            counters: Counters {
                boundary_energy: vec![0.0; boundary_count],
                boundary_impulse: vec![[0.0; 2]; boundary_count],
                boundary_hits: vec![0; boundary_count],
                ..Counters::default()
            },
            window_start: 0.0,
            window_events: 0,
            time_per_event: f64::NAN,
            collapse: None,
            fault: None,
        };
        sim.check_initial_state()?;
        for i in 0..n {
            sim.predict(i);
        }
        let width = sim.queue.width_from_spread();
        sim.queue.rebuild(width);
        // Mean time between the first events, from the spread of the first predictions.
        sim.time_per_event = width / queue::EVENTS_PER_BUCKET;
        Ok(sim)
    }

    fn check_initial_state(&self) -> Result<(), BuildError> {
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
            let pos = [self.discs[i].pos[0], self.discs[i].pos[1]];
            for b in &self.boundaries {
                let c = b.clearance(pos, self.discs[i].radius, 0.0);
                if c < 0.0 {
                    return Err(BuildError::OutsideWall { i, x: pos[0], y: pos[1], boundary: b.label(), depth: -c });
                }
            }
        }
        Ok(())
    }

    /// Number of discs.
    pub fn len(&self) -> usize {
        self.discs.len()
    }

    /// Whether there are no discs.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Absolute simulated time.
    pub fn time(&self) -> f64 {
        self.epoch + self.now
    }

    /// Running totals.
    pub fn counters(&self) -> &Counters {
        &self.counters
    }

    /// The domain this simulation runs in.
    pub fn domain(&self) -> &DomainInfo {
        &self.domain
    }

    /// The boundaries, in scene order.
    pub fn boundaries(&self) -> &[Box<dyn Boundary>] {
        &self.boundaries
    }

    /// The collision rule.
    pub fn rule(&self) -> &dyn CollisionRule {
        self.rule.as_ref()
    }

    /// Collisions of disc `i` so far.
    pub fn collisions_of(&self, i: usize) -> u32 {
        self.discs[i].collisions
    }

    /// Radius and mass of disc `i`.
    pub fn radius_mass(&self, i: usize) -> (f64, f64) {
        (self.discs[i].radius, self.mass[i])
    }

    /// Position and velocity of disc `i` at the current time (computed, the stored state is not touched).
    #[inline]
    pub fn state_of(&self, i: usize) -> ([f64; 2], [f64; 2]) {
        let d = &self.discs[i];
        self.flight.advance(d.pos, d.vel, self.now - d.t)
    }

    /// Total kinetic energy Σ ½ m v².
    pub fn kinetic_energy(&self) -> f64 {
        (0..self.len())
            .map(|i| {
                let (_, v) = self.state_of(i);
                0.5 * self.mass[i] * (v[0] * v[0] + v[1] * v[1])
            })
            .sum()
    }

    /// Total potential energy −Σ m g·r.
    pub fn potential_energy(&self) -> f64 {
        let g = self.flight.gravity();
        if g == [0.0, 0.0] {
            return 0.0;
        }
        (0..self.len())
            .map(|i| {
                let (p, _) = self.state_of(i);
                -self.mass[i] * (g[0] * p[0] + g[1] * p[1])
            })
            .sum()
    }

    /// Bytes of heap memory held per disc by the engine's data.
    pub fn bytes_per_disc(&self) -> f64 {
        let n = self.len().max(1);
        let records = self.discs.capacity() * std::mem::size_of::<Disc>()
            + (self.mass.capacity() + self.last_boundary.capacity()) * 8;
        let events = self.next.capacity() * std::mem::size_of::<Next>()
            + self.event_time.capacity() * 8
            + self.crossing.capacity();
        let total = records + events + self.queue.bytes() + self.grid.bytes();
        total as f64 / n as f64
    }

    #[inline(always)]
    fn disc_state(&self, i: usize) -> DiscState {
        let d = &self.discs;
        DiscState { pos: d[i].pos, vel: d[i].vel, radius: d[i].radius, mass: self.mass[i], guarded: false }
    }

    /// Bring disc `i`'s stored state to the current time.
    #[inline(always)]
    fn touch(&mut self, i: usize) {
        let d = &mut self.discs;
        let dt = self.now - d[i].t;
        if dt != 0.0 {
            let (p, v) = self.flight.advance(d[i].pos, d[i].vel, dt);
            d[i] = Disc { pos: p, vel: v, t: self.now, ..d[i] };
        }
    }

    /// Disc `i`'s next cell crossing: time from now and encoded direction.
    #[inline(always)]
    fn next_crossing(&self, i: usize) -> (f64, u8) {
        let g = self.flight.gravity();
        let d = &self.discs[i];
        let cell = self.grid.cell_of(i);
        let mut best = f64::INFINITY;
        let mut dir = NO_CROSSING;
        for (axis, &ga) in g.iter().enumerate() {
            let (lo, hi) = self.grid.faces(cell, axis);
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

    /// Earliest boundary contact of disc `i` before `best` (time from now), looking no further than `horizon`.
    #[inline(always)]
    fn scan_boundaries(&self, i: usize, horizon: f64, best: &mut f64, next: &mut Next) {
        if self.boundaries.is_empty() {
            return;
        }
        let g = self.flight.gravity();
        let state = self.disc_state(i);
        for (b, wall) in self.boundaries.iter().enumerate() {
            let (t, recheck) = match wall.predict(&state, g, self.now, horizon.min(*best)) {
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
    fn scan_pairs(&self, i: usize, stencil: Stencil, best: &mut f64, next: &mut Next) {
        let d = &self.discs;
        let (pi, vi, ri) = (d[i].pos, d[i].vel, d[i].radius);
        let (grid, flight, now) = (&self.grid, self.flight, self.now);
        stencil.for_each(|c, shift| {
            grid.for_each_member(c, d, |j, dj| {
                if j == i {
                    return;
                }
                let (pj, vj) = flight.advance(dj.pos, dj.vel, now - dj.t);
                let r = [pi[0] - pj[0] - shift[0], pi[1] - pj[1] - shift[1]];
                let v = [vi[0] - vj[0], vi[1] - vj[1]];
                let t = pair_contact_time(r, v, ri + dj.radius);
                if t < *best {
                    *best = t;
                    *next = Next::Pair { partner: j as u32, stamp: dj.collisions };
                }
            });
        });
    }

    /// Put disc `i`'s earliest event into the queue.
    #[inline(always)]
    fn schedule(&mut self, i: usize, crossing: f64, dir: u8) {
        if self.event_time[i].is_nan() && self.fault.is_none() {
            self.fault = Some(format!(
                "the prediction for disc {i} at t = {:.9e} gave a NaN event time ({:?})",
                self.time(),
                self.next[i]
            ));
        }
        self.crossing[i] = dir;
        self.queue.update(i, self.event_time[i].min(self.now + crossing));
    }

    /// Predict disc `i`'s earliest events from scratch; its stored state must be at the current time.
    fn predict(&mut self, i: usize) {
        let (crossing, dir) = self.next_crossing(i);
        let mut best = f64::INFINITY;
        let mut next = Next::None;
        self.scan_boundaries(i, crossing, &mut best, &mut next);
        self.scan_pairs(i, self.grid.stencil(self.grid.cell_of(i)), &mut best, &mut next);
        self.next[i] = next;
        self.event_time[i] = self.now + best;
        self.schedule(i, crossing, dir);
    }

    /// Re-predict disc `i` after it crossed into a new cell along `axis`: its pair event stays valid, so only the
    /// cells that entered its stencil and the boundaries (whose search was cut at the crossing) are examined.
    fn predict_after_crossing(&mut self, i: usize, axis: usize, up: bool) {
        if matches!(self.next[i], Next::Boundary { .. }) {
            return self.predict(i);
        }
        let (crossing, dir) = self.next_crossing(i);
        let mut best = self.event_time[i] - self.now;
        let mut next = Next::None;
        self.scan_boundaries(i, crossing, &mut best, &mut next);
        self.scan_pairs(i, self.grid.entering(self.grid.cell_of(i), axis, up), &mut best, &mut next);
        if next != Next::None {
            self.next[i] = next;
            self.event_time[i] = self.now + best;
        }
        self.schedule(i, crossing, dir);
    }

    /// Process the earliest event, whatever its time. Returns `None` if no disc has a future event.
    pub fn step(&mut self) -> Option<EventKind> {
        let i = self.queue.min();
        let t = self.queue.time(i);
        if !t.is_finite() {
            return None;
        }
        self.now = t;
        if self.event_time[i] > t {
            let dir = self.crossing[i];
            let (axis, up) = ((dir >> 1) as usize, dir & 1 == 1);
            self.touch(i);
            let shift = self.grid.cross(&mut self.discs, i, axis, up);
            if shift != 0.0 {
                self.discs[i].pos[axis] += shift;
            }
            self.predict_after_crossing(i, axis, up);
            self.counters.cell += 1;
            return Some(self.after_event(EventKind::Cell));
        }
        let kind = match self.next[i] {
            Next::Pair { partner, stamp } => {
                let j = partner as usize;
                if self.discs[j].collisions != stamp {
                    self.touch(i);
                    self.predict(i);
                    self.counters.stale += 1;
                    return Some(EventKind::Stale);
                }
                self.collide_pair(i, j);
                self.predict(i);
                self.predict(j);
                self.counters.pair += 1;
                EventKind::Pair
            }
            Next::Boundary { recheck: true, .. } => {
                self.touch(i);
                self.predict(i);
                self.counters.recheck += 1;
                return Some(EventKind::Stale);
            }
            Next::Boundary { index, recheck: false } => {
                self.collide_boundary(i, index as usize);
                self.predict(i);
                self.counters.boundary += 1;
                EventKind::Boundary
            }
            Next::None => unreachable!("a finite event time always has an event"),
        };
        Some(self.after_event(kind))
    }

    #[inline(always)]
    fn after_event(&mut self, kind: EventKind) -> EventKind {
        self.window_events += 1;
        if self.window_events >= STALL_EVENTS_PER_DISC * self.len() as u64 + STALL_EVENTS_MIN {
            self.watch_for_collapse();
        }
        self.since_rebase += 1;
        if self.since_rebase >= REBASE_EVENTS_PER_DISC * self.len() as u64 + REBASE_EVENTS_MIN {
            self.rebase();
        }
        kind
    }

    fn collide_pair(&mut self, i: usize, j: usize) {
        self.touch(i);
        self.touch(j);
        let d = &mut self.discs;
        let r = [
            self.grid.minimum_image(0, d[i].pos[0] - d[j].pos[0]),
            self.grid.minimum_image(1, d[i].pos[1] - d[j].pos[1]),
        ];
        let (mut vi, mut vj) = (d[i].vel, d[j].vel);
        let vn = -((vi[0] - vj[0]) * r[0] + (vi[1] - vj[1]) * r[1]) / (r[0] * r[0] + r[1] * r[1]).sqrt();
        let since_last = [self.now - d[i].last_collision, self.now - d[j].last_collision];
        let e = self.rule.restitution(&Impact { normal_speed: vn, since_last });
        let out = resolve_pair(r, &mut vi, &mut vj, self.mass[i], self.mass[j], e);
        if !(vi.iter().chain(&vj).all(|v| v.is_finite())) && self.fault.is_none() {
            self.fault = Some(format!(
                "the pair collision of discs {i} and {j} at t = {:.9e} gave non-finite velocities {vi:?}, {vj:?} \
                 (restitution {e} from the collision rule)",
                self.epoch + self.now
            ));
        }
        d[i].vel = vi;
        d[j].vel = vj;
        d[i].collisions = d[i].collisions.wrapping_add(1);
        d[j].collisions = d[j].collisions.wrapping_add(1);
        d[i].last_collision = self.now;
        d[j].last_collision = self.now;
        self.counters.virial += out.virial;
        self.counters.dissipated += out.dissipated;
    }

    fn collide_boundary(&mut self, i: usize, b: usize) {
        self.touch(i);
        let mut state = self.disc_state(i);
        // The guard looks at any earlier impact (pair or boundary); a pair's guard looks at pair collisions only,
        // so discs resting on a floor still lose their sideways motion in gentle pair collisions.
        let last = self.discs[i].last_collision.max(self.last_boundary[i]);
        state.guarded = self.now - last < self.rule.guard_window();
        let before = state.vel;
        self.boundaries[b].collide(&mut state, self.now, &mut self.rng);
        if !state.vel.iter().all(|v| v.is_finite()) && self.fault.is_none() {
            self.fault = Some(format!(
                "the impact of disc {i} on boundary[{b}] ({}) at t = {:.9e} gave a non-finite velocity {:?}",
                self.boundaries[b].label(),
                self.time(),
                state.vel
            ));
        }
        let d = &mut self.discs;
        d[i].vel = state.vel;
        d[i].collisions = d[i].collisions.wrapping_add(1);
        self.last_boundary[i] = self.now;
        let m = state.mass;
        let de = 0.5
            * m
            * ((state.vel[0] * state.vel[0] + state.vel[1] * state.vel[1])
                - (before[0] * before[0] + before[1] * before[1]));
        self.counters.boundary_energy[b] += de;
        self.counters.boundary_hits[b] += 1;
        let imp = &mut self.counters.boundary_impulse[b];
        imp[0] += m * (state.vel[0] - before[0]);
        imp[1] += m * (state.vel[1] - before[1]);
    }

    /// End of a collapse-watch window: compare its span with the reference rate.
    fn watch_for_collapse(&mut self) {
        let events = self.window_events;
        let span = self.now - self.window_start;
        let expected = self.time_per_event * events as f64;
        if expected.is_finite() && expected > 0.0 && span < STALL_RATIO * expected {
            let start = self.window_start;
            let colliding: Vec<usize> =
                (0..self.len()).filter(|&i| self.discs[i].last_collision.max(self.last_boundary[i]) >= start).collect();
            self.collapse = Some(Collapse {
                time: self.time(),
                events,
                span,
                expected,
                discs: colliding.iter().copied().take(8).collect(),
                involved: colliding.len(),
            });
        }
        let measured = span / events as f64;
        self.time_per_event = if self.time_per_event.is_finite() && self.time_per_event > 0.0 {
            measured.max(self.time_per_event * STALL_REFERENCE_DRIFT)
        } else {
            measured
        };
        self.window_start = self.now;
        self.window_events = 0;
    }

    /// Everything the engine holds except its plug-ins' configuration, for a checkpoint: restored with
    /// [`Simulation::restore`], the run continues bit for bit as if never stopped.
    pub fn save(&self) -> EngineState {
        EngineState {
            domain: self.domain,
            discs: self.discs.clone(),
            mass: self.mass.clone(),
            last_boundary: self.last_boundary.clone(),
            grid: self.grid.clone(),
            queue: self.queue.clone(),
            next: self.next.clone(),
            event_time: self.event_time.clone(),
            crossing: self.crossing.clone(),
            boundary_states: self.boundaries.iter().map(|b| b.save_state()).collect(),
            rng: self.rng.clone(),
            epoch: self.epoch,
            now: self.now,
            since_rebase: self.since_rebase,
            counters: self.counters.clone(),
            window_start: self.window_start,
            window_events: self.window_events,
            time_per_event: self.time_per_event,
            collapse: self.collapse.clone(),
        }
    }

    /// Rebuild a simulation from a saved state and fresh copies of its rule and boundaries (from the same scene).
    pub fn restore(
        flight: F,
        state: EngineState,
        rule: Box<dyn CollisionRule>,
        mut boundaries: Vec<Box<dyn Boundary>>,
    ) -> Result<Self, String> {
        let n = state.discs.len();
        let same = |len: usize| len == n;
        if boundaries.len() != state.boundary_states.len()
            || !(same(state.mass.len())
                && same(state.last_boundary.len())
                && same(state.next.len())
                && same(state.event_time.len())
                && same(state.crossing.len()))
        {
            return Err(format!(
                "the checkpoint holds {n} discs and {} boundaries; the scene has {} boundaries, or the checkpoint \
                 is damaged",
                state.boundary_states.len(),
                boundaries.len()
            ));
        }
        if flight.gravity() != state.domain.gravity {
            return Err("the checkpoint's gravity differs from the scene's".into());
        }
        for (b, s) in boundaries.iter_mut().zip(&state.boundary_states) {
            b.prepare(&state.domain);
            b.load_state(s);
        }
        Ok(Simulation {
            flight,
            domain: state.domain,
            discs: state.discs,
            mass: state.mass,
            last_boundary: state.last_boundary,
            grid: state.grid,
            queue: state.queue,
            next: state.next,
            event_time: state.event_time,
            crossing: state.crossing,
            rule,
            boundaries,
            rng: state.rng,
            epoch: state.epoch,
            now: state.now,
            since_rebase: state.since_rebase,
            counters: state.counters,
            window_start: state.window_start,
            window_events: state.window_events,
            time_per_event: state.time_per_event,
            collapse: state.collapse,
            fault: None,
        })
    }

    /// The event that produced a non-finite value and stopped the run, if one did.
    pub fn fault(&self) -> Option<&str> {
        self.fault.as_deref()
    }

    /// Why the run stopped early, for an error message: a fault or a collapse.
    pub fn stop_reason(&self) -> Option<String> {
        self.fault.clone().or_else(|| self.collapse.as_ref().map(|c| c.to_string()))
    }

    /// The inelastic collapse that stopped the run, if one did.
    pub fn collapse(&self) -> Option<&Collapse> {
        self.collapse.as_ref()
    }

    /// Move the clock's zero to the current time so local times stay small (full resolution at any t).
    fn rebase(&mut self) {
        let dt = self.now;
        for d in &mut self.discs {
            d.t -= dt;
            d.last_collision -= dt;
        }
        for t in &mut self.last_boundary {
            *t -= dt;
        }
        for t in &mut self.event_time {
            *t -= dt;
        }
        self.window_start -= dt;
        self.queue.shift(dt, EventQueue::width_from_rate(dt, self.since_rebase));
        for b in &mut self.boundaries {
            b.rebase(dt);
        }
        self.epoch += dt;
        self.now = 0.0;
        self.since_rebase = 0;
    }

    /// Run until absolute time `until` or until `max_events` more events (pair + boundary + cell) have been
    /// processed, whichever comes first. On `Halt::Time` the current time is exactly `until`.
    pub fn run(&mut self, until: f64, max_events: u64) -> Halt {
        let start = self.counters.events();
        loop {
            if self.fault.is_some() {
                return Halt::Fault;
            }
            if self.collapse.is_some() {
                return Halt::Stalled;
            }
            if self.counters.events() - start >= max_events {
                return Halt::Events;
            }
            let first = self.queue.min();
            let next = self.queue.time(first);
            if self.epoch + next > until {
                if until.is_finite() {
                    self.now = until - self.epoch;
                    return Halt::Time;
                }
                return Halt::Exhausted;
            }
            if self.step().is_none() {
                return Halt::Exhausted;
            }
        }
    }

    /// Visit every pair of discs closer than one cell stencil, once, with their distance and contact distance.
    fn for_each_close_pair(&self, mut visit: impl FnMut(usize, usize, f64, f64)) {
        for i in 0..self.len() {
            let (pi, _) = self.state_of(i);
            self.grid.stencil(self.grid.cell_of(i)).for_each(|c, _| {
                self.grid.for_each_member(c, &self.discs, |j, dj| {
                    if j <= i {
                        return;
                    }
                    let (pj, _) = self.state_of(j);
                    let r = [self.grid.minimum_image(0, pi[0] - pj[0]), self.grid.minimum_image(1, pi[1] - pj[1])];
                    visit(i, j, r[0].hypot(r[1]), self.discs[i].radius + dj.radius);
                });
            });
        }
    }

    /// The energy identity since a start where kinetic + potential energy was `initial`.
    pub fn energy_identity(&self, initial: f64) -> EnergyIdentity {
        let c = &self.counters;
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
            let (p, v) = self.state_of(i);
            audit.finite &= p.iter().chain(&v).all(|x| x.is_finite());
            for b in &self.boundaries {
                audit.max_penetration = audit.max_penetration.max(-b.clearance(p, self.discs[i].radius, self.now));
            }
        }
        audit
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::boundary::Wall;
    use crate::collision::Elastic;

    fn periodic(l: f64) -> DomainInfo {
        DomainInfo { origin: [0.0; 2], length: [l, l], periodic: [true, true], gravity: [0.0; 2], cell_size: 0.0 }
    }

    fn disc(pos: [f64; 2], vel: [f64; 2]) -> DiscInit {
        DiscInit { pos, vel, radius: 0.5, mass: 1.0 }
    }

    #[test]
    fn head_on_pair_collides_at_the_predicted_time_and_swaps_velocities() {
        let discs = [disc([2.0, 5.0], [1.0, 0.0]), disc([6.0, 5.0], [-1.0, 0.0])];
        let mut sim = Simulation::new(Ballistic, periodic(10.0), &discs, Box::new(Elastic {}), vec![], 1).unwrap();
        let mut kinds = vec![];
        while sim.counters().pair == 0 {
            kinds.push(sim.step().unwrap());
        }
        // Gap of 3 closed at relative speed 2.
        assert!((sim.time() - 1.5).abs() < 1e-14);
        assert_eq!(sim.state_of(0).1, [-1.0, 0.0]);
        assert_eq!(sim.state_of(1).1, [1.0, 0.0]);
        assert!(kinds.contains(&EventKind::Cell));
    }

    #[test]
    fn pair_across_the_periodic_edge_collides() {
        let discs = [disc([0.6, 5.0], [-1.0, 0.0]), disc([9.4, 5.0], [1.0, 0.0])];
        let mut sim = Simulation::new(Ballistic, periodic(10.0), &discs, Box::new(Elastic {}), vec![], 1).unwrap();
        while sim.counters().pair == 0 {
            sim.step().unwrap();
        }
        // Image gap 0.2 closed at relative speed 2.
        assert!((sim.time() - 0.1).abs() < 1e-14, "{}", sim.time());
        assert_eq!(sim.state_of(0).1, [1.0, 0.0]);
    }

    #[test]
    fn disc_bounces_on_a_floor_under_gravity_with_exact_period() {
        let dom = DomainInfo {
            origin: [0.0; 2],
            length: [10.0, 10.0],
            periodic: [true, false],
            gravity: [0.0, -1.0],
            cell_size: 0.0,
        };
        let floor: Box<dyn Boundary> = Box::new(Wall { point: [0.0, 0.0], normal: [0.0, 1.0], restitution: 1.0 });
        let discs = [disc([5.0, 2.5], [0.0, 0.0])];
        let mut sim =
            Simulation::new(Gravity { g: [0.0, -1.0] }, dom, &discs, Box::new(Elastic {}), vec![floor], 1).unwrap();
        // Falls 2 (t = 2), then bounces with period 4.
        sim.run(2.0 + 4.0 * 1000.0 + 1.0, u64::MAX);
        assert_eq!(sim.counters().boundary, 1001);
        let e = sim.kinetic_energy() + sim.potential_energy();
        assert!((e - 2.5).abs() < 1e-12, "{e}");
        // Flies arbitrarily high without loss: launch at 1e4.
        let discs = [disc([5.0, 2.5], [0.0, 1e4])];
        let floor: Box<dyn Boundary> = Box::new(Wall { point: [0.0, 0.0], normal: [0.0, 1.0], restitution: 1.0 });
        let mut sim =
            Simulation::new(Gravity { g: [0.0, -1.0] }, dom, &discs, Box::new(Elastic {}), vec![floor], 1).unwrap();
        sim.run(1e4, u64::MAX);
        let (p, _) = sim.state_of(0);
        assert!((p[1] - (2.5 + 1e8 - 0.5e8)).abs() < 1e-6, "{p:?}");
    }

    /// A plug-in that breaks: its impacts return NaN velocities.
    #[derive(Debug, serde::Serialize, serde::Deserialize)]
    struct NanWall(Wall);

    #[typetag::serde(name = "test_nan_wall")]
    impl Boundary for NanWall {
        fn predict(&self, disc: &DiscState, gravity: [f64; 2], now: f64, horizon: f64) -> Hit {
            self.0.predict(disc, gravity, now, horizon)
        }
        fn collide(&mut self, disc: &mut DiscState, _now: f64, _rng: &mut SimRng) {
            disc.vel = [f64::NAN, 0.0];
        }
        fn clearance(&self, pos: [f64; 2], radius: f64, now: f64) -> f64 {
            self.0.clearance(pos, radius, now)
        }
        fn validate(&self, _key: &str, _domain: &DomainInfo) -> Result<(), crate::config::ConfigError> {
            Ok(())
        }
        fn label(&self) -> String {
            "nan wall".into()
        }
    }

    #[test]
    fn a_non_finite_velocity_stops_the_run_naming_the_event() {
        let dom = DomainInfo {
            origin: [0.0; 2],
            length: [10.0, 10.0],
            periodic: [true, false],
            gravity: [0.0, -1.0],
            cell_size: 0.0,
        };
        let floor: Box<dyn Boundary> =
            Box::new(NanWall(Wall { point: [0.0, 0.0], normal: [0.0, 1.0], restitution: 1.0 }));
        let discs = [disc([5.0, 2.5], [0.0, 0.0])];
        let mut sim =
            Simulation::new(Gravity { g: [0.0, -1.0] }, dom, &discs, Box::new(Elastic {}), vec![floor], 1).unwrap();
        assert_eq!(sim.run(100.0, u64::MAX), Halt::Fault);
        let why = sim.fault().unwrap();
        assert!(why.contains("disc 0 on boundary[0] (nan wall)") && why.contains("t = 2.0"), "{why}");
        // It stays stopped.
        assert_eq!(sim.run(200.0, u64::MAX), Halt::Fault);
    }

    #[test]
    fn overlapping_start_is_an_error() {
        let discs = [disc([2.0, 5.0], [0.0, 0.0]), disc([2.9, 5.0], [0.0, 0.0])];
        let err = Simulation::new(Ballistic, periodic(10.0), &discs, Box::new(Elastic {}), vec![], 1).unwrap_err();
        assert!(matches!(err, BuildError::Overlap { i: 0, j: 1, .. }), "{err}");
    }

    #[test]
    fn rebasing_keeps_absolute_time() {
        let discs: Vec<_> = (0..4).map(|k| disc([1.0 + 2.0 * k as f64, 1.0], [0.3 * k as f64, 1.0])).collect();
        let mut sim = Simulation::new(Ballistic, periodic(8.0), &discs, Box::new(Elastic {}), vec![], 1).unwrap();
        assert_eq!(sim.run(5000.0, u64::MAX), Halt::Time);
        assert!(sim.epoch > 0.0);
        assert_eq!(sim.time(), 5000.0);
    }
}
