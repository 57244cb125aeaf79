use super::{Boundary, BoxSide, DiscState, DomainInfo, Hit};
use crate::kernels::outward_crossing;
use crate::types::math::{DIM, Spin, UNIT_UP, Vector, ZERO, norm, sub};
use crate::types::{ConfigError, SimRng, check_finite_vector, check_range};
use rand_distr::{Distribution, StandardNormal};
use serde::{Deserialize, Serialize};

/// Static flat wall through `point` with unit normal `normal` pointing into the domain; restitution e_w.
///
/// Contact when the disc's clearance f(t) = (r(t) − p)·n̂ − R reaches 0; under gravity f is quadratic in t.
/// Impact: v_n' = −e_w v_n.
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Wall {
    /// A point on the wall line.
    pub point: Vector,
    /// Normal pointing into the domain (normalised at build; must be non-zero).
    pub normal: Vector,
    /// Wall restitution e_w in [0, 1].
    #[serde(default = "crate::types::one")]
    pub restitution: f64,
    /// Whether the wall is a side wall of the box (`"left"`, `"right"` or `"none"`); when absent, a wall whose
    /// inward normal lies within 2.6° of ±x (|n̂_x| > 0.999) is the left (+x) or right (−x) side wall.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub side: Option<SideKey>,
    /// Rough discs: tangential restitution β_w ∈ [−1, 1] of an impact (absent: smooth, the wall does not touch
    /// spin). Needs a rough collision rule.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tangential_restitution: Option<f64>,
}

impl Default for Wall {
    /// The floor (y = 0, spheres z = 0) facing up, elastic, smooth, its side found from its normal.
    fn default() -> Self {
        Wall { point: ZERO, normal: UNIT_UP, restitution: 1.0, side: None, tangential_restitution: None }
    }
}

/// The `side` key of a wall.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum SideKey {
    /// The left side wall.
    Left,
    /// The right side wall.
    Right,
    /// Not a side wall, whatever its normal.
    None,
}

/// Contact of a disc with the flat face through `point` with unit normal `normal`: the clearance
/// f(t) = (r(t) − p)·n̂ − R is quadratic in t.
pub(super) fn plane_hit(point: Vector, normal: Vector, disc: &DiscState, gravity: Vector) -> Hit {
    let f0 = plane_clearance(point, normal, disc.pos, disc.radius);
    let t = outward_crossing(f0, dot(disc.vel, normal), dot(gravity, normal));
    if t.is_finite() { Hit::At(t) } else { Hit::Never }
}

/// Signed clearance (r − p)·n̂ − R of a disc from a flat face.
pub(super) fn plane_clearance(point: Vector, normal: Vector, pos: Vector, radius: f64) -> f64 {
    dot(sub(pos, point), normal) - radius
}

/// The one dot product (types::math), for the walls and bases.
pub(super) use crate::types::math::dot;

/// Impact on a wall moving at `wall` along the normal: v_n' = V_w − e_w (v_n − V_w) if the disc approaches it.
pub(super) fn moving_wall_impact(vn: f64, wall: f64, e: f64) -> f64 {
    if vn < wall { wall - e * (vn - wall) } else { vn }
}

/// Set the disc's velocity along the unit `normal` to `vn`, keeping its tangential velocity.
pub(super) fn set_normal_velocity(disc: &mut DiscState, normal: Vector, vn: f64) {
    let dv = vn - dot(disc.vel, normal);
    for (v, n) in disc.vel.iter_mut().zip(normal) {
        *v += dv * n;
    }
}

/// One impact on a wall moving at `wall` along the unit `normal` ([`moving_wall_impact`]).
pub(super) fn reflect(disc: &mut DiscState, normal: Vector, wall: f64, restitution: f64) {
    let vn = moving_wall_impact(dot(disc.vel, normal), wall, disc.restitution(restitution));
    set_normal_velocity(disc, normal, vn);
}

/// After the normal reflection: a rough disc's contact with a boundary of tangential restitution `tangential`
/// ([`DiscState::rough_contact`]); nothing when the boundary is smooth (`None`).
pub(super) fn rub(disc: &mut DiscState, normal: Vector, tangential: Option<f64>) {
    if let Some(beta) = tangential {
        disc.rough_contact(normal, beta);
    }
}

/// Check a boundary's `tangential_restitution` key: absent, or in [−1, 1].
pub(super) fn check_tangential(key: &str, tangential: Option<f64>) -> Result<(), ConfigError> {
    match tangential {
        Some(beta) => check_range(&format!("{key}.tangential_restitution"), beta, -1.0, 1.0),
        None => Ok(()),
    }
}

/// The velocity a particle leaves a thermal wall of unit normal `n` with: `vn` along n̂ and a Gaussian of variance
/// `t` along the wall (a disc's one tangent; a sphere's two, from [`crate::types::math::tangents`]).
pub(super) fn thermal_departure(n: Vector, vn: f64, t: f64, rng: &mut SimRng) -> Vector {
    #[cfg(not(feature = "dim3"))]
    {
        let g: f64 = StandardNormal.sample(rng);
        let vt = t.sqrt() * g;
        [vn * n[0] - vt * n[1], vn * n[1] + vt * n[0]]
    }
    #[cfg(feature = "dim3")]
    {
        let [t1, t2] = crate::types::math::tangents(n);
        let (g1, g2): (f64, f64) = (StandardNormal.sample(rng), StandardNormal.sample(rng));
        std::array::from_fn(|a| vn * n[a] + t.sqrt() * (g1 * t1[a] + g2 * t2[a]))
    }
}

/// A Gaussian spin of standard deviation `s` per component.
pub(super) fn gaussian_spin(s: f64, rng: &mut SimRng) -> Spin {
    #[cfg(not(feature = "dim3"))]
    {
        let w: f64 = StandardNormal.sample(rng);
        s * w
    }
    #[cfg(feature = "dim3")]
    {
        std::array::from_fn(|_| s * Distribution::<f64>::sample(&StandardNormal, rng))
    }
}

/// Unit vector along `v` (which validation has checked to be non-zero).
pub(super) fn unit(v: Vector) -> Vector {
    let l = norm(v);
    std::array::from_fn(|a| v[a] / l)
}

/// Validate a base or wall placement: a finite point and a finite, non-zero normal.
pub(super) fn validate_plane(key: &str, point: Vector, normal: Vector) -> Result<(), ConfigError> {
    check_finite_vector(&format!("{key}.point"), point)?;
    check_finite_vector(&format!("{key}.normal"), normal)?;
    if normal == ZERO {
        return Err(ConfigError::invalid(
            format!("{key}.normal"),
            if DIM == 2 { "[0, 0]" } else { "[0, 0, 0]" },
            "a non-zero vector pointing into the domain",
        ));
    }
    Ok(())
}

#[typetag::serde(name = "wall")]
impl Boundary for Wall {
    fn predict(&self, disc: &DiscState, gravity: Vector, _now: f64, _horizon: f64) -> Hit {
        plane_hit(self.point, self.normal, disc, gravity)
    }

    fn ignores_horizon(&self) -> bool {
        true
    }

    fn collide(&mut self, disc: &mut DiscState, _now: f64, _rng: &mut SimRng) {
        reflect(disc, self.normal, 0.0, self.restitution);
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
        check_range(&format!("{key}.restitution"), self.restitution, 0.0, 1.0)?;
        check_tangential(key, self.tangential_restitution)
    }

    fn prepare(&mut self, _domain: &DomainInfo) {
        self.normal = unit(self.normal);
    }

    fn wall_normal(&self) -> Option<Vector> {
        Some(unit(self.normal))
    }

    fn side(&self) -> Option<BoxSide> {
        match self.side {
            Some(SideKey::Left) => Some(BoxSide::Left),
            Some(SideKey::Right) => Some(BoxSide::Right),
            Some(SideKey::None) => None,
            None => {
                let n = unit(self.normal)[0];
                if n > 0.999 {
                    Some(BoxSide::Left)
                } else if n < -0.999 {
                    Some(BoxSide::Right)
                } else {
                    None
                }
            }
        }
    }

    fn label(&self) -> String {
        format!("wall n=({:.3},{:.3})", self.normal[0], self.normal[1])
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;

    fn floor() -> Wall {
        let mut w =
            Wall { point: [0.0, 0.0], normal: [0.0, 2.0], restitution: 0.5, side: None, tangential_restitution: None };
        w.prepare(&DomainInfo {
            origin: [0.0; 2],
            length: [1.0; 2],
            periodic: [false; 2],
            gravity: [0.0; 2],
            ..Default::default()
        });
        w
    }

    #[test]
    fn a_wall_is_a_side_wall_when_it_says_so_or_faces_along_x() {
        let wall = |normal: Vector, side: &str| -> Wall {
            toml::from_str(&format!("point = [0.0, 0.0]\nnormal = [{}, {}]\n{side}", normal[0], normal[1])).unwrap()
        };
        // Without the key: within 2.6° of ±x.
        assert_eq!(wall([1.0, 0.0], "").side(), Some(BoxSide::Left));
        assert_eq!(wall([-3.0, 0.1], "").side(), Some(BoxSide::Right));
        assert_eq!(wall([1.0, 0.1], "").side(), None);
        assert_eq!(floor().side(), None);
        // The key decides, whatever the normal.
        assert_eq!(wall([1.0, 0.0], "side = \"none\"").side(), None);
        assert_eq!(wall([1.0, 1.0], "side = \"left\"").side(), Some(BoxSide::Left));
        assert_eq!(wall([0.0, 1.0], "side = \"right\"").side(), Some(BoxSide::Right));
        assert!(toml::from_str::<Wall>("point = [0.0, 0.0]\nnormal = [1.0, 0.0]\nside = \"up\"").is_err());
        // Absent, it is not written back: a scene without it round-trips unchanged.
        assert!(!toml::to_string(&wall([1.0, 0.0], "")).unwrap().contains("side"));
    }

    #[test]
    fn dropped_disc_lands_when_its_rim_reaches_the_floor() {
        let w = floor();
        let d = DiscState::smooth([0.3, 2.5], [1.0, 0.0], 0.5, 1.0);
        // Rim 2 above the floor, g = −1: t = 2.
        assert!((w.predict(&d, [0.0, -1.0], 0.0, f64::INFINITY).delay() - 2.0).abs() < 1e-15);
        assert_eq!(w.predict(&d, [0.0, 0.0], 0.0, f64::INFINITY), Hit::Never);
    }

    #[test]
    fn impact_reverses_and_scales_the_normal_velocity_only() {
        let mut w = floor();
        let mut d = DiscState::smooth([0.3, 0.5], [1.0, -2.0], 0.5, 1.0);
        w.collide(&mut d, 0.0, &mut SimRng::seed_from_u64(0));
        assert_eq!(d.vel, [1.0, 1.0]);
    }

    #[test]
    fn zero_normal_is_rejected() {
        let w =
            Wall { point: [0.0, 0.0], normal: [0.0, 0.0], restitution: 1.0, side: None, tangential_restitution: None };
        let d = DomainInfo {
            origin: [0.0; 2],
            length: [1.0; 2],
            periodic: [false; 2],
            gravity: [0.0; 2],
            ..Default::default()
        };
        let err = w.validate("boundary[0]", &d).unwrap_err().to_string();
        assert!(err.contains("boundary[0].normal"), "{err}");
    }
}
