//! Building a [`KinematicTree`] from its joints: the joints ordered parents first, and the
//! effector's path read off as steps.

use super::affine::Affine;
use super::joints::{ActiveJoint, JointKind, TreeJoint, motion};
use super::kinematic_tree::KinematicTree;
use super::path::{Move, Step};

impl KinematicTree {
    /// `joints` must form a tree rooted at `root` (the URDF loader checks); `active_order`
    /// lists indices into `joints`. Every active joint on the root→effector path becomes a
    /// step; fixed and frozen joints fold into the steps' constant transforms.
    pub(crate) fn build(
        name: String,
        links: Vec<String>,
        root: usize,
        mut joints: Vec<TreeJoint>,
        active_order: &[usize],
        effector_link: usize,
        effector_point_m: [f64; 3],
    ) -> KinematicTree {
        for (a, &j) in active_order.iter().enumerate() {
            joints[j].active = Some(a);
        }
        // The joint that has each link as its child.
        let mut parent_joint = vec![None; links.len()];
        for (j, joint) in joints.iter().enumerate() {
            parent_joint[joint.child] = Some(j);
        }
        let mut path = Vec::new();
        let mut link = effector_link;
        while let Some(j) = parent_joint[link] {
            path.push(j);
            link = joints[j].parent;
        }
        path.reverse();

        // Order parents before children for the full-tree pass: from each link taken off the
        // stack, the joints leaving it in their given order.
        let mut leaving: Vec<Vec<usize>> = vec![Vec::new(); links.len()];
        for (j, joint) in joints.iter().enumerate() {
            leaving[joint.parent].push(j);
        }
        let mut order = Vec::with_capacity(joints.len());
        let mut frontier = vec![root];
        while let Some(l) = frontier.pop() {
            for &j in &leaving[l] {
                order.push(j);
                frontier.push(joints[j].child);
            }
        }
        let mut remap = vec![0; joints.len()];
        for (new, &old) in order.iter().enumerate() {
            remap[old] = new;
        }
        let mut given: Vec<Option<TreeJoint>> = joints.into_iter().map(Some).collect();
        let joints: Vec<TreeJoint> = order.iter().filter_map(|&j| given[j].take()).collect();
        let path: Vec<usize> = path.iter().map(|&j| remap[j]).collect();
        let mut on_path = vec![false; joints.len()];
        for &j in &path {
            on_path[j] = true;
        }

        let mut steps = Vec::new();
        let mut fixed = Affine::IDENTITY;
        // The active joints that move the effector through a mimic joint on the path.
        let mut drives_path = vec![false; active_order.len()];
        for &j in &path {
            let joint = &joints[j];
            fixed = fixed.then(&joint.origin);
            let driver = match (joint.active, joint.follows) {
                (Some(a), _) => Some((a, None)),
                (None, Some(follow)) => Some((follow.active, Some(follow))),
                (None, None) => None,
            };
            match driver {
                Some((a, follow)) if joint.kind != JointKind::Fixed => {
                    let axis = joint.axis;
                    let motion = match joint.kind {
                        JointKind::Prismatic => Move::Slide(axis),
                        _ if axis == [1.0, 0.0, 0.0] => Move::RotX,
                        _ if axis == [0.0, 1.0, 0.0] => Move::RotY,
                        _ if axis == [0.0, 0.0, 1.0] => Move::RotZ,
                        _ => Move::Rot(axis),
                    };
                    steps.push(Step {
                        fixed,
                        translation_only: fixed.r == Affine::IDENTITY.r,
                        motion,
                        active: a,
                        follow,
                    });
                    drives_path[a] |= follow.is_some();
                    fixed = Affine::IDENTITY;
                }
                _ => fixed = fixed.then(&motion(joint.kind, joint.axis, joint.frozen)),
            }
        }
        let tail_m = fixed.apply(effector_point_m);

        let mut active_index = vec![0; active_order.len()];
        for (j, joint) in joints.iter().enumerate() {
            if let Some(a) = joint.active {
                active_index[a] = j;
            }
        }
        let active = active_index
            .iter()
            .enumerate()
            .map(|(a, &j)| {
                let joint = &joints[j];
                ActiveJoint {
                    name: joint.name.clone(),
                    kind: joint.kind,
                    axis: joint.axis,
                    limits: joint.limits,
                    moves_effector: on_path[j] || drives_path[a],
                }
            })
            .collect();
        KinematicTree {
            name,
            links,
            root,
            joints,
            active,
            active_index,
            effector_link,
            effector_point_m,
            steps,
            tail_m,
            path,
            mimics: Vec::new(),
        }
    }
}
