//! The paper's vibrated box (Sunthar & Kumaran): inelastic discs under gravity in a box of width W with elastic
//! side walls, an open top and a vibrating base. Parameters map to the engine's as `docs/model.md` derives
//! from the paper's definitions:
//! N_discs = Nσ W, T_ref = π Nσ / (4ν°), e = √(1 − 2√2 ε/(π Nσ)), U₀ = √(ε T_ref), ω = (g/√T_ref)/ratio,
//! and the base's velocity amplitude aω from U₀ by one of the readings of [`WallVelocity`] (σ = m = g = 1).
//!
//! Spheres (`depth` D, the granular3d library): the same box with a depth — x across (side walls at 0 and W),
//! y the depth (periodic, or walls at 0 and D with `depth_walls`), z up — and N = Nσ W D spheres, Nσ per σ² of
//! base. The drive (U₀, ω, a, e) is derived exactly as for discs from (Nσ, ε, ν°, frequency ratio), so a bed of
//! any depth is driven as the paper's: ν° and T_ref are the 2D mapping's parameters, not the 3D bed's base
//! volume fraction or temperature.

use crate::boundary::{Base, Boundary, Drive, VibratingBase, Wall};
use crate::collision::{CollisionRule, Constant, Rough, Tc};
use crate::config::{Domain, Particles, Scenario, Scene, word_or_table};
use crate::theory::mapping::{PAPER_NU0, PAPER_WIDTH, reference_temperature};
use crate::types::math::{UP, Vector, ZERO};
use crate::types::{ConfigError, check_positive, check_range};
use serde::{Deserialize, Serialize};

fn epsilon() -> f64 {
    0.75
}
fn nu0() -> f64 {
    PAPER_NU0
}
fn ratio() -> f64 {
    0.01
}
fn width() -> f64 {
    PAPER_WIDTH
}
fn tc_default() -> f64 {
    1e-4
}
fn base() -> Box<dyn Boundary> {
    Box::new(VibratingBase::default())
}

/// How the paper's wall velocity U₀ sets the base's velocity amplitude aω (`docs/model.md`, "Two readings of
/// U₀"). The paper defines U₀² as "the mean square velocity of the vibrating surface" but balances energy with a
/// gain of 2U₀² per base collision (its eq. 1); a flux-weighted sinusoidal base gains 4⟨U²⟩ = 2(aω)², so only
/// one of the two can hold at once.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum WallVelocity {
    /// aω = U₀: the gain is 2U₀² per base collision, the balance behind eq. 1, so the bed sits at T ≈ T_ref and
    /// the paper's e, ε and ν° hold together. The default.
    #[default]
    Amplitude,
    /// ⟨U²⟩ = U₀², aω = √2 U₀: the text's words; the bed sits at T ≈ 2 T_ref.
    Rms,
    /// The rms drive with e re-derived so that the bed sits at T_ref. The rms drive gains 4U₀² per base
    /// collision, twice the paper's 2U₀²; the dilute balance T ∝ gain/(Nσ(1 − e²)) keeps T = T_ref only if the
    /// loss doubles too: ε = π Nσ (1 − e²)/(4√2). That needs ε ≤ π Nσ/(4√2) ≈ 0.555 Nσ (e ≥ 0); the paper's
    /// ε = 0.75 at Nσ = 1 has no such e and is refused.
    RmsCorrectedE,
}

impl WallVelocity {
    /// The key's value as written in a scene.
    pub fn name(self) -> &'static str {
        match self {
            WallVelocity::Amplitude => "amplitude",
            WallVelocity::Rms => "rms",
            WallVelocity::RmsCorrectedE => "rms_corrected_e",
        }
    }

    /// Every reading, in the order the report lists them.
    pub const ALL: [WallVelocity; 3] = [WallVelocity::Amplitude, WallVelocity::Rms, WallVelocity::RmsCorrectedE];

    /// The bed temperature the drive gives, over T_ref: the gain per base collision (∝ (aω)²) over the loss
    /// per pair collision (∝ 1 − e²) at the same ε, relative to the paper's balance (measured: 0.985, 1.98,
    /// 0.958, docs/model.md).
    pub fn temperature_per_t_ref(self) -> f64 {
        self.speed_per_u0().powi(2) * self.epsilon_per_loss() * 2.0 * std::f64::consts::SQRT_2
    }

    /// aω / U₀.
    fn speed_per_u0(self) -> f64 {
        match self {
            WallVelocity::Amplitude => 1.0,
            WallVelocity::Rms | WallVelocity::RmsCorrectedE => std::f64::consts::SQRT_2,
        }
    }

    /// ε per unit (1 − e²)·π Nσ: 1/(2√2) for the paper's balance, 1/(4√2) for the rms drive's doubled gain.
    fn epsilon_per_loss(self) -> f64 {
        match self {
            WallVelocity::Amplitude | WallVelocity::Rms => 1.0 / (2.0 * std::f64::consts::SQRT_2),
            WallVelocity::RmsCorrectedE => 1.0 / (4.0 * std::f64::consts::SQRT_2),
        }
    }
}

impl<'de> Deserialize<'de> for WallVelocity {
    /// A name of [`WallVelocity::ALL`]; anything else is refused with the key, the value and the allowed names.
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let text = String::deserialize(d)?;
        WallVelocity::ALL.into_iter().find(|w| w.name() == text).ok_or_else(|| {
            serde::de::Error::custom(format!(
                "scenario.wall_velocity = {text:?} is not a reading of U₀; allowed: {}",
                WallVelocity::ALL.map(|w| format!("{:?}", w.name())).join(", ")
            ))
        })
    }
}

/// A point or vector with `x` across, `y` along the depth (spheres only) and `up` along the vertical.
fn at(x: f64, y: f64, up: f64) -> Vector {
    let mut v = ZERO;
    v[0] = x;
    if UP == 2 {
        v[1] = y;
    }
    v[UP] = up;
    v
}

/// Discs a cell at the base holds with the default cell size (between the 1.5 and 3 that measured fastest in the
/// benchmark boxes).
const DISCS_PER_BASE_CELL: f64 = 2.0;

/// The paper's control parameters.
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct VibratedBox {
    /// Monolayers at rest, Nσ (N discs per unit width).
    #[serde(default = "crate::types::one")]
    pub n_sigma: f64,
    /// ε = U₀²/T_ref.
    #[serde(default = "epsilon")]
    pub epsilon: f64,
    /// Area fraction at the base, ν° = π N g σ²/(4T).
    #[serde(default = "nu0")]
    pub nu0: f64,
    /// (g/√T_ref)/ω: bed frequency over wall frequency.
    #[serde(default = "ratio")]
    pub frequency_ratio: f64,
    /// Box width W.
    #[serde(default = "width")]
    pub width: f64,
    /// Which reading of U₀ sets the base's velocity amplitude: `"amplitude"` (aω = U₀, default), `"rms"`
    /// (aω = √2 U₀) or `"rms_corrected_e"` (aω = √2 U₀ with e re-derived so that the bed sits at T_ref; only
    /// for ε ≤ 0.555 Nσ).
    #[serde(default)]
    pub wall_velocity: WallVelocity,
    /// The base: a registered base (`type` and any of its keys; a misspelt key or a wall is refused); its
    /// `amplitude` and `omega` (vibrating and stochastic bases), `temperature` (thermal, default T_ref) and `speed`
    /// (sawtooth, default aω) are derived from the drive unless given ([`Base::take_drive`]).
    #[serde(default = "base", deserialize_with = "crate::boundary::deserialize_base")]
    pub base: Box<dyn Boundary>,
    /// Restitution of the side walls.
    #[serde(default = "crate::types::one")]
    pub wall_restitution: f64,
    /// TC-model contact time (Luding & McNamara 1998): a collision within t_c of a disc's previous one is elastic.
    /// Guards the dense region against inelastic collapse at e ≈ 0.57; 0 switches the guard off.
    #[serde(default = "tc_default")]
    pub t_c: f64,
    /// Height of the cell grid (discs may fly above it); default 8 T_ref/g + 4Nσ.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub height: Option<f64>,
    /// Width and height of the neighbour cells; default √(2 T/(Nσ g)) at the expected bed temperature T (at
    /// least one diameter), so that a cell at the base holds about two discs: the bed is a dilute gas whose
    /// events are mostly cell crossings when cells are one diameter wide.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub cell_size: Option<f64>,
    /// Graded rows of the neighbour grid: a `domain.cell_rows` table, or `"auto"`, rows chosen from the scene
    /// ([`BoxRows::Auto`]). Off by default (docs/performance.md, "Cells that follow the gas").
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub cell_rows: Option<BoxRows>,
    /// Rough discs in place of smooth ones: the pair rule becomes `rough` (inside the TC guard) with this
    /// tangential restitution and inertia, and the base and side walls get the walls' tangential restitution.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rough: Option<RoughBox>,
    /// Spheres: the box's depth D (y; a three-dimensional bed, N = Nσ W D). Refused for discs.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub depth: Option<f64>,
    /// Spheres: elastic walls at y = 0 and y = D (the side walls' restitution) in place of a periodic depth;
    /// needed for D < 3 (a monolayer between plates).
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub depth_walls: bool,
}

/// `scenario.cell_rows`: rows given outright, or chosen from the scene.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum BoxRows {
    /// `"auto"`: rows of the cell width at the base, each next one taller by the factor exp(w/H) by which the
    /// barometric density at the expected bed temperature T falls across the lowest row (H = T/g, w the cell
    /// width), up to the grid's height: the second row of a barometric gas holds about as many discs as the
    /// first, rows higher up fewer (geometric growth lags the density's exponential fall), and a disc in the
    /// dilute gas aloft has fewer rows to cross.
    Auto,
    /// A `domain.cell_rows` table.
    Rows(crate::types::CellRows),
}

impl BoxRows {
    /// The rows for a box whose cells are `cell` wide, whose bed sits at `temperature` under g = 1, and whose
    /// grid is `height` high.
    pub fn rows(self, cell: f64, temperature: f64, height: f64) -> crate::types::CellRows {
        match self {
            BoxRows::Rows(rows) => rows,
            BoxRows::Auto => crate::types::CellRows {
                base: cell,
                growth: (cell / temperature).exp().min(10.0),
                cap: Some(height.max(cell)),
            },
        }
    }
}

impl Serialize for BoxRows {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        match self {
            BoxRows::Auto => s.serialize_str("auto"),
            BoxRows::Rows(rows) => rows.serialize(s),
        }
    }
}

impl<'de> Deserialize<'de> for BoxRows {
    /// `"auto"` or a `{ base, growth, cap }` table; anything else is refused with the key and what is allowed.
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let allowed = "\"auto\" or a table { base, growth, cap }";
        Ok(word_or_table(d, "scenario.cell_rows", "auto", allowed)?.map_or(BoxRows::Auto, BoxRows::Rows))
    }
}

/// The `rough` table of a vibrated box.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RoughBox {
    /// Tangential restitution β of pair collisions, in [−1, 1].
    pub tangential_restitution: f64,
    /// Tangential restitution of impacts on the base and the side walls (absent: smooth walls).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub wall_tangential_restitution: Option<f64>,
    /// Moment-of-inertia factor q, I = q m R² (default ½, a uniform disc; spheres 2/5, a solid sphere).
    #[serde(default = "crate::collision::uniform_disc")]
    pub inertia: f64,
}

impl Default for VibratedBox {
    fn default() -> Self {
        VibratedBox {
            n_sigma: crate::types::one(),
            epsilon: epsilon(),
            nu0: nu0(),
            frequency_ratio: ratio(),
            width: width(),
            wall_velocity: WallVelocity::default(),
            base: base(),
            wall_restitution: crate::types::one(),
            t_c: tc_default(),
            height: None,
            cell_size: None,
            cell_rows: None,
            rough: None,
            depth: None,
            depth_walls: false,
        }
    }
}

/// Engine parameters derived from the paper's.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Derived {
    /// Number of discs, N = Nσ W.
    pub discs: u64,
    /// Restitution e = √(1 − 2√2 ε / (π Nσ)) (`rms_corrected_e`: √(1 − 4√2 ε / (π Nσ))).
    pub restitution: f64,
    /// Reference temperature T_ref = π Nσ / (4 ν°).
    pub t_ref: f64,
    /// U₀ = √(ε T_ref): the paper's wall velocity.
    pub u0: f64,
    /// Base angular frequency ω = 1 / (√T_ref × frequency_ratio).
    pub omega: f64,
    /// Base amplitude a = aω / ω.
    pub amplitude: f64,
    /// aω: U₀ under the amplitude reading, √2 U₀ under the rms ones.
    pub wall_speed: f64,
    /// The reading that set `wall_speed` (and, for `rms_corrected_e`, `restitution`).
    pub reading: WallVelocity,
}

impl Derived {
    /// The drive every base model takes its parameters from: the vibration (a, ω), with T_ref as its thermal
    /// equivalent.
    pub fn drive(&self) -> Drive {
        Drive { amplitude: self.amplitude, omega: self.omega, temperature: self.t_ref }
    }
}

impl VibratedBox {
    /// Height of the layer the particles start in, above the base: it holds discs at area fraction ¼. Between
    /// plates less than 3σ apart (a periodic depth is at least 3σ) the spheres' centres have less than 2σ of the
    /// depth to themselves, and the layer holds them at a quarter of its area seen from the front, as it holds
    /// discs. A deeper bed: a quarter of the room the centres have (the depth, less a diameter between plates, by
    /// the layer less a diameter), which random placement fills well below its jamming near 0.385.
    fn start_layer(&self, depth: f64) -> f64 {
        let per_particle = if UP == 1 { std::f64::consts::PI / 4.0 } else { std::f64::consts::PI / 6.0 };
        let thin = if UP == 2 && depth < 3.0 { self.n_sigma * depth * std::f64::consts::PI } else { 0.0 };
        if UP == 2 && depth >= 3.0 {
            let room = if self.depth_walls { depth - 1.0 } else { depth };
            self.n_sigma * depth * per_particle / (0.25 * room) + 1.0
        } else {
            (self.n_sigma * per_particle / 0.25).max(thin)
        }
        .max(2.0)
    }

    /// The base with every key it takes from this point's drive filled in (keys the user gave are kept).
    pub fn driven_base(&self) -> Result<Box<dyn Boundary>, ConfigError> {
        let mut base = self.base.clone();
        self.base_of(&mut base)?.take_drive(&self.derive()?.drive());
        Ok(base)
    }

    /// `base` as the [`Base`] it is (`scenario.base` is refused at parse time if it is not one; a scenario built
    /// in Rust gets the same refusal here).
    pub fn base_of<'a>(&self, base: &'a mut Box<dyn Boundary>) -> Result<&'a mut dyn Base, ConfigError> {
        let kind = format!("\"{}\"", base.typetag_name());
        base.as_base_mut().ok_or_else(|| ConfigError::invalid("scenario.base.type", kind, "a registered base model"))
    }

    /// The base's depth in σ: 1 for discs (a line of base), D for spheres; `depth` refused for discs and required
    /// for spheres, naming the key.
    fn base_depth(&self) -> Result<f64, ConfigError> {
        match (crate::types::math::DIM, self.depth) {
            (2, None) => Ok(1.0),
            (2, Some(d)) => Err(ConfigError::invalid(
                "scenario.depth",
                d,
                "no depth for discs: a depth makes the box one of spheres (granular3d)",
            )),
            (_, None) => Err(ConfigError::invalid("scenario.depth", "(none)", "the box's depth D for spheres")),
            (_, Some(d)) => {
                check_range("scenario.depth", d, 1.0, 1e6)?;
                if !self.depth_walls && d < 3.0 {
                    return Err(ConfigError::invalid(
                        "scenario.depth",
                        d,
                        "at least 3 for a periodic depth (a periodic axis holds 3 diameters); set \
                         scenario.depth_walls = true for plates at y = 0 and D",
                    ));
                }
                Ok(d)
            }
        }
    }

    /// The base, the side walls at x = 0 and W, and for spheres between plates the walls at y = 0 and D.
    fn boundaries(&self, base: Box<dyn Boundary>, w: f64, depth: f64) -> Vec<Box<dyn Boundary>> {
        let walls = |point: Vector, normal: Vector| -> Box<dyn Boundary> {
            Box::new(Wall {
                point,
                normal,
                restitution: self.wall_restitution,
                tangential_restitution: self.rough.and_then(|r| r.wall_tangential_restitution),
                ..Wall::default()
            })
        };
        let mut boundary = vec![base, walls(ZERO, at(1.0, 0.0, 0.0)), walls(at(w, 0.0, 0.0), at(-1.0, 0.0, 0.0))];
        if self.depth_walls {
            boundary.extend([walls(ZERO, at(0.0, 1.0, 0.0)), walls(at(0.0, depth, 0.0), at(0.0, -1.0, 0.0))]);
        }
        boundary
    }

    /// The paper's mapping (Sunthar & Kumaran, section 2; see the module documentation).
    ///
    /// ```
    /// use granular::config::Scene;
    /// use granular::scenarios::VibratedBox;
    ///
    /// // The paper's reference point, Nσ = 1 and ε = 0.75 (`granular config show scenes/paper.toml`).
    /// let d = VibratedBox { epsilon: 0.75, ..VibratedBox::default() }.derive()?;
    /// assert!((d.restitution - 0.569880).abs() < 1e-6);
    /// assert!((d.t_ref - 10.199976).abs() < 1e-6);
    /// // The default reading: the base's velocity amplitude is U₀.
    /// assert!((d.wall_speed - d.u0).abs() < 1e-12);
    /// # Ok::<(), granular::types::ConfigError>(())
    /// ```
    pub fn derive(&self) -> Result<Derived, ConfigError> {
        check_positive("scenario.n_sigma", self.n_sigma)?;
        check_positive("scenario.nu0", self.nu0)?;
        check_positive("scenario.frequency_ratio", self.frequency_ratio)?;
        check_positive("scenario.width", self.width)?;
        check_range("scenario.wall_restitution", self.wall_restitution, 0.0, 1.0)?;
        check_range("scenario.t_c", self.t_c, 0.0, f64::MAX)?;
        let reading = self.wall_velocity;
        // ε = π Nσ (1 − e²) × epsilon_per_loss: e = 0 is the most ε can be.
        let most = std::f64::consts::PI * self.n_sigma * reading.epsilon_per_loss();
        check_range("scenario.epsilon", self.epsilon, 0.0, most)?;
        let t_ref = reference_temperature(self.n_sigma, self.nu0);
        let restitution = (1.0 - self.epsilon / most).sqrt();
        let u0 = (self.epsilon * t_ref).sqrt();
        let omega = 1.0 / (t_ref.sqrt() * self.frequency_ratio);
        let wall_speed = reading.speed_per_u0() * u0;
        let discs = (self.n_sigma * self.width * self.base_depth()?).round();
        if discs < 1.0 || discs > crate::config::MAX_DISCS as f64 {
            return Err(ConfigError::invalid(
                "scenario.width",
                self.width,
                "a width holding 1 to 10⁸ discs at this n_sigma",
            ));
        }
        Ok(Derived {
            discs: discs as u64,
            restitution,
            t_ref,
            u0,
            omega,
            amplitude: wall_speed / omega,
            wall_speed,
            reading,
        })
    }
}

#[typetag::serde(name = "vibrated_box")]
impl Scenario for VibratedBox {
    /// The scene: the box, its discs at rest height, the TC-guarded rule, the base and the two side walls.
    fn scene(&self) -> Result<Scene, ConfigError> {
        let d = self.derive()?;
        let height = self.height.unwrap_or(8.0 * d.t_ref + 4.0 * self.n_sigma);
        check_positive("scenario.height", height)?;
        // The base model takes what it needs from the drive; the paper's reference temperature is its thermal
        // equivalent.
        let mut base = self.driven_base()?;
        // Lowest base position: the grid starts there.
        let floor = self.base_of(&mut base)?.lowest(&d.drive());
        let (w, depth) = (self.width, self.base_depth()?);
        let layer = self.start_layer(depth);
        let bed_temperature = d.t_ref * d.reading.temperature_per_t_ref();
        // About DISCS_PER_BASE_CELL in a cell at the base, where the density is Nσ g/T per σ (per σ² for spheres).
        let per_cell = DISCS_PER_BASE_CELL * bed_temperature / self.n_sigma;
        let default_cell = if UP == 1 { per_cell.sqrt() } else { per_cell.cbrt() };
        // A periodic depth holds at least three cells.
        let most = if UP == 2 && !self.depth_walls { depth / 3.0 } else { f64::INFINITY };
        let cell = self.cell_size.unwrap_or(default_cell.max(1.0).min(most));
        if cell > most {
            return Err(ConfigError::invalid(
                "scenario.cell_size",
                cell,
                format!("at most a third of the periodic depth, {most}"),
            ));
        }
        check_positive("scenario.cell_size", cell)?;
        let rows = self.cell_rows.map(|rows| rows.rows(cell, bed_temperature, height));
        let periodic = if UP == 2 && !self.depth_walls { vec![crate::config::Axis::Y] } else { vec![] };
        let inner: Box<dyn CollisionRule> = match &self.rough {
            Some(r) => Box::new(Rough {
                restitution: d.restitution,
                tangential_restitution: r.tangential_restitution,
                inertia: r.inertia,
            }),
            None => Box::new(Constant { restitution: d.restitution }),
        };
        if let Some(w) = self.rough.and_then(|r| r.wall_tangential_restitution) {
            let kind = format!("\"{}\"", base.typetag_name());
            let slot = self.base_of(&mut base)?.tangential_restitution_mut().ok_or_else(|| {
                ConfigError::invalid(
                    "scenario.base.type",
                    kind,
                    "a base that can be rough (rough.wall_tangential_restitution is set)",
                )
            })?;
            *slot = Some(w);
        }
        let y0 = d.amplitude + 0.01;
        let boundary = self.boundaries(base, w, depth);
        Ok(Scene {
            domain: Domain {
                size: at(w, depth, height),
                origin: at(0.0, 0.0, floor),
                gravity: at(0.0, 0.0, -1.0),
                periodic,
                cell_size: Some(cell),
                cell_rows: rows,
                neighbour_shell: None,
            },
            particles: vec![Particles {
                count: d.discs,
                region: Some([at(0.0, 0.0, y0), at(w, depth, y0 + layer)]),
                temperature: d.t_ref,
                ..Particles::default()
            }],
            collision: Box::new(Tc { t_c: self.t_c, inner }),
            boundary,
            ..Scene::default()
        })
    }

    /// Derived values as TOML comment lines, for `granular config show`.
    fn describe(&self) -> Result<Option<String>, ConfigError> {
        let d = self.derive()?;
        Ok(Some(format!(
            "# vibrated_box: Nσ = {}, ε = {}, ν° = {}, (g/√T)/ω = {}, W = {}\n\
             # wall_velocity = \"{}\": {}\n\
             # derived: discs = {}, e = {:.6}, T_ref = {:.6}, U₀ = {:.6}, aω = {:.6}, ω = {:.6}, a = {:.6}; TC guard t_c = {}\n",
            self.n_sigma,
            self.epsilon,
            self.nu0,
            self.frequency_ratio,
            self.width,
            d.reading.name(),
            match d.reading {
                WallVelocity::Amplitude => "aω = U₀ (gain 2U₀² per base collision; bed near T_ref)",
                WallVelocity::Rms => "aω = √2 U₀ (⟨U²⟩ = U₀²; bed near 2 T_ref)",
                WallVelocity::RmsCorrectedE => "aω = √2 U₀, e = √(1 − 4√2 ε/(π Nσ)) (doubled loss: bed near T_ref)",
            },
            d.discs,
            d.restitution,
            d.t_ref,
            d.u0,
            d.wall_speed,
            d.omega,
            d.amplitude,
            self.t_c
        )))
    }

    fn observables(&self) -> Vec<String> {
        vec!["box".into()]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn papers_values_map_as_physics_md_states() {
        // The paper's values (docs/model.md): e ≈ 0.570, T_ref ≈ 10.2, U₀ ≈ 2.77, ω ≈ 31.3, N = 624.
        let pi = std::f64::consts::PI;
        for reading in WallVelocity::ALL {
            let epsilon = if reading == WallVelocity::RmsCorrectedE { 0.5 } else { 0.75 };
            let d = VibratedBox { wall_velocity: reading, epsilon, ..VibratedBox::default() }.derive().unwrap();
            assert_eq!(d.discs, 624);
            assert_eq!(d.reading, reading);
            assert!((d.t_ref - 10.2).abs() < 0.05, "{}", d.t_ref);
            assert!((d.omega - 31.3).abs() < 0.05, "{}", d.omega);
            // Exact identities behind those numbers.
            assert!((d.t_ref - pi / (4.0 * 0.077)).abs() < 1e-12);
            assert!((d.u0 * d.u0 - epsilon * d.t_ref).abs() < 1e-12);
            assert!((d.omega * d.t_ref.sqrt() - 100.0).abs() < 1e-9);
            assert!((d.amplitude * d.omega - d.wall_speed).abs() < 1e-12);
            let (speed, loss) = match reading {
                // aω = U₀ ≈ 2.77, a ≈ 0.088; e from ε = πNσ(1 − e²)/(2√2).
                WallVelocity::Amplitude => (1.0, 2.0 * 2f64.sqrt()),
                // aω = √2 U₀ ≈ 3.91, a ≈ 0.125.
                WallVelocity::Rms => (2f64.sqrt(), 2.0 * 2f64.sqrt()),
                // The same drive, e from ε = πNσ(1 − e²)/(4√2).
                WallVelocity::RmsCorrectedE => (2f64.sqrt(), 4.0 * 2f64.sqrt()),
            };
            assert!((d.wall_speed - speed * d.u0).abs() < 1e-12);
            assert!((d.restitution.powi(2) - (1.0 - loss * epsilon / pi)).abs() < 1e-12);
        }
        let amplitude = VibratedBox::default().derive().unwrap();
        assert!((amplitude.restitution - 0.570).abs() < 5e-4 && (amplitude.amplitude - 0.0884).abs() < 5e-4);
        let rms = VibratedBox { wall_velocity: WallVelocity::Rms, ..VibratedBox::default() }.derive().unwrap();
        assert!((rms.restitution - 0.570).abs() < 5e-4 && (rms.amplitude - 0.125).abs() < 5e-4);
        assert!((amplitude.u0 - 2.766).abs() < 5e-3, "{}", amplitude.u0);
        // ε = 0.5: 1 − e² = 4√2 × 0.5/π ≈ 0.900, e ≈ 0.316; the paper's ε = 0.75 has no e ≥ 0.
        let corrected = |epsilon| {
            VibratedBox { wall_velocity: WallVelocity::RmsCorrectedE, epsilon, ..VibratedBox::default() }.derive()
        };
        assert!((corrected(0.5).unwrap().restitution - 0.3158).abs() < 5e-4);
        let err = corrected(0.75).unwrap_err().to_string();
        assert!(err.contains("scenario.epsilon") && err.contains("0.555"), "{err}");
    }

    #[test]
    fn epsilon_beyond_total_inelasticity_is_refused() {
        let b = VibratedBox { epsilon: 2.0, ..VibratedBox::default() };
        let err = b.derive().unwrap_err().to_string();
        assert!(err.contains("scenario.epsilon"), "{err}");
    }
}
