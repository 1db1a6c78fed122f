//! A view's key: what its marks mean, then what the view says about the moment (slow motion's
//! step, what it left out), in a strip between the view's title and its plot. The view lays out
//! its plot below the strip, so the key never covers the data, in any layout or size.

use egui::{Painter, Pos2, Rect, pos2, vec2};

use super::legend::{self, Entry};
use crate::render::style;

/// The strip starts under the view's title.
const TITLE_ROOM_PT: f32 = 26.0;
/// Room between the strip and what the view lays out under it.
const GAP_BELOW_PT: f32 = 4.0;
const SIDE_PT: f32 = 10.0;
pub const FONT_PT: f32 = 12.0;
const SWATCH_PT: f32 = 22.0;
const SWATCH_GAP_PT: f32 = 5.0;
/// Between two entries on one row.
const ENTRY_GAP_PT: f32 = 16.0;
const ROW_GAP_PT: f32 = 3.0;
/// The key takes at most this share of its view's height; entries past it are left out, last
/// first (views list their entries most important first), then captions.
const MAX_SHARE: f32 = 0.3;

/// What a view's key strip holds.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Key {
    /// What the marks mean, most important first.
    pub entries: Vec<Entry>,
    /// Lines about the moment shown, under the entries.
    pub captions: Vec<String>,
    /// Height the view needs under the strip (its axes and a readable plot): the strip gives
    /// way to it, leaving out entries and then captions.
    pub room_below_pt: f32,
}

/// Where a key went.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Placed {
    /// The area under the strip left for the view's plot (all of `rect` under an empty key).
    pub body: Rect,
    /// The strip, when anything was drawn in it.
    pub strip: Option<Rect>,
}

/// One laid-out item: its galley, and where it goes relative to the strip's top left.
struct Item {
    galley: std::sync::Arc<egui::Galley>,
    swatch: Option<legend::Swatch>,
    at: egui::Vec2,
}

/// Paints `key` in a strip under the title of the view filling `rect`, and says what room it
/// left for the plot.
pub fn paint(fg: &Painter, rect: Rect, key: &Key) -> Placed {
    let width = (rect.width() - 2.0 * SIDE_PT).max(40.0);
    let budget = (MAX_SHARE * rect.height())
        .min(rect.height() - TITLE_ROOM_PT - GAP_BELOW_PT - key.room_below_pt);
    let (mut entries, mut captions) = (key.entries.len(), key.captions.len());
    let (items, height) = loop {
        let (items, height) = lay_out(fg, key, entries, captions, width);
        if height <= budget || entries + captions == 0 {
            break (items, height);
        }
        match entries > 0 {
            true => entries -= 1,
            false => captions -= 1,
        }
    };
    if items.is_empty() {
        return Placed {
            body: rect,
            strip: None,
        };
    }
    let origin = rect.left_top() + vec2(SIDE_PT, TITLE_ROOM_PT);
    for item in items {
        let top_left: Pos2 = origin + item.at;
        let text_at = match item.swatch {
            Some(swatch) => {
                let row = item.galley.rows.first().map_or(FONT_PT, |r| r.height());
                let cell = Rect::from_min_size(top_left, vec2(SWATCH_PT, row));
                legend::paint_swatch(fg, cell, swatch);
                top_left + vec2(SWATCH_PT + SWATCH_GAP_PT, 0.0)
            }
            None => top_left,
        };
        fg.galley(text_at, item.galley, style::TEXT);
    }
    let strip = Rect::from_min_size(origin, vec2(width, height));
    Placed {
        body: Rect::from_min_max(
            pos2(rect.left(), strip.bottom() + GAP_BELOW_PT - TITLE_ROOM_PT),
            rect.max,
        ),
        strip: Some(strip),
    }
}

/// The first `entries` entries in rows, then the first `captions` captions, wrapped to `width`;
/// and the height they take.
fn lay_out(
    fg: &Painter,
    key: &Key,
    entries: usize,
    captions: usize,
    width: f32,
) -> (Vec<Item>, f32) {
    let font = style::font(FONT_PT);
    let mut items = Vec::new();
    let (mut x, mut y, mut row_height) = (0.0f32, 0.0f32, 0.0f32);
    let text_room = (width - SWATCH_PT - SWATCH_GAP_PT).max(20.0);
    for entry in &key.entries[..entries] {
        let galley = fg.layout(entry.text.clone(), font.clone(), style::TEXT, text_room);
        let size = galley.size() + vec2(SWATCH_PT + SWATCH_GAP_PT, 0.0);
        if x > 0.0 && x + size.x > width {
            (x, y, row_height) = (0.0, y + row_height + ROW_GAP_PT, 0.0);
        }
        items.push(Item {
            galley,
            swatch: Some(entry.swatch),
            at: vec2(x, y),
        });
        x += size.x + ENTRY_GAP_PT;
        row_height = row_height.max(size.y);
    }
    if row_height > 0.0 {
        y += row_height + ROW_GAP_PT;
    }
    for caption in &key.captions[..captions] {
        let galley = fg.layout(caption.clone(), font.clone(), style::TEXT, width);
        let h = galley.size().y;
        items.push(Item {
            galley,
            swatch: None,
            at: vec2(0.0, y),
        });
        y += h + ROW_GAP_PT;
    }
    (items, (y - ROW_GAP_PT).max(0.0))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::render::views::legend::Swatch;

    fn painted(rect: Rect, key: &Key) -> Placed {
        let ctx = egui::Context::default();
        let mut placed = None;
        let mut output = ctx.run_ui(egui::RawInput::default(), |ui| {
            let fg = ui.ctx().layer_painter(egui::LayerId::background());
            placed = Some(paint(&fg, rect, key));
        });
        output.textures_delta.clear();
        placed.expect("painted")
    }

    fn key(entries: usize, captions: usize) -> Key {
        Key {
            entries: (0..entries)
                .map(|k| Entry::new(Swatch::Line(style::CURVE, 2.0), format!("entry {k}")))
                .collect(),
            captions: (0..captions).map(|k| format!("caption {k}")).collect(),
            room_below_pt: 0.0,
        }
    }

    #[test]
    fn the_plot_goes_under_the_strip_and_an_empty_key_takes_no_room() {
        let rect = Rect::from_min_size(pos2(10.0, 20.0), vec2(600.0, 400.0));
        let placed = painted(rect, &key(3, 1));
        let strip = placed.strip.expect("a strip");
        assert!(rect.contains_rect(strip));
        assert!(placed.body.top() + TITLE_ROOM_PT >= strip.bottom());
        assert_eq!(placed.body.max, rect.max);
        let none = painted(rect, &Key::default());
        assert_eq!((none.body, none.strip), (rect, None));
    }

    #[test]
    fn entries_share_rows_and_wrap_onto_more_in_a_narrow_view() {
        let wide = painted(
            Rect::from_min_size(Pos2::ZERO, vec2(900.0, 600.0)),
            &key(4, 0),
        );
        let narrow = painted(
            Rect::from_min_size(Pos2::ZERO, vec2(200.0, 600.0)),
            &key(4, 0),
        );
        let (wide, narrow) = (wide.strip.expect("wide"), narrow.strip.expect("narrow"));
        assert!(wide.height() < 1.5 * FONT_PT + 4.0, "one row: {wide:?}");
        assert!(narrow.height() > 2.5 * FONT_PT, "rows: {narrow:?}");
    }

    #[test]
    fn the_key_gives_way_to_the_room_its_view_needs_below_it() {
        let rect = Rect::from_min_size(Pos2::ZERO, vec2(600.0, 200.0));
        let roomy = painted(rect, &key(3, 1));
        assert!(roomy.strip.is_some());
        let needy = Key {
            room_below_pt: 160.0,
            ..key(3, 1)
        };
        let placed = painted(rect, &needy);
        assert_eq!((placed.body, placed.strip), (rect, None), "no room: no key");
    }

    #[test]
    fn a_key_too_tall_for_its_view_leaves_out_entries_before_captions() {
        let rect = Rect::from_min_size(Pos2::ZERO, vec2(120.0, 120.0));
        let placed = painted(rect, &key(12, 1));
        let strip = placed.strip.expect("the caption stays");
        assert!(strip.height() <= MAX_SHARE * rect.height());
    }
}
