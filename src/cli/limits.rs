//! The limits babble holds every input and output to, as docs/limits.md's table states them:
//! one table, computed from the constants the loaders and writers enforce.

use babble::app::history;
use babble::engine::urdf::{URDF_DEPTH_LIMIT, URDF_ELEMENT_LIMIT, URDF_FILE_LIMIT_BYTES};
use babble::experiment::budget::{
    MAX_CURVE_POINTS, MAX_EPOCH_VALUES, MAX_MODEL_WEIGHTS, MAX_SAMPLES_PER_EPOCH, MAX_TARGET_POINTS,
};
use babble::experiment::config_source::CONFIG_FILE_LIMIT_BYTES;
use babble::experiment::config_source::SESSION_FILE_LIMIT_BYTES;
use babble::experiment::session::MOMENTS_LIMIT;
use babble::experiment::shard::{MANIFEST_FILE_LIMIT_BYTES, MAX_SHARDS, PART_FILE_LIMIT_BYTES};
use babble::experiment::shard_trials::MAX_MERGED_CURVE_POINTS;
use babble::figures::FIGURE_CACHE_LIMIT_BYTES;
use babble::figures::shard::FIGURE_FILE_LIMIT_BYTES;

use babble::ik::{MODEL_FILE_LIMIT_BYTES, MODEL_PROTOTYPES_LIMIT};

use super::ik_targets::TARGETS_FILE_LIMIT_BYTES;
use super::render::{MAX_FPS, MAX_FRAMES, MAX_SIDE_PX, MIN_FPS, MIN_SIDE_PX};

/// "16 MiB", "1 GiB", "512 bytes".
fn bytes(n: u64) -> String {
    match n {
        n if n >= 1 << 30 && n.is_multiple_of(1 << 30) => format!("{} GiB", n >> 30),
        n if n >= 1 << 20 && n.is_multiple_of(1 << 20) => format!("{} MiB", n >> 20),
        n => format!("{n} bytes"),
    }
}

/// "1 000 000": thousands apart, as the docs write numbers.
fn count(n: u128) -> String {
    let digits = n.to_string();
    let mut out = String::new();
    for (i, c) in digits.chars().enumerate() {
        if i > 0 && (digits.len() - i).is_multiple_of(3) {
            out.push(' ');
        }
        out.push(c);
    }
    out
}

/// (what is limited, the limit, what happens past it).
fn rows() -> Vec<(&'static str, String, &'static str)> {
    let refused = "refused in one line, status 2, nothing written";
    vec![
        ("a URDF file", bytes(URDF_FILE_LIMIT_BYTES), refused),
        (
            "a URDF's nesting depth",
            format!("{URDF_DEPTH_LIMIT} levels"),
            refused,
        ),
        (
            "a URDF's elements",
            count(URDF_ELEMENT_LIMIT as u128),
            refused,
        ),
        (
            "a config file (`--config`)",
            bytes(CONFIG_FILE_LIMIT_BYTES),
            refused,
        ),
        (
            "a session file (also as `--config`)",
            bytes(SESSION_FILE_LIMIT_BYTES),
            refused,
        ),
        (
            "a model file (`babble ik`, `babble model show`)",
            bytes(MODEL_FILE_LIMIT_BYTES),
            refused,
        ),
        (
            "a targets file (`babble ik --targets`)",
            bytes(TARGETS_FILE_LIMIT_BYTES),
            refused,
        ),
        (
            "moments a session file holds",
            count(MOMENTS_LIMIT as u128),
            refused,
        ),
        (
            "samples per epoch, V·(path length + 1)",
            count(MAX_SAMPLES_PER_EPOCH),
            refused,
        ),
        (
            "values of an epoch's rows, samples × (n + m)",
            count(MAX_EPOCH_VALUES),
            refused,
        ),
        ("points of X*", count(MAX_TARGET_POINTS), refused),
        (
            "model weights, features × joints (a local linear map's: prototypes × (n + m + m·n))",
            count(MAX_MODEL_WEIGHTS),
            refused,
        ),
        (
            "prototypes of a model file's local linear map",
            count(MODEL_PROTOTYPES_LIMIT as u128),
            "refused in one line, status 2; `babble run` notes the trial's model it does not write",
        ),
        (
            "curve points, (epochs / eval_every + 2) × trials",
            count(MAX_CURVE_POINTS),
            refused,
        ),
        (
            "shards of a run (`--shard I/N`)",
            count(MAX_SHARDS as u128),
            refused,
        ),
        (
            "a sweep shard's part file, read by `merge`",
            bytes(PART_FILE_LIMIT_BYTES),
            refused,
        ),
        (
            "a shard's `shard.json`, read by `merge`",
            bytes(MANIFEST_FILE_LIMIT_BYTES),
            refused,
        ),
        (
            "curve points `merge` reads, over all its shards",
            count(MAX_MERGED_CURVE_POINTS),
            "refused while reading, before the next shard is read",
        ),
        (
            "a figure shard's files, read by `merge`",
            bytes(FIGURE_FILE_LIMIT_BYTES),
            refused,
        ),
        (
            "a figure's cached data (`ID.csv`, `ID.json`)",
            bytes(FIGURE_CACHE_LIMIT_BYTES),
            "treated as stale: the figure runs again",
        ),
        (
            "moments the window keeps to scrub back to",
            format!(
                "{} moments, {}",
                history::MAX_KEPT,
                bytes(history::MAX_BYTES as u64)
            ),
            "moments give way evenly along the timeline",
        ),
        (
            "a rendered frame's side",
            format!("{MIN_SIDE_PX} to {MAX_SIDE_PX} px"),
            refused,
        ),
        (
            "a rendered GIF's frame rate",
            format!("{MIN_FPS} to {MAX_FPS} frames/s"),
            refused,
        ),
        ("frames of one render", count(MAX_FRAMES as u128), refused),
    ]
}

/// `babble limits`: the table, as Markdown.
pub fn main() -> anyhow::Result<()> {
    super::stdout::print(&markdown())
}

/// docs/limits.md's table.
pub fn markdown() -> String {
    let mut table = String::from("| what | limit | past it |\n|---|---|---|\n");
    for (what, limit, past) in rows() {
        table.push_str(&format!("| {what} | {limit} | {past} |\n"));
    }
    table
}

#[cfg(test)]
mod tests {
    use super::*;

    /// docs/limits.md's table is this one, so a changed limit cannot leave an old number there.
    /// After changing a limit, paste the table the failure prints.
    #[test]
    fn the_docs_state_the_limits_the_code_enforces() {
        assert_eq!(
            crate::cli::doc_table::doc_table(include_str!("../../docs/limits.md"), "Limits"),
            markdown(),
            "docs/limits.md's table is not this:\n{}",
            markdown()
        );
    }

    #[test]
    fn sizes_and_counts_read_as_the_docs_write_them() {
        assert_eq!(bytes(16 << 20), "16 MiB");
        assert_eq!(bytes(1 << 30), "1 GiB");
        assert_eq!(bytes(1000), "1000 bytes");
        assert_eq!(count(1_000_000), "1 000 000");
        assert_eq!(count(240), "240");
    }
}
