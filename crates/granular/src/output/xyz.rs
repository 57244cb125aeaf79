//! Extended XYZ snapshots (OVITO, ASE): a count line, a key=value comment line, one row per disc.
//!
//! Written with `Properties=id:I:1:pos:R:3:velo:R:3:radius:R:1:mass:R:1` (z = 0: both readers expect 3-vectors),
//! the cell as `Lattice`, and `Time=` and `PairCollisions=` (cumulative) in the comment line; rough discs add
//! `omega:R:1`, the angular velocity (counter-clockwise positive). Spheres (`granular3d`) write their three
//! coordinates, the box's height as the lattice's third vector, and `omega:R:3`.

use crate::types::math::{DIM, Spin, Vector, spin_components};
use std::fmt::Write as _;
use std::path::Path;

/// One frame's metadata.
#[derive(Clone, Copy, Debug)]
pub struct FrameInfo {
    /// Simulated time.
    pub time: f64,
    /// Cumulative pair collisions.
    pub pair_collisions: u64,
    /// Lower-left corner of the box.
    pub origin: Vector,
    /// Width and height of the box (and depth, spheres).
    pub length: Vector,
    /// Periodicity of each axis.
    pub periodic: [bool; DIM],
}

/// Format one frame; `disc(i)` gives position, velocity, radius and mass of disc i.
///
/// ```
/// use granular::output::xyz::{FrameInfo, format_frame, parse};
///
/// let info = FrameInfo { time: 1.5, pair_collisions: 3, origin: [0.0; 2], length: [4.0, 4.0], periodic: [true; 2] };
/// let text = format_frame(2, &info, |i| ([1.0 + i as f64, 2.0], [0.1, -0.2], 0.5, 1.0));
/// let frame = parse(&text)?;
/// assert_eq!(frame.pos, vec![[1.0, 2.0], [2.0, 2.0]]);
/// assert_eq!(frame.vel.unwrap()[1], [0.1, -0.2]);
/// # Ok::<(), granular::output::xyz::XyzError>(())
/// ```
pub fn format_frame(n: usize, info: &FrameInfo, disc: impl FnMut(usize) -> (Vector, Vector, f64, f64)) -> String {
    format_frame_with_spin(n, info, disc, &[])
}

/// [`format_frame`] with an `omega` column of each disc's angular velocity (none when `omega` is empty).
///
/// ```
/// use granular::output::xyz::{FrameInfo, format_frame_with_spin, parse};
///
/// let info = FrameInfo { time: 0.0, pair_collisions: 0, origin: [0.0; 2], length: [4.0, 4.0], periodic: [true; 2] };
/// let text = format_frame_with_spin(2, &info, |i| ([1.0 + i as f64, 2.0], [0.0; 2], 0.5, 1.0), &[0.25, -3.0]);
/// assert_eq!(parse(&text)?.omega, Some(vec![0.25, -3.0]));
/// # Ok::<(), granular::output::xyz::XyzError>(())
/// ```
pub fn format_frame_with_spin(
    n: usize,
    info: &FrameInfo,
    mut disc: impl FnMut(usize) -> (Vector, Vector, f64, f64),
    omega: &[Spin],
) -> String {
    let mut s = String::with_capacity(64 + n * 120);
    let tf = |b: bool| if b { "T" } else { "F" };
    // The third axis: a sphere's box, or for discs a slab of unit thickness centred on z = 0, never periodic.
    let (lz, oz, pz) = match (info.length.get(2), info.origin.get(2), info.periodic.get(2)) {
        (Some(l), Some(o), Some(&p)) => (l.to_string(), o.to_string(), tf(p)),
        _ => ("1.0".into(), "-0.5".into(), "F"),
    };
    let _ = writeln!(s, "{n}");
    let _ = writeln!(
        s,
        "Lattice=\"{} 0.0 0.0 0.0 {} 0.0 0.0 0.0 {lz}\" Origin=\"{} {} {oz}\" \
         Properties=id:I:1:pos:R:3:velo:R:3:radius:R:1:mass:R:1{} Time={:.17e} PairCollisions={} pbc=\"{} {} {pz}\"",
        info.length[0],
        info.length[1],
        info.origin[0],
        info.origin[1],
        if omega.is_empty() { String::new() } else { format!(":omega:R:{SPIN_COLUMNS}") },
        info.time,
        info.pair_collisions,
        tf(info.periodic[0]),
        tf(info.periodic[1])
    );
    for i in 0..n {
        let (p, v, r, m) = disc(i);
        let _ = write!(s, "{i} ");
        super::triple(&mut s, &p);
        super::triple(&mut s, &v);
        let _ = write!(s, "{r:.17e} {m:.17e}");
        for w in omega.get(i).map_or(&[][..], spin_components) {
            let _ = write!(s, " {w:.17e}");
        }
        s.push('\n');
    }
    s
}

/// Discs read from an extended-XYZ file.
#[derive(Clone, Debug, Default)]
pub struct Frame {
    /// Positions (x, y; x, y, z for spheres).
    pub pos: Vec<Vector>,
    /// Velocities, when the file has a `velo` column.
    pub vel: Option<Vec<Vector>>,
    /// Radii, when the file has a `radius` column.
    pub radius: Option<Vec<f64>>,
    /// Angular velocities, when the file has an `omega` column (rough discs).
    pub omega: Option<Vec<Spin>>,
    /// The comment line's `Time=`, when it has one.
    pub time: Option<f64>,
}

/// Errors reading an extended-XYZ file, with the line they were found on.
#[derive(Debug, thiserror::Error)]
pub enum XyzError {
    /// The file could not be read.
    #[error("cannot read: {0}")]
    Io(#[from] std::io::Error),
    #[error("line {line}: {message}")]
    /// The file is not extended XYZ as expected.
    Format {
        /// 1-based line number.
        line: usize,
        /// What is wrong there.
        message: String,
    },
}

fn bad(line: usize, message: impl Into<String>) -> XyzError {
    XyzError::Format { line, message: message.into() }
}

/// Columns of the `omega` property: a disc's one, a sphere's three.
const SPIN_COLUMNS: usize = if DIM == 2 { 1 } else { 3 };

/// Read the first frame of an extended-XYZ file: `pos` is required, `velo` and `radius` are used when present.
pub fn read(path: &Path) -> Result<Frame, XyzError> {
    parse(&std::fs::read_to_string(path)?)
}

/// Parse the first frame of extended-XYZ text.
pub fn parse(text: &str) -> Result<Frame, XyzError> {
    let mut lines = text.lines();
    let count_line = lines.next().ok_or_else(|| bad(1, "empty file; expected the number of discs"))?;
    let n: usize =
        count_line.trim().parse().map_err(|_| bad(1, format!("`{}` is not a disc count", count_line.trim())))?;
    let comment = lines.next().ok_or_else(|| bad(2, "missing comment line"))?;
    let props = comment.split_whitespace().find_map(|w| w.strip_prefix("Properties=")).unwrap_or("species:S:1:pos:R:3");
    let fields: Vec<&str> = props.split(':').collect();
    if fields.len() % 3 != 0 {
        return Err(bad(2, format!("Properties=`{props}` is not a list of name:type:columns triples")));
    }
    let mut col = 0usize;
    let (mut pos, mut velo, mut radius, mut omega) = (None, None, None, None);
    for t in fields.chunks(3) {
        let width: usize = t[2].parse().map_err(|_| bad(2, format!("column count `{}` of `{}`", t[2], t[0])))?;
        match t[0] {
            "pos" if width >= DIM => pos = Some(col),
            "velo" if width >= DIM => velo = Some(col),
            "radius" if width == 1 => radius = Some(col),
            "omega" if width == SPIN_COLUMNS => omega = Some(col),
            _ => {}
        }
        col += width;
    }
    let pos_col = pos.ok_or_else(|| {
        bad(2, if DIM == 2 { "no `pos` property with 2 or 3 columns" } else { "no `pos` property with 3 columns" })
    })?;
    let mut frame = Frame {
        pos: Vec::with_capacity(n.min(1 << 24)),
        vel: velo.map(|_| Vec::new()),
        radius: radius.map(|_| Vec::new()),
        omega: omega.map(|_| Vec::new()),
        time: comment.split_whitespace().find_map(|f| f.strip_prefix("Time=")).and_then(|t| t.parse().ok()),
    };
    for k in 0..n {
        let line_no = k + 3;
        let line = lines.next().ok_or_else(|| bad(line_no, format!("file ends after {k} of {n} discs")))?;
        let words: Vec<&str> = line.split_whitespace().collect();
        if words.len() < col {
            return Err(bad(line_no, format!("{} columns, Properties needs {col}", words.len())));
        }
        let num = |c: usize| -> Result<f64, XyzError> {
            let v: f64 = words[c].parse().map_err(|_| bad(line_no, format!("`{}` is not a number", words[c])))?;
            if v.is_finite() { Ok(v) } else { Err(bad(line_no, format!("`{}` is not finite", words[c]))) }
        };
        let vector = |c: usize| -> Result<Vector, XyzError> {
            let mut v = [0.0; DIM];
            for (a, x) in v.iter_mut().enumerate() {
                *x = num(c + a)?;
            }
            Ok(v)
        };
        frame.pos.push(vector(pos_col)?);
        if let (Some(c), Some(v)) = (velo, frame.vel.as_mut()) {
            v.push(vector(c)?);
        }
        if let (Some(c), Some(r)) = (radius, frame.radius.as_mut()) {
            r.push(num(c)?);
        }
        if let (Some(c), Some(w)) = (omega, frame.omega.as_mut()) {
            #[cfg(not(feature = "dim3"))]
            w.push(num(c)?);
            #[cfg(feature = "dim3")]
            w.push([num(c)?, num(c + 1)?, num(c + 2)?]);
        }
    }
    Ok(frame)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn written_frame_reads_back_exactly() {
        let info =
            FrameInfo { time: 1.25, pair_collisions: 7, origin: [0.0; 2], length: [4.0, 5.0], periodic: [true, false] };
        let text = format_frame(2, &info, |i| ([0.1 + i as f64, 1.0 / 3.0], [-0.7, 1e-300], 0.5, 1.0));
        assert!(text.lines().nth(1).unwrap().contains("Time=1.25") && text.contains("PairCollisions=7"));
        let f = parse(&text).unwrap();
        assert_eq!(f.pos, vec![[0.1, 1.0 / 3.0], [1.1, 1.0 / 3.0]]);
        assert_eq!(f.vel.unwrap()[1], [-0.7, 1e-300]);
        assert_eq!(f.radius.unwrap(), vec![0.5, 0.5]);
        assert_eq!(f.time, Some(1.25));
    }

    #[test]
    fn malformed_files_name_the_line() {
        for (text, needle) in [
            ("", "line 1"),
            ("x\n", "not a disc count"),
            ("2\nProperties=pos:R:2\n0 0\n", "line 4"),
            ("1\nProperties=pos:R:2\n0 abc\n", "`abc` is not a number"),
            ("1\nProperties=id:I:1\n0\n", "no `pos`"),
            ("1\nProperties=pos:R:2\n0 nan\n", "not finite"),
        ] {
            let e = parse(text).unwrap_err().to_string();
            assert!(e.contains(needle), "{text:?}: {e}");
        }
    }
}
