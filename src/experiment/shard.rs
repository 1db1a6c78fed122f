//! Shards: one of N deterministic slices of an experiment's units of work, run on its own
//! (another process, another machine) and merged later into exactly what one run writes.
//!
//! A unit is a (config, trial) pair of a sweep, or a whole figure that runs as one trial.
//! Units go to shards by their estimated cost, largest first, each to the shard with the least
//! cost so far (ties to the lower index): every shard of N gets about 1/N of the work, and the
//! same plan always slices the same way, so a merge can check each shard against its slice.
//!
//! A shard's directory holds its trials (`trials.json`: every curve point, floats written so
//! they read back bit for bit), any whole figures' files, and last `shard.json`, whose presence
//! says the shard finished. Merging refuses shards of different plans (configs, seeds, scale),
//! of another babble version, of different counts or a count or index out of range, a missing
//! or duplicated shard, and one that holds other trials than its slice (see `shard_slices`).

use std::cmp::Reverse;
use std::collections::{BTreeMap, BinaryHeap};
use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use super::output_files::{MANIFEST_FILE, SHARD_FILES};
use super::shard_trials::{MAX_MERGED_CURVE_POINTS, TrialBudget, read_trials};
pub use super::trial_record::TrialRecord;
use crate::engine::text_file::read_text_file;

/// The most shards a run may be cut into (a Slurm array of this many tasks is already large).
pub const MAX_SHARDS: usize = 100_000;

/// `I/N`: the I-th (1-based) of N slices.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct ShardSpec {
    pub index: usize,
    pub count: usize,
}

#[derive(Debug, thiserror::Error)]
pub enum ShardError {
    #[error(
        "`{0}` is not a shard: expected I/N with 1 ≤ I ≤ N ≤ {MAX_SHARDS}, e.g. 2/8 (the 2nd of 8 slices)"
    )]
    BadSpec(String),
    #[error("{} holds no finished shard (no {MANIFEST_FILE}): run `babble … --shard I/N --out {}` to completion first", .0.display(), .0.display())]
    NotAShard(PathBuf),
    #[error("{}: {message}; run that shard again", dir.display())]
    Unreadable { dir: PathBuf, message: String },
    #[error("{} was written by babble {found}, this is babble {ours}: run every shard and the merge with one version", dir.display())]
    Version {
        dir: PathBuf,
        found: String,
        ours: String,
    },
    #[error("{} and {} are shards of different experiments ({what} differ): merge only the shards of one command", first.display(), other.display())]
    Mismatch {
        first: PathBuf,
        other: PathBuf,
        what: &'static str,
    },
    #[error("shard {index}/{count} is given twice ({} and {})", first.display(), second.display())]
    Duplicate {
        index: usize,
        count: usize,
        first: PathBuf,
        second: PathBuf,
    },
    #[error("shard{} {} of {count} missing: give every shard's directory", if missing.len() > 1 { "s" } else { "" }, list(missing))]
    Missing { missing: Vec<usize>, count: usize },
    #[error("{}: shard {index}/{count} holds other units than its slice of this plan; run it again", dir.display())]
    WrongUnits {
        dir: PathBuf,
        index: usize,
        count: usize,
    },
    #[error("{}: says it is shard {index}/{count}, but a shard is I/N with 1 ≤ I ≤ N ≤ {MAX_SHARDS}; run that shard again", file.display())]
    OutOfRange {
        file: PathBuf,
        index: usize,
        count: usize,
    },
    #[error("{}: {what}; run that shard again", file.display())]
    WrongTrials { file: PathBuf, what: String },
    #[error("babble merge needs at least one shard directory")]
    NoParts,
}

/// Why shards cannot be merged.
#[derive(Debug, thiserror::Error)]
pub enum MergeError {
    #[error(transparent)]
    Shard(#[from] ShardError),
    #[error(transparent)]
    Config(#[from] super::error::ConfigError),
    #[error("{}: {what}; run that shard again", dir.display())]
    Damaged { dir: PathBuf, what: String },
}

fn list(numbers: &[usize]) -> String {
    let shown: Vec<String> = numbers.iter().take(10).map(|n| n.to_string()).collect();
    let more = numbers.len().saturating_sub(shown.len());
    if more > 0 {
        format!("{} and {more} more", shown.join(", "))
    } else {
        shown.join(", ")
    }
}

impl std::str::FromStr for ShardSpec {
    type Err = ShardError;

    fn from_str(text: &str) -> Result<Self, ShardError> {
        let bad = || ShardError::BadSpec(super::error::one_line(text));
        let (i, n) = text.trim().split_once('/').ok_or_else(bad)?;
        let index: usize = i.trim().parse().map_err(|_| bad())?;
        let count: usize = n.trim().parse().map_err(|_| bad())?;
        let spec = Self { index, count };
        if !spec.is_valid() {
            return Err(bad());
        }
        Ok(spec)
    }
}

impl ShardSpec {
    /// Whether this is a slice `--shard` accepts: 1 ≤ index ≤ count ≤ [`MAX_SHARDS`].
    pub fn is_valid(self) -> bool {
        (1..=self.count).contains(&self.index) && self.count <= MAX_SHARDS
    }
}

impl std::fmt::Display for ShardSpec {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}/{}", self.index, self.count)
    }
}

/// The shard (1-based) each unit goes to, for units of the given estimated `costs`: largest
/// first to the least loaded shard, ties to the earlier unit and the lower shard. The shards
/// wait in a heap by (load, index), so dealing takes O(units · log shards).
pub fn assign(costs: &[f64], count: usize) -> Vec<usize> {
    let mut order: Vec<usize> = (0..costs.len()).collect();
    order.sort_by(|&a, &b| costs[b].total_cmp(&costs[a]).then(a.cmp(&b)));
    let mut shards: BinaryHeap<Reverse<ShardLoad>> = (0..count.max(1))
        .map(|index| Reverse(ShardLoad { load: 0.0, index }))
        .collect();
    let mut shard_of = vec![0; costs.len()];
    for unit in order {
        let Some(Reverse(mut lightest)) = shards.pop() else {
            break;
        };
        lightest.load += costs[unit].max(0.0);
        shard_of[unit] = lightest.index + 1;
        shards.push(Reverse(lightest));
    }
    shard_of
}

/// A shard's load so far, ordered by load and then by index, as dealing picks them.
#[derive(Clone, Copy, Debug)]
struct ShardLoad {
    load: f64,
    index: usize,
}

impl Ord for ShardLoad {
    fn cmp(&self, other: &Self) -> std::cmp::Ordering {
        self.load
            .total_cmp(&other.load)
            .then(self.index.cmp(&other.index))
    }
}

impl PartialOrd for ShardLoad {
    fn partial_cmp(&self, other: &Self) -> Option<std::cmp::Ordering> {
        Some(self.cmp(other))
    }
}

impl PartialEq for ShardLoad {
    fn eq(&self, other: &Self) -> bool {
        self.cmp(other).is_eq()
    }
}

impl Eq for ShardLoad {}

/// What a shard says of itself in `shard.json`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Manifest {
    /// The babble version that ran it.
    pub babble: String,
    pub shard: ShardSpec,
    /// What was asked for (the command, its inputs), for the merge to redo the plan from.
    pub request: serde_json::Value,
    /// Every config the whole experiment runs, as text: equal in every shard of one plan.
    pub plan: String,
    /// The units this shard ran, by name.
    pub units: Vec<String>,
    /// Seconds this shard spent on each of its runs (a figure, or the sweep).
    pub seconds: BTreeMap<String, f64>,
}

impl Manifest {
    pub fn version() -> String {
        env!("CARGO_PKG_VERSION").to_string()
    }
}

/// Writes a shard's trials, then its manifest (which says it is complete), into `out`.
pub fn write_shard(
    out: &super::output_dir::OutputDir,
    trials: &[TrialRecord],
    manifest: &Manifest,
) -> std::io::Result<()> {
    let trials = serde_json::to_vec(trials).map_err(std::io::Error::other)?;
    let manifest = serde_json::to_vec_pretty(manifest).map_err(std::io::Error::other)?;
    let [trials_file, manifest_file] = SHARD_FILES;
    let mut group = out.begin(&SHARD_FILES)?;
    group.write(trials_file, &trials)?;
    group.write(manifest_file, &manifest)?;
    group.finish();
    Ok(())
}

/// A finished shard, read back.
#[derive(Clone, Debug)]
pub struct Part {
    pub dir: PathBuf,
    pub manifest: Manifest,
    pub trials: Vec<TrialRecord>,
}

impl Part {
    /// A shard's manifest, read and checked before anything is sized by it.
    fn read_manifest(dir: &Path) -> Result<Manifest, ShardError> {
        let manifest_path = dir.join(MANIFEST_FILE);
        if !manifest_path.is_file() {
            return Err(ShardError::NotAShard(dir.to_path_buf()));
        }
        let text = read_text_file(&manifest_path, MANIFEST_FILE_LIMIT_BYTES, "shard")
            .map_err(|e| unreadable(dir, e.to_string()))?;
        let manifest: Manifest = serde_json::from_str(&text).map_err(|e| {
            unreadable(
                dir,
                format!("{MANIFEST_FILE} does not read as a shard's: {e}"),
            )
        })?;
        // Checked before anything is sized by the count or indexed by the index.
        if !manifest.shard.is_valid() {
            return Err(ShardError::OutOfRange {
                file: manifest_path,
                index: manifest.shard.index,
                count: manifest.shard.count,
            });
        }
        Ok(manifest)
    }

    /// A shard's trials, spending `budget`.
    fn read_trials(dir: &Path, budget: &mut TrialBudget) -> Result<Vec<TrialRecord>, ShardError> {
        read_trials(&dir.join(SHARD_FILES[0]), PART_FILE_LIMIT_BYTES, budget)
            .map_err(|message| unreadable(dir, message))
    }

    /// The trials of run `run`, by (point, trial).
    pub fn trials_of<'a>(&'a self, run: &'a str) -> impl Iterator<Item = &'a TrialRecord> + 'a {
        self.trials.iter().filter(move |t| t.run == run)
    }
}

/// The largest shard file read back: curves are small, but a file is bounded before it is read.
pub const PART_FILE_LIMIT_BYTES: u64 = 1 << 30;

/// The largest `shard.json` read: it lists the plan's configs and the shard's units.
pub const MANIFEST_FILE_LIMIT_BYTES: u64 = 64 << 20;

fn unreadable(dir: &Path, message: String) -> ShardError {
    ShardError::Unreadable {
        dir: dir.to_path_buf(),
        message: super::error::one_line(&message),
    }
}

/// Reads the shards in `dirs` and checks they are all the shards of one plan by this babble:
/// returns them in shard order. Every manifest is read and checked first; then each shard's
/// trials, within what is left of [`MAX_MERGED_CURVE_POINTS`] curve points, before the next
/// shard's. Whether each holds its slice is `shard_slices::check_slices`'s to say, once the
/// plan is known.
pub fn read_parts(dirs: &[PathBuf]) -> Result<Vec<Part>, ShardError> {
    let mut manifests: Vec<(&PathBuf, Manifest)> = Vec::with_capacity(dirs.len());
    for dir in dirs {
        let manifest = Part::read_manifest(dir)?;
        if manifest.babble != Manifest::version() {
            return Err(ShardError::Version {
                dir: dir.clone(),
                found: super::error::one_line(&manifest.babble),
                ours: Manifest::version(),
            });
        }
        if let Some((first_dir, a)) = manifests.first() {
            let b = &manifest;
            let what = if a.request.get("command") != b.request.get("command") {
                Some("the commands")
            } else if a.plan != b.plan {
                Some("their configs, seeds or scale")
            } else if a.request != b.request {
                Some("the commands' arguments")
            } else if a.shard.count != b.shard.count {
                Some("the shard counts")
            } else {
                None
            };
            if let Some(what) = what {
                return Err(ShardError::Mismatch {
                    first: (*first_dir).clone(),
                    other: dir.clone(),
                    what,
                });
            }
        }
        if let Some((twin, _)) = manifests
            .iter()
            .find(|(_, m)| m.shard.index == manifest.shard.index)
        {
            return Err(ShardError::Duplicate {
                index: manifest.shard.index,
                count: manifest.shard.count,
                first: (*twin).clone(),
                second: dir.clone(),
            });
        }
        manifests.push((dir, manifest));
    }
    let Some((_, first)) = manifests.first() else {
        return Err(ShardError::NoParts);
    };
    let count = first.shard.count;
    let missing: Vec<usize> = (1..=count)
        .filter(|i| !manifests.iter().any(|(_, m)| m.shard.index == *i))
        .collect();
    if !missing.is_empty() {
        return Err(ShardError::Missing { missing, count });
    }
    manifests.sort_by_key(|(_, m)| m.shard.index);
    // A trial twice or in the wrong shard is the slices' check to name, so records are bounded
    // with room to spare: twice the units all manifests list.
    let units: usize = manifests.iter().map(|(_, m)| m.units.len()).sum();
    let mut budget = TrialBudget {
        records: units.saturating_mul(2).saturating_add(1),
        points: MAX_MERGED_CURVE_POINTS,
    };
    manifests
        .into_iter()
        .map(|(dir, manifest)| {
            let trials = Part::read_trials(dir, &mut budget)?;
            Ok(Part {
                dir: dir.clone(),
                manifest,
                trials,
            })
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::engine::PerformanceError;
    use crate::experiment::trial::{CurvePoint, TrialResult};

    #[test]
    fn specs_parse_within_their_bounds() {
        let s: ShardSpec = "2/8".parse().expect("parses");
        assert_eq!((s.index, s.count), (2, 8));
        assert_eq!(s.to_string(), "2/8");
        for bad in ["0/4", "5/4", "1/0", "a/2", "2", "1/100001", "-1/3", ""] {
            assert!(bad.parse::<ShardSpec>().is_err(), "{bad}");
        }
        // A shard read back from a file is held to the same bounds.
        for (index, count) in [(1, usize::MAX), (3, 2), (0, 2), (0, 0)] {
            assert!(!ShardSpec { index, count }.is_valid(), "{index}/{count}");
        }
        assert!(
            ShardSpec {
                index: 2,
                count: MAX_SHARDS
            }
            .is_valid()
        );
    }

    #[test]
    fn every_unit_goes_to_one_shard_and_the_loads_are_balanced() {
        let costs: Vec<f64> = (0..40).map(|i| 1.0 + (i % 7) as f64).collect();
        for count in [1, 2, 3, 7, 40, 50] {
            let shard_of = assign(&costs, count);
            assert!(shard_of.iter().all(|&s| (1..=count).contains(&s)));
            let mut load = vec![0.0; count];
            for (c, s) in costs.iter().zip(&shard_of) {
                load[s - 1] += c;
            }
            let (lo, hi) = (
                load.iter().cloned().fold(f64::INFINITY, f64::min),
                load.iter().cloned().fold(0.0, f64::max),
            );
            // Largest-first: no shard exceeds another by more than the largest unit.
            if count <= costs.len() {
                assert!(hi - lo <= 7.0, "{count}: {load:?}");
            }
            assert_eq!(assign(&costs, count), shard_of, "deterministic");
        }
        // One big unit and many small ones: the big one is alone.
        let mut costs = vec![1.0; 10];
        costs.push(10.0);
        let shard_of = assign(&costs, 2);
        assert!(
            shard_of[..10].iter().all(|&s| s != shard_of[10]),
            "{shard_of:?}"
        );
    }

    /// The heap deals exactly as a scan of every shard for the lightest would, ties included,
    /// and deals half a million units to the most shards a run may have.
    #[test]
    fn the_heap_deals_as_the_scan_did_and_scales() {
        let scan = |costs: &[f64], count: usize| -> Vec<usize> {
            let mut order: Vec<usize> = (0..costs.len()).collect();
            order.sort_by(|&a, &b| costs[b].total_cmp(&costs[a]).then(a.cmp(&b)));
            let mut load = vec![0.0f64; count.max(1)];
            let mut shard_of = vec![0; costs.len()];
            for unit in order {
                let (lightest, _) = load
                    .iter()
                    .enumerate()
                    .min_by(|(i, a), (j, b)| a.total_cmp(b).then(i.cmp(j)))
                    .expect("at least one shard");
                load[lightest] += costs[unit].max(0.0);
                shard_of[unit] = lightest + 1;
            }
            shard_of
        };
        for (units, count) in [(1, 1), (7, 3), (40, 7), (100, 100), (300, 17), (5, 0)] {
            // Repeated costs make ties, the case the order of the heap must settle as before.
            let costs: Vec<f64> = (0..units).map(|i| ((i * 7919) % 13) as f64).collect();
            assert_eq!(
                assign(&costs, count),
                scan(&costs, count),
                "{units} over {count}"
            );
        }
        let costs: Vec<f64> = (0..500_000).map(|i| 1.0 + (i % 97) as f64).collect();
        let shard_of = assign(&costs, MAX_SHARDS);
        assert!(shard_of.iter().all(|&s| (1..=MAX_SHARDS).contains(&s)));
        let mut used = vec![false; MAX_SHARDS];
        for s in &shard_of {
            used[s - 1] = true;
        }
        assert!(used.iter().all(|&u| u), "every shard gets units");
    }

    #[test]
    fn records_read_back_bit_for_bit() {
        let result = TrialResult {
            trial: 3,
            curve: vec![
                CurvePoint {
                    epoch: 0,
                    samples: 0,
                    error: PerformanceError {
                        mean_m: 0.1 + 0.2,
                        rms_m: std::f64::consts::PI / 7.0,
                    },
                    elapsed_secs: 1e-7,
                },
                CurvePoint {
                    epoch: 50,
                    samples: 50 * 7,
                    error: PerformanceError {
                        mean_m: 5e-324,
                        rms_m: 1.0 / 3.0,
                    },
                    elapsed_secs: 0.25,
                },
            ],
            diverged_at: Some(51),
        };
        let text = serde_json::to_string(&TrialRecord::new("fig7a", 2, &result)).expect("json");
        let back: TrialRecord = serde_json::from_str(&text).expect("reads");
        let back = back.result(7);
        assert_eq!(back, result);
        for (a, b) in back.curve.iter().zip(&result.curve) {
            assert_eq!(a.error.mean_m.to_bits(), b.error.mean_m.to_bits());
            assert_eq!(a.error.rms_m.to_bits(), b.error.rms_m.to_bits());
            assert_eq!(a.elapsed_secs.to_bits(), b.elapsed_secs.to_bits());
        }
    }
}
