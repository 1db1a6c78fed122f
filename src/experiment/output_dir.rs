//! The one rule for `--out` directories, the same for every command that writes into one:
//!
//! - A new or empty directory is used as it is.
//! - A directory holding an earlier output of the same command is used again: the earlier
//!   output's files are removed when the new ones are written, so no old file survives beside
//!   new ones (`babble figure` keeps the other figures: its directory is a collection).
//! - Anything else (files babble did not write, or another command's output) is refused, unless
//!   `--force`: then babble's files from other commands are removed as well, and files babble did
//!   not write are left alone.
//! - The directory is locked while a command writes into it: a second command is refused.
//! - Temporary files left by a killed babble process are removed.
//! - A file is babble's only if the directory's manifest (`output_manifest`) lists it, as
//!   babble left it; a file it does not list is the user's, whatever its name, and one that
//!   has the name of a file the command writes is never replaced, even with `--force`.
//!
//! An output's files are written as one group, its completing file last; if the group is not
//! finished (an error, an interrupt) the files already written are removed again, so a
//! directory never looks complete when it is not.

use std::fs::File;
use std::path::{Path, PathBuf};
use std::sync::Mutex;

use super::cleanup;
use super::output::{
    check_writable_target, create_temp_in, is_abandoned_temp, is_temp_file, write_atomic,
};
use super::output_files::OutputKind;
use super::output_manifest::{OUTPUT_MANIFEST, OutputManifest};

#[derive(Debug, thiserror::Error)]
pub enum OutputError {
    #[error("cannot write into {}: {} is not a directory", dir.display(), blocker.display())]
    NotADirectory { dir: PathBuf, blocker: PathBuf },
    #[error("cannot write into {}: {source}", dir.display())]
    NotWritable {
        dir: PathBuf,
        source: std::io::Error,
    },
    #[error(
        "cannot write into {}: another babble command is writing there; wait for it to finish \
         or choose another --out",
        dir.display()
    )]
    Busy { dir: PathBuf },
    #[error(
        "cannot write into {}: it holds {file}, {whose}; choose a new or empty directory, or \
         --force to {what}",
        dir.display()
    )]
    Occupied {
        dir: PathBuf,
        file: String,
        whose: String,
        what: &'static str,
    },
    /// A file babble did not write, with the name of one the command writes.
    #[error(
        "cannot write into {}: it holds {file}, which babble did not write and `{command}` \
         would replace; move it away or choose another directory",
        dir.display()
    )]
    Foreign {
        dir: PathBuf,
        file: String,
        command: &'static str,
    },
    /// Something at an output path that babble does not replace; the error names it.
    #[error(transparent)]
    Special(std::io::Error),
}

/// An output directory this process has claimed: checked against the rule, locked, ready.
pub struct OutputDir {
    dir: PathBuf,
    kind: OutputKind,
    /// Held until the process lets go of the directory (an advisory lock on the directory
    /// itself, so nothing is left behind; the system drops it when the process ends).
    _lock: File,
    /// Files to remove before the first new one is written.
    stale: Mutex<Vec<PathBuf>>,
    /// Which files here babble wrote, kept on disk as each changes.
    manifest: Mutex<OutputManifest>,
    /// Directories made for this output, outermost first: removed again if left empty.
    made: Vec<PathBuf>,
}

impl OutputDir {
    /// Claims `dir` for `kind` (creating it if needed), following the rule above. `also` names
    /// other files the command writes there (a report, say), which count as its own.
    pub fn claim(
        dir: &Path,
        kind: OutputKind,
        also: &[String],
        force: bool,
    ) -> Result<Self, OutputError> {
        let made = make_dirs(dir)?;
        let lock = File::open(dir).map_err(|source| OutputError::NotWritable {
            dir: dir.to_path_buf(),
            source,
        })?;
        if let Err(e) = lock.try_lock() {
            remove_empty(&made);
            return Err(match e {
                std::fs::TryLockError::WouldBlock => OutputError::Busy {
                    dir: dir.to_path_buf(),
                },
                std::fs::TryLockError::Error(source) => OutputError::NotWritable {
                    dir: dir.to_path_buf(),
                    source,
                },
            });
        }
        let claimed = Self {
            dir: dir.to_path_buf(),
            kind,
            _lock: lock,
            stale: Mutex::new(Vec::new()),
            manifest: Mutex::new(OutputManifest::default()),
            made,
        };
        let mut manifest = OutputManifest::read(dir);
        manifest.drop_missing(dir);
        *claimed.manifest_mut() = manifest;
        // Removed on an interrupt if it is all that is left, so an output that did not finish
        // leaves no directory behind.
        cleanup::add_bookkeeping(&dir.join(OUTPUT_MANIFEST));
        claimed.probe_writable()?;
        let stale = claimed.survey(also, force)?;
        if let Ok(mut s) = claimed.stale.lock() {
            *s = stale;
        }
        Ok(claimed)
    }

    pub fn path(&self) -> &Path {
        &self.dir
    }

    /// Removes the files of this command's earlier output now (a render, whose frames are
    /// written as it goes), along with the stale files.
    pub fn remove_earlier_output(&self) -> std::io::Result<()> {
        let own = self.earlier_output()?;
        self.begin(&own.iter().map(String::as_str).collect::<Vec<_>>())
            .map(OutputGroup::finish)
    }

    /// The files of this command's earlier output in the directory, by name.
    pub fn earlier_output(&self) -> std::io::Result<Vec<String>> {
        Ok(self.manifest_mut().files_of(&self.dir, self.kind))
    }

    /// Whether `name` is a file of this command's earlier output here.
    pub fn is_earlier_output(&self, name: &str) -> bool {
        self.manifest_mut().owner(&self.dir, name) == Some(self.kind)
    }

    /// Lists `names` as files this command is about to write here, outside a group (a render's
    /// frames, written as they are drawn); [`OutputDir::settle`] stamps them once written.
    pub fn expect(&self, names: &[String]) -> std::io::Result<()> {
        let mut manifest = self.manifest_mut();
        manifest.expect(self.kind, names.iter().map(String::as_str));
        manifest.write(&self.dir)
    }

    /// Stamps every file listed as being written that is there now, and forgets the others.
    pub fn settle(&self) -> std::io::Result<()> {
        let mut manifest = self.manifest_mut();
        manifest.settle_all(&self.dir);
        manifest.write(&self.dir)
    }

    fn manifest_mut(&self) -> std::sync::MutexGuard<'_, OutputManifest> {
        self.manifest
            .lock()
            .unwrap_or_else(|poisoned| poisoned.into_inner())
    }

    /// Starts writing one output: removes the stale files and the files `replaced` (the ones the
    /// group will write), and returns the group. `replaced` must name every file the group
    /// writes, so an interrupt never removes an older file of the same name.
    pub fn begin(&self, replaced: &[&str]) -> std::io::Result<OutputGroup<'_>> {
        let stale = self
            .stale
            .lock()
            .map(|mut s| std::mem::take(&mut *s))
            .unwrap_or_default();
        let mut removed: Vec<String> = Vec::new();
        for path in stale
            .into_iter()
            .chain(replaced.iter().map(|n| self.dir.join(n)))
        {
            check_writable_target(&path)?;
            match std::fs::remove_file(&path) {
                Err(e) if e.kind() != std::io::ErrorKind::NotFound => {
                    return Err(std::io::Error::new(
                        e.kind(),
                        format!("cannot replace {}: {e}", path.display()),
                    ));
                }
                _ => {}
            }
            if let Some(name) = path.file_name() {
                removed.push(name.to_string_lossy().into_owned());
            }
        }
        let mut manifest = self.manifest_mut();
        manifest.forget(removed.iter().map(String::as_str));
        manifest.write(&self.dir)?;
        drop(manifest);
        Ok(OutputGroup {
            out: self,
            written: Vec::new(),
            finished: false,
        })
    }

    /// Every entry's name, lossily as UTF-8.
    fn entries(&self) -> std::io::Result<Vec<String>> {
        let mut names: Vec<String> = std::fs::read_dir(&self.dir)?
            .filter_map(|e| e.ok())
            .map(|e| e.file_name().to_string_lossy().into_owned())
            .collect();
        names.sort();
        Ok(names)
    }

    /// Whether a file can be made here, before any work is done.
    fn probe_writable(&self) -> Result<(), OutputError> {
        let (temp, file) =
            create_temp_in(&self.dir).map_err(|source| OutputError::NotWritable {
                dir: self.dir.clone(),
                source,
            })?;
        drop(file);
        cleanup::discard_temp(&temp);
        Ok(())
    }

    /// Checks what is in the directory against the rule; returns the files to remove before
    /// writing (another command's, with `force`). Removes temporary files of killed processes.
    fn survey(&self, also: &[String], force: bool) -> Result<Vec<PathBuf>, OutputError> {
        let names = self.entries().map_err(|source| OutputError::NotWritable {
            dir: self.dir.clone(),
            source,
        })?;
        let mut stale = Vec::new();
        let manifest = self.manifest_mut();
        for name in names {
            let path = self.dir.join(&name);
            if name == OUTPUT_MANIFEST {
                continue;
            }
            if is_temp_file(&name) {
                // Ours, from a process killed before it could clean up, unless another
                // babble process is writing it now (a GIF given a path in this directory,
                // say), which its lock on the file says.
                if is_abandoned_temp(&path) {
                    let _ = std::fs::remove_file(&path);
                }
                continue;
            }
            let owner = manifest.owner(&self.dir, &name);
            if owner == Some(self.kind) || also.contains(&name) {
                check_writable_target(&path).map_err(OutputError::Special)?;
                continue;
            }
            let refusal = |whose: String, what: &'static str| OutputError::Occupied {
                dir: self.dir.clone(),
                file: name.clone(),
                whose,
                what,
            };
            match owner {
                Some(_) if force => {
                    check_writable_target(&path).map_err(OutputError::Special)?;
                    stale.push(path);
                }
                Some(other) => {
                    return Err(refusal(
                        format!(
                            "an output of `{}`, not `{}`",
                            other.command(),
                            self.kind.command()
                        ),
                        "replace babble's files there",
                    ));
                }
                // A file of the user's that this command would write over.
                None if self.kind.writes(&name) => {
                    check_writable_target(&path).map_err(OutputError::Special)?;
                    return Err(OutputError::Foreign {
                        dir: self.dir.clone(),
                        file: name,
                        command: self.kind.command(),
                    });
                }
                None if force => {}
                None => {
                    return Err(refusal(
                        "which babble did not write".to_string(),
                        "write beside it (babble leaves files it did not write alone)",
                    ));
                }
            }
        }
        Ok(stale)
    }
}

impl Drop for OutputDir {
    fn drop(&mut self) {
        remove_empty(&self.made);
    }
}

/// One output's files, written one after the other. Unless [`finish`](Self::finish)ed, the
/// files written are removed again when the group is dropped, and on an interrupt.
pub struct OutputGroup<'a> {
    out: &'a OutputDir,
    written: Vec<PathBuf>,
    finished: bool,
}

impl OutputGroup<'_> {
    /// Writes `name` atomically into the directory.
    pub fn write(&mut self, name: &str, contents: &[u8]) -> std::io::Result<()> {
        let path = self.out.dir.join(name);
        // Listed as babble's before it exists, so a process killed while writing it leaves
        // it listed.
        {
            let mut manifest = self.out.manifest_mut();
            manifest.expect(self.out.kind, [name]);
            manifest.write(&self.out.dir)?;
        }
        // Registered first: an interrupt between the rename and a later registration would
        // otherwise leave this file behind.
        cleanup::add_partial(&path);
        self.written.push(path.clone());
        write_atomic(&path, contents)
    }

    /// The output is complete: its files stay.
    pub fn finish(mut self) {
        self.finished = true;
        cleanup::forget_partial(&self.written);
        let names = self.names();
        let mut manifest = self.out.manifest_mut();
        manifest.settle(&self.out.dir, names.iter().map(String::as_str));
        // Left unstamped, the files are still listed as babble's.
        let _ = manifest.write(&self.out.dir);
    }

    fn names(&self) -> Vec<String> {
        self.written
            .iter()
            .filter_map(|p| p.file_name())
            .map(|n| n.to_string_lossy().into_owned())
            .collect()
    }
}

impl Drop for OutputGroup<'_> {
    fn drop(&mut self) {
        if !self.finished {
            for path in &self.written {
                let _ = std::fs::remove_file(path);
            }
            cleanup::forget_partial(&self.written);
            let names = self.names();
            let mut manifest = self.out.manifest_mut();
            manifest.forget(names.iter().map(String::as_str));
            let _ = manifest.write(&self.out.dir);
        }
    }
}

/// Makes `dir` and any missing ancestors; returns those it made, outermost first.
fn make_dirs(dir: &Path) -> Result<Vec<PathBuf>, OutputError> {
    let mut missing = Vec::new();
    let mut at = dir;
    loop {
        match std::fs::metadata(at) {
            Ok(m) if m.is_dir() => break,
            Ok(_) => {
                return Err(OutputError::NotADirectory {
                    dir: dir.to_path_buf(),
                    blocker: at.to_path_buf(),
                });
            }
            Err(_) => missing.push(at.to_path_buf()),
        }
        match at.parent().filter(|p| !p.as_os_str().is_empty()) {
            Some(parent) => at = parent,
            None => break,
        }
    }
    missing.reverse();
    for d in &missing {
        if let Err(source) = std::fs::create_dir(d) {
            remove_empty(&missing);
            return Err(OutputError::NotWritable {
                dir: dir.to_path_buf(),
                source,
            });
        }
        cleanup::add_made_dir(d);
    }
    Ok(missing)
}

/// Removes the directories in `made` (outermost first) that are empty, innermost first.
fn remove_empty(made: &[PathBuf]) {
    for d in made.iter().rev() {
        let _ = std::fs::remove_dir(d);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A temporary file another command is writing now survives a claim of its directory; one
    /// whose writer is gone is removed.
    #[test]
    fn a_claim_leaves_a_temporary_file_that_is_being_written() {
        let dir = tempfile::tempdir().expect("tempdir");
        let (temp, file) = create_temp_in(dir.path()).expect("a temporary file");
        let name = temp
            .file_name()
            .expect("a name")
            .to_string_lossy()
            .into_owned();
        drop(OutputDir::claim(dir.path(), OutputKind::Run, &[], false).expect("claims"));
        assert!(temp.exists(), "{name} is being written");
        drop(file);
        drop(OutputDir::claim(dir.path(), OutputKind::Run, &[], false).expect("claims"));
        assert!(!temp.exists(), "{name} was left behind");
    }

    fn names(dir: &Path) -> Vec<String> {
        let mut n: Vec<String> = std::fs::read_dir(dir)
            .expect("ls")
            .map(|e| e.expect("entry").file_name().to_string_lossy().into_owned())
            .collect();
        n.sort();
        n
    }

    #[test]
    fn an_earlier_output_of_the_same_command_is_replaced_whole() {
        let root = tempfile::tempdir().expect("tempdir");
        let dir = root.path().join("a/b");
        let out = OutputDir::claim(&dir, OutputKind::Render, &[], false).expect("new");
        let frames = ["frame_000000.png", "frame_000100.png", "final.png"].map(String::from);
        out.expect(&frames).expect("listed");
        for name in &frames {
            std::fs::write(dir.join(name), "old").expect("write");
        }
        out.settle().expect("stamped");
        drop(out);
        std::fs::write(dir.join(".babble-9-9.tmp"), "left by a killed run").expect("write");
        let out = OutputDir::claim(&dir, OutputKind::Render, &[], false).expect("same command");
        assert!(!dir.join(".babble-9-9.tmp").exists(), "stale temp removed");
        out.remove_earlier_output().expect("remove");
        assert!(names(&dir).is_empty(), "{:?}", names(&dir));
    }

    #[test]
    fn other_files_are_refused_unless_forced() {
        let root = tempfile::tempdir().expect("tempdir");
        let dir = root.path();
        let run = OutputDir::claim(dir, OutputKind::Run, &[], false).expect("a run");
        let mut group = run.begin(&["curves.csv"]).expect("begin");
        group.write("curves.csv", b"a run's").expect("write");
        group.finish();
        drop(run);
        let e = OutputDir::claim(dir, OutputKind::Sweep, &[], false)
            .err()
            .expect("a run's output");
        assert!(e.to_string().contains("curves.csv") && e.to_string().contains("babble run"));
        std::fs::write(dir.join("notes.txt"), "mine").expect("write");
        let out = OutputDir::claim(dir, OutputKind::Sweep, &[], true).expect("forced");
        let mut group = out.begin(&["sweep.csv"]).expect("begin");
        group.write("sweep.csv", b"new").expect("write");
        group.finish();
        assert_eq!(
            names(dir),
            [OUTPUT_MANIFEST, "notes.txt", "sweep.csv"],
            "the run's file is gone"
        );
        drop(out);
        let e = OutputDir::claim(dir, OutputKind::Sweep, &[], false)
            .err()
            .expect("a foreign file");
        assert!(e.to_string().contains("notes.txt") && e.to_string().contains("did not write"));
    }

    #[test]
    fn a_file_is_babble_s_by_the_manifest_not_by_its_name() {
        let root = tempfile::tempdir().expect("tempdir");
        let dir = root.path();
        // The user's own config.toml: a run would write over it, so not even --force does.
        std::fs::write(dir.join("config.toml"), "my notes").expect("write");
        for force in [false, true] {
            let e = OutputDir::claim(dir, OutputKind::Run, &[], force)
                .err()
                .expect("refused");
            assert!(matches!(e, OutputError::Foreign { .. }), "{e}");
            assert!(e.to_string().contains("config.toml"), "{e}");
        }
        std::fs::remove_file(dir.join("config.toml")).expect("remove");
        // The user's own final.png beside a run's output: --force for a sweep removes the
        // run's files and leaves the user's.
        std::fs::write(dir.join("final.png"), "my picture").expect("write");
        let run = OutputDir::claim(dir, OutputKind::Run, &[], true).expect("beside it");
        let mut group = run.begin(&["curves.csv"]).expect("begin");
        group.write("curves.csv", b"a run's").expect("write");
        group.finish();
        drop(run);
        let sweep = OutputDir::claim(dir, OutputKind::Sweep, &[], true).expect("forced");
        sweep.begin(&[]).expect("begin").finish();
        drop(sweep);
        assert_eq!(names(dir), ["final.png"], "the user's file stays");
        // A babble file changed by the user is the user's.
        let run = OutputDir::claim(dir, OutputKind::Run, &[], true).expect("beside it");
        let mut group = run.begin(&["curves.csv"]).expect("begin");
        group.write("curves.csv", b"a run's").expect("write");
        group.finish();
        drop(run);
        std::fs::write(dir.join("curves.csv"), "edited by hand, longer").expect("write");
        let e = OutputDir::claim(dir, OutputKind::Run, &[], true)
            .err()
            .expect("now the user's");
        assert!(matches!(e, OutputError::Foreign { .. }), "{e}");
    }

    #[test]
    fn a_second_claim_is_refused_while_the_first_holds_the_lock() {
        let root = tempfile::tempdir().expect("tempdir");
        let first = OutputDir::claim(root.path(), OutputKind::Run, &[], false).expect("first");
        let e = OutputDir::claim(root.path(), OutputKind::Run, &[], false)
            .err()
            .expect("second");
        assert!(matches!(e, OutputError::Busy { .. }), "{e}");
        drop(first);
        OutputDir::claim(root.path(), OutputKind::Run, &[], false).expect("free again");
    }

    #[test]
    fn an_unfinished_group_leaves_no_file_and_no_directory_it_made() {
        let root = tempfile::tempdir().expect("tempdir");
        let dir = root.path().join("new");
        let out = OutputDir::claim(&dir, OutputKind::Run, &[], false).expect("claim");
        {
            let mut group = out
                .begin(&super::super::output_files::RUN_FILES)
                .expect("begin");
            group.write("config.toml", b"x").expect("write");
            // Dropped before its last file: as when the next write fails.
        }
        assert!(names(&dir).is_empty());
        drop(out);
        assert!(!dir.exists(), "the directory made for it is gone");
    }
}
