//! No key covers the data: in every layout the window and `babble render` draw (the frame, each
//! view alone, compare mode's frame, slow motion's captions, a reach, the curve's ghost,
//! compared curve and setting changes, online learning, the 3-D robot), at a laptop's and a
//! projector's size and at the room scale's zoom, every legend, caption and colour bar lies
//! clear of every view's drawn marks.

use std::sync::Arc;

use egui::{Pos2, Rect, vec2};

use super::compare_frame::{self, ComparedFrame};
use super::frame::{View, paint_arranged};
use super::frame_layout::FrameLayout;
use super::frame_options::FrameOptions;
use super::views::curve_overlays::{ComparedCurve, CurveMark, CurveSteps, GhostCurve};
use super::views::reach_marks::ReachRequest;
use crate::engine::Snapshot;
use crate::experiment::ConfigSource;
use crate::experiment::record::RecordedTrial;

fn snapshot(preset: &str, sets: &[&str], epochs: u64) -> Snapshot {
    let config = ConfigSource::preset(preset, sets).load().expect("preset");
    let mut trial = RecordedTrial::new(&config, 0);
    trial.advance_to(epochs);
    trial.snapshot()
}

/// Paints on an egui context (no GPU: the callbacks are only recorded): the frame, or compare
/// mode's frame when `second` is given.
fn painted_pair(
    size: (f32, f32),
    snap: &Snapshot,
    opts: &FrameOptions,
    view: Option<View>,
    second: Option<&Snapshot>,
) -> FrameLayout {
    let screen = Rect::from_min_size(Pos2::ZERO, vec2(size.0, size.1));
    let ctx = egui::Context::default();
    let mut laid_out = None;
    let mut output = ctx.run_ui(egui::RawInput::default(), |ui| {
        laid_out = Some(match second {
            Some(second) => {
                let pair = ComparedFrame {
                    second,
                    first_name: "first (strategy goal)",
                    second_name: "second (strategy motor)",
                    differs: "strategy: goal vs motor",
                };
                compare_frame::paint(ui.ctx(), screen, snap, opts, &pair, view, 1)
            }
            None => paint_arranged(ui.ctx(), screen, snap, opts, view, 1),
        });
    });
    output.textures_delta.clear();
    laid_out.expect("painted")
}

/// Each key that overlaps drawn data, with the data's box.
fn overlaps(layout: &FrameLayout) -> Vec<(Rect, Rect)> {
    layout
        .keys
        .iter()
        .flat_map(|k| layout.data.iter().map(move |d| (*k, *d)))
        // Boxes that only touch along an edge do not cover each other.
        .filter(|(k, d)| k.shrink(0.5).intersects(d.shrink(0.5)))
        .collect()
}

/// The window at 1280×800 and 1920×1080, and 1280×800 at the room scale's largest zoom.
const SIZES: [(f32, f32); 3] = [
    (1280.0, 800.0),
    (1920.0, 1080.0),
    (1280.0 / 1.75, 800.0 / 1.75),
];

const VIEWS: [Option<View>; 4] = [
    None,
    Some(View::Workspace),
    Some(View::JointSpace),
    Some(View::LearningCurve),
];

fn with_legend() -> FrameOptions {
    FrameOptions {
        show_legend: true,
        ..FrameOptions::default()
    }
}

/// Every layout of `snap` under `opts`, checked; `keys_at_least` keys expected in the frame.
fn assert_clear(name: &str, snap: &Snapshot, opts: &FrameOptions, keys_at_least: usize) {
    for size in SIZES {
        for view in VIEWS {
            let layout = painted_pair(size, snap, opts, view, None);
            // At the room scale's zoom the learning curve's key gives way to its plot.
            let wanted = match (view, size == SIZES[2]) {
                (None, false) => keys_at_least,
                (None, true) => keys_at_least - 1,
                (Some(View::LearningCurve), true) => 0,
                (Some(_), _) => 1,
            };
            assert!(
                layout.keys.len() >= wanted && !layout.data.is_empty(),
                "{name} at {size:?}, {view:?}: {} keys, {} data boxes",
                layout.keys.len(),
                layout.data.len()
            );
            let covered = overlaps(&layout);
            assert!(
                covered.is_empty(),
                "{name} at {size:?}, {view:?}: keys over data {covered:?}"
            );
        }
    }
}

/// What slow motion's captions say, at their longest.
fn slow_motion_note() -> String {
    "epoch 30 in slow motion · path 1 of 20: g(x*) perturbed (eq. 7) along the target path; \
     weights w (eq. 11) from 0.00 to 0.93, mean 0.31 (the epoch's largest: 1.00)"
        .into()
}

#[test]
fn no_key_covers_the_data_of_any_task() {
    for (preset, sets, keys) in [
        ("fig7-height", &[][..], 4),
        ("fig8-position", &[], 3),
        ("fig10-humanoid", &[], 3),
        ("fig8-position", &["learning=online"], 3),
    ] {
        let snap = snapshot(preset, sets, 30);
        assert_clear(&format!("{preset} {sets:?}"), &snap, &with_legend(), keys);
    }
}

#[test]
fn no_key_covers_the_data_in_slow_motion_reaching_or_with_other_curves() {
    let snap = snapshot("fig8-position", &[], 30);
    let steps = CurveSteps::of(&snap);
    let history: Arc<[_]> = snap.history.clone().into();
    let slow = FrameOptions {
        note: Some(slow_motion_note()),
        sample_colour: Some(crate::render::style::PATHS[0]),
        ..with_legend()
    };
    assert_clear("slow motion", &snap, &slow, 3);
    let reaching = FrameOptions {
        reach: Some(ReachRequest {
            target: vec![0.1, 0.45],
            refine: true,
        }),
        ..with_legend()
    };
    assert_clear("reach", &snap, &reaching, 3);
    let curves = FrameOptions {
        ghost_curve: Some(GhostCurve {
            label: "before the reset".into(),
            history: Arc::clone(&history),
            steps,
        }),
        compared_curve: Some(ComparedCurve {
            this: "this learner".into(),
            other: "compared: motor babbling".into(),
            history,
            steps,
            this_is_compared: false,
        }),
        curve_marks: (1..6)
            .map(|k| CurveMark {
                epoch: 4 * k,
                text: format!("variations {} → {}", 10 * k, 10 * k + 10),
            })
            .collect(),
        ..with_legend()
    };
    assert_clear("ghost, compared and marks", &snap, &curves, 3);
    let humanoid = snapshot("fig10-humanoid", &[], 30);
    assert_clear("humanoid in slow motion", &humanoid, &slow, 3);
}

#[test]
fn the_check_sees_a_key_drawn_over_the_data() {
    let data = Rect::from_min_size(Pos2::ZERO, vec2(100.0, 100.0));
    let inside = FrameLayout {
        keys: vec![Rect::from_min_size(Pos2::new(10.0, 10.0), vec2(40.0, 20.0))],
        data: vec![data],
        ..FrameLayout::default()
    };
    assert_eq!(overlaps(&inside).len(), 1);
    let beside = FrameLayout {
        keys: vec![Rect::from_min_size(Pos2::new(100.0, 0.0), vec2(40.0, 20.0))],
        data: vec![data],
        ..FrameLayout::default()
    };
    assert!(overlaps(&beside).is_empty(), "touching is not covering");
}

#[test]
fn no_key_covers_the_data_in_compare_mode() {
    for preset in ["fig7-height", "fig10-humanoid"] {
        let first = snapshot(preset, &[], 30);
        let second = snapshot(preset, &["strategy=motor"], 30);
        for size in SIZES {
            for view in VIEWS {
                let layout = painted_pair(size, &first, &with_legend(), view, Some(&second));
                assert!(
                    !layout.keys.is_empty() && !layout.data.is_empty(),
                    "{preset} compared at {size:?}, {view:?}: {} keys, {} data boxes",
                    layout.keys.len(),
                    layout.data.len()
                );
                let covered = overlaps(&layout);
                assert!(
                    covered.is_empty(),
                    "{preset} compared at {size:?}, {view:?}: keys over data {covered:?}"
                );
            }
        }
    }
}
