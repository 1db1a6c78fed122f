//! The loader on generated robots of tens of thousands of joints, as a long chain and as a
//! wide star: it finds links and joints by index, so such files load in time linear in their
//! size, and what it builds is checked against values worked out by hand.

use super::load::{RobotSpec, load_tree};
use super::parse::leaf_links;

const REVOLUTE_Z: &str =
    r#"<axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/>"#;

fn spec(effector: &str) -> RobotSpec {
    RobotSpec {
        effector_link: effector.into(),
        effector_point: [0.0; 3],
        active_joints: None,
        frozen_joints: Vec::new(),
    }
}

/// l0 → l1 → … → l`n`, each joint revolute about z and 1 mm along x from its parent; the joints
/// are written last to first, so file order is not the order parents come in.
fn chain(n: usize) -> String {
    let mut text = String::from("<robot name=\"chain\">\n");
    for i in 0..=n {
        text += &format!("<link name=\"l{i}\"/>\n");
    }
    for i in (1..=n).rev() {
        text += &format!(
            "<joint name=\"j{i}\" type=\"revolute\"><parent link=\"l{}\"/><child link=\"l{i}\"/>\
             <origin xyz=\"0.001 0 0\"/>{REVOLUTE_Z}</joint>\n",
            i - 1
        );
    }
    text + "</robot>\n"
}

/// `n` fixed joints from the base to leaves s1 … s`n`, each 1 m along y, and one revolute joint
/// to the hand, 1 m along x.
fn star(n: usize) -> String {
    let mut text =
        String::from("<robot name=\"star\">\n<link name=\"base\"/><link name=\"hand\"/>\n");
    for i in 1..=n {
        text += &format!("<link name=\"s{i}\"/>\n");
    }
    for i in 1..=n {
        text += &format!(
            "<joint name=\"f{i}\" type=\"fixed\"><parent link=\"base\"/><child link=\"s{i}\"/>\
             <origin xyz=\"0 1 0\"/></joint>\n"
        );
    }
    text += &format!(
        "<joint name=\"turn\" type=\"revolute\"><parent link=\"base\"/><child link=\"hand\"/>\
         <origin xyz=\"1 0 0\"/>{REVOLUTE_Z}</joint>\n"
    );
    text + "</robot>\n"
}

fn assert_close(a: [f64; 3], b: [f64; 3]) {
    let off = (0..3).map(|k| (a[k] - b[k]).abs()).fold(0.0, f64::max);
    assert!(off < 1e-9, "{a:?} vs {b:?}");
}

#[test]
fn a_chain_of_twenty_thousand_joints_loads() {
    let n = 20_000;
    let text = chain(n);
    assert_eq!(leaf_links(&text).ok(), Some(vec![format!("l{n}")]));
    let tree = match load_tree(&text, &spec(&format!("l{n}"))) {
        Ok(tree) => tree,
        Err(e) => panic!("{e}"),
    };
    assert_eq!(tree.joints(), n);
    assert_eq!(tree.root_link(), "l0");
    // Active joints come in file order, last joint first.
    assert_eq!(tree.active()[0].name, format!("j{n}"));
    assert_eq!(tree.active()[n - 1].name, "j1");
    assert!(tree.active().iter().all(|j| j.moves_effector));
    let mut q = vec![0.0; n];
    assert_close(tree.effector(&q), [n as f64 * 0.001, 0.0, 0.0]);
    // Turning j1 (next to the root) by 0.5 rad swings the n − 1 mm beyond it.
    q[n - 1] = 0.5;
    let beyond_m = (n - 1) as f64 * 0.001;
    let (sin, cos) = 0.5f64.sin_cos();
    assert_close(
        tree.effector(&q),
        [0.001 + beyond_m * cos, beyond_m * sin, 0.0],
    );
    let hand = tree.segments(&q).last().map(|s| s.1);
    assert_close(hand.unwrap_or_default(), tree.effector(&q));
}

#[test]
fn a_star_of_fifty_thousand_fixed_joints_loads() {
    let n = 50_000;
    let text = star(n);
    assert_eq!(leaf_links(&text).map(|l| l.len()).ok(), Some(n + 1));
    let hand = RobotSpec {
        effector_point: [0.5, 0.0, 0.0],
        ..spec("hand")
    };
    let tree = match load_tree(&text, &hand) {
        Ok(tree) => tree,
        Err(e) => panic!("{e}"),
    };
    assert_eq!(tree.joints(), 1);
    assert_eq!(tree.active()[0].name, "turn");
    let q = [std::f64::consts::FRAC_PI_2];
    assert_close(tree.effector(&q), [1.0, 0.5, 0.0]);
    let segments = tree.segments(&q);
    assert_eq!(segments.len(), n + 2);
    assert_close(segments[n / 2].1, [0.0, 1.0, 0.0]);
}
