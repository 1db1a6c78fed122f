//! The kinematic tree checked on the built-in humanoid's regression vectors and against finite
//! differences and its own whole-tree frames.

use super::joints::JointKind;
use super::kinematic_tree::KinematicTree;
use crate::engine::robot::test_robots::{humanoid_tree, skew_tree};
use crate::engine::robot::urdf::load::normalising_scales;

/// All 15 values, with the regression vector's eight (WAIST_Y … R_ELBOW_Y) in place.
fn posture(listed: [f64; 8]) -> Vec<f64> {
    let mut q = vec![0.0; 15];
    q[1..4].copy_from_slice(&listed[..3]);
    q[5..10].copy_from_slice(&listed[3..]);
    q
}

fn assert_close(a: [f64; 3], b: [f64; 3], tol: f64) {
    let d = (0..3).map(|i| (a[i] - b[i]).abs()).fold(0.0, f64::max);
    assert!(d < tol, "{a:?} vs {b:?} (off by {d})");
}

#[test]
fn humanoid_regression_vectors() {
    let tree = humanoid_tree();
    assert_eq!(tree.joints(), 15);
    let elbow_y = tree
        .active()
        .iter()
        .position(|j| j.name == "R_ELBOW_Y")
        .unwrap_or(usize::MAX);
    let cases = [
        ([0.0; 8], [0.0, -0.207, -0.106], [0.0, -0.24, -0.022]),
        (
            [0.3, 0.2, -0.1, -0.8, -0.4, 0.5, -1.0, 0.7],
            [0.60408, -0.11134, 0.23893],
            [0.53668, -0.15232, 0.28278],
        ),
    ];
    for (listed, hand, wrist) in cases {
        let q = posture(listed);
        // The table gives five decimals: the model must round to it.
        assert_close(tree.effector(&q), hand, 5e-6);
        assert_close(tree.joint_origins(&q)[elbow_y], wrist, 5e-6);
        let last = tree.segments(&q).last().copied().unwrap_or_default();
        assert_close(last.1, tree.effector(&q), 1e-12);
    }
}

#[test]
fn humanoid_home_and_zero_normalised() {
    let tree = humanoid_tree();
    let home = [
        0.0, 0.0, 0.0, 0.0, 0.0, -0.5, -0.3, 0.0, -1.2, 0.0, -0.5, 0.3, 0.0, -1.2, 0.0,
    ];
    assert_close(tree.effector(&home), [0.466, -0.334, 0.302], 1e-3);
    let mids: Vec<f64> = normalising_scales(&tree)
        .unwrap_or_default()
        .iter()
        .map(|s| s.0)
        .collect();
    assert_eq!(mids.len(), 15);
    // humanoid15.md says "about (0.51, −0.53, 0.53)"; the table's model (which meets both
    // regression vectors) puts the raised hand here, with hip_z at its mid −0.04 m.
    let raised = tree.effector(&mids);
    assert_close(raised, [0.52468, -0.50371, 0.47109], 1e-5);
    assert_close(raised, [0.51, -0.53, 0.53], 0.06);
}

#[test]
fn nine_joints_move_the_hand() {
    let tree = humanoid_tree();
    let moving: Vec<&str> = tree
        .active()
        .iter()
        .filter(|j| j.moves_effector)
        .map(|j| j.name.as_str())
        .collect();
    assert_eq!(moving.len(), 9, "{moving:?}");
    assert!(!moving.contains(&"NECK_Y") && !moving.contains(&"L_ELBOW_P"));
}

fn check_jacobian(tree: &KinematicTree, q: &[f64]) {
    let m = tree.joints();
    let jac = tree.jacobian(q);
    let h = 1e-6;
    for i in 0..m {
        let (mut qp, mut qm) = (q.to_vec(), q.to_vec());
        qp[i] += h;
        qm[i] -= h;
        let (a, b) = (tree.effector(&qp), tree.effector(&qm));
        for row in 0..3 {
            let fd = (a[row] - b[row]) / (2.0 * h);
            assert!(
                (fd - jac[row * m + i]).abs() < 1e-7,
                "joint {i} row {row}: {fd} vs {}",
                jac[row * m + i]
            );
        }
    }
}

#[test]
fn jacobian_matches_finite_differences() {
    let tree = humanoid_tree();
    for k in 0..4 {
        let q: Vec<f64> = (0..15)
            .map(|i| ((i * 7 + k * 13) as f64 * 0.37).sin())
            .collect();
        check_jacobian(&tree, &q);
    }
    let jac = tree.jacobian(&[0.1; 15]);
    assert!(
        (0..3).all(|row| jac[row * 15 + 4] == 0.0),
        "NECK_Y moves nothing"
    );
    let tree = skew_tree();
    assert_eq!(tree.active()[0].kind, JointKind::Prismatic);
    for q in [[0.0, 0.0, 0.0], [0.1, -0.7, 2.0], [-0.15, 1.2, -0.4]] {
        check_jacobian(&tree, &q);
    }
}

#[test]
fn segments_cover_the_whole_tree() {
    let tree = humanoid_tree();
    let q = vec![0.0; 15];
    let segments = tree.segments(&q);
    // 19 joints plus the hand point.
    assert_eq!(segments.len(), 20);
    assert_eq!(tree.joint_origins(&q).len(), 15);
    assert_eq!(tree.root_link(), "base");
    assert_eq!(tree.effector_link(), "r_wrist");
}

/// The path walk of [`KinematicTree::effector`] against the product of every link's frame.
#[test]
fn the_effector_is_the_whole_trees_frames_within_rounding() {
    for tree in [humanoid_tree(), skew_tree()] {
        let m = tree.joints();
        for k in 0..20 {
            let q: Vec<f64> = (0..m)
                .map(|i| ((i * 5 + k * 11) as f64 * 0.43).sin())
                .collect();
            let hand = tree.segments(&q).last().copied().unwrap_or_default().1;
            assert_close(tree.effector(&q), hand, 1e-12);
        }
    }
}
