//! Every link's frame of a kinematic tree at a posture: the positional Jacobian of the effector
//! and the tree's shape for drawing.

use super::affine::Affine;
use super::joints::{JointKind, TreeJoint, motion};
use super::kinematic_tree::KinematicTree;

impl KinematicTree {
    /// Every link's frame in the root frame, for the whole tree.
    fn link_frames(&self, q: &[f64]) -> Vec<Affine> {
        let mut frames = vec![Affine::IDENTITY; self.links.len()];
        for joint in &self.joints {
            let v = joint.value(q);
            frames[joint.child] = frames[joint.parent]
                .then(&joint.origin)
                .then(&motion(joint.kind, joint.axis, v));
        }
        frames
    }

    /// Positional Jacobian ∂p/∂q (radians, metres), row-major 3 × m; zero columns for joints
    /// that don't move the effector. A mimic joint on the path adds its own column, times its
    /// multiplier, to the column of the active joint it follows.
    pub fn jacobian(&self, q: &[f64]) -> Vec<f64> {
        let m = self.joints();
        let frames = self.link_frames(q);
        let tip = frames[self.effector_link].apply(self.effector_point_m);
        let mut jac = vec![0.0; 3 * m];
        // The motion's own column: the joint's frame is its parent's frame and origin, before
        // its motion.
        let column = |tj: &TreeJoint| {
            let frame = frames[tj.parent].then(&tj.origin);
            let k = frame.rotate(tj.axis);
            match tj.kind {
                JointKind::Prismatic => k,
                _ => {
                    let d = [
                        tip[0] - frame.t[0],
                        tip[1] - frame.t[1],
                        tip[2] - frame.t[2],
                    ];
                    [
                        k[1] * d[2] - k[2] * d[1],
                        k[2] * d[0] - k[0] * d[2],
                        k[0] * d[1] - k[1] * d[0],
                    ]
                }
            }
        };
        let moving = || {
            self.path
                .iter()
                .map(|&j| &self.joints[j])
                .filter(|tj| tj.kind != JointKind::Fixed)
        };
        for tj in moving() {
            if let Some(a) = tj.active {
                for (row, value) in column(tj).iter().enumerate() {
                    jac[row * m + a] = *value;
                }
            }
        }
        for tj in moving() {
            if let (None, Some(follow)) = (tj.active, tj.follows) {
                for (row, value) in column(tj).iter().enumerate() {
                    jac[row * m + follow.active] += follow.multiplier * value;
                }
            }
        }
        jac
    }

    /// For drawing: segments (from, to) in metres joining each link's origin to its children's
    /// origins over the whole tree, then one from the effector link's origin to the effector
    /// point.
    pub fn segments(&self, q: &[f64]) -> Vec<([f64; 3], [f64; 3])> {
        let frames = self.link_frames(q);
        let mut segments: Vec<_> = self
            .joints
            .iter()
            .map(|joint| (frames[joint.parent].t, frames[joint.child].t))
            .collect();
        let hand = &frames[self.effector_link];
        segments.push((hand.t, hand.apply(self.effector_point_m)));
        segments
    }

    /// The origins of the active joints' frames (before their own motion), in order.
    pub fn joint_origins(&self, q: &[f64]) -> Vec<[f64; 3]> {
        let frames = self.link_frames(q);
        self.active_index
            .iter()
            .map(|&j| {
                let joint = &self.joints[j];
                frames[joint.parent].then(&joint.origin).t
            })
            .collect()
    }
}
