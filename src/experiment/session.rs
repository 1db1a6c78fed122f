//! A saved session: one TOML file holding the config (every key, as `babble run --config`
//! takes it) and, in its `[session]` table, the learner's state (epoch, model, random stream
//! position), its learning curve and the models of the moments its history kept; an online
//! learner's, in `[session.online]`, also its movement, exploration walk, previous sample and
//! goal chooser (its epoch counting samples). Loaded, the learner goes on exactly as it would
//! have.

use thiserror::Error;

use super::config::Config;
use super::config_source::SESSION_TABLE;
use super::error::ConfigError;
use super::learning::Learning;
use super::online_record::OnlineRecord;
use super::record::RecordedTrial;
use super::stepped_trial::{SteppedTrial, TrialState};
use crate::engine::learn::learner::LearnerState;
use crate::engine::learn::online::online_learner::OnlineLearner;
use crate::engine::learn::online::online_state::{OnlineMotion, OnlineState};
use crate::engine::{Learner, PerformanceError, Snapshot};

/// The largest session file read.
pub const FILE_LIMIT_BYTES: u64 = super::config_source::SESSION_FILE_LIMIT_BYTES;

/// The most moments a session file may hold: the window saves at most the 240 its history
/// keeps, so a file with more was not saved by it and is refused rather than loaded in part.
pub const MOMENTS_LIMIT: usize = 1000;

/// The trial a window's learner runs, which a session restores.
const TRIAL: u64 = 0;

/// How many moments, and about how much memory of them, loading a session builds at most.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct MomentBound {
    pub count: usize,
    pub bytes: usize,
}

#[derive(Debug, Error)]
pub enum SessionError {
    #[error(transparent)]
    Config(#[from] ConfigError),
    #[error("{origin}: not a babble session: {why}")]
    Malformed { origin: String, why: String },
}

#[derive(Clone, Debug, PartialEq)]
pub struct Session {
    pub config: Config,
    /// The learner's steps (epochs, or samples online), model and random stream.
    pub state: LearnerState,
    /// An online learner's movement, walk, previous sample and goal chooser.
    pub online: Option<OnlineMotion>,
    pub curve: Vec<(u64, PerformanceError)>,
    /// Earlier moments to scrub back to: each epoch and its model's parameters.
    pub moments: Vec<(u64, Vec<f64>)>,
}

/// A trial a session can be made of.
pub trait SavedTrial {
    fn trial_state(&self) -> TrialState;
    fn curve(&self) -> &[(u64, PerformanceError)];
}

impl SavedTrial for RecordedTrial {
    fn trial_state(&self) -> TrialState {
        TrialState::Batch(self.learner().state())
    }

    fn curve(&self) -> &[(u64, PerformanceError)] {
        self.history()
    }
}

impl SavedTrial for SteppedTrial {
    fn trial_state(&self) -> TrialState {
        self.state()
    }

    fn curve(&self) -> &[(u64, PerformanceError)] {
        self.history()
    }
}

impl Session {
    /// The session of a window's learner: `config` and `trial` as they are now.
    pub fn of(config: &Config, trial: &impl SavedTrial) -> Self {
        Self::new(config, trial.trial_state(), trial.curve().to_vec())
    }

    /// The session of a learner of `config` at `state` with its `curve`.
    pub fn new(config: &Config, state: TrialState, curve: Vec<(u64, PerformanceError)>) -> Self {
        let (state, online) = match state {
            TrialState::Batch(state) => (state, None),
            TrialState::Online(state) => {
                let OnlineState {
                    samples,
                    stream_position,
                    model,
                    motion,
                } = *state;
                let state = LearnerState {
                    epoch: samples,
                    parameters: model,
                    stream_position,
                    diverged_at: None,
                };
                (state, Some(motion))
            }
        };
        Self {
            config: config.clone(),
            state,
            online,
            curve,
            moments: Vec::new(),
        }
    }

    /// With the moments of `kept` (a window's history, oldest first) to scrub back to; an
    /// online learner's session keeps none (a moment would need its movement too).
    pub fn with_moments(mut self, kept: &[impl AsRef<Snapshot>]) -> Self {
        if self.config.learning == Learning::Online {
            return self;
        }
        self.moments = kept
            .iter()
            .map(|s| (s.as_ref().epoch, s.as_ref().model.parameters().to_vec()))
            .collect();
        self
    }

    /// The moments before `before_epoch` as snapshots, each drawn with the session's settings
    /// (the ones its learner had when saved) and without samples, which a session does not
    /// hold. Built newest first, and only as many as `bound` allows, since each holds its own
    /// copy of the curve up to its epoch. A moment whose model does not fit is left out.
    pub fn moment_snapshots(&self, before_epoch: u64, bound: MomentBound) -> Vec<Snapshot> {
        let mut built = Vec::new();
        if self.config.learning == Learning::Online {
            return built;
        }
        let mut bytes = 0usize;
        for (epoch, weights) in self.moments.iter().rev() {
            if built.len() >= bound.count {
                break;
            }
            if *epoch >= before_epoch {
                continue;
            }
            let until = self.curve.partition_point(|(t, _)| t <= epoch);
            let footprint = std::mem::size_of::<Snapshot>()
                + std::mem::size_of::<f64>() * weights.len()
                + std::mem::size_of::<(u64, PerformanceError)>() * until;
            if bytes.saturating_add(footprint) > bound.bytes {
                break;
            }
            let state = LearnerState {
                epoch: *epoch,
                parameters: weights.clone(),
                stream_position: 0,
                diverged_at: None,
            };
            let Some(learner) = Learner::resume(
                self.config.learner_params(),
                self.config.seed,
                TRIAL,
                &state,
            ) else {
                continue;
            };
            bytes += footprint;
            built.push(Snapshot::capture(&learner, &self.curve[..until]));
        }
        built.reverse();
        built
    }

    pub fn to_toml(&self) -> String {
        let mut table = toml::Table::new();
        let int = |v: u64| toml::Value::Integer(i64::try_from(v).unwrap_or(i64::MAX));
        table.insert("epoch".into(), int(self.state.epoch));
        // 68 bits: more than TOML's integers hold.
        table.insert(
            "stream_position".into(),
            toml::Value::String(self.state.stream_position.to_string()),
        );
        if let Some(at) = self.state.diverged_at {
            table.insert("diverged_at".into(), int(at));
        }
        let floats =
            |v: &[f64]| toml::Value::Array(v.iter().map(|x| toml::Value::Float(*x)).collect());
        table.insert("weights".into(), floats(&self.state.parameters));
        let curve = self
            .curve
            .iter()
            .map(|(epoch, e)| {
                toml::Value::Array(vec![
                    int(*epoch),
                    toml::Value::Float(e.mean_m),
                    toml::Value::Float(e.rms_m),
                ])
            })
            .collect();
        table.insert("curve".into(), toml::Value::Array(curve));
        let moments = self
            .moments
            .iter()
            .map(|(epoch, weights)| {
                let mut moment = toml::Table::new();
                moment.insert("epoch".into(), int(*epoch));
                moment.insert("weights".into(), floats(weights));
                toml::Value::Table(moment)
            })
            .collect();
        table.insert("moments".into(), toml::Value::Array(moments));
        if let Some(motion) = &self.online
            && let Ok(value) = toml::Value::try_from(motion)
        {
            table.insert("online".into(), value);
        }
        let mut outer = toml::Table::new();
        outer.insert(SESSION_TABLE.into(), toml::Value::Table(table));
        let state = toml::to_string(&outer).unwrap_or_default();
        format!(
            "# A babble session: `babble gui --session FILE` goes on from it; `babble run --config \
             FILE` runs its config from the start.\n{}\n{state}",
            self.config.to_toml()
        )
    }

    /// Reads a session; `origin` names the text in errors.
    pub fn from_toml(text: &str, origin: &str) -> Result<Self, SessionError> {
        let malformed = |why: &str| SessionError::Malformed {
            origin: origin.to_string(),
            why: why.to_string(),
        };
        let mut table: toml::Table = text
            .parse()
            .map_err(|e: toml::de::Error| malformed(&e.message().replace('\n', " ")))?;
        let Some(toml::Value::Table(state)) = table.remove(SESSION_TABLE) else {
            return Err(malformed(
                "it has no [session] table (a config file alone?)",
            ));
        };
        let config = Config::from_table(&table)?;
        let count = |key: &str| -> Result<u64, SessionError> {
            match state.get(key) {
                Some(toml::Value::Integer(v)) if *v >= 0 => Ok(*v as u64),
                _ => Err(malformed(&format!(
                    "session.{key} must be a whole number ≥ 0"
                ))),
            }
        };
        let epoch = count("epoch")?;
        let diverged_at = state
            .get("diverged_at")
            .map(|_| count("diverged_at"))
            .transpose()?;
        let stream_position = match state.get("stream_position") {
            Some(toml::Value::String(s)) => s.parse::<u128>().ok(),
            _ => None,
        }
        .ok_or_else(|| malformed("session.stream_position must be a whole number in quotes"))?;
        let number = |v: &toml::Value| match v {
            toml::Value::Float(x) => Some(*x),
            toml::Value::Integer(i) => Some(*i as f64),
            _ => None,
        };
        let weights = match state.get("weights") {
            Some(toml::Value::Array(a)) => a.iter().map(number).collect::<Option<Vec<f64>>>(),
            _ => None,
        }
        .ok_or_else(|| malformed("session.weights must be a list of numbers"))?;
        let curve = match state.get("curve") {
            Some(toml::Value::Array(rows)) => rows
                .iter()
                .map(|row| match row.as_array().map(Vec::as_slice) {
                    Some([toml::Value::Integer(t), mean, rms]) if *t >= 0 => Some((
                        *t as u64,
                        PerformanceError {
                            mean_m: number(mean)?,
                            rms_m: number(rms)?,
                        },
                    )),
                    _ => None,
                })
                .collect::<Option<Vec<_>>>(),
            _ => None,
        }
        .ok_or_else(|| malformed("session.curve must be a list of [epoch, mean_m, rms_m]"))?;
        let numbers = |v: Option<&toml::Value>| match v {
            Some(toml::Value::Array(a)) => a.iter().map(number).collect::<Option<Vec<f64>>>(),
            _ => None,
        };
        let moments = match state.get("moments") {
            None => Some(Vec::new()),
            Some(toml::Value::Array(list)) if list.len() > MOMENTS_LIMIT => {
                return Err(malformed(&format!(
                    "session.moments holds {} moments, more than the {MOMENTS_LIMIT} a session \
                     holds",
                    list.len()
                )));
            }
            Some(toml::Value::Array(list)) => list
                .iter()
                .map(|m| match m.get("epoch") {
                    Some(toml::Value::Integer(t)) if *t >= 0 => {
                        Some((*t as u64, numbers(m.get("weights"))?))
                    }
                    _ => None,
                })
                .collect(),
            Some(_) => None,
        }
        .ok_or_else(|| malformed("session.moments must be a list of { epoch, weights }"))?;
        let online = match state.get("online") {
            None => None,
            Some(value) => Some(
                value
                    .clone()
                    .try_into::<OnlineMotion>()
                    .map_err(|e| malformed(&format!("session.online: {}", e.message())))?,
            ),
        };
        match (config.learning, &online) {
            (Learning::Online, None) => {
                return Err(malformed(
                    "its config learns online but it has no [session.online] table",
                ));
            }
            (Learning::Batch, Some(_)) => {
                return Err(malformed(
                    "it has a [session.online] table but its config learns batch",
                ));
            }
            _ => {}
        }
        Ok(Self {
            config,
            online,
            state: LearnerState {
                epoch,
                parameters: weights,
                stream_position,
                diverged_at,
            },
            curve,
            moments,
        })
    }

    /// The learner as it was saved, with its curve. `origin` names the session in errors.
    pub fn trial(&self, origin: &str) -> Result<SteppedTrial, SessionError> {
        if let Some(motion) = &self.online {
            return self.online_trial(motion, origin);
        }
        let learner = Learner::resume(
            self.config.learner_params(),
            self.config.seed,
            TRIAL,
            &self.state,
        )
        .ok_or_else(|| SessionError::Malformed {
            origin: origin.to_string(),
            why: format!(
                "its model has {} numbers, which its config's model does not",
                self.state.parameters.len()
            ),
        })?;
        Ok(SteppedTrial::batch(
            &self.config,
            RecordedTrial::resume(learner, self.curve.clone()),
        ))
    }

    fn online_trial(
        &self,
        motion: &OnlineMotion,
        origin: &str,
    ) -> Result<SteppedTrial, SessionError> {
        let state = OnlineState {
            samples: self.state.epoch,
            stream_position: self.state.stream_position,
            model: self.state.parameters.clone(),
            motion: motion.clone(),
        };
        let learner = OnlineLearner::resume(
            self.config.online_params(),
            self.config.seed,
            TRIAL,
            self.config.goal_selection.unwrap_or_default(),
            &state,
        )
        .map_err(|e| SessionError::Malformed {
            origin: origin.to_string(),
            why: e.to_string(),
        })?;
        Ok(SteppedTrial::Online(Box::new(OnlineRecord::resume(
            &self.config,
            learner,
            self.curve.clone(),
        ))))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::experiment::ConfigSource;

    const UNBOUNDED: MomentBound = MomentBound {
        count: usize::MAX,
        bytes: usize::MAX,
    };

    /// A long run's curve with more moments than the window keeps: loading builds only what
    /// the bound allows, newest first, so the curve is not copied once per moment.
    #[test]
    fn loading_many_moments_of_a_long_curve_stays_within_the_bound() {
        let config = ConfigSource::preset("fig7-height", &[])
            .load()
            .expect("preset");
        let trial = RecordedTrial::new(&config, TRIAL);
        let mut session = Session::of(&config, &trial);
        let point = PerformanceError {
            mean_m: 0.1,
            rms_m: 0.2,
        };
        session.curve = (0..150_000).map(|t| (t, point)).collect();
        let weights = trial.learner().model().parameters().to_vec();
        session.moments = (0..MOMENTS_LIMIT as u64)
            .map(|i| (i * 150, weights.clone()))
            .collect();
        let bound = MomentBound {
            count: 239,
            bytes: 64 << 20,
        };
        let built = session.moment_snapshots(u64::MAX, bound);
        let points: usize = built.iter().map(|s| s.history.len()).sum();
        assert!(
            !built.is_empty() && built.len() <= bound.count,
            "{}",
            built.len()
        );
        let point_bytes = std::mem::size_of::<(u64, PerformanceError)>();
        assert!(
            points * point_bytes <= bound.bytes,
            "{points} curve points held"
        );
        let newest = session.moments.last().expect("moments").0;
        assert_eq!(
            built.last().map(|s| s.epoch),
            Some(newest),
            "the newest stays"
        );
        assert!(
            built.windows(2).all(|w| w[0].epoch < w[1].epoch),
            "oldest first"
        );
        let before = session.moment_snapshots(300, bound);
        assert_eq!(before.iter().map(|s| s.epoch).collect::<Vec<_>>(), [0, 150]);
    }

    #[test]
    fn a_session_with_more_moments_than_a_session_holds_is_refused() {
        let config = ConfigSource::preset("fig7-height", &[])
            .load()
            .expect("preset");
        let mut session = Session::of(&config, &RecordedTrial::new(&config, TRIAL));
        session.moments = (0..=MOMENTS_LIMIT as u64).map(|i| (i, vec![0.0])).collect();
        let e = Session::from_toml(&session.to_toml(), "big.toml").expect_err("too many");
        let e = e.to_string();
        assert!(
            e.contains("big.toml") && e.contains(&MOMENTS_LIMIT.to_string()),
            "{e}"
        );
        session.moments.pop();
        assert!(Session::from_toml(&session.to_toml(), "ok.toml").is_ok());
    }

    /// Saved at epoch 40 and loaded, the learner reaches epoch 90 with the very numbers of the
    /// learner that never stopped.
    #[test]
    fn a_loaded_session_goes_on_bit_for_bit() {
        for (preset, sets) in [
            ("fig7-height", &[][..]),
            ("fig8-position", &["solver=least-squares"][..]),
        ] {
            let config = ConfigSource::preset(preset, sets).load().expect("preset");
            let mut through = RecordedTrial::new(&config, TRIAL);
            through.advance_to(90);
            let mut saved = RecordedTrial::new(&config, TRIAL);
            saved.advance_to(40);
            let mut kept = Vec::new();
            for epoch in [0, 10, 25] {
                let mut t = RecordedTrial::new(&config, TRIAL);
                t.advance_to(epoch);
                kept.push(std::sync::Arc::new(t.snapshot()));
            }
            let text = Session::of(&config, &saved).with_moments(&kept).to_toml();
            let session = Session::from_toml(&text, "test").expect("a session");
            assert_eq!(session.config, config);
            assert_eq!(session.curve, saved.history());
            let moments = session.moment_snapshots(u64::MAX, UNBOUNDED);
            assert_eq!(moments.len(), kept.len());
            for (moment, original) in moments.iter().zip(&kept) {
                assert_eq!(moment.epoch, original.epoch);
                assert_eq!(moment.model, original.model, "{preset} at {}", moment.epoch);
                assert_eq!(moment.error, original.error);
                assert!(moment.samples.is_empty(), "a session holds no samples");
            }
            let mut loaded = session.trial("test").expect("resumes");
            assert_eq!(loaded.steps(), 40);
            loaded.advance_to(90);
            assert_eq!(
                loaded.snapshot().model.parameters(),
                through.learner().model().parameters(),
                "{preset}"
            );
            assert_eq!(loaded.history(), through.history(), "{preset}");
        }
    }

    #[test]
    fn a_session_is_a_config_babble_run_takes() {
        let config = ConfigSource::preset("fig7-height", &[])
            .load()
            .expect("preset");
        let mut trial = RecordedTrial::new(&config, TRIAL);
        trial.advance_to(5);
        let dir = tempfile::tempdir().expect("tempdir");
        let path = dir.path().join("s.toml");
        std::fs::write(&path, Session::of(&config, &trial).to_toml()).expect("write");
        let loaded = ConfigSource {
            file: Some(path),
            ..Default::default()
        }
        .load()
        .expect("a config");
        assert_eq!(loaded, config);
    }

    #[test]
    fn a_config_alone_or_a_model_of_another_size_is_refused_by_name() {
        let config = ConfigSource::preset("fig7-height", &[])
            .load()
            .expect("preset");
        let e = Session::from_toml(&config.to_toml(), "plain.toml").expect_err("no state");
        assert!(e.to_string().contains("plain.toml") && e.to_string().contains("[session]"));
        let trial = RecordedTrial::new(&config, TRIAL);
        let mut session = Session::of(&config, &trial);
        session.state.parameters.pop();
        let e = session.trial("short.toml").err().expect("wrong size");
        assert!(e.to_string().contains("short.toml"), "{e}");
    }

    /// An online learner saved mid-movement and loaded goes on with the very numbers of the
    /// one that never stopped: its map, walk, movement, previous sample, goal memory and
    /// random stream all come back.
    #[test]
    fn a_loaded_online_session_goes_on_bit_for_bit() {
        for sets in [
            &["learning=online"][..],
            &[
                "learning=online",
                "goal_selection=error",
                "noise_effector_m=0.005",
            ][..],
            &["learning=online", "inverse_model=polynomial"][..],
        ] {
            let config = ConfigSource::preset("fig8-position", sets)
                .load()
                .expect("preset");
            let mut through = SteppedTrial::new(&config, TRIAL);
            through.advance_to(1700);
            let mut saved = SteppedTrial::new(&config, TRIAL);
            saved.advance_to(1013);
            let text = Session::of(&config, &saved).to_toml();
            let session = Session::from_toml(&text, "online.toml").expect("a session");
            assert_eq!(session.config, config);
            assert_eq!(session.state.epoch, 1013);
            let mut loaded = session.trial("online.toml").expect("resumes");
            assert_eq!(loaded.state(), saved.state(), "{sets:?}");
            loaded.advance_to(1700);
            assert_eq!(loaded.state(), through.state(), "{sets:?}");
            assert_eq!(loaded.history(), through.history(), "{sets:?}");
        }
    }

    #[test]
    fn a_corrupt_online_session_is_refused_by_name() {
        let config = ConfigSource::preset("fig8-position", &["learning=online"])
            .load()
            .expect("preset");
        let mut trial = SteppedTrial::new(&config, TRIAL);
        trial.advance_to(300);
        let text = Session::of(&config, &trial).to_toml();
        assert!(text.contains("[session.online]"), "{text}");
        let refused = |text: &str| -> String {
            match Session::from_toml(text, "bad.toml") {
                Err(e) => e.to_string(),
                Ok(session) => match session.trial("bad.toml") {
                    Err(e) => e.to_string(),
                    Ok(_) => String::new(),
                },
            }
        };
        let mut without = Session::of(&config, &trial);
        without.online = None;
        let table_gone = without.to_toml();
        let walk_short = text.replacen("walk_b = [", "walk_b = [0.5, ", 1);
        let movement_odd = text.replacen("kind = \"", "kind = \"sideways-", 1);
        for (bad, says) in [
            (table_gone, "no [session.online]"),
            (walk_short, "walk_b"),
            (movement_odd, "session.online"),
        ] {
            let e = refused(&bad);
            assert!(e.contains("bad.toml") && e.contains(says), "{says}: {e}");
            assert_eq!(e.lines().count(), 1, "{e}");
        }
        let batch = ConfigSource::preset("fig8-position", &[])
            .load()
            .expect("preset");
        let with_batch_config = text.replace(&config.to_toml(), &batch.to_toml());
        assert!(refused(&with_batch_config).contains("learns batch"));
    }
}
