//! The scene file reader and writer: TOML text → [`Scene`] (with `--set` overrides and a `[scenario]`'s expansion)
//! and back. The only place TOML is parsed or written for a scene.

use super::{Run, Scenario, Scene};
use crate::observe::Observer;
use crate::types::ConfigError;
use serde::{Deserialize, Serialize};
use std::path::Path;

impl Scene {
    /// Read a scene file, apply `--set key.path=value` overrides, parse and validate.
    pub fn load(path: &Path, overrides: &[String]) -> Result<Scene, ConfigError> {
        let text =
            std::fs::read_to_string(path).map_err(|source| ConfigError::Io { path: path.to_path_buf(), source })?;
        let mut scene = Scene::parse(&text, &path.display().to_string(), overrides)?;
        scene.base_dir = path.parent().map(Path::to_path_buf).unwrap_or_default();
        Ok(scene)
    }

    /// The number of dimensions a scene file is written for, before it is parsed by the library of that dimension:
    /// the length of `domain.size` after the `--set` overrides (2: discs, `granular`; 3: spheres, `granular3d`),
    /// or a `[scenario]`'s `dimensions` (default 2; 3 when it has a `depth`, the vibrated box). Anything else is
    /// refused naming the key.
    pub fn dimensions_of(path: &Path, overrides: &[String]) -> Result<usize, ConfigError> {
        let text =
            std::fs::read_to_string(path).map_err(|source| ConfigError::Io { path: path.to_path_buf(), source })?;
        Scene::dimensions_of_text(&text, &path.display().to_string(), overrides)
    }

    /// [`Scene::dimensions_of`] for scene text (`origin` names it in errors).
    pub fn dimensions_of_text(text: &str, origin: &str, overrides: &[String]) -> Result<usize, ConfigError> {
        let mut table: toml::Table = from_text(text, origin)?;
        for item in overrides {
            apply_override(&mut table, item)?;
        }
        let (key, count, shown) = match table.get("scenario").and_then(|s| s.as_table()) {
            // A depth makes the vibrated box one of spheres.
            Some(scenario) if scenario.contains_key("depth") && !scenario.contains_key("dimensions") => return Ok(3),
            Some(scenario) => match scenario.get("dimensions") {
                None => return Ok(2),
                Some(d) => ("scenario.dimensions", d.as_integer().and_then(|d| usize::try_from(d).ok()), d.to_string()),
            },
            // A scene without a size: the disc library's parse says what is missing.
            None => match table.get("domain").and_then(|d| d.get("size")) {
                None => return Ok(2),
                Some(size) => ("domain.size", size.as_array().map(|a| a.len()), size.to_string()),
            },
        };
        match count {
            Some(n @ (2 | 3)) => Ok(n),
            _ => Err(ConfigError::invalid(
                key,
                shown,
                if key == "domain.size" {
                    "two components (discs: [L_x, L_y]) or three (spheres: [L_x, L_y, L_z])"
                } else {
                    "2 (discs) or 3 (spheres)"
                },
            )),
        }
    }

    /// Parse scene text (`origin` names it in errors) with overrides, and validate.
    ///
    /// ```
    /// use granular::config::Scene;
    /// use granular::types::ConfigError;
    ///
    /// let text = "[domain]\nsize = [10.0, 10.0]\n[[particles]]\ncount = 4\n[run]\ntime = 1.0\n";
    /// let scene = Scene::parse(text, "inline", &["particles.0.radius=0.25".into()])?;
    /// assert_eq!(scene.particles[0].radius, 0.25);
    /// // The resolved scene is itself a valid input.
    /// assert_eq!(Scene::parse(&scene.to_toml(), "again", &[])?.to_toml(), scene.to_toml());
    ///
    /// // A bad value names its key and what is allowed.
    /// let err = Scene::parse(text, "inline", &["particles.0.radius=-1".into()]).unwrap_err();
    /// assert!(matches!(&err, ConfigError::Invalid { key, .. } if key.contains("radius")), "{err}");
    /// # Ok::<(), ConfigError>(())
    /// ```
    pub fn parse(text: &str, origin: &str, overrides: &[String]) -> Result<Scene, ConfigError> {
        Scene::parse_table(from_text(text, origin)?, origin, overrides)
    }

    /// [`Scene::parse`] of a scene's table.
    fn parse_table(mut table: toml::Table, origin: &str, overrides: &[String]) -> Result<Scene, ConfigError> {
        // `scenario.*` overrides change the scenario's parameters; all others apply to the expanded scene.
        let (early, late): (Vec<&String>, Vec<&String>) =
            overrides.iter().partition(|o| o.trim_start().starts_with("scenario."));
        for item in early {
            apply_override(&mut table, item)?;
        }
        let mut header = String::new();
        if let Some(spec) = table.remove("scenario") {
            let spec = Box::<dyn Scenario>::deserialize(spec)
                .map_err(|e| ConfigError::Parse { path: origin.into(), message: format!("{e}\nin `scenario`") })?;
            header = expand_scenario(&mut table, spec.as_ref())?;
        }
        for item in late {
            apply_override(&mut table, item)?;
        }
        Scene::from_table(table, header, origin)
    }

    /// The scene a scenario generates, with its seed and run: what a scene file holding this `[scenario]`, `seed`
    /// and `[run]` parses to (studies build their runs this way, not from text).
    ///
    /// ```
    /// use granular::config::{Run, Scene};
    /// use granular::scenarios::VibratedBox;
    ///
    /// let run = Run { time: Some(10.0), ..Run::default() };
    /// let built = Scene::from_scenario(3, &VibratedBox { width: 52.0, ..VibratedBox::default() }, run, "box")?;
    /// let text = "seed = 3\n[scenario]\ntype = \"vibrated_box\"\nwidth = 52.0\n[run]\ntime = 10.0\n";
    /// assert_eq!(built.to_toml(), Scene::parse(text, "box", &[])?.to_toml());
    /// # Ok::<(), granular::types::ConfigError>(())
    /// ```
    pub fn from_scenario(seed: u64, scenario: &dyn Scenario, run: Run, origin: &str) -> Result<Scene, ConfigError> {
        let mut table = toml::Table::new();
        table.insert("seed".into(), toml::Value::Integer(seed as i64));
        let run = toml::Value::try_from(&run)
            .map_err(|e| ConfigError::Parse { path: origin.into(), message: format!("{e}\nin `run`") })?;
        table.insert("run".into(), run);
        let header = expand_scenario(&mut table, scenario)?;
        Scene::from_table(table, header, origin)
    }

    fn from_table(table: toml::Table, header: String, origin: &str) -> Result<Scene, ConfigError> {
        let boundaries = table.get("boundary").cloned();
        let mut scene: Scene = Scene::deserialize(toml::Value::Table(table)).map_err(|e| ConfigError::Parse {
            path: origin.into(),
            message: locate_in_boundaries(boundaries.as_ref(), e.to_string()),
        })?;
        scene.header = header;
        scene.validate()?;
        Ok(scene)
    }

    /// Whether the scene was expanded from a `[scenario]`.
    pub fn is_from_scenario(&self) -> bool {
        !self.header.is_empty()
    }

    /// The resolved scene as TOML (a valid input), after the scenario's derived values as comments.
    pub fn to_toml(&self) -> String {
        format!("{}{}", self.header, toml::to_string(self).expect("a scene always serialises"))
    }
}

/// A boundary's error as its key: a boundary's fields are read through its registered type, which loses the path, so
/// the entry that fails alone is found again, and within it the one numeric array of the length the message names
/// (a vector of the wrong dimension) — `boundary[k].key: message`, or `boundary[k]: message`.
fn locate_in_boundaries(boundaries: Option<&toml::Value>, message: String) -> String {
    let Some(entries) = boundaries.and_then(toml::Value::as_array) else { return message };
    let Some((k, entry)) = entries
        .iter()
        .enumerate()
        .find(|(_, entry)| Box::<dyn crate::boundary::Boundary>::deserialize((*entry).clone()).is_err())
    else {
        return message;
    };
    let length = message.split("invalid length ").nth(1).and_then(|rest| rest.split(',').next()?.parse::<usize>().ok());
    let keys: Vec<&String> = entry.as_table().map_or(vec![], |t| {
        t.iter()
            .filter(|(_, v)| {
                v.as_array()
                    .is_some_and(|a| Some(a.len()) == length && a.iter().all(|x| x.is_float() || x.is_integer()))
            })
            .map(|(key, _)| key)
            .collect()
    });
    match keys.as_slice() {
        [key] => format!("boundary[{k}].{key}: {message}"),
        _ => format!("boundary[{k}]: {message}"),
    }
}

/// One entry of `run.observables`: an observer's registered name, or a table with its `type` and keys.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum ObserverSpec {
    /// `"box"`.
    Name(String),
    /// `{ type = "…", … }`.
    Table(toml::Table),
}

impl ObserverSpec {
    /// The observer's registered type name.
    pub fn name(&self) -> &str {
        match self {
            ObserverSpec::Name(n) => n,
            ObserverSpec::Table(t) => t.get("type").and_then(|v| v.as_str()).unwrap_or(""),
        }
    }

    /// The observer registered as `kind` with these numeric keys, as a file's `{ type = kind, … }` gives it.
    pub fn with_keys(kind: &str, keys: &[(&str, f64)]) -> ObserverSpec {
        let mut table = toml::Table::new();
        table.insert("type".into(), toml::Value::String(kind.into()));
        for &(key, value) in keys {
            table.insert(key.into(), toml::Value::Float(value));
        }
        ObserverSpec::Table(table)
    }

    /// A fresh observer of this specification.
    pub fn build(&self, key: &str) -> Result<Box<dyn Observer>, ConfigError> {
        let table = match self {
            ObserverSpec::Name(n) => {
                let mut t = toml::Table::new();
                t.insert("type".into(), toml::Value::String(n.clone()));
                t
            }
            ObserverSpec::Table(t) => t.clone(),
        };
        let observer = Box::<dyn Observer>::deserialize(toml::Value::Table(table)).map_err(|e| {
            ConfigError::invalid(
                key,
                format!("\"{}\"", self.name()),
                format!("a registered observer ({})", e.to_string().lines().next().unwrap_or_default()),
            )
        })?;
        observer.validate(key)?;
        Ok(observer)
    }
}

/// Read a file's text (`origin` names it in errors) into `T`: the one TOML reader of the files that are not
/// scenes themselves (a sweep, a stress case).
pub fn from_text<T: serde::de::DeserializeOwned>(text: &str, origin: &str) -> Result<T, ConfigError> {
    toml::from_str(text).map_err(|e| ConfigError::Parse { path: origin.into(), message: e.to_string() })
}

/// A scene kept inside another file (a stress case), as that file gives it: before overrides and a scenario's
/// expansion.
#[derive(Clone, Debug, Deserialize)]
#[serde(transparent)]
pub struct SceneTable(toml::Table);

impl SceneTable {
    /// The scene, as [`Scene::parse`] gives it from the same keys.
    pub fn scene(&self, origin: &str, overrides: &[String]) -> Result<Scene, ConfigError> {
        Scene::parse_table(self.0.clone(), origin, overrides)
    }

    /// [`Scene::dimensions_of_text`] of these keys with `overrides`: 3 for a scene of spheres.
    pub fn dimensions(&self, origin: &str, overrides: &[String]) -> Result<usize, ConfigError> {
        Scene::dimensions_of_text(&self.text(), origin, overrides)
    }

    /// The keys as TOML text (for the sphere library's parser).
    pub fn text(&self) -> String {
        toml::to_string(&self.0).expect("a TOML table writes as TOML")
    }
}

/// The right-hand side of a `--set` override as a file gives it (any TOML value: a sweep's grid), written back
/// as override text.
#[derive(Clone, Debug, PartialEq, Deserialize)]
#[serde(transparent)]
pub struct SetValue(toml::Value);

impl std::fmt::Display for SetValue {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}", self.0)
    }
}

/// serde's `deserialize_with` body for a key that takes either the word `word` (`None`) or a table read as `T`;
/// anything else is refused naming `key` and `allowed`.
pub fn word_or_table<'de, D, T>(d: D, key: &str, word: &str, allowed: &str) -> Result<Option<T>, D::Error>
where
    D: serde::Deserializer<'de>,
    T: serde::de::DeserializeOwned,
{
    use serde::de::Error;
    match toml::Value::deserialize(d)? {
        toml::Value::String(w) if w == word => Ok(None),
        toml::Value::Table(t) => {
            T::deserialize(toml::Value::Table(t)).map(Some).map_err(|e| D::Error::custom(format!("{key}: {e}")))
        }
        other => Err(D::Error::custom(format!("{key} = {other} is not allowed; allowed: {allowed}"))),
    }
}

/// The `[scenario]` of the scene file at `path` (after the overrides `set`) as the typed scenario `T` registered as
/// `kind`, or an error naming what is wrong: for a study that varies a scenario's parameters itself.
pub fn read_scenario<T: serde::de::DeserializeOwned>(
    path: &Path,
    set: &[String],
    kind: &str,
) -> Result<T, ConfigError> {
    let text = std::fs::read_to_string(path).map_err(|source| ConfigError::Io { path: path.to_path_buf(), source })?;
    let mut table: toml::Table = toml::from_str(&text)
        .map_err(|e| ConfigError::Parse { path: path.display().to_string(), message: e.to_string() })?;
    for item in set {
        apply_override(&mut table, item)?;
    }
    let Some(toml::Value::Table(mut spec)) = table.remove("scenario") else {
        return Err(ConfigError::invalid(
            "scenario",
            "(none)",
            format!("a scene with a [scenario] of type \"{kind}\""),
        ));
    };
    let found = spec.remove("type").and_then(|v| v.as_str().map(str::to_string)).unwrap_or_default();
    if found != kind {
        return Err(ConfigError::invalid("scenario.type", format!("\"{found}\""), format!("\"{kind}\"")));
    }
    T::deserialize(toml::Value::Table(spec))
        .map_err(|e| ConfigError::Parse { path: path.display().to_string(), message: format!("{e}\nin `scenario`") })
}

/// Put the tables `spec` generates into a scene's `table` (refusing a table the scenario owns), default
/// `run.observables` to the scenario's, and return the header of derived values.
fn expand_scenario(table: &mut toml::Table, spec: &dyn Scenario) -> Result<String, ConfigError> {
    for key in ["domain", "particles", "collision", "boundary"] {
        if table.contains_key(key) {
            return Err(ConfigError::invalid(key, "(a table)", "no such table: the [scenario] generates it"));
        }
    }
    let generated = toml::Value::try_from(spec.scene()?).map_err(|e| {
        ConfigError::invalid("scenario", "(the generated scene)", format!("a scene that serialises ({e})"))
    })?;
    if let toml::Value::Table(generated) = generated {
        for key in ["domain", "particles", "collision", "boundary"] {
            if let Some(v) = generated.get(key) {
                table.insert(key.into(), v.clone());
            }
        }
    }
    let run = table.entry("run").or_insert_with(|| toml::Value::Table(toml::Table::new()));
    if let toml::Value::Table(run) = run {
        run.entry("observables")
            .or_insert_with(|| toml::Value::Array(spec.observables().into_iter().map(toml::Value::String).collect()));
    }
    Ok(match spec.describe()? {
        Some(h) => h,
        None => format!("# scenario: {}\n", toml::to_string(&spec).unwrap_or_default().replace('\n', "; ")),
    })
}

/// Apply one `key.path=value` override. Path parts are table keys or array indices (`particles.0.count`); the
/// value is read as TOML (`1.5`, `true`, `[1, 2]`, `"text"`) and as a bare string if that fails.
pub fn apply_override(table: &mut toml::Table, item: &str) -> Result<(), ConfigError> {
    let fail = |reason: String| ConfigError::Override { item: item.to_string(), reason };
    let (path, raw) = item.split_once('=').ok_or_else(|| fail("expected key.path=value".into()))?;
    let parts: Vec<&str> = path.trim().split('.').collect();
    if parts.iter().any(|p| p.is_empty()) {
        return Err(fail(format!("`{}` is not a dotted key path", path.trim())));
    }
    let mut root = toml::Value::Table(std::mem::take(table));
    let result = set_path(&mut root, &parts, parse_value(raw.trim()));
    if let toml::Value::Table(t) = root {
        *table = t;
    }
    result.map_err(fail)
}

/// The overrides `items` (`key.path=value`, later ones winning) as one nested JSON object, `a.b=v` → `{"a": {"b":
/// v}}` (a path part that would index an array is a key here): a sweep point's parameters as its signac state
/// point.
pub fn overrides_as_json(items: &[String]) -> Result<serde_json::Value, ConfigError> {
    let mut table = toml::Table::new();
    for item in items {
        apply_override(&mut table, item)?;
    }
    serde_json::to_value(&table)
        .map_err(|e| ConfigError::Override { item: items.join(" "), reason: format!("not JSON: {e}") })
}

fn set_path(node: &mut toml::Value, parts: &[&str], value: toml::Value) -> Result<(), String> {
    let (head, rest) = (parts[0], &parts[1..]);
    let child = match node {
        toml::Value::Table(t) if rest.is_empty() => {
            t.insert(head.to_string(), value);
            return Ok(());
        }
        toml::Value::Table(t) => t.entry(head).or_insert_with(|| toml::Value::Table(toml::Table::new())),
        toml::Value::Array(a) => {
            let len = a.len();
            let idx: usize = head.parse().map_err(|_| format!("`{head}` is not an index into an array"))?;
            a.get_mut(idx).ok_or_else(|| format!("index {idx} is out of range (the array has {len} entries)"))?
        }
        _ => {
            return Err(format!("cannot descend into `{head}`: its parent is a plain value"));
        }
    };
    if rest.is_empty() {
        *child = value;
        Ok(())
    } else {
        set_path(child, rest, value)
    }
}

fn parse_value(raw: &str) -> toml::Value {
    match toml::from_str::<toml::Table>(&format!("v = {raw}")) {
        Ok(mut t) => t.remove("v").unwrap_or_else(|| toml::Value::String(raw.into())),
        Err(_) => toml::Value::String(raw.into()),
    }
}
