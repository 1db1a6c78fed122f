//! Reading the files babble is given (configs, URDFs, shards' files) without trusting them:
//! only regular files (a FIFO would block forever, `/dev/zero` would never end) and only up to
//! a size limit, checked before reading and enforced while reading (a file may grow in between).

use std::io::Read;
use std::path::Path;

use thiserror::Error;

/// Why a text file the user named can't be read.
#[derive(Debug, Error)]
pub enum TextFileError {
    /// The file can't be inspected, opened or read, or its contents are not UTF-8.
    #[error("cannot read {path}: {source}")]
    Io {
        /// The path as given, for display.
        path: String,
        /// What the operating system reported, or why the bytes are not UTF-8.
        source: std::io::Error,
    },
    /// The path names a directory, FIFO, device or socket instead of a regular file.
    #[error("{path} is {kind}, not a regular file; give the path of a {what} file")]
    NotRegular {
        /// The path as given, for display.
        path: String,
        /// What the path names instead, such as "a directory".
        kind: &'static str,
        /// The kind of file expected, such as "config" or "URDF".
        what: &'static str,
    },
    /// The file holds more than the limit, either before reading or by the time it is read.
    #[error("{path} is larger than {limit_bytes} bytes, the limit for a {what} file")]
    TooLarge {
        /// The path as given, for display.
        path: String,
        /// The largest size accepted, in bytes.
        limit_bytes: u64,
        /// The kind of file expected, such as "config" or "URDF".
        what: &'static str,
    },
}

/// Whether a symbolic link at the path itself is followed to its target or refused.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Links {
    /// A link the user typed names its target (configs, URDFs).
    Follow,
    /// Files babble wrote itself (a shard's) are never links: one would copy what it points to.
    Refuse,
}

/// The contents of the regular file at `path` (symlinks followed) as UTF-8 text, if it holds
/// at most `limit_bytes`. `what` names the kind of file in the messages ("config", "URDF").
pub fn read_text_file(
    path: &Path,
    limit_bytes: u64,
    what: &'static str,
) -> Result<String, TextFileError> {
    let bytes = read_regular_file(path, limit_bytes, what, Links::Follow)?;
    String::from_utf8(bytes).map_err(|e| TextFileError::Io {
        path: path.display().to_string(),
        source: std::io::Error::new(
            std::io::ErrorKind::InvalidData,
            format!("not UTF-8 text ({e})"),
        ),
    })
}

/// The bytes of the regular file at `path`, if it holds at most `limit_bytes`; a symbolic
/// link at `path` is followed or refused as `links` says.
pub fn read_regular_file(
    path: &Path,
    limit_bytes: u64,
    what: &'static str,
    links: Links,
) -> Result<Vec<u8>, TextFileError> {
    let mut bytes = Vec::new();
    open_regular_file(path, limit_bytes, what, links)?
        .read_to_end(&mut bytes)
        .map_err(|source| read_error(path, limit_bytes, what, source))?;
    Ok(bytes)
}

/// The regular file at `path` opened for reading, checked as [`read_regular_file`] checks it,
/// for a reader that parses as it reads rather than holding the whole text: reading past
/// `limit_bytes` fails (the file may have grown since it was checked). Map the reader's errors
/// with [`read_error`].
pub fn open_regular_file(
    path: &Path,
    limit_bytes: u64,
    what: &'static str,
    links: Links,
) -> Result<LimitedReader, TextFileError> {
    let shown = || path.display().to_string();
    let io = |source| TextFileError::Io {
        path: shown(),
        source,
    };
    let metadata = match links {
        Links::Follow => std::fs::metadata(path),
        Links::Refuse => std::fs::symlink_metadata(path),
    }
    .map_err(io)?;
    if !metadata.is_file() {
        return Err(TextFileError::NotRegular {
            path: shown(),
            kind: file_kind(&metadata),
            what,
        });
    }
    if metadata.len() > limit_bytes {
        return Err(TextFileError::TooLarge {
            path: shown(),
            limit_bytes,
            what,
        });
    }
    let file = std::fs::File::open(path).map_err(io)?;
    Ok(LimitedReader {
        inner: file.take(limit_bytes + 1),
        left: limit_bytes,
    })
}

/// A file's reader that fails once more than its limit has been read.
pub struct LimitedReader {
    inner: std::io::Take<std::fs::File>,
    left: u64,
}

/// What [`LimitedReader`] fails with past its limit.
const PAST_THE_LIMIT: &str = "past the size limit";

impl Read for LimitedReader {
    fn read(&mut self, buf: &mut [u8]) -> std::io::Result<usize> {
        let n = self.inner.read(buf)?;
        match self.left.checked_sub(n as u64) {
            Some(left) => {
                self.left = left;
                Ok(n)
            }
            None => Err(std::io::Error::other(PAST_THE_LIMIT)),
        }
    }
}

/// The error of reading `path` through a [`LimitedReader`]: too large past its limit, else
/// the operating system's.
pub fn read_error(
    path: &Path,
    limit_bytes: u64,
    what: &'static str,
    source: std::io::Error,
) -> TextFileError {
    if source.to_string() == PAST_THE_LIMIT {
        TextFileError::TooLarge {
            path: path.display().to_string(),
            limit_bytes,
            what,
        }
    } else {
        TextFileError::Io {
            path: path.display().to_string(),
            source,
        }
    }
}

fn file_kind(metadata: &std::fs::Metadata) -> &'static str {
    #[cfg(unix)]
    {
        use std::os::unix::fs::FileTypeExt;
        let kind = metadata.file_type();
        if kind.is_fifo() {
            return "a FIFO";
        }
        if kind.is_char_device() {
            return "a character device";
        }
        if kind.is_block_device() {
            return "a block device";
        }
        if kind.is_socket() {
            return "a socket";
        }
    }
    if metadata.is_symlink() {
        "a symbolic link"
    } else if metadata.is_dir() {
        "a directory"
    } else {
        "not a regular file"
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_a_small_file_and_refuses_large_and_special_ones() {
        let dir = std::env::temp_dir().join(format!("babble-text-file-{}", std::process::id()));
        std::fs::create_dir_all(&dir).expect("temp dir");
        let small = dir.join("small.toml");
        std::fs::write(&small, "epochs = 3\n").expect("write");
        assert_eq!(
            read_text_file(&small, 100, "config").expect("small"),
            "epochs = 3\n"
        );
        let err = read_text_file(&small, 5, "config").expect_err("over the limit");
        assert!(
            matches!(err, TextFileError::TooLarge { limit_bytes: 5, .. }),
            "{err}"
        );
        let err = read_text_file(&dir, 100, "config").expect_err("a directory");
        assert!(err.to_string().contains("a directory"), "{err}");
        #[cfg(unix)]
        {
            let err = read_text_file(Path::new("/dev/zero"), 100, "config").expect_err("device");
            assert!(err.to_string().contains("a character device"), "{err}");
        }
        #[cfg(unix)]
        {
            let link = dir.join("link.toml");
            std::os::unix::fs::symlink(&small, &link).expect("symlink");
            assert_eq!(
                read_regular_file(&link, 100, "shard", Links::Follow).expect("followed"),
                b"epochs = 3\n"
            );
            let err = read_regular_file(&link, 100, "shard", Links::Refuse).expect_err("link");
            assert!(err.to_string().contains("a symbolic link"), "{err}");
        }
        std::fs::remove_dir_all(&dir).ok();
    }
}
