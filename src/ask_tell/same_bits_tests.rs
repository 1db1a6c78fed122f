//! The built-in robots through ask and tell: their forward kinematics answering, the ask/tell
//! learners learn the models the engine's learners learn, bit for bit (batch with the
//! reference epoch), and the lanes' within their tolerance of it.

use super::{AskTellError, BatchAskTell, Joints, OnlineAskTell};
use crate::engine::learn::online::online_learner::OnlineLearner;
use crate::engine::urdf::normalising_limits;
use crate::engine::{Learner, Observation, Robot};
use crate::experiment::{Config, ConfigSource};

fn config(preset: Option<&str>, sets: &[&str]) -> Config {
    ConfigSource {
        preset: preset.map(str::to_string),
        overrides: sets.iter().map(|s| s.to_string()).collect(),
        ..Default::default()
    }
    .load()
    .unwrap_or_else(|e| panic!("{sets:?}: {e}"))
}

/// The config's robot as an ask/tell user describes it: limits and home in its units.
fn joints_of(config: &Config) -> Joints {
    let robot = config.robot();
    let m = robot.joints();
    let home = config.home_rad.clone().unwrap_or_else(|| vec![0.0; m]);
    match &robot {
        Robot::Planar(arm) => match arm.limits() {
            Some(l) => Joints {
                lower: vec![l.min_rad; m],
                upper: vec![l.max_rad; m],
                home,
                normalised: false,
            },
            None => Joints::unlimited(home),
        },
        Robot::Tree(tree) => {
            let active = tree.tree.active();
            let limits: Vec<(f64, f64)> = match tree.space.is_normalised() {
                true => active
                    .iter()
                    .map(|j| normalising_limits(j).expect("limits"))
                    .collect(),
                false => active
                    .iter()
                    .map(|j| j.limits.unwrap_or((f64::NEG_INFINITY, f64::INFINITY)))
                    .collect(),
            };
            Joints {
                lower: limits.iter().map(|l| l.0).collect(),
                upper: limits.iter().map(|l| l.1).collect(),
                home,
                normalised: tree.space.is_normalised(),
            }
        }
    }
}

/// f(q) for postures in the robot's units, as the engine's learner computes it.
fn forward(robot: &Robot, observation: Observation, q: &[f64], x: &mut [f64], online: bool) {
    match robot {
        Robot::Planar(arm) if online && observation != Observation::PLANAR_HEIGHT => {
            let [ex, ey] = arm.effector_joint_lanes(q);
            observation.pick([ex, ey, 0.0], x);
        }
        Robot::Planar(_) => robot.observe(observation, q, x),
        Robot::Tree(tree) => observation.pick(tree.tree.effector(q), x),
    }
}

fn reached(config: &Config, postures: &[f64], online: bool) -> Vec<f64> {
    let robot = config.robot();
    let observation = config.learner_params().observation;
    let n = observation.dims();
    let mut x = vec![0.0; postures.len() / robot.joints() * n];
    for (q, x) in postures
        .chunks_exact(robot.joints())
        .zip(x.chunks_exact_mut(n))
    {
        forward(&robot, observation, q, x, online);
    }
    x
}

fn bits(values: &[f64]) -> Vec<u64> {
    values.iter().map(|v| v.to_bits()).collect()
}

const BATCH_CASES: &[&[&str]] = &[
    &[],
    &[
        "task=position",
        "joints=7",
        "joint_limits_rad=[-1.0, 1.5]",
        "noise_effector_m=0.02",
        "noise_joint_rad=0.01",
    ],
    &[
        "task=position",
        "joints=3",
        "strategy=motor",
        "noise_effector_m=0.02",
    ],
    &[
        "task=position",
        "joints=3",
        "strategy=direct",
        "noise_joint_rad=0.01",
        "solver=least-squares",
    ],
    &[
        "robot=humanoid15",
        "noise_effector_m=0.01",
        "range_normalised=0.1",
    ],
    &["robot=tests/robots/arm4.urdf", "solver=least-squares"],
    &["robot=tests/robots/arm4.urdf", "normalise_joints=false"],
];

#[test]
fn batch_learns_the_reference_learners_bits() {
    for sets in BATCH_CASES {
        let mut sets = sets.to_vec();
        sets.push("engine=reference");
        let config = config(None, &sets);
        let mut learner = Learner::new(config.learner_params(), config.seed, 1);
        let mut asked =
            BatchAskTell::new(&config, &joints_of(&config), config.seed, 1).expect("joints");
        for _ in 0..6 {
            learner.step();
            let postures = asked.ask().expect("ask");
            asked
                .tell(&reached(&config, &postures, false))
                .expect("tell");
            assert_eq!(
                bits(&learner.model().parameters()),
                bits(&asked.model().parameters()),
                "{sets:?}, epoch {}",
                learner.epoch()
            );
        }
        assert_eq!(learner.state(), asked.state(), "{sets:?}");
        let postures = asked.ask_evaluation().expect("ask");
        let error = asked
            .tell_evaluation(&reached(&config, &postures, false))
            .expect("tell");
        assert_eq!(error, learner.error(), "{sets:?}");
    }
}

#[test]
fn batch_is_within_the_lanes_tolerance_of_the_default_engine() {
    for sets in [&["task=position", "joints=3"][..], &["robot=humanoid15"]] {
        let config = config(None, sets);
        let mut learner = Learner::new(config.learner_params(), config.seed, 1);
        let mut asked =
            BatchAskTell::new(&config, &joints_of(&config), config.seed, 1).expect("joints");
        for _ in 0..5 {
            learner.step();
            let postures = asked.ask().expect("ask");
            asked
                .tell(&reached(&config, &postures, false))
                .expect("tell");
        }
        let ours = asked.model();
        let (lanes, ours) = (learner.model().parameters(), ours.parameters());
        let largest = lanes.iter().fold(0.0f64, |a, w| a.max(w.abs()));
        for (a, b) in lanes.iter().zip(ours.iter()) {
            // tests/engine_reference.rs: FREE_RUN_TOLERANCE
            assert!((a - b).abs() <= 5e-8 * largest, "{sets:?}: {a} against {b}");
        }
    }
}

#[test]
fn a_resumed_batch_learner_asks_the_same_postures() {
    let config = config(None, &["task=position", "joints=3"]);
    let joints = joints_of(&config);
    let mut asked = BatchAskTell::new(&config, &joints, 3, 2).expect("joints");
    for _ in 0..3 {
        let postures = asked.ask().expect("ask");
        asked
            .tell(&reached(&config, &postures, false))
            .expect("tell");
    }
    let postures = asked.ask().expect("ask");
    let mut resumed = BatchAskTell::resume(&config, &joints, 3, 2, &asked.state()).expect("state");
    assert_eq!(bits(&resumed.ask().expect("ask")), bits(&postures));
}

#[test]
fn online_learns_the_online_learners_bits() {
    let cases: &[&[&str]] = &[
        &["joints=5"],
        &[
            "joints=5",
            "inverse_model=polynomial",
            "learning_rate=0.01",
            "noise_effector_m=0.01",
            "noise_joint_rad=0.01",
        ],
        &["robot=humanoid15", "noise_effector_m=0.01"],
        &[
            "joints=4",
            "goal_selection=error",
            "joint_limits_rad=[-1.0, 1.0]",
        ],
    ];
    for sets in cases {
        let mut sets = sets.to_vec();
        sets.push("learning=online");
        let config = config(Some("fig8-position"), &sets);
        let rule = config.goal_selection.unwrap_or_default();
        let mut learner =
            OnlineLearner::new(config.online_params(), config.seed, 2).with_goal_selection(rule);
        let mut asked =
            OnlineAskTell::new(&config, &joints_of(&config), config.seed, 2).expect("joints");
        // The learner observes home as `Robot::observe` does, its samples on lanes.
        let home = asked.ask().expect("home");
        asked.tell(&reached(&config, &home, false)).expect("tell");
        for _ in 0..2000 {
            let posture = asked.ask().expect("ask");
            asked.tell(&reached(&config, &posture, true)).expect("tell");
        }
        learner.run(2000);
        assert_eq!(asked.samples(), 2000);
        assert_eq!(
            bits(&learner.model().parameters()),
            bits(&asked.model().expect("a model").parameters()),
            "{sets:?}"
        );
    }
}

#[test]
fn wrong_answers_are_refused_and_change_nothing() {
    let config = config(None, &["task=position", "joints=3"]);
    let joints = joints_of(&config);
    let mut asked = BatchAskTell::new(&config, &joints, 1, 0).expect("joints");
    assert!(matches!(
        asked.tell(&[0.0; 4]),
        Err(AskTellError::NotAsked { .. })
    ));
    assert!(matches!(
        asked.tell_evaluation(&[0.0; 4]),
        Err(AskTellError::NotAsked { .. })
    ));
    let postures = asked.ask().expect("ask");
    assert!(matches!(asked.ask(), Err(AskTellError::StillAsked { .. })));
    assert!(matches!(
        asked.ask_evaluation(),
        Err(AskTellError::StillAsked { .. })
    ));
    let mut x = reached(&config, &postures, false);
    let short = &x[..x.len() - 1];
    assert!(matches!(
        asked.tell(short),
        Err(AskTellError::WrongLength { .. })
    ));
    let good = x.clone();
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        x[5] = bad;
        assert!(matches!(
            asked.tell(&x),
            Err(AskTellError::NotFinite { index: 5, .. })
        ));
    }
    assert_eq!(asked.epoch(), 0);
    asked.tell(&good).expect("the right answer still counts");
    assert_eq!(asked.epoch(), 1);
    assert!(matches!(
        asked.estimate(&[0.1, 0.2, 0.3]),
        Err(AskTellError::WrongLength { .. })
    ));
    assert!(matches!(
        asked.estimate(&[0.1, f64::NAN]),
        Err(AskTellError::NotFinite { .. })
    ));
    assert_eq!(asked.estimate(&[]).expect("no targets"), Vec::<f64>::new());

    let mut online = OnlineAskTell::new(&config, &joints, 1, 0).expect("joints");
    assert_eq!(online.estimate(&[0.1, 0.2]), Err(AskTellError::NotStarted));
    assert!(matches!(
        online.tell(&[0.0, 0.0]),
        Err(AskTellError::NotAsked { .. })
    ));
    online.ask().expect("home");
    assert!(matches!(online.ask(), Err(AskTellError::StillAsked { .. })));
    assert!(matches!(
        online.tell(&[0.0]),
        Err(AskTellError::WrongLength { .. })
    ));
    assert!(matches!(
        online.tell(&[0.0, f64::NAN]),
        Err(AskTellError::NotFinite { .. })
    ));
    online.tell(&[3.0, 0.0]).expect("home reached");
    assert_eq!(online.samples(), 0);
}

#[test]
fn joints_described_wrongly_are_refused() {
    let config = config(None, &[]);
    let new = |lower: Vec<f64>, upper: Vec<f64>, home: Vec<f64>, normalised| {
        BatchAskTell::new(
            &config,
            &Joints {
                lower,
                upper,
                home,
                normalised,
            },
            1,
            0,
        )
        .err()
    };
    let inf = f64::INFINITY;
    assert_eq!(
        new(vec![], vec![], vec![], false),
        Some(AskTellError::NoJoints)
    );
    assert!(matches!(
        new(vec![0.0], vec![1.0, 1.0], vec![0.0, 0.0], false),
        Some(AskTellError::WrongLength { what: "lower", .. })
    ));
    assert!(matches!(
        new(vec![1.0, 0.0], vec![0.0, 1.0], vec![0.0, 0.0], false),
        Some(AskTellError::JointLimits { joint: 0, .. })
    ));
    assert!(matches!(
        new(vec![0.0, f64::NAN], vec![1.0, 1.0], vec![0.0, 0.0], false),
        Some(AskTellError::JointLimits { joint: 1, .. })
    ));
    assert!(matches!(
        new(vec![0.0, -inf], vec![1.0, inf], vec![0.0, 0.0], true),
        Some(AskTellError::JointLimits { joint: 1, .. })
    ));
    assert!(matches!(
        new(vec![0.0, 0.0], vec![1.0, 1.0], vec![0.0, inf], false),
        Some(AskTellError::NotFinite { what: "home", .. })
    ));
    assert_eq!(
        new(vec![0.0, -inf], vec![1.0, inf], vec![0.5, 0.0], false),
        None
    );
}
