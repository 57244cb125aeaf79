//! Prototype for issue 44 item 1 (docs/ARCHITECTURE.md, "One source for discs and spheres"): the hand-written 2D
//! pair kernel (the library's before it was written over `types::math`) against the one-source form written over
//! `[f64; DIM]` — at DIM = 2 the library's own kernel, at DIM = 3 (`--features dim3`) this file's copy of it, the
//! library building only for 2D yet — and a cell-stencil walk at either dimension.
#[cfg(not(feature = "dim3"))]
pub const DIM: usize = 2;
#[cfg(feature = "dim3")]
pub const DIM: usize = 3;
pub type Vector = [f64; DIM];

#[cfg(feature = "dim3")]
#[inline(always)]
fn dot(a: Vector, b: Vector) -> f64 {
    let mut s = a[0] * b[0];
    for k in 1..DIM {
        s += a[k] * b[k];
    }
    s
}
/// |a × b|² = Σ_{i<j} (a_i b_j − a_j b_i)²: the 2D cross product squared, the 3D cross product's norm squared.
#[cfg(feature = "dim3")]
#[inline(always)]
fn cross2(a: Vector, b: Vector) -> f64 {
    let mut s = 0.0;
    let mut first = true;
    for i in 0..DIM {
        for j in i + 1..DIM {
            let c = a[i] * b[j] - a[j] * b[i];
            if first {
                s = c * c;
                first = false
            } else {
                s += c * c
            }
        }
    }
    s
}

/// The one-source form at DIM = 2: the library's kernel, behind a call boundary.
#[cfg(not(feature = "dim3"))]
#[inline(never)]
pub fn generic_contact_time(r: Vector, v: Vector, s: f64) -> f64 {
    granular::kernels::pair_contact_time(r, v, s)
}

/// The one-source form at DIM = 3.
#[cfg(feature = "dim3")]
#[inline(never)]
pub fn generic_contact_time(r: Vector, v: Vector, s: f64) -> f64 {
    let b = dot(r, v);
    if b >= 0.0 {
        return f64::INFINITY;
    }
    let c = dot(r, r) - s * s;
    if c <= 0.0 {
        return 0.0;
    }
    let disc = dot(v, v) * s * s - cross2(r, v);
    if disc < 0.0 {
        return f64::INFINITY;
    }
    c / (disc.sqrt() - b)
}

/// The hand-written 2D kernel the library had before its kernels were written over `types::math` (the baseline).
#[cfg(not(feature = "dim3"))]
#[inline(never)]
pub fn current_contact_time(r: [f64; 2], v: [f64; 2], s: f64) -> f64 {
    let b = r[0] * v[0] + r[1] * v[1];
    if b >= 0.0 {
        return f64::INFINITY;
    }
    let c = r[0] * r[0] + r[1] * r[1] - s * s;
    if c <= 0.0 {
        return 0.0;
    }
    let v2 = v[0] * v[0] + v[1] * v[1];
    let cross = r[0] * v[1] - r[1] * v[0];
    let disc = v2 * s * s - cross * cross;
    if disc < 0.0 {
        return f64::INFINITY;
    }
    c / (disc.sqrt() - b)
}

/// A cell stencil walk: the neighbour cells of cell `c` in a periodic grid of `n` cells per side (9 or 27).
#[inline(never)]
pub fn stencil_sum(c: [usize; DIM], n: usize, weights: &[f64]) -> f64 {
    let mut total = 0.0;
    let count = 3usize.pow(DIM as u32);
    for k in 0..count {
        let mut idx = 0;
        let mut rest = k;
        for d in (0..DIM).rev() {
            let off = rest % 3;
            rest /= 3;
            idx = idx * n + (c[d] + n + off - 1) % n;
        }
        total += weights[idx];
    }
    total
}

fn main() {
    let which = std::env::args().nth(1).unwrap_or_default();
    let mut x: u64 = 0x9E3779B97F4A7C15;
    let mut rnd = || {
        x ^= x << 13;
        x ^= x >> 7;
        x ^= x << 17;
        (x >> 11) as f64 / (1u64 << 53) as f64 - 0.5
    };
    let pairs: Vec<(Vector, Vector)> =
        (0..1000).map(|_| (std::array::from_fn(|_| 4.0 * rnd()), std::array::from_fn(|_| rnd()))).collect();
    let mut acc = 0.0;
    match which.as_str() {
        "generic" => {
            for _ in 0..10_000 {
                for (r, v) in &pairs {
                    acc += generic_contact_time(*r, *v, 1.0).min(1e3);
                }
            }
        }
        #[cfg(not(feature = "dim3"))]
        "current" => {
            for _ in 0..10_000 {
                for (r, v) in &pairs {
                    acc += current_contact_time(*r, *v, 1.0).min(1e3);
                }
            }
        }
        #[cfg(not(feature = "dim3"))]
        "same" => {
            for (r, v) in &pairs {
                for s in [0.5, 1.0, 2.0] {
                    let (a, b) = (generic_contact_time(*r, *v, s), current_contact_time(*r, *v, s));
                    assert_eq!(a.to_bits(), b.to_bits(), "{r:?} {v:?}");
                }
            }
            println!("bit-identical on {} pairs x 3 sizes", pairs.len());
            return;
        }
        "stencil" => {
            let n: usize = 32;
            let w: Vec<f64> = (0..n.pow(DIM as u32)).map(|i| i as f64).collect();
            for k in 0..1_000_000usize {
                acc += stencil_sum(std::array::from_fn(|d| (k >> (5 * d)) % n), n, &w);
            }
        }
        _ => panic!("generic|current|same|stencil"),
    }
    println!("{acc}");
}
