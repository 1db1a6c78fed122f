//! Sample weights along a path (eqs. 9–11): direction × efficiency, or the factors a
//! [`Weighting`] names.
//!
//! Each sample t ≥ 1 is compared with its predecessor t − 1 on the same path:
//! - direction (eq. 9): w_dir = ½ (1 + cos ∠(x*_t − x*_{t−1}, x_t − x_{t−1}));
//! - efficiency (eq. 10): w_eff = ‖x_t − x_{t−1}‖ / ‖q_t − q_{t−1}‖;
//! - weight (eq. 11): w = w_dir · w_eff.
//!
//! Edge cases, chosen so that a sample never gains weight from information it does not have:
//! - the **first sample of a path** has no predecessor, so neither its direction nor its
//!   efficiency can be observed: it gets weight 0 (it still shapes its successor's weight);
//! - joints that did not move (‖Δq‖ = 0) give w_eff = 0;
//! - if the observed effector did not move, the angle is undefined, but w_eff = 0 already;
//! - if the intended motion is zero (two equal consecutive targets), no direction is intended:
//!   w_dir = ½, the value for a motion orthogonal to the intended one.

/// eq. (9): ½ (1 + cos of the angle between intended and observed motion).
#[inline]
pub fn direction_weight(intended: &[f64], observed: &[f64]) -> f64 {
    let (mut dot, mut ii, mut oo) = (0.0, 0.0, 0.0);
    for (a, b) in intended.iter().zip(observed) {
        dot += a * b;
        ii += a * a;
        oo += b * b;
    }
    let norms = (ii * oo).sqrt();
    if norms > 0.0 {
        0.5 * (1.0 + (dot / norms).clamp(-1.0, 1.0))
    } else {
        0.5
    }
}

/// eq. (10): effector motion per joint motion; 0 when the joints did not move.
#[inline]
pub fn efficiency_weight(observed: &[f64], commanded: &[f64]) -> f64 {
    let dx: f64 = observed.iter().map(|d| d * d).sum::<f64>().sqrt();
    let dq: f64 = commanded.iter().map(|d| d * d).sum::<f64>().sqrt();
    if dq > 0.0 { dx / dq } else { 0.0 }
}

/// eq. (11): w = w_dir · w_eff, with w_dir of eq. (9) and w_eff of eq. (10), for a sample whose
/// target moved by `intended`, its effector by `moved` and its joints by `turned` since the
/// sample before it on its path.
#[inline]
pub fn sample_weight(intended: &[f64], moved: &[f64], turned: &[f64]) -> f64 {
    direction_weight(intended, moved) * efficiency_weight(moved, turned)
}

/// A factor of eq. (11).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum WeightFactor {
    /// w_dir (eq. 9): how well the observed motion followed the intended one.
    Direction,
    /// w_eff (eq. 10): effector motion per joint motion.
    Efficiency,
}

/// What `weighting` may list, as `babble keys` states it.
pub const WEIGHT_FACTOR_NAMES: &str = "\"direction\" (eq. 9), \"efficiency\" (eq. 10); [] for none";

impl WeightFactor {
    /// Every factor, in the order a weighting lists and multiplies them.
    pub const ALL: [WeightFactor; 2] = [WeightFactor::Direction, WeightFactor::Efficiency];

    /// The factor's name in `weighting`.
    pub fn name(self) -> &'static str {
        match self {
            WeightFactor::Direction => "direction",
            WeightFactor::Efficiency => "efficiency",
        }
    }

    /// This factor of a sample whose target moved by `intended`, its effector by `moved` and
    /// its joints by `turned` since the sample before it.
    pub fn of(self, intended: &[f64], moved: &[f64], turned: &[f64]) -> f64 {
        match self {
            WeightFactor::Direction => direction_weight(intended, moved),
            WeightFactor::Efficiency => efficiency_weight(moved, turned),
        }
    }

    fn bit(self) -> u8 {
        1 << self as u8
    }
}

/// Which factors of eq. (11) weight a goal-babbling sample: by default the paper's product of
/// all of them; leaving one out shows what it does. A path's first sample weighs 0 whatever
/// the factors, and the home sample 1 (eq. 12).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Weighting {
    factors: u8,
}

impl Default for Weighting {
    fn default() -> Self {
        Self::PAPER
    }
}

impl Weighting {
    /// w = w_dir · w_eff (eq. 11).
    pub const PAPER: Weighting = Weighting { factors: 0b11 };

    /// The weighting by `names` (as `weighting` lists them), or why they are not one.
    pub fn from_names(names: &[String]) -> Result<Self, String> {
        let mut factors = 0;
        for name in names {
            let factor = WeightFactor::ALL
                .into_iter()
                .find(|f| f.name() == name)
                .ok_or_else(|| {
                    format!("`{name}` is not a weight factor; allowed: {WEIGHT_FACTOR_NAMES}")
                })?;
            if factors & factor.bit() != 0 {
                return Err(format!("`{name}` is listed twice"));
            }
            factors |= factor.bit();
        }
        Ok(Self { factors })
    }

    /// This weighting with `factor` in it or not.
    pub fn with(self, factor: WeightFactor, included: bool) -> Self {
        let factors = if included {
            self.factors | factor.bit()
        } else {
            self.factors & !factor.bit()
        };
        Self { factors }
    }

    /// Whether `factor` weights the samples.
    pub fn has(self, factor: WeightFactor) -> bool {
        self.factors & factor.bit() != 0
    }

    /// The factors, in [`WeightFactor::ALL`]'s order.
    pub fn factors(self) -> impl Iterator<Item = WeightFactor> {
        WeightFactor::ALL.into_iter().filter(move |&f| self.has(f))
    }

    /// The product of the factors (1 for none): eq. (11) for [`Weighting::PAPER`], bit for bit
    /// [`sample_weight`].
    pub fn weight(self, intended: &[f64], moved: &[f64], turned: &[f64]) -> f64 {
        self.factors()
            .fold(1.0, |w, factor| w * factor.of(intended, moved, turned))
    }
}

impl serde::Serialize for Weighting {
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        serializer.collect_seq(self.factors().map(WeightFactor::name))
    }
}

/// Δx*_t = x*_t − x*_{t−1} for t ≥ 1, n values per step (0 for t = 0).
pub fn target_steps(targets: &[f64], n: usize, out: &mut Vec<f64>) {
    out.clear();
    out.resize(n, 0.0);
    for pair in targets.windows(2 * n).step_by(n) {
        out.extend((0..n).map(|k| pair[n + k] - pair[k]));
    }
}

/// 1/‖x*_t − x*_{t−1}‖ for t ≥ 1 (0 for t = 0 and where consecutive targets are equal).
pub fn inverse_target_steps(targets: &[f64], n: usize, out: &mut Vec<f64>) {
    out.clear();
    out.push(0.0);
    for pair in targets.windows(2 * n).step_by(n) {
        let d2: f64 = (0..n).map(|k| (pair[n + k] - pair[k]).powi(2)).sum();
        out.push(if d2 > 0.0 { 1.0 / d2.sqrt() } else { 0.0 });
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// eq. (11) along a path, one sample after another, for the hand-computed cases.
    #[derive(Clone, Debug, Default)]
    pub struct PathWeigher {
        previous_target: Vec<f64>,
        previous_observed: Vec<f64>,
        previous_command: Vec<f64>,
        has_previous: bool,
        d_target: Vec<f64>,
        d_observed: Vec<f64>,
        d_command: Vec<f64>,
    }

    impl PathWeigher {
        pub fn new(inputs: usize, joints: usize) -> Self {
            Self {
                previous_target: vec![0.0; inputs],
                previous_observed: vec![0.0; inputs],
                previous_command: vec![0.0; joints],
                has_previous: false,
                d_target: vec![0.0; inputs],
                d_observed: vec![0.0; inputs],
                d_command: vec![0.0; joints],
            }
        }

        /// Starts a new path: the next sample is a first sample.
        pub fn restart(&mut self) {
            self.has_previous = false;
        }

        /// Weight of the sample (target, observed effector, observed command) following the
        /// previous one; remembers it for the next call.
        #[inline]
        pub fn weigh(&mut self, target: &[f64], observed: &[f64], command: &[f64]) -> f64 {
            let weight = if self.has_previous {
                diff(target, &self.previous_target, &mut self.d_target);
                diff(observed, &self.previous_observed, &mut self.d_observed);
                diff(command, &self.previous_command, &mut self.d_command);
                sample_weight(&self.d_target, &self.d_observed, &self.d_command)
            } else {
                0.0
            };
            self.previous_target.copy_from_slice(target);
            self.previous_observed.copy_from_slice(observed);
            self.previous_command.copy_from_slice(command);
            self.has_previous = true;
            weight
        }
    }

    #[inline]
    fn diff(a: &[f64], b: &[f64], out: &mut [f64]) {
        for ((o, x), y) in out.iter_mut().zip(a).zip(b) {
            *o = x - y;
        }
    }

    fn close(a: f64, b: f64) -> bool {
        (a - b).abs() < 1e-12
    }

    #[test]
    fn same_direction_is_one_opposite_is_zero() {
        assert!(close(direction_weight(&[1.0, 0.0], &[3.0, 0.0]), 1.0));
        assert!(close(direction_weight(&[1.0, 0.0], &[-0.2, 0.0]), 0.0));
        assert!(close(direction_weight(&[0.5], &[0.1]), 1.0));
        assert!(close(direction_weight(&[0.5], &[-0.1]), 0.0));
        // 90° gives one half, 60° gives ¾.
        assert!(close(direction_weight(&[1.0, 0.0], &[0.0, 2.0]), 0.5));
        let sixty = [0.5, 3f64.sqrt() / 2.0];
        assert!(close(direction_weight(&[1.0, 0.0], &sixty), 0.75));
    }

    #[test]
    fn efficiency_is_effector_motion_per_joint_motion() {
        assert!(close(efficiency_weight(&[0.3, 0.4], &[1.0, 0.0, 0.0]), 0.5));
        // Joints move, effector does not: a redundancy manifold, weight 0.
        assert!(close(efficiency_weight(&[0.0, 0.0], &[0.2, -0.2]), 0.0));
        // Nothing moves at all.
        assert!(close(efficiency_weight(&[0.0], &[0.0, 0.0]), 0.0));
    }

    #[test]
    fn path_weights_hand_computed() {
        let mut w = PathWeigher::new(1, 2);
        // First sample of a path: no predecessor, weight 0.
        assert_eq!(w.weigh(&[0.0], &[0.0], &[0.0, 0.0]), 0.0);
        // Intended +0.1, observed +0.05, joints moved by (0.3, 0.4) → ‖Δq‖ = 0.5.
        assert!(close(
            w.weigh(&[0.1], &[0.05], &[0.3, 0.4]),
            1.0 * 0.05 / 0.5
        ));
        // Intended +0.1 again, observed −0.05 (wrong way): 0.
        assert!(close(w.weigh(&[0.2], &[0.0], &[0.6, 0.8]), 0.0));
        // Joints move, effector stays: 0.
        assert!(close(w.weigh(&[0.3], &[0.0], &[0.9, 0.8]), 0.0));
        // A restart makes the next sample a first sample again.
        w.restart();
        assert_eq!(w.weigh(&[0.4], &[0.4], &[1.0, 1.0]), 0.0);
    }

    #[test]
    fn a_weighting_multiplies_the_factors_it_names() {
        let names = |list: &[&str]| list.iter().map(|s| s.to_string()).collect::<Vec<_>>();
        let (intended, moved, turned) = ([1.0, 0.0], [0.0, 0.2], [0.3, 0.4]);
        let paper = Weighting::from_names(&names(&["efficiency", "direction"])).expect("valid");
        assert_eq!(
            paper,
            Weighting::PAPER,
            "the order of the names does not matter"
        );
        assert_eq!(paper, Weighting::default());
        let w = paper.weight(&intended, &moved, &turned);
        assert_eq!(
            w.to_bits(),
            sample_weight(&intended, &moved, &turned).to_bits()
        );
        assert!(close(w, 0.5 * 0.4));
        let direction = Weighting::from_names(&names(&["direction"])).expect("valid");
        assert!(close(direction.weight(&intended, &moved, &turned), 0.5));
        let efficiency = Weighting::from_names(&names(&["efficiency"])).expect("valid");
        assert!(close(efficiency.weight(&intended, &moved, &turned), 0.4));
        assert_eq!(paper.with(WeightFactor::Efficiency, false), direction);
        assert_eq!(direction.with(WeightFactor::Efficiency, true), paper);
        let none = Weighting::from_names(&[]).expect("valid");
        assert_eq!(none.weight(&intended, &moved, &turned), 1.0);
        assert!(Weighting::from_names(&names(&["direction", "direction"])).is_err());
        let unknown = Weighting::from_names(&names(&["speed"])).expect_err("not a factor");
        assert!(
            unknown.contains("`speed`") && unknown.contains("direction"),
            "{unknown}"
        );
        for factor in WeightFactor::ALL {
            assert!(
                WEIGHT_FACTOR_NAMES.contains(factor.name()),
                "{factor:?} is listed"
            );
        }
    }

    #[test]
    fn repeated_target_has_no_intended_direction() {
        assert!(close(direction_weight(&[0.0, 0.0], &[0.1, 0.0]), 0.5));
    }
}
