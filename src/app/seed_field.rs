//! The seed as a text field, digit for digit: a number widget goes through f64, which rounds
//! seeds above 2^53 when showing them and can change them when editing.

use egui::Ui;

use crate::experiment::config::parse_override;
use crate::experiment::{Config, ConfigError};

/// Shows `draft.seed` and edits it; text that is no seed the config accepts is kept in the field
/// with the reason under it, and the seed stays as it was.
pub fn show(ui: &mut Ui, draft: &mut Config) {
    let id = ui.make_persistent_id("seed field");
    let refused = ui.horizontal(|ui| {
        let label = ui.label("seed");
        let typed: Option<String> = ui.data(|d| d.get_temp(id));
        let mut text = typed.unwrap_or_else(|| draft.seed.to_string());
        let response = ui
            .add(
                egui::TextEdit::singleline(&mut text)
                    .id(id.with("text"))
                    .desired_width(170.0),
            )
            .labelled_by(label.id);
        let why = if text == draft.seed.to_string() {
            None
        } else {
            match seed_from(draft, &text) {
                Ok(seed) => {
                    if response.changed() {
                        draft.seed = seed;
                    }
                    None
                }
                Err(why) => Some(why),
            }
        };
        // Text being typed stays until the field is left; then the field shows the seed again.
        if response.has_focus() {
            ui.data_mut(|d| d.insert_temp(id, text));
        } else {
            ui.data_mut(|d| d.remove::<String>(id));
        }
        why
    });
    if let Some(why) = refused.inner {
        ui.label(format!("not a seed: {why}"));
    }
}

/// The seed `text` gives, by the rule `--set seed=TEXT` meets.
fn seed_from(draft: &Config, text: &str) -> Result<u64, ConfigError> {
    let (_, value) = parse_override(&format!("seed={}", text.trim()))?;
    let mut probe = draft.clone();
    probe.apply("seed", &value)?;
    Ok(probe.seed)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::engine::Task;

    #[test]
    fn every_seed_the_config_accepts_is_read_exactly() {
        let draft = Config::defaults(Task::Height);
        for seed in [0, 1, (1 << 53) + 1, i64::MAX as u64] {
            assert_eq!(seed_from(&draft, &seed.to_string()).ok(), Some(seed));
        }
        assert!(seed_from(&draft, "9223372036854775808").is_err());
        assert!(seed_from(&draft, "-1").is_err());
        assert!(seed_from(&draft, "twelve").is_err());
        assert!(seed_from(&draft, "").is_err());
    }
}
