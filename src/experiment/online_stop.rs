//! When an online trial stops (`stop`): after its samples, at a mean error on X*, or when the
//! error has stopped falling; and the reason, as the summary gives it.

use serde::{Serialize, Serializer};

use super::curve::{CurvePoint, TrialResult};
use super::error::ConfigError;

/// Evaluations a plateau spans, and the share the error must fall by within them.
pub const PLATEAU_EVALUATIONS: usize = 10;
pub const PLATEAU_FALL: f64 = 0.01;

/// The rule `stop` names.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub enum StopRule {
    /// After `samples`.
    #[default]
    Samples,
    /// At the first evaluation whose mean error is at most this, metres.
    Error(f64),
    /// When the last `PLATEAU_EVALUATIONS` evaluations' best mean error is not
    /// `PLATEAU_FALL` below the best before them.
    Plateau,
}

impl StopRule {
    /// `samples`, `error=E` (E > 0, metres) or `plateau`.
    pub fn parse(key: &str, text: &str) -> Result<Self, ConfigError> {
        let bad = || {
            ConfigError::range(
                key,
                format!(
                    "expected \"samples\", \"error=E\" (a mean error in metres, > 0) or \
                     \"plateau\", got {text:?}"
                ),
            )
        };
        match text {
            "samples" => Ok(Self::Samples),
            "plateau" => Ok(Self::Plateau),
            _ => {
                let value = text.strip_prefix("error=").ok_or_else(bad)?;
                match value.trim().parse::<f64>() {
                    Ok(e) if e.is_finite() && e > 0.0 => Ok(Self::Error(e)),
                    _ => Err(bad()),
                }
            }
        }
    }

    /// Whether a trial whose curve is `curve` so far stops here.
    pub fn stops(&self, curve: &[CurvePoint]) -> bool {
        match *self {
            Self::Samples => false,
            Self::Error(target_m) => curve.last().is_some_and(|p| p.error.mean_m <= target_m),
            Self::Plateau => {
                let Some(split) = curve.len().checked_sub(PLATEAU_EVALUATIONS) else {
                    return false;
                };
                let best = |points: &[CurvePoint]| {
                    points
                        .iter()
                        .map(|p| p.error.mean_m)
                        .fold(f64::INFINITY, f64::min)
                };
                split > 0 && best(&curve[split..]) > (1.0 - PLATEAU_FALL) * best(&curve[..split])
            }
        }
    }

    /// Why `trial`, `samples` long unless stopped, ended.
    pub fn reason(&self, trial: &TrialResult, samples: u64) -> String {
        let Some(last) = trial.curve.last() else {
            return "no evaluation".into();
        };
        if let Some(at) = trial.diverged_at {
            return format!("diverged at sample {at}");
        }
        match *self {
            _ if last.samples >= samples => format!("samples: all {samples} learned from"),
            Self::Error(target_m) => format!(
                "error: {:.4} m ≤ {target_m} m at sample {}",
                last.error.mean_m, last.samples
            ),
            _ => format!(
                "plateau: not {} % lower over {PLATEAU_EVALUATIONS} evaluations, at sample {}",
                100.0 * PLATEAU_FALL,
                last.samples
            ),
        }
    }
}

impl std::fmt::Display for StopRule {
    fn fmt(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        match self {
            Self::Samples => f.write_str("samples"),
            Self::Error(e) => write!(f, "error={e}"),
            Self::Plateau => f.write_str("plateau"),
        }
    }
}

impl Serialize for StopRule {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        serializer.serialize_str(&self.to_string())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::engine::PerformanceError;

    fn curve(errors_m: &[f64]) -> Vec<CurvePoint> {
        errors_m
            .iter()
            .enumerate()
            .map(|(k, &mean_m)| CurvePoint {
                epoch: 100 * k as u64,
                samples: 100 * k as u64,
                error: PerformanceError {
                    mean_m,
                    rms_m: mean_m,
                },
                elapsed_secs: 0.0,
            })
            .collect()
    }

    #[test]
    fn rules_parse_print_and_stop_as_documented() {
        for text in ["samples", "error=0.01", "plateau"] {
            assert_eq!(StopRule::parse("stop", text).expect(text).to_string(), text);
        }
        for bad in ["error=0", "error=-1", "error=nan", "errors=0.1", "never"] {
            assert!(StopRule::parse("stop", bad).is_err(), "{bad}");
        }
        let error = StopRule::Error(0.01);
        assert!(!error.stops(&curve(&[0.2, 0.011])));
        assert!(error.stops(&curve(&[0.2, 0.01])));
        let falling: Vec<f64> = (0..30).map(|k| 1.0 / (k + 1) as f64).collect();
        assert!(!StopRule::Plateau.stops(&curve(&falling)));
        let mut flat = falling[..10].to_vec();
        flat.extend([0.5; 10]);
        assert!(StopRule::Plateau.stops(&curve(&flat)));
        assert!(
            !StopRule::Plateau.stops(&curve(&[0.5; 10])),
            "nothing before"
        );
    }
}
