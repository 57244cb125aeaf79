//! Parameter and build errors, and the `check_*` helpers that name the offending key.

use super::math::Vector;
use std::path::PathBuf;

/// A configuration error: what is wrong, where, and what would be valid.
#[derive(Debug, thiserror::Error)]
pub enum ConfigError {
    /// A file could not be read.
    #[error("cannot read {path}: {source}")]
    Io {
        /// The file.
        path: PathBuf,
        /// Why.
        source: std::io::Error,
    },
    /// Not valid TOML, or a key of the wrong type or unknown (serde's message names it).
    #[error("{path}: {message}")]
    Parse {
        /// The file (or `--set`).
        path: String,
        /// The parser's message, with the line and key.
        message: String,
    },
    /// A value outside what the key allows.
    #[error("`{key}` = {value} is not allowed: expected {allowed}")]
    Invalid {
        /// Dotted path of the key, e.g. `particles[0].radius`.
        key: String,
        /// The value found.
        value: String,
        /// What would be valid.
        allowed: String,
    },
    /// The discs as placed overlap, lie outside a wall, or do not fit.
    #[error("the initial state is not valid: {0}")]
    InitialState(#[from] BuildError),
    /// A `--set KEY.PATH=VALUE` that cannot be applied.
    #[error("--set {item}: {reason}")]
    Override {
        /// The override as given.
        item: String,
        /// Why it cannot be applied.
        reason: String,
    },
}

impl ConfigError {
    /// A value out of its allowed set.
    pub fn invalid(key: impl Into<String>, value: impl ToString, allowed: impl Into<String>) -> Self {
        ConfigError::Invalid { key: key.into(), value: value.to_string(), allowed: allowed.into() }
    }
}

/// `lo ≤ value ≤ hi`, finite.
///
/// ```
/// use granular::types::check_range;
///
/// assert!(check_range("collision.restitution", 0.9, 0.0, 1.0).is_ok());
/// let err = check_range("collision.restitution", 1.5, 0.0, 1.0).unwrap_err();
/// assert_eq!(err.to_string(), "`collision.restitution` = 1.5 is not allowed: expected a number in [0, 1]");
/// ```
pub fn check_range(key: &str, value: f64, lo: f64, hi: f64) -> Result<(), ConfigError> {
    if value.is_finite() && value >= lo && value <= hi {
        Ok(())
    } else if hi == f64::MAX {
        Err(ConfigError::invalid(key, value, format!("a finite number ≥ {lo}")))
    } else {
        Err(ConfigError::invalid(key, value, format!("a number in [{lo}, {hi}]")))
    }
}

/// `value > 0`, finite.
pub fn check_positive(key: &str, value: f64) -> Result<(), ConfigError> {
    if value.is_finite() && value > 0.0 { Ok(()) } else { Err(ConfigError::invalid(key, value, "a finite number > 0")) }
}

/// Every component finite.
pub fn check_finite_vector(key: &str, v: Vector) -> Result<(), ConfigError> {
    if v.iter().all(|x| x.is_finite()) {
        Ok(())
    } else {
        let allowed = if super::math::DIM == 2 { "two finite numbers" } else { "three finite numbers" };
        Err(ConfigError::invalid(key, super::math::fmt_vector(v), allowed))
    }
}

/// Errors found while building a simulation from an initial state.
#[derive(Debug, thiserror::Error, PartialEq)]
pub enum BuildError {
    #[error(
        "discs {i} and {j} overlap by {overlap:.3e} σ at the start (centres {distance:.6} apart, need {contact:.6})"
    )]
    /// Two discs overlap.
    Overlap {
        /// First disc.
        i: usize,
        /// Second disc.
        j: usize,
        /// Contact distance minus centre distance.
        overlap: f64,
        /// Centre distance.
        distance: f64,
        /// Sum of the radii.
        contact: f64,
    },
    #[cfg_attr(not(feature = "dim3"), error("disc {i} at ({x:.6}, {y:.6}) lies beyond {boundary} by {depth:.3e} σ"))]
    #[cfg_attr(
        feature = "dim3",
        error("sphere {i} at ({x:.6}, {y:.6}, {z:.6}) lies beyond {boundary} by {depth:.3e} σ")
    )]
    /// A disc lies beyond a boundary.
    OutsideWall {
        /// The disc.
        i: usize,
        /// Its x.
        x: f64,
        /// Its y.
        y: f64,
        /// Its z (spheres).
        #[cfg(feature = "dim3")]
        z: f64,
        /// The boundary's description.
        boundary: String,
        /// How far beyond.
        depth: f64,
    },
    #[error("disc {i} has a non-finite or non-positive value ({what})")]
    /// A disc with a non-finite position or velocity, or a non-positive radius or mass.
    BadDisc {
        /// The disc.
        i: usize,
        /// Which value.
        what: &'static str,
    },
    #[error(
        "domain.neighbour_shell = {shell}: a finite number > 0 (absent: cells), not with graded cell rows, for at \
         most 134 217 727 discs"
    )]
    /// A negative or non-finite neighbour-list shell, or one beside graded rows.
    BadShell {
        /// The value given.
        shell: f64,
    },
    #[error(
        "the domain is too small along {axis}: a periodic axis needs at least 3 largest diameters, or 3 cell widths \
         where domain.cell_size or domain.neighbour_shell widens the cells ({need}), got {got}"
    )]
    /// A periodic axis shorter than three cells (the cell stencil would see a disc twice).
    PeriodicTooSmall {
        /// `x` or `y`.
        axis: char,
        /// The shortest length allowed.
        need: f64,
        /// The length given.
        got: f64,
    },
    #[error(
        "{boundary} has a tangential restitution, but the collision rule's discs are smooth (no spin is tracked): \
         use a rough collision rule (`rough`, `walton`, or either inside `tc`)"
    )]
    /// A boundary that changes spin in a scene whose rule tracks none.
    SmoothDiscs {
        /// The boundary's description.
        boundary: String,
    },
    #[error("the collision rule's moment-of-inertia factor q = {q} is not in (0, 1]")]
    /// A rough rule whose inertia factor is not a moment of inertia of a disc.
    BadInertia {
        /// The factor given.
        q: f64,
    },
}

/// A file the code wrote (a result, a CSV, an observer's saved state) that could not be read back.
#[derive(Debug, thiserror::Error)]
pub enum ReadError {
    /// The file could not be opened or read.
    #[error("{}: {source}", path.display())]
    Io {
        /// The file.
        path: PathBuf,
        /// Why.
        source: std::io::Error,
    },
    /// The file does not hold what this version writes.
    #[error("{}: {what}", path.display())]
    Format {
        /// The file.
        path: PathBuf,
        /// What was expected, and what was found.
        what: String,
    },
    /// An observer's or a boundary's saved state (inside a checkpoint) does not decode.
    #[error("an observer state written by this version ({0})")]
    State(String),
}

impl ReadError {
    /// A [`ReadError::Format`] of `path`.
    pub fn format(path: &std::path::Path, what: impl Into<String>) -> ReadError {
        ReadError::Format { path: path.to_path_buf(), what: what.into() }
    }

    /// The text of `path`, or a [`ReadError::Io`].
    pub fn read_to_string(path: &std::path::Path) -> Result<String, ReadError> {
        std::fs::read_to_string(path).map_err(|source| ReadError::Io { path: path.to_path_buf(), source })
    }
}

/// A saved engine state (a checkpoint's) that does not fit the scene it is restored into.
#[derive(Debug, thiserror::Error)]
pub enum RestoreError {
    /// The state's arrays disagree with each other or with the scene's boundaries.
    #[error(
        "the checkpoint holds {discs} discs and {saved} boundaries; the scene has {scene} boundaries, or the \
         checkpoint is damaged"
    )]
    Sizes {
        /// Discs in the state.
        discs: usize,
        /// Boundary states in the state.
        saved: usize,
        /// Boundaries the scene builds.
        scene: usize,
    },
    /// The state's gravity is not the scene's.
    #[error("the checkpoint's gravity differs from the scene's")]
    Gravity,
    /// The state holds spins and the scene's rule is smooth, or the other way round.
    #[error("the checkpoint's discs are {saved} and the scene's collision rule makes them {scene}")]
    Roughness {
        /// `rough` or `smooth`, as saved.
        saved: &'static str,
        /// As the scene's rule has it.
        scene: &'static str,
    },
    /// The scene's plug-ins could not be built.
    #[error(transparent)]
    Scene(#[from] Box<ConfigError>),
}
