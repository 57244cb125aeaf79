//! `granular render SNAPSHOT.xyz [--scene SCENE.toml] --out FILE.svg|FILE.png|FILE.pdf [--color speed|vx|height|id]
//! [--window x0,x1] [--top Y] [--dpi D] [--width PX] [--fps F] [--pixels P]`:
//! a snapshot drawn to scale, its scene's boundaries (the zero level of each boundary's clearance at the snapshot's
//! time), a caption and a colour bar; a folder of snapshots gives one frame per snapshot, on one colour scale, and
//! `movie.svg`, the frames as a looping animation, or with `--out FILE.gif` one looping GIF that slide software
//! plays (each frame the SVG picture rasterised, caption included), or with `--out FILE.png` the same movie as a
//! full-colour animated PNG (APNG). A GSD trajectory (`snapshots/trajectory.gsd`) is drawn as a folder of its
//! frames is, or its last frame alone to an `.svg` or `.pdf`.
//!
//! Spheres (a snapshot or trajectory of a 3D scene) are drawn as an orthographic projection onto two axes
//! (`--axes`, default `xz`: x across, z up, seen along y), depth-sorted (the farthest first) and shaded as balls;
//! `--slab d0,d1` keeps only the spheres whose centre lies in that range along the axis seen along.

use super::Print;
use granular::config::Scene;
use granular::driver::{RunError, write};
use granular::output::picture::{self, Raster};
use granular::output::render::{self, Drawn, View};
use granular::output::{gsd, movie, xyz};
use granular::types::ConfigError;
use std::path::{Path, PathBuf};

mod spheres;
pub use spheres::Axes;
use spheres::{Projected, project};

/// What sets a disc's colour.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ColourKey {
    /// |v|.
    Speed,
    /// v_x.
    Vx,
    /// y.
    Height,
    /// The disc's index in the file.
    Id,
}

impl ColourKey {
    /// The key of `--color`.
    pub fn parse(text: &str) -> Result<ColourKey, ConfigError> {
        match text {
            "speed" => Ok(ColourKey::Speed),
            "vx" => Ok(ColourKey::Vx),
            "height" => Ok(ColourKey::Height),
            "id" => Ok(ColourKey::Id),
            other => Err(ConfigError::invalid("--color", format!("\"{other}\""), "speed, vx, height or id")),
        }
    }

    /// What the colour bar says: for spheres (`axes`), with the axes' names.
    fn label(self, axes: Option<Axes>) -> String {
        match (self, axes) {
            (ColourKey::Speed, _) => "speed |v|".into(),
            (ColourKey::Vx, None) => "horizontal velocity v_x".into(),
            (ColourKey::Vx, Some(a)) => format!("horizontal velocity v_{}", Axes::name(a.across)),
            (ColourKey::Height, None) => "height y".into(),
            (ColourKey::Height, Some(a)) => format!("height {}", Axes::name(a.up)),
            (ColourKey::Id, None) => "disc index".into(),
            (ColourKey::Id, Some(_)) => "sphere index".into(),
        }
    }
}

/// One snapshot, read and checked; spheres projected onto the picture's plane.
struct Snapshot {
    frame: xyz::Frame,
    time: f64,
    /// Spheres: the projection, each drawn sphere's index in the file and full speed, and how many the file holds.
    spheres: Option<Projected>,
}

fn read(path: &Path, options: &Options) -> Result<Snapshot, RunError> {
    let bad = |e: &dyn std::fmt::Display| {
        ConfigError::invalid("SNAPSHOT", path.display(), format!("an extended-XYZ snapshot ({e})"))
    };
    // A snapshot of spheres has centres off the plane z = 0, where discs' files put theirs.
    if let Ok(f) = granular3d::output::xyz::read(path)
        && f.pos.iter().any(|p| p[2] != 0.0)
    {
        let time = f.time.unwrap_or(0.0);
        return Ok(project(f, time, options));
    }
    let frame = xyz::read(path).map_err(|e| bad(&e))?;
    let time = frame.time.unwrap_or(0.0);
    Ok(Snapshot { frame, time, spheres: None })
}

fn radius(f: &xyz::Frame, i: usize) -> f64 {
    f.radius.as_ref().map_or(0.5, |r| r[i])
}

fn value(key: ColourKey, s: &Snapshot, i: usize) -> Result<f64, ConfigError> {
    let f = &s.frame;
    let velocity = || {
        f.vel.as_ref().map(|v| v[i]).ok_or_else(|| {
            ConfigError::invalid("--color", "speed or vx", "a key the snapshot has data for: it has no `velo` column")
        })
    };
    Ok(match (key, &s.spheres) {
        (ColourKey::Speed, Some(Projected { speed: Some(speed), .. })) => speed[i],
        (ColourKey::Speed, _) => {
            let v = velocity()?;
            v[0].hypot(v[1])
        }
        (ColourKey::Vx, _) => velocity()?[0],
        (ColourKey::Height, _) => f.pos[i][1],
        (ColourKey::Id, Some(p)) => p.ids[i] as f64,
        (ColourKey::Id, None) => i as f64,
    })
}

/// A horizontal window `x0 < x1` to draw, in data units.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Window {
    /// Left edge.
    pub x0: f64,
    /// Right edge.
    pub x1: f64,
}

impl Window {
    /// The window of `--window x0,x1`.
    pub fn parse(text: &str) -> Result<Window, ConfigError> {
        Window::parse_flag("--window", text)
    }

    /// An interval `x0 < x1` given to the flag `flag` (`--window`, `--slab`) as x0,x1.
    pub fn parse_flag(flag: &str, text: &str) -> Result<Window, ConfigError> {
        let bad = |why: &str| ConfigError::invalid(flag, text, why);
        let (a, b) = text.split_once(',').ok_or_else(|| bad("x0,x1: two numbers separated by a comma"))?;
        let (x0, x1): (f64, f64) = (
            a.trim().parse().map_err(|_| bad("x0,x1: two numbers separated by a comma"))?,
            b.trim().parse().map_err(|_| bad("x0,x1: two numbers separated by a comma"))?,
        );
        if !(x0.is_finite() && x1.is_finite() && x1 > x0) {
            return Err(bad("x0,x1 with x1 > x0"));
        }
        Ok(Window { x0, x1 })
    }

    /// The window cut to the horizontal extent `[lo, hi]` of what can be drawn; an error if they do not overlap.
    fn within(self, lo: f64, hi: f64) -> Result<(f64, f64), ConfigError> {
        if self.x0 >= hi || self.x1 <= lo {
            return Err(ConfigError::invalid(
                "--window",
                format!("{},{}", self.x0, self.x1),
                format!("a window that overlaps the box's x range [{lo}, {hi}]"),
            ));
        }
        Ok((self.x0.max(lo), self.x1.min(hi)))
    }
}

/// What `render` draws besides the snapshot itself.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Options {
    /// What sets a disc's colour.
    pub colour: ColourKey,
    /// The horizontal window (the whole box, or every disc, if none).
    pub window: Option<Window>,
    /// The top of the view (the highest disc if none).
    pub top: Option<f64>,
    /// A GIF movie's frames per second.
    pub fps: f64,
    /// A GIF movie's width in pixels of the drawn area.
    pub pixels: u32,
    /// A PNG's resolution or width.
    pub raster: Raster,
    /// Spheres: the axes drawn (x across, z up if none).
    pub axes: Option<Axes>,
    /// Spheres: only those whose centre lies in this range along the axis the picture is seen along.
    pub slab: Option<Window>,
}

impl Default for Options {
    /// Coloured by speed, the whole box, up to the highest disc; a movie at 2 frames per second, 800 pixels wide; a
    /// PNG at 150 dpi.
    fn default() -> Options {
        Options {
            colour: ColourKey::Speed,
            window: None,
            top: None,
            fps: 2.0,
            pixels: 800,
            raster: Raster::default(),
            axes: None,
            slab: None,
        }
    }
}

impl Options {
    /// `--fps` (finite, > 0, at most 50: GIF counts delays in hundredths of a second), `--pixels` (16 … 4096),
    /// `--dpi` and `--width` ([`check_raster`]).
    pub fn check(&self) -> Result<(), ConfigError> {
        granular::types::check_range("--fps", self.fps, 0.01, 50.0)?;
        check_raster(&self.raster)?;
        if !(16..=4096).contains(&self.pixels) {
            return Err(ConfigError::invalid("--pixels", self.pixels, "a width from 16 to 4096 pixels"));
        }
        Ok(())
    }
}

/// `--dpi` within [`Raster::DPI`] and `--width` within [`Raster::WIDTH`].
pub fn check_raster(raster: &Raster) -> Result<(), ConfigError> {
    granular::types::check_range("--dpi", raster.dpi, Raster::DPI.0, Raster::DPI.1)?;
    let (lo, hi) = Raster::WIDTH;
    if let Some(w) = raster.width.filter(|w| !(lo..=hi).contains(w)) {
        return Err(ConfigError::invalid("--width", w, format!("a width from {lo} to {hi} pixels")));
    }
    Ok(())
}

/// Whether `input` is a GSD trajectory (a file of frames: drawn like a folder of snapshots, or its last frame
/// alone to an `.svg` or `.pdf`).
fn is_trajectory(input: &Path) -> bool {
    !input.is_dir() && input.extension().is_some_and(|x| x == "gsd")
}

/// Every frame of a GSD trajectory (of discs, or of spheres projected) as a snapshot.
fn trajectory(input: &Path, options: &Options) -> Result<Vec<Snapshot>, RunError> {
    let frames: Vec<Snapshot> = match gsd::read_discs(input) {
        Ok(discs) => discs
            .into_iter()
            .map(|d| Snapshot {
                time: d.time,
                frame: xyz::Frame {
                    pos: d.pos,
                    vel: Some(d.vel),
                    radius: Some(d.radius),
                    omega: (!d.omega.is_empty()).then_some(d.omega),
                    time: Some(d.time),
                },
                spheres: None,
            })
            .collect(),
        Err(e) => granular3d::output::gsd::read_discs(input)
            .map_err(|_| ConfigError::invalid("SNAPSHOT", input.display(), format!("a GSD trajectory ({e})")))?
            .into_iter()
            .map(|d| {
                let frame = granular3d::output::xyz::Frame {
                    pos: d.pos,
                    vel: Some(d.vel),
                    radius: Some(d.radius),
                    omega: None,
                    time: Some(d.time),
                };
                project(frame, d.time, options)
            })
            .collect(),
    };
    if frames.is_empty() {
        return Err(ConfigError::invalid("SNAPSHOT", input.display(), "a GSD trajectory with a frame").into());
    }
    Ok(frames)
}

/// The snapshots to draw: `input` itself, every frame of a GSD trajectory (its last alone for a still picture), or
/// every `*.xyz` of the folder `input` in name order.
fn snapshots(input: &Path, out: &Path, options: &Options) -> Result<Vec<Snapshot>, RunError> {
    if is_trajectory(input) {
        let mut all = trajectory(input, options)?;
        if out.extension().is_some_and(|x| x == "svg" || x == "pdf") {
            all.drain(..all.len() - 1);
        }
        return Ok(all);
    }
    if !input.is_dir() && out.extension().is_some_and(|x| x == "gif") {
        return Err(ConfigError::invalid(
            "--out",
            out.display(),
            "a .svg, .png or .pdf file for one snapshot (a .gif movie is made from a folder of snapshots)",
        )
        .into());
    }
    if input.is_dir() && out.extension().is_some_and(|x| x == "svg" || x == "pdf") {
        return Err(ConfigError::invalid(
            "--out",
            out.display(),
            "for a folder of snapshots: a folder (one SVG frame each), FILE.gif or FILE.png (a movie)",
        )
        .into());
    }
    if !input.is_dir() {
        if picture::Format::of(out).is_none() {
            return Err(ConfigError::invalid("--out", out.display(), "a file ending in .svg, .png or .pdf").into());
        }
        return Ok(vec![read(input, options)?]);
    }
    let mut files: Vec<PathBuf> = std::fs::read_dir(input)
        .map_err(|source| ConfigError::Io { path: input.to_path_buf(), source })?
        .flatten()
        .map(|e| e.path())
        .filter(|p| p.extension().is_some_and(|x| x == "xyz"))
        .collect();
    files.sort();
    if files.is_empty() {
        return Err(ConfigError::invalid(
            "SNAPSHOT",
            input.display(),
            "a snapshot file, or a folder with .xyz snapshots",
        )
        .into());
    }
    files.iter().map(|p| read(p, options)).collect()
}

/// A boundary's clearance of a point of the picture's plane at a time.
type Clearance = Box<dyn Fn([f64; 2], f64) -> f64>;

/// The scene a picture is drawn with: its box in the picture's plane and each boundary's clearance there.
struct Backdrop {
    /// The box's lower corner and sides, in the picture's plane.
    origin: [f64; 2],
    size: [f64; 2],
    /// Each boundary's clearance of a point of the picture's plane at a time (spheres: on the plane through the
    /// slab's middle, or the box's, along the axis seen along).
    clearance: Vec<Clearance>,
}

/// The backdrop of the scene file `scene` (none without one), of the snapshots' dimension.
fn backdrop(scene: Option<&Path>, options: &Options, spheres: bool) -> Result<Option<Backdrop>, RunError> {
    let Some(path) = scene else { return Ok(None) };
    let dimensions = Scene::dimensions_of(path, &[])?;
    if (dimensions == 3) != spheres {
        let what = if spheres { "a scene of spheres (three-component domain.size)" } else { "a scene of discs" };
        return Err(ConfigError::invalid("--scene", path.display(), format!("{what}, as the snapshot is")).into());
    }
    if !spheres {
        let s = Scene::load(path, &[])?;
        let (_, mut boundaries) = granular::scene::plugins(&s);
        let domain = s.domain_info();
        let clearance = boundaries
            .drain(..)
            .map(|mut b| {
                b.prepare(&domain);
                Box::new(move |p: [f64; 2], t: f64| b.clearance(p, 0.0, t)) as Clearance
            })
            .collect();
        return Ok(Some(Backdrop { origin: s.domain.origin, size: s.domain.size, clearance }));
    }
    let s = granular3d::config::Scene::load(path, &[])
        .map_err(|e| ConfigError::invalid("--scene", path.display(), format!("a valid scene of spheres ({e})")))?;
    let axes = options.axes.unwrap_or_default();
    let (a, u, d) = (axes.across, axes.up, axes.depth());
    let depth = options.slab.map_or(s.domain.origin[d] + 0.5 * s.domain.size[d], |w| 0.5 * (w.x0 + w.x1));
    let (_, mut boundaries) = granular3d::scene::plugins(&s);
    let domain = s.domain_info();
    let clearance = boundaries
        .drain(..)
        .map(|mut b| {
            b.prepare(&domain);
            Box::new(move |p: [f64; 2], t: f64| {
                let mut q = [depth; 3];
                (q[a], q[u]) = (p[0], p[1]);
                b.clearance(q, 0.0, t)
            }) as Clearance
        })
        .collect();
    let (o, l) = (s.domain.origin, s.domain.size);
    Ok(Some(Backdrop { origin: [o[a], o[u]], size: [l[a], l[u]], clearance }))
}

/// The horizontal extent drawn: the scene's box, or the discs' of every snapshot.
fn extent(backdrop: Option<&Backdrop>, snapshots: &[Snapshot]) -> (f64, f64) {
    if let Some(b) = backdrop {
        return (b.origin[0], b.origin[0] + b.size[0]);
    }
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for f in snapshots.iter().map(|s| &s.frame) {
        for (i, p) in f.pos.iter().enumerate() {
            lo = lo.min(p[0] - radius(f, i));
            hi = hi.max(p[0] + radius(f, i));
        }
    }
    (lo, hi)
}

/// One colour scale and one view for every frame.
fn scales(
    options: &Options,
    backdrop: Option<&Backdrop>,
    snapshots: &[Snapshot],
) -> Result<((f64, f64), View), ConfigError> {
    let (lo, hi) = extent(backdrop, snapshots);
    let (x0, x1) = match options.window {
        Some(w) => w.within(lo, hi)?,
        None => (lo, hi),
    };
    let (mut vmin, mut vmax, mut ymin, mut ymax) = (f64::INFINITY, f64::NEG_INFINITY, f64::INFINITY, f64::NEG_INFINITY);
    for s in snapshots {
        for i in 0..s.frame.pos.len() {
            let v = value(options.colour, s, i)?;
            vmin = vmin.min(v);
            vmax = vmax.max(v);
            ymin = ymin.min(s.frame.pos[i][1] - radius(&s.frame, i));
            ymax = ymax.max(s.frame.pos[i][1] + radius(&s.frame, i));
        }
    }
    let range = match options.colour {
        ColourKey::Speed => (0.0, vmax.max(1e-12)),
        ColourKey::Vx => (-vmax.abs().max(vmin.abs()).max(1e-12), vmax.abs().max(vmin.abs()).max(1e-12)),
        _ if vmax > vmin => (vmin, vmax),
        _ => (vmin - 0.5, vmin + 0.5),
    };
    if let Some(b) = backdrop {
        ymin = ymin.min(b.origin[1]);
    }
    if !ymin.is_finite() {
        return Err(ConfigError::invalid("--slab", format!("{:?}", options.slab), "a slab that holds a sphere"));
    }
    if let Some(t) = options.top {
        if !(t.is_finite() && t > ymin) {
            return Err(ConfigError::invalid("--top", t, format!("a height above the lowest drawn point, {ymin}")));
        }
        ymax = t;
    }
    let pad = 0.02 * (x1 - x0).max(ymax - ymin);
    Ok((range, View { min: [x0 - pad, ymin - pad], max: [x1 + pad, ymax + pad] }))
}

/// A number to the digits a caption needs: four significant ones, trailing zeros dropped (6000, 12.5, 0.00123),
/// scientific notation outside 10⁻³ … 10⁶.
fn sensible(x: f64) -> String {
    let a = x.abs();
    if a == 0.0 {
        return "0".into();
    }
    if !(1e-3..1e6).contains(&a) {
        return format!("{x:.3e}");
    }
    let digits = (3 - a.log10().floor() as i32).max(0) as usize;
    let s = format!("{x:.digits$}");
    if s.contains('.') { s.trim_end_matches('0').trim_end_matches('.').to_string() } else { s }
}

/// The figure's caption: the time, the window drawn, how many discs of the snapshot it shows and what the colour
/// says (σ = m = 1, and g = 1 under gravity); for spheres the axes, the slab and "spheres".
fn caption(s: &Snapshot, view: &View, drawn: usize, options: &Options) -> String {
    let (names, what, total) = match &s.spheres {
        Some(p) => ([Axes::name(p.axes.across), Axes::name(p.axes.up)], "spheres", p.total),
        None => (['x', 'y'], "discs", s.frame.pos.len()),
    };
    let shown = if drawn == total { format!("all {total} {what}") } else { format!("{drawn} of {total} {what}") };
    let slab = match (&s.spheres, options.slab) {
        (Some(p), Some(w)) => format!(", {} from {} to {}", Axes::name(p.axes.depth()), sensible(w.x0), sensible(w.x1)),
        _ => String::new(),
    };
    format!(
        "t = {}; {} from {} to {}, {} from {} to {}{slab} (σ); {shown}, coloured by {}",
        sensible(s.time),
        names[0],
        sensible(view.min[0]),
        sensible(view.max[0]),
        names[1],
        sensible(view.min[1]),
        sensible(view.max[1]),
        options.colour.label(s.spheres.as_ref().map(|p| p.axes))
    )
}

/// Whether `input` is drawn as many frames (a folder of snapshots, or a GSD trajectory unless to a still `.svg` or
/// `.pdf`, which draws its last frame) and whether they go to one movie file (`out` a `.gif` or `.png`; otherwise
/// one SVG frame each in the folder `out`).
fn frames_and_movie(input: &Path, out: &Path) -> (bool, bool) {
    let still = out.extension().is_some_and(|x| x == "svg" || x == "pdf");
    let folder = input.is_dir() || (is_trajectory(input) && !still);
    (folder, folder && out.extension().is_some_and(|x| x == "gif" || x == "png"))
}

/// One snapshot's picture over `view` on the colour scale `range` (spheres shaded), and how many discs it shows.
fn picture_of(
    s: &Snapshot,
    view: &View,
    backdrop: Option<&Backdrop>,
    range: (f64, f64),
    options: &Options,
) -> Result<(String, usize), ConfigError> {
    let key = options.colour;
    let discs: Vec<Drawn> = (0..s.frame.pos.len())
        .map(|i| Ok(Drawn { pos: s.frame.pos[i], radius: radius(&s.frame, i), value: value(key, s, i)? }))
        .collect::<Result<_, ConfigError>>()?;
    let mut segments = vec![];
    for clearance in backdrop.iter().flat_map(|b| &b.clearance) {
        segments.extend(render::zero_contour(view, 400, |p| clearance(p, s.time)));
    }
    let drawn = discs.iter().filter(|d| (0..2).all(|a| d.pos[a] >= view.min[a] && d.pos[a] <= view.max[a])).count();
    let title = caption(s, view, drawn, options);
    let label = key.label(s.spheres.as_ref().map(|p| p.axes));
    let text = if s.spheres.is_some() {
        render::spheres_svg(&title, view, &discs, &segments, range, &label)
    } else {
        render::svg(&title, view, &discs, &segments, range, &label)
    };
    Ok((text, drawn))
}

/// Render a snapshot file to `out` (`.svg`, `.png` at `options.raster`, or `.pdf`), every `*.xyz` of a folder to
/// `out/frame_NNNNN.svg` and `movie.svg`, or a folder to one looping movie when `out` ends in `.gif` or `.png` (an
/// animated PNG; `options.fps`, `options.pixels`), with a progress bar on a terminal.
pub fn render(input: &Path, scene: Option<&Path>, out: &Path, options: &Options, print: Print) -> Result<(), RunError> {
    options.check()?;
    let (folder, one_movie) = frames_and_movie(input, out);
    let snapshots = snapshots(input, out, options)?;
    let spheres = snapshots.iter().any(|s| s.spheres.is_some());
    if !spheres && (options.axes.is_some() || options.slab.is_some()) {
        let flag = if options.slab.is_some() { "--slab" } else { "--axes" };
        return Err(ConfigError::invalid(flag, input.display(), "a snapshot of spheres (a 3D scene's)").into());
    }
    let backdrop = backdrop(scene, options, spheres)?;
    let (range, view) = scales(options, backdrop.as_ref(), &snapshots)?;
    if folder && !one_movie {
        std::fs::create_dir_all(out).map_err(|source| RunError::Write { path: out.to_path_buf(), source })?;
    }
    let key = options.colour;
    let (mut frames, mut pictures) = (vec![], vec![]);
    let progress = indicatif::ProgressBar::new(snapshots.len() as u64);
    if !folder {
        progress.set_draw_target(indicatif::ProgressDrawTarget::hidden());
    }
    // A GIF frame's width: `--pixels` across the drawn area, the caption and colour bar beside it to scale.
    let (_, pw, ph) = render::scale(&view);
    let frame_raster = Raster {
        width: Some((f64::from(options.pixels) * render::layout(pw, ph).1 / pw).round() as u32),
        ..options.raster
    };
    for (k, s) in snapshots.iter().enumerate() {
        progress.inc(1);
        let (text, drawn) = picture_of(s, &view, backdrop.as_ref(), range, options)?;
        if one_movie {
            let frame = picture::rgba(&text, &frame_raster).map_err(|e| {
                ConfigError::invalid("--out", out.display(), format!("a movie whose frames can be drawn ({e})"))
            })?;
            pictures.push(frame);
            continue;
        }
        let target = if folder { out.join(format!("frame_{k:05}.svg")) } else { out.to_path_buf() };
        if folder {
            write(&target, text.as_bytes())?;
        } else {
            picture::save(&target, &text, &options.raster)?;
        }
        frames.push(text);
        if !folder {
            let what = if s.spheres.is_some() { "spheres" } else { "discs" };
            print(&format!("{}: {drawn} {what} drawn", target.display()));
        }
    }
    progress.finish_and_clear();
    if one_movie {
        let bytes = if out.extension().is_some_and(|x| x == "png") {
            picture::apng(&pictures, options.fps)?
        } else {
            movie::gif(&pictures, options.fps).map_err(|e| {
                ConfigError::invalid("--out", out.display(), format!("a GIF the encoder can write ({e})"))
            })?
        };
        write(out, &bytes)?;
        let (t0, t1) = (snapshots[0].time, snapshots[snapshots.len() - 1].time);
        print(&format!(
            "{}: {} frames (t = {} … {}), {} fps, coloured by {}",
            out.display(),
            pictures.len(),
            sensible(t0),
            sensible(t1),
            options.fps,
            key.label(spheres.then(|| options.axes.unwrap_or_default()))
        ));
    } else if folder {
        // The frames as one looping animation, half a second each.
        write(&out.join("movie.svg"), render::animated(&frames, 0.5).as_bytes())?;
        print(&format!("{}: {} frames and movie.svg", out.display(), snapshots.len()));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn captions_give_numbers_to_sensible_digits() {
        for (x, want) in [(6000.0, "6000"), (12.5, "12.5"), (0.00123, "0.00123"), (624.0, "624"), (-0.01, "-0.01")] {
            assert_eq!(sensible(x), want);
        }
        assert_eq!(sensible(0.0), "0");
        assert_eq!(sensible(2.5e7), "2.500e7");
    }
}
