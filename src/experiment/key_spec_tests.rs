//! The key specs against the loader: each stated default is the one a config resolves to, and
//! each stated range and choice is the one the loader enforces.

use super::config::Config;
use super::key_spec::{KeyDefault, Kind, Lower};
use super::keys::{KEYS, ONLINE_KEYS, SPECS, find};
use super::robot_keys;
use crate::engine::Task;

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

/// How a case learns: batch, or online with the local linear map or the polynomial.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Learns {
    Batch,
    OnlineLlm,
    OnlinePolynomial,
}

/// The default a spec states for a robot kind, task and learning, if it states a value.
fn stated(default: &KeyDefault, tree: bool, task: Task, learns: Learns) -> Option<&'static str> {
    match *default {
        KeyDefault::Value(v) => Some(v),
        KeyDefault::PerTask { height, position } => match task {
            Task::Height => stated(height, tree, task, learns),
            Task::Position => stated(position, tree, task, learns),
        },
        KeyDefault::PerRobot { planar, tree: t } => {
            stated(if tree { t } else { planar }, tree, task, learns)
        }
        KeyDefault::PerLearning { batch, online } => match learns {
            Learns::Batch => stated(batch, tree, task, learns),
            _ => stated(online, tree, task, learns),
        },
        KeyDefault::PerModel { llm, polynomial } => match learns {
            Learns::OnlinePolynomial => stated(polynomial, tree, task, learns),
            _ => stated(llm, tree, task, learns),
        },
        KeyDefault::Derived(_) => None,
    }
}

/// Keys a choice or number needs beside it to load: online learning's keys need it on.
fn companions(key: &str, choice: &str) -> Vec<(&'static str, &'static str)> {
    let online = ONLINE_KEYS.contains(&key) || (key == "inverse_model" && choice == "llm");
    match online {
        true => vec![("learning", "\"online\"")],
        false => vec![],
    }
}

/// A changed default fails here until its documented value changes too: each stated
/// default is what a config that leaves the key out resolves to, for both tasks and both
/// kinds of robot.
#[test]
fn stated_defaults_are_the_resolved_ones() {
    let online = ("learning", "\"online\"");
    let polynomial = ("inverse_model", "\"polynomial\"");
    let (batch, llm) = (Learns::Batch, Learns::OnlineLlm);
    let cases = [
        (false, Task::Height, batch, vec![]),
        (false, Task::Position, batch, vec![("task", "\"position\"")]),
        (
            true,
            Task::Position,
            batch,
            vec![("robot", "\"humanoid15\"")],
        ),
        (
            true,
            Task::Height,
            batch,
            vec![("robot", "\"humanoid15\""), ("task", "\"height\"")],
        ),
        (
            false,
            Task::Position,
            llm,
            vec![("task", "\"position\""), online],
        ),
        (
            false,
            Task::Position,
            Learns::OnlinePolynomial,
            vec![("task", "\"position\""), online, polynomial],
        ),
        (
            true,
            Task::Position,
            llm,
            vec![("robot", "\"humanoid15\""), online],
        ),
    ];
    let mut compared = 0;
    for (tree, task, learns, keys) in cases {
        let config = load(&keys).expect("defaults load");
        assert_eq!(config.task, task);
        let table = serialized(&config);
        for spec in SPECS
            .iter()
            .filter(|s| !keys.iter().any(|(k, _)| *k == s.name))
        {
            if let Some(value) = stated(&spec.default, tree, task, learns) {
                assert_eq!(
                    table.get(spec.name),
                    Some(&toml_value(value)),
                    "default of `{}` (tree robot: {tree}, {task:?}, {learns:?})",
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
            if stated(&spec.default, false, task, Learns::Batch).is_none() {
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
    assert_eq!(checked, 16, "every whole-number key and axis count");
}

#[test]
fn listed_choices_parse_and_nothing_else() {
    let mut checked = 0;
    for spec in SPECS {
        let Some(choices) = spec.choices() else {
            continue;
        };
        for choice in choices {
            let quoted = format!("\"{choice}\"");
            let mut pairs = companions(spec.name, choice);
            pairs.push((spec.name, &quoted));
            let config = load(&pairs).unwrap_or_else(|e| panic!("{} = {choice}: {e}", spec.name));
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
    assert_eq!(checked, 10);
}

#[test]
fn number_bounds_are_enforced_as_stated() {
    let mut checked = 0;
    for spec in SPECS {
        let Some(lower) = spec.lower() else {
            continue;
        };
        // A share of the joints' ranges needs a robot with limits: the humanoid's.
        let robot = match spec.name {
            "range_normalised" => ("robot", "\"humanoid15\""),
            _ => ("task", "\"height\""),
        };
        let with = |text: &str| {
            let mut pairs: Vec<(&str, &str)> = companions(spec.name, "");
            pairs.extend([robot, (spec.name, text)]);
            load(&pairs)
        };
        let accepts = |text: &str| with(text).is_ok();
        assert!(accepts("0.3"), "{}", spec.name);
        assert_eq!(accepts("0.0"), lower == Lower::NonNegative, "{}", spec.name);
        for bad in ["-0.1", "nan", "inf", "-inf"] {
            let e = with(bad).expect_err("outside the bound");
            assert!(e.contains(lower.bound()), "{e}");
        }
        checked += 1;
    }
    assert_eq!(checked, 9);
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

/// Each key of online learning, set in a batch config, is refused by name.
#[test]
fn online_keys_are_refused_in_batch_learning() {
    for key in ONLINE_KEYS {
        let spec = find(key).expect("a spec");
        let value =
            stated(&spec.default, false, Task::Position, Learns::OnlineLlm).expect("a value");
        assert!(load(&[("learning", "\"online\""), (key, value)]).is_ok());
        let e = load(&[(key, value)]).expect_err("batch");
        assert!(
            e.contains(key) && e.contains("learning = \"online\""),
            "{e}"
        );
    }
}
