//! signac state points for a sweep's runs: each run's folder gets `signac_statepoint.json` (its parameters — the
//! sweep's and its point's overrides as nested keys —, the master seed and the replica), and a sweep laid out as a
//! signac workspace names each folder by the state point's job id, so `signac.get_project(OUT)` opens it and
//! glotzerlab's `row` can drive it.
//!
//! A job id is the MD5 of the state point as Python's `json.dumps(sp, sort_keys=True)` writes it (signac's
//! `calc_id`): keys sorted, `", "` and `": "` separators, non-ASCII escaped, floats as Python's `repr`.

use granular::config::overrides_as_json;
use granular::types::ConfigError;
use md5::{Digest, Md5};
use serde_json::Value;
use std::fmt::Write as _;

/// The state point of a run: the overrides `set` (the sweep's, then the point's) as nested keys, and the master
/// seed and replica.
pub fn statepoint(set: &[String], master_seed: u64, replica: u64) -> Result<Value, ConfigError> {
    let mut sp = overrides_as_json(set)?;
    for (key, v) in [("master_seed", master_seed), ("replica", replica)] {
        if sp.get(key).is_some() {
            return Err(ConfigError::invalid("set", key, "overrides whose first key is not master_seed or replica"));
        }
        sp[key] = Value::from(v);
    }
    Ok(sp)
}

/// signac's job id of a state point.
pub fn job_id(sp: &Value) -> String {
    let digest = Md5::digest(python_json(sp).as_bytes());
    digest.iter().fold(String::new(), |mut s, b| {
        let _ = write!(s, "{b:02x}");
        s
    })
}

/// `json.dumps(v, sort_keys=True)` of Python.
pub fn python_json(v: &Value) -> String {
    match v {
        Value::Null => "null".into(),
        Value::Bool(b) => b.to_string(),
        Value::Number(n) => match (n.as_i64(), n.as_u64(), n.as_f64()) {
            (Some(i), _, _) => i.to_string(),
            (_, Some(u), _) => u.to_string(),
            (_, _, Some(f)) => python_float(f),
            _ => n.to_string(),
        },
        Value::String(s) => python_string(s),
        Value::Array(a) => format!("[{}]", a.iter().map(python_json).collect::<Vec<_>>().join(", ")),
        Value::Object(o) => {
            let mut keys: Vec<&String> = o.keys().collect();
            keys.sort();
            let items: Vec<String> =
                keys.iter().map(|k| format!("{}: {}", python_string(k), python_json(&o[*k]))).collect();
            format!("{{{}}}", items.join(", "))
        }
    }
}

/// Python's `repr` of a finite float: the shortest digits that read back, fixed notation for exponents −4 … 15
/// (with `.0` when integral), else `d.ddde±XX`.
fn python_float(f: f64) -> String {
    let sci = format!("{f:e}"); // shortest round-trip digits: "1.5e3", "-2e-5"
    let (mantissa, exp) = sci.split_once('e').expect("{:e} has an exponent");
    let exp: i32 = exp.parse().expect("an integer exponent");
    let (sign, mantissa) = mantissa.strip_prefix('-').map_or(("", mantissa), |m| ("-", m));
    let digits: String = mantissa.chars().filter(char::is_ascii_digit).collect();
    if (-4..16).contains(&exp) {
        let point = exp + 1; // digits before the decimal point
        let text = if point <= 0 {
            format!("0.{}{digits}", "0".repeat((-point) as usize))
        } else if point as usize >= digits.len() {
            format!("{digits}{}.0", "0".repeat(point as usize - digits.len()))
        } else {
            format!("{}.{}", &digits[..point as usize], &digits[point as usize..])
        };
        format!("{sign}{text}")
    } else {
        let mantissa = if digits.len() == 1 { digits.clone() } else { format!("{}.{}", &digits[..1], &digits[1..]) };
        format!("{sign}{mantissa}e{}{:02}", if exp < 0 { '-' } else { '+' }, exp.abs())
    }
}

/// A JSON string as Python writes it with `ensure_ascii` (its default).
fn python_string(s: &str) -> String {
    let mut out = String::from("\"");
    for c in s.chars() {
        match c {
            '"' => out.push_str("\\\""),
            '\\' => out.push_str("\\\\"),
            '\n' => out.push_str("\\n"),
            '\r' => out.push_str("\\r"),
            '\t' => out.push_str("\\t"),
            '\u{8}' => out.push_str("\\b"),
            '\u{c}' => out.push_str("\\f"),
            c if c.is_ascii() && !c.is_ascii_control() => out.push(c),
            c => {
                let mut units = [0u16; 2];
                for u in c.encode_utf16(&mut units) {
                    let _ = write!(out, "\\u{u:04x}");
                }
            }
        }
    }
    out.push('"');
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn job_ids_are_signacs() {
        // signac 2.4.1: `p.open_job(sp).id` of this state point, computed by Python.
        let sp = serde_json::json!({
            "scenario": { "epsilon": 0.2, "base": { "type": "thermal_base" } },
            "replica": 0, "master_seed": 7, "x": 1e-5, "y": 2000.0, "s": "é\""
        });
        assert_eq!(
            python_json(&sp),
            r#"{"master_seed": 7, "replica": 0, "s": "\u00e9\"", "scenario": {"base": {"type": "thermal_base"}, "epsilon": 0.2}, "x": 1e-05, "y": 2000.0}"#
        );
        assert_eq!(job_id(&sp), "f698030c4ea5713db4faaf03400df7eb");
    }

    #[test]
    fn floats_are_pythons_repr() {
        for (f, repr) in [
            (0.1, "0.1"),
            (2000.0, "2000.0"),
            (1e-5, "1e-05"),
            (1.5e-4, "0.00015"),
            (1e16, "1e+16"),
            (123456789012345.6, "123456789012345.6"),
            (-2.5e-7, "-2.5e-07"),
            (0.0, "0.0"),
            (1e300, "1e+300"),
        ] {
            assert_eq!(python_float(f), repr, "{f}");
        }
    }

    #[test]
    fn statepoints_nest_the_overrides_and_name_the_replica() {
        let set = [
            "run.time=2000.0".to_string(),
            "scenario.epsilon=0.2".into(),
            "scenario.base={ type = \"thermal_base\" }".into(),
        ];
        let sp = statepoint(&set, 7, 3).unwrap();
        assert_eq!(sp["scenario"]["base"]["type"], "thermal_base");
        assert_eq!(
            (sp["run"]["time"].as_f64(), sp["replica"].as_u64(), sp["master_seed"].as_u64()),
            (Some(2000.0), Some(3), Some(7))
        );
        assert!(statepoint(&["replica=1".into()], 7, 3).is_err());
    }
}
