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
    workers: Vec<JoinHandle<()>>,
    /// The first error any worker met (it names the file); the others stop at their next frame.
    failure: Arc<Mutex<Option<String>>>,
}

impl PngWriter {
    /// `workers` threads; at most `queue` frames wait to be encoded before `write` blocks.
    pub fn new(workers: usize, queue: usize) -> Self {
        let (sender, receiver) = sync_channel::<(PathBuf, RgbaImage)>(queue);
        let receiver = Arc::new(Mutex::new(receiver));
        let failure = Arc::new(Mutex::new(None));
        let workers = (0..workers.max(1)).map(|_| {
            let (receiver, failure) = (Arc::clone(&receiver), Arc::clone(&failure));
            std::thread::spawn(move || work(&receiver, &failure))
        });
        Self {
            sender: Some(sender),
            workers: workers.collect(),
            failure,
        }
    }

    /// Queues `image` for `path`. Fails once a frame could not be written, with that error.
    pub fn write(&self, path: PathBuf, image: RgbaImage) -> Result<(), String> {
        if let Some(e) = self.failure() {
            return Err(e);
        }
        match &self.sender {
            Some(s) => s.send((path, image)).map_err(|_| self.stopped()),
            None => Err(self.stopped()),
        }
    }

    /// Waits for every queued frame; the first error, if any.
    pub fn finish(mut self) -> Result<(), String> {
        self.sender = None;
        let mut panicked = false;
        for worker in self.workers.drain(..) {
            panicked |= worker.join().is_err();
        }
        match self.failure() {
            Some(e) => Err(e),
            None if panicked => Err("a PNG writer panicked".to_string()),
            None => Ok(()),
        }
    }

    fn failure(&self) -> Option<String> {
        self.failure.lock().ok().and_then(|f| f.clone())
    }

    fn stopped(&self) -> String {
        self.failure()
            .unwrap_or_else(|| "the PNG writers stopped unexpectedly".to_string())
    }
}

fn work(receiver: &Mutex<Receiver<(PathBuf, RgbaImage)>>, failure: &Mutex<Option<String>>) {
    let failed = || failure.lock().map_or(true, |f| f.is_some());
    loop {
        let next = match receiver.lock() {
            Ok(r) => r.recv(),
            Err(_) => return,
        };
        let Ok((path, image)) = next else {
            return;
        };
        if failed() {
            // Drain the queue without writing, so `write` never blocks on a full channel.
            continue;
        }
        let written = encode_png(&image)
            .map_err(|e| format!("encoding {}: {e}", path.display()))
            .and_then(|bytes| write_atomic(&path, &bytes).map_err(|e| e.to_string()));
        if let Err(e) = written
            && let Ok(mut f) = failure.lock()
            && f.is_none()
        {
            *f = Some(e);
        }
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_failed_frame_is_reported_with_its_path_and_cause() {
        let dir = tempfile::tempdir().expect("tempdir");
        let writer = PngWriter::new(2, 2);
        let image = RgbaImage::new(4, 4);
        writer
            .write(dir.path().join("frame_000000.png"), image.clone())
            .expect("first frame");
        // A directory where the frame should go: refused, and the error says so.
        let blocked = dir.path().join("frame_000001.png");
        std::fs::create_dir(&blocked).expect("mkdir");
        writer.write(blocked, image.clone()).expect("queued");
        let e = writer.finish().expect_err("the second frame fails");
        assert!(
            e.contains("frame_000001.png") && e.contains("a directory"),
            "{e}"
        );
        assert!(dir.path().join("frame_000000.png").is_file());
    }
}
