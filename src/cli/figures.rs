//! `--format svg|png|pdf` and `--dpi D` of every command that writes SVG pictures: after the command's own work,
//! every SVG under its output folder gets a PNG and/or PDF beside it (the SVG stays: the reports link it).

use granular::driver::RunError;
use granular::output::picture::{self, Format, Raster};
use granular::types::ConfigError;
use std::path::Path;

/// The picture formats a command writes.
#[derive(clap::Args, Debug, Clone)]
pub struct Figures {
    /// Picture formats: svg (default), png, pdf, or a list such as png,pdf. PNG and PDF are written beside each SVG
    /// (text in an embedded DejaVu Sans, the same on every machine); the SVG is always written.
    #[arg(long, default_value = "svg", value_name = "svg|png|pdf")]
    format: String,
    /// Resolution of PNG pictures in dots per inch (96 is one pixel per SVG unit).
    #[arg(long, default_value_t = 150.0)]
    dpi: f64,
}

impl Figures {
    /// The formats and raster settings, checked (before any work, so a typo does not cost a run).
    fn parse(&self) -> Result<(Vec<Format>, Raster), RunError> {
        let formats = Format::parse_list(&self.format).map_err(|word| {
            ConfigError::invalid(
                "--format",
                format!("\"{word}\""),
                "svg, png or pdf (or a comma-separated list of them)",
            )
        })?;
        let raster = self.raster(None);
        crate::studies::render::check_raster(&raster)?;
        Ok((formats, raster))
    }

    /// Refuse `--format` beside a one-file `--out` (one picture or a movie), whose extension names its format.
    pub fn only_for_folders(&self, out: &Path) -> Result<(), ConfigError> {
        if out.extension().is_some() && self.format != "svg" {
            return Err(ConfigError::invalid(
                "--format",
                format!("\"{}\"", self.format),
                "svg (with --out FILE, the file's extension names its format; --format is for a folder of frames)",
            ));
        }
        Ok(())
    }

    /// The PNG settings: `--dpi`, or `width` pixels across when given.
    pub fn raster(&self, width: Option<u32>) -> Raster {
        Raster { dpi: self.dpi, width }
    }

    /// Check the flags, run `work`, then convert every SVG under `dir`.
    pub fn around(&self, dir: &Path, work: impl FnOnce() -> Result<(), RunError>) -> Result<(), RunError> {
        let (formats, raster) = self.parse()?;
        work()?;
        let written = picture::convert_folder(dir, &formats, &raster)?;
        if !written.is_empty() {
            let names: Vec<&str> = formats.iter().filter(|f| **f != Format::Svg).map(|f| f.extension()).collect();
            println!("{}: {} pictures as {} beside their SVGs", dir.display(), written.len(), names.join(" and "));
        }
        Ok(())
    }
}
