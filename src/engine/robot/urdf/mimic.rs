//! Mimic joints: a joint whose value is multiplier · (its master's value) + offset, as its URDF
//! `<mimic>` says (multiplier 1 and offset 0 unless given). A mimic of a mimic follows the
//! chain down to a joint that is no mimic; a chain that comes back on itself is refused.

use std::collections::HashMap;

use super::error::UrdfError;
use super::parse::{finite, kind_name, list, movable};
use crate::engine::robot::tree::joints::MimicJoint;

/// A mimic joint's value as a line in the value of the joint its chain of masters ends at.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct Resolved {
    /// Index into the URDF's joints; never itself a mimic joint.
    pub(super) master: usize,
    pub(super) multiplier: f64,
    pub(super) offset: f64,
}

/// The mimic joints as the URDF gives them, in file order, with their masters' indices.
/// A `<mimic>` in a joint that does not move (fixed, floating, planar, spherical) is ignored.
pub(super) fn mimic_joints(
    robot: &urdf_rs::Robot,
    by_name: &HashMap<&str, usize>,
) -> Result<Vec<(usize, usize, MimicJoint)>, UrdfError> {
    let mut mimics = Vec::new();
    for (j, joint) in robot.joints.iter().enumerate() {
        let Some(mimic) = joint.mimic.as_ref().filter(|_| movable(&joint.joint_type)) else {
            continue;
        };
        let master = by_name.get(mimic.joint.as_str()).copied().ok_or_else(|| {
            UrdfError::UnknownMimicMaster {
                joint: joint.name.clone(),
                master: mimic.joint.clone(),
            }
        })?;
        let master_joint = &robot.joints[master];
        if !movable(&master_joint.joint_type) {
            return Err(UrdfError::MimicMasterKind {
                joint: joint.name.clone(),
                master: master_joint.name.clone(),
                kind: kind_name(&master_joint.joint_type),
            });
        }
        let (multiplier, offset) = (mimic.multiplier.unwrap_or(1.0), mimic.offset.unwrap_or(0.0));
        finite(&[multiplier, offset], || {
            format!("the mimic multiplier or offset of joint {:?}", joint.name)
        })?;
        mimics.push((
            j,
            master,
            MimicJoint {
                name: joint.name.clone(),
                master: master_joint.name.clone(),
                multiplier,
                offset,
            },
        ));
    }
    Ok(mimics)
}

/// Each joint's value as a line in a joint that is no mimic (None for those), following
/// chains of mimic joints; `mimics` as [`mimic_joints`] gives them.
pub(super) fn resolve(
    joints: usize,
    mimics: &[(usize, usize, MimicJoint)],
    name: impl Fn(usize) -> String,
) -> Result<Vec<Option<Resolved>>, UrdfError> {
    let mut direct: Vec<Option<(usize, f64, f64)>> = vec![None; joints];
    for (j, master, mimic) in mimics {
        direct[*j] = Some((*master, mimic.multiplier, mimic.offset));
    }
    let mut resolved: Vec<Option<Resolved>> = vec![None; joints];
    let (mut done, mut walking) = (vec![false; joints], vec![false; joints]);
    for start in 0..joints {
        // Walk the masters down to a joint that is no mimic or one already resolved, then
        // resolve the joints walked through, nearest that end first.
        let mut walked = Vec::new();
        let mut j = start;
        while !done[j] {
            let Some((master, _, _)) = direct[j] else {
                done[j] = true;
                break;
            };
            if walking[j] {
                let from = walked.iter().position(|&w| w == j).unwrap_or(0);
                return Err(UrdfError::MimicCycle {
                    joint: name(j),
                    cycle: list(walked[from..].iter().map(|&w| name(w))),
                });
            }
            walked.push(j);
            walking[j] = true;
            j = master;
        }
        for &w in walked.iter().rev() {
            let Some((master, multiplier, offset)) = direct[w] else {
                continue;
            };
            resolved[w] = Some(match resolved[master] {
                None => Resolved {
                    master,
                    multiplier,
                    offset,
                },
                // value = multiplier · (m · q + o) + offset.
                Some(below) => Resolved {
                    master: below.master,
                    multiplier: multiplier * below.multiplier,
                    offset: multiplier * below.offset + offset,
                },
            });
            (done[w], walking[w]) = (true, false);
        }
    }
    Ok(resolved)
}
