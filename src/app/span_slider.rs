//! A slider whose span is where dragging it goes, not a limit on the value: a value outside the
//! span (from a config file or `--set`) is kept exactly, its number field shows it, and a note
//! under the slider says that it lies outside. What may be typed into the number field is the
//! config's business (`draft::check`), not the span's.

use std::fmt::Display;
use std::ops::RangeInclusive;

use egui::emath::Numeric;
use egui::{Response, Slider, SliderClamping, Ui, Widget};

pub struct SpanSlider<'a, N> {
    value: &'a mut N,
    span: RangeInclusive<N>,
    text: String,
    logarithmic: bool,
}

impl<'a, N: Numeric + Display> SpanSlider<'a, N> {
    /// `text` names the slider (and its note).
    pub fn new(value: &'a mut N, span: RangeInclusive<N>, text: impl Into<String>) -> Self {
        Self {
            value,
            span,
            text: text.into(),
            logarithmic: false,
        }
    }

    pub fn logarithmic(mut self) -> Self {
        self.logarithmic = true;
        self
    }
}

impl<N: Numeric + Display> Widget for SpanSlider<'_, N> {
    fn ui(self, ui: &mut Ui) -> Response {
        let Self {
            value,
            span,
            text,
            logarithmic,
        } = self;
        let response = ui.add(
            Slider::new(&mut *value, span.clone())
                .clamping(SliderClamping::Never)
                .logarithmic(logarithmic)
                .text(text.as_str()),
        );
        if let Some(note) = outside_note(*value, &span, &text) {
            ui.label(note);
        }
        response
    }
}

/// What the window says about a value outside its slider's span, or None inside it.
pub fn outside_note<N: Numeric + Display>(
    value: N,
    span: &RangeInclusive<N>,
    text: &str,
) -> Option<String> {
    (!span.contains(&value)).then(|| {
        format!(
            "{text} = {value} lies outside the slider ({} to {}); kept as given",
            span.start(),
            span.end()
        )
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_value_outside_the_span_is_named_with_the_span() {
        assert_eq!(outside_note(0.5, &(0.0..=1.0), "R (rad)"), None);
        assert_eq!(outside_note(1.0, &(0.0..=1.0), "R (rad)"), None);
        assert_eq!(
            outside_note(200usize, &(1..=100), "V"),
            Some("V = 200 lies outside the slider (1 to 100); kept as given".to_string())
        );
    }
}
