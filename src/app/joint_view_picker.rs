//! The choice of what the joint-space slot shows for a robot with more than two joints: each
//! joint's usage, or a pair of joints picked by name (`render::JointView`).

use egui::Ui;

use crate::render::{JointPlot, JointView};

/// Shows the choice for a robot whose joints are `names`, and changes `view` only when it is
/// used. With two joints or fewer there is nothing to choose (the pair is all of joint space),
/// and nothing is shown.
pub fn show(ui: &mut Ui, view: &mut JointView, names: &[String]) {
    let m = names.len();
    if m <= 2 {
        return;
    }
    ui.separator();
    ui.heading("Joint space");
    let shown = view.resolve(m);
    ui.horizontal(|ui| {
        // Usage is what `Auto` shows for m > 2; choosing it keeps `Auto`, so that a robot with
        // two joints loaded later gets its own default (the field) back.
        if ui.radio(shown == JointPlot::Usage, "joint usage").clicked() {
            *view = JointView::Auto;
        }
        if ui
            .radio(matches!(shown, JointPlot::Pair(_)), "a pair of joints")
            .clicked()
            && shown == JointPlot::Usage
        {
            *view = JointView::Pair([0, 1]);
        }
    });
    if let JointPlot::Pair(before) = view.resolve(m) {
        let mut pair = before;
        pick(ui, "horizontal joint", names, &mut pair, 0);
        pick(ui, "vertical joint", names, &mut pair, 1);
        if pair != before {
            *view = JointView::Pair(pair);
        }
    }
}

/// A joint for axis `k` of `pair`, by name. Picking the other axis's joint swaps the two, so
/// the pair stays two distinct joints.
fn pick(ui: &mut Ui, label: &str, names: &[String], pair: &mut [usize; 2], k: usize) {
    let mut chosen = pair[k];
    egui::ComboBox::from_label(label)
        .selected_text(names[chosen].as_str())
        .show_ui(ui, |ui| {
            for (i, name) in names.iter().enumerate() {
                ui.selectable_value(&mut chosen, i, name.as_str());
            }
        });
    if chosen != pair[k] {
        if chosen == pair[1 - k] {
            pair[1 - k] = pair[k];
        }
        pair[k] = chosen;
    }
}
