//! The dense eigenproblems of the stability solver: a row-major matrix that [`stability`](super::stability)
//! assembles, and the two solvers it needs, from faer (its QZ for the real non-symmetric pencil A x = s B x and its
//! dense eigen-solver). faer is behind the `stability` feature (on by default): a crate that only adds plug-ins
//! builds granular without it (faer and its kernels are the largest build of the dependency tree), and then every
//! solve returns [`TheoryError::Unavailable`].

use super::TheoryError;
pub use rustfft::num_complex::Complex64;
use std::ops::{Index, IndexMut};

/// A dense real matrix, row-major.
#[derive(Clone, Debug)]
pub struct Dense {
    rows: usize,
    cols: usize,
    data: Vec<f64>,
}

impl Dense {
    /// A `rows` × `cols` matrix of zeros.
    pub fn zeros(rows: usize, cols: usize) -> Self {
        Dense { rows, cols, data: vec![0.0; rows * cols] }
    }

    /// The matrix whose entry (i, j) is `f(i, j)`.
    pub fn from_fn(rows: usize, cols: usize, f: impl Fn(usize, usize) -> f64) -> Self {
        Dense { rows, cols, data: (0..rows * cols).map(|r| f(r / cols, r % cols)).collect() }
    }
}

impl Index<(usize, usize)> for Dense {
    type Output = f64;
    fn index(&self, (i, j): (usize, usize)) -> &f64 {
        debug_assert!(i < self.rows && j < self.cols);
        &self.data[i * self.cols + j]
    }
}

impl IndexMut<(usize, usize)> for Dense {
    fn index_mut(&mut self, (i, j): (usize, usize)) -> &mut f64 {
        debug_assert!(i < self.rows && j < self.cols);
        &mut self.data[i * self.cols + j]
    }
}

/// One finite eigenvalue of a pencil and its right eigenvector.
#[derive(Clone, Debug)]
pub struct Eigenpair {
    /// The eigenvalue s (real, imaginary).
    pub value: (f64, f64),
    /// x with A x = s B x.
    pub vector: Vec<Complex64>,
}

/// The finite eigenvalues of A x = s B x (square, same size) with their eigenvectors: a pair whose β is below
/// 10⁻¹⁰ |α| (the infinite eigenvalues of rows where B is zero) is dropped.
pub fn generalized(a: &Dense, b: &Dense) -> Result<Vec<Eigenpair>, TheoryError> {
    #[cfg(feature = "stability")]
    {
        let (fa, fb) = (to_faer(a), to_faer(b));
        let ge = fa.generalized_eigen(&fb).map_err(|e| TheoryError::Eigen(format!("{e:?}")))?;
        let (sa, sb, u) = (ge.S_a(), ge.S_b(), ge.U());
        let mut pairs = vec![];
        for i in 0..a.rows {
            let (x, y) = (sa.column_vector()[i], sb.column_vector()[i]);
            if y.norm() <= 1e-10 * x.norm() || y.norm() == 0.0 {
                continue;
            }
            let s = x / y;
            pairs.push(Eigenpair { value: (s.re, s.im), vector: (0..a.rows).map(|r| u[(r, i)]).collect() });
        }
        Ok(pairs)
    }
    #[cfg(not(feature = "stability"))]
    {
        let _ = (a, b);
        Err(unavailable())
    }
}

/// The eigenvalues (real, imaginary) of a square real matrix.
pub fn eigenvalues(m: &Dense) -> Result<Vec<(f64, f64)>, TheoryError> {
    #[cfg(feature = "stability")]
    {
        let values = to_faer(m).eigenvalues().map_err(|e| TheoryError::Eigen(format!("{e:?}")))?;
        Ok(values.iter().map(|c| (c.re, c.im)).collect())
    }
    #[cfg(not(feature = "stability"))]
    {
        let _ = m;
        Err(unavailable())
    }
}

#[cfg(feature = "stability")]
fn to_faer(m: &Dense) -> faer::Mat<f64> {
    faer::Mat::from_fn(m.rows, m.cols, |i, j| m[(i, j)])
}

#[cfg(not(feature = "stability"))]
fn unavailable() -> TheoryError {
    TheoryError::Unavailable("the stability solver needs granular's `stability` feature (faer), not built".into())
}

#[cfg(all(test, feature = "stability"))]
mod tests {
    use super::*;

    /// A x = s B x with A = [[2, 1], [0, 3]]: B = I gives s = 2 and 3 with their eigenvectors; B = diag(1, 0)
    /// makes the second eigenvalue infinite, which is dropped.
    #[test]
    fn generalized_pencil_has_its_exact_eigenvalues_and_drops_infinite_ones() {
        let a = Dense::from_fn(2, 2, |i, j| [[2.0, 1.0], [0.0, 3.0]][i][j]);
        let identity = Dense::from_fn(2, 2, |i, j| if i == j { 1.0 } else { 0.0 });
        let mut pairs = generalized(&a, &identity).unwrap();
        pairs.sort_by(|p, q| p.value.0.total_cmp(&q.value.0));
        for (p, s) in pairs.iter().zip([2.0, 3.0]) {
            assert!((p.value.0 - s).abs() < 1e-12 && p.value.1.abs() < 1e-12, "{:?}", p.value);
            // (A − sB) x = 0, row by row.
            for i in 0..2 {
                let r: Complex64 = (0..2).map(|j| (a[(i, j)] - s * identity[(i, j)]) * p.vector[j]).sum();
                assert!(r.norm() < 1e-10 * p.vector.iter().map(|v| v.norm()).sum::<f64>(), "row {i}: {r}");
            }
        }
        let mut singular = Dense::zeros(2, 2);
        singular[(0, 0)] = 1.0;
        let finite = generalized(&a, &singular).unwrap();
        assert_eq!(finite.len(), 1);
        assert!((finite[0].value.0 - 2.0).abs() < 1e-12, "{:?}", finite[0].value);
    }

    /// A rotation by 90° has eigenvalues ±i.
    #[test]
    fn rotation_has_imaginary_eigenvalues() {
        let m = Dense::from_fn(2, 2, |i, j| [[0.0, -1.0], [1.0, 0.0]][i][j]);
        let mut s = eigenvalues(&m).unwrap();
        s.sort_by(|p, q| p.1.total_cmp(&q.1));
        assert!(s[0].0.abs() < 1e-12 && (s[0].1 + 1.0).abs() < 1e-12, "{s:?}");
        assert!(s[1].0.abs() < 1e-12 && (s[1].1 - 1.0).abs() < 1e-12, "{s:?}");
    }
}
