//! Pictures for papers and slides: an SVG document written as SVG, as PNG (rasterised by resvg on tiny-skia) or as
//! PDF (vector, by svg2pdf), its text always set in the DejaVu Sans embedded in this crate, so that a picture looks
//! the same on every machine whatever fonts it has. One SVG unit is one CSS pixel (1/96 inch): a PNG at `dpi` has
//! `dpi/96` pixels per unit and records that resolution; a PDF page is the picture's size at 96 units per inch.

use std::path::{Path, PathBuf};

/// The font every picture's text is set in: DejaVu Sans, subset to Latin-1, Greek, punctuation, super- and
/// subscripts, arrows and mathematical operators (assets/fonts/LICENSE).
pub const FONT: &[u8] = include_bytes!("../../assets/fonts/DejaVuSans-subset.ttf");

/// Whether this build writes PNG, PDF and GIF (the `pictures` feature); without it [`encode`] refuses them.
pub const AVAILABLE: bool = cfg!(feature = "pictures");

/// A picture's file format.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Format {
    /// The SVG document itself.
    Svg,
    /// A raster image (8-bit RGBA).
    Png,
    /// A one-page vector PDF.
    Pdf,
}

impl Format {
    /// The format a file name's extension asks for (`.svg`, `.png`, `.pdf`), if any.
    pub fn of(path: &Path) -> Option<Format> {
        match path.extension()?.to_str()? {
            "svg" => Some(Format::Svg),
            "png" => Some(Format::Png),
            "pdf" => Some(Format::Pdf),
            _ => None,
        }
    }

    /// The file extension.
    pub fn extension(self) -> &'static str {
        match self {
            Format::Svg => "svg",
            Format::Png => "png",
            Format::Pdf => "pdf",
        }
    }

    /// The formats of a comma-separated list such as `png,pdf` (each once, in order); the word that is not a
    /// format otherwise.
    pub fn parse_list(text: &str) -> Result<Vec<Format>, String> {
        let mut out = vec![];
        for word in text.split(',').map(str::trim) {
            let f = Format::of(Path::new(&format!("x.{word}"))).ok_or_else(|| word.to_string())?;
            if !out.contains(&f) {
                out.push(f);
            }
        }
        Ok(out)
    }
}

/// How a PNG is sized: `dpi` pixels per inch of the SVG's size (96 units per inch), or a fixed width in pixels.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Raster {
    /// Resolution, pixels per inch (96 gives one pixel per SVG unit).
    pub dpi: f64,
    /// Width in pixels instead of `dpi` (the height keeps the picture's aspect ratio).
    pub width: Option<u32>,
}

impl Default for Raster {
    /// 150 dpi, a common resolution for figures on screen and in drafts.
    fn default() -> Raster {
        Raster { dpi: 150.0, width: None }
    }
}

impl Raster {
    /// The resolutions allowed, dots per inch.
    pub const DPI: (f64, f64) = (10.0, 2400.0);
    /// The widths allowed, pixels.
    pub const WIDTH: (u32, u32) = (16, 16_384);
}

/// Why a picture could not be made.
#[derive(Debug, thiserror::Error)]
pub enum PictureError {
    /// The SVG did not parse (a bug in the writer that made it).
    #[error("the SVG does not parse: {0}")]
    Parse(String),
    /// The PNG would be empty or larger than the rasteriser allows.
    #[error("a {width:.0} × {height:.0} pixel picture: {why}")]
    Size {
        /// Width in pixels.
        width: f64,
        /// Height in pixels.
        height: f64,
        /// What is allowed.
        why: &'static str,
    },
    /// The PDF converter or the PNG encoder failed.
    #[error("{0}")]
    Encode(String),
    /// This build has no rasteriser (the `pictures` feature is off).
    #[error("this build of granular has no PNG, PDF or GIF output (built without the `pictures` feature)")]
    NotBuilt,
    /// A file name whose extension is not a picture format.
    #[error("{0}: a picture is a file ending in .svg, .png or .pdf")]
    Extension(PathBuf),
    /// A file that could not be read or written.
    #[error("{path}: {source}")]
    Io {
        /// The file.
        path: PathBuf,
        /// Why.
        source: std::io::Error,
    },
}

fn io(path: &Path) -> impl FnOnce(std::io::Error) -> PictureError + '_ {
    move |source| PictureError::Io { path: path.to_path_buf(), source }
}

/// The bytes of `svg` as `format`.
///
/// ```
/// use granular::output::picture::{encode, Format, Raster};
/// let svg = r#"<svg xmlns="http://www.w3.org/2000/svg" width="200" height="100"><rect width="100%" height="100%"
///     fill="white"/><text x="10" y="50" font-family="sans-serif" font-size="20">ε = 0.75 ± 0.01</text></svg>"#;
/// let png = encode(svg, Format::Png, &Raster { dpi: 192.0, width: None })?;
/// assert_eq!(&png[1..4], b"PNG");
/// // 192 dpi is two pixels per SVG unit: 400 × 200 (the IHDR chunk's big-endian width and height).
/// assert_eq!(u32::from_be_bytes(png[16..20].try_into()?), 400);
/// assert_eq!(u32::from_be_bytes(png[20..24].try_into()?), 200);
/// assert!(encode(svg, Format::Pdf, &Raster::default())?.starts_with(b"%PDF-"));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn encode(svg: &str, format: Format, raster: &Raster) -> Result<Vec<u8>, PictureError> {
    match format {
        Format::Svg => Ok(svg.as_bytes().to_vec()),
        Format::Png => {
            let (w, h, rgba, dpi) = engine::rgba(svg, raster)?;
            engine::png(w, h, &rgba, dpi)
        }
        Format::Pdf => engine::pdf(svg),
    }
}

/// `svg` rasterised as straight (not premultiplied) RGBA: width, height and the bytes, row by row.
pub fn rgba(svg: &str, raster: &Raster) -> Result<(u32, u32, Vec<u8>), PictureError> {
    engine::rgba(svg, raster).map(|(w, h, bytes, _)| (w, h, bytes))
}

/// An animated PNG (APNG: full colour, unlike a GIF's 256) of equally sized straight-RGBA `frames`, `fps` frames per
/// second, looping forever.
pub fn apng(frames: &[(u32, u32, Vec<u8>)], fps: f64) -> Result<Vec<u8>, PictureError> {
    engine::apng(frames, fps)
}

/// Write `svg` to `path` in the format its extension names (`.svg`, `.png`, `.pdf`), atomically.
pub fn save(path: &Path, svg: &str, raster: &Raster) -> Result<(), PictureError> {
    let format = Format::of(path).ok_or_else(|| PictureError::Extension(path.to_path_buf()))?;
    let bytes = encode(svg, format, raster)?;
    super::write_atomic(path, &bytes).map_err(io(path))
}

/// Beside every SVG under `dir` (its sub-folders too), the same picture in each of `formats` (SVG itself is
/// skipped: it is there), unless a copy at least as new as the SVG is already there; animated SVGs (`movie.svg`),
/// which have no one picture, are skipped. Returns the files written.
pub fn convert_folder(dir: &Path, formats: &[Format], raster: &Raster) -> Result<Vec<PathBuf>, PictureError> {
    use rayon::prelude::*;
    let wanted: Vec<Format> = formats.iter().copied().filter(|f| *f != Format::Svg).collect();
    if wanted.is_empty() || !dir.is_dir() {
        return Ok(vec![]);
    }
    let (mut svgs, mut stack) = (vec![], vec![dir.to_path_buf()]);
    while let Some(d) = stack.pop() {
        for p in std::fs::read_dir(&d).map_err(io(&d))?.flatten() {
            let p = p.path();
            if p.is_dir() {
                stack.push(p);
            } else if Format::of(&p) == Some(Format::Svg) {
                svgs.push(p);
            }
        }
    }
    svgs.sort();
    let modified = |q: &Path| std::fs::metadata(q).and_then(|m| m.modified()).ok();
    let jobs: Vec<(&PathBuf, Format)> = svgs
        .iter()
        .flat_map(|p| wanted.iter().map(move |f| (p, *f)))
        .filter(
            |(p, f)| !matches!((modified(&p.with_extension(f.extension())), modified(p)), (Some(t), Some(s)) if t >= s),
        )
        .collect();
    let written: Vec<Option<PathBuf>> = jobs
        .par_iter()
        .map(|(p, f)| {
            let text = std::fs::read_to_string(p).map_err(io(p))?;
            if text.contains("<animate") {
                return Ok(None);
            }
            let target = p.with_extension(f.extension());
            let bytes = encode(&text, *f, raster)?;
            super::write_atomic(&target, &bytes).map_err(io(&target))?;
            Ok(Some(target))
        })
        .collect::<Result<_, PictureError>>()?;
    Ok(written.into_iter().flatten().collect())
}

#[cfg(feature = "pictures")]
mod engine {
    use super::{FONT, PictureError, Raster};
    use resvg::tiny_skia::{Pixmap, Transform};
    use resvg::usvg;
    use std::sync::{Arc, OnceLock};

    /// Largest side of a PNG, in pixels.
    const MAX_SIDE: f64 = 16_384.0;

    /// Pixels per SVG unit for a picture `width` units wide: `--width` pixels across, else `--dpi`/96.
    fn scale(raster: &Raster, width: f64) -> f64 {
        raster.width.map_or(raster.dpi / 96.0, |w| f64::from(w) / width)
    }

    /// The parser's options: only the embedded font, under every generic family name.
    fn options() -> &'static usvg::Options<'static> {
        static OPTIONS: OnceLock<usvg::Options<'static>> = OnceLock::new();
        OPTIONS.get_or_init(|| {
            let mut db = usvg::fontdb::Database::new();
            db.load_font_data(FONT.to_vec());
            db.set_sans_serif_family("DejaVu Sans");
            db.set_serif_family("DejaVu Sans");
            db.set_monospace_family("DejaVu Sans");
            usvg::Options { font_family: "DejaVu Sans".into(), fontdb: Arc::new(db), ..usvg::Options::default() }
        })
    }

    fn tree(svg: &str) -> Result<usvg::Tree, PictureError> {
        usvg::Tree::from_str(svg, options()).map_err(|e| PictureError::Parse(e.to_string()))
    }

    /// Width, height, straight RGBA bytes and the resolution in dots per inch.
    pub(super) fn rgba(svg: &str, raster: &Raster) -> Result<(u32, u32, Vec<u8>, f64), PictureError> {
        let tree = tree(svg)?;
        let size = tree.size();
        let (w, h) = (f64::from(size.width()), f64::from(size.height()));
        let s = scale(raster, w);
        let (pw, ph) = ((w * s).round(), (h * s).round());
        if !(pw >= 1.0 && ph >= 1.0 && pw <= MAX_SIDE && ph <= MAX_SIDE) {
            return Err(PictureError::Size { width: pw, height: ph, why: "each side from 1 to 16384 pixels" });
        }
        let mut pixmap = Pixmap::new(pw as u32, ph as u32).ok_or(PictureError::Size {
            width: pw,
            height: ph,
            why: "more memory than a pixmap can have",
        })?;
        resvg::render(&tree, Transform::from_scale(s as f32, s as f32), &mut pixmap.as_mut());
        let bytes = pixmap
            .pixels()
            .iter()
            .flat_map(|p| {
                let c = p.demultiply();
                [c.red(), c.green(), c.blue(), c.alpha()]
            })
            .collect();
        Ok((pw as u32, ph as u32, bytes, 96.0 * s))
    }

    /// An 8-bit RGBA PNG that records its resolution (pHYs, pixels per metre).
    pub(super) fn png(w: u32, h: u32, rgba: &[u8], dpi: f64) -> Result<Vec<u8>, PictureError> {
        let mut out = Vec::new();
        let fail = |e: png::EncodingError| PictureError::Encode(format!("PNG encoder: {e}"));
        {
            let mut encoder = png::Encoder::new(&mut out, w, h);
            encoder.set_color(png::ColorType::Rgba);
            encoder.set_depth(png::BitDepth::Eight);
            let per_metre = (dpi / 0.0254).round() as u32;
            encoder.set_pixel_dims(Some(png::PixelDimensions {
                xppu: per_metre,
                yppu: per_metre,
                unit: png::Unit::Meter,
            }));
            let mut writer = encoder.write_header().map_err(fail)?;
            writer.write_image_data(rgba).map_err(fail)?;
        }
        Ok(out)
    }

    /// Frames as one looping APNG; each frame's delay fps⁻¹ as a fraction of a second (in milliseconds).
    pub(super) fn apng(frames: &[(u32, u32, Vec<u8>)], fps: f64) -> Result<Vec<u8>, PictureError> {
        let Some(&(w, h, _)) = frames.first() else { return Ok(vec![]) };
        let mut out = Vec::new();
        let fail = |e: png::EncodingError| PictureError::Encode(format!("APNG encoder: {e}"));
        {
            let mut encoder = png::Encoder::new(&mut out, w, h);
            encoder.set_color(png::ColorType::Rgba);
            encoder.set_depth(png::BitDepth::Eight);
            encoder.set_animated(frames.len() as u32, 0).map_err(fail)?;
            encoder.set_frame_delay((1000.0 / fps).round().clamp(1.0, 65_535.0) as u16, 1000).map_err(fail)?;
            let mut writer = encoder.write_header().map_err(fail)?;
            for (_, _, rgba) in frames {
                writer.write_image_data(rgba).map_err(fail)?;
            }
            writer.finish().map_err(fail)?;
        }
        Ok(out)
    }

    /// A one-page PDF, 96 SVG units to the inch, text as the embedded font's glyphs.
    pub(super) fn pdf(svg: &str) -> Result<Vec<u8>, PictureError> {
        let tree = tree(svg)?;
        let page = svg2pdf::PageOptions { dpi: 96.0 };
        svg2pdf::to_pdf(&tree, svg2pdf::ConversionOptions::default(), page)
            .map_err(|e| PictureError::Encode(format!("PDF converter: {e}")))
    }
}

#[cfg(not(feature = "pictures"))]
mod engine {
    use super::{PictureError, Raster};

    pub(super) fn rgba(_: &str, _: &Raster) -> Result<(u32, u32, Vec<u8>, f64), PictureError> {
        Err(PictureError::NotBuilt)
    }

    pub(super) fn png(_: u32, _: u32, _: &[u8], _: f64) -> Result<Vec<u8>, PictureError> {
        Err(PictureError::NotBuilt)
    }

    pub(super) fn pdf(_: &str) -> Result<Vec<u8>, PictureError> {
        Err(PictureError::NotBuilt)
    }

    pub(super) fn apng(_: &[(u32, u32, Vec<u8>)], _: f64) -> Result<Vec<u8>, PictureError> {
        Err(PictureError::NotBuilt)
    }
}

#[cfg(all(test, feature = "pictures"))]
mod tests {
    use super::*;

    const SVG: &str = r##"<svg xmlns="http://www.w3.org/2000/svg" width="120" height="60" font-family="sans-serif">
<rect width="100%" height="100%" fill="white"/><rect x="10" y="10" width="20" height="20" fill="#ff0000"/>
<text x="40" y="40" font-size="24">σ ⟨v²⟩</text></svg>"##;

    #[test]
    fn a_png_is_the_picture_at_its_resolution_with_its_text_drawn() {
        let (w, h, bytes) = rgba(SVG, &Raster { dpi: 96.0, width: None }).unwrap();
        assert_eq!((w, h), (120, 60));
        let px = |x: u32, y: u32| &bytes[4 * (y * w + x) as usize..4 * (y * w + x) as usize + 4];
        assert_eq!(px(20, 20), [255, 0, 0, 255], "the red square");
        assert_eq!(px(5, 5), [255, 255, 255, 255], "the white background");
        // The text's glyphs (from the embedded font, whatever the machine has) darken pixels right of the square.
        let dark = (40..120).flat_map(|x| (15..45).map(move |y| (x, y))).filter(|&(x, y)| px(x, y)[0] < 128).count();
        assert!(dark > 50, "{dark} dark pixels where the text is");
        let (w2, h2, _) = rgba(SVG, &Raster { dpi: 96.0, width: Some(360) }).unwrap();
        assert_eq!((w2, h2), (360, 180));
    }

    #[test]
    fn formats_parse_from_names_and_lists() {
        assert_eq!(Format::of(Path::new("a/b.pdf")), Some(Format::Pdf));
        assert_eq!(Format::of(Path::new("a/b.jpg")), None);
        assert_eq!(Format::parse_list("png, pdf,png").unwrap(), [Format::Png, Format::Pdf]);
        assert_eq!(Format::parse_list("png,tiff").unwrap_err(), "tiff");
        let tall = r#"<svg xmlns="http://www.w3.org/2000/svg" width="10" height="10000"/>"#;
        let e = encode(tall, Format::Png, &Raster { dpi: 96.0, width: Some(160) }).unwrap_err();
        assert!(matches!(e, PictureError::Size { .. }), "{e}");
    }
}
