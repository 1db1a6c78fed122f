//! Every config key: its type, the values it allows, its default and what it means. This table
//! is the one statement of them: `Config::apply` and `Config::validate` read their ranges and
//! choices from it, `babble keys` prints it, and the README's table is generated from it.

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

const fn count(min: u64, max: u64) -> Kind {
    Kind::Count { min, max }
}

const fn same(value: &'static str) -> KeyDefault {
    KeyDefault::Value(value)
}

/// The count of a target axis: at least 2 points span [min, max].
const AXIS: Kind = Kind::Axis {
    count_min: 2,
    count_max: 10_000,
};

/// A tree robot's target lattice, for `targets_x`, `_y`, `_z`.
const TREE_TARGETS: KeyDefault = KeyDefault::Derived(
    "a built-in robot's own; a URDF's: 5 points, a tenth of its reach either side of the home \
     effector",
);

/// Every key, in the order they are documented.
pub const SPECS: &[KeySpec] = &[
    KeySpec {
        name: "robot",
        kind: Kind::Robot,
        unit: None,
        default: same("\"planar\""),
        meaning: "`planar` (the planar arm of `joints`, `segments_m`, `joint_limits_rad`), a \
                  built-in robot, or a URDF file",
    },
    KeySpec {
        name: "effector_link",
        kind: Kind::Name("a link of the robot"),
        unit: None,
        default: KeyDefault::Derived("the robot's; for a URDF, its only leaf link"),
        meaning: "the link whose point the task observes",
    },
    KeySpec {
        name: "effector_point",
        kind: Kind::Point,
        unit: Some("m"),
        default: KeyDefault::Derived("the robot's; for a URDF, the link's origin"),
        meaning: "the observed point in the effector link's frame",
    },
    KeySpec {
        name: "active_joints",
        kind: Kind::Names("movable joints of the robot, each once"),
        unit: None,
        default: KeyDefault::Derived("the robot's; for a URDF, every movable joint in file order"),
        meaning: "the joints the learner commands, in its order",
    },
    KeySpec {
        name: "frozen_joints",
        kind: Kind::Table("movable joints that are not active; finite values"),
        unit: Some("rad or m"),
        default: KeyDefault::Derived("none: joints that are not active stay at 0"),
        meaning: "the values of joints the learner does not command",
    },
    KeySpec {
        name: "normalise_joints",
        kind: Kind::Bool,
        unit: None,
        default: same("true"),
        meaning: "learn a tree robot in q_n ∈ [−1, 1] spanning each joint's limits (`false`: \
                  radians and metres, clamped where limited)",
    },
    KeySpec {
        name: "task",
        kind: Kind::Choice(&["height", "position"]),
        unit: None,
        default: KeyDefault::PerRobot {
            planar: &same("\"height\""),
            tree: &same("\"position\""),
        },
        meaning: "`height` (n = 1, one coordinate along a path) or `position` (the observed \
                  coordinates on the lattice X*)",
    },
    KeySpec {
        name: "observe",
        kind: Kind::Names("1 to 3 distinct of \"x\", \"y\", \"z\" (planar: x, y); height: one"),
        unit: None,
        default: KeyDefault::PerRobot {
            planar: &KeyDefault::PerTask {
                height: &same("[\"y\"]"),
                position: &same("[\"x\", \"y\"]"),
            },
            tree: &KeyDefault::PerTask {
                height: &same("[\"z\"]"),
                position: &same("[\"x\", \"y\", \"z\"]"),
            },
        },
        meaning: "which effector coordinates form x",
    },
    KeySpec {
        name: "strategy",
        kind: Kind::Choice(&["goal", "motor", "direct"]),
        unit: None,
        default: same("\"goal\""),
        meaning: "`goal` (Algorithm 1), `motor` (motor babbling), `direct` (plain goal-directed \
                  exploration)",
    },
    KeySpec {
        name: "solver",
        kind: Kind::Choice(&["gradient", "least-squares"]),
        unit: None,
        default: same("\"gradient\""),
        meaning: "`gradient` (one step per epoch, eq. 14) or `least-squares` (exact weighted fit \
                  per epoch)",
    },
    KeySpec {
        name: "joints",
        kind: count(1, 1000),
        unit: None,
        default: KeyDefault::PerRobot {
            planar: &KeyDefault::PerTask {
                height: &same("2"),
                position: &same("3"),
            },
            tree: &KeyDefault::Derived("the number of active joints (not settable)"),
        },
        meaning: "m, the number of revolute joints of the planar arm (equal segments, 1 m in \
                  total)",
    },
    KeySpec {
        name: "degree",
        kind: count(1, 20),
        unit: None,
        default: same("3"),
        meaning: "P, the polynomial degree of g(x*) = M·Φ^P(x*) (eq. 15)",
    },
    KeySpec {
        name: "input_conditioning",
        kind: Kind::Choice(&["raw", "targets"]),
        unit: None,
        default: KeyDefault::PerRobot {
            planar: &same("\"raw\""),
            tree: &same("\"targets\""),
        },
        meaning: "what the features are computed on: `raw` (x) or `targets` (x centred on X* and \
                  scaled by twice its half-widths)",
    },
    KeySpec {
        name: "range_rad",
        kind: Kind::Number(Lower::NonNegative),
        unit: Some("rad"),
        default: same("0.2"),
        meaning: "R, the largest perturbation E^v(x) = A·x + b (eqs. 7, 16) of any joint on X* \
                  (normalised units for tree robots)",
    },
    KeySpec {
        name: "variation_amplitude",
        kind: Kind::Choice(&["peak", "bounded"]),
        unit: None,
        default: same("\"bounded\""),
        meaning: "how perturbations spread within R: `bounded` (uniform among all that respect \
                  R) or `peak` (every row's peak exactly R)",
    },
    KeySpec {
        name: "variations",
        kind: count(1, 10_000),
        unit: None,
        default: same("20"),
        meaning: "V, perturbed attempts g^v per epoch (eq. 7)",
    },
    KeySpec {
        name: "epochs",
        kind: count(1, 1_000_000_000),
        unit: None,
        default: KeyDefault::PerTask {
            height: &same("10000"),
            position: &same("100000"),
        },
        meaning: "epochs per trial",
    },
    KeySpec {
        name: "learning_rate",
        kind: Kind::Number(Lower::Positive),
        unit: None,
        default: same("0.2"),
        meaning: "η of the gradient solver: its step on the weighted error (eq. 14)",
    },
    KeySpec {
        name: "gradient_scale",
        kind: Kind::Choice(&["weight_sum", "samples"]),
        unit: None,
        default: same("\"weight_sum\""),
        meaning: "what the gradient step is divided by: `weight_sum` (Σ w) or `samples` (the \
                  number of samples)",
    },
    KeySpec {
        name: "waypoints",
        kind: count(2, 100_000),
        unit: None,
        default: same("15"),
        meaning: "K of eq. (17), grid points a position path visits",
    },
    KeySpec {
        name: "steps",
        kind: count(1, 100_000),
        unit: None,
        default: same("7"),
        meaning: "L of eq. (17), steps between two waypoints",
    },
    KeySpec {
        name: "path_steps",
        kind: count(2, 100_000),
        unit: None,
        default: same("25"),
        meaning: "T, targets on the height path from min to max",
    },
    KeySpec {
        name: "home_rad",
        kind: Kind::PerJoint("one per joint"),
        unit: Some("rad; m for a prismatic joint"),
        default: KeyDefault::Derived(
            "height: q = 0; position: an arc reaching X*'s centre; a built-in robot's own; a \
             URDF's q = 0 within its limits",
        ),
        meaning: "the home posture, whose sample (f(q_home), q_home) joins every epoch's (eq. 12)",
    },
    KeySpec {
        name: "targets_x",
        kind: AXIS,
        unit: Some("m"),
        default: KeyDefault::PerRobot {
            planar: &same("[-0.4, 0.4, 9]"),
            tree: &TREE_TARGETS,
        },
        meaning: "the lattice X* along x, if observed; for `height`, the observed axis's is the \
                  height range and its count the evaluation points",
    },
    KeySpec {
        name: "targets_y",
        kind: AXIS,
        unit: Some("m"),
        default: KeyDefault::PerRobot {
            planar: &KeyDefault::PerTask {
                height: &same("[-1.0, 1.0, 101]"),
                position: &same("[0.3, 0.7, 5]"),
            },
            tree: &TREE_TARGETS,
        },
        meaning: "the lattice X* along y, as for targets_x",
    },
    KeySpec {
        name: "targets_z",
        kind: AXIS,
        unit: Some("m"),
        default: KeyDefault::PerRobot {
            planar: &same("[-0.1, 0.1, 5]"),
            tree: &TREE_TARGETS,
        },
        meaning: "the lattice X* along z, as for targets_x (the planar arm moves in x and y)",
    },
    KeySpec {
        name: "noise_effector_m",
        kind: Kind::Number(Lower::NonNegative),
        unit: Some("m"),
        default: same("0.0"),
        meaning: "σ of Gaussian noise on observed effector positions (III-E)",
    },
    KeySpec {
        name: "noise_joint_rad",
        kind: Kind::Number(Lower::NonNegative),
        unit: Some("rad"),
        default: same("0.0"),
        meaning: "σ of Gaussian noise on observed joint angles (normalised units for tree robots)",
    },
    KeySpec {
        name: "engine",
        kind: Kind::Choice(&["lanes", "reference"]),
        unit: None,
        default: same("\"lanes\""),
        meaning: "the code epochs run on: `lanes` (several samples per SIMD lane, fast) or \
                  `reference` (one sample at a time, the plain definition the lanes are tested \
                  against; slower, the same numbers within rounding)",
    },
    KeySpec {
        name: "seed",
        kind: count(0, i64::MAX as u64),
        unit: None,
        default: same("1"),
        meaning: "base seed; trial k draws from ChaCha stream k of it",
    },
    KeySpec {
        name: "trials",
        kind: count(1, 100_000),
        unit: None,
        default: same("1"),
        meaning: "repetitions, run in parallel",
    },
    KeySpec {
        name: "eval_every",
        kind: count(1, 1_000_000_000),
        unit: None,
        default: KeyDefault::PerTask {
            height: &same("100"),
            position: &same("1000"),
        },
        meaning: "epochs between evaluations of the error (epoch 0 and the last are evaluated too)",
    },
    KeySpec {
        name: "segments_m",
        kind: Kind::PerJoint("one per joint, each > 0"),
        unit: Some("m"),
        default: KeyDefault::Derived("equal segments, 1 m in total"),
        meaning: "the planar arm's segment lengths",
    },
    KeySpec {
        name: "joint_limits_rad",
        kind: Kind::Interval,
        unit: Some("rad"),
        default: KeyDefault::Derived("no limits"),
        meaning: "the planar arm's limits, the same for every joint",
    },
];

/// Every key's name, in the order they are documented.
pub const KEYS: &[&str] = &{
    let mut names = [""; SPECS.len()];
    let mut i = 0;
    while i < SPECS.len() {
        names[i] = SPECS[i].name;
        i += 1;
    }
    names
};

/// The specification of `key`, if it is one.
pub fn find(key: &str) -> Option<&'static KeySpec> {
    SPECS.iter().find(|spec| spec.name == key)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::engine::Task;
    use crate::experiment::config::Config;
    use crate::experiment::robot_keys;

    fn toml_value(text: &str) -> toml::Value {
        let mut table: toml::Table = format!("v = {text}").parse().expect("a TOML value");
        table.remove("v").expect("v")
    }

    fn load(pairs: &[(&str, &str)]) -> Result<Config, String> {
        let table: toml::Table = pairs
            .iter()
            .map(|(k, v)| (k.to_string(), toml_value(v)))
            .collect();
        Config::from_table(&table).map_err(|e| e.to_string())
    }

    fn serialized(config: &Config) -> toml::Table {
        toml::Table::try_from(config).expect("a config serializes")
    }

    /// The default a spec states for a robot kind and task, if it states a value.
    fn stated(default: &KeyDefault, tree: bool, task: Task) -> Option<&'static str> {
        match *default {
            KeyDefault::Value(v) => Some(v),
            KeyDefault::PerTask { height, position } => match task {
                Task::Height => stated(height, tree, task),
                Task::Position => stated(position, tree, task),
            },
            KeyDefault::PerRobot { planar, tree: t } => {
                stated(if tree { t } else { planar }, tree, task)
            }
            KeyDefault::Derived(_) => None,
        }
    }

    /// A changed default fails here until its documented value changes too: each stated
    /// default is what a config that leaves the key out resolves to, for both tasks and both
    /// kinds of robot.
    #[test]
    fn stated_defaults_are_the_resolved_ones() {
        let cases = [
            (false, Task::Height, vec![]),
            (false, Task::Position, vec![("task", "\"position\"")]),
            (true, Task::Position, vec![("robot", "\"humanoid15\"")]),
            (
                true,
                Task::Height,
                vec![("robot", "\"humanoid15\""), ("task", "\"height\"")],
            ),
        ];
        let mut compared = 0;
        for (tree, task, keys) in cases {
            let config = load(&keys).expect("defaults load");
            assert_eq!(config.task, task);
            let table = serialized(&config);
            for spec in SPECS
                .iter()
                .filter(|s| !keys.iter().any(|(k, _)| *k == s.name))
            {
                if let Some(value) = stated(&spec.default, tree, task) {
                    assert_eq!(
                        table.get(spec.name),
                        Some(&toml_value(value)),
                        "default of `{}` (tree robot: {tree}, {task:?})",
                        spec.name
                    );
                    compared += 1;
                }
            }
        }
        assert!(compared > 4 * 15, "{compared} defaults compared");
        // A default described as derived has no fixed value: the planar defaults leave it unset.
        for task in [Task::Height, Task::Position] {
            let table = serialized(&Config::defaults(task));
            for spec in SPECS {
                if stated(&spec.default, false, task).is_none() {
                    assert!(
                        !table.contains_key(spec.name),
                        "`{}` is documented as derived but defaults to {:?}",
                        spec.name,
                        table.get(spec.name)
                    );
                }
            }
        }
    }

    #[test]
    fn counts_are_enforced_as_stated() {
        let mut checked = 0;
        for spec in SPECS {
            let Some((min, max)) = spec.count_range() else {
                continue;
            };
            let value = |n: i64| match spec.kind {
                Kind::Axis { .. } => toml_value(&format!("[0.0, 1.0, {n}]")),
                _ => toml::Value::Integer(n),
            };
            let apply = |n: i64| Config::defaults(Task::Height).apply(spec.name, &value(n));
            let (lo, hi) = (min as i64, i64::try_from(max).unwrap_or(i64::MAX));
            assert!(apply(lo).is_ok(), "`{}` = {lo}", spec.name);
            assert!(apply(hi).is_ok(), "`{}` = {hi}", spec.name);
            let stated = format!("between {min} and {max}");
            for outside in [lo.checked_sub(1), hi.checked_add(1)].into_iter().flatten() {
                let e = apply(outside).expect_err("outside the range").to_string();
                assert!(e.contains(&stated) && e.contains(spec.name), "{e}");
            }
            checked += 1;
        }
        assert_eq!(checked, 13, "every whole-number key and axis count");
    }

    #[test]
    fn listed_choices_parse_and_nothing_else() {
        let mut checked = 0;
        for spec in SPECS {
            let Some(choices) = spec.choices() else {
                continue;
            };
            for choice in choices {
                let config = load(&[(spec.name, &format!("\"{choice}\""))])
                    .unwrap_or_else(|e| panic!("{} = {choice}: {e}", spec.name));
                // The choice reaches the config as itself, not as another variant.
                assert_eq!(
                    serialized(&config).get(spec.name),
                    Some(&toml::Value::String(choice.to_string())),
                    "{}",
                    spec.name
                );
                let upper = choice.to_uppercase();
                let e = load(&[(spec.name, &format!("\"{upper}\""))]).expect_err("not listed");
                assert!(e.contains(&choices.join(", ")), "{e}");
            }
            // Another key's choice is none of this key's.
            for other in SPECS.iter().filter_map(|s| s.choices()).flatten() {
                if !choices.contains(other) {
                    assert!(load(&[(spec.name, &format!("\"{other}\""))]).is_err());
                }
            }
            checked += 1;
        }
        assert_eq!(checked, 7);
    }

    #[test]
    fn number_bounds_are_enforced_as_stated() {
        let mut checked = 0;
        for spec in SPECS {
            let Some(lower) = spec.lower() else {
                continue;
            };
            let accepts = |text: &str| load(&[(spec.name, text)]).is_ok();
            assert!(accepts("0.3"), "{}", spec.name);
            assert_eq!(accepts("0.0"), lower == Lower::NonNegative, "{}", spec.name);
            for bad in ["-0.1", "nan", "inf", "-inf"] {
                let e = load(&[(spec.name, bad)]).expect_err("outside the bound");
                assert!(e.contains(lower.bound()), "{e}");
            }
            checked += 1;
        }
        assert_eq!(checked, 4);
    }

    /// Every field a config writes has a spec, and every spec is a key the loader takes.
    #[test]
    fn the_specs_are_the_loader_s_keys() {
        let humanoid = load(&[("robot", "\"humanoid15\"")]).expect("humanoid");
        let planar = load(&[
            ("segments_m", "[0.5, 0.5]"),
            ("joint_limits_rad", "[-1, 1]"),
        ])
        .expect("planar");
        for config in [humanoid, planar] {
            for key in serialized(&config).keys() {
                assert!(find(key).is_some(), "`{key}` has no spec");
            }
        }
        for spec in SPECS {
            let e = Config::defaults(Task::Height).apply(spec.name, &toml::Value::Boolean(true));
            if let Err(e) = e {
                assert!(!e.to_string().contains("unknown key"), "{e}");
            }
        }
        for key in robot_keys::KEYS {
            assert!(find(key).is_some(), "robot key `{key}` has no spec");
        }
        let mut names = KEYS.to_vec();
        names.sort_unstable();
        names.dedup();
        assert_eq!(names.len(), SPECS.len(), "each key once");
    }
}
