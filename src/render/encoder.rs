//! PNG encoding on worker threads, so the next frame renders while the last one is written.
//! Every file is written atomically: an interrupted run leaves only whole frames.

use std::path::PathBuf;
use std::sync::mpsc::{Receiver, SyncSender, sync_channel};
use std::sync::{Arc, Mutex};
use std::thread::JoinHandle;

use image::RgbaImage;

use crate::experiment::output::write_atomic;

pub struct PngWriter {
    sender: Option<SyncSender<(PathBuf, RgbaImage)>>,
    workers: Vec<JoinHandle<Result<(), String>>>,
}

impl PngWriter {
    /// `workers` threads; at most `queue` frames wait to be encoded before `write` blocks.
    pub fn new(workers: usize, queue: usize) -> Self {
        let (sender, receiver) = sync_channel::<(PathBuf, RgbaImage)>(queue);
        let receiver = Arc::new(Mutex::new(receiver));
        let workers = (0..workers.max(1)).map(|_| {
            let receiver = Arc::clone(&receiver);
            std::thread::spawn(move || work(&receiver))
        });
        Self {
            sender: Some(sender),
            workers: workers.collect(),
        }
    }

    /// Queues `image` for `path`. Fails only if every worker has stopped on an error.
    pub fn write(&self, path: PathBuf, image: RgbaImage) -> Result<(), String> {
        match &self.sender {
            Some(s) => s
                .send((path, image))
                .map_err(|_| "the PNG writers stopped".to_string()),
            None => Err("the PNG writers stopped".to_string()),
        }
    }

    /// Waits for every queued frame; the first error, if any.
    pub fn finish(mut self) -> Result<(), String> {
        self.sender = None;
        let mut first = Ok(());
        for worker in self.workers.drain(..) {
            let result = worker
                .join()
                .unwrap_or_else(|_| Err("a PNG writer panicked".to_string()));
            if first.is_ok() {
                first = result;
            }
        }
        first
    }
}

fn work(receiver: &Mutex<Receiver<(PathBuf, RgbaImage)>>) -> Result<(), String> {
    loop {
        let next = match receiver.lock() {
            Ok(r) => r.recv(),
            Err(_) => return Err("a PNG writer panicked".to_string()),
        };
        let Ok((path, image)) = next else {
            return Ok(());
        };
        let bytes = encode_png(&image).map_err(|e| format!("encoding {}: {e}", path.display()))?;
        write_atomic(&path, &bytes).map_err(|e| e.to_string())?;
    }
}

pub fn encode_png(image: &RgbaImage) -> Result<Vec<u8>, image::ImageError> {
    let mut bytes = Vec::new();
    image.write_to(
        &mut std::io::Cursor::new(&mut bytes),
        image::ImageFormat::Png,
    )?;
    Ok(bytes)
}
