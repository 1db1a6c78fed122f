//! Mimic joints anywhere in the tree: the forward kinematics, scalar and on lanes, its
//! Jacobian and the whole tree's frames against the same robot with each mimic joint commanded
//! explicitly at its master's value times its multiplier plus its offset.

use wide::f64x4;

use super::error::UrdfError;
use super::load::{RobotSpec, load_tree};
use crate::engine::robot::tree::kinematic_tree::KinematicTree;

const LIMIT: &str = r#"<limit lower="-1" upper="1" effort="1" velocity="1"/>"#;

/// base → a (j1, about z) → b (j2, about y) → c (copy, about a skew axis, `copy_mimic`) →
/// d (slide, along x, `slide_mimic`) → tip, with `extra` added.
fn robot(copy_mimic: &str, slide_mimic: &str, extra: &str) -> String {
    format!(
        r#"<robot name="m">
          <link name="base"/><link name="a"/><link name="b"/><link name="c"/><link name="d"/>
          <link name="tip"/>
          <joint name="j1" type="revolute"><parent link="base"/><child link="a"/>
            <origin xyz="0 0 0.1"/><axis xyz="0 0 1"/>{LIMIT}</joint>
          <joint name="j2" type="revolute"><parent link="a"/><child link="b"/>
            <origin xyz="0.3 0 0" rpy="0.1 0 0.2"/><axis xyz="0 1 0"/>{LIMIT}</joint>
          <joint name="copy" type="revolute"><parent link="b"/><child link="c"/>
            <origin xyz="0.2 0.05 0"/><axis xyz="1 1 0"/>{LIMIT}{copy_mimic}</joint>
          <joint name="slide" type="prismatic"><parent link="c"/><child link="d"/>
            <origin xyz="0.1 0 0"/><axis xyz="1 0 0"/>{LIMIT}{slide_mimic}</joint>
          <joint name="end" type="fixed"><parent link="d"/><child link="tip"/>
            <origin xyz="0.05 0 0.02"/></joint>
          {extra}
        </robot>"#
    )
}

fn spec(active: Option<&[&str]>, frozen: &[(&str, f64)]) -> RobotSpec {
    RobotSpec {
        effector_link: "tip".into(),
        effector_point: [0.01, 0.0, 0.0],
        active_joints: active.map(|names| names.iter().map(|n| n.to_string()).collect()),
        frozen_joints: frozen.iter().map(|(n, v)| (n.to_string(), *v)).collect(),
    }
}

fn tree(text: &str, spec: &RobotSpec) -> KinematicTree {
    load_tree(text, spec).unwrap_or_else(|e| panic!("{e}"))
}

fn err(text: &str, spec: &RobotSpec) -> UrdfError {
    match load_tree(text, spec) {
        Ok(tree) => panic!("loaded {tree:?}"),
        Err(e) => {
            let line = e.to_string();
            assert!(!line.contains('\n') && line.starts_with("joint "), "{line}");
            e
        }
    }
}

fn assert_close(a: [f64; 3], b: [f64; 3], tol: f64) {
    let d = (0..3).map(|i| (a[i] - b[i]).abs()).fold(0.0, f64::max);
    assert!(d <= tol, "{a:?} vs {b:?} (off by {d})");
}

/// A few postures of the two masters, in radians.
fn postures() -> Vec<[f64; 2]> {
    (0..6)
        .map(|k| [(k as f64 * 0.7).sin(), (k as f64 * 1.3 + 0.4).cos() * 0.9])
        .collect()
}

#[test]
fn mimic_joints_on_the_path_follow_their_masters() {
    // copy = 2 · j2 − 0.3; slide = −0.5 · copy + 0.1, a mimic of a mimic.
    let mimics = robot(
        r#"<mimic joint="j2" multiplier="2" offset="-0.3"/>"#,
        r#"<mimic joint="copy" multiplier="-0.5" offset="0.1"/>"#,
        "",
    );
    let mimic = tree(&mimics, &spec(None, &[]));
    let names: Vec<&str> = mimic.active().iter().map(|j| j.name.as_str()).collect();
    assert_eq!(names, ["j1", "j2"]);
    assert!(mimic.active().iter().all(|j| j.moves_effector));
    let explicit = tree(&robot("", "", ""), &spec(None, &[]));
    for [q1, q2] in postures() {
        let copy = 2.0 * q2 - 0.3;
        let slide = -0.5 * copy + 0.1;
        let want = explicit.effector(&[q1, q2, copy, slide]);
        let q = [q1, q2];
        assert_close(mimic.effector(&q), want, 1e-15);
        // The whole tree's frames carry the effector to the same point.
        let hand = mimic.segments(&q).last().copied().unwrap_or_default().1;
        assert_close(hand, want, 1e-15);
        // Each master's column is the sum of its own and its followers' columns.
        let (jm, je) = (
            mimic.jacobian(&q),
            explicit.jacobian(&[q1, q2, copy, slide]),
        );
        for row in 0..3 {
            let via_copy = 2.0 * (je[row * 4 + 2] - 0.5 * je[row * 4 + 3]);
            let expected = [je[row * 4], je[row * 4 + 1] + via_copy];
            for a in 0..2 {
                let got = jm[row * 2 + a];
                assert!(
                    (got - expected[a]).abs() < 1e-12,
                    "{got} vs {}",
                    expected[a]
                );
            }
        }
    }
    let mimics = mimic.mimic_joints();
    assert_eq!(mimics.len(), 2);
    assert_eq!(
        (mimics[1].name.as_str(), mimics[1].master.as_str()),
        ("slide", "copy")
    );
    assert_eq!((mimics[1].multiplier, mimics[1].offset), (-0.5, 0.1));
}

#[test]
fn mimic_joints_on_lanes_follow_their_masters() {
    let text = robot(
        r#"<mimic joint="j2" multiplier="2" offset="-0.3"/>"#,
        r#"<mimic joint="j1"/>"#,
        "",
    );
    let tree = tree(&text, &spec(None, &[]));
    let scale = [(0.1, 0.8), (-0.2, 0.7)];
    let command = |g: usize, a: usize| {
        f64x4::new(std::array::from_fn(|k| {
            ((g * 31 + a * 4 + k) as f64 * 0.37).sin()
        }))
    };
    for p in [
        tree.points_x4::<2>(&scale, command),
        tree.points_exact::<2>(&scale, &command),
    ] {
        for (g, p) in p.iter().enumerate() {
            for k in 0..4 {
                let q: Vec<f64> = (0..2)
                    .map(|a| scale[a].0 + scale[a].1 * command(g, a).to_array()[k])
                    .collect();
                let want = tree.effector(&q);
                let got = [0, 1, 2].map(|axis| p[axis].to_array()[k]);
                assert_close(got, want, 1e-12);
            }
        }
    }
}

#[test]
fn the_default_multiplier_is_one_and_the_offset_zero() {
    let mimic = tree(&robot(r#"<mimic joint="j2"/>"#, "", ""), &spec(None, &[]));
    let explicit = tree(&robot("", "", ""), &spec(None, &[]));
    for [q1, q2] in postures() {
        let want = explicit.effector(&[q1, q2, q2, 0.2]);
        assert_close(mimic.effector(&[q1, q2, 0.2]), want, 1e-15);
    }
}

#[test]
fn a_mimic_of_a_joint_not_active_follows_its_frozen_value() {
    let text = robot(
        r#"<mimic joint="j2" multiplier="2" offset="-0.3"/>"#,
        "",
        "",
    );
    let mimic = tree(&text, &spec(Some(&["j1", "slide"]), &[("j2", 0.4)]));
    let explicit = tree(&robot("", "", ""), &spec(None, &[]));
    for [q1, slide] in postures() {
        let want = explicit.effector(&[q1, 0.4, 2.0 * 0.4 - 0.3, slide]);
        assert_close(mimic.effector(&[q1, slide]), want, 1e-15);
    }
    // j1 alone, j2 at 0: copy stays at the offset.
    let mimic = tree(&text, &spec(Some(&["j1"]), &[]));
    let want = explicit.effector(&[0.3, 0.0, -0.3, 0.0]);
    assert_close(mimic.effector(&[0.3]), want, 1e-15);
}

#[test]
fn an_active_joint_off_the_path_moves_the_effector_through_its_mimic() {
    // A head joint off the path that the copy joint on the path follows.
    let text = robot(
        r#"<mimic joint="pan"/>"#,
        "",
        &format!(
            r#"<link name="head"/><joint name="pan" type="revolute"><parent link="a"/>
               <child link="head"/><axis xyz="0 0 1"/>{LIMIT}</joint>"#
        ),
    );
    let tree = tree(&text, &spec(None, &[]));
    let moves: Vec<(&str, bool)> = tree
        .active()
        .iter()
        .map(|j| (j.name.as_str(), j.moves_effector))
        .collect();
    assert_eq!(
        moves,
        [("j1", true), ("j2", true), ("slide", true), ("pan", true)]
    );
    assert_ne!(
        tree.effector(&[0.1, 0.2, 0.0, 0.0]),
        tree.effector(&[0.1, 0.2, 0.0, 0.5])
    );
}

#[test]
fn mimic_joints_that_cannot_be_followed_are_refused() {
    let any = spec(None, &[]);
    let e = err(&robot(r#"<mimic joint="nothing"/>"#, "", ""), &any);
    assert!(matches!(e, UrdfError::UnknownMimicMaster { .. }), "{e}");
    let e = err(&robot(r#"<mimic joint="end"/>"#, "", ""), &any);
    assert!(
        matches!(e, UrdfError::MimicMasterKind { kind: "fixed", .. }),
        "{e}"
    );
    // copy → slide → copy.
    let cycle = robot(r#"<mimic joint="slide"/>"#, r#"<mimic joint="copy"/>"#, "");
    let e = err(&cycle, &any);
    assert!(matches!(e, UrdfError::MimicCycle { .. }), "{e}");
    assert!(e.to_string().contains("(copy, slide)"), "{e}");
    let itself = robot(r#"<mimic joint="copy"/>"#, "", "");
    assert!(matches!(err(&itself, &any), UrdfError::MimicCycle { .. }));
    let infinite = robot("", r#"<mimic joint="j1" multiplier="inf"/>"#, "");
    let e = load_tree(&infinite, &any);
    assert!(matches!(e, Err(UrdfError::NonFinite(_))), "{e:?}");
}

#[test]
fn a_mimic_joint_is_neither_active_nor_frozen() {
    let text = robot(r#"<mimic joint="j2"/>"#, "", "");
    let e = load_tree(&text, &spec(Some(&["j1", "copy"]), &[]));
    assert!(matches!(e, Err(UrdfError::MimicActive(_))), "{e:?}");
    let e = load_tree(&text, &spec(None, &[("copy", 0.2)]));
    assert!(matches!(e, Err(UrdfError::FrozenMimic { .. })), "{e:?}");
}
