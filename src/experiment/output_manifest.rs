//! Which files in an output directory babble wrote, and for which command: a small JSON file
//! beside them (`.babble-files.json`) listing each file with its size and modification time
//! when written. A file is babble's only if it is listed and still as babble left it, so a
//! user's own `config.toml` or `final.png` is never taken for one of babble's by its name.
//!
//! A file is listed before it is written (without a stamp: being written) and stamped once
//! written, so a process killed in between leaves it listed, as babble's.

use std::collections::BTreeMap;
use std::path::Path;
use std::time::UNIX_EPOCH;

use serde::{Deserialize, Serialize};

use super::output::write_atomic;
use super::output_files::OutputKind;
use crate::engine::text_file::{Links, read_regular_file};

/// The manifest's file name in an output directory.
pub const OUTPUT_MANIFEST: &str = ".babble-files.json";

const FORMAT: &str = "babble-files/1";

/// The largest manifest read: a render of a million frames lists about 100 MB; anything
/// larger is not babble's and lists nothing.
const MANIFEST_LIMIT_BYTES: u64 = 256 << 20;

/// The files babble wrote in one directory.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct OutputManifest {
    format: String,
    files: BTreeMap<String, Entry>,
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
struct Entry {
    /// The command's key (`OutputKind::key`).
    command: String,
    /// How the file was left; None while it is being written.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    written: Option<Stamp>,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
struct Stamp {
    bytes: u64,
    modified_ns: u64,
}

fn stamp(path: &Path) -> Option<Stamp> {
    let metadata = std::fs::symlink_metadata(path).ok()?;
    if !metadata.is_file() {
        return None;
    }
    let modified_ns = metadata
        .modified()
        .ok()?
        .duration_since(UNIX_EPOCH)
        .ok()?
        .as_nanos();
    Some(Stamp {
        bytes: metadata.len(),
        modified_ns: u64::try_from(modified_ns).ok()?,
    })
}

impl OutputManifest {
    /// The manifest of `dir`; an empty one if there is none, or none babble can read.
    pub fn read(dir: &Path) -> Self {
        let path = dir.join(OUTPUT_MANIFEST);
        let read = read_regular_file(&path, MANIFEST_LIMIT_BYTES, "manifest", Links::Refuse)
            .ok()
            .and_then(|bytes| serde_json::from_slice::<Self>(&bytes).ok())
            .filter(|m| m.format == FORMAT);
        let mut manifest = read.unwrap_or_default();
        manifest.format = FORMAT.to_string();
        manifest
    }

    /// The command that wrote `name` in `dir`, if babble did and the file is as it left it (or
    /// still being written).
    pub fn owner(&self, dir: &Path, name: &str) -> Option<OutputKind> {
        let entry = self.files.get(name)?;
        let kind = OutputKind::from_key(&entry.command)?;
        match entry.written {
            None => Some(kind),
            Some(written) => (stamp(&dir.join(name)) == Some(written)).then_some(kind),
        }
    }

    /// The files `kind` wrote here that are still there as it left them.
    pub fn files_of(&self, dir: &Path, kind: OutputKind) -> Vec<String> {
        self.files
            .keys()
            .filter(|name| self.owner(dir, name) == Some(kind) && dir.join(name).exists())
            .cloned()
            .collect()
    }

    /// `names` are about to be written by `kind`.
    pub fn expect<'a>(&mut self, kind: OutputKind, names: impl IntoIterator<Item = &'a str>) {
        for name in names {
            self.files.insert(
                name.to_string(),
                Entry {
                    command: kind.key().to_string(),
                    written: None,
                },
            );
        }
    }

    /// `names` are written (those that are not there are forgotten).
    pub fn settle<'a>(&mut self, dir: &Path, names: impl IntoIterator<Item = &'a str>) {
        for name in names {
            match stamp(&dir.join(name)) {
                Some(written) => {
                    if let Some(entry) = self.files.get_mut(name) {
                        entry.written = Some(written);
                    }
                }
                None => {
                    self.files.remove(name);
                }
            }
        }
    }

    /// Every file being written that is there now is stamped; the others are forgotten.
    pub fn settle_all(&mut self, dir: &Path) {
        let pending: Vec<String> = self
            .files
            .iter()
            .filter(|(_, e)| e.written.is_none())
            .map(|(n, _)| n.clone())
            .collect();
        self.settle(dir, pending.iter().map(String::as_str));
    }

    /// `names` are gone.
    pub fn forget<'a>(&mut self, names: impl IntoIterator<Item = &'a str>) {
        for name in names {
            self.files.remove(name);
        }
    }

    /// Listed files that are no longer there are forgotten.
    pub fn drop_missing(&mut self, dir: &Path) {
        self.files
            .retain(|name, _| std::fs::symlink_metadata(dir.join(name)).is_ok());
    }

    /// Writes the manifest into `dir` atomically, or removes it when it lists nothing.
    pub fn write(&self, dir: &Path) -> std::io::Result<()> {
        let path = dir.join(OUTPUT_MANIFEST);
        if self.files.is_empty() {
            return match std::fs::remove_file(&path) {
                Err(e) if e.kind() != std::io::ErrorKind::NotFound => Err(e),
                _ => Ok(()),
            };
        }
        let json = serde_json::to_vec(self).map_err(std::io::Error::other)?;
        write_atomic(&path, &json)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_file_is_babble_s_while_it_is_as_babble_left_it() {
        let dir = tempfile::tempdir().expect("tempdir");
        let dir = dir.path();
        let mut manifest = OutputManifest::read(dir);
        manifest.expect(OutputKind::Run, ["curves.csv", "config.toml"]);
        assert_eq!(
            manifest.owner(dir, "curves.csv"),
            Some(OutputKind::Run),
            "being written"
        );
        std::fs::write(dir.join("curves.csv"), "trial,epoch\n").expect("write");
        manifest.settle_all(dir);
        assert_eq!(
            manifest.owner(dir, "config.toml"),
            None,
            "never written: forgotten"
        );
        manifest.write(dir).expect("write");
        let read = OutputManifest::read(dir);
        assert_eq!(read, manifest);
        assert_eq!(read.files_of(dir, OutputKind::Run), ["curves.csv"]);
        assert_eq!(read.owner(dir, "summary.json"), None, "not listed");
        // Rewritten by someone else, it is not babble's any more.
        std::fs::write(dir.join("curves.csv"), "mine, and longer\n").expect("write");
        assert_eq!(read.owner(dir, "curves.csv"), None);
        let mut emptied = read.clone();
        emptied.forget(["curves.csv"]);
        emptied.write(dir).expect("write");
        assert!(
            !dir.join(OUTPUT_MANIFEST).exists(),
            "an empty manifest is removed"
        );
        std::fs::write(dir.join(OUTPUT_MANIFEST), "{not json").expect("write");
        assert_eq!(
            OutputManifest::read(dir).files_of(dir, OutputKind::Run),
            Vec::<String>::new()
        );
    }
}
