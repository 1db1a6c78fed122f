//! Tree robots in the learner: the humanoid of Figs. 10–11 and a URDF of the tests' own, with
//! reduced runs (fixed seeds). Each test states the result it would fail to show.

use babble::engine::sample_weight;
use babble::engine::{Learner, Robot, SampleKind, StepOutcome};
use babble::experiment::{Config, ConfigSource};

fn config(preset: Option<&str>, sets: &[&str]) -> Config {
    ConfigSource {
        preset: preset.map(str::to_string),
        file: None,
        overrides: sets.iter().map(|s| s.to_string()).collect(),
    }
    .load()
    .unwrap_or_else(|e| panic!("{preset:?} {sets:?}: {e}"))
}

const ARM4: &[&str] = &[
    "robot=tests/robots/arm4.urdf",
    "effector_point=[0.2, 0.0, 0.0]",
];

#[test]
fn humanoid_preset_is_the_papers_setup() {
    let c = config(Some("fig10-humanoid"), &[]);
    let p = c.learner_params();
    assert_eq!(p.robot.joints(), 15);
    assert_eq!(p.observation.dims(), 3);
    assert_eq!(p.targets.point_count(), 125, "a 5 × 5 × 5 lattice");
    assert_eq!(
        p.targets.bounds(),
        vec![(0.35, 0.55), (-0.4, -0.2), (0.2, 0.4)]
    );
    assert_eq!(p.targets.path_len(), 49 * 10 + 1, "K = 50, L = 10");
    assert_eq!(
        (c.degree, c.variations, c.trials, c.epochs),
        (3, 25, 5, 100_000)
    );
    // The home posture is given in radians and learned in normalised joints.
    assert!(
        p.home.iter().all(|q| (-1.0..=1.0).contains(q)),
        "{:?}",
        p.home
    );
    let hand = p.robot.effector(&p.home);
    let expected = [0.466, -0.334, 0.302];
    for (a, b) in hand.iter().zip(expected) {
        assert!((a - b).abs() < 1e-3, "home hand {hand:?}");
    }
}

#[test]
fn humanoid_least_squares_reaches_a_centimetre_within_300_epochs() {
    let c = config(Some("fig10-humanoid"), &["solver=least-squares"]);
    let mut learner = Learner::new(c.learner_params(), c.seed, 0);
    let start = learner.error().mean_m;
    assert_eq!(learner.run(300), StepOutcome::Learned);
    let end = learner.error().mean_m;
    assert!(
        start > 0.1,
        "starts at the home posture, far from most of the cube: {start}"
    );
    assert!(end < 0.01, "after 300 epochs: {end}");
}

#[test]
fn humanoid_gradient_bootstraps_and_leaves_irrelevant_joints_alone() {
    let c = config(Some("fig10-humanoid"), &[]);
    let mut learner = Learner::new(c.learner_params(), c.seed, 0);
    let start = learner.error().mean_m;
    assert_eq!(learner.run(400), StepOutcome::Learned);
    let end = learner.error().mean_m;
    assert!(end < 0.25 * start && end < 0.03, "{start} → {end}");
    // The hip and the right arm move the hand and the estimate uses them; the head and the left
    // arm do not, and keep the small random spread they started with.
    let p = learner.params();
    let tree = p.robot.as_tree().expect("a tree robot");
    let snapshot = babble::engine::Snapshot::capture(&learner, &[]);
    let grid = p.targets.grid_points();
    let postures: Vec<Vec<f64>> = grid.chunks(3).map(|t| snapshot.posture(t)).collect();
    let ranges: Vec<(bool, f64)> = tree
        .tree
        .active()
        .iter()
        .enumerate()
        .map(|(i, joint)| {
            let (lo, hi) = postures
                .iter()
                .map(|q| q[i])
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
                    (a.min(v), b.max(v))
                });
            (joint.moves_effector, hi - lo)
        })
        .collect();
    let irrelevant = ranges
        .iter()
        .filter(|(moves, _)| !moves)
        .map(|(_, r)| *r)
        .fold(0.0, f64::max);
    let used = ranges
        .iter()
        .filter(|(moves, r)| *moves && *r > 2.0 * irrelevant)
        .count();
    assert!(used >= 6, "{ranges:?}");
}

#[test]
fn own_urdf_loads_and_learns() {
    let c = config(None, ARM4);
    let p = c.learner_params();
    assert_eq!(
        std::path::Path::new(&p.robot.name()),
        std::path::absolute("tests/robots/arm4.urdf").expect("absolute"),
        "a robot file given with --set is named from the current directory"
    );
    assert_eq!(
        p.robot.joint_names(),
        vec!["yaw", "shoulder", "elbow", "wrist"]
    );
    assert_eq!(
        p.observation.dims(),
        3,
        "a tree robot's position task is 3-D"
    );
    // X* defaults to a cube around the home posture's effector.
    let hand = p.robot.effector(&p.home);
    for (axis, (lo, hi)) in p.targets.bounds().iter().enumerate() {
        assert!((0.5 * (lo + hi) - hand[axis]).abs() < 1e-12);
    }
    let mut learner = Learner::new(p, c.seed, 0);
    let start = learner.error().mean_m;
    assert_eq!(learner.run(1500), StepOutcome::Learned);
    let end = learner.error().mean_m;
    assert!(
        end < 0.5 * start,
        "the error falls below half its start: {start} → {end}"
    );
}

#[test]
fn observing_a_subset_of_coordinates() {
    let c = config(None, &[ARM4[0], ARM4[1], "observe=[\"x\", \"z\"]"]);
    let p = c.learner_params();
    assert_eq!(p.observation.axes(), &[0, 2]);
    assert_eq!(p.targets.dims(), 2);
    let mut learner = Learner::new(p, c.seed, 0);
    learner.run(3);
    let s = learner.samples();
    assert_eq!(s.inputs, 2);
    let Robot::Tree(_) = &learner.params().robot else {
        panic!("a tree robot");
    };
    // Observed x is the effector's x and z.
    for (x, q) in s.observed.chunks(2).zip(s.commands.chunks(4)).take(20) {
        let p = learner.params().robot.effector(q);
        assert!((x[0] - p[0]).abs() < 1e-12 && (x[1] - p[2]).abs() < 1e-12);
    }
}

/// Commands beyond a joint's limits are clamped before they are executed; the clamped posture is
/// what is observed, stored and weighted, so eq. (10) rates the motion the joints really made.
#[test]
fn clamped_commands_are_what_is_weighted() {
    // R = 1.0 in normalised units pushes many commands into the limits.
    let c = config(None, &[ARM4[0], ARM4[1], "range_normalised=1.0"]);
    let mut learner = Learner::new(c.learner_params(), c.seed, 0);
    learner.run(5);
    let s = learner.samples();
    let (n, m) = (s.inputs, s.joints);
    let at_limit = s.commands.iter().filter(|q| q.abs() == 1.0).count();
    assert!(
        at_limit > 100,
        "the test needs clamped commands: {at_limit}"
    );
    assert!(s.commands.iter().all(|q| (-1.0..=1.0).contains(q)));
    let steps = learner.params().targets.path_len();
    let step = |values: &[f64], width: usize, row: usize| -> Vec<f64> {
        (0..width)
            .map(|k| values[row * width + k] - values[(row - 1) * width + k])
            .collect()
    };
    let largest = s.weights.iter().copied().fold(0.0, f64::max);
    for v in 0..learner.params().variations {
        let (first, home) = (v * (steps + 1), v * (steps + 1) + steps);
        assert_eq!(s.kinds[home], SampleKind::Home);
        assert_eq!(s.weights[first], 0.0, "a path's first sample");
        for t in 1..steps {
            // eq. (11) on the stored samples, as the reference epoch weighs them; the lanes'
            // folded formula rounds differently (see tests/engine_reference.rs).
            let expected = sample_weight(
                &step(&s.targets, n, t),
                &step(&s.observed, n, first + t),
                &step(&s.commands, m, first + t),
            );
            let got = s.weights[first + t];
            assert!(
                (got - expected).abs() <= 2e-10 * largest,
                "{got} against {expected}"
            );
        }
    }
    // And the observation is f of the clamped command.
    for (x, q) in s.observed.chunks(n).zip(s.commands.chunks(m)).take(50) {
        let p = learner.params().robot.effector(q);
        assert!((0..3).all(|k| (x[k] - p[k]).abs() < 1e-12));
    }
}

#[test]
fn posing_the_humanoid_by_damped_least_squares() {
    let c = config(Some("fig10-humanoid"), &[]);
    let p = c.learner_params();
    let mut q = p.home.clone();
    let goal = [0.45, -0.3, 0.3];
    let distance = |q: &[f64]| {
        let h = p.robot.effector(q);
        (0..3).map(|k| (h[k] - goal[k]).powi(2)).sum::<f64>().sqrt()
    };
    let before = distance(&q);
    for _ in 0..10 {
        babble::engine::pose_towards(&p.robot, &mut q, goal, &[0, 1, 2], 5);
    }
    assert!(
        distance(&q) < 1e-3 && before > 0.03,
        "{before} → {}",
        distance(&q)
    );
    assert!(
        q.iter().all(|v| (-1.0..=1.0).contains(v)),
        "stays within the limits"
    );
}

/// Real robots' files from example-robot-data (`tests/robots/real`, see the README there):
/// babble's effector positions at several postures against pinocchio's, written by
/// `scripts/robot-fk-reference.py` into `tests/robots/real/fk-reference.json` (the script says
/// how to regenerate it). Mimic joints, Panda's and Romeo's fingers among them, follow their
/// masters. `BABBLE_FK_REFERENCE=FILE` checks another reference file, its URDF files beside it.
#[test]
fn real_robots_effectors_are_pinocchios_to_a_nanometre() {
    use babble::engine::urdf::{RobotSpec, load_tree_file};
    use std::path::PathBuf;

    let reference = std::env::var_os("BABBLE_FK_REFERENCE")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from("tests/robots/real/fk-reference.json"));
    let dir = reference.parent().map(PathBuf::from).unwrap_or_default();
    let text = std::fs::read_to_string(&reference)
        .unwrap_or_else(|e| panic!("{}: {e}", reference.display()));
    let document: serde_json::Value =
        serde_json::from_str(&text).unwrap_or_else(|e| panic!("{}: {e}", reference.display()));
    let numbers = |v: &serde_json::Value| -> Vec<f64> {
        let values = v.as_array().map(Vec::as_slice).unwrap_or_default();
        values
            .iter()
            .filter_map(serde_json::Value::as_f64)
            .collect()
    };
    let robots = document["robots"]
        .as_array()
        .map(Vec::as_slice)
        .unwrap_or_default();
    assert!(!robots.is_empty(), "{}: no robots", reference.display());
    let mut compared = 0;
    let mut wrong = Vec::new();
    for robot in robots {
        let (file, link) = (
            robot["file"].as_str().unwrap_or_default(),
            robot["effector_link"].as_str().unwrap_or_default(),
        );
        let spec = RobotSpec {
            effector_link: link.to_owned(),
            effector_point: [0.0; 3],
            active_joints: None,
            frozen_joints: Vec::new(),
        };
        let tree = load_tree_file(&dir.join(file), &spec)
            .unwrap_or_else(|e| panic!("{file}, effector {link}: {e}"));
        let names: Vec<&str> = tree.active().iter().map(|j| j.name.as_str()).collect();
        let listed: Vec<&str> = robot["joints"]
            .as_array()
            .map(Vec::as_slice)
            .unwrap_or_default()
            .iter()
            .filter_map(serde_json::Value::as_str)
            .collect();
        assert_eq!(names, listed, "{file}: the active joints");
        let configurations = robot["configurations"].as_array();
        for configuration in configurations.map(Vec::as_slice).unwrap_or_default() {
            let q = numbers(&configuration["q"]);
            let want = numbers(&configuration["position_m"]);
            assert_eq!((q.len(), want.len()), (names.len(), 3), "{file}");
            let got = tree.effector(&q);
            let off_m = (0..3).map(|i| (got[i] - want[i]).abs()).fold(0.0, f64::max);
            if off_m.is_nan() || off_m > 1e-9 {
                wrong.push(format!("{file} {link} at {q:?}: {got:?} vs {want:?}"));
            }
            compared += 1;
        }
    }
    assert!(
        wrong.is_empty(),
        "off by more than 1e-9 m:\n{}",
        wrong.join("\n")
    );
    assert!(compared >= robots.len() * 2, "{compared} postures");
}
