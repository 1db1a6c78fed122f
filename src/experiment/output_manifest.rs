//! Which files in an output directory babble wrote, and for which command: a small JSON file
//! beside them (`.babble-files.json`). A file is babble's only if it is listed, so a user's own
//! `config.toml` or `final.png` is never taken for one of babble's by its name.
//!
//! A file is listed before it is written, so a process killed in between leaves it listed, as
//! babble's; listed files that are not there are forgotten.

use std::collections::BTreeMap;
use std::path::Path;

use serde::{Deserialize, Serialize};

use super::output::write_atomic;
use super::output_files::OutputKind;
use crate::engine::text_file::{Links, read_regular_file};

/// The manifest's file name in an output directory.
pub const OUTPUT_MANIFEST: &str = ".babble-files.json";

const FORMAT: &str = "babble-files/1";

/// The largest manifest read: a render of a million frames lists about 50 MB; anything larger
/// is not babble's and lists nothing.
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
}

fn exists(dir: &Path, name: &str) -> bool {
    std::fs::symlink_metadata(dir.join(name)).is_ok()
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

    /// The command that wrote `name`, if babble did.
    pub fn owner(&self, name: &str) -> Option<OutputKind> {
        OutputKind::from_key(&self.files.get(name)?.command)
    }

    /// The files `kind` wrote in `dir` that are there.
    pub fn files_of(&self, dir: &Path, kind: OutputKind) -> Vec<String> {
        self.files
            .keys()
            .filter(|name| self.owner(name) == Some(kind) && exists(dir, name))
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
                },
            );
        }
    }

    /// `names` are gone.
    pub fn forget<'a>(&mut self, names: impl IntoIterator<Item = &'a str>) {
        for name in names {
            self.files.remove(name);
        }
    }

    /// Listed files that are not there (never written, or removed) are forgotten.
    pub fn drop_missing(&mut self, dir: &Path) {
        self.files.retain(|name, _| exists(dir, name));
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
    fn a_file_is_babble_s_while_it_is_listed_and_there() {
        let dir = tempfile::tempdir().expect("tempdir");
        let dir = dir.path();
        let mut manifest = OutputManifest::read(dir);
        manifest.expect(OutputKind::Run, ["curves.csv", "config.toml"]);
        assert_eq!(
            manifest.owner("curves.csv"),
            Some(OutputKind::Run),
            "being written"
        );
        std::fs::write(dir.join("curves.csv"), "trial,epoch\n").expect("write");
        manifest.drop_missing(dir);
        assert_eq!(
            manifest.owner("config.toml"),
            None,
            "never written: forgotten"
        );
        manifest.write(dir).expect("write");
        let read = OutputManifest::read(dir);
        assert_eq!(read, manifest);
        assert_eq!(read.files_of(dir, OutputKind::Run), ["curves.csv"]);
        assert_eq!(read.files_of(dir, OutputKind::Sweep), Vec::<String>::new());
        assert_eq!(read.owner("summary.json"), None, "not listed");
        let mut emptied = read.clone();
        emptied.forget(["curves.csv"]);
        emptied.write(dir).expect("write");
        assert!(
            !dir.join(OUTPUT_MANIFEST).exists(),
            "an empty manifest is removed"
        );
        std::fs::write(dir.join(OUTPUT_MANIFEST), "{not json").expect("write");
        assert_eq!(OutputManifest::read(dir).owner("curves.csv"), None);
    }
}
