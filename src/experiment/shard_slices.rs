//! What each shard of a plan must hold, and the check that it holds exactly that: its slice's
//! units by name in `shard.json`, and in `trials.json` each of its slice's trials once, nothing
//! else, each evaluated at the epochs its config gives (0, every `eval_every`, the last one),
//! up to where it diverged if it did.

use std::collections::{BTreeMap, BTreeSet};

use super::output_files::TRIALS_FILE;
use super::shard::{Part, ShardError, TrialRecord, assign};

/// One unit of work of a plan, as the merge plans it again.
pub struct PlannedUnit {
    /// Its name in `shard.json`.
    pub name: String,
    /// Its estimated cost, which decides its shard.
    pub cost: f64,
    /// The trial it runs, or None for a whole figure (whose files the shard holds instead).
    pub trial: Option<PlannedTrial>,
}

/// A trial a unit runs, and what its config says its record is.
pub struct PlannedTrial {
    /// A figure's ID, or `sweep`.
    pub run: &'static str,
    /// The index of its value in its sweep.
    pub point: usize,
    pub trial: usize,
    /// Its length and the steps between its evaluations (epochs, or samples online).
    pub epochs: u64,
    pub eval_every: u64,
    /// Whether it may end before its length without diverging (an online stop rule).
    pub may_stop_early: bool,
}

/// A trial's place in a plan: (run, value index, trial).
type TrialKey<'a> = (&'a str, usize, usize);

/// Checks that each of `parts` (as `shard::read_parts` gives them) holds its slice of `units`:
/// the units' names, and the trials' records.
pub fn check_slices(parts: &[Part], units: &[PlannedUnit]) -> Result<(), ShardError> {
    let count = parts
        .first()
        .ok_or(ShardError::NoParts)?
        .manifest
        .shard
        .count;
    let costs: Vec<f64> = units.iter().map(|u| u.cost).collect();
    let shard_of = assign(&costs, count);
    // Every trial of the plan, with its unit and shard.
    let trials: BTreeMap<TrialKey, (&PlannedUnit, &PlannedTrial, usize)> = units
        .iter()
        .zip(&shard_of)
        .filter_map(|(u, &s)| {
            let t = u.trial.as_ref()?;
            Some(((t.run, t.point, t.trial), (u, t, s)))
        })
        .collect();
    for part in parts {
        let index = part.manifest.shard.index;
        let slice: Vec<&PlannedUnit> = units
            .iter()
            .zip(&shard_of)
            .filter(|(_, s)| **s == index)
            .map(|(u, _)| u)
            .collect();
        if !slice.iter().map(|u| &u.name).eq(&part.manifest.units) {
            return Err(ShardError::WrongUnits {
                dir: part.dir.clone(),
                index,
                count,
            });
        }
        check_records(part, &slice, &trials).map_err(|what| ShardError::WrongTrials {
            file: part.dir.join(TRIALS_FILE),
            what,
        })?;
    }
    Ok(())
}

/// Why `part`'s records are not exactly the trials of its `slice`, if they are not.
fn check_records(
    part: &Part,
    slice: &[&PlannedUnit],
    trials: &BTreeMap<TrialKey, (&PlannedUnit, &PlannedTrial, usize)>,
) -> Result<(), String> {
    let spec = part.manifest.shard;
    let mut seen: BTreeSet<TrialKey> = BTreeSet::new();
    for record in &part.trials {
        let key = (record.run.as_str(), record.point, record.trial);
        let Some(&(unit, planned, shard)) = trials.get(&key) else {
            return Err(format!(
                "it holds a trial its plan does not run (run `{}`, value index {}, trial {})",
                short(&record.run),
                record.point,
                record.trial
            ));
        };
        if shard != spec.index {
            return Err(format!(
                "it holds trial `{}`, which is shard {shard}/{}'s, not shard {spec}'s",
                unit.name, spec.count
            ));
        }
        if !seen.insert(key) {
            return Err(format!("it holds trial `{}` twice", unit.name));
        }
        curve_fits(record, planned).map_err(|why| format!("trial `{}` {why}", unit.name))?;
    }
    let lacking = slice
        .iter()
        .filter_map(|u| u.trial.as_ref().map(|t| (u, t)))
        .find(|(_, t)| !seen.contains(&(t.run, t.point, t.trial)));
    match lacking {
        Some((unit, _)) => Err(format!(
            "it lacks trial `{}` of shard {spec}'s slice",
            unit.name
        )),
        None => Ok(()),
    }
}

/// Why `record` is not a curve of `planned`'s config, if it is not: evaluated at epoch 0, then
/// every `eval_every` epochs and at the last, and stopping early only where it diverged.
fn curve_fits(record: &TrialRecord, planned: &PlannedTrial) -> Result<(), String> {
    let (epochs, every) = (planned.epochs, planned.eval_every.max(1));
    let planned_at = |k: usize| (k as u64).saturating_mul(every).min(epochs);
    let evaluations = usize::try_from(epochs.div_ceil(every))
        .unwrap_or(usize::MAX)
        .saturating_add(1);
    let schedule = || {
        format!("its config evaluates at epoch 0, every {every} epochs and at the last, {epochs}")
    };
    if record.curve.len() > evaluations {
        return Err(format!(
            "has {} evaluations, more than the {evaluations} its config gives",
            record.curve.len()
        ));
    }
    for (k, &(epoch, mean_m, rms_m, elapsed_secs)) in record.curve.iter().enumerate() {
        if epoch != planned_at(k) {
            return Err(format!(
                "has its evaluation {} at epoch {epoch}, where {} (so at epoch {})",
                k + 1,
                schedule(),
                planned_at(k)
            ));
        }
        // Errors are distances and times are durations: neither is negative.
        if [mean_m, rms_m, elapsed_secs]
            .iter()
            .any(|v| v.is_nan() || *v < 0.0)
        {
            return Err(format!(
                "has a negative error or time at epoch {epoch}, where errors and times are ≥ 0"
            ));
        }
    }
    let Some(&(last, ..)) = record.curve.last() else {
        return Err("has no evaluation, where every trial is evaluated at epoch 0".into());
    };
    match record.diverged_at {
        None if record.curve.len() < evaluations && !planned.may_stop_early => Err(format!(
            "stops at epoch {last} without having diverged ({})",
            schedule()
        )),
        None => Ok(()),
        Some(at) if record.curve.len() == evaluations => Err(format!(
            "says it diverged at epoch {at}, yet it is evaluated to its last epoch, {epochs}"
        )),
        Some(at) => {
            let next = planned_at(record.curve.len());
            if last < at && at <= next {
                Ok(())
            } else {
                Err(format!(
                    "says it diverged at epoch {at}, where a curve that stops at epoch {last} \
                     diverged after it and by epoch {next}"
                ))
            }
        }
    }
}

/// `text` on one line and at most 60 characters, to name in a message.
fn short(text: &str) -> String {
    let line = super::error::one_line(text);
    match line.char_indices().nth(60) {
        Some((cut, _)) => format!("{}…", &line[..cut]),
        None => line,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn record(epochs: &[u64], diverged_at: Option<u64>) -> TrialRecord {
        TrialRecord {
            run: "sweep".into(),
            point: 0,
            trial: 0,
            curve: epochs.iter().map(|&e| (e, 0.5, 0.6, 0.01)).collect(),
            diverged_at,
        }
    }

    const PLANNED: PlannedTrial = PlannedTrial {
        run: "sweep",
        point: 0,
        trial: 0,
        epochs: 120,
        eval_every: 50,
        may_stop_early: false,
    };

    #[test]
    fn a_curve_fits_its_schedule_up_to_where_it_diverged() {
        assert!(curve_fits(&record(&[0, 50, 100, 120], None), &PLANNED).is_ok());
        // Diverged after the last evaluation and by the next one.
        assert!(curve_fits(&record(&[0, 50], Some(51)), &PLANNED).is_ok());
        assert!(curve_fits(&record(&[0, 50], Some(100)), &PLANNED).is_ok());
        assert!(curve_fits(&record(&[0, 50, 100], Some(120)), &PLANNED).is_ok());
        assert!(curve_fits(&record(&[0], Some(1)), &PLANNED).is_ok());
        for (epochs, diverged_at) in [
            (&[0, 50, 100][..], None),
            (&[0, 50, 100, 120, 120], None),
            (&[0, 50, 100, 150], None),
            (&[7, 57, 107, 127], None),
            (&[], None),
            (&[0, 50], Some(50)),
            (&[0, 50], Some(101)),
            (&[0, 50, 100, 120], Some(120)),
        ] {
            assert!(
                curve_fits(&record(epochs, diverged_at), &PLANNED).is_err(),
                "{epochs:?} {diverged_at:?}"
            );
        }
        let mut negative = record(&[0, 50, 100, 120], None);
        negative.curve[2].1 = -1.0;
        assert!(curve_fits(&negative, &PLANNED).is_err());
    }

    #[test]
    fn a_trial_with_a_stop_rule_may_end_early_on_its_schedule() {
        let stopping = PlannedTrial {
            may_stop_early: true,
            ..PLANNED
        };
        assert!(curve_fits(&record(&[0, 50], None), &stopping).is_ok());
        assert!(curve_fits(&record(&[0, 50], None), &PLANNED).is_err());
        assert!(curve_fits(&record(&[0, 60], None), &stopping).is_err());
    }
}
