//! From a URDF to a [`KinematicTree`]: which joints the learner commands, which link carries the
//! effector point, the checks on the effector's path, and the joint units for normalising.

use std::collections::HashMap;
use std::path::Path;

use super::error::UrdfError;
use super::mimic::{mimic_joints, resolve};
use super::parse::{ParsedUrdf, Structure, finite, kind_name, list, movable};
use crate::engine::robot::joint_space::JointSpace;
use crate::engine::robot::tree::affine::Affine;
use crate::engine::robot::tree::joints::{ActiveJoint, Follow, JointKind, TreeJoint};
use crate::engine::robot::tree::kinematic_tree::KinematicTree;
use crate::engine::text_file::read_text_file;

/// What babble needs beyond the URDF: the effector and the joints it learns.
#[derive(Clone, Debug, PartialEq)]
pub struct RobotSpec {
    /// The name of the URDF link that carries the effector point.
    pub effector_link: String,
    /// In the effector link's frame, metres.
    pub effector_point: [f64; 3],
    /// None: every revolute, continuous and prismatic joint of the URDF that is not a mimic
    /// joint, in file order.
    pub active_joints: Option<Vec<String>>,
    /// Values of joints that are neither active, fixed nor mimic joints; the others stay at 0,
    /// and mimic joints follow their masters.
    pub frozen_joints: Vec<(String, f64)>,
}

/// The largest URDF file read: meshes live in files of their own, so robot descriptions are
/// far smaller than this.
pub const URDF_FILE_LIMIT_BYTES: u64 = 16 << 20;

/// The text of the URDF file at `path`, refused past [`URDF_FILE_LIMIT_BYTES`].
pub fn read_urdf_file(path: &Path) -> Result<String, UrdfError> {
    Ok(read_text_file(path, URDF_FILE_LIMIT_BYTES, "URDF")?)
}

/// [`load_tree`] on the URDF file at `path`.
pub fn load_tree_file(path: &Path, spec: &RobotSpec) -> Result<KinematicTree, UrdfError> {
    load_tree(&read_urdf_file(path)?, spec)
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

/// `a` scaled to length 1, None if it is the zero vector. The squared norm overflows past
/// about 1e154 and loses precision below about 1e-154: such axes are first divided by their
/// largest component.
fn unit_axis(a: [f64; 3]) -> Option<[f64; 3]> {
    let unit = |a: [f64; 3]| {
        let norm_squared = a[0] * a[0] + a[1] * a[1] + a[2] * a[2];
        (norm_squared.is_finite() && norm_squared >= f64::MIN_POSITIVE)
            .then(|| a.map(|c| c / norm_squared.sqrt()))
    };
    unit(a).or_else(|| {
        let largest = a.iter().fold(0.0f64, |m, c| m.max(c.abs()));
        (largest > 0.0)
            .then(|| unit(a.map(|c| c / largest)))
            .flatten()
    })
}

/// Loads the chain from the root to `spec.effector_link` and the rest of the tree for drawing.
pub fn load_tree(urdf_text: &str, spec: &RobotSpec) -> Result<KinematicTree, UrdfError> {
    ParsedUrdf::parse(urdf_text)?.into_tree(spec)
}

impl ParsedUrdf {
    /// [`load_tree`] on a URDF already read.
    pub fn into_tree(self, spec: &RobotSpec) -> Result<KinematicTree, UrdfError> {
        tree_of(self.robot, self.structure, spec)
    }
}

fn tree_of(
    robot: urdf_rs::Robot,
    s: Structure,
    spec: &RobotSpec,
) -> Result<KinematicTree, UrdfError> {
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
    if active.is_empty() {
        return Err(UrdfError::NoActiveJoints(match spec.active_joints {
            Some(_) => match known() {
                none if none.is_empty() => {
                    "active joints: none given, and the URDF has no movable joint".into()
                }
                known => format!("active joints: none given; the movable joints are {known}"),
            },
            None => "the URDF has no movable joint that is not a mimic joint".to_string(),
        }));
    }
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
        if let Some(mimic) = &joint.mimic {
            return Err(UrdfError::FrozenMimic {
                joint: joint.name.clone(),
                master: mimic.joint.clone(),
            });
        }
        finite(&[*value], || format!("the frozen value of joint {name:?}"))?;
        frozen[j] = *value;
    }

    // A mimic joint follows the active joint its masters lead to, or keeps the frozen value
    // it gets from a master that is not active.
    let mimics = mimic_joints(&robot, &by_name)?;
    let resolved = resolve(robot.joints.len(), &mimics, |j| {
        robot.joints[j].name.clone()
    })?;
    let mut active_of = vec![None; robot.joints.len()];
    for (a, &j) in active.iter().enumerate() {
        active_of[j] = Some(a);
    }
    let mut follows = vec![None; robot.joints.len()];
    for (j, r) in resolved.iter().enumerate() {
        let Some(r) = r else { continue };
        match active_of[r.master] {
            Some(active) => {
                follows[j] = Some(Follow {
                    active,
                    multiplier: r.multiplier,
                    offset: r.offset,
                });
            }
            None => frozen[j] = r.multiplier * frozen[r.master] + r.offset,
        }
    }

    // The joints from the effector link up to the root.
    let mut on_path = vec![false; robot.joints.len()];
    let mut link = effector;
    while let Some(j) = s.parent_joint[link] {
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
        if on_path[j]
            && !movable(&joint.joint_type)
            && joint.joint_type != urdf_rs::JointType::Fixed
        {
            return Err(UrdfError::UnsupportedOnPath {
                joint: name.clone(),
                kind: kind_name(&joint.joint_type),
            });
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
            let axis = unit_axis(a).ok_or_else(|| UrdfError::ZeroAxis(name.clone()))?;
            (axis, limits_of(joint)?)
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
            follows: follows[j],
            frozen: frozen[j],
        });
    }
    let mut tree = KinematicTree::build(
        robot.name.clone(),
        s.links,
        s.root,
        joints,
        &active,
        effector,
        spec.effector_point,
    );
    tree.mimics = mimics.into_iter().map(|(_, _, mimic)| mimic).collect();
    Ok(tree)
}

/// The units the learner commands `tree`'s active joints in: normalised over each joint's
/// [`normalising_limits`] (those must have been checked, see [`check_limits_for_normalising`]),
/// or physical, clamped to the joints' limits.
pub fn joint_space(tree: &KinematicTree, normalised: bool) -> JointSpace {
    if normalised {
        let limits: Vec<(f64, f64)> = tree
            .active()
            .iter()
            .map(|j| normalising_limits(j).unwrap_or((-1.0, 1.0)))
            .collect();
        JointSpace::normalised(&limits)
    } else {
        let limits: Vec<Option<(f64, f64)>> = tree.active().iter().map(|j| j.limits).collect();
        JointSpace::physical(&limits)
    }
}

/// Errors naming the first active joint without finite limits lower < upper, which babble
/// needs to learn in normalised joint units (q = mid + q_n · half).
pub fn check_limits_for_normalising(tree: &KinematicTree) -> Result<(), UrdfError> {
    normalising_scales(tree).map(|_| ())
}

/// (mid, half) of every active joint, for `KinematicTree::observe_batch`: over its limits, or
/// over one turn, [−π, π], for a continuous joint without them.
pub fn normalising_scales(tree: &KinematicTree) -> Result<Vec<(f64, f64)>, UrdfError> {
    tree.active()
        .iter()
        .map(|joint| match normalising_limits(joint) {
            Some((lower, upper)) if lower < upper => {
                Ok(((lower + upper) / 2.0, (upper - lower) / 2.0))
            }
            _ => Err(UrdfError::NoLimits(joint.name.clone())),
        })
        .collect()
}

/// The interval a joint's normalised value spans: its limits, or one turn for a continuous
/// joint without them.
pub fn normalising_limits(joint: &ActiveJoint) -> Option<(f64, f64)> {
    match (joint.limits, joint.kind) {
        (Some(limits), _) => Some(limits),
        (None, JointKind::Continuous) => Some((-std::f64::consts::PI, std::f64::consts::PI)),
        (None, _) => None,
    }
}
