//! The window's screenshots: egui captures the frame after the one that asks, and the next
//! frame saves it as a PNG.

use std::path::PathBuf;
use std::sync::{Arc, Mutex};

use crate::experiment::output::write_atomic;
use crate::render::encoder::encode_png;

#[derive(Default)]
pub struct Screenshots {
    /// Where the next screenshot goes, and whether to quit after saving it.
    pending: Option<(PathBuf, bool)>,
    /// Filled by egui's screenshot callback after the frame is presented.
    slot: Arc<Mutex<Option<Arc<egui::ColorImage>>>>,
}

/// A screenshot saved, or why not.
pub struct SavedShot {
    pub path: PathBuf,
    /// The window quits once it is saved.
    pub quit: bool,
    pub saved: Result<(), String>,
}

impl SavedShot {
    /// What the panel says about it.
    pub fn message(&self) -> String {
        match &self.saved {
            Ok(()) => format!("saved {}", self.path.display()),
            Err(e) => e.clone(),
        }
    }
}

impl Screenshots {
    /// Asks egui for the next frame's pixels, to save at `path`.
    pub fn request(&mut self, ctx: &egui::Context, path: PathBuf, quit: bool) {
        self.pending = Some((path, quit));
        let slot = Arc::clone(&self.slot);
        let wake = ctx.clone();
        ctx.request_screenshot(move |image| {
            if let Ok(mut s) = slot.lock() {
                *s = Some(image);
            }
            wake.request_repaint();
        });
    }

    /// Saves the screenshot captured since it was asked for, if one was.
    pub fn save_captured(&mut self) -> Option<SavedShot> {
        let image = self.slot.lock().ok().and_then(|mut s| s.take())?;
        let (path, quit) = self.pending.take()?;
        let [w, h] = image.size;
        let rgba: Vec<u8> = image.pixels.iter().flat_map(|c| c.to_array()).collect();
        // Write errors name the path themselves; the others get it here.
        let unsaved = |why: String| format!("could not save {}: {why}", path.display());
        let saved = image::RgbaImage::from_raw(w as u32, h as u32, rgba)
            .ok_or_else(|| unsaved("bad screenshot size".to_string()))
            .and_then(|img| encode_png(&img).map_err(|e| unsaved(e.to_string())))
            .and_then(|bytes| write_atomic(&path, &bytes).map_err(|e| e.to_string()));
        Some(SavedShot { path, quit, saved })
    }
}
