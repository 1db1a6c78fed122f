//! Robots from URDF files (parsed by `urdf-rs`): which joints the learner commands, which link
//! carries the effector point, and the checks that make the result a tree babble can drive.
//! Meshes, inertia and dynamics are ignored.

use std::collections::HashMap;
use std::path::Path;

use super::text_file::{TextFileError, read_text_file};
use super::tree::{Affine, JointKind, KinematicTree, TreeJoint};

/// What babble needs beyond the URDF: the effector and the joints it learns.
#[derive(Clone, Debug, PartialEq)]
pub struct RobotSpec {
    pub effector_link: String,
    /// In the effector link's frame, metres.
    pub effector_point: [f64; 3],
    /// None: every revolute, continuous and prismatic joint of the URDF that is not a mimic
    /// joint, in file order.
    pub active_joints: Option<Vec<String>>,
    /// Values of joints that are neither active nor fixed; the others stay at 0.
    pub frozen_joints: Vec<(String, f64)>,
}

/// Why a URDF can't be used; each message is one line.
#[derive(Debug, thiserror::Error)]
pub enum UrdfError {
    #[error(transparent)]
    Io(#[from] TextFileError),
    #[error("malformed XML: {0}")]
    MalformedXml(String),
    #[error("not a URDF file: the root element is <{0}>, a URDF's is <robot>")]
    NotUrdf(String),
    #[error("invalid URDF: {0}")]
    Invalid(String),
    #[error("link {0:?} is defined twice; link names must be unique")]
    DuplicateLink(String),
    #[error("joint {0:?} is defined twice; joint names must be unique")]
    DuplicateJoint(String),
    #[error("joint {joint:?} names link {link:?}, which the URDF does not define")]
    UnknownLinkInJoint { joint: String, link: String },
    #[error("link {link:?} has two parent joints, {first:?} and {second:?}; a URDF must be a tree")]
    TwoParents {
        link: String,
        first: String,
        second: String,
    },
    #[error("the URDF has several root links ({0}); it must have exactly one")]
    SeveralRoots(String),
    #[error("kinematic loop through links {0}; a URDF must be a tree")]
    Loop(String),
    #[error("unknown effector link {link:?}; the links are {known}")]
    UnknownEffectorLink { link: String, known: String },
    #[error("unknown {role} joint {name:?}; the movable joints are {known}")]
    UnknownJoint {
        role: &'static str,
        name: String,
        known: String,
    },
    #[error("joint {0:?} is listed twice among the active and frozen joints")]
    RepeatedJoint(String),
    #[error(
        "active joint {joint:?} is {kind}; active joints must be revolute, continuous or prismatic"
    )]
    ActiveKind { joint: String, kind: &'static str },
    #[error(
        "frozen joint {joint:?} is {kind}; only revolute, continuous and prismatic joints can be frozen"
    )]
    FrozenKind { joint: String, kind: &'static str },
    #[error("active joint {0:?} is a mimic joint; babble commands every active joint itself")]
    MimicActive(String),
    #[error(
        "joint {joint:?} between the root and the effector link is {kind}; allowed there: revolute, continuous, prismatic, fixed"
    )]
    UnsupportedOnPath { joint: String, kind: &'static str },
    #[error(
        "joint {0:?} between the root and the effector link is a mimic joint; babble does not support mimic joints there"
    )]
    MimicOnPath(String),
    #[error("non-finite number in {0}; every number must be finite")]
    NonFinite(String),
    #[error("joint {0:?} has a zero axis; its axis must be a non-zero vector")]
    ZeroAxis(String),
    #[error("joint {joint:?} has lower limit {lower} above upper limit {upper}")]
    LowerAboveUpper {
        joint: String,
        lower: f64,
        upper: f64,
    },
    #[error(
        "joint {0:?} has no finite limits (lower < upper); babble learns robots from URDF in normalised joint units, which need them"
    )]
    NoLimits(String),
    #[error("the URDF has several leaf links ({0}); name the effector link")]
    SeveralLeaves(String),
}

/// The built-in robots (`assets/robots/NAME.urdf`).
pub const BUILT_IN_ROBOTS: &[&str] = &["humanoid15"];

pub fn built_in_urdf(name: &str) -> Option<&'static str> {
    match name {
        "humanoid15" => Some(include_str!("../../assets/robots/humanoid15.urdf")),
        _ => None,
    }
}

/// The right hand of the paper's humanoid: the thumb base, off the forearm axis so that the
/// forearm roll moves it; the 15 joints in the order of `shared/robots/humanoid15.md`.
pub fn built_in_spec(name: &str) -> Option<RobotSpec> {
    match name {
        "humanoid15" => Some(RobotSpec {
            effector_link: "r_wrist".into(),
            effector_point: [0.0, 0.033, -0.084],
            active_joints: Some(
                [
                    "hip_z",
                    "WAIST_Y",
                    "WAIST_P",
                    "WAIST_R",
                    "NECK_Y",
                    "R_SHOULDER_P",
                    "R_SHOULDER_R",
                    "R_SHOULDER_Y",
                    "R_ELBOW_P",
                    "R_ELBOW_Y",
                    "L_SHOULDER_P",
                    "L_SHOULDER_R",
                    "L_SHOULDER_Y",
                    "L_ELBOW_P",
                    "L_ELBOW_Y",
                ]
                .map(String::from)
                .to_vec(),
            ),
            frozen_joints: Vec::new(),
        }),
        _ => None,
    }
}

/// A built-in robot, loaded.
pub fn built_in_tree(name: &str) -> Option<Result<KinematicTree, UrdfError>> {
    Some(load_tree(built_in_urdf(name)?, &built_in_spec(name)?))
}

/// The largest URDF file read: meshes live in files of their own, so robot descriptions are
/// far smaller than this.
pub const URDF_FILE_LIMIT_BYTES: u64 = 16 << 20;

pub fn read_urdf_file(path: &Path) -> Result<String, UrdfError> {
    Ok(read_text_file(path, URDF_FILE_LIMIT_BYTES, "URDF")?)
}

pub fn load_tree_file(path: &Path, spec: &RobotSpec) -> Result<KinematicTree, UrdfError> {
    load_tree(&read_urdf_file(path)?, spec)
}

/// The name of the first element, once urdf-rs has found the text well-formed: serde does not
/// check the root's name, so `<foo>` would otherwise pass for an empty robot.
fn root_element(text: &str) -> Option<&str> {
    let mut rest = text;
    loop {
        let start = rest.find('<')?;
        rest = &rest[start..];
        if let Some(body) = rest.strip_prefix("<!--") {
            rest = &body[body.find("-->")? + 3..];
        } else if rest.starts_with("<?") || rest.starts_with("<!") {
            rest = &rest[rest.find('>')? + 1..];
        } else {
            let name = &rest[1..];
            let end = name
                .find(|c: char| c.is_whitespace() || c == '>' || c == '/')
                .unwrap_or(name.len());
            return Some(&name[..end]);
        }
    }
}

fn parse(text: &str) -> Result<urdf_rs::Robot, UrdfError> {
    let parsed = urdf_rs::read_from_string(text);
    let message = |e: &dyn std::fmt::Display| e.to_string().replace('\n', " ");
    match parsed {
        Err(e) => {
            let text_of_error = message(&e);
            // urdf-rs keeps its error kinds private; its XML parser's messages are these.
            let xml_error = ["Parse error", "not properly nested", "No elements found"]
                .iter()
                .any(|s| text_of_error.contains(s));
            if xml_error {
                Err(UrdfError::MalformedXml(text_of_error))
            } else {
                match root_element(text) {
                    Some(root) if root != "robot" => Err(UrdfError::NotUrdf(root.to_owned())),
                    _ => Err(UrdfError::Invalid(text_of_error)),
                }
            }
        }
        Ok(robot) => match root_element(text) {
            Some("robot") => Ok(robot),
            other => Err(UrdfError::NotUrdf(other.unwrap_or("").to_owned())),
        },
    }
}

fn kind_name(kind: &urdf_rs::JointType) -> &'static str {
    use urdf_rs::JointType as T;
    match kind {
        T::Revolute => "revolute",
        T::Continuous => "continuous",
        T::Prismatic => "prismatic",
        T::Fixed => "fixed",
        T::Floating => "floating",
        T::Planar => "planar",
        T::Spherical => "spherical",
    }
}

fn movable(kind: &urdf_rs::JointType) -> bool {
    use urdf_rs::JointType as T;
    matches!(kind, T::Revolute | T::Continuous | T::Prismatic)
}

fn finite(values: &[f64], what: impl FnOnce() -> String) -> Result<(), UrdfError> {
    if values.iter().all(|v| v.is_finite()) {
        Ok(())
    } else {
        Err(UrdfError::NonFinite(what()))
    }
}

/// Names joined by commas, their control characters escaped: a name may hold a newline
/// (`&#10;`), and each message is one line.
fn list(names: impl IntoIterator<Item = impl AsRef<str>>) -> String {
    let printable = |c: char| {
        if c.is_control() {
            c.escape_default().to_string()
        } else {
            c.to_string()
        }
    };
    names
        .into_iter()
        .map(|n| n.as_ref().chars().map(printable).collect::<String>())
        .collect::<Vec<_>>()
        .join(", ")
}

/// Links and structure checked: the links by index, each joint's (parent, child) indices, and
/// the root.
struct Structure {
    links: Vec<String>,
    ends: Vec<(usize, usize)>,
    root: usize,
}

fn structure(robot: &urdf_rs::Robot) -> Result<Structure, UrdfError> {
    let mut index = HashMap::new();
    for (i, link) in robot.links.iter().enumerate() {
        if index.insert(link.name.as_str(), i).is_some() {
            return Err(UrdfError::DuplicateLink(link.name.clone()));
        }
    }
    let mut joint_names = HashMap::new();
    let mut parent_of: Vec<Option<usize>> = vec![None; robot.links.len()];
    let mut ends = Vec::with_capacity(robot.joints.len());
    for (j, joint) in robot.joints.iter().enumerate() {
        if joint_names.insert(joint.name.as_str(), j).is_some() {
            return Err(UrdfError::DuplicateJoint(joint.name.clone()));
        }
        let find = |link: &str| {
            index
                .get(link)
                .copied()
                .ok_or_else(|| UrdfError::UnknownLinkInJoint {
                    joint: joint.name.clone(),
                    link: link.to_owned(),
                })
        };
        let (parent, child) = (find(&joint.parent.link)?, find(&joint.child.link)?);
        if let Some(first) = parent_of[child] {
            return Err(UrdfError::TwoParents {
                link: joint.child.link.clone(),
                first: robot.joints[first].name.clone(),
                second: joint.name.clone(),
            });
        }
        parent_of[child] = Some(j);
        ends.push((parent, child));
    }
    let roots: Vec<usize> = (0..robot.links.len())
        .filter(|&l| parent_of[l].is_none())
        .collect();
    let links: Vec<String> = robot.links.iter().map(|l| l.name.clone()).collect();
    let root = match roots.as_slice() {
        [root] => *root,
        [] if links.is_empty() => return Err(UrdfError::Invalid("the robot has no links".into())),
        [] => return Err(UrdfError::Loop(list(&links))),
        _ => {
            return Err(UrdfError::SeveralRoots(list(
                roots.iter().map(|&l| &links[l]),
            )));
        }
    };
    // With one parent each and a single root, links the root can't reach sit on a loop.
    let mut reached = vec![false; links.len()];
    reached[root] = true;
    let mut frontier = vec![root];
    while let Some(l) = frontier.pop() {
        for &(p, c) in &ends {
            if p == l && !reached[c] {
                reached[c] = true;
                frontier.push(c);
            }
        }
    }
    if reached.iter().any(|r| !r) {
        let on_loop = (0..links.len()).filter(|&l| !reached[l]).map(|l| &links[l]);
        return Err(UrdfError::Loop(list(on_loop)));
    }
    Ok(Structure { links, ends, root })
}

/// The links no joint leaves from, in file order.
pub fn leaf_links(urdf_text: &str) -> Result<Vec<String>, UrdfError> {
    let robot = parse(urdf_text)?;
    let s = structure(&robot)?;
    Ok((0..s.links.len())
        .filter(|&l| s.ends.iter().all(|&(p, _)| p != l))
        .map(|l| s.links[l].clone())
        .collect())
}

/// The only leaf link, for a file given without an effector link.
pub fn sole_leaf_link(urdf_text: &str) -> Result<String, UrdfError> {
    let mut leaves = leaf_links(urdf_text)?;
    if leaves.len() == 1 {
        Ok(leaves.remove(0))
    } else {
        Err(UrdfError::SeveralLeaves(list(&leaves)))
    }
}

/// The limits babble uses: none for continuous joints; none when `<limit>` is absent (urdf-rs
/// then gives lower = upper = 0) or, from URDF 1.2, unbounded; otherwise both finite.
fn limits_of(joint: &urdf_rs::Joint) -> Result<Option<(f64, f64)>, UrdfError> {
    let (lower, upper) = (joint.limit.lower, joint.limit.upper);
    let none = matches!(joint.joint_type, urdf_rs::JointType::Continuous)
        || (lower == 0.0 && upper == 0.0)
        || (lower == f64::NEG_INFINITY && upper == f64::INFINITY);
    if none {
        return Ok(None);
    }
    finite(&[lower, upper], || {
        format!("the limits of joint {:?}", joint.name)
    })?;
    if lower > upper {
        return Err(UrdfError::LowerAboveUpper {
            joint: joint.name.clone(),
            lower,
            upper,
        });
    }
    Ok(Some((lower, upper)))
}

/// Loads the chain from the root to `spec.effector_link` and the rest of the tree for drawing.
pub fn load_tree(urdf_text: &str, spec: &RobotSpec) -> Result<KinematicTree, UrdfError> {
    let robot = parse(urdf_text)?;
    let s = structure(&robot)?;
    let effector = s
        .links
        .iter()
        .position(|l| *l == spec.effector_link)
        .ok_or_else(|| UrdfError::UnknownEffectorLink {
            link: spec.effector_link.clone(),
            known: list(&s.links),
        })?;
    finite(&spec.effector_point, || "the effector point".into())?;

    let by_name: HashMap<&str, usize> = robot
        .joints
        .iter()
        .enumerate()
        .map(|(j, joint)| (joint.name.as_str(), j))
        .collect();
    let known = || {
        list(
            robot
                .joints
                .iter()
                .filter(|j| movable(&j.joint_type))
                .map(|j| &j.name),
        )
    };
    let find = |role: &'static str, name: &str| {
        by_name
            .get(name)
            .copied()
            .ok_or_else(|| UrdfError::UnknownJoint {
                role,
                name: name.to_owned(),
                known: known(),
            })
    };

    let active: Vec<usize> = match &spec.active_joints {
        Some(names) => names
            .iter()
            .map(|n| find("active", n))
            .collect::<Result<_, _>>()?,
        None => (0..robot.joints.len())
            .filter(|&j| movable(&robot.joints[j].joint_type) && robot.joints[j].mimic.is_none())
            .collect(),
    };
    let mut frozen = vec![0.0; robot.joints.len()];
    let mut named = vec![false; robot.joints.len()];
    for &j in &active {
        let joint = &robot.joints[j];
        if std::mem::replace(&mut named[j], true) {
            return Err(UrdfError::RepeatedJoint(joint.name.clone()));
        }
        if !movable(&joint.joint_type) {
            return Err(UrdfError::ActiveKind {
                joint: joint.name.clone(),
                kind: kind_name(&joint.joint_type),
            });
        }
        if joint.mimic.is_some() {
            return Err(UrdfError::MimicActive(joint.name.clone()));
        }
    }
    for (name, value) in &spec.frozen_joints {
        let j = find("frozen", name)?;
        let joint = &robot.joints[j];
        if std::mem::replace(&mut named[j], true) {
            return Err(UrdfError::RepeatedJoint(joint.name.clone()));
        }
        if !movable(&joint.joint_type) {
            return Err(UrdfError::FrozenKind {
                joint: joint.name.clone(),
                kind: kind_name(&joint.joint_type),
            });
        }
        finite(&[*value], || format!("the frozen value of joint {name:?}"))?;
        frozen[j] = *value;
    }

    // The joints from the effector link up to the root.
    let mut on_path = vec![false; robot.joints.len()];
    let mut link = effector;
    while let Some(j) = s.ends.iter().position(|&(_, c)| c == link) {
        on_path[j] = true;
        link = s.ends[j].0;
    }

    let mut joints = Vec::with_capacity(robot.joints.len());
    for (j, joint) in robot.joints.iter().enumerate() {
        let name = &joint.name;
        finite(&joint.origin.xyz[..], || {
            format!("the origin xyz of joint {name:?}")
        })?;
        finite(&joint.origin.rpy[..], || {
            format!("the origin rpy of joint {name:?}")
        })?;
        if on_path[j] {
            if !movable(&joint.joint_type) && joint.joint_type != urdf_rs::JointType::Fixed {
                return Err(UrdfError::UnsupportedOnPath {
                    joint: name.clone(),
                    kind: kind_name(&joint.joint_type),
                });
            }
            if joint.mimic.is_some() {
                return Err(UrdfError::MimicOnPath(name.clone()));
            }
        }
        let kind = match joint.joint_type {
            urdf_rs::JointType::Revolute => JointKind::Revolute,
            urdf_rs::JointType::Continuous => JointKind::Continuous,
            urdf_rs::JointType::Prismatic => JointKind::Prismatic,
            // Floating, planar and spherical joints off the path are drawn at their zero pose.
            _ => JointKind::Fixed,
        };
        let (axis, limits) = if kind == JointKind::Fixed {
            ([1.0, 0.0, 0.0], None)
        } else {
            let a = *joint.axis.xyz;
            finite(&a, || format!("the axis of joint {name:?}"))?;
            let norm = (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]).sqrt();
            if norm == 0.0 {
                return Err(UrdfError::ZeroAxis(name.clone()));
            }
            (a.map(|c| c / norm), limits_of(joint)?)
        };
        joints.push(TreeJoint {
            name: name.clone(),
            kind,
            parent: s.ends[j].0,
            child: s.ends[j].1,
            origin: Affine::from_origin(*joint.origin.xyz, *joint.origin.rpy),
            axis,
            limits,
            active: None,
            frozen: frozen[j],
        });
    }
    Ok(KinematicTree::build(
        robot.name.clone(),
        s.links,
        s.root,
        joints,
        &active,
        effector,
        spec.effector_point,
    ))
}

/// Errors naming the first active joint without finite limits lower < upper, which babble
/// needs to learn in normalised joint units (q = mid + q_n · half).
pub fn check_limits_for_normalising(tree: &KinematicTree) -> Result<(), UrdfError> {
    normalising_scales(tree).map(|_| ())
}

/// (mid, half) of every active joint, for `KinematicTree::observe_batch`.
pub fn normalising_scales(tree: &KinematicTree) -> Result<Vec<(f64, f64)>, UrdfError> {
    tree.active()
        .iter()
        .map(|joint| match joint.limits {
            Some((lower, upper)) if lower < upper => {
                Ok(((lower + upper) / 2.0, (upper - lower) / 2.0))
            }
            _ => Err(UrdfError::NoLimits(joint.name.clone())),
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::engine::Arm;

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
        let text = include_str!("../../tests/robots/planar3.urdf");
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
            include_str!("../../tests/robots/bad/not_urdf.urdf"),
            &spec("a"),
        );
        assert!(
            matches!(&e, UrdfError::NotUrdf(root) if root == "model"),
            "{e}"
        );
        let e = err(
            include_str!("../../tests/robots/bad/malformed.urdf"),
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
        let e = err(include_str!("../../tests/robots/bad/loop.urdf"), &spec("a"));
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
        let e = err(&mimic, &spec("d"));
        assert!(matches!(e, UrdfError::MimicOnPath(_)), "{e}");
        // Off the path, a mimic joint is left out of the default active joints ...
        let tree = load_tree(&mimic, &spec("c"));
        assert_eq!(tree.map(|t| t.joints()).ok(), Some(2));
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
        // A continuous joint, and a revolute one without <limit>, can't be normalised.
        for (from, to) in [(r#"type="revolute""#, r#"type="continuous""#), (LIMIT, "")] {
            let text = robot("").replacen(from, to, 1);
            let tree = match load_tree(&text, &spec("c")) {
                Ok(t) => t,
                Err(e) => panic!("{e}"),
            };
            assert_eq!(tree.active()[0].limits, None);
            let e = check_limits_for_normalising(&tree);
            assert!(
                matches!(&e, Err(UrdfError::NoLimits(j)) if j == "j1"),
                "{e:?}"
            );
        }
        // A non-unit axis is normalised.
        let long = robot("").replacen(r#"<axis xyz="0 0 1"/>"#, r#"<axis xyz="0 0 2"/>"#, 1);
        let tree = load_tree(&long, &spec("c"));
        assert_eq!(tree.map(|t| t.active()[0].axis).ok(), Some([0.0, 0.0, 1.0]));
    }

    #[test]
    fn leaves() {
        let text = include_str!("../../tests/robots/bad/two_leaves.urdf");
        let e = sole_leaf_link(text);
        assert!(
            matches!(&e, Err(UrdfError::SeveralLeaves(l)) if l == "left, right"),
            "{e:?}"
        );
    }

    #[test]
    fn built_ins_load() {
        for name in BUILT_IN_ROBOTS {
            let tree = built_in_tree(name).map(|t| t.map(|t| t.joints()).ok());
            assert_eq!(tree, Some(Some(15)));
        }
        assert!(built_in_urdf("nope").is_none() && built_in_spec("nope").is_none());
    }
}
