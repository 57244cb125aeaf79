//! Build: a validated [`Scene`] becomes a running [`Simulation`] — placement, velocities, free-flight choice.

use crate::config::{Grow, Particles, Placement, Scene};
use crate::engine::{Audit, Ballistic, CellGrid, EngineState, FreeFlight, Gravity, Halt, NIL, SimView, Simulation};
use crate::output::xyz;
use crate::types::math::{DIM, Spin, Vector, ZERO, add, dot, norm, sub};
use crate::types::{ConfigError, DiscInit, RestoreError, SimRng};
use rand::{RngExt, SeedableRng};
use rand_distr::{Distribution, StandardNormal};

/// Attempts per disc before random placement gives up.
const RANDOM_TRIES: usize = 10_000;

/// Something to do with a built simulation, whatever its free flight (static dispatch inside).
pub trait WithSimulation {
    /// What the action returns.
    type Output;
    /// Do it with `sim`, whose free flight is ballistic or under gravity.
    fn run<F: FreeFlight>(self, sim: Simulation<F>) -> Self::Output;
}

/// Build the scene and hand the simulation to `job`: gravity-free scenes get [`Ballistic`] flight.
pub fn build_and<J: WithSimulation>(scene: &Scene, job: J) -> Result<J::Output, ConfigError> {
    Ok(AnySimulation::build(scene)?.drive(job))
}

/// A built simulation whichever free flight the scene compiled to, for callers that hold one across calls (the
/// Python module): one `match` per call, the event loop inside stays monomorphic.
#[derive(Debug)]
pub enum AnySimulation {
    /// A gravity-free scene.
    Ballistic(Simulation<Ballistic>),
    /// A scene under uniform gravity.
    Gravity(Simulation<Gravity>),
}

impl AnySimulation {
    /// Build `scene` ([`build_and`]) and keep the simulation.
    pub fn build(scene: &Scene) -> Result<AnySimulation, ConfigError> {
        let g = scene.domain.gravity;
        Ok(if g == ZERO {
            AnySimulation::Ballistic(build(scene, Ballistic)?)
        } else {
            AnySimulation::Gravity(build(scene, Gravity { g })?)
        })
    }

    /// Build `scene` around the given discs in place of its placement ([`build_with`]), keeping the simulation.
    pub fn build_with(scene: &Scene, discs: &[DiscInit]) -> Result<AnySimulation, ConfigError> {
        let g = scene.domain.gravity;
        Ok(if g == ZERO {
            AnySimulation::Ballistic(build_with(scene, Ballistic, discs)?)
        } else {
            AnySimulation::Gravity(build_with(scene, Gravity { g }, discs)?)
        })
    }

    /// Rebuild a saved engine of `scene` with fresh copies of its plug-ins; the error says why the state does not fit.
    pub fn restore(scene: &Scene, state: EngineState) -> Result<AnySimulation, RestoreError> {
        let (rule, boundaries) = plugins(scene);
        let g = scene.domain.gravity;
        Ok(if g == ZERO {
            AnySimulation::Ballistic(Simulation::restore(Ballistic, state, rule, boundaries)?)
        } else {
            AnySimulation::Gravity(Simulation::restore(Gravity { g }, state, rule, boundaries)?)
        })
    }

    /// Hand the simulation to `job`, statically dispatched on its free flight.
    pub fn drive<J: WithSimulation>(self, job: J) -> J::Output {
        match self {
            AnySimulation::Ballistic(s) => job.run(s),
            AnySimulation::Gravity(s) => job.run(s),
        }
    }

    /// The read-only view observers get: time, discs, counters, energies.
    pub fn view(&self) -> &dyn SimView {
        match self {
            AnySimulation::Ballistic(s) => s,
            AnySimulation::Gravity(s) => s,
        }
    }

    /// [`Simulation::run`]: to absolute time `until` or `max_events` more events.
    pub fn run(&mut self, until: f64, max_events: u64) -> Halt {
        match self {
            AnySimulation::Ballistic(s) => s.run(until, max_events),
            AnySimulation::Gravity(s) => s.run(until, max_events),
        }
    }

    /// [`Simulation::save`].
    pub fn save(&self) -> EngineState {
        match self {
            AnySimulation::Ballistic(s) => s.save(),
            AnySimulation::Gravity(s) => s.save(),
        }
    }

    /// [`Simulation::audit`].
    pub fn audit(&self) -> Audit {
        match self {
            AnySimulation::Ballistic(s) => s.audit(),
            AnySimulation::Gravity(s) => s.audit(),
        }
    }

    /// [`Simulation::stop_reason`]: why the last run stalled or faulted.
    pub fn stop_reason(&self) -> Option<String> {
        match self {
            AnySimulation::Ballistic(s) => s.stop_reason(),
            AnySimulation::Gravity(s) => s.stop_reason(),
        }
    }
}

/// Build the scene with the given free flight (which must match the scene's gravity).
pub fn build<F: FreeFlight>(scene: &Scene, flight: F) -> Result<Simulation<F>, ConfigError> {
    if flight.gravity() != scene.domain.gravity {
        return Err(ConfigError::invalid(
            "domain.gravity",
            format!("{:?}", scene.domain.gravity),
            format!("the gravity of the requested free flight, {:?}", flight.gravity()),
        ));
    }
    if let Some(grow) = &scene.grow {
        return grown(scene, flight, grow);
    }
    let discs = initial_discs(scene)?;
    let mut sim = build_with(scene, flight, &discs)?;
    if sim.is_rough() {
        for (i, w) in initial_spins(scene, &discs)?.into_iter().enumerate() {
            sim.set_angular_velocity(i, w);
        }
    }
    Ok(sim)
}

/// The scene built as [`Grow`] says: placed at `from` of the radii, melted, grown in steps to the radii.
fn grown<F: FreeFlight>(scene: &Scene, flight: F, grow: &Grow) -> Result<Simulation<F>, ConfigError> {
    let mut shrunk = Scene { grow: None, ..scene.clone() };
    for p in &mut shrunk.particles {
        p.radius *= grow.from;
    }
    let mut sim = build(&shrunk, flight)?;
    let radii: Vec<f64> =
        scene.particles.iter().flat_map(|p| std::iter::repeat_n(p.radius, p.count as usize)).collect();
    let r_max = radii.iter().copied().fold(0.0, f64::max);
    let (o, l, periodic) = (scene.domain.origin, scene.domain.size, scene.domain.periodic_axes());
    let (mut until, mut short) = (grow.melt, radii.len());
    for _ in 0..grow.steps {
        if matches!(sim.run(until, u64::MAX), Halt::Stalled | Halt::Fault) {
            let why = sim.stop_reason().unwrap_or_default();
            return Err(ConfigError::invalid("grow", format!("{grow:?}"), format!("a growth that runs: {why}")));
        }
        let mut discs: Vec<DiscInit> = (0..sim.len())
            .map(|i| {
                let s = sim.state_of(i);
                let wrap = |a: usize| if periodic[a] { o[a] + (s.pos[a] - o[a]).rem_euclid(l[a]) } else { s.pos[a] };
                DiscInit { pos: std::array::from_fn(wrap), vel: s.vel, radius: s.radius, mass: s.mass }
            })
            .collect();
        let mut near = Placed::new(scene, r_max);
        for (i, d) in discs.iter().enumerate() {
            near.add(i, d.pos, scene);
        }
        short = 0;
        for i in 0..discs.len() {
            let DiscInit { pos, radius, .. } = discs[i];
            // The largest radius the neighbours (those before i already grown) and the boundaries allow.
            let mut most = f64::INFINITY;
            near.for_near(&discs, pos, scene, |j, d| most = if j == i { most } else { most.min(d - discs[j].radius) });
            for b in sim.boundaries() {
                most = most.min(radius + b.clearance(pos, radius, sim.time()).min(b.clearance(pos, radius, 0.0)));
            }
            discs[i].radius = (radius + 0.5 * (most - radius).max(0.0)).min(radii[i]);
            short += usize::from(discs[i].radius < radii[i]);
        }
        let spins: Vec<Spin> = (0..discs.len()).filter(|_| sim.is_rough()).map(|i| sim.angular_velocity(i)).collect();
        sim = build_with(scene, flight, &discs)?;
        for (i, w) in spins.into_iter().enumerate() {
            sim.set_angular_velocity(i, w);
        }
        if short == 0 {
            return Ok(sim);
        }
        until = grow.settle;
    }
    Err(ConfigError::invalid(
        "grow.steps",
        grow.steps,
        format!(
            "enough growth steps for every particle to reach its radius ({short} of {} had not): raise grow.steps \
             or grow.settle, or lower the density",
            radii.len()
        ),
    ))
}

/// Rough discs' initial angular velocities, group by group: an XYZ placement's `omega` column, else Gaussian
/// spins of variance T_rot / I (`rotational_temperature`, default 0), drawn from a stream of their own so that
/// positions and velocities are those of the same scene with smooth discs.
pub fn initial_spins(scene: &Scene, discs: &[DiscInit]) -> Result<Vec<Spin>, ConfigError> {
    let q = scene.collision.inertia().unwrap_or(0.0);
    let mut rng = SimRng::seed_from_u64(scene.seed ^ 0x0A1E_5B1D_C0FF_EE00);
    let mut spins = Vec::with_capacity(discs.len());
    for group in &scene.particles {
        let range = spins.len()..spins.len() + group.count as usize;
        if let Placement::Xyz(path) = &group.placement
            && let Some(omega) = xyz::read(&scene.base_dir.join(path)).ok().and_then(|f| f.omega)
        {
            spins.extend(omega);
            continue;
        }
        let t = group.rotational_temperature.unwrap_or(0.0);
        for d in &discs[range] {
            let s = if t > 0.0 { (t / (q * d.mass * d.radius * d.radius)).sqrt() } else { 0.0 };
            #[cfg(not(feature = "dim3"))]
            {
                let g: f64 = StandardNormal.sample(&mut rng);
                spins.push(if t > 0.0 { s * g } else { 0.0 });
            }
            #[cfg(feature = "dim3")]
            spins.push(std::array::from_fn(|_| {
                let g: f64 = StandardNormal.sample(&mut rng);
                if t > 0.0 { s * g } else { 0.0 }
            }));
        }
    }
    Ok(spins)
}

/// Build the scene's domain, rule and boundaries around the given initial discs (in place of its placement).
pub fn build_with<F: FreeFlight>(scene: &Scene, flight: F, discs: &[DiscInit]) -> Result<Simulation<F>, ConfigError> {
    let (rule, boundaries) = plugins(scene);
    Ok(Simulation::new(flight, scene.domain_info(), discs, rule, boundaries, scene.seed)?)
}

/// Fresh copies of the scene's collision rule and boundaries, for the engine.
pub fn plugins(scene: &Scene) -> (Box<dyn crate::collision::CollisionRule>, Vec<Box<dyn crate::boundary::Boundary>>) {
    (scene.collision.clone(), scene.boundary.clone())
}

/// Positions and velocities of every disc, group by group.
pub fn initial_discs(scene: &Scene) -> Result<Vec<DiscInit>, ConfigError> {
    let mut rng = SimRng::seed_from_u64(scene.seed ^ 0x5DEE_CE66_D1CE_5EED);
    let mut placed: Vec<DiscInit> = Vec::with_capacity(scene.disc_count() as usize);
    let r_max = scene.particles.iter().map(|p| p.radius).fold(0.0, f64::max);
    let mut hash = Placed::new(scene, r_max);
    for (k, group) in scene.particles.iter().enumerate() {
        let region = Region {
            key: format!("particles[{k}]"),
            explicit: group.region.is_some(),
            corners: group.region.unwrap_or([scene.domain.origin, add(scene.domain.origin, scene.domain.size)]),
        };
        let start = placed.len();
        let mut from_file_velocities = false;
        match &group.placement {
            Placement::Lattice => place_lattice(group, &region, &mut placed)?,
            Placement::Hexagonal => place_hexagonal(group, &region, &mut placed)?,
            #[cfg(feature = "dim3")]
            Placement::Fcc => place_hexagonal(group, &region, &mut placed)?,
            Placement::Random => place_random(scene, group, &region, &mut hash, &mut rng, &mut placed)?,
            Placement::Xyz(path) => from_file_velocities = place_from_xyz(scene, group, &region, path, &mut placed)?,
        }
        if !from_file_velocities {
            thermalise(&mut placed[start..], group.temperature, &mut rng);
        }
        if let Some(v) = group.velocity {
            for d in &mut placed[start..] {
                d.vel = add(d.vel, v);
            }
        }
    }
    Ok(placed)
}

/// The rectangle a particle group is placed in, and the key its errors name.
struct Region {
    /// `particles[k]`.
    key: String,
    /// Whether the group gave its own region (otherwise the whole domain).
    explicit: bool,
    /// Lower and upper corners.
    corners: [Vector; 2],
}

impl Region {
    fn key(&self, field: &str) -> String {
        format!("{}.{field}", self.key)
    }

    fn width(&self) -> Vector {
        let [lo, hi] = self.corners;
        sub(hi, lo)
    }
}

/// A square lattice of `group.count` sites filling the region, its aspect ratio near the region's (spheres: a
/// simple cubic one).
fn place_lattice(group: &Particles, region: &Region, placed: &mut Vec<DiscInit>) -> Result<(), ConfigError> {
    let (r, n, lo, w) = (group.radius, group.count as usize, region.corners[0], region.width());
    #[cfg(feature = "dim3")]
    {
        let most: [usize; 3] = std::array::from_fn(|a| (w[a] / (2.0 * r)).floor() as usize);
        let Some(count) = lattice_counts(n, w, 1, |k| k.iter().zip(&most).all(|(k, m)| k <= m)) else {
            return Err(ConfigError::invalid(
                region.key("count"),
                n,
                format!(
                    "at most {} spheres of radius {r} on a cubic lattice in a {} × {} × {} region",
                    most.iter().product::<usize>(),
                    w[0],
                    w[1],
                    w[2]
                ),
            ));
        };
        let a: Vector = std::array::from_fn(|k| w[k] / count[k] as f64);
        for s in 0..n {
            let ijk = [s % count[0], (s / count[0]) % count[1], s / (count[0] * count[1])];
            let pos = std::array::from_fn(|k| lo[k] + (ijk[k] as f64 + 0.5) * a[k]);
            placed.push(DiscInit { pos, vel: ZERO, radius: r, mass: group.mass });
        }
        Ok(())
    }
    #[cfg(not(feature = "dim3"))]
    {
        let most = [(w[0] / (2.0 * r)).floor(), (w[1] / (2.0 * r)).floor()];
        if most[0] * most[1] < n as f64 {
            return Err(ConfigError::invalid(
                region.key("count"),
                n,
                format!(
                    "at most {} discs of radius {r} on a lattice in a {} × {} region",
                    most[0] * most[1],
                    w[0],
                    w[1]
                ),
            ));
        }
        let (mx, my) = (most[0] as usize, most[1] as usize);
        let mut nx = ((n as f64 * w[0] / w[1]).sqrt().ceil() as usize).clamp(1, mx);
        let mut ny = n.div_ceil(nx);
        if ny > my {
            ny = my;
            nx = n.div_ceil(ny);
        }
        let a = [w[0] / nx as f64, w[1] / ny as f64];
        for s in 0..n {
            let (ix, iy) = (s % nx, s / nx);
            let pos = [lo[0] + (ix as f64 + 0.5) * a[0], lo[1] + (iy as f64 + 0.5) * a[1]];
            placed.push(DiscInit { pos, vel: ZERO, radius: r, mass: group.mass });
        }
        Ok(())
    }
}

/// Spheres: unit cells per axis for `n` sites, `per_cell` to a cell, the cells as near cubic as the region
/// allows — each axis's side over the cube root of the volume per cell, rounded, then the axis whose cells are
/// longest gets one more until they hold `n` sites — if `fits` accepts them.
#[cfg(feature = "dim3")]
fn lattice_counts(n: usize, w: Vector, per_cell: usize, fits: impl Fn(&[usize; 3]) -> bool) -> Option<[usize; 3]> {
    let side = (w[0] * w[1] * w[2] / n.div_ceil(per_cell) as f64).cbrt();
    let mut count: [usize; 3] = std::array::from_fn(|a| ((w[a] / side).round() as usize).max(1));
    while count.iter().product::<usize>() * per_cell < n {
        let longest = (0..3).max_by(|&a, &b| (w[a] / count[a] as f64).total_cmp(&(w[b] / count[b] as f64)))?;
        count[longest] += 1;
    }
    fits(&count).then_some(count)
}

/// Rows of `nx` sites, alternate rows shifted by half a spacing; `nx` from the ideal aspect ratio. Spheres: the
/// face-centred cubic lattice (its (111) planes are the discs' triangular lattice), four sites per unit cell, the
/// cells as near cubic as the region allows, so that N = 4k³ fills a periodic cube exactly.
fn place_hexagonal(group: &Particles, region: &Region, placed: &mut Vec<DiscInit>) -> Result<(), ConfigError> {
    let (r, n, lo, w) = (group.radius, group.count as usize, region.corners[0], region.width());
    #[cfg(feature = "dim3")]
    {
        // Nearest sites are half a face diagonal apart.
        let spacing = |c: &[usize; 3]| {
            let a: [f64; 3] = std::array::from_fn(|k| w[k] / c[k] as f64);
            (0..3).flat_map(|i| (i + 1..3).map(move |j| 0.5 * a[i].hypot(a[j]))).fold(f64::INFINITY, f64::min)
        };
        let fits = |c: &[usize; 3]| spacing(c) >= 2.0 * r * (1.0 - 1e-12);
        let Some(count) = lattice_counts(n, w, 4, fits) else {
            return Err(ConfigError::invalid(
                region.key("count"),
                n,
                format!(
                    "fewer spheres: a face-centred cubic lattice of {n} spheres of radius {r} does not fit a \
                     {} × {} × {} region",
                    w[0], w[1], w[2]
                ),
            ));
        };
        let a: Vector = std::array::from_fn(|k| w[k] / count[k] as f64);
        const BASIS: [[f64; 3]; 4] = [[0.25, 0.25, 0.25], [0.75, 0.75, 0.25], [0.75, 0.25, 0.75], [0.25, 0.75, 0.75]];
        for s in 0..n {
            let cell = s / 4;
            let ijk = [cell % count[0], (cell / count[0]) % count[1], cell / (count[0] * count[1])];
            let b = BASIS[s % 4];
            let pos = std::array::from_fn(|k| lo[k] + (ijk[k] as f64 + b[k]) * a[k]);
            placed.push(DiscInit { pos, vel: ZERO, radius: r, mass: group.mass });
        }
        Ok(())
    }
    #[cfg(not(feature = "dim3"))]
    {
        let ideal = (n as f64 * w[0] * (3f64.sqrt() / 2.0) / w[1]).sqrt();
        let nx = (ideal.round() as usize).max(1);
        let ny = n.div_ceil(nx).next_multiple_of(2);
        let a = [w[0] / nx as f64, w[1] / ny as f64];
        let closest = a[0].min((0.25 * a[0] * a[0] + a[1] * a[1]).sqrt());
        if closest < 2.0 * r * (1.0 - 1e-12) {
            return Err(ConfigError::invalid(
                region.key("count"),
                n,
                format!(
                    "fewer discs: a hexagonal lattice of {n} discs of radius {r} in a {} × {} region has sites \
                 {closest:.6} apart (needs {})",
                    w[0],
                    w[1],
                    2.0 * r
                ),
            ));
        }
        for s in 0..n {
            let (ix, iy) = (s % nx, s / nx);
            let shift = if iy % 2 == 1 { 0.5 } else { 0.0 };
            let pos = [lo[0] + (ix as f64 + 0.25 + shift) * a[0], lo[1] + (iy as f64 + 0.5) * a[1]];
            placed.push(DiscInit { pos, vel: ZERO, radius: r, mass: group.mass });
        }
        Ok(())
    }
}

/// Random sequential addition: up to [`RANDOM_TRIES`] uniform positions per disc, the first free one kept.
fn place_random(
    scene: &Scene,
    group: &Particles,
    region: &Region,
    hash: &mut Placed,
    rng: &mut SimRng,
    placed: &mut Vec<DiscInit>,
) -> Result<(), ConfigError> {
    let (r, n, [lo, hi]) = (group.radius, group.count as usize, region.corners);
    let periodic = scene.domain.periodic_axes();
    let margin = |a: usize| {
        if periodic[a] && !region.explicit { 0.0 } else { r }
    };
    let span: [(f64, f64); DIM] = std::array::from_fn(|a| (lo[a] + margin(a), hi[a] - margin(a)));
    if span.iter().any(|s| s.1 < s.0) {
        return Err(ConfigError::invalid(region.key("radius"), r, "a radius that fits inside the region"));
    }
    for _ in 0..n {
        let free = (0..RANDOM_TRIES).find_map(|_| {
            let pos: Vector = std::array::from_fn(|a| span[a].0 + rng.random::<f64>() * (span[a].1 - span[a].0));
            hash.is_free(placed, pos, r, scene).then_some(pos)
        });
        let Some(pos) = free else {
            let volume: f64 = region.width().iter().product();
            #[cfg(not(feature = "dim3"))]
            let (phi, what, jam) = (n as f64 * std::f64::consts::PI * r * r / volume, "area", 0.547);
            #[cfg(feature = "dim3")]
            let (phi, what, jam) = (n as f64 * 4.0 / 3.0 * std::f64::consts::PI * r * r * r / volume, "volume", 0.385);
            return Err(ConfigError::invalid(
                region.key("count"),
                n,
                format!(
                    "fewer discs: random placement failed after {RANDOM_TRIES} tries at {what} fraction {phi:.3} \
                     (random addition jams near {jam}); use placement = \"lattice\""
                ),
            ));
        };
        hash.add(placed.len(), pos, scene);
        placed.push(DiscInit { pos, vel: ZERO, radius: r, mass: group.mass });
    }
    Ok(())
}

/// Positions (and velocities and radii where the file has them) from an extended-XYZ file; returns whether the
/// file gave velocities.
fn place_from_xyz(
    scene: &Scene,
    group: &Particles,
    region: &Region,
    path: &std::path::Path,
    placed: &mut Vec<DiscInit>,
) -> Result<bool, ConfigError> {
    let n = group.count as usize;
    let full = scene.base_dir.join(path);
    let frame = xyz::read(&full)
        .map_err(|e| ConfigError::invalid(region.key("placement.xyz"), full.display(), e.to_string()))?;
    if frame.pos.len() != n {
        return Err(ConfigError::invalid(
            region.key("count"),
            n,
            format!("the number of discs in {} ({})", full.display(), frame.pos.len()),
        ));
    }
    if frame.omega.is_some() && scene.collision.inertia().is_none() {
        return Err(ConfigError::invalid(
            region.key("placement.xyz"),
            full.display(),
            "a file without an `omega` column: the collision rule's discs are smooth, so spins cannot be set \
             (choose a rough rule, or drop the column)",
        ));
    }
    for s in 0..n {
        placed.push(DiscInit {
            pos: frame.pos[s],
            vel: frame.vel.as_ref().map_or(ZERO, |v| v[s]),
            radius: frame.radius.as_ref().map_or(group.radius, |r| r[s]),
            mass: group.mass,
        });
    }
    Ok(frame.vel.is_some())
}

/// Gaussian velocities of variance T/m per component; for two or more discs the mean is removed and the spread
/// rescaled so that Σ m v² / (2n) = T exactly.
fn thermalise(discs: &mut [DiscInit], temperature: f64, rng: &mut SimRng) {
    for d in discs.iter_mut() {
        let s = (temperature / d.mass).sqrt();
        d.vel = std::array::from_fn(|_| {
            let g: f64 = StandardNormal.sample(rng);
            s * g
        });
    }
    if discs.len() < 2 {
        return;
    }
    let mass: f64 = discs.iter().map(|d| d.mass).sum();
    let mut p = ZERO;
    for d in discs.iter() {
        for (p, v) in p.iter_mut().zip(d.vel) {
            *p += d.mass * v;
        }
    }
    let mut twice_ke = 0.0;
    for d in discs.iter_mut() {
        for (v, p) in d.vel.iter_mut().zip(p) {
            *v -= p / mass;
        }
        twice_ke += d.mass * dot(d.vel, d.vel);
    }
    let measured = twice_ke / (DIM as f64 * discs.len() as f64);
    if measured > 0.0 {
        let scale = (temperature / measured).sqrt();
        for d in discs.iter_mut() {
            for v in &mut d.vel {
                *v *= scale;
            }
        }
    }
}

/// The randomly placed discs in the engine's cell grid (cells no narrower than the largest diameter), for the
/// overlap checks of random placement.
struct Placed {
    grid: CellGrid,
    /// Each placed disc's link in its cell's list.
    links: Vec<u32>,
}

impl Placed {
    fn new(scene: &Scene, r_max: f64) -> Placed {
        let n = scene.disc_count() as usize;
        let volume: f64 = scene.domain.size.iter().product();
        // No narrower than a diameter (every overlap within the 3 × 3 cells), and at most about 4 cells per disc
        // plus 10⁶ however small the discs or large the box.
        let per_cell = volume / (4 * n + 1_000_000) as f64;
        let width = (2.0 * r_max).max(if DIM == 2 { per_cell.sqrt() } else { per_cell.cbrt() });
        let grid = CellGrid::new(scene.domain.origin, scene.domain.size, scene.domain.periodic_axes(), width, n);
        Placed { grid, links: vec![NIL; n] }
    }

    /// The cell of `pos`, wrapped into the box along periodic axes (beyond the box otherwise: the edge cell).
    fn cell(&self, pos: Vector, scene: &Scene) -> crate::engine::Cell {
        let (o, l, periodic) = (scene.domain.origin, scene.domain.size, scene.domain.periodic_axes());
        let wrap = |a: usize| if periodic[a] { o[a] + (pos[a] - o[a]).rem_euclid(l[a]) } else { pos[a] };
        self.grid.locate(std::array::from_fn(wrap))
    }

    fn add(&mut self, i: usize, pos: Vector, scene: &Scene) {
        let cell = self.cell(pos, scene);
        self.grid.insert(&mut self.links, i, cell);
    }

    /// Whether a disc of radius `r` at `pos` overlaps none of the placed discs (minimum-image distances).
    fn is_free(&self, placed: &[DiscInit], pos: Vector, r: f64, scene: &Scene) -> bool {
        let mut free = true;
        self.for_near(placed, pos, scene, |j, distance| free &= distance >= r + placed[j].radius);
        free
    }

    /// `visit(j, distance)` for each placed disc `j` in the cells around `pos` (the minimum-image distance of their
    /// centres).
    fn for_near(&self, placed: &[DiscInit], pos: Vector, scene: &Scene, mut visit: impl FnMut(usize, f64)) {
        let (periodic, size) = (scene.domain.periodic_axes(), scene.domain.size);
        let image = |a: usize, d: f64| crate::types::minimum_image(d, size[a], periodic[a]);
        self.grid.stencil(self.cell(pos, scene)).for_each(|flat, _| {
            self.grid.for_each_member(flat, &self.links, |j, _| {
                let q = placed[j];
                let d: Vector = std::array::from_fn(|a| image(a, pos[a] - q.pos[a]));
                visit(j, norm(d));
            });
        });
    }
}
