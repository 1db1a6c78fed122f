//! How compare mode's two learners' configs differ: the keys whose values differ, each one's
//! value of them, labels that name each learner by them ("strategy: goal vs motor"), and a
//! change to the first learner carried over to the second except where the two differ.

use crate::experiment::Config;

use super::draft::keys_of;

/// Keys a label names at most; more are counted.
const KEYS_NAMED: usize = 2;
/// Keys that say most about how two runs differ, named before the others (a change of
/// learning or robot brings many keys with it).
const LEADING_KEYS: [&str; 6] = ["learning", "robot", "task", "joints", "strategy", "solver"];
/// A value longer than this is shortened in a label.
const VALUE_CHARS: usize = 24;

/// A key whose value differs between the two learners.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct KeyDifference {
    pub key: String,
    /// The first learner's value, as a config file writes it ("unset" where it has none).
    pub first: String,
    pub second: String,
    /// In both configs the key is at the default their other keys give it (a home posture
    /// that follows the joint count): labels count it rather than name it.
    pub follows: bool,
}

/// The keys whose values differ between `first` and `second`: the leading keys first, then
/// the keys set in either, then those that only follow from other keys in both (a home
/// posture that follows the joint count), each in the config's key order.
pub fn differing_keys(first: &Config, second: &Config) -> Vec<KeyDifference> {
    let (Ok(a), Ok(b)) = (keys_of(first), keys_of(second)) else {
        return Vec::new();
    };
    let mut keys: Vec<&String> = a.keys().collect();
    keys.extend(b.keys().filter(|k| !a.contains_key(*k)));
    keys.retain(|k| a.get(*k) != b.get(*k));
    let mut differences: Vec<KeyDifference> = keys
        .into_iter()
        .map(|k| KeyDifference {
            key: k.clone(),
            first: written(a.get(k)),
            second: written(b.get(k)),
            follows: follows(&a, first, k) && follows(&b, second, k),
        })
        .collect();
    let rank = |d: &KeyDifference| match LEADING_KEYS.iter().position(|l| *l == d.key) {
        Some(leading) => leading,
        None if d.follows => LEADING_KEYS.len() + 1,
        None => LEADING_KEYS.len(),
    };
    differences.sort_by_key(rank);
    differences
}

/// Whether `key` of `config` (whose keys are `table`) is at the default its other keys give it.
fn follows(table: &toml::Table, config: &Config, key: &str) -> bool {
    let mut without = table.clone();
    without.remove(key);
    Config::from_table(&without).is_ok_and(|c| c == *config)
}

/// A value as a config file writes it, shortened for a label.
fn written(value: Option<&toml::Value>) -> String {
    let text = match value {
        Some(toml::Value::String(s)) => s.clone(),
        Some(toml::Value::Float(x)) => short_number(*x),
        Some(toml::Value::Array(items)) if items.len() > 1 => {
            let first = written(items.first());
            return format!("[{first}, … {} values]", items.len());
        }
        Some(other) => other.to_string(),
        None => "unset".to_string(),
    };
    match text.chars().count() > VALUE_CHARS {
        true => text.chars().take(VALUE_CHARS - 1).chain(['…']).collect(),
        false => text,
    }
}

/// `x` as written when short, else to 4 decimals (or 3 significant digits when tiny).
fn short_number(x: f64) -> String {
    let plain = x.to_string();
    if plain.len() <= 8 {
        return plain;
    }
    match x.abs() >= 1e-3 {
        true => {
            let fixed = format!("{x:.4}");
            fixed
                .trim_end_matches('0')
                .trim_end_matches('.')
                .to_string()
        }
        false => format!("{x:.2e}"),
    }
}

/// The keys a label names (at most `KEYS_NAMED` that do not follow from others, or the first
/// if all do), how many more were set, and how many more follow from the others.
fn named(differences: &[KeyDifference]) -> (Vec<&KeyDifference>, usize, usize) {
    let set: Vec<&KeyDifference> = differences.iter().filter(|d| !d.follows).collect();
    let named: Vec<&KeyDifference> = match set.is_empty() {
        true => differences.iter().take(1).collect(),
        false => set.iter().copied().take(KEYS_NAMED).collect(),
    };
    let more_set = set.len().saturating_sub(named.len());
    let following = differences.len() - named.len() - more_set;
    (named, more_set, following)
}

/// What differs, both values side by side: "strategy: goal vs motor, variations: 20 vs 40".
pub fn describe(differences: &[KeyDifference]) -> String {
    if differences.is_empty() {
        return "nothing: the two learners are alike".to_string();
    }
    let (named, more_set, following) = named(differences);
    let mut text: Vec<String> = named
        .iter()
        .map(|d| format!("{}: {} vs {}", d.key, d.first, d.second))
        .collect();
    if more_set > 0 {
        text.push(format!("{more_set} more keys"));
    }
    if following > 0 {
        text.push(format!("{following} keys that follow from these"));
    }
    text.join(", ")
}

/// Each learner named by its own values of the keys that differ, for legends and labels:
/// ("first (strategy goal)", "second (strategy motor)").
pub fn learner_names(differences: &[KeyDifference]) -> (String, String) {
    if differences.is_empty() {
        return ("first".to_string(), "second (alike)".to_string());
    }
    let (named, more_set, _) = named(differences);
    let name = |who: &str, value: fn(&KeyDifference) -> &str| {
        let mut text: Vec<String> = named
            .iter()
            .map(|d| format!("{} {}", d.key, value(d)))
            .collect();
        if more_set > 0 {
            text.push(format!("+{more_set} keys"));
        }
        format!("{who} ({})", text.join(", "))
    };
    (name("first", |d| &d.first), name("second", |d| &d.second))
}

/// The two learners' names and what differs ([`learner_names`], [`describe`]).
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Names {
    pub first: String,
    pub second: String,
    pub differs: String,
}

/// [`Names`] kept until either config changes: working them out loads configs, too much for
/// every frame.
#[derive(Default)]
pub struct Naming {
    configs: Option<(Config, Config)>,
    names: Names,
}

impl Naming {
    pub fn of(&mut self, first: &Config, second: &Config) -> &Names {
        let known = self.configs.as_ref();
        if known.is_none_or(|(a, b)| a != first || b != second) {
            let differences = differing_keys(first, second);
            let (a, b) = learner_names(&differences);
            self.names = Names {
                first: a,
                second: b,
                differs: describe(&differences),
            };
            self.configs = Some((first.clone(), second.clone()));
        }
        &self.names
    }
}

/// The second learner's `second` config after the first learner's went from `before` to
/// `after`: each key that changed takes its new value where the second learner had the
/// first's old one, and a key the two differ in stays the second's. None if the result breaks
/// a rule of the config (the second learner then keeps its config).
pub fn carried_over(before: &Config, after: &Config, second: &Config) -> Option<Config> {
    if second == before {
        return Some(after.clone());
    }
    let (old, new, mut theirs) = (
        keys_of(before).ok()?,
        keys_of(after).ok()?,
        keys_of(second).ok()?,
    );
    for key in old.keys().chain(new.keys()) {
        if old.get(key) == new.get(key) || theirs.get(key) != old.get(key) {
            continue;
        }
        match new.get(key) {
            Some(value) => theirs.insert(key.clone(), value.clone()),
            None => theirs.remove(key),
        };
    }
    Config::from_table(&theirs).ok()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::experiment::ConfigSource;

    fn load(sets: &[&str]) -> Config {
        ConfigSource::preset("fig7-height", sets)
            .load()
            .expect("valid")
    }

    #[test]
    fn the_label_names_each_differing_key_with_both_values() {
        let first = load(&["variations=20"]);
        let second = load(&["strategy=motor", "variations=40"]);
        let differences = differing_keys(&first, &second);
        let keys: Vec<&str> = differences.iter().map(|d| d.key.as_str()).collect();
        assert_eq!(keys.len(), 2, "{differences:?}");
        assert!(keys.contains(&"strategy") && keys.contains(&"variations"));
        let text = describe(&differences);
        assert!(text.contains("strategy: goal vs motor"), "{text}");
        assert!(text.contains("variations: 20 vs 40"), "{text}");
        let (a, b) = learner_names(&differences);
        assert!(
            a.starts_with("first (") && a.contains("strategy goal"),
            "{a}"
        );
        assert!(
            b.starts_with("second (") && b.contains("variations 40"),
            "{b}"
        );

        assert!(differing_keys(&first, &first).is_empty());
        assert_eq!(describe(&[]), "nothing: the two learners are alike");
        let many = differing_keys(
            &first,
            &load(&["strategy=motor", "variations=40", "range_rad=0.5", "seed=7"]),
        );
        assert!(
            describe(&many).starts_with("strategy: goal vs motor, ")
                && describe(&many).ends_with(", 2 more keys"),
            "the strategy first: {}",
            describe(&many)
        );
        assert!(learner_names(&many).1.ends_with(", +2 keys)"));
    }

    #[test]
    fn keys_that_follow_from_others_come_last_and_long_values_are_shortened() {
        let (three, five) = (
            ConfigSource::preset("fig8-position", &["joints=3"]).load(),
            ConfigSource::preset("fig8-position", &["joints=5"]).load(),
        );
        let (three, five) = (three.expect("valid"), five.expect("valid"));
        let differences = differing_keys(&three, &five);
        assert_eq!(differences[0].key, "joints", "{differences:?}");
        let home = differences.iter().find(|d| d.key == "home_rad");
        let home = home.expect("the home posture follows the joints");
        assert!(
            home.second.starts_with('[') && home.second.ends_with(", … 5 values]"),
            "{}",
            home.second
        );
        assert_eq!(short_number(0.7695184122471974), "0.7695");
        assert_eq!(short_number(0.25), "0.25");
        assert_eq!(
            describe(&differences),
            format!(
                "joints: 3 vs 5, {} keys that follow from these",
                differences.len() - 1
            )
        );
        assert_eq!(learner_names(&differences).1, "second (joints 5)");
    }

    #[test]
    fn a_change_to_the_first_reaches_the_second_except_where_they_differ() {
        let before = load(&[]);
        let second = load(&["strategy=motor", "variations=40"]);
        let after = load(&["range_rad=0.3", "variations=7"]);
        let carried = carried_over(&before, &after, &second).expect("valid");
        assert_eq!(
            carried,
            load(&["strategy=motor", "variations=40", "range_rad=0.3"])
        );
        // Alike before, alike after.
        assert_eq!(carried_over(&before, &after, &before), Some(after.clone()));
    }
}
