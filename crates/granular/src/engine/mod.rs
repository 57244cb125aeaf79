//! The event-driven engine: lazily updated discs, one scheduled event per disc, a calendar event queue, a cell
//! grid with crossing events, and clock re-basing for long runs.
//!
//! Each disc keeps only its earliest predicted event; a pair event stores the partner's collision counter at
//! prediction time and is re-predicted if the partner has collided since (Smallenburg 2022).
use crate::kernels::outward_crossing;
use crate::types::{BuildError, DiscInit, DiscState, DomainInfo, RestoreError, SimRng};

mod cells;
mod events;
mod flight;
mod lists;
mod predict;
mod queue;
mod spin;
mod view;
mod watch;

pub use cells::{Around, Cell, CellGrid, Member, NIL, Stencil};
pub use flight::{Ballistic, FreeFlight, Gravity};
pub use lists::NeighbourLists;
pub use queue::EventQueue;
pub use view::SimView;
pub use watch::Collapse;

use crate::boundary::Boundary;
use crate::collision::CollisionRule;
use crate::types::math::{DIM, Spin, Vector, ZERO};
use rand::SeedableRng;
use serde::{Deserialize, Serialize};

/// Hot state of one disc, read together on every neighbour test: position, velocity and time stamp at the disc's
/// last update, radius, its collision count (which invalidates pair events predicted before the last one) and the
/// link to the next disc in its cell. 64 bytes: one cache line.
#[derive(Clone, Copy, Debug, Default, Serialize, Deserialize)]
struct Disc {
    pos: Vector,
    vel: Vector,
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
    pub boundary_impulse: Vec<Vector>,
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
    /// Whether every position, velocity and (rough discs) spin is finite.
    pub finite: bool,
}

/// Everything the engine holds but its plug-ins: the disc records, the event queue and cells, the clock, the
/// generator and the running totals. [`Simulation`] holds one, and a checkpoint is this, serialised.
#[derive(Clone, Debug, Serialize, Deserialize)]
struct Core {
    domain: DomainInfo,
    discs: Vec<Disc>,
    /// Masses (cold: read only at collisions).
    mass: Vec<f64>,
    /// Time of each disc's last boundary impact (cold: read only at boundary impacts).
    last_boundary: Vec<f64>,
    /// Rough discs: each disc's angular velocity ω (constant in flight; cold: read only at impacts). Empty when
    /// the collision rule is smooth, so a smooth scene neither stores nor reads it.
    spin: Vec<Spin>,
    grid: CellGrid,
    /// Neighbour lists and shells, when the domain asks for them (the grid then holds discs by shell centre and
    /// a disc's crossing is its shell exit).
    lists: Option<NeighbourLists>,
    queue: EventQueue,
    /// Each disc's earliest pair or boundary event and its local time (∞ for none).
    next: Vec<Next>,
    event_time: Vec<f64>,
    /// Each disc's next cell crossing: axis × 2 + (1 if upwards), or `NO_CROSSING`; its time is the queue's when
    /// earlier than `event_time`.
    crossing: Vec<u8>,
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
}

/// A saved engine (see [`Simulation::save`]): its core and each boundary's run-time state.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct EngineState {
    core: Core,
    boundary_states: Vec<Vec<f64>>,
}

impl EngineState {
    /// The simulated time of the saved state.
    pub fn time(&self) -> f64 {
        self.core.epoch + self.core.now
    }
}

/// Events between clock re-basings: per disc, plus a floor for tiny systems.
const REBASE_EVENTS_PER_DISC: u64 = 16;
const REBASE_EVENTS_MIN: u64 = 1024;

/// An event-driven simulation of discs under the free flight `F`: the engine's core state (what [`EngineState`]
/// saves) and its plug-ins.
#[derive(Debug)]
pub struct Simulation<F: FreeFlight> {
    flight: F,
    core: Core,
    rule: Box<dyn CollisionRule>,
    /// The rule's moment-of-inertia factor q when its discs are rough (I = q m R²), read once from the rule.
    inertia: Option<f64>,
    boundaries: Vec<Box<dyn Boundary>>,
    /// The boundaries whose predictions stop at the horizon, so are asked again after a cell crossing.
    cut_by_horizon: Vec<usize>,
    /// The event that produced a non-finite value, if one did.
    fault: Option<String>,
}

/// Indices of the boundaries that look at the prediction horizon.
fn cut_by_horizon(boundaries: &[Box<dyn Boundary>]) -> Vec<usize> {
    (0..boundaries.len()).filter(|&b| !boundaries[b].ignores_horizon()).collect()
}

impl<F: FreeFlight> Simulation<F> {
    /// Build a simulation; the initial state must be free of overlaps and inside every boundary.
    ///
    /// Two equal discs head on: they meet at t = (d − σ)/(2v) and, being elastic, swap velocities.
    ///
    /// ```
    /// use granular::collision::Elastic;
    /// use granular::engine::{Ballistic, Simulation};
    /// use granular::types::{DiscInit, DomainInfo};
    ///
    /// let domain = DomainInfo { length: [10.0; 2], ..Default::default() };
    /// let disc = |x: f64, vx: f64| DiscInit { pos: [x, 5.0], vel: [vx, 0.0], radius: 0.5, mass: 1.0 };
    /// let discs = [disc(3.0, 1.0), disc(7.0, -1.0)];
    /// let mut sim = Simulation::new(Ballistic, domain, &discs, Box::new(Elastic {}), vec![], 1)?;
    /// sim.run(2.0, u64::MAX);
    /// assert_eq!(sim.counters().pair, 1);
    /// assert_eq!(sim.state_of(0).vel, [-1.0, 0.0]);
    /// assert!((sim.state_of(0).pos[0] - 4.0).abs() < 1e-12); // met at t = 1.5 at x = 4.5, then 0.5 back
    /// # Ok::<(), granular::types::BuildError>(())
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
        let shell = domain.neighbour_shell;
        if !(shell >= 0.0 && shell.is_finite()) || (shell > 0.0 && domain.cell_rows.is_some()) {
            return Err(BuildError::BadShell { shell });
        }
        if shell > 0.0 && n > NeighbourLists::MAX_DISCS {
            return Err(BuildError::BadShell { shell });
        }
        let listed = if shell > 0.0 { crate::types::listed_cell_width(shell, max_diameter) } else { max_diameter };
        let width = listed.max(domain.cell_size).max(1e-300);
        for (a, axis) in ['x', 'y', 'z'].into_iter().take(DIM).enumerate() {
            if domain.periodic[a] && domain.length[a] < 3.0 * width {
                return Err(BuildError::PeriodicTooSmall { axis, need: 3.0 * width, got: domain.length[a] });
            }
        }
        let inertia = spin::rough_inertia(rule.as_ref(), &boundaries)?;
        for b in &mut boundaries {
            b.prepare(&domain);
        }
        let mut grid = CellGrid::new(domain.origin, domain.length, domain.periodic, width, n);
        if let Some(rows) = domain.cell_rows {
            grid = grid.graded(rows.base, rows.growth, rows.cap, max_diameter);
        }
        for i in 0..n {
            // Periodic axes: bring every disc into the primary box.
            for a in 0..DIM {
                if domain.periodic[a] {
                    d[i].pos[a] = domain.origin[a] + (d[i].pos[a] - domain.origin[a]).rem_euclid(domain.length[a]);
                }
            }
            let cell = grid.locate(d[i].pos);
            grid.insert(&mut d, i, cell);
        }
        let lists = (shell > 0.0).then(|| {
            let round = domain.gravity.iter().all(|&g| g == 0.0);
            let mut lists = NeighbourLists::new(shell, round, d.iter().map(|d| d.pos).collect(), domain.length);
            lists.build_all(&grid, &d, |d| d.radius);
            lists
        });
        let boundary_count = boundaries.len();
        let core = Core {
            domain,
            discs: d,
            mass,
            last_boundary: vec![f64::NEG_INFINITY; n],
            spin: if inertia.is_some() { vec![Spin::default(); n] } else { vec![] },
            grid,
            lists,
            queue: EventQueue::new(n),
            next: vec![Next::None; n],
            event_time: vec![f64::INFINITY; n],
            crossing: vec![NO_CROSSING; n],
            rng: SimRng::seed_from_u64(seed),
            epoch: 0.0,
            now: 0.0,
            since_rebase: 0,
            counters: Counters {
                boundary_energy: vec![0.0; boundary_count],
                boundary_impulse: vec![ZERO; boundary_count],
                boundary_hits: vec![0; boundary_count],
                ..Counters::default()
            },
            window_start: 0.0,
            window_events: 0,
            time_per_event: f64::NAN,
            collapse: None,
        };
        let cut_by_horizon = cut_by_horizon(&boundaries);
        let mut sim = Simulation { flight, core, rule, inertia, boundaries, cut_by_horizon, fault: None };
        sim.check_initial_state()?;
        for i in 0..n {
            sim.predict(i);
        }
        let width = sim.core.queue.width_from_spread();
        sim.core.queue.rebuild(width);
        // Mean time between the first events, from the spread of the first predictions.
        sim.core.time_per_event = width / queue::EVENTS_PER_BUCKET;
        Ok(sim)
    }

    /// Number of discs.
    pub fn len(&self) -> usize {
        self.core.discs.len()
    }

    /// Whether there are no discs.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Absolute simulated time.
    pub fn time(&self) -> f64 {
        self.core.epoch + self.core.now
    }

    /// Running totals.
    pub fn counters(&self) -> &Counters {
        &self.core.counters
    }

    /// The domain this simulation runs in.
    pub fn domain(&self) -> &DomainInfo {
        &self.core.domain
    }

    /// The boundaries, in scene order.
    pub fn boundaries(&self) -> &[Box<dyn Boundary>] {
        &self.boundaries
    }

    /// The collision rule.
    pub fn rule(&self) -> &dyn CollisionRule {
        self.rule.as_ref()
    }

    /// Radius and mass of disc `i`.
    pub fn radius_mass(&self, i: usize) -> (f64, f64) {
        (self.core.discs[i].radius, self.core.mass[i])
    }

    /// Disc `i` now: position, velocity, radius, mass (computed; no spin, see `angular_velocity`).
    #[inline]
    pub fn state_of(&self, i: usize) -> DiscState {
        let d = &self.core.discs[i];
        let (mut pos, vel) = self.flight.advance(d.pos, d.vel, self.core.now - d.t);
        if self.core.lists.is_some() {
            // A listed disc enters the primary box at its shell exit, up to a shell's width later than a crossing.
            let dom = &self.core.domain;
            for a in (0..DIM).filter(|&a| dom.periodic[a]) {
                pos[a] = dom.origin[a] + (pos[a] - dom.origin[a]).rem_euclid(dom.length[a]);
            }
        }
        DiscState::smooth(pos, vel, d.radius, self.core.mass[i])
    }

    /// Bytes of heap memory held per disc by the engine's data.
    pub fn bytes_per_disc(&self) -> f64 {
        let n = self.len().max(1);
        let records = self.core.discs.capacity() * std::mem::size_of::<Disc>()
            + (self.core.mass.capacity() + self.core.last_boundary.capacity()) * 8
            + self.core.spin.capacity() * std::mem::size_of::<Spin>();
        let events = self.core.next.capacity() * std::mem::size_of::<Next>()
            + self.core.event_time.capacity() * 8
            + self.core.crossing.capacity();
        let lists = self.core.lists.as_ref().map_or(0, NeighbourLists::bytes);
        let total = records + events + self.core.queue.bytes() + self.core.grid.bytes() + lists;
        total as f64 / n as f64
    }

    #[inline(always)]
    pub(super) fn disc_state(&self, i: usize) -> DiscState {
        let d = &self.core.discs;
        DiscState::smooth(d[i].pos, d[i].vel, d[i].radius, self.core.mass[i])
    }

    /// Bring disc `i`'s stored state to the current time.
    #[inline(always)]
    pub(super) fn touch(&mut self, i: usize) {
        let d = &mut self.core.discs;
        let dt = self.core.now - d[i].t;
        if dt != 0.0 {
            let (p, v) = self.flight.advance(d[i].pos, d[i].vel, dt);
            d[i] = Disc { pos: p, vel: v, t: self.core.now, ..d[i] };
        }
    }

    /// Everything the engine holds except its plug-ins' configuration, for a checkpoint: restored with
    /// [`Simulation::restore`], the run continues bit for bit as if never stopped.
    pub fn save(&self) -> EngineState {
        EngineState {
            core: self.core.clone(),
            boundary_states: self.boundaries.iter().map(|b| b.save_state()).collect(),
        }
    }

    /// Rebuild a simulation from a saved state and fresh copies of its rule and boundaries (from the same scene).
    pub fn restore(
        flight: F,
        state: EngineState,
        rule: Box<dyn CollisionRule>,
        mut boundaries: Vec<Box<dyn Boundary>>,
    ) -> Result<Self, RestoreError> {
        let EngineState { core, boundary_states } = state;
        let n = core.discs.len();
        let same = |len: usize| len == n;
        if boundaries.len() != boundary_states.len()
            || !(same(core.mass.len())
                && same(core.last_boundary.len())
                && same(core.next.len())
                && same(core.event_time.len())
                && same(core.crossing.len()))
        {
            return Err(RestoreError::Sizes { discs: n, saved: boundary_states.len(), scene: boundaries.len() });
        }
        if flight.gravity() != core.domain.gravity {
            return Err(RestoreError::Gravity);
        }
        let inertia = rule.inertia();
        let roughness = |rough: bool| if rough { "rough" } else { "smooth" };
        if inertia.is_some() == core.spin.is_empty() || !(core.spin.is_empty() || same(core.spin.len())) {
            return Err(RestoreError::Roughness {
                saved: roughness(!core.spin.is_empty()),
                scene: roughness(inertia.is_some()),
            });
        }
        for (b, s) in boundaries.iter_mut().zip(&boundary_states) {
            b.prepare(&core.domain);
            b.load_state(s);
        }
        let cut_by_horizon = cut_by_horizon(&boundaries);
        Ok(Simulation { flight, core, rule, inertia, boundaries, cut_by_horizon, fault: None })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::boundary::Wall;
    use crate::collision::Elastic;
    use crate::types::Hit;

    fn periodic(l: f64) -> DomainInfo {
        DomainInfo { length: [l, l], periodic: [true, true], ..Default::default() }
    }

    fn disc(pos: Vector, vel: Vector) -> DiscInit {
        DiscInit { pos, vel, radius: 0.5, mass: 1.0 }
    }

    fn elastic_floor() -> Box<dyn Boundary> {
        Box::new(Wall {
            point: [0.0, 0.0],
            normal: [0.0, 1.0],
            restitution: 1.0,
            side: None,
            tangential_restitution: None,
        })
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
        assert_eq!(sim.state_of(0).vel, [-1.0, 0.0]);
        assert_eq!(sim.state_of(1).vel, [1.0, 0.0]);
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
        assert_eq!(sim.state_of(0).vel, [1.0, 0.0]);
    }

    #[test]
    fn disc_bounces_on_a_floor_under_gravity_with_exact_period() {
        let dom = DomainInfo {
            origin: [0.0; 2],
            length: [10.0, 10.0],
            periodic: [true, false],
            gravity: [0.0, -1.0],
            ..Default::default()
        };
        let floor = elastic_floor();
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
        let floor = elastic_floor();
        let mut sim =
            Simulation::new(Gravity { g: [0.0, -1.0] }, dom, &discs, Box::new(Elastic {}), vec![floor], 1).unwrap();
        sim.run(1e4, u64::MAX);
        let p = sim.state_of(0).pos;
        assert!((p[1] - (2.5 + 1e8 - 0.5e8)).abs() < 1e-6, "{p:?}");
    }

    /// A plug-in that breaks: its impacts return NaN velocities.
    #[derive(Clone, Debug, serde::Serialize, serde::Deserialize)]
    struct NanWall(Wall);

    #[typetag::serde(name = "test_nan_wall")]
    impl Boundary for NanWall {
        fn predict(&self, disc: &DiscState, gravity: Vector, now: f64, horizon: f64) -> Hit {
            self.0.predict(disc, gravity, now, horizon)
        }
        fn collide(&mut self, disc: &mut DiscState, _now: f64, _rng: &mut SimRng) {
            disc.vel = [f64::NAN, 0.0];
        }
        fn clearance(&self, pos: Vector, radius: f64, now: f64) -> f64 {
            self.0.clearance(pos, radius, now)
        }
        fn validate(&self, _key: &str, _domain: &DomainInfo) -> Result<(), crate::types::ConfigError> {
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
            ..Default::default()
        };
        let floor: Box<dyn Boundary> = Box::new(NanWall(Wall {
            point: [0.0, 0.0],
            normal: [0.0, 1.0],
            restitution: 1.0,
            side: None,
            tangential_restitution: None,
        }));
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
        assert!(sim.core.epoch > 0.0);
        assert_eq!(sim.time(), 5000.0);
    }
}
