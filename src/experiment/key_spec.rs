//! How a config key is specified: its kind of value, its range or choices, its default and
//! its meaning; [`keys::SPECS`](super::keys::SPECS) lists every key in these terms.

/// What values a key takes. The ranges and choices here are the ones the loader enforces.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Kind {
    /// The robot: `planar`, a built-in robot's name, or a path to a URDF file.
    Robot,
    /// A name; the text says of what.
    Name(&'static str),
    Bool,
    /// One of these strings.
    Choice(&'static [&'static str]),
    /// A whole number from `min` to `max`, both included.
    Count {
        min: u64,
        max: u64,
    },
    /// A finite number with this lower bound.
    Number(Lower),
    /// `[x, y, z]`.
    Point,
    /// A list of names; the text says which are allowed.
    Names(&'static str),
    /// `{ name = value }`; the text says which names are allowed.
    Table(&'static str),
    /// A list of finite numbers, one per joint; the text says what else each must be.
    PerJoint(&'static str),
    /// `[min, max, count]`: finite min < max, and a count from `count_min` to `count_max`.
    Axis {
        count_min: u64,
        count_max: u64,
    },
    /// `[min, max]` with finite min < max.
    Interval,
}

/// The lower bound of a number key.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Lower {
    /// ≥ 0.
    NonNegative,
    /// > 0.
    Positive,
}

impl Lower {
    pub fn admits(self, x: f64) -> bool {
        x.is_finite()
            && match self {
                Lower::NonNegative => x >= 0.0,
                Lower::Positive => x > 0.0,
            }
    }

    /// "≥ 0" or "> 0".
    pub fn bound(self) -> &'static str {
        match self {
            Lower::NonNegative => "≥ 0",
            Lower::Positive => "> 0",
        }
    }
}

/// A key's default, as TOML values of the config it resolves to (see the tests), or a
/// description where other keys or the robot decide it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum KeyDefault {
    /// This TOML value.
    Value(&'static str),
    /// One default for the height task, another for the position task.
    PerTask {
        height: &'static KeyDefault,
        position: &'static KeyDefault,
    },
    /// One default for the planar arm, another for tree robots (built-in or URDF).
    PerRobot {
        planar: &'static KeyDefault,
        tree: &'static KeyDefault,
    },
    /// One default for batch learning, another for online learning.
    PerLearning {
        batch: &'static KeyDefault,
        online: &'static KeyDefault,
    },
    /// One default for the local linear map, another for the polynomial (online learning).
    PerModel {
        llm: &'static KeyDefault,
        polynomial: &'static KeyDefault,
    },
    /// Worked out from other keys or the robot, as the text says; unset until then.
    Derived(&'static str),
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct KeySpec {
    pub name: &'static str,
    pub kind: Kind,
    /// The unit of its numbers, if any.
    pub unit: Option<&'static str>,
    pub default: KeyDefault,
    pub meaning: &'static str,
}

impl KeySpec {
    /// The whole-number range of a count, or of an axis's count.
    pub fn count_range(&self) -> Option<(u64, u64)> {
        match self.kind {
            Kind::Count { min, max } => Some((min, max)),
            Kind::Axis {
                count_min,
                count_max,
            } => Some((count_min, count_max)),
            _ => None,
        }
    }

    pub fn choices(&self) -> Option<&'static [&'static str]> {
        match self.kind {
            Kind::Choice(choices) => Some(choices),
            _ => None,
        }
    }

    pub fn lower(&self) -> Option<Lower> {
        match self.kind {
            Kind::Number(lower) => Some(lower),
            _ => None,
        }
    }

    /// The type as a user writes it, with its unit: "whole number", "number (rad)".
    pub fn type_name(&self) -> String {
        let name = match self.kind {
            Kind::Robot | Kind::Name(_) => "text",
            Kind::Bool => "boolean",
            Kind::Choice(_) => "choice",
            Kind::Count { .. } => "whole number",
            Kind::Number(_) => "number",
            Kind::Point => "[x, y, z]",
            Kind::Names(_) => "list of names",
            Kind::Table(_) => "{ joint = value }",
            Kind::PerJoint(_) => "list of numbers",
            Kind::Axis { .. } => "[min, max, count]",
            Kind::Interval => "[min, max]",
        };
        match self.unit {
            Some(unit) => format!("{name} ({unit})"),
            None => name.to_string(),
        }
    }

    /// The values allowed, in words: "1 to 1000", "goal, motor, direct".
    pub fn allowed(&self, built_in_robots: &[&str]) -> String {
        match self.kind {
            Kind::Robot => format!("{} or a path to a .urdf file", built_in_robots.join(", ")),
            Kind::Name(what) | Kind::Names(what) | Kind::Table(what) | Kind::PerJoint(what) => {
                what.to_string()
            }
            Kind::Bool => "true, false".to_string(),
            Kind::Choice(choices) => choices.join(", "),
            Kind::Count { min, max } => format!("{min} to {max}"),
            Kind::Number(lower) => format!("finite, {}", lower.bound()),
            Kind::Point => "finite".to_string(),
            Kind::Axis {
                count_min,
                count_max,
            } => format!("finite min < max; count {count_min} to {count_max}"),
            Kind::Interval => "finite min < max".to_string(),
        }
    }
}

impl KeyDefault {
    /// The default in words, each value passed through `value` (to quote it, say).
    pub fn describe(&self, value: &dyn Fn(&str) -> String) -> String {
        match self {
            KeyDefault::Value(v) => value(&plain(v)),
            KeyDefault::PerTask { height, position } => format!(
                "{} (height), {} (position)",
                height.describe(value),
                position.describe(value)
            ),
            KeyDefault::PerRobot { planar, tree } => format!(
                "{}; tree robots: {}",
                planar.describe(value),
                tree.describe(value)
            ),
            KeyDefault::PerLearning { batch, online } => format!(
                "batch: {}; online: {}",
                batch.describe(value),
                online.describe(value)
            ),
            KeyDefault::PerModel { llm, polynomial } => format!(
                "{} (llm), {} (polynomial)",
                llm.describe(value),
                polynomial.describe(value)
            ),
            KeyDefault::Derived(text) => text.to_string(),
        }
    }
}

/// A TOML string without its quotes (`"planar"` reads as planar); anything else as written.
fn plain(toml_value: &str) -> String {
    match toml_value
        .strip_prefix('"')
        .and_then(|s| s.strip_suffix('"'))
    {
        Some(inner) if !inner.contains('"') => inner.to_string(),
        _ => toml_value.to_string(),
    }
}
