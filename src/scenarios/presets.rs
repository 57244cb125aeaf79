//! Smaller scenarios: the hard-disc gas, homogeneous cooling, a strip between a thermal and an elastic wall, and
//! Eggers' two vibrated compartments joined by a slit.

use crate::config::{ConfigError, check_positive, check_range};
use serde::{Deserialize, Serialize};

fn parse(text: String) -> toml::Table {
    toml::from_str(&text).expect("generated scene parses")
}

/// Side of the square periodic box holding `n` discs of diameter 1 at area fraction φ: L = √(nπ/(4φ)).
fn periodic_side(key: &str, n: u64, phi: f64) -> Result<f64, ConfigError> {
    check_range(&format!("scenario.{key}"), phi, 1e-9, 0.78)?;
    if n == 0 {
        return Err(ConfigError::invalid("scenario.count", 0, "an integer ≥ 1"));
    }
    Ok((n as f64 * std::f64::consts::PI / (4.0 * phi)).sqrt())
}

fn periodic_box(n: u64, phi: f64, temperature: f64, rule: &str) -> Result<toml::Table, ConfigError> {
    let l = periodic_side("area_fraction", n, phi)?;
    check_range("scenario.temperature", temperature, 0.0, f64::MAX)?;
    Ok(parse(format!(
        "[domain]\nsize = [{l:?}, {l:?}]\nperiodic = [\"x\", \"y\"]\n\
         [[particles]]\ncount = {n}\nplacement = \"lattice\"\ntemperature = {temperature:?}\n[collision]\n{rule}\n"
    )))
}

/// Elastic hard-disc gas in a periodic square box, from a square lattice.
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Equilibrium {
    /// Number of discs (σ = 1).
    pub count: u64,
    /// Area fraction φ of the discs in the box.
    pub area_fraction: f64,
    /// Initial temperature (default 1).
    #[serde(default = "unit")]
    pub temperature: f64,
}

impl Equilibrium {
    /// The scene tables this scenario expands to.
    pub fn tables(&self) -> Result<toml::Table, ConfigError> {
        periodic_box(self.count, self.area_fraction, self.temperature, "type = \"elastic\"")
    }
}

/// Homogeneous cooling of discs with constant restitution in a periodic square box.
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Cooling {
    /// Number of discs (σ = 1).
    pub count: u64,
    /// Area fraction φ of the discs in the box.
    pub area_fraction: f64,
    /// Constant restitution e in [0, 1].
    pub restitution: f64,
    /// Initial temperature (default 1).
    #[serde(default = "unit")]
    pub temperature: f64,
}

impl Cooling {
    /// The scene tables this scenario expands to.
    pub fn tables(&self) -> Result<toml::Table, ConfigError> {
        check_range("scenario.restitution", self.restitution, 0.0, 1.0)?;
        let rule = format!("type = \"constant\"\nrestitution = {:?}", self.restitution);
        periodic_box(self.count, self.area_fraction, self.temperature, &rule)
    }
}

fn unit() -> f64 {
    1.0
}

/// Discs between a thermal wall (bottom, T_w) and an elastic wall (top), periodic along x, no gravity.
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ThermalStrip {
    /// Number of discs (σ = 1).
    pub count: u64,
    /// Width of the strip (periodic along x).
    pub width: f64,
    /// Height: the elastic wall's y.
    pub height: f64,
    /// Temperature T_w of the thermal wall at y = 0.
    pub wall_temperature: f64,
    /// Restitution of disc–disc collisions.
    #[serde(default = "unit")]
    pub restitution: f64,
}

impl ThermalStrip {
    /// The scene tables this scenario expands to.
    pub fn tables(&self) -> Result<toml::Table, ConfigError> {
        check_positive("scenario.width", self.width)?;
        check_positive("scenario.height", self.height)?;
        check_range("scenario.wall_temperature", self.wall_temperature, 0.0, f64::MAX)?;
        check_range("scenario.restitution", self.restitution, 0.0, 1.0)?;
        let (w, h, t, e, n) = (self.width, self.height, self.wall_temperature, self.restitution, self.count);
        Ok(parse(format!(
            "[domain]\nsize = [{w:?}, {h:?}]\nperiodic = [\"x\"]\n\
             [[particles]]\ncount = {n}\nplacement = \"random\"\ntemperature = {t:?}\n\
             [collision]\ntype = \"constant\"\nrestitution = {e:?}\n\
             [[boundary]]\ntype = \"thermal_base\"\ntemperature = {t:?}\n\
             [[boundary]]\ntype = \"wall\"\npoint = [0.0, {h:?}]\nnormal = [0.0, -1.0]\n"
        )))
    }
}

/// Eggers' compartments (Phys. Rev. Lett. 83, 5322, 1999): a vibrated box of two chambers of width
/// `chamber_width` each, separated by a wall with a slit of width `slit_width` at height `slit_height`.
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Compartments {
    /// Number of discs (σ = 1).
    pub count: u64,
    /// Width of each chamber.
    pub chamber_width: f64,
    /// Height of the slit's lower edge above the base.
    pub slit_height: f64,
    /// Height of the slit.
    pub slit_width: f64,
    /// Top of the dividing wall.
    pub divider_height: f64,
    /// Restitution of disc–disc collisions.
    pub restitution: f64,
    /// The base: `type` and its keys (`amplitude`, `omega`, … as the base model needs).
    pub base: toml::Table,
}

impl Compartments {
    /// The scene tables this scenario expands to.
    pub fn tables(&self) -> Result<toml::Table, ConfigError> {
        check_positive("scenario.chamber_width", self.chamber_width)?;
        check_positive("scenario.slit_width", self.slit_width)?;
        check_range("scenario.slit_height", self.slit_height, 0.0, f64::MAX)?;
        check_range("scenario.restitution", self.restitution, 0.0, 1.0)?;
        if self.divider_height <= self.slit_height + self.slit_width {
            return Err(ConfigError::invalid(
                "scenario.divider_height",
                self.divider_height,
                "a height above the slit's top (slit_height + slit_width)",
            ));
        }
        let (c, n, e) = (self.chamber_width, self.count, self.restitution);
        let (low, high, top) = (self.slit_height, self.slit_height + self.slit_width, self.divider_height);
        let w = 2.0 * c;
        let mut table = parse(format!(
            "[domain]\nsize = [{w:?}, {:?}]\ngravity = [0.0, -1.0]\n\
             [[particles]]\ncount = {n}\nplacement = \"random\"\nregion = [[0.0, 0.6], [{w:?}, {:?}]]\ntemperature = 1.0\n\
             [collision]\ntype = \"constant\"\nrestitution = {e:?}\n\
             [[boundary]]\ntype = \"wall\"\npoint = [0.0, 0.0]\nnormal = [1.0, 0.0]\n\
             [[boundary]]\ntype = \"wall\"\npoint = [{w:?}, 0.0]\nnormal = [-1.0, 0.0]\n\
             [[boundary]]\ntype = \"compound\"\nparts = [{{ shape = \"segment\", a = [{c:?}, 0.0], b = [{c:?}, {low:?}] }}, \
             {{ shape = \"segment\", a = [{c:?}, {high:?}], b = [{c:?}, {top:?}] }}]\n",
            2.0 * top,
            top
        ));
        if let Some(toml::Value::Array(b)) = table.get_mut("boundary") {
            b.insert(0, toml::Value::Table(self.base.clone()));
        }
        Ok(table)
    }
}
