//! A shard's `trials.json` read as it is parsed, within a budget: no more records than the
//! shards' manifests list units, and no more curve points over every shard of a merge than
//! one run may hold. A file that passes either is refused while it is read, before the rest of
//! it is held in memory.

use std::fmt;
use std::io::BufReader;
use std::path::Path;

use serde::de::{self, DeserializeSeed, Deserializer, MapAccess, SeqAccess, Visitor};

use super::budget::MAX_CURVE_POINTS;
use super::shard::TrialRecord;
use crate::engine::text_file::{Links, open_regular_file, read_error};

/// The curve points a merge reads, over all its shards: as many as one run may hold.
pub const MAX_MERGED_CURVE_POINTS: u128 = MAX_CURVE_POINTS;

/// What is left to read.
#[derive(Clone, Copy, Debug)]
pub struct TrialBudget {
    /// Records the shards still to be read may hold together (a bound on what their manifests
    /// list).
    pub records: usize,
    /// Curve points every shard still to be read may hold together.
    pub points: u128,
}

/// Reads the records of `path` (at most `limit_bytes`), spending `budget`.
pub fn read_trials(
    path: &Path,
    limit_bytes: u64,
    budget: &mut TrialBudget,
) -> Result<Vec<TrialRecord>, String> {
    let reader =
        open_regular_file(path, limit_bytes, "shard", Links::Follow).map_err(|e| e.to_string())?;
    let mut json = serde_json::Deserializer::from_reader(BufReader::new(reader));
    let trials = TrialsSeed { budget }
        .deserialize(&mut json)
        .and_then(|trials| json.end().map(|()| trials))
        .map_err(|e| match e.io_error_kind() {
            Some(_) => read_error(path, limit_bytes, "shard", e.into()).to_string(),
            None => format!("{} does not read as a shard's: {e}", path.display()),
        })?;
    Ok(trials)
}

struct TrialsSeed<'a> {
    budget: &'a mut TrialBudget,
}

impl<'de> DeserializeSeed<'de> for TrialsSeed<'_> {
    type Value = Vec<TrialRecord>;

    fn deserialize<D: Deserializer<'de>>(self, d: D) -> Result<Self::Value, D::Error> {
        d.deserialize_seq(self)
    }
}

impl<'de> Visitor<'de> for TrialsSeed<'_> {
    type Value = Vec<TrialRecord>;

    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str("a list of trials")
    }

    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Self::Value, A::Error> {
        let mut trials = Vec::new();
        while let Some(record) = seq.next_element_seed(RecordSeed {
            budget: self.budget,
        })? {
            trials.push(record);
        }
        Ok(trials)
    }
}

struct RecordSeed<'a> {
    budget: &'a mut TrialBudget,
}

const FIELDS: [&str; 5] = ["run", "point", "trial", "curve", "diverged_at"];

impl<'de> DeserializeSeed<'de> for RecordSeed<'_> {
    type Value = TrialRecord;

    fn deserialize<D: Deserializer<'de>>(self, d: D) -> Result<Self::Value, D::Error> {
        if self.budget.records == 0 {
            return Err(de::Error::custom(
                "the shards hold far more trials than their manifests list units",
            ));
        }
        self.budget.records -= 1;
        d.deserialize_struct("TrialRecord", &FIELDS, self)
    }
}

impl<'de> Visitor<'de> for RecordSeed<'_> {
    type Value = TrialRecord;

    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str("a trial: run, point, trial, curve, diverged_at")
    }

    fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<Self::Value, A::Error> {
        let (mut run, mut point, mut trial, mut curve, mut diverged_at) =
            (None, None, None, None, None);
        while let Some(key) = map.next_key::<String>()? {
            match key.as_str() {
                "run" => run = Some(map.next_value::<String>()?),
                "point" => point = Some(map.next_value::<usize>()?),
                "trial" => trial = Some(map.next_value::<usize>()?),
                "curve" => {
                    curve = Some(map.next_value_seed(CurveSeed {
                        budget: self.budget,
                    })?)
                }
                "diverged_at" => diverged_at = Some(map.next_value::<Option<u64>>()?),
                other => return Err(de::Error::unknown_field(other, &FIELDS)),
            }
        }
        let missing = de::Error::missing_field;
        Ok(TrialRecord {
            run: run.ok_or_else(|| missing("run"))?,
            point: point.ok_or_else(|| missing("point"))?,
            trial: trial.ok_or_else(|| missing("trial"))?,
            curve: curve.ok_or_else(|| missing("curve"))?,
            diverged_at: diverged_at.ok_or_else(|| missing("diverged_at"))?,
        })
    }
}

struct CurveSeed<'a> {
    budget: &'a mut TrialBudget,
}

type Point = (u64, f64, f64, f64);

impl<'de> DeserializeSeed<'de> for CurveSeed<'_> {
    type Value = Vec<Point>;

    fn deserialize<D: Deserializer<'de>>(self, d: D) -> Result<Self::Value, D::Error> {
        d.deserialize_seq(self)
    }
}

impl<'de> Visitor<'de> for CurveSeed<'_> {
    type Value = Vec<Point>;

    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str("a curve: a list of [epoch, mean_m, rms_m, elapsed_secs]")
    }

    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Self::Value, A::Error> {
        let mut curve = Vec::new();
        while self.budget.points > 0 {
            match seq.next_element::<Point>()? {
                Some(point) => {
                    self.budget.points -= 1;
                    curve.push(point);
                }
                None => return Ok(curve),
            }
        }
        match seq.next_element::<Point>()? {
            None => Ok(curve),
            Some(_) => Err(de::Error::custom(format!(
                "its curves hold more than the {MAX_MERGED_CURVE_POINTS} points a merge reads"
            ))),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::experiment::output_files::TRIALS_FILE;

    fn record(points: usize) -> TrialRecord {
        TrialRecord {
            run: "sweep".into(),
            point: 0,
            trial: 0,
            curve: (0..points as u64)
                .map(|t| (t, 0.5, 0.25, 0.1 * t as f64))
                .collect(),
            diverged_at: None,
        }
    }

    #[test]
    fn records_read_back_within_the_budget_and_are_refused_past_it() {
        let dir = tempfile::tempdir().expect("tempdir");
        let path = dir.path().join(TRIALS_FILE);
        let records = vec![record(3), record(5)];
        std::fs::write(&path, serde_json::to_vec(&records).expect("json")).expect("write");
        let mut budget = TrialBudget {
            records: 2,
            points: 8,
        };
        assert_eq!(
            read_trials(&path, 1 << 20, &mut budget).expect("reads"),
            records
        );
        assert_eq!((budget.records, budget.points), (0, 0));
        let mut budget = TrialBudget {
            records: 1,
            points: 100,
        };
        let e = read_trials(&path, 1 << 20, &mut budget).expect_err("one record too many");
        assert!(e.contains("more trials than their manifests"), "{e}");
        let mut budget = TrialBudget {
            records: 2,
            points: 7,
        };
        let e = read_trials(&path, 1 << 20, &mut budget).expect_err("one point too many");
        assert!(e.contains("more than the"), "{e}");
        let e = read_trials(&path, 10, &mut budget).expect_err("too large");
        assert!(e.contains("larger than 10 bytes"), "{e}");
        std::fs::write(&path, "[{\"run\": \"sweep\"").expect("write");
        let e = read_trials(&path, 1 << 20, &mut budget).expect_err("cut short");
        assert!(e.contains("does not read as a shard's"), "{e}");
    }
}
