//! Driven bases (`docs/model.md`, "Base models"): a flat base through `point` with inward normal `normal` (default: the floor
//! y = 0), which gives energy to the discs that hit it. Every base takes the same placement keys, and the vibrating
//! and stochastic ones the same `amplitude` and `omega`, so a scene swaps bases by changing `type` alone.

use super::wall::{
    check_tangential, dot, moving_wall_impact, plane_clearance, plane_hit, reflect, rub, set_normal_velocity, unit,
    validate_plane,
};
use super::{Base, Boundary, DiscState, DomainInfo, Drive, Hit, SinusoidContact, advance_phase, check_given, fill};
use crate::types::math::{UNIT_UP, Vector, ZERO};
use crate::types::{BaseLaw, ConfigError, SimRng, check_positive, check_range};
use rand::RngExt;
use serde::{Deserialize, Serialize};
use std::f64::consts::TAU;

/// [`Base::plane`] and [`Base::set_plane`] of a base with `point` and `normal` fields.
macro_rules! placed_by_fields {
    () => {
        fn plane(&self) -> (Vector, Vector) {
            (self.point, self.normal)
        }
        fn set_plane(&mut self, (point, normal): (Vector, Vector)) {
            (self.point, self.normal) = (point, normal);
        }
    };
}

/// A base's [`Boundary::as_base`] and [`Boundary::as_base_mut`]: itself.
macro_rules! is_a_base {
    () => {
        fn as_base(&self) -> Option<&dyn Base> {
            Some(self)
        }
        fn as_base_mut(&mut self) -> Option<&mut dyn Base> {
            Some(self)
        }
    };
}

fn up() -> Vector {
    UNIT_UP
}

/// Roundoff scale of a contact search near this base.
fn tolerance(point: Vector, normal: Vector, disc: &DiscState, amplitude: f64) -> f64 {
    16.0 * f64::EPSILON * (1.0 + dot(disc.pos, normal).abs() + dot(point, normal).abs() + amplitude + disc.radius)
}

fn validate_drive(key: &str, amplitude: f64, omega: f64, restitution: f64) -> Result<(), ConfigError> {
    check_given(&format!("{key}.amplitude"), amplitude)?;
    check_given(&format!("{key}.omega"), omega)?;
    check_range(&format!("{key}.amplitude"), amplitude, 0.0, f64::MAX)?;
    check_positive(&format!("{key}.omega"), omega)?;
    check_range(&format!("{key}.restitution"), restitution, 0.0, 1.0)
}

/// The exact sinusoidal base: surface at a sin(ωt + φ) along the normal; impacts in the wall frame,
/// v_n' = V_w − e_w (v_n − V_w) with V_w = aω cos(ωt + φ). Contacts are found by [`SinusoidContact::earliest`],
/// the earliest root for any amplitude and frequency, repeated hits within one wall period included.
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct VibratingBase {
    /// A point on the base's mean plane (default the origin).
    #[serde(default)]
    pub point: Vector,
    /// Unit normal pointing into the discs' side (default up, `[0, 1]`).
    #[serde(default = "up")]
    pub normal: Vector,
    /// Amplitude a ≥ 0 (a scenario's base: the drive's unless given).
    #[serde(default = "super::unset", skip_serializing_if = "super::is_unset")]
    pub amplitude: f64,
    /// Radian frequency ω > 0 (a scenario's base: the drive's unless given).
    #[serde(default = "super::unset", skip_serializing_if = "super::is_unset")]
    pub omega: f64,
    /// Phase φ at t = 0.
    #[serde(default)]
    pub phase: f64,
    /// Restitution of disc–base impacts, e_w.
    #[serde(default = "crate::types::one")]
    pub restitution: f64,
    /// Rough discs: tangential restitution β_w ∈ [−1, 1] of an impact (absent: smooth). Needs a rough rule.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tangential_restitution: Option<f64>,
    /// Run-time state, not a key: ωt + φ at local time 0 (moves with clock re-basing, kept in [0, 2π)); `prepare`
    /// sets it from `phase`, so a value given here is replaced (public so that `..VibratingBase::default()`
    /// builds a base outside this crate).
    #[serde(skip)]
    pub clock_phase: f64,
}

impl VibratingBase {
    fn theta(&self, now: f64) -> f64 {
        self.omega * now + self.clock_phase
    }
}

impl Default for VibratingBase {
    /// At the origin, facing up, elastic, smooth, phase 0; amplitude and frequency [`unset`](super::unset).
    fn default() -> Self {
        VibratingBase {
            point: ZERO,
            normal: up(),
            amplitude: super::unset(),
            omega: super::unset(),
            phase: 0.0,
            restitution: 1.0,
            tangential_restitution: None,
            clock_phase: 0.0,
        }
    }
}

/// A sinusoidal wall's law.
fn vibration_law(amplitude: f64, omega: f64, restitution: f64, flux_weighted: bool) -> BaseLaw {
    BaseLaw::Moving { speed: amplitude * omega, sinusoid: true, flux_weighted, restitution }
}

/// A vibrating base takes the drive's amplitude and frequency; its surface dips to −a.
impl Base for VibratingBase {
    fn take_drive(&mut self, drive: &Drive) {
        fill(&mut self.amplitude, drive.amplitude);
        fill(&mut self.omega, drive.omega);
    }
    placed_by_fields!();
    fn law(&self) -> BaseLaw {
        vibration_law(self.amplitude, self.omega, self.restitution, true)
    }
    fn lowest(&self, drive: &Drive) -> f64 {
        -drive.amplitude
    }
    fn shift_clock(&mut self, elapsed: f64) {
        advance_phase(&mut self.phase, self.omega, elapsed)
    }
    fn restitution_mut(&mut self) -> Option<&mut f64> {
        Some(&mut self.restitution)
    }
    fn tangential_restitution_mut(&mut self) -> Option<&mut Option<f64>> {
        Some(&mut self.tangential_restitution)
    }
}

#[typetag::serde(name = "vibrating_base")]
impl Boundary for VibratingBase {
    fn predict(&self, disc: &DiscState, gravity: Vector, now: f64, horizon: f64) -> Hit {
        if self.amplitude == 0.0 {
            return plane_hit(self.point, self.normal, disc, gravity);
        }
        let contact = SinusoidContact {
            c0: plane_clearance(self.point, self.normal, disc.pos, disc.radius),
            c1: dot(disc.vel, self.normal),
            c2: dot(gravity, self.normal),
            amplitude: self.amplitude,
            omega: self.omega,
            phase: self.theta(now),
        };
        contact.earliest(horizon, tolerance(self.point, self.normal, disc, self.amplitude))
    }

    fn ignores_horizon(&self) -> bool {
        self.amplitude == 0.0
    }

    fn collide(&mut self, disc: &mut DiscState, now: f64, _rng: &mut SimRng) {
        let wall = self.amplitude * self.omega * self.theta(now).cos();
        reflect(disc, self.normal, wall, self.restitution);
        rub(disc, self.normal, self.tangential_restitution);
    }

    fn is_rough(&self) -> bool {
        self.tangential_restitution.is_some()
    }

    fn clearance(&self, pos: Vector, radius: f64, now: f64) -> f64 {
        plane_clearance(self.point, unit(self.normal), pos, radius) - self.amplitude * self.theta(now).sin()
    }

    fn validate(&self, key: &str, _domain: &DomainInfo) -> Result<(), ConfigError> {
        validate_plane(key, self.point, self.normal)?;
        validate_drive(key, self.amplitude, self.omega, self.restitution)?;
        check_tangential(key, self.tangential_restitution)
    }

    is_a_base!();

    fn prepare(&mut self, _domain: &DomainInfo) {
        self.normal = unit(self.normal);
        self.clock_phase = self.phase.rem_euclid(TAU);
    }

    fn rebase(&mut self, dt: f64) {
        self.clock_phase = (self.clock_phase + self.omega * dt).rem_euclid(TAU);
    }

    fn save_state(&self) -> Vec<f64> {
        vec![self.clock_phase]
    }

    fn load_state(&mut self, state: &[f64]) {
        if let Some(&phase) = state.first() {
            self.clock_phase = phase;
        }
    }

    fn drive(&self) -> Option<Drive> {
        Some(Drive::of_vibration(self.amplitude, self.omega))
    }

    fn label(&self) -> String {
        format!("vibrating_base a={} ω={}", self.amplitude, self.omega)
    }
}

/// The vibrating base in its small-amplitude limit (a → 0 at fixed aω): the base stays at its mean plane and
/// discs hit it there, but the wall's velocity at each contact is that of the sinusoid, with the contacts inside
/// one wall period (first contact from the band's top, repeated hits) resolved in the scaled geometry where
/// gravity and the disc's displacement are negligible over a period. Same keys as [`VibratingBase`].
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(transparent)]
pub struct VibratingBaseSmallAmplitude(pub VibratingBase);

/// Contacts resolved per impact on the small-amplitude base before the disc is let go.
const MAX_REPEATED_HITS: usize = 64;

/// The small-amplitude base takes the exact one's drive (amplitude and frequency); the grid starts at −a for it
/// too.
impl Base for VibratingBaseSmallAmplitude {
    fn take_drive(&mut self, drive: &Drive) {
        self.0.take_drive(drive)
    }
    fn plane(&self) -> (Vector, Vector) {
        self.0.plane()
    }
    fn set_plane(&mut self, plane: (Vector, Vector)) {
        self.0.set_plane(plane)
    }
    fn law(&self) -> BaseLaw {
        self.0.law()
    }
    fn lowest(&self, drive: &Drive) -> f64 {
        self.0.lowest(drive)
    }
    fn shift_clock(&mut self, elapsed: f64) {
        self.0.shift_clock(elapsed)
    }
    fn restitution_mut(&mut self) -> Option<&mut f64> {
        self.0.restitution_mut()
    }
    fn tangential_restitution_mut(&mut self) -> Option<&mut Option<f64>> {
        self.0.tangential_restitution_mut()
    }
}

#[typetag::serde(name = "vibrating_base_small_amplitude")]
impl Boundary for VibratingBaseSmallAmplitude {
    fn predict(&self, disc: &DiscState, gravity: Vector, _now: f64, _horizon: f64) -> Hit {
        plane_hit(self.0.point, self.0.normal, disc, gravity)
    }

    fn ignores_horizon(&self) -> bool {
        true
    }

    fn collide(&mut self, disc: &mut DiscState, now: f64, _rng: &mut SimRng) {
        let base = &self.0;
        let (a, w) = (base.amplitude, base.omega);
        let mut vn = dot(disc.vel, base.normal);
        if a == 0.0 || vn >= 0.0 {
            reflect(disc, base.normal, 0.0, base.restitution);
            rub(disc, base.normal, base.tangential_restitution);
            return;
        }
        // Scaled geometry: the disc, at phase θ₀ on the mean plane, entered the band's top a/|v_n| earlier.
        let theta0 = base.theta(now);
        let mut contact =
            SinusoidContact { c0: a, c1: vn, c2: 0.0, amplitude: a, omega: w, phase: theta0 - w * a / -vn };
        for _ in 0..MAX_REPEATED_HITS {
            let horizon = 2.0 * TAU / w + 2.0 * a / vn.abs().max(f64::MIN_POSITIVE);
            let Hit::At(x) = contact.earliest(horizon, 16.0 * f64::EPSILON * a) else { break };
            let theta = w * x + contact.phase;
            vn = moving_wall_impact(vn, a * w * theta.cos(), disc.restitution(base.restitution));
            contact = SinusoidContact { c0: a * theta.sin(), c1: vn, c2: 0.0, amplitude: a, omega: w, phase: theta };
        }
        set_normal_velocity(disc, base.normal, vn.abs());
        rub(disc, base.normal, base.tangential_restitution);
    }

    fn is_rough(&self) -> bool {
        self.0.tangential_restitution.is_some()
    }

    fn clearance(&self, pos: Vector, radius: f64, _now: f64) -> f64 {
        plane_clearance(self.0.point, unit(self.0.normal), pos, radius)
    }

    fn validate(&self, key: &str, domain: &DomainInfo) -> Result<(), ConfigError> {
        self.0.validate(key, domain)
    }

    is_a_base!();

    fn prepare(&mut self, domain: &DomainInfo) {
        self.0.prepare(domain)
    }

    fn rebase(&mut self, dt: f64) {
        self.0.rebase(dt)
    }

    fn save_state(&self) -> Vec<f64> {
        vec![self.0.clock_phase]
    }

    fn load_state(&mut self, state: &[f64]) {
        if let Some(&phase) = state.first() {
            self.0.clock_phase = phase;
        }
    }

    fn drive(&self) -> Option<Drive> {
        self.0.drive()
    }

    fn label(&self) -> String {
        format!("vibrating_base_small_amplitude a={} ω={}", self.0.amplitude, self.0.omega)
    }
}

/// How a stochastic base draws its wall velocity.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Weighting {
    /// The distribution a vibrating wall has at collision: arcsine weighted by the relative speed |v_n| + U.
    #[default]
    Flux,
    /// `"none"`: the plain arcsine distribution of a sinusoid's velocity among approaching walls, unweighted by
    /// the impact speed.
    None,
}

/// A fixed base whose velocity U at each impact is random: U = aω cos(2πu₁), accepted (flux weighting) if
/// u₂ (|v_n| + aω) < |v_n| + U. Impacts repeat while the disc would still move into the base.
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StochasticBase {
    /// A point on the base's mean plane (default the origin).
    #[serde(default)]
    pub point: Vector,
    /// Unit normal pointing into the discs' side (default up, `[0, 1]`).
    #[serde(default = "up")]
    pub normal: Vector,
    /// Amplitude a > 0 of the base motion whose velocities are drawn (a scenario's base: the drive's unless given).
    #[serde(default = "super::unset", skip_serializing_if = "super::is_unset")]
    pub amplitude: f64,
    /// Angular frequency ω > 0 of that motion (a scenario's base: the drive's unless given).
    #[serde(default = "super::unset", skip_serializing_if = "super::is_unset")]
    pub omega: f64,
    /// How U is drawn: `"flux"` (weighted by the relative impact speed, the default) or `"none"` (the plain
    /// arcsine distribution, unweighted).
    #[serde(default)]
    pub weighting: Weighting,
    /// Restitution e_w of the impact in the base's frame (default 1).
    #[serde(default = "crate::types::one")]
    pub restitution: f64,
    /// Rough discs: tangential restitution β_w ∈ [−1, 1] of an impact (absent: smooth). Needs a rough rule.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tangential_restitution: Option<f64>,
}

impl StochasticBase {
    fn draw(&self, vn: f64, rng: &mut SimRng) -> f64 {
        let peak = self.amplitude * self.omega;
        loop {
            let u = peak * (TAU * rng.random::<f64>()).cos();
            let accept = match self.weighting {
                Weighting::Flux => rng.random::<f64>() * (peak - vn) < u - vn,
                Weighting::None => u > vn,
            };
            if accept {
                return u;
            }
        }
    }
}

impl Default for StochasticBase {
    /// At the origin, facing up, flux-weighted, elastic and smooth; amplitude and frequency
    /// [`unset`](super::unset), for a scenario's drive to give.
    fn default() -> Self {
        StochasticBase {
            point: ZERO,
            normal: up(),
            amplitude: super::unset(),
            omega: super::unset(),
            weighting: Weighting::Flux,
            restitution: 1.0,
            tangential_restitution: None,
        }
    }
}

/// A stochastic base takes the vibration's amplitude and frequency; its law is the vibrating base's, flux
/// weighted unless `weighting = "none"`.
impl Base for StochasticBase {
    fn take_drive(&mut self, drive: &Drive) {
        fill(&mut self.amplitude, drive.amplitude);
        fill(&mut self.omega, drive.omega);
    }
    placed_by_fields!();
    fn law(&self) -> BaseLaw {
        vibration_law(self.amplitude, self.omega, self.restitution, self.weighting != Weighting::None)
    }
    fn restitution_mut(&mut self) -> Option<&mut f64> {
        Some(&mut self.restitution)
    }
    fn tangential_restitution_mut(&mut self) -> Option<&mut Option<f64>> {
        Some(&mut self.tangential_restitution)
    }
}

#[typetag::serde(name = "stochastic_base")]
impl Boundary for StochasticBase {
    fn predict(&self, disc: &DiscState, gravity: Vector, _now: f64, _horizon: f64) -> Hit {
        plane_hit(self.point, self.normal, disc, gravity)
    }

    fn ignores_horizon(&self) -> bool {
        true
    }

    fn collide(&mut self, disc: &mut DiscState, _now: f64, rng: &mut SimRng) {
        let mut vn = dot(disc.vel, self.normal);
        for _ in 0..MAX_REPEATED_HITS {
            if vn > 0.0 || self.amplitude == 0.0 {
                break;
            }
            let u = self.draw(vn, rng);
            vn = moving_wall_impact(vn, u, disc.restitution(self.restitution));
        }
        set_normal_velocity(disc, self.normal, vn.abs());
        rub(disc, self.normal, self.tangential_restitution);
    }

    fn is_rough(&self) -> bool {
        self.tangential_restitution.is_some()
    }

    fn clearance(&self, pos: Vector, radius: f64, _now: f64) -> f64 {
        plane_clearance(self.point, unit(self.normal), pos, radius)
    }

    fn validate(&self, key: &str, _domain: &DomainInfo) -> Result<(), ConfigError> {
        validate_plane(key, self.point, self.normal)?;
        validate_drive(key, self.amplitude, self.omega, self.restitution)?;
        check_tangential(key, self.tangential_restitution)
    }

    is_a_base!();

    fn prepare(&mut self, _domain: &DomainInfo) {
        self.normal = unit(self.normal);
    }

    fn drive(&self) -> Option<Drive> {
        Some(Drive::of_vibration(self.amplitude, self.omega))
    }

    fn label(&self) -> String {
        format!("stochastic_base aω={} weighting={:?}", self.amplitude * self.omega, self.weighting)
    }
}

/// A wall at temperature T_w: every disc leaves with a wall Maxwellian, normal speed √(−2 (T_w/m) ln u)
/// (flux-weighted, Rayleigh) and tangential velocity Gaussian of variance T_w/m; a rough disc also with a spin
/// Gaussian of variance T_w/I.
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ThermalBase {
    /// A point on the base's mean plane (default the origin).
    #[serde(default)]
    pub point: Vector,
    /// Unit normal pointing into the discs' side (default up, `[0, 1]`).
    #[serde(default = "up")]
    pub normal: Vector,
    /// Wall temperature T_w ≥ 0 (a scenario's base: the drive's thermal equivalent unless given).
    #[serde(default = "super::unset", skip_serializing_if = "super::is_unset")]
    pub temperature: f64,
}

impl Default for ThermalBase {
    /// At the origin, facing up; temperature [`unset`](super::unset), for a scenario's drive to give.
    fn default() -> Self {
        ThermalBase { point: ZERO, normal: up(), temperature: super::unset() }
    }
}

/// A thermal base takes the drive's temperature (a scenario's T_ref); it has no restitution.
impl Base for ThermalBase {
    fn take_drive(&mut self, drive: &Drive) {
        fill(&mut self.temperature, drive.temperature);
    }
    placed_by_fields!();
    fn law(&self) -> BaseLaw {
        BaseLaw::Thermal { temperature: self.temperature }
    }
}

#[typetag::serde(name = "thermal_base")]
impl Boundary for ThermalBase {
    fn predict(&self, disc: &DiscState, gravity: Vector, _now: f64, _horizon: f64) -> Hit {
        plane_hit(self.point, self.normal, disc, gravity)
    }

    fn ignores_horizon(&self) -> bool {
        true
    }

    fn collide(&mut self, disc: &mut DiscState, _now: f64, rng: &mut SimRng) {
        let t = self.temperature / disc.mass;
        let vn = (-2.0 * t * (1.0 - rng.random::<f64>()).ln()).sqrt();
        disc.vel = super::wall::thermal_departure(self.normal, vn, t, rng);
        // A rough disc leaves with its spin thermalised too (variance T_w/I): a thermal wall sets every degree of
        // freedom (smooth discs, inertia 0, draw nothing, so their trajectories are those of before rough discs).
        if disc.inertia > 0.0 {
            disc.omega = super::wall::gaussian_spin((self.temperature / disc.inertia).sqrt(), rng);
        }
    }

    fn clearance(&self, pos: Vector, radius: f64, _now: f64) -> f64 {
        plane_clearance(self.point, unit(self.normal), pos, radius)
    }

    fn validate(&self, key: &str, _domain: &DomainInfo) -> Result<(), ConfigError> {
        validate_plane(key, self.point, self.normal)?;
        check_given(&format!("{key}.temperature"), self.temperature)?;
        check_range(&format!("{key}.temperature"), self.temperature, 0.0, f64::MAX)
    }

    is_a_base!();

    fn prepare(&mut self, _domain: &DomainInfo) {
        self.normal = unit(self.normal);
    }

    fn label(&self) -> String {
        format!("thermal_base T={}", self.temperature)
    }
}

/// A base always moving towards the discs at speed V at impact (zero amplitude): v_n' = V − e_w (v_n − V).
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SawtoothBase {
    /// A point on the base's mean plane (default the origin).
    #[serde(default)]
    pub point: Vector,
    /// Unit normal pointing into the discs' side (default up, `[0, 1]`).
    #[serde(default = "up")]
    pub normal: Vector,
    /// Wall speed V > 0 at impact (a scenario's base: the drive's aω unless given).
    #[serde(default = "super::unset", skip_serializing_if = "super::is_unset")]
    pub speed: f64,
    /// Restitution e_w of the impact in the base's frame (default 1).
    #[serde(default = "crate::types::one")]
    pub restitution: f64,
    /// Rough discs: tangential restitution β_w ∈ [−1, 1] of an impact (absent: smooth). Needs a rough rule.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tangential_restitution: Option<f64>,
}

impl Default for SawtoothBase {
    /// At the origin, facing up, elastic and smooth; speed [`unset`](super::unset), for a scenario's drive to
    /// give.
    fn default() -> Self {
        SawtoothBase {
            point: ZERO,
            normal: up(),
            speed: super::unset(),
            restitution: 1.0,
            tangential_restitution: None,
        }
    }
}

/// A sawtooth base takes the drive's peak wall speed aω.
impl Base for SawtoothBase {
    fn take_drive(&mut self, drive: &Drive) {
        fill(&mut self.speed, drive.wall_speed());
    }
    placed_by_fields!();
    fn law(&self) -> BaseLaw {
        BaseLaw::Moving { speed: self.speed, sinusoid: false, flux_weighted: false, restitution: self.restitution }
    }
    fn restitution_mut(&mut self) -> Option<&mut f64> {
        Some(&mut self.restitution)
    }
    fn tangential_restitution_mut(&mut self) -> Option<&mut Option<f64>> {
        Some(&mut self.tangential_restitution)
    }
}

#[typetag::serde(name = "sawtooth_base")]
impl Boundary for SawtoothBase {
    fn predict(&self, disc: &DiscState, gravity: Vector, _now: f64, _horizon: f64) -> Hit {
        plane_hit(self.point, self.normal, disc, gravity)
    }

    fn ignores_horizon(&self) -> bool {
        true
    }

    fn collide(&mut self, disc: &mut DiscState, _now: f64, _rng: &mut SimRng) {
        reflect(disc, self.normal, self.speed, self.restitution);
        rub(disc, self.normal, self.tangential_restitution);
    }

    fn is_rough(&self) -> bool {
        self.tangential_restitution.is_some()
    }

    fn clearance(&self, pos: Vector, radius: f64, _now: f64) -> f64 {
        plane_clearance(self.point, unit(self.normal), pos, radius)
    }

    fn validate(&self, key: &str, _domain: &DomainInfo) -> Result<(), ConfigError> {
        validate_plane(key, self.point, self.normal)?;
        check_given(&format!("{key}.speed"), self.speed)?;
        check_positive(&format!("{key}.speed"), self.speed)?;
        check_range(&format!("{key}.restitution"), self.restitution, 0.0, 1.0)?;
        check_tangential(key, self.tangential_restitution)
    }

    is_a_base!();

    fn prepare(&mut self, _domain: &DomainInfo) {
        self.normal = unit(self.normal);
    }

    fn label(&self) -> String {
        format!("sawtooth_base V={}", self.speed)
    }
}

#[cfg(test)]
#[path = "bases_tests.rs"]
mod tests;
