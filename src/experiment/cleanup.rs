//! What an interrupted process must remove: the temporary files being written, the files of an
//! output that is not complete yet, and directories made only for this process.
//!
//! Every entry is registered under one lock, in the same critical section that creates or
//! renames the file, so an interrupt (which takes the lock and never gives it back) sees each
//! file either registered or not yet made.

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};
use std::sync::{Mutex, MutexGuard};

struct Unfinished {
    /// `.babble-*.tmp` files not yet renamed into place.
    temps: BTreeSet<PathBuf>,
    /// Files of an output whose last file is not written yet (see `output_dir::OutputGroup`).
    partial: BTreeSet<PathBuf>,
    /// Directories this process made: removed if nothing else is left in them.
    made_dirs: Vec<PathBuf>,
    /// Private directories removed with whatever they hold (the runtime directory).
    private_dirs: Vec<PathBuf>,
    /// Files that say which of their directory's files babble wrote: removed when nothing
    /// else is left beside them.
    bookkeeping: BTreeSet<PathBuf>,
}

static UNFINISHED: Mutex<Unfinished> = Mutex::new(Unfinished {
    temps: BTreeSet::new(),
    partial: BTreeSet::new(),
    made_dirs: Vec::new(),
    private_dirs: Vec::new(),
    bookkeeping: BTreeSet::new(),
});

fn lock() -> MutexGuard<'static, Unfinished> {
    // A panic elsewhere while holding it leaves the sets as they were: still usable.
    UNFINISHED
        .lock()
        .unwrap_or_else(|poisoned| poisoned.into_inner())
}

/// Runs `create`, which makes the temporary file `temp`, and registers it in one step.
pub(crate) fn create_temp<T>(
    temp: &Path,
    create: impl FnOnce() -> std::io::Result<T>,
) -> std::io::Result<T> {
    let mut unfinished = lock();
    let made = create()?;
    unfinished.temps.insert(temp.to_path_buf());
    Ok(made)
}

/// Renames `temp` to `path` and forgets `temp`, in one step. On failure `temp` is removed.
pub(crate) fn rename_temp(temp: &Path, path: &Path) -> std::io::Result<()> {
    let mut unfinished = lock();
    let renamed = std::fs::rename(temp, path);
    if renamed.is_err() {
        let _ = std::fs::remove_file(temp);
    }
    unfinished.temps.remove(temp);
    renamed
}

/// Removes `temp` after a failed write and forgets it.
pub(crate) fn discard_temp(temp: &Path) {
    let mut unfinished = lock();
    let _ = std::fs::remove_file(temp);
    unfinished.temps.remove(temp);
}

/// `path` belongs to an output that is not complete yet: removed on an interrupt.
pub(crate) fn add_partial(path: &Path) {
    lock().partial.insert(path.to_path_buf());
}

/// The output `paths` belong to is complete (or they were removed): keep them.
pub(crate) fn forget_partial(paths: &[PathBuf]) {
    let mut unfinished = lock();
    for path in paths {
        unfinished.partial.remove(path);
    }
}

/// `dir` was made by this process: removed on an interrupt if nothing is left in it.
pub(crate) fn add_made_dir(dir: &Path) {
    lock().made_dirs.push(dir.to_path_buf());
}

/// `path` lists what babble wrote beside it: removed on an interrupt if nothing else is left
/// in its directory.
pub(crate) fn add_bookkeeping(path: &Path) {
    lock().bookkeeping.insert(path.to_path_buf());
}

/// `dir` is this process's alone: removed with its contents on an interrupt.
pub fn add_private_dir(dir: &Path) {
    lock().private_dirs.push(dir.to_path_buf());
}

/// Removes everything registered, then keeps the lock for good, so no thread can start a new
/// file before the process ends. Call only when the process is about to end (on a signal).
pub fn remove_unfinished() {
    let unfinished = lock();
    for path in unfinished.temps.iter().chain(&unfinished.partial) {
        let _ = std::fs::remove_file(path);
    }
    for path in &unfinished.bookkeeping {
        let alone = path
            .parent()
            .and_then(|dir| std::fs::read_dir(dir).ok())
            .is_some_and(|entries| {
                entries
                    .filter_map(|e| e.ok())
                    .all(|e| Some(e.file_name().as_os_str()) == path.file_name())
            });
        if alone {
            let _ = std::fs::remove_file(path);
        }
    }
    // Innermost first; `remove_dir` leaves a directory that still holds anything.
    for dir in unfinished.made_dirs.iter().rev() {
        let _ = std::fs::remove_dir(dir);
    }
    for dir in &unfinished.private_dirs {
        let _ = std::fs::remove_dir_all(dir);
    }
    std::mem::forget(unfinished);
}
