//! The panel's speed control: slow, normal, fast or as fast as possible, or a steady rate.

use super::key_help::capitalised;
use super::pace::{MAX_STEADY_PER_SEC, Speed, paces_in_words};

const STEADY: &str = "steady";

/// Shows the picker for a learner whose steps are `steps` ("epochs", or "samples" online);
/// true if the user chose another speed.
pub fn show(ui: &mut egui::Ui, speed: &mut Speed, steps: &str) -> bool {
    let before = *speed;
    let current = Speed::NAMED
        .iter()
        .find(|(_, s)| s == speed)
        .map_or(STEADY, |(word, _)| Speed::label(word));
    egui::ComboBox::from_label("speed")
        .selected_text(current)
        .show_ui(ui, |ui| {
            for (word, choice) in Speed::NAMED {
                ui.selectable_value(speed, choice, Speed::label(word));
            }
            let steady = match *speed {
                Speed::EpochsPerSec(_) => *speed,
                _ => Speed::EpochsPerSec(30.0),
            };
            ui.selectable_value(speed, steady, STEADY);
        })
        .response
        .on_hover_text(format!(
            "How fast the learner goes. {}, so each stage of learning takes visible time; \
             steady keeps one rate. Online, each step is a sample: a steady 25 samples/s \
             is one movement a second at the default 25 samples a movement.",
            capitalised(&paces_in_words())
        ));
    if let Speed::EpochsPerSec(rate) = speed {
        ui.add(
            egui::Slider::new(rate, 1.0..=MAX_STEADY_PER_SEC)
                .logarithmic(true)
                .max_decimals(0)
                .text(format!("{steps}/s")),
        );
    }
    *speed != before
}
