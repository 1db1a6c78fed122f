//! What the learner drives: a robot (a planar chain or a kinematic tree), the units the learner
//! sees its joints in, and which coordinates of the effector the task observes.
//!
//! The learner never sees radians of a tree robot: its joints are normalised, q = mid + q_n·half
//! with q_n ∈ [−1, 1] spanning each joint's limits (the paper's IV-D), so R, the home posture
//! and joint noise mean the same for every joint. Commands are clamped to the limits before they
//! are executed, and the executed (clamped) posture is what is observed, weighted and learned
//! from: a perturbation that pushes a joint into its limit yields a smaller Δq, and eq. (10)
//! rates the motion the joints really made.

use std::sync::Arc;

use wide::f64x4;

use super::arm::Arm;
use super::tree::KinematicTree;

/// Names of the effector's coordinates, in the order of its index.
pub const AXIS_NAMES: [&str; 3] = ["x", "y", "z"];

/// Which coordinates of the effector point x = f(q) consists of, in order (n = 1, 2 or 3).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Observation {
    axes: [usize; 3],
    len: usize,
}

impl Observation {
    /// The planar height task: y only.
    pub const PLANAR_HEIGHT: Self = Self {
        axes: [1, 0, 0],
        len: 1,
    };
    /// The planar position task: x and y.
    pub const PLANAR_POSITION: Self = Self {
        axes: [0, 1, 0],
        len: 2,
    };
    /// The height of a 3-D robot: z.
    pub const SPATIAL_HEIGHT: Self = Self {
        axes: [2, 0, 0],
        len: 1,
    };
    /// The 3-D position: x, y and z.
    pub const SPATIAL: Self = Self {
        axes: [0, 1, 2],
        len: 3,
    };

    /// 1 to 3 distinct coordinates out of x, y, z (0, 1, 2); None otherwise.
    pub fn new(axes: &[usize]) -> Option<Self> {
        let distinct = axes
            .iter()
            .enumerate()
            .all(|(i, a)| *a < 3 && !axes[..i].contains(a));
        if axes.is_empty() || axes.len() > 3 || !distinct {
            return None;
        }
        let mut out = [0; 3];
        out[..axes.len()].copy_from_slice(axes);
        Some(Self {
            axes: out,
            len: axes.len(),
        })
    }

    /// Parses names such as ["x", "z"].
    pub fn from_names(names: &[String]) -> Option<Self> {
        let axes: Option<Vec<usize>> = names
            .iter()
            .map(|n| AXIS_NAMES.iter().position(|a| a == n))
            .collect();
        Self::new(&axes?)
    }

    /// n, the dimension of x.
    pub fn dims(&self) -> usize {
        self.len
    }

    /// Indices (0 = x, 1 = y, 2 = z) of the observed coordinates.
    pub fn axes(&self) -> &[usize] {
        &self.axes[..self.len]
    }

    pub fn names(&self) -> Vec<&'static str> {
        self.axes().iter().map(|&a| AXIS_NAMES[a]).collect()
    }

    /// Picks the observed coordinates of a 3-D point.
    pub fn pick(&self, point: [f64; 3], out: &mut [f64]) {
        for (o, &a) in out.iter_mut().zip(self.axes()) {
            *o = point[a];
        }
    }
}

/// How the learner's joint values map to the robot's: physical q_i = mid_i + half_i·q_learner,
/// and the interval commands are clamped to, in learner units.
#[derive(Clone, Debug, PartialEq)]
pub struct JointSpace {
    scale: Vec<(f64, f64)>,
    bounds: Vec<(f64, f64)>,
    normalised: bool,
}

impl JointSpace {
    /// Normalised joints: every joint needs finite limits lo < hi.
    pub fn normalised(limits: &[(f64, f64)]) -> Self {
        Self {
            scale: limits
                .iter()
                .map(|&(lo, hi)| (0.5 * (lo + hi), 0.5 * (hi - lo)))
                .collect(),
            bounds: vec![(-1.0, 1.0); limits.len()],
            normalised: true,
        }
    }

    /// Physical units; joints without limits are not clamped.
    pub fn physical(limits: &[Option<(f64, f64)>]) -> Self {
        Self {
            scale: vec![(0.0, 1.0); limits.len()],
            bounds: limits
                .iter()
                .map(|l| l.unwrap_or((f64::NEG_INFINITY, f64::INFINITY)))
                .collect(),
            normalised: false,
        }
    }

    pub fn is_normalised(&self) -> bool {
        self.normalised
    }

    /// (mid, half) per joint.
    pub fn scale(&self) -> &[(f64, f64)] {
        &self.scale
    }

    /// Where commands are clamped to, per joint, in learner units.
    pub fn bounds(&self) -> &[(f64, f64)] {
        &self.bounds
    }

    pub fn to_physical(&self, q: &[f64]) -> Vec<f64> {
        q.iter()
            .zip(&self.scale)
            .map(|(v, (mid, half))| mid + half * v)
            .collect()
    }

    pub fn to_learner(&self, q: &[f64]) -> Vec<f64> {
        q.iter()
            .zip(&self.scale)
            .map(|(v, (mid, half))| (v - mid) / half)
            .collect()
    }
}

/// Clamps each joint value to its (lo, hi), which must have lo ≤ hi (as [`JointSpace`]'s do).
#[inline]
pub fn clamp_to(q: &mut [f64], bounds: &[(f64, f64)]) {
    for (qi, (lo, hi)) in q.iter_mut().zip(bounds) {
        *qi = clamp_value(*qi, *lo, *hi);
    }
}

/// `f64::clamp` (NaN stays NaN) without its check that lo ≤ hi, which the callers' bounds
/// satisfy, so that loops of it run as vectors.
#[inline(always)]
fn clamp_value(v: f64, lo: f64, hi: f64) -> f64 {
    let mut v = v;
    if v < lo {
        v = lo;
    }
    if v > hi {
        v = hi;
    }
    v
}

/// [`clamp_value`] lane by lane.
#[inline(always)]
fn clamp_lanes(v: f64x4, lo: f64x4, hi: f64x4) -> f64x4 {
    let v = v.simd_lt(lo).select(lo, v);
    v.simd_gt(hi).select(hi, v)
}

/// Per-joint lower and upper limits as two arrays, for clamping every sample's command: the
/// same result as [`clamp_to`], four joints per vector.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ClampLimits {
    lo: Vec<f64>,
    hi: Vec<f64>,
    /// The same, four joints per vector (whole groups of four only).
    lo4: Vec<f64x4>,
    hi4: Vec<f64x4>,
    /// The last four joints' limits (±∞, clamping nothing, below four joints).
    lo_last4: f64x4,
    hi_last4: f64x4,
}

impl ClampLimits {
    /// The limits `robot` clamps to, or `None` when it clamps nothing.
    pub fn of(robot: &Robot) -> Option<ClampLimits> {
        let bounds: Vec<(f64, f64)> = match robot {
            Robot::Planar(arm) => {
                let limits = arm.limits()?;
                vec![(limits.min_rad, limits.max_rad); arm.joints()]
            }
            Robot::Tree(t) => t.space.bounds().to_vec(),
        };
        let lo: Vec<f64> = bounds.iter().map(|b| b.0).collect();
        let hi: Vec<f64> = bounds.iter().map(|b| b.1).collect();
        let vectors = |v: &[f64]| {
            v.as_chunks::<4>()
                .0
                .iter()
                .map(|c| f64x4::new(*c))
                .collect()
        };
        let last4 = |v: &[f64], unbounded: f64| match v.last_chunk::<4>() {
            Some(last) => f64x4::new(*last),
            None => f64x4::splat(unbounded),
        };
        Some(ClampLimits {
            lo4: vectors(&lo),
            hi4: vectors(&hi),
            lo_last4: last4(&lo, f64::NEG_INFINITY),
            hi_last4: last4(&hi, f64::INFINITY),
            lo,
            hi,
        })
    }

    #[inline]
    pub fn clamp(&self, q: &mut [f64]) {
        let (q4, _) = q.as_chunks_mut::<4>();
        for (c, q) in q4.iter_mut().enumerate() {
            *q = self.clamp4(c, f64x4::new(*q)).to_array();
        }
        let m = q.len();
        for (i, qi) in q.iter_mut().enumerate().skip(m - m % 4) {
            *qi = self.clamp_one(i, *qi);
        }
    }

    /// Joints 4c..4c + 4 clamped.
    #[inline(always)]
    pub fn clamp4(&self, c: usize, v: f64x4) -> f64x4 {
        clamp_lanes(v, self.lo4[c], self.hi4[c])
    }

    /// The last four joints clamped (m ≥ 4).
    #[inline(always)]
    pub fn clamp_last4(&self, v: f64x4) -> f64x4 {
        clamp_lanes(v, self.lo_last4, self.hi_last4)
    }

    /// Each joint's (lower, upper) limit, in joint order.
    pub fn bounds(&self) -> impl Iterator<Item = (f64, f64)> + '_ {
        self.lo.iter().copied().zip(self.hi.iter().copied())
    }

    /// Four values clamped to (lower, upper) of one joint, as from [`ClampLimits::bounds`].
    #[inline(always)]
    pub fn clamp_to_lanes(v: f64x4, (lo, hi): (f64, f64)) -> f64x4 {
        clamp_lanes(v, f64x4::splat(lo), f64x4::splat(hi))
    }

    /// Joint i clamped.
    #[inline(always)]
    pub fn clamp_one(&self, i: usize, v: f64) -> f64 {
        clamp_value(v, self.lo[i], self.hi[i])
    }
}

/// A robot described by a kinematic tree, with the joint units the learner sees.
#[derive(Clone, Debug, PartialEq)]
pub struct TreeRobot {
    /// A built-in name or the file it came from.
    pub name: String,
    pub tree: KinematicTree,
    pub space: JointSpace,
}

/// Everything the learner can drive. Dispatch happens once per batch, so the loops inside stay
/// monomorphic.
#[derive(Clone, Debug, PartialEq)]
pub enum Robot {
    Planar(Arm),
    Tree(Arc<TreeRobot>),
}

impl Robot {
    /// m, the joints the learner commands.
    pub fn joints(&self) -> usize {
        match self {
            Robot::Planar(arm) => arm.joints(),
            Robot::Tree(t) => t.tree.joints(),
        }
    }

    pub fn as_planar(&self) -> Option<&Arm> {
        match self {
            Robot::Planar(arm) => Some(arm),
            Robot::Tree(_) => None,
        }
    }

    pub fn as_tree(&self) -> Option<&TreeRobot> {
        match self {
            Robot::Planar(_) => None,
            Robot::Tree(t) => Some(t),
        }
    }

    /// Whether the effector moves in a plane (z = 0).
    pub fn is_planar(&self) -> bool {
        matches!(self, Robot::Planar(_))
    }

    /// A name for headers and reports.
    pub fn name(&self) -> String {
        match self {
            Robot::Planar(_) => "planar".to_string(),
            Robot::Tree(t) => t.name.clone(),
        }
    }

    /// Joint names in the learner's order.
    pub fn joint_names(&self) -> Vec<String> {
        match self {
            Robot::Planar(arm) => (1..=arm.joints()).map(|i| format!("q{i}")).collect(),
            Robot::Tree(t) => t.tree.active().iter().map(|j| j.name.clone()).collect(),
        }
    }

    /// Clamps a command to the joint limits: the robot cannot go further, so the executed (and
    /// observed) posture is the clamped one.
    #[inline]
    pub fn clamp(&self, q: &mut [f64]) {
        match self {
            Robot::Planar(arm) => arm.clamp(q),
            Robot::Tree(t) => clamp_to(q, t.space.bounds()),
        }
    }

    /// The interval motor babbling draws joint `i` from, in learner units.
    pub fn motor_range(&self, i: usize) -> (f64, f64) {
        match self {
            Robot::Planar(arm) => arm.joint_range_rad(),
            Robot::Tree(t) => {
                let (lo, hi) = t.space.bounds()[i];
                let finite = |v: f64, fallback: f64| if v.is_finite() { v } else { fallback };
                (
                    finite(lo, -std::f64::consts::PI),
                    finite(hi, std::f64::consts::PI),
                )
            }
        }
    }

    /// x = f(q) for many commands at once: rows of m learner values in, rows of n observed
    /// coordinates out.
    pub fn observe_batch(&self, observation: Observation, commands: &[f64], out: &mut [f64]) {
        match self {
            Robot::Planar(arm) => arm.observe_batch(observation, commands, out),
            Robot::Tree(t) => {
                t.tree
                    .observe_batch(commands, t.space.scale(), observation.axes(), out)
            }
        }
    }

    /// x = f(q) for groups of four samples in lanes: m vectors of commands per group in,
    /// n vectors of observed coordinates per group out.
    pub fn observe_lanes(&self, observation: Observation, q: &[f64x4], out: &mut [f64x4]) {
        match self {
            Robot::Planar(arm) => arm.observe_lanes(observation, q, out),
            Robot::Tree(t) => t
                .tree
                .observe_lanes(q, t.space.scale(), observation.axes(), out),
        }
    }

    /// x = f(q) for one command.
    pub fn observe(&self, observation: Observation, q: &[f64], out: &mut [f64]) {
        match self {
            Robot::Planar(arm) => arm.observe(observation, q, out),
            Robot::Tree(_) => observation.pick(self.effector(q), out),
        }
    }

    /// The effector point in metres for a command in learner units (z = 0 for planar arms).
    pub fn effector(&self, q: &[f64]) -> [f64; 3] {
        match self {
            Robot::Planar(arm) => {
                let [x, y] = arm.effector(q);
                [x, y, 0.0]
            }
            Robot::Tree(t) => t.tree.effector(&t.space.to_physical(q)),
        }
    }

    /// ∂p/∂q in metres per learner unit, row-major 3 × m.
    pub fn jacobian(&self, q: &[f64]) -> Vec<f64> {
        match self {
            Robot::Planar(arm) => {
                let mut jac = arm.jacobian(q);
                jac.resize(3 * q.len(), 0.0);
                jac
            }
            Robot::Tree(t) => {
                let mut jac = t.tree.jacobian(&t.space.to_physical(q));
                let m = q.len();
                for row in jac.chunks_exact_mut(m) {
                    for (d, (_, half)) in row.iter_mut().zip(t.space.scale()) {
                        *d *= half;
                    }
                }
                jac
            }
        }
    }

    /// The robot's links as 3-D segments for drawing, at a command in learner units.
    pub fn skeleton(&self, q: &[f64]) -> Vec<([f64; 3], [f64; 3])> {
        match self {
            Robot::Planar(arm) => arm
                .joint_positions(q)
                .windows(2)
                .map(|w| ([w[0][0], w[0][1], 0.0], [w[1][0], w[1][1], 0.0]))
                .collect(),
            Robot::Tree(t) => t.tree.segments(&t.space.to_physical(q)),
        }
    }

    /// How far the effector can be from the root, in metres: for framing views.
    pub fn reach_m(&self, q_home: &[f64]) -> f64 {
        match self {
            Robot::Planar(arm) => arm.length_m(),
            Robot::Tree(_) => self
                .skeleton(q_home)
                .iter()
                .map(|(a, b)| {
                    let d: f64 = (0..3).map(|k| (a[k] - b[k]).powi(2)).sum();
                    d.sqrt()
                })
                .sum(),
        }
    }
}

/// The built-in humanoid in normalised units, for tests.
#[cfg(test)]
pub(crate) fn humanoid_normalised() -> Robot {
    let tree = crate::engine::urdf::built_in_tree("humanoid15")
        .expect("built in")
        .expect("loads");
    let limits: Vec<(f64, f64)> = tree
        .active()
        .iter()
        .map(|j| j.limits.expect("limited"))
        .collect();
    Robot::Tree(Arc::new(TreeRobot {
        name: "humanoid15".into(),
        space: JointSpace::normalised(&limits),
        tree,
    }))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn vector_clamp_is_the_scalar_clamp_nan_included() {
        let limits = Arm::uniform(7, 0.1).with_limits(Some(crate::engine::arm::JointLimits {
            min_rad: -0.5,
            max_rad: 0.25,
        }));
        let clamp = ClampLimits::of(&Robot::Planar(limits)).expect("the arm has limits");
        let q = [-3.0, -0.5, 0.1, f64::NAN, 0.25, 9.0, -0.0];
        let mut vector = q;
        clamp.clamp(&mut vector);
        for (v, qi) in vector.iter().zip(q) {
            assert_eq!(v.to_bits(), qi.clamp(-0.5, 0.25).to_bits(), "{qi}");
        }
        let last4 = clamp
            .clamp_last4(f64x4::new([q[3], q[4], q[5], q[6]]))
            .to_array();
        assert_eq!(
            last4.map(f64::to_bits),
            [3, 4, 5, 6].map(|i| vector[i].to_bits())
        );
        assert_eq!(ClampLimits::of(&Robot::Planar(Arm::uniform(3, 0.1))), None);
    }

    #[test]
    fn observations_are_distinct_axes() {
        assert_eq!(Observation::new(&[1]), Some(Observation::PLANAR_HEIGHT));
        assert_eq!(Observation::new(&[0, 1, 2]), Some(Observation::SPATIAL));
        assert_eq!(Observation::new(&[0, 0]), None);
        assert_eq!(Observation::new(&[3]), None);
        assert_eq!(Observation::new(&[]), None);
        let xz = Observation::from_names(&["x".into(), "z".into()]).expect("valid");
        assert_eq!(xz.axes(), &[0, 2]);
        assert_eq!(xz.names(), vec!["x", "z"]);
        let mut out = [0.0; 2];
        xz.pick([1.0, 2.0, 3.0], &mut out);
        assert_eq!(out, [1.0, 3.0]);
    }

    #[test]
    fn normalised_joints_span_the_limits() {
        let space = JointSpace::normalised(&[(-1.0, 3.0), (0.0, 0.5)]);
        assert_eq!(space.to_physical(&[-1.0, 1.0]), vec![-1.0, 0.5]);
        assert_eq!(space.to_physical(&[0.0, 0.0]), vec![1.0, 0.25]);
        assert_eq!(space.to_learner(&[3.0, 0.0]), vec![1.0, -1.0]);
        assert_eq!(space.bounds(), &[(-1.0, 1.0), (-1.0, 1.0)]);
    }

    #[test]
    fn planar_robot_is_the_arm() {
        let arm = Arm::uniform(3, 1.0);
        let robot = Robot::Planar(arm.clone());
        let q = [0.3, -0.2, 0.9];
        let p = arm.effector(&q);
        assert_eq!(robot.effector(&q), [p[0], p[1], 0.0]);
        let mut y = [0.0];
        robot.observe(Observation::PLANAR_HEIGHT, &q, &mut y);
        assert_eq!(y[0], arm.height(&q));
        assert_eq!(robot.skeleton(&q).len(), 3);
        assert_eq!(robot.joint_names(), vec!["q1", "q2", "q3"]);
    }
}
