//! Every config key: its type, the values it allows, its default and what it means. This table
//! is the one statement of them: `Config::apply` and `Config::validate` read their ranges and
//! choices from it, `babble keys` prints it, and docs/config.md's table is generated from it.
//!
//! A new key gets its spec here, then a field and default in [`Config`](super::config::Config)
//! and its parsing in `Config::apply` (config_load.rs).

// The specs' types are named from here too, beside the table written in them.
pub use super::key_spec::{KeyDefault, KeySpec, Kind, Lower};

use crate::engine::learn::weights::WEIGHT_FACTOR_NAMES;

/// The highest polynomial degree P a config (and so a model file) may have.
pub const MAX_DEGREE: usize = 20;

const fn count(min: u64, max: u64) -> Kind {
    Kind::Count { min, max }
}

const fn same(value: &'static str) -> KeyDefault {
    KeyDefault::Value(value)
}

/// The count of a target axis: at least 2 points span [min, max].
const AXIS: Kind = Kind::Axis {
    count_min: 2,
    count_max: 10_000,
};

/// A tree robot's target lattice, for `targets_x`, `_y`, `_z`.
const TREE_TARGETS: KeyDefault = KeyDefault::Derived(
    "a built-in robot's own; a URDF's: 5 points around the suggested home's effector, a tenth \
     of its reach (at most 10 cm) either side, shrunk until every target is reachable (`babble \
     robot task`)",
);

/// The default of a key of online learning only: set in a batch config, it is refused.
macro_rules! online {
    ($value:literal) => {
        KeyDefault::PerLearning {
            batch: &KeyDefault::Derived("refused"),
            online: &KeyDefault::Value($value),
        }
    };
}

/// The keys only online learning reads.
pub const ONLINE_KEYS: &[&str] = &[
    "exploration_sigma",
    "sigma_delta",
    "movement_steps",
    "home_probability",
    "llm_radius_m",
    "samples",
    "eval_every_samples",
    "goal_selection",
    "stop",
];

/// Every key, in the order they are documented.
pub const SPECS: &[KeySpec] = &[
    KeySpec {
        name: "robot",
        kind: Kind::Robot,
        unit: None,
        default: same("\"planar\""),
        meaning: "`planar` (the planar arm of `joints`, `segments_m`, `joint_limits_rad`), a \
                  built-in robot, or a URDF file",
    },
    KeySpec {
        name: "effector_link",
        kind: Kind::Name("a link of the robot"),
        unit: None,
        default: KeyDefault::Derived("the robot's; for a URDF, its only leaf link"),
        meaning: "the link whose point the task observes",
    },
    KeySpec {
        name: "effector_point",
        kind: Kind::Point,
        unit: Some("m"),
        default: KeyDefault::Derived("the robot's; for a URDF, the link's origin"),
        meaning: "the observed point in the effector link's frame",
    },
    KeySpec {
        name: "active_joints",
        kind: Kind::Names("movable joints of the robot, each once"),
        unit: None,
        default: KeyDefault::Derived("the robot's; for a URDF, every movable joint in file order"),
        meaning: "the joints the learner commands, in its order",
    },
    KeySpec {
        name: "frozen_joints",
        kind: Kind::Table("movable joints that are not active; finite values"),
        unit: Some("rad or m"),
        default: KeyDefault::Derived("none: joints that are not active stay at 0"),
        meaning: "the values of joints the learner does not command",
    },
    KeySpec {
        name: "normalise_joints",
        kind: Kind::Bool,
        unit: None,
        default: same("true"),
        meaning: "learn a tree robot in q_n ∈ [−1, 1] spanning each joint's limits (`false`: \
                  radians and metres, clamped where limited)",
    },
    KeySpec {
        name: "task",
        kind: Kind::Choice(&["height", "position"]),
        unit: None,
        default: KeyDefault::PerRobot {
            planar: &same("\"height\""),
            tree: &same("\"position\""),
        },
        meaning: "`height` (n = 1, one coordinate along a path) or `position` (the observed \
                  coordinates on the lattice X*)",
    },
    KeySpec {
        name: "observe",
        kind: Kind::Names("1 to 3 distinct of \"x\", \"y\", \"z\" (planar: x, y); height: one"),
        unit: None,
        default: KeyDefault::PerRobot {
            planar: &KeyDefault::PerTask {
                height: &same("[\"y\"]"),
                position: &same("[\"x\", \"y\"]"),
            },
            tree: &KeyDefault::PerTask {
                height: &same("[\"z\"]"),
                position: &KeyDefault::Derived(
                    "[\"x\", \"y\", \"z\"]; a URDF's effector moving in a plane: that plane's two",
                ),
            },
        },
        meaning: "which effector coordinates form x",
    },
    KeySpec {
        name: "strategy",
        kind: Kind::Choice(&["goal", "motor", "direct"]),
        unit: None,
        default: same("\"goal\""),
        meaning: "`goal` (Algorithm 1), `motor` (motor babbling), `direct` (plain goal-directed \
                  exploration)",
    },
    KeySpec {
        name: "solver",
        kind: Kind::Choice(&["gradient", "least-squares"]),
        unit: None,
        default: same("\"gradient\""),
        meaning: "`gradient` (one step per epoch, eq. 14) or `least-squares` (exact weighted fit \
                  per epoch)",
    },
    KeySpec {
        name: "joints",
        kind: count(1, 1000),
        unit: None,
        default: KeyDefault::PerRobot {
            planar: &KeyDefault::PerTask {
                height: &same("2"),
                position: &same("3"),
            },
            tree: &KeyDefault::Derived("the number of active joints (not settable)"),
        },
        meaning: "m, the number of revolute joints of the planar arm (equal segments, 1 m in \
                  total)",
    },
    KeySpec {
        name: "degree",
        kind: count(1, MAX_DEGREE as u64),
        unit: None,
        default: same("3"),
        meaning: "P, the polynomial degree of g(x*) = M·Φ^P(x*) (eq. 15)",
    },
    KeySpec {
        name: "input_conditioning",
        kind: Kind::Choice(&["raw", "targets"]),
        unit: None,
        default: KeyDefault::PerRobot {
            planar: &KeyDefault::PerLearning {
                batch: &same("\"raw\""),
                online: &same("\"targets\""),
            },
            tree: &same("\"targets\""),
        },
        meaning: "what the features are computed on: `raw` (x) or `targets` (x centred on X* and \
                  scaled by twice its half-widths)",
    },
    KeySpec {
        name: "range_rad",
        kind: Kind::Number(Lower::NonNegative),
        unit: Some("rad; m for a prismatic joint"),
        default: KeyDefault::PerRobot {
            planar: &same("0.2"),
            tree: &KeyDefault::Derived("0.2; humanoid15: none, range_normalised instead"),
        },
        meaning: "R, the largest perturbation E^v(x) = A·x + b (eqs. 7, 16) of any joint on X*, \
                  the same size on any robot",
    },
    KeySpec {
        name: "range_normalised",
        kind: Kind::Number(Lower::NonNegative),
        unit: None,
        default: KeyDefault::Derived("none, R is range_rad's; humanoid15: 0.2 (the paper's)"),
        meaning: "R as a share of each joint's half-range (the paper's unit for its humanoid, \
                  IV-D): joint i is perturbed by at most R·half_i; instead of range_rad",
    },
    KeySpec {
        name: "variation_amplitude",
        kind: Kind::Choice(&["peak", "bounded"]),
        unit: None,
        default: same("\"bounded\""),
        meaning: "how perturbations spread within R: `bounded` (uniform among all that respect \
                  R) or `peak` (every row's peak exactly R)",
    },
    KeySpec {
        name: "variations",
        kind: count(1, 10_000),
        unit: None,
        default: same("20"),
        meaning: "V, perturbed attempts g^v per epoch (eq. 7)",
    },
    KeySpec {
        name: "weighting",
        kind: Kind::Names(WEIGHT_FACTOR_NAMES),
        unit: None,
        default: same("[\"direction\", \"efficiency\"]"),
        meaning: "the factors of eq. (11) that weight a goal-babbling sample, multiplied; \
                  leaving one out shows what it does",
    },
    KeySpec {
        name: "epochs",
        kind: count(1, 1_000_000_000),
        unit: None,
        default: KeyDefault::PerTask {
            height: &same("10000"),
            position: &same("100000"),
        },
        meaning: "epochs per trial",
    },
    KeySpec {
        name: "learning_rate",
        kind: Kind::Number(Lower::Positive),
        unit: None,
        default: KeyDefault::PerLearning {
            batch: &same("0.2"),
            online: &KeyDefault::PerModel {
                llm: &same("0.5"),
                polynomial: &same("0.01"),
            },
        },
        meaning: "η of the gradient solver: its step on the weighted error (eq. 14); online, \
                  of every sample's step on the inverse model",
    },
    KeySpec {
        name: "gradient_scale",
        kind: Kind::Choice(&["weight_sum", "samples"]),
        unit: None,
        default: same("\"weight_sum\""),
        meaning: "what the gradient step is divided by: `weight_sum` (Σ w) or `samples` (the \
                  number of samples)",
    },
    KeySpec {
        name: "waypoints",
        kind: count(2, 100_000),
        unit: None,
        default: same("15"),
        meaning: "K of eq. (17), grid points a position path visits",
    },
    KeySpec {
        name: "steps",
        kind: count(1, 100_000),
        unit: None,
        default: same("7"),
        meaning: "L of eq. (17), steps between two waypoints",
    },
    KeySpec {
        name: "path_steps",
        kind: count(2, 100_000),
        unit: None,
        default: same("25"),
        meaning: "T, targets on the height path from min to max",
    },
    KeySpec {
        name: "home_rad",
        kind: Kind::PerJoint("one per joint"),
        unit: Some("rad; m for a prismatic joint"),
        default: KeyDefault::Derived(
            "height: q = 0; position: an arc reaching X*'s centre; a built-in robot's own; a \
             URDF's: the posture of largest manipulability in the middle of its limits \
             (`babble robot task`)",
        ),
        meaning: "the home posture, whose sample (f(q_home), q_home) joins every epoch's (eq. 12)",
    },
    KeySpec {
        name: "targets_x",
        kind: AXIS,
        unit: Some("m"),
        default: KeyDefault::PerRobot {
            planar: &same("[-0.4, 0.4, 9]"),
            tree: &TREE_TARGETS,
        },
        meaning: "the lattice X* along x, if observed; for `height`, the observed axis's is the \
                  height range and its count the evaluation points",
    },
    KeySpec {
        name: "targets_y",
        kind: AXIS,
        unit: Some("m"),
        default: KeyDefault::PerRobot {
            planar: &KeyDefault::PerTask {
                height: &same("[-1.0, 1.0, 101]"),
                position: &same("[0.3, 0.7, 5]"),
            },
            tree: &TREE_TARGETS,
        },
        meaning: "the lattice X* along y, as for targets_x",
    },
    KeySpec {
        name: "targets_z",
        kind: AXIS,
        unit: Some("m"),
        default: KeyDefault::PerRobot {
            planar: &same("[-0.1, 0.1, 5]"),
            tree: &TREE_TARGETS,
        },
        meaning: "the lattice X* along z, as for targets_x (the planar arm moves in x and y)",
    },
    KeySpec {
        name: "noise_effector_m",
        kind: Kind::Number(Lower::NonNegative),
        unit: Some("m"),
        default: same("0.0"),
        meaning: "σ of Gaussian noise on observed effector positions (III-E)",
    },
    KeySpec {
        name: "noise_joint_rad",
        kind: Kind::Number(Lower::NonNegative),
        unit: Some("rad"),
        default: same("0.0"),
        meaning: "σ of Gaussian noise on observed joint angles (normalised units for tree robots)",
    },
    KeySpec {
        name: "engine",
        kind: Kind::Choice(&["lanes", "reference"]),
        unit: None,
        default: same("\"lanes\""),
        meaning: "the code epochs run on: `lanes` (several samples per SIMD lane, fast) or \
                  `reference` (one sample at a time, the plain definition the lanes are tested \
                  against; slower, the same numbers within rounding)",
    },
    KeySpec {
        name: "seed",
        kind: count(0, i64::MAX as u64),
        unit: None,
        default: same("1"),
        meaning: "base seed; trial k draws from ChaCha stream k of it",
    },
    KeySpec {
        name: "trials",
        kind: count(1, 100_000),
        unit: None,
        default: same("1"),
        meaning: "repetitions, run in parallel",
    },
    KeySpec {
        name: "eval_every",
        kind: count(1, 1_000_000_000),
        unit: None,
        default: KeyDefault::PerTask {
            height: &same("100"),
            position: &same("1000"),
        },
        meaning: "epochs between evaluations of the error (epoch 0 and the last are evaluated too)",
    },
    KeySpec {
        name: "segments_m",
        kind: Kind::PerJoint("one per joint, each > 0"),
        unit: Some("m"),
        default: KeyDefault::Derived("equal segments, 1 m in total"),
        meaning: "the planar arm's segment lengths",
    },
    KeySpec {
        name: "joint_limits_rad",
        kind: Kind::Interval,
        unit: Some("rad"),
        default: KeyDefault::Derived("no limits"),
        meaning: "the planar arm's limits, the same for every joint",
    },
    KeySpec {
        name: "learning",
        kind: Kind::Choice(&["batch", "online"]),
        unit: None,
        default: same("\"batch\""),
        meaning: "`batch` (epochs of V paths, the 2010 algorithm) or `online` (online goal \
                  babbling: learning from every sample along continuous movements); online \
                  ignores the batch keys (solver, variations, epochs, eval_every, range, \
                  paths; degree too with the local linear map)",
    },
    KeySpec {
        name: "inverse_model",
        kind: Kind::Choice(&["polynomial", "llm"]),
        unit: None,
        default: KeyDefault::PerLearning {
            batch: &KeyDefault::Derived("polynomial, its only model"),
            online: &same("\"llm\""),
        },
        meaning: "g(x*): `polynomial` (M·Φ^P; online, a normalised gradient step on M per \
                  sample) or `llm` (a local linear map, online only)",
    },
    KeySpec {
        name: "exploration_sigma",
        kind: Kind::Number(Lower::Positive),
        unit: Some("rad; normalised units on a tree robot"),
        default: online!("0.1"),
        meaning: "σ of the online exploration q = g(x*) + A·x* + b, A and b a slow random walk",
    },
    KeySpec {
        name: "sigma_delta",
        kind: Kind::Number(Lower::NonNegative),
        unit: None,
        default: online!("0.1"),
        meaning: "σ_Δ / σ: the walk's step per sample, as a share of σ",
    },
    KeySpec {
        name: "movement_steps",
        kind: count(1, 100_000),
        unit: None,
        default: online!("25"),
        meaning: "samples of one online movement, to a goal or home",
    },
    KeySpec {
        name: "home_probability",
        kind: Kind::Number(Lower::NonNegative),
        unit: None,
        default: online!("0.1"),
        meaning: "the chance of returning home after a goal (at most 1; never twice in a row)",
    },
    KeySpec {
        name: "llm_radius_m",
        kind: Kind::Number(Lower::Positive),
        unit: Some("m"),
        default: online!("0.1"),
        meaning: "the local linear map's radius: prototype distance and Gaussian width",
    },
    KeySpec {
        name: "samples",
        kind: count(1, 1_000_000_000_000),
        unit: None,
        default: online!("50000"),
        meaning: "samples per online trial",
    },
    KeySpec {
        name: "eval_every_samples",
        kind: count(1, 1_000_000_000_000),
        unit: None,
        default: online!("1000"),
        meaning: "samples between evaluations of the error online (sample 0 and the last too)",
    },
    KeySpec {
        name: "goal_selection",
        kind: Kind::Choice(&["random", "error"]),
        unit: None,
        default: online!("\"random\""),
        meaning: "how online learning picks its next goal of X*: `random` (uniformly) or \
                  `error` (with probability proportional to the error ‖x − x*‖ when it last \
                  arrived there; at first the distance from the home effector)",
    },
    KeySpec {
        name: "stop",
        kind: Kind::Name("samples, error=E (E > 0, metres) or plateau"),
        unit: None,
        default: online!("\"samples\""),
        meaning: "when an online trial stops: after `samples`, at the first evaluation whose \
                  mean error is ≤ E, or at a `plateau` (the best of the last 10 evaluations \
                  not 1 % below the best before them); summary.json gives each trial's reason",
    },
];

/// Every key's name, in the order they are documented.
pub const KEYS: &[&str] = &{
    let mut names = [""; SPECS.len()];
    let mut i = 0;
    while i < SPECS.len() {
        names[i] = SPECS[i].name;
        i += 1;
    }
    names
};

/// The specification of `key`, if it is one.
pub fn find(key: &str) -> Option<&'static KeySpec> {
    SPECS.iter().find(|spec| spec.name == key)
}
