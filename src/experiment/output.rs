//! Writing results: every file goes to a temporary name in its directory first and is renamed
//! into place once complete, so a reader never sees half a file.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};

use serde::Serialize;

use super::cleanup;
use super::csv_text::CsvText;
use super::trial::TrialResult;

/// Writes `contents` to `path` atomically (temp file in the same directory + rename). Errors
/// name `path`, never the temporary file.
///
/// Only a regular file or a new path is replaced: renaming over a device, FIFO, socket or
/// directory would swap it for a regular file, and renaming over a symbolic link replaces the
/// link rather than writing where it points, so those are refused (name the link's target
/// instead).
pub fn write_atomic(path: &Path, contents: &[u8]) -> std::io::Result<()> {
    check_writable_target(path)?;
    let named = |e| naming(path, e);
    let dir = path
        .parent()
        .filter(|p| !p.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    let (temp, mut file) = create_temp_in(dir).map_err(named)?;
    let written = file
        .write_all(contents)
        .and_then(|()| file.sync_all())
        .inspect_err(|_| cleanup::discard_temp(&temp));
    // Held, and so locked, through the rename where an open file can be renamed: a command
    // claiming the directory meanwhile never takes it for abandoned.
    #[cfg(not(unix))]
    drop(file);
    written.map_err(named)?;
    let renamed = cleanup::rename_temp(&temp, path).map_err(named);
    #[cfg(unix)]
    drop(file);
    renamed
}

/// A file written in pieces (a GIF, frame by frame) under a temporary name in its directory,
/// and renamed into place by `commit`. Dropped uncommitted (an error, or the work refused
/// half-way), the temporary file is removed: a reader never sees half a file.
pub struct PendingFile {
    path: PathBuf,
    temp: PathBuf,
    file: Option<std::io::BufWriter<std::fs::File>>,
}

impl PendingFile {
    pub fn create(path: &Path) -> std::io::Result<Self> {
        check_writable_target(path)?;
        let dir = path
            .parent()
            .filter(|p| !p.as_os_str().is_empty())
            .unwrap_or(Path::new("."));
        let (temp, file) = create_temp_in(dir).map_err(|e| naming(path, e))?;
        Ok(Self {
            path: path.to_path_buf(),
            temp,
            file: Some(std::io::BufWriter::new(file)),
        })
    }

    /// Where the pieces go.
    pub fn writer(&mut self) -> &mut impl Write {
        self.file
            .as_mut()
            .expect("a pending file is writable until committed")
    }

    /// Flushes the file to disk and renames it into place.
    pub fn commit(mut self) -> std::io::Result<()> {
        let Some(writer) = self.file.take() else {
            return Ok(());
        };
        let named = |e| naming(&self.path, e);
        let file = match writer.into_inner() {
            Ok(file) => file,
            Err(e) => {
                cleanup::discard_temp(&self.temp);
                return Err(named(e.into_error()));
            }
        };
        if let Err(e) = file.sync_all() {
            cleanup::discard_temp(&self.temp);
            return Err(named(e));
        }
        // Locked through the rename, as in `write_atomic`.
        #[cfg(not(unix))]
        drop(file);
        let renamed = cleanup::rename_temp(&self.temp, &self.path).map_err(named);
        #[cfg(unix)]
        drop(file);
        renamed
    }
}

impl Drop for PendingFile {
    fn drop(&mut self) {
        if self.file.take().is_some() {
            cleanup::discard_temp(&self.temp);
        }
    }
}

/// The prefix and suffix of every temporary file babble writes (see `is_temp_file`).
const TEMP_PREFIX: &str = ".babble-";
const TEMP_SUFFIX: &str = ".tmp";

/// Whether `name` is one of babble's temporary files, which only a process that was killed
/// before it could clean up leaves behind.
pub fn is_temp_file(name: &str) -> bool {
    name.starts_with(TEMP_PREFIX) && name.ends_with(TEMP_SUFFIX)
}

/// A new temporary file in `dir`, registered for removal on an interrupt. Named by process and
/// a counter rather than at random, so it can be registered before it exists. It is locked
/// while its handle lives, so a command claiming `dir` can tell it from one a killed process
/// left (see [`is_abandoned_temp`]).
pub(crate) fn create_temp_in(dir: &Path) -> std::io::Result<(PathBuf, std::fs::File)> {
    static NEXT: AtomicU64 = AtomicU64::new(0);
    loop {
        let n = NEXT.fetch_add(1, Ordering::Relaxed);
        let temp = dir.join(format!(
            "{TEMP_PREFIX}{}-{n}{TEMP_SUFFIX}",
            std::process::id()
        ));
        let mut options = std::fs::OpenOptions::new();
        options.write(true).create_new(true);
        // Results are ordinary files others may read.
        #[cfg(unix)]
        {
            use std::os::unix::fs::OpenOptionsExt;
            options.mode(0o644);
        }
        match cleanup::create_temp(&temp, || options.open(&temp)) {
            Ok(file) => {
                // A new file: no one else can hold its lock yet.
                let _ = file.try_lock();
                return Ok((temp, file));
            }
            // Left by a killed process that had the same id: take the next name.
            Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => continue,
            Err(e) => return Err(e),
        }
    }
}

/// Whether the temporary file at `path` was left by a process that no longer writes it: its
/// writer holds its lock for as long as it writes.
pub(crate) fn is_abandoned_temp(path: &Path) -> bool {
    match std::fs::File::open(path) {
        Ok(file) => file.try_lock().is_ok(),
        Err(_) => false,
    }
}

/// An error naming `path` if `write_atomic` would refuse it: for checking an output path before
/// the work that fills it.
pub fn check_writable_target(path: &Path) -> std::io::Result<()> {
    refuse_special(path).map_err(|e| naming(path, e))
}

/// `e` as "cannot write PATH: e", the form every write error takes.
fn naming(path: &Path, e: std::io::Error) -> std::io::Error {
    std::io::Error::new(e.kind(), format!("cannot write {}: {e}", path.display()))
}

/// An error if something other than a regular file is at `path`.
fn refuse_special(path: &Path) -> std::io::Result<()> {
    let Ok(metadata) = std::fs::symlink_metadata(path) else {
        return Ok(());
    };
    let kind = metadata.file_type();
    if kind.is_file() {
        return Ok(());
    }
    let what = if kind.is_symlink() {
        "a symbolic link (babble does not replace links; give the path it points to)"
    } else if kind.is_dir() {
        "a directory"
    } else {
        "not a regular file (a device, FIFO or socket), which babble does not replace"
    };
    Err(std::io::Error::new(
        std::io::ErrorKind::InvalidInput,
        format!("it is {what}"),
    ))
}

/// `trial,epoch,samples,error_mean_m,error_rms_m`, one row per evaluation; `samples` puts
/// batch and online learning on one axis (online, `epoch` counts samples too).
pub fn curves_csv(trials: &[TrialResult]) -> String {
    let mut csv = CsvText::new(&["trial", "epoch", "samples", "error_mean_m", "error_rms_m"]);
    for t in trials {
        for p in &t.curve {
            csv.row([
                t.trial.to_string(),
                p.epoch.to_string(),
                p.samples.to_string(),
                p.error.mean_m.to_string(),
                p.error.rms_m.to_string(),
            ]);
        }
    }
    csv.finish()
}

#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Spread {
    pub min: f64,
    pub mean: f64,
    pub max: f64,
}

impl Spread {
    /// None for an empty list.
    pub fn of(values: &[f64]) -> Option<Self> {
        if values.is_empty() {
            return None;
        }
        let min = values.iter().copied().fold(f64::INFINITY, f64::min);
        let max = values.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        let mean = values.iter().sum::<f64>() / values.len() as f64;
        Some(Self { min, mean, max })
    }
}

/// `final error min 0.84 / mean 0.86 / max 0.87 cm`, or that no trial finished: how final
/// errors are printed on the terminal.
pub fn final_error_line(spread_m: Option<Spread>) -> String {
    match spread_m {
        Some(s) => format!(
            "final error min {:.2} / mean {:.2} / max {:.2} cm",
            100.0 * s.min,
            100.0 * s.mean,
            100.0 * s.max
        ),
        None => "no trial finished".to_string(),
    }
}

#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Summary {
    pub trials: usize,
    /// Epochs per trial; online, samples per trial.
    pub epochs: u64,
    /// Samples per trial, for online learning (its `epochs` count samples too).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub samples: Option<u64>,
    /// Online, why each trial ended, in trial order.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub stop_reasons: Option<Vec<String>>,
    pub diverged: usize,
    /// Over the trials that did not diverge; null when all did.
    pub final_error_m: Option<Spread>,
    pub wall_secs: f64,
    /// Epochs of all trials together per second of wall time.
    pub epochs_per_sec: f64,
    /// For a tree robot, the share of X*'s targets it reaches from home (`babble robot task`
    /// says how that is judged): an error over targets it cannot reach is not all learning's.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub reachable_share: Option<f64>,
}

impl Summary {
    pub fn new(trials: &[TrialResult], epochs: u64, wall_secs: f64) -> Self {
        let finals: Vec<f64> = trials
            .iter()
            .filter_map(|t| t.final_error())
            .map(|e| e.mean_m)
            .collect();
        let epochs_run: u64 = trials
            .iter()
            .map(|t| t.curve.last().map_or(0, |p| p.epoch))
            .sum();
        Self {
            trials: trials.len(),
            epochs,
            samples: None,
            stop_reasons: None,
            diverged: trials.iter().filter(|t| t.diverged_at.is_some()).count(),
            final_error_m: Spread::of(&finals),
            wall_secs,
            epochs_per_sec: if wall_secs > 0.0 {
                epochs_run as f64 / wall_secs
            } else {
                0.0
            },
            reachable_share: None,
        }
    }

    /// For online learning, whose trials are `samples` long and ended for `stop_reasons`.
    pub fn online(mut self, samples: u64, stop_reasons: Vec<String>) -> Self {
        self.samples = Some(samples);
        self.stop_reasons = Some(stop_reasons);
        self
    }

    /// With the share of X* the robot reaches from home.
    pub fn with_reachable_share(mut self, share: Option<f64>) -> Self {
        self.reachable_share = share;
        self
    }

    /// One line for the terminal.
    pub fn line(&self) -> String {
        let errors = final_error_line(self.final_error_m);
        let reach = match self.reachable_share {
            Some(share) if share < 1.0 => format!(" ({:.0} % of X* reachable)", 100.0 * share),
            _ => String::new(),
        };
        let unit = match self.samples {
            Some(_) => "samples",
            None => "epochs",
        };
        format!(
            "{} trials × {} {unit}: {errors}{reach}; {} diverged; {:.1} s ({:.0} {unit}/s)",
            self.trials, self.epochs, self.diverged, self.wall_secs, self.epochs_per_sec
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[cfg(unix)]
    #[test]
    fn refuses_links_devices_and_directories_and_names_the_target() {
        let dir = tempfile::tempdir().expect("tempdir");
        let target = dir.path().join("real.txt");
        std::fs::write(&target, "kept").expect("write");
        let link = dir.path().join("link.txt");
        std::os::unix::fs::symlink(&target, &link).expect("symlink");
        let e = write_atomic(&link, b"new").expect_err("a link");
        assert!(
            e.to_string().contains("link.txt") && e.to_string().contains("symbolic link"),
            "{e}"
        );
        assert!(
            std::fs::symlink_metadata(&link)
                .expect("link")
                .file_type()
                .is_symlink()
        );
        assert_eq!(std::fs::read_to_string(&target).expect("read"), "kept");
        let e = write_atomic(dir.path(), b"new").expect_err("a directory");
        assert!(e.to_string().contains("a directory"), "{e}");
        let e = check_writable_target(Path::new("/dev/null")).expect_err("a device");
        assert!(
            e.to_string().contains("/dev/null") && e.to_string().contains("not a regular file"),
            "{e}"
        );
        write_atomic(&target, b"replaced").expect("a regular file is replaced");
        assert_eq!(std::fs::read_to_string(&target).expect("read"), "replaced");
        assert_eq!(
            std::fs::read_dir(dir.path()).expect("ls").count(),
            2,
            "no temp file left"
        );
    }

    #[test]
    fn atomic_write_leaves_only_the_file() {
        let dir = tempfile::tempdir().expect("tempdir");
        let path = dir.path().join("out.txt");
        write_atomic(&path, b"hello").expect("write");
        write_atomic(&path, b"again").expect("overwrite");
        assert_eq!(std::fs::read_to_string(&path).expect("read"), "again");
        let names: Vec<_> = std::fs::read_dir(dir.path())
            .expect("ls")
            .map(|e| e.expect("entry").file_name())
            .collect();
        assert_eq!(names, vec![std::ffi::OsString::from("out.txt")]);
    }

    #[test]
    fn spread_of_values() {
        assert_eq!(Spread::of(&[]), None);
        assert_eq!(
            Spread::of(&[1.0, 3.0, 2.0]),
            Some(Spread {
                min: 1.0,
                mean: 2.0,
                max: 3.0
            })
        );
    }
}
