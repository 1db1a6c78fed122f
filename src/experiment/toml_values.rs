//! One key's value as written in TOML, read and checked against the key's spec in
//! [`keys`]: its type, its range, its choices. Also the text forms a value comes
//! in (a TOML document, a `--set KEY=VALUE`).

use serde::Serialize;

use super::error::{ConfigError, one_line};
use super::keys;
use crate::engine::GridAxis;

/// One axis of the target grid as written in TOML: [min, max, count].
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Axis(pub f64, pub f64, pub usize);

impl Axis {
    pub(super) fn grid(self) -> GridAxis {
        GridAxis {
            min: self.0,
            max: self.1,
            count: self.2,
        }
    }
}

pub(crate) fn parse_toml(text: &str, origin: &str) -> Result<toml::Table, ConfigError> {
    text.parse::<toml::Table>()
        .map_err(|e| ConfigError::Syntax {
            origin: one_line(origin),
            message: one_line(&e.message().replace('\n', " ")),
        })
}

/// `KEY=VALUE`, VALUE read as a TOML value (`0.2`, `[0.1, 0.2]`, `"goal"`), or as a plain string
/// when it is not one (`task=position`).
pub fn parse_override(assignment: &str) -> Result<(String, toml::Value), ConfigError> {
    let Some((key, raw)) = assignment.split_once('=') else {
        return Err(ConfigError::BadOverride(one_line(assignment)));
    };
    let key = key.trim();
    if key.is_empty() {
        return Err(ConfigError::BadOverride(one_line(assignment)));
    }
    let raw = raw.trim();
    // A whole number TOML cannot hold would otherwise read as a string of digits.
    let digits = raw.strip_prefix(['-', '+']).unwrap_or(raw);
    if !digits.is_empty()
        && digits.bytes().all(|b| b.is_ascii_digit())
        && raw.parse::<i64>().is_err()
    {
        return Err(ConfigError::range(
            key,
            format!("{raw} is too large; whole numbers go up to {}", i64::MAX),
        ));
    }
    let value = match format!("value = {raw}").parse::<toml::Table>() {
        Ok(mut t) => t
            .remove("value")
            .unwrap_or_else(|| toml::Value::String(raw.to_string())),
        Err(_) => toml::Value::String(raw.to_string()),
    };
    Ok((key.to_string(), value))
}

fn describe(v: &toml::Value) -> String {
    match v {
        toml::Value::String(s) => format!("the string \"{s}\""),
        toml::Value::Integer(i) => format!("the integer {i}"),
        toml::Value::Float(f) => format!("the number {f}"),
        toml::Value::Boolean(b) => format!("{b}"),
        toml::Value::Datetime(d) => format!("the date {d}"),
        toml::Value::Array(a) => format!("a list of {} items", a.len()),
        toml::Value::Table(_) => "a table".to_string(),
    }
}

pub(super) fn wrong(key: &str, expected: &'static str, v: &toml::Value) -> ConfigError {
    ConfigError::WrongType {
        key: key.to_string(),
        expected,
        got: one_line(&describe(v)),
    }
}

/// One of the key's choices (from its spec) mapped through `values`; a name the spec does not
/// list is refused even if `values` has it, so the spec is what decides.
pub(super) fn parse_enum<T: Copy>(
    key: &str,
    v: &toml::Value,
    values: &[(&str, T)],
) -> Result<T, ConfigError> {
    let choices = keys::find(key)
        .and_then(|spec| spec.choices())
        .unwrap_or(&[]);
    let expected = || format!("expected one of {}", choices.join(", "));
    let toml::Value::String(s) = v else {
        return Err(ConfigError::range(
            key,
            format!("{}, got {}", expected(), describe(v)),
        ));
    };
    let listed = choices.contains(&s.as_str());
    values
        .iter()
        .find(|(n, _)| listed && n == s)
        .map(|(_, t)| *t)
        .ok_or_else(|| ConfigError::range(key, format!("{}, got \"{s}\"", expected())))
}

/// A whole number within the range the key's spec gives (a count's, or an axis's count).
pub(super) fn parse_count(key: &str, v: &toml::Value) -> Result<u64, ConfigError> {
    let toml::Value::Integer(i) = v else {
        return Err(wrong(key, "a whole number", v));
    };
    let Some((min, max)) = keys::find(key).and_then(|spec| spec.count_range()) else {
        return Err(ConfigError::range(key, "takes no whole number"));
    };
    match u64::try_from(*i) {
        Ok(n) if (min..=max).contains(&n) => Ok(n),
        _ => Err(ConfigError::range(
            key,
            format!("must be between {min} and {max}, got {i}"),
        )),
    }
}

pub(super) fn parse_number(key: &str, v: &toml::Value) -> Result<f64, ConfigError> {
    match v {
        toml::Value::Float(f) => Ok(*f),
        toml::Value::Integer(i) => Ok(*i as f64),
        _ => Err(wrong(key, "a number", v)),
    }
}

pub(super) fn parse_string(key: &str, v: &toml::Value) -> Result<String, ConfigError> {
    match v {
        toml::Value::String(s) => Ok(s.clone()),
        _ => Err(wrong(key, "a string", v)),
    }
}

pub(super) fn parse_strings(key: &str, v: &toml::Value) -> Result<Vec<String>, ConfigError> {
    let toml::Value::Array(items) = v else {
        return Err(wrong(key, "a list of names", v));
    };
    items.iter().map(|item| parse_string(key, item)).collect()
}

pub(crate) fn parse_list(key: &str, v: &toml::Value) -> Result<Vec<f64>, ConfigError> {
    let toml::Value::Array(items) = v else {
        return Err(wrong(key, "a list of numbers", v));
    };
    items.iter().map(|item| parse_number(key, item)).collect()
}

pub(super) fn parse_axis(key: &str, v: &toml::Value) -> Result<Axis, ConfigError> {
    let toml::Value::Array(items) = v else {
        return Err(wrong(key, "[min, max, count]", v));
    };
    let [min, max, count] = &items[..] else {
        return Err(ConfigError::range(
            key,
            format!("expected [min, max, count], got {} items", items.len()),
        ));
    };
    Ok(Axis(
        parse_number(key, min)?,
        parse_number(key, max)?,
        parse_count(key, count)? as usize,
    ))
}

/// A number within the bound its key's spec gives.
pub(super) fn check_number(key: &str, x: f64) -> Result<(), ConfigError> {
    let Some(lower) = keys::find(key).and_then(|spec| spec.lower()) else {
        return Err(ConfigError::range(key, "takes no number"));
    };
    if lower.admits(x) {
        Ok(())
    } else {
        Err(ConfigError::range(
            key,
            format!("must be a finite number {}, got {x}", lower.bound()),
        ))
    }
}

pub(super) fn check_joint_list(
    key: &str,
    list: &[f64],
    joints: usize,
    ok: impl Fn(f64) -> bool,
) -> Result<(), ConfigError> {
    if list.len() != joints {
        return Err(ConfigError::range(
            key,
            format!("needs one value per joint ({joints}), got {}", list.len()),
        ));
    }
    if let Some(bad) = list.iter().find(|x| !x.is_finite() || !ok(**x)) {
        return Err(ConfigError::range(
            key,
            format!("contains {bad}, which is not allowed"),
        ));
    }
    Ok(())
}

pub(super) fn check_axis(key: &str, axis: Axis) -> Result<(), ConfigError> {
    let Axis(min, max, _) = axis;
    if !(min.is_finite() && max.is_finite() && min < max && (max - min).is_finite()) {
        return Err(ConfigError::range(
            key,
            format!("needs finite min < max with a finite span max − min, got [{min}, {max}]"),
        ));
    }
    Ok(())
}
