//! The dimension the library is compiled for and the vector algebra written once over it (docs/ARCHITECTURE.md,
//! "One source for discs and spheres"): `DIM` = 2 (discs) in this build. Each sum starts from its first term, not
//! from 0.0, so the 2D results are the hand-written formulas' to the bit (a −0.0 stays −0.0).

/// Spatial dimensions.
pub const DIM: usize = 2;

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

/// a − b.
#[inline(always)]
pub fn sub(a: Vector, b: Vector) -> Vector {
    std::array::from_fn(|k| a[k] - b[k])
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
