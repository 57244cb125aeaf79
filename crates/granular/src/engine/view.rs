//! A read-only, object-safe view of a running simulation: what observers (plug-ins, called per sample, never per
//! event) may look at, whatever the simulation's free flight.

use super::{Counters, FreeFlight, Simulation};
use crate::boundary::Boundary;
use crate::collision::CollisionRule;
use crate::types::DiscState;
use crate::types::DomainInfo;
use crate::types::math::Spin;

/// What an observer sees of the simulation at a sampling time.
pub trait SimView {
    /// Absolute simulated time.
    fn time(&self) -> f64;
    /// Number of discs.
    fn len(&self) -> usize;
    /// Whether there are no discs.
    fn is_empty(&self) -> bool {
        self.len() == 0
    }
    /// Position, velocity, radius and mass of disc `i` now (no spin: [`Simulation::angular_velocity`] has it).
    fn state_of(&self, i: usize) -> DiscState;
    /// Radius and mass of disc `i`.
    fn radius_mass(&self, i: usize) -> (f64, f64);
    /// Running totals of the dynamics.
    fn counters(&self) -> &Counters;
    /// The domain.
    fn domain(&self) -> &DomainInfo;
    /// The boundaries, in scene order.
    fn boundaries(&self) -> &[Box<dyn Boundary>];
    /// The collision rule.
    fn rule(&self) -> &dyn CollisionRule;
    /// Total kinetic energy.
    fn kinetic_energy(&self) -> f64;
    /// Total potential energy in the uniform field.
    fn potential_energy(&self) -> f64;
    /// Whether the discs are rough (their spins are tracked).
    fn is_rough(&self) -> bool {
        false
    }
    /// Angular velocity of disc `i` (0 for smooth discs).
    fn angular_velocity(&self, _i: usize) -> Spin {
        Spin::default()
    }
    /// Moment of inertia of disc `i` (0 for smooth discs).
    fn moment_of_inertia(&self, _i: usize) -> f64 {
        0.0
    }
}

impl<F: FreeFlight> SimView for Simulation<F> {
    fn time(&self) -> f64 {
        Simulation::time(self)
    }
    fn len(&self) -> usize {
        Simulation::len(self)
    }
    fn state_of(&self, i: usize) -> DiscState {
        Simulation::state_of(self, i)
    }
    fn radius_mass(&self, i: usize) -> (f64, f64) {
        Simulation::radius_mass(self, i)
    }
    fn counters(&self) -> &Counters {
        Simulation::counters(self)
    }
    fn domain(&self) -> &DomainInfo {
        Simulation::domain(self)
    }
    fn boundaries(&self) -> &[Box<dyn Boundary>] {
        Simulation::boundaries(self)
    }
    fn rule(&self) -> &dyn CollisionRule {
        Simulation::rule(self)
    }
    fn kinetic_energy(&self) -> f64 {
        Simulation::kinetic_energy(self)
    }
    fn potential_energy(&self) -> f64 {
        Simulation::potential_energy(self)
    }
    fn is_rough(&self) -> bool {
        Simulation::is_rough(self)
    }
    fn angular_velocity(&self, i: usize) -> Spin {
        Simulation::angular_velocity(self, i)
    }
    fn moment_of_inertia(&self, i: usize) -> f64 {
        Simulation::moment_of_inertia(self, i)
    }
}
