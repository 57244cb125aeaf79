//! The dimension the library is compiled for and the vector algebra written once over it (docs/ARCHITECTURE.md,
//! "One source for discs and spheres"): `DIM` = 2 (discs) in `granular`, 3 (spheres) in `granular3d`, which
//! compiles this source with the `dim3` feature. Each sum starts from its first term, not from 0.0, so the 2D
//! results are the hand-written formulas' to the bit (a −0.0 stays −0.0).

/// Spatial dimensions.
#[cfg(not(feature = "dim3"))]
pub const DIM: usize = 2;
/// Spatial dimensions.
#[cfg(feature = "dim3")]
pub const DIM: usize = 3;

/// The vertical axis, along which gravity acts in the scenarios and bases sit: y (1) for discs, z (2) for spheres.
pub const UP: usize = DIM - 1;

/// The axes' names, as scene files write them in `periodic`.
pub const AXES: [&str; DIM] = {
    #[cfg(not(feature = "dim3"))]
    {
        ["x", "y"]
    }
    #[cfg(feature = "dim3")]
    {
        ["x", "y", "z"]
    }
};

/// `[a, b]` (`[a, b, c]` for spheres), each component as `{}` prints it: a vector in a message.
pub fn fmt_vector(v: Vector) -> String {
    let parts: Vec<String> = v.iter().map(|c| c.to_string()).collect();
    format!("[{}]", parts.join(", "))
}

/// What the particles are called in messages: discs or spheres.
pub const PARTICLES: &str = if DIM == 2 { "discs" } else { "spheres" };

/// A particle's angular velocity: a scalar for a disc (counter-clockwise positive), a vector for a sphere.
#[cfg(not(feature = "dim3"))]
pub type Spin = f64;
/// A particle's angular velocity: a scalar for a disc (counter-clockwise positive), a vector for a sphere.
#[cfg(feature = "dim3")]
pub type Spin = [f64; 3];

/// A position, velocity or normal.
pub type Vector = [f64; DIM];

/// a · b.
#[inline(always)]
pub fn dot(a: Vector, b: Vector) -> f64 {
    let mut s = a[0] * b[0];
    for k in 1..DIM {
        s += a[k] * b[k];
    }
    s
}

/// ω·ω of a spin.
#[inline(always)]
pub fn spin_squared(w: Spin) -> f64 {
    #[cfg(not(feature = "dim3"))]
    {
        w.powi(2)
    }
    #[cfg(feature = "dim3")]
    {
        dot(w, w)
    }
}

/// Whether every component of a spin is finite.
#[inline(always)]
pub fn spin_is_finite(w: Spin) -> bool {
    #[cfg(not(feature = "dim3"))]
    {
        w.is_finite()
    }
    #[cfg(feature = "dim3")]
    {
        w.iter().all(|c| c.is_finite())
    }
}

/// A spin's components: a disc's one, a sphere's three.
#[inline(always)]
pub fn spin_components(w: &Spin) -> &[f64] {
    #[cfg(not(feature = "dim3"))]
    {
        std::slice::from_ref(w)
    }
    #[cfg(feature = "dim3")]
    {
        &w[..]
    }
}

/// The unit vector up the vertical axis ([`UP`]).
pub const UNIT_UP: Vector = {
    let mut v = [0.0; DIM];
    v[UP] = 1.0;
    v
};

/// The zero vector.
pub const ZERO: Vector = [0.0; DIM];

/// a + b.
#[inline(always)]
pub fn add(a: Vector, b: Vector) -> Vector {
    std::array::from_fn(|k| a[k] + b[k])
}

/// s a.
#[inline(always)]
pub fn scale(s: f64, a: Vector) -> Vector {
    std::array::from_fn(|k| s * a[k])
}

/// a − b.
#[inline(always)]
pub fn sub(a: Vector, b: Vector) -> Vector {
    std::array::from_fn(|k| a[k] - b[k])
}

/// a × b (spheres: the angular algebra of a rough contact).
#[cfg(feature = "dim3")]
#[inline(always)]
pub fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
}

/// Two unit vectors normal to the unit `n` and to each other (Duff et al., JCGT 6(1) 2017: no branch but the
/// sign of n_z).
#[cfg(feature = "dim3")]
pub fn tangents(n: [f64; 3]) -> [[f64; 3]; 2] {
    let s = 1.0f64.copysign(n[2]);
    let a = -1.0 / (s + n[2]);
    let b = n[0] * n[1] * a;
    [[1.0 + s * n[0] * n[0] * a, s * b, -s * n[0]], [b, s + n[1] * n[1] * a, -n[1]]]
}

/// |a|: `hypot` for a disc's vectors (the 2D code's bits), √(a·a) for a sphere's.
#[inline(always)]
pub fn norm(a: Vector) -> f64 {
    #[cfg(not(feature = "dim3"))]
    {
        a[0].hypot(a[1])
    }
    #[cfg(feature = "dim3")]
    {
        dot(a, a).sqrt()
    }
}

/// |a × b|² = Σ_{i<j} (a_i b_j − a_j b_i)²: the square of the 2D cross product, of the 3D one's norm.
#[inline(always)]
pub fn cross_squared(a: Vector, b: Vector) -> f64 {
    let mut s = None;
    for i in 0..DIM {
        for j in i + 1..DIM {
            let c = a[i] * b[j] - a[j] * b[i];
            s = Some(s.map_or(c * c, |s: f64| s + c * c));
        }
    }
    s.unwrap_or(0.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_helpers_are_the_two_dimensional_formulas_to_the_bit() {
        let (a, b) = ([0.1, -0.3], [2.5, 0.7]);
        assert_eq!(dot(a, b).to_bits(), (0.1f64 * 2.5 + -0.3 * 0.7).to_bits());
        let c = 0.1f64 * 0.7 - -0.3 * 2.5;
        assert_eq!(cross_squared(a, b).to_bits(), (c * c).to_bits());
        assert_eq!(sub(a, b), [0.1 - 2.5, -0.3 - 0.7]);
        // −0.0 · x + −0.0 · y is −0.0, and so is the dot product (a sum from 0.0 would give +0.0).
        assert!(dot([-0.0, -0.0], [1.0, 1.0]).is_sign_negative());
    }
}
