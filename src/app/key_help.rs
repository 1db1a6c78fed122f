//! What a control's tooltip says, from the config keys' own registry (`experiment::keys`): the
//! key's meaning (its symbol in the paper), its type and unit, the values allowed, its default,
//! and what changing it does in the window.

use crate::experiment::{keys, robot_keys};

/// What a change to a key does to the running learner.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Effect {
    /// Applied at the next epoch; the model is kept.
    NextEpoch,
    /// A new learner starts with it.
    Restarts,
}

/// The tooltip for the control of config key `key`.
pub fn text(key: &str, effect: Effect) -> String {
    let spec = keys::find(key);
    // Every window test draws the panel, so a control naming no key fails them all.
    debug_assert!(spec.is_some(), "`{key}` is no config key");
    let Some(spec) = spec else {
        return format!("config key `{key}`");
    };
    let effect = match effect {
        Effect::NextEpoch => "Changing it applies at the next epoch and keeps the model.",
        Effect::Restarts => "Changing it restarts the learner.",
    };
    format!(
        "{}\n{}: {}; default {}\n{effect}\nConfig key: {key}.",
        capitalised(spec.meaning),
        spec.type_name(),
        spec.allowed(&robot_keys::built_in_names()),
        spec.default.describe(&|v| v.to_string()),
    )
}

/// `s` with its first letter upper-case.
pub fn capitalised(s: &str) -> String {
    let mut c = s.chars();
    c.next()
        .map(|first| first.to_uppercase().chain(c).collect())
        .unwrap_or_default()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_controls_tooltip_says_what_the_key_means_allows_and_does() {
        let text = text("range_rad", Effect::NextEpoch);
        assert!(text.starts_with("R, the largest perturbation"), "{text}");
        assert!(
            text.contains("number (rad; m for a prismatic joint)"),
            "{text}"
        );
        assert!(text.contains("default 0.2"), "{text}");
        assert!(text.contains("keeps the model"), "{text}");
        assert!(super::text("degree", Effect::Restarts).contains("restarts the learner"));
    }

    /// The sliders' keys name their equations in the paper.
    #[test]
    fn the_paper_symbols_come_with_their_equations() {
        for (key, equation) in [
            ("range_rad", "eqs. 7, 16"),
            ("variations", "eq. 7"),
            ("learning_rate", "eq. 14"),
            ("degree", "eq. 15"),
            ("waypoints", "eq. (17)"),
            ("home_rad", "eq. 12"),
        ] {
            let text = text(key, Effect::NextEpoch);
            assert!(text.contains(equation), "{key}: {text}");
        }
    }
}
