//! What babble does not read can't refuse a robot; what it reads is still checked strictly.

use super::error::UrdfError;
use super::load::{RobotSpec, load_tree};

const LIMIT: &str = r#"<limit lower="-1" upper="1" effort="1" velocity="1"/>"#;

/// base → a (j1, revolute about z) → b, with `link_a` inside link a, `in_joint` inside j1
/// and `extra` beside the links and joints.
fn robot(link_a: &str, in_joint: &str, extra: &str) -> String {
    format!(
        r#"<?xml version="1.0"?>
        <robot name="t" xmlns:xacro="http://www.ros.org/wiki/xacro">
          <link name="base"/>
          <link name="a">{link_a}</link>
          <link name="b"/>
          <joint name="j1" type="revolute"><parent link="base"/><child link="a"/>
            <origin xyz="0 0 0.1"/><axis xyz="0 0 1"/>{LIMIT}{in_joint}</joint>
          <joint name="j2" type="fixed"><parent link="a"/><child link="b"/>
            <origin xyz="0.3 0 0"/></joint>
          {extra}
        </robot>"#
    )
}

fn spec() -> RobotSpec {
    RobotSpec {
        effector_link: "b".into(),
        effector_point: [0.0; 3],
        active_joints: None,
        frozen_joints: Vec::new(),
    }
}

fn hand(text: &str) -> Result<[f64; 3], UrdfError> {
    load_tree(text, &spec()).map(|tree| tree.effector(&[std::f64::consts::FRAC_PI_2]))
}

#[test]
fn what_babble_does_not_read_can_not_refuse_a_robot() {
    let plain = hand(&robot("", "", "")).unwrap_or_else(|e| panic!("{e}"));
    let cases = [
        // An empty texture, as in iCub's file: urdf-rs wants a filename.
        robot("", "", r#"<material name="m"><texture/></material>"#),
        robot(
            r#"<visual><geometry><mesh/></geometry><material name="m"><texture/></material></visual>"#,
            "",
            "",
        ),
        // Geometry without its sizes, a collision without geometry, inertia without mass.
        robot(
            r#"<visual><geometry><box/></geometry></visual><collision/>
               <inertial><inertia ixx="heavy"/></inertial>"#,
            "",
            "",
        ),
        // Simulator and transmission extensions, with elements of their own.
        robot(
            "",
            "",
            r#"<gazebo reference="a"><material>Gazebo/Grey</material><sensor type="x"/></gazebo>
               <transmission name="t1"><joint name="j1"><hardwareInterface/></joint></transmission>"#,
        ),
        // Unknown elements and attributes, a joint's parts babble does not use.
        robot(
            r#"<sensor name="s"><camera/></sensor>"#,
            r#"<dynamics damping="a lot"/><safety_controller/><calibration rising="?"/>
               <xacro:property name="p"/>"#,
            r#"<xacro:macro name="m"><link/></xacro:macro><frame name="f" colour="red"/>"#,
        ),
    ];
    for text in cases {
        match hand(&text) {
            Ok(p) => assert_eq!(p, plain, "{text}"),
            Err(e) => panic!("{e}\n{text}"),
        }
    }
}

#[test]
fn what_babble_reads_is_still_checked() {
    let cases = [
        // A joint without its parent.
        robot("", "", "").replacen(r#"<parent link="base"/>"#, "", 1),
        // A limit whose number is not one.
        robot("", "", "").replacen(r#"upper="1""#, r#"upper="one""#, 1),
        // An axis with two numbers.
        robot("", "", "").replacen(r#"<axis xyz="0 0 1"/>"#, r#"<axis xyz="0 1"/>"#, 1),
        // A mimic without the joint it follows.
        robot("", "<mimic/>", ""),
    ];
    for text in cases {
        match hand(&text) {
            Ok(p) => panic!("loaded, the hand at {p:?}: {text}"),
            Err(e) => assert!(e.to_string().starts_with("invalid URDF"), "{e}"),
        }
    }
}

#[test]
fn malformed_xml_is_refused_even_where_babble_does_not_read() {
    for link_a in [
        "<visual><geometry></visual>",
        "<visual><geometry></box></visual>",
        "<visual>",
    ] {
        let text = robot(link_a, "", "");
        match hand(&text) {
            Ok(p) => panic!("loaded, the hand at {p:?}: {text}"),
            Err(e) => assert!(e.to_string().starts_with("malformed XML"), "{e}"),
        }
    }
}
