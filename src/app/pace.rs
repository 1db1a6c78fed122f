//! How fast the window's learner goes, as a schedule of epochs over wall time.
//!
//! Flat out, a learner is past its first stages before anyone has looked. Paced, the epoch
//! grows on a schedule that starts slow and speeds up tenfold every so many seconds: epochs
//! are evenly spaced on a log axis at a steady frame rate, so orientation takes a few seconds
//! whatever the machine's speed, and late tuning does not take hours. A learner slower than
//! its schedule simply runs flat out until it catches up.
//!
//! An online learner's step is one sample, so the same schedules count samples: slow starts
//! at 2 samples/s, a movement of 25 samples takes seconds, and a steady 25 samples/s is one
//! movement a second.

use std::fmt;
use std::str::FromStr;

/// A schedule that starts at `start_per_sec` epochs/s and grows tenfold every
/// `tenfold_every_s` seconds: after t seconds, `start · T / ln 10 · (10^(t/T) − 1)` epochs.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pace {
    pub start_per_sec: f64,
    pub tenfold_every_s: f64,
}

impl Pace {
    fn scale(&self) -> f64 {
        self.start_per_sec * self.tenfold_every_s / std::f64::consts::LN_10
    }

    /// Epochs due `seconds` after the schedule's start.
    pub fn epochs_after(&self, seconds: f64) -> f64 {
        self.scale() * (10f64.powf(seconds.max(0.0) / self.tenfold_every_s) - 1.0)
    }

    /// Seconds after the schedule's start at which `epochs` are due (the inverse).
    pub fn seconds_to(&self, epochs: f64) -> f64 {
        self.tenfold_every_s * (1.0 + epochs.max(0.0) / self.scale()).log10()
    }
}

/// The 2-DOF height task (the default demo) leaves orientation after about 40 epochs and
/// starts tuning after about 300, and is seen to tune one doubling later: at `NORMAL` that is
/// about 4 s, 16 s and 22 s in.
pub const SLOW: Pace = Pace {
    start_per_sec: 2.0,
    tenfold_every_s: 30.0,
};
pub const NORMAL: Pace = Pace {
    start_per_sec: 8.0,
    tenfold_every_s: 25.0,
};
pub const FAST: Pace = Pace {
    start_per_sec: 40.0,
    tenfold_every_s: 10.0,
};

/// The fastest steady rate asked for, in epochs/s; above it "as fast as possible" is meant.
pub const MAX_STEADY_PER_SEC: f64 = 1e6;

/// How fast to learn.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Speed {
    /// Slow at first, then faster and faster (see [`Pace`]).
    Paced(Pace),
    /// A steady rate in epochs/s, from 1 to [`MAX_STEADY_PER_SEC`].
    EpochsPerSec(f64),
    /// As fast as the machine goes.
    Max,
}

impl Default for Speed {
    /// The window opens paced, so the stages take visible time.
    fn default() -> Self {
        Speed::Paced(NORMAL)
    }
}

/// What slow, normal and fast do, in words, from their numbers.
pub fn paces_in_words() -> String {
    let paces = [SLOW, NORMAL, FAST];
    let list = |f: fn(&Pace) -> f64| {
        let v: Vec<String> = paces.iter().map(|p| f(p).to_string()).collect();
        format!("{}, {} and {}", v[0], v[1], v[2])
    };
    format!(
        "slow, normal and fast start at {} epochs/s and speed up tenfold every {} s",
        list(|p| p.start_per_sec),
        list(|p| p.tenfold_every_s)
    )
}

/// What `babble gui --speed` accepts, for its help and its refusals.
pub fn speed_help() -> String {
    format!(
        "slow, normal, fast, max (as fast as possible), or a steady rate in epochs/s from 1 to \
         {MAX_STEADY_PER_SEC}; {}",
        paces_in_words()
    )
}

impl Speed {
    /// The named choices as `--speed` spells them, in the order the panel lists them.
    pub const NAMED: [(&'static str, Speed); 4] = [
        ("slow", Speed::Paced(SLOW)),
        ("normal", Speed::Paced(NORMAL)),
        ("fast", Speed::Paced(FAST)),
        ("max", Speed::Max),
    ];

    /// The word the panel shows for a named speed.
    pub fn label(word: &'static str) -> &'static str {
        if word == "max" {
            "as fast as possible"
        } else {
            word
        }
    }

    /// Epochs due `seconds` after the schedule's start (infinite flat out).
    pub fn epochs_after(&self, seconds: f64) -> f64 {
        match self {
            Speed::Paced(pace) => pace.epochs_after(seconds),
            Speed::EpochsPerSec(rate) => rate * seconds.max(0.0),
            Speed::Max => f64::INFINITY,
        }
    }

    /// Seconds after the schedule's start at which `epochs` are due (0 flat out).
    pub fn seconds_to(&self, epochs: f64) -> f64 {
        match self {
            Speed::Paced(pace) => pace.seconds_to(epochs),
            Speed::EpochsPerSec(rate) => epochs.max(0.0) / rate,
            Speed::Max => 0.0,
        }
    }

    /// How `--speed` spells it (and a screenshot's JSON records it); every speed `--speed`
    /// accepts parses back from it.
    pub fn spelling(&self) -> String {
        if let Some((word, _)) = Speed::NAMED.iter().find(|(_, s)| s == self) {
            return (*word).to_string();
        }
        match *self {
            Speed::Paced(p) => format!(
                "from {} epochs/s, tenfold every {} s",
                p.start_per_sec, p.tenfold_every_s
            ),
            Speed::EpochsPerSec(rate) => format!("{rate}"),
            Speed::Max => "max".into(),
        }
    }
}

impl fmt::Display for Speed {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.spelling())
    }
}

#[derive(Debug, thiserror::Error)]
#[error("speed {given:?}: give {}", speed_help())]
pub struct SpeedError {
    given: String,
}

impl FromStr for Speed {
    type Err = SpeedError;

    fn from_str(s: &str) -> Result<Self, Self::Err> {
        let refuse = || SpeedError {
            given: s.to_string(),
        };
        let given = s.trim().to_ascii_lowercase();
        if let Some((_, speed)) = Speed::NAMED.iter().find(|(word, _)| *word == given) {
            return Ok(*speed);
        }
        let rate: f64 = given.parse().map_err(|_| refuse())?;
        if (1.0..=MAX_STEADY_PER_SEC).contains(&rate) {
            Ok(Speed::EpochsPerSec(rate))
        } else {
            Err(refuse())
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_pace_starts_at_its_rate_and_grows_tenfold_per_period() {
        let p = NORMAL;
        // The first second goes at about the starting rate.
        let first = p.epochs_after(0.01) / 0.01;
        assert!((first - 8.0).abs() < 0.05, "{first}");
        // One period later the rate is ten times higher.
        let rate = |t: f64| (p.epochs_after(t + 1e-3) - p.epochs_after(t)) / 1e-3;
        assert!((rate(25.0) / rate(0.0) - 10.0).abs() < 0.01);
        for epochs in [0.0, 1.0, 42.0, 586.0, 1e6] {
            assert!((p.epochs_after(p.seconds_to(epochs)) - epochs).abs() < 1e-6 * epochs.max(1.0));
        }
    }

    #[test]
    fn normal_shows_the_height_tasks_stages_within_half_a_minute() {
        // Orientation ends near epoch 42 and tuning is seen from about epoch 586.
        let t = |e| NORMAL.seconds_to(e);
        assert!((2.0..=8.0).contains(&t(42.0)), "{}", t(42.0));
        assert!((15.0..=30.0).contains(&t(586.0)), "{}", t(586.0));
        // Later tuning does not take hours: a million epochs within two minutes.
        assert!(t(1e6) < 120.0, "{}", t(1e6));
        assert!(SLOW.seconds_to(42.0) > t(42.0) && FAST.seconds_to(42.0) < t(42.0));
    }

    #[test]
    fn the_window_page_states_the_paces_and_what_normal_shows() {
        let page = include_str!("../../docs/window.md").replace('\n', " ");
        let list = |f: fn(&Pace) -> f64| {
            let v: Vec<String> = [SLOW, NORMAL, FAST]
                .iter()
                .map(|p| f(p).to_string())
                .collect();
            format!("{}, {} and {}", v[0], v[1], v[2])
        };
        let stated = format!(
            "starting at {} epochs/s and ten times faster every {} s",
            list(|p| p.start_per_sec),
            list(|p| p.tenfold_every_s)
        );
        assert!(
            page.contains(&stated),
            "docs/window.md should say `{stated}`"
        );
        // The height task's stage epochs (a run of fig7-height, seed 1): orientation ends at
        // 42, tuning starts at 293 and is seen from 586.
        let at = |e: f64| NORMAL.seconds_to(e).round();
        let stated = format!(
            "orientation lasts about {} s, expansion runs until about {} s, and tuning shows \
             from about {} s",
            at(42.0),
            at(293.0),
            at(586.0)
        );
        assert!(
            page.contains(&stated),
            "docs/window.md should say `{stated}`"
        );
    }

    #[test]
    fn speeds_parse_from_words_and_rates() {
        assert_eq!("normal".parse::<Speed>().ok(), Some(Speed::Paced(NORMAL)));
        assert_eq!("Slow".parse::<Speed>().ok(), Some(Speed::Paced(SLOW)));
        assert_eq!("fast".parse::<Speed>().ok(), Some(Speed::Paced(FAST)));
        assert_eq!("max".parse::<Speed>().ok(), Some(Speed::Max));
        assert_eq!("30".parse::<Speed>().ok(), Some(Speed::EpochsPerSec(30.0)));
        for bad in ["0", "0.5", "2e6", "quick", "", "nan", "inf"] {
            let e = bad.parse::<Speed>().expect_err(bad).to_string();
            assert!(e.contains("slow, normal, fast, max"), "{e}");
        }
        for (name, speed) in Speed::NAMED {
            assert_eq!(
                speed.to_string().parse::<Speed>().ok(),
                Some(speed),
                "{name}"
            );
        }
        let steady = Speed::EpochsPerSec(30.0);
        assert_eq!(steady.to_string().parse::<Speed>().ok(), Some(steady));
        assert_eq!(Speed::default(), Speed::Paced(NORMAL));
        assert_eq!(
            paces_in_words(),
            "slow, normal and fast start at 2, 8 and 40 epochs/s and speed up tenfold every \
             30, 25 and 10 s"
        );
    }
}
