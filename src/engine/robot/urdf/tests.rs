//! The URDF loader on small robots written for each check, and on the files in `tests/robots`.

use std::path::Path;

use super::built_in::{BUILT_IN_ROBOTS, built_in_spec, built_in_tree, built_in_urdf};
use super::error::UrdfError;
use super::load::{
    RobotSpec, check_limits_for_normalising, load_tree, load_tree_file, normalising_scales,
};
use super::parse::sole_leaf_link;
use crate::engine::robot::arm::Arm;

const LIMIT: &str = r#"<limit lower="-1" upper="1" effort="1" velocity="1"/>"#;

/// base → a (j1) → b (j2) → c (j3, fixed), with `extra` links and joints added.
fn robot(extra: &str) -> String {
    format!(
        r#"<robot name="t">
          <link name="base"/><link name="a"/><link name="b"/><link name="c"/>
          <joint name="j1" type="revolute"><parent link="base"/><child link="a"/>
            <origin xyz="0 0 0.1"/><axis xyz="0 0 1"/>{LIMIT}</joint>
          <joint name="j2" type="revolute"><parent link="a"/><child link="b"/>
            <origin xyz="0.3 0 0"/><axis xyz="0 1 0"/>{LIMIT}</joint>
          <joint name="j3" type="fixed"><parent link="b"/><child link="c"/>
            <origin xyz="0.2 0 0"/></joint>
          {extra}
        </robot>"#
    )
}

fn spec(effector: &str) -> RobotSpec {
    RobotSpec {
        effector_link: effector.into(),
        effector_point: [0.0; 3],
        active_joints: None,
        frozen_joints: Vec::new(),
    }
}

fn active(names: &[&str]) -> RobotSpec {
    RobotSpec {
        active_joints: Some(names.iter().map(|n| n.to_string()).collect()),
        ..spec("c")
    }
}

fn err(text: &str, spec: &RobotSpec) -> UrdfError {
    match load_tree(text, spec) {
        Ok(tree) => panic!("loaded {tree:?}"),
        Err(e) => {
            let line = e.to_string();
            assert!(!line.contains('\n') && !line.is_empty(), "{line}");
            e
        }
    }
}

#[test]
fn planar3_matches_the_planar_arm() {
    let text = include_str!("../../../../tests/robots/planar3.urdf");
    let tree = match load_tree(text, &spec("tip")) {
        Ok(t) => t,
        Err(e) => panic!("{e}"),
    };
    assert_eq!(sole_leaf_link(text).ok().as_deref(), Some("tip"));
    let arm = Arm::with_segments(vec![0.5, 0.3, 0.2]);
    for q in [
        [0.0, 0.0, 0.0],
        [0.3, -1.1, 2.0],
        [3.0, 1.5, -2.5],
        [-0.7, 0.2, 0.9],
    ] {
        let (p, expected) = (tree.effector(&q), arm.effector(&q));
        assert!((p[0] - expected[0]).abs() < 1e-12 && (p[1] - expected[1]).abs() < 1e-12);
        assert!(p[2].abs() < 1e-12);
    }
}

#[test]
fn the_template_loads_and_takes_every_movable_joint() {
    let tree = match load_tree(&robot(""), &spec("c")) {
        Ok(t) => t,
        Err(e) => panic!("{e}"),
    };
    let names: Vec<&str> = tree.active().iter().map(|j| j.name.as_str()).collect();
    assert_eq!(names, ["j1", "j2"]);
    let p = tree.effector(&[0.0, 0.0]);
    assert!((p[0] - 0.5).abs() < 1e-12 && (p[2] - 0.1).abs() < 1e-12);
    assert!(check_limits_for_normalising(&tree).is_ok());
}

#[test]
fn missing_file() {
    let e = load_tree_file(Path::new("/no/such/dir/robot.urdf"), &spec("c"));
    assert!(matches!(e, Err(UrdfError::Io(_))), "{e:?}");
}

#[test]
fn not_urdf_and_malformed_xml() {
    let e = err(
        include_str!("../../../../tests/robots/bad/not_urdf.urdf"),
        &spec("a"),
    );
    assert!(
        matches!(&e, UrdfError::NotUrdf(root) if root == "model"),
        "{e}"
    );
    let e = err(
        include_str!("../../../../tests/robots/bad/malformed.urdf"),
        &spec("a"),
    );
    assert!(matches!(e, UrdfError::MalformedXml(_)), "{e}");
    let e = err("robot, but not XML", &spec("a"));
    assert!(matches!(e, UrdfError::MalformedXml(_)), "{e}");
}

#[test]
fn unknown_names() {
    let e = err(&robot(""), &spec("hand"));
    assert!(matches!(e, UrdfError::UnknownEffectorLink { .. }), "{e}");
    let e = err(&robot(""), &active(&["j1", "j9"]));
    assert!(
        matches!(&e, UrdfError::UnknownJoint { role: "active", name, .. } if name == "j9"),
        "{e}"
    );
    let frozen = RobotSpec {
        frozen_joints: vec![("nope".into(), 0.1)],
        ..active(&["j1"])
    };
    let e = err(&robot(""), &frozen);
    assert!(
        matches!(e, UrdfError::UnknownJoint { role: "frozen", .. }),
        "{e}"
    );
    let e = err(&robot(""), &active(&["j1", "j1"]));
    assert!(matches!(e, UrdfError::RepeatedJoint(_)), "{e}");
}

#[test]
fn frozen_joints_fold_into_the_chain() {
    let frozen = RobotSpec {
        frozen_joints: vec![("j2".into(), -std::f64::consts::FRAC_PI_2)],
        ..active(&["j1"])
    };
    let tree = match load_tree(&robot(""), &frozen) {
        Ok(t) => t,
        Err(e) => panic!("{e}"),
    };
    // j2 about y by −90° turns the last 0.2 m from +x to +z.
    let p = tree.effector(&[0.0]);
    assert!(
        (p[0] - 0.3).abs() < 1e-12 && (p[2] - 0.3).abs() < 1e-12,
        "{p:?}"
    );
    let e = err(
        &robot(""),
        &RobotSpec {
            frozen_joints: vec![("j3".into(), 0.0)],
            ..active(&["j1"])
        },
    );
    assert!(matches!(e, UrdfError::FrozenKind { .. }), "{e}");
}

#[test]
fn not_a_tree() {
    let e = err(
        include_str!("../../../../tests/robots/bad/loop.urdf"),
        &spec("a"),
    );
    assert!(matches!(e, UrdfError::Loop(_)), "{e}");
    let two_parents =
        robot(r#"<joint name="j4" type="fixed"><parent link="a"/><child link="c"/></joint>"#);
    let e = err(&two_parents, &spec("c"));
    assert!(matches!(e, UrdfError::TwoParents { .. }), "{e}");
    let e = err(&robot(r#"<link name="stray"/>"#), &spec("c"));
    assert!(matches!(e, UrdfError::SeveralRoots(_)), "{e}");
}

#[test]
fn joint_kinds_on_and_off_the_path() {
    let e = err(&robot(""), &active(&["j1", "j3"]));
    assert!(
        matches!(e, UrdfError::ActiveKind { kind: "fixed", .. }),
        "{e}"
    );
    for kind in ["floating", "planar"] {
        let text = robot(&format!(
            r#"<link name="d"/><joint name="free" type="{kind}"><parent link="c"/><child link="d"/></joint>"#
        ));
        let e = err(&text, &spec("d"));
        assert!(matches!(e, UrdfError::UnsupportedOnPath { .. }), "{e}");
        // Off the path it is drawn and ignored.
        assert!(load_tree(&text, &spec("c")).is_ok());
    }
    let mimic = robot(&format!(
        r#"<link name="d"/><joint name="copy" type="revolute"><parent link="c"/><child link="d"/>
           <axis xyz="1 0 0"/>{LIMIT}<mimic joint="j1"/></joint>"#
    ));
    // On the path or off it, a mimic joint is left out of the default active joints ...
    for effector in ["c", "d"] {
        let tree = load_tree(&mimic, &spec(effector));
        assert_eq!(tree.map(|t| t.joints()).ok(), Some(2));
    }
    // ... and refused as an active one.
    let e = err(&mimic, &active(&["j1", "copy"]));
    assert!(matches!(e, UrdfError::MimicActive(_)), "{e}");
}

#[test]
fn off_path_active_joints_do_not_move_the_effector() {
    let text = robot(&format!(
        r#"<link name="head"/><joint name="pan" type="revolute"><parent link="a"/><child link="head"/>
           <origin xyz="0 0 0.2"/><axis xyz="0 0 1"/>{LIMIT}</joint>"#
    ));
    let tree = match load_tree(&text, &spec("c")) {
        Ok(t) => t,
        Err(e) => panic!("{e}"),
    };
    let moves: Vec<bool> = tree.active().iter().map(|j| j.moves_effector).collect();
    assert_eq!(moves, [true, true, false]);
    assert_eq!(
        tree.effector(&[0.2, 0.3, 0.0]),
        tree.effector(&[0.2, 0.3, 1.0])
    );
}

#[test]
fn numbers_must_be_finite() {
    let cases = [
        robot("").replacen(r#"xyz="0.3 0 0""#, r#"xyz="0.3 NaN 0""#, 1),
        robot("").replacen(
            r#"<origin xyz="0 0 0.1"/>"#,
            r#"<origin xyz="0 0 0.1" rpy="inf 0 0"/>"#,
            1,
        ),
        robot("").replacen(r#"<axis xyz="0 0 1"/>"#, r#"<axis xyz="0 0 inf"/>"#, 1),
        robot("").replacen(r#"lower="-1""#, r#"lower="nan""#, 1),
        robot("").replacen(r#"upper="1""#, r#"upper="inf""#, 1),
    ];
    for text in &cases {
        let e = err(text, &spec("c"));
        assert!(matches!(e, UrdfError::NonFinite(_)), "{e}");
    }
    let point = RobotSpec {
        effector_point: [0.0, f64::NAN, 0.0],
        ..spec("c")
    };
    assert!(matches!(err(&robot(""), &point), UrdfError::NonFinite(_)));
    let frozen = RobotSpec {
        frozen_joints: vec![("j2".into(), f64::INFINITY)],
        ..active(&["j1"])
    };
    assert!(matches!(err(&robot(""), &frozen), UrdfError::NonFinite(_)));
}

#[test]
fn axes_and_limits() {
    let zero = robot("").replacen(r#"<axis xyz="0 0 1"/>"#, r#"<axis xyz="0 0 0"/>"#, 1);
    assert!(matches!(err(&zero, &spec("c")), UrdfError::ZeroAxis(_)));
    let crossed = robot("").replacen(r#"lower="-1" upper="1""#, r#"lower="1" upper="-1""#, 1);
    let e = err(&crossed, &spec("c"));
    assert!(matches!(e, UrdfError::LowerAboveUpper { .. }), "{e}");
    // A revolute joint without <limit> can't be normalised; a continuous one spans one turn.
    let unlimited = |from: &str, to: &str| {
        let text = robot("").replacen(from, to, 1);
        let tree = match load_tree(&text, &spec("c")) {
            Ok(t) => t,
            Err(e) => panic!("{e}"),
        };
        assert_eq!(tree.active()[0].limits, None);
        tree
    };
    let e = check_limits_for_normalising(&unlimited(LIMIT, ""));
    assert!(
        matches!(&e, Err(UrdfError::NoLimits(j)) if j == "j1"),
        "{e:?}"
    );
    let continuous = unlimited(r#"type="revolute""#, r#"type="continuous""#);
    let scales = normalising_scales(&continuous).expect("one turn");
    assert_eq!(scales[0], (0.0, std::f64::consts::PI));
    // A non-unit axis is normalised.
    let long = robot("").replacen(r#"<axis xyz="0 0 1"/>"#, r#"<axis xyz="0 0 2"/>"#, 1);
    let tree = load_tree(&long, &spec("c"));
    assert_eq!(tree.map(|t| t.active()[0].axis).ok(), Some([0.0, 0.0, 1.0]));
}

#[test]
fn leaves() {
    let text = include_str!("../../../../tests/robots/bad/two_leaves.urdf");
    let e = sole_leaf_link(text);
    assert!(
        matches!(&e, Err(UrdfError::SeveralLeaves(l)) if l == "left, right"),
        "{e:?}"
    );
}

#[test]
fn built_ins_load() {
    let joints: Vec<Option<usize>> = BUILT_IN_ROBOTS
        .iter()
        .map(|name| built_in_tree(name).and_then(|t| t.ok()).map(|t| t.joints()))
        .collect();
    assert_eq!(joints, [Some(15), Some(6), Some(7)], "{BUILT_IN_ROBOTS:?}");
    assert!(built_in_urdf("nope").is_none() && built_in_spec("nope").is_none());
}

/// The template with link c holding `inner` (urdf-rs ignores a link's other elements).
fn robot_with_link_c_holding(inner: &str) -> String {
    robot("").replacen(
        r#"<link name="c"/>"#,
        &format!(r#"<link name="c">{inner}</link>"#),
        1,
    )
}

/// `levels` elements nested inside link c, itself at depth 2.
fn nested_in_link_c(levels: usize) -> String {
    robot_with_link_c_holding(&format!(
        "{}{}",
        "<x>".repeat(levels),
        "</x>".repeat(levels)
    ))
}

#[test]
fn deep_xml_is_refused_before_it_is_converted() {
    use super::scan::{URDF_DEPTH_LIMIT, URDF_ELEMENT_LIMIT};
    // Deep enough to overflow the stack in urdf-rs's conversion.
    let e = err(&nested_in_link_c(15_000), &spec("c"));
    assert!(matches!(e, UrdfError::TooDeep(URDF_DEPTH_LIMIT)), "{e}");
    assert!(e.to_string().contains("at most 256"), "{e}");
    assert!(load_tree(&nested_in_link_c(URDF_DEPTH_LIMIT - 2), &spec("c")).is_ok());
    let e = err(&nested_in_link_c(URDF_DEPTH_LIMIT - 1), &spec("c"));
    assert!(matches!(e, UrdfError::TooDeep(URDF_DEPTH_LIMIT)), "{e}");
    assert!(matches!(
        sole_leaf_link(&nested_in_link_c(15_000)),
        Err(UrdfError::TooDeep(URDF_DEPTH_LIMIT))
    ));

    let flat = robot_with_link_c_holding(&"<x/>".repeat(URDF_ELEMENT_LIMIT));
    let e = err(&flat, &spec("c"));
    assert!(matches!(e, UrdfError::TooManyElements(_)), "{e}");

    // Past a syntax error the first pass can't follow, deep text is refused as malformed ...
    let deep_after_error = format!("<robot><!x>{}", "<x>".repeat(15_000));
    let e = err(&deep_after_error, &spec("c"));
    assert!(matches!(e, UrdfError::MalformedXml(_)), "{e}");
    // ... and shallow text is left to urdf-rs, in its words as before.
    let e = err("<robot><!x><link name=\"a\"/></robot>", &spec("a"));
    assert!(matches!(e, UrdfError::MalformedXml(_)), "{e}");
    assert!(!e.to_string().contains(" at byte "), "{e}");
}

#[test]
fn extreme_axes_are_normalised_without_overflow() {
    let axis = |xyz: &str| {
        let text = robot("").replacen(
            r#"<axis xyz="0 0 1"/>"#,
            &format!(r#"<axis xyz="{xyz}"/>"#),
            1,
        );
        match load_tree(&text, &spec("c")) {
            Ok(tree) => tree.active()[0].axis,
            Err(e) => panic!("{xyz}: {e}"),
        }
    };
    let diagonal = axis("1e200 1e200 0");
    let half = std::f64::consts::FRAC_1_SQRT_2;
    assert!(
        (diagonal[0] - half).abs() < 1e-15 && (diagonal[1] - half).abs() < 1e-15,
        "{diagonal:?}"
    );
    assert_eq!(diagonal[2], 0.0);
    assert_eq!(axis("1e-200 0 0"), [1.0, 0.0, 0.0]);
    assert_eq!(axis("0 -5e-324 0"), [0.0, -1.0, 0.0]);
    let largest = axis("1.7976931348623157e308 1.7976931348623157e308 1.7976931348623157e308");
    assert!(
        largest
            .iter()
            .all(|c| (c - 3f64.sqrt().recip()).abs() < 1e-15),
        "{largest:?}"
    );
    // Ordinary axes keep the bits they had.
    let tilted = axis("0 3 4");
    assert_eq!(tilted, [0.0, 3.0 / 5.0, 4.0 / 5.0]);
}

/// The template as URDF `version`, with j1's origin rotated by `quat_xyzw`.
fn rotated_j1(version: &str, quat_xyzw: &str) -> String {
    robot("")
        .replacen(
            r#"<robot name="t">"#,
            &format!(r#"<robot name="t" version="{version}">"#),
            1,
        )
        .replacen(
            r#"<origin xyz="0 0 0.1"/>"#,
            &format!(r#"<origin xyz="0 0 0.1" quat_xyzw="{quat_xyzw}"/>"#),
            1,
        )
}

#[test]
fn origin_quaternions_must_be_finite_and_non_zero() {
    for quat in ["NaN 0 0 1", "0 0 inf 1", "0 -inf 0 0"] {
        let e = err(&rotated_j1("1.1", quat), &spec("c"));
        assert!(matches!(e, UrdfError::NonFinite(_)), "{quat}: {e}");
        assert!(e.to_string().contains(r#"quat_xyzw of joint "j1""#), "{e}");
    }
    let e = err(&rotated_j1("1.2", "0 0 0 0"), &spec("c"));
    assert!(
        matches!(&e, UrdfError::ZeroQuaternion(j) if j == "j1"),
        "{e}"
    );
    // A quarter turn about z takes the arm from +x to +y.
    let quarter = format!("0 0 {h} {h}", h = std::f64::consts::FRAC_1_SQRT_2);
    let tree = match load_tree(&rotated_j1("1.1", &quarter), &spec("c")) {
        Ok(t) => t,
        Err(e) => panic!("{e}"),
    };
    let p = tree.effector(&[0.0, 0.0]);
    assert!(p[0].abs() < 1e-12 && (p[1] - 0.5).abs() < 1e-12, "{p:?}");
    // Quaternions too large or too small to square are the rotations they stand for.
    for (quat, expected) in [
        ("0 0 1e200 1e200", [0.0, 0.5]),
        ("0 0 -1e-200 0", [-0.5, 0.0]),
    ] {
        let tree = match load_tree(&rotated_j1("1.1", quat), &spec("c")) {
            Ok(t) => t,
            Err(e) => panic!("{quat}: {e}"),
        };
        let p = tree.effector(&[0.0, 0.0]);
        let off = (p[0] - expected[0]).abs() + (p[1] - expected[1]).abs();
        assert!(off < 1e-12, "{quat}: {p:?}");
    }
    // Before URDF 1.1, quat_xyzw is ignored, as urdfdom does.
    assert!(load_tree(&rotated_j1("1.0", "NaN 0 0 0"), &spec("c")).is_ok());
}
