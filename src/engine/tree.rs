//! A serial chain read out of a kinematic tree (a robot described by URDF): forward kinematics
//! of one effector point, its Jacobian, and the whole tree's shape for drawing.
//!
//! URDF convention: child = parent · Trans(xyz) · Rz(yaw)·Ry(pitch)·Rx(roll) · motion, with the
//! motion Rot(axis, q) for revolute and continuous joints, Trans(axis · q) for prismatic ones and
//! the identity for fixed ones. Built by `engine::urdf`, which checks the file first.

use wide::f64x4;

use super::avx512::Avx512;
use super::sin_cos::{GuardedSinCos, exact_sin_cos};
#[cfg(target_arch = "x86_64")]
use super::sin_cos_x8::Guarded8;

/// What a joint does, as URDF names it (floating and planar joints are refused or, off the
/// effector's path, shown as fixed).
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum JointKind {
    Revolute,
    Continuous,
    Prismatic,
    Fixed,
}

impl JointKind {
    pub fn name(self) -> &'static str {
        match self {
            JointKind::Revolute => "revolute",
            JointKind::Continuous => "continuous",
            JointKind::Prismatic => "prismatic",
            JointKind::Fixed => "fixed",
        }
    }
}

/// A joint the learner commands.
#[derive(Clone, Debug, PartialEq)]
pub struct ActiveJoint {
    pub name: String,
    /// Never `Fixed`.
    pub kind: JointKind,
    /// Unit vector in the joint's frame.
    pub axis: [f64; 3],
    /// (lower, upper) in radians or metres; None for continuous joints and unlimited ones.
    pub limits: Option<(f64, f64)>,
    /// On the path from the root to the effector link.
    pub moves_effector: bool,
}

/// A rigid transform: p ↦ r·p + t.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Affine {
    r: [[f64; 3]; 3],
    t: [f64; 3],
}

impl Affine {
    pub(crate) const IDENTITY: Affine = Affine {
        r: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
        t: [0.0; 3],
    };

    /// Trans(xyz) · Rz(yaw)·Ry(pitch)·Rx(roll), URDF's `<origin>`.
    pub(crate) fn from_origin(xyz: [f64; 3], rpy: [f64; 3]) -> Affine {
        let (sr, cr) = rpy[0].sin_cos();
        let (sp, cp) = rpy[1].sin_cos();
        let (sy, cy) = rpy[2].sin_cos();
        Affine {
            r: [
                [cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
                [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
                [-sp, cp * sr, cp * cr],
            ],
            t: xyz,
        }
    }

    fn rotation(axis: [f64; 3], q_rad: f64) -> Affine {
        // Rodrigues: R = c·I + s·[k]× + (1 − c)·k kᵀ.
        let (s, c) = q_rad.sin_cos();
        let [x, y, z] = axis;
        let v = 1.0 - c;
        Affine {
            r: [
                [c + x * x * v, x * y * v - z * s, x * z * v + y * s],
                [y * x * v + z * s, c + y * y * v, y * z * v - x * s],
                [z * x * v - y * s, z * y * v + x * s, c + z * z * v],
            ],
            t: [0.0; 3],
        }
    }

    fn translation(t: [f64; 3]) -> Affine {
        Affine {
            t,
            ..Affine::IDENTITY
        }
    }

    fn then(&self, other: &Affine) -> Affine {
        let mut out = Affine::IDENTITY;
        for i in 0..3 {
            for j in 0..3 {
                out.r[i][j] = (0..3).map(|k| self.r[i][k] * other.r[k][j]).sum();
            }
        }
        out.t = self.apply(other.t);
        out
    }

    fn apply(&self, p: [f64; 3]) -> [f64; 3] {
        let r = &self.r;
        [
            r[0][0] * p[0] + r[0][1] * p[1] + r[0][2] * p[2] + self.t[0],
            r[1][0] * p[0] + r[1][1] * p[1] + r[1][2] * p[2] + self.t[1],
            r[2][0] * p[0] + r[2][1] * p[1] + r[2][2] * p[2] + self.t[2],
        ]
    }

    fn rotate(&self, v: [f64; 3]) -> [f64; 3] {
        let r = &self.r;
        [
            r[0][0] * v[0] + r[0][1] * v[1] + r[0][2] * v[2],
            r[1][0] * v[0] + r[1][1] * v[1] + r[1][2] * v[2],
            r[2][0] * v[0] + r[2][1] * v[1] + r[2][2] * v[2],
        ]
    }

    fn apply4(&self, p: [f64x4; 3]) -> [f64x4; 3] {
        let r = &self.r;
        let row = |i: usize| {
            p[0] * f64x4::splat(r[i][0])
                + p[1] * f64x4::splat(r[i][1])
                + p[2] * f64x4::splat(r[i][2])
                + f64x4::splat(self.t[i])
        };
        [row(0), row(1), row(2)]
    }
}

/// A joint's motion, given its value q (radians or metres).
fn motion(kind: JointKind, axis: [f64; 3], q: f64) -> Affine {
    match kind {
        JointKind::Revolute | JointKind::Continuous => Affine::rotation(axis, q),
        JointKind::Prismatic => Affine::translation([axis[0] * q, axis[1] * q, axis[2] * q]),
        JointKind::Fixed => Affine::IDENTITY,
    }
}

/// One joint of the whole tree, as the builder hands it over.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct TreeJoint {
    pub name: String,
    /// Floating and planar joints off the effector's path come as `Fixed`.
    pub kind: JointKind,
    pub parent: usize,
    pub child: usize,
    pub origin: Affine,
    /// Unit vector.
    pub axis: [f64; 3],
    pub limits: Option<(f64, f64)>,
    /// Index into the active joints, if the learner commands this joint.
    pub active: Option<usize>,
    /// The value of a joint that is neither active nor fixed.
    pub frozen: f64,
}

/// How a path joint moves the point beyond it; axis-aligned rotations are the common case in
/// URDF and need no Rodrigues.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Move {
    RotX,
    RotY,
    RotZ,
    Rot([f64; 3]),
    Slide([f64; 3]),
}

/// Groups of four rows the batched forward kinematics runs side by side.
const FK_GROUPS: usize = 2;

/// p ← fixed · Motion(q_active) · p.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Step {
    fixed: Affine,
    /// `fixed` has no rotation (URDF origins mostly have rpy = 0), so applying it is adding t.
    /// The products with the identity's zeros and ones would change nothing but a zero's sign.
    translation_only: bool,
    motion: Move,
    active: usize,
}

impl Step {
    /// The step on G groups of four points, one point per lane, group g at joint values
    /// v[g]: the motion is matched once for all of them.
    #[inline(always)]
    fn apply_groups<const G: usize>(
        &self,
        v: [f64x4; G],
        mut p: [[f64x4; 3]; G],
        sin_cos: &mut impl FnMut([f64x4; G]) -> [(f64x4, f64x4); G],
    ) -> [[f64x4; 3]; G] {
        match self.motion {
            Move::RotX => {
                for (p, (s, c)) in p.iter_mut().zip(sin_cos(v)) {
                    *p = [p[0], c * p[1] - s * p[2], s * p[1] + c * p[2]];
                }
            }
            Move::RotY => {
                for (p, (s, c)) in p.iter_mut().zip(sin_cos(v)) {
                    *p = [c * p[0] + s * p[2], p[1], c * p[2] - s * p[0]];
                }
            }
            Move::RotZ => {
                for (p, (s, c)) in p.iter_mut().zip(sin_cos(v)) {
                    *p = [c * p[0] - s * p[1], s * p[0] + c * p[1], p[2]];
                }
            }
            Move::Rot(k) => {
                let k = k.map(f64x4::splat);
                for (p, (s, c)) in p.iter_mut().zip(sin_cos(v)) {
                    // Rodrigues on the point: p c + (k × p) s + k (k·p)(1 − c).
                    let cross = [
                        k[1] * p[2] - k[2] * p[1],
                        k[2] * p[0] - k[0] * p[2],
                        k[0] * p[1] - k[1] * p[0],
                    ];
                    let along = (k[0] * p[0] + k[1] * p[1] + k[2] * p[2]) * (f64x4::ONE - c);
                    *p = [
                        p[0] * c + cross[0] * s + k[0] * along,
                        p[1] * c + cross[1] * s + k[1] * along,
                        p[2] * c + cross[2] * s + k[2] * along,
                    ];
                }
            }
            Move::Slide(k) => {
                for (p, v) in p.iter_mut().zip(v) {
                    *p = [
                        p[0] + f64x4::splat(k[0]) * v,
                        p[1] + f64x4::splat(k[1]) * v,
                        p[2] + f64x4::splat(k[2]) * v,
                    ];
                }
            }
        }
        if self.translation_only {
            let t = self.fixed.t.map(f64x4::splat);
            for p in &mut p {
                *p = [p[0] + t[0], p[1] + t[1], p[2] + t[2]];
            }
        } else {
            for p in &mut p {
                *p = self.fixed.apply4(*p);
            }
        }
        p
    }
}

#[derive(Clone, Debug, PartialEq)]
pub struct KinematicTree {
    name: String,
    links: Vec<String>,
    root: usize,
    /// Parents before children.
    joints: Vec<TreeJoint>,
    active: Vec<ActiveJoint>,
    /// For each active joint, its index into `joints`.
    active_index: Vec<usize>,
    effector_link: usize,
    effector_point_m: [f64; 3],
    /// The active joints between root and effector, root first.
    steps: Vec<Step>,
    /// The effector point in the frame after the last step.
    tail_m: [f64; 3],
}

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

        // Order parents before children (breadth first from the root) for the full-tree pass.
        let mut order = Vec::with_capacity(joints.len());
        let mut frontier = vec![root];
        while let Some(l) = frontier.pop() {
            for (j, joint) in joints.iter().enumerate() {
                if joint.parent == l {
                    order.push(j);
                    frontier.push(joint.child);
                }
            }
        }
        let mut remap = vec![0; joints.len()];
        for (new, &old) in order.iter().enumerate() {
            remap[old] = new;
        }
        let joints: Vec<TreeJoint> = order.iter().map(|&j| joints[j].clone()).collect();
        let path: Vec<usize> = path.iter().map(|&j| remap[j]).collect();

        let mut steps = Vec::new();
        let mut fixed = Affine::IDENTITY;
        for &j in &path {
            let joint = &joints[j];
            fixed = fixed.then(&joint.origin);
            match joint.active {
                Some(a) if joint.kind != JointKind::Fixed => {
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
                    });
                    fixed = Affine::IDENTITY;
                }
                _ => fixed = fixed.then(&motion(joint.kind, joint.axis, joint.frozen)),
            }
        }
        let tail_m = fixed.apply(effector_point_m);

        let mut active_index = vec![0; active_order.len()];
        let active = (0..active_order.len())
            .map(|a| {
                let j = joints
                    .iter()
                    .position(|joint| joint.active == Some(a))
                    .unwrap_or_default();
                active_index[a] = j;
                let joint = &joints[j];
                ActiveJoint {
                    name: joint.name.clone(),
                    kind: joint.kind,
                    axis: joint.axis,
                    limits: joint.limits,
                    moves_effector: path.contains(&j),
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
        }
    }

    /// m, the active joints in the learner's order.
    pub fn joints(&self) -> usize {
        self.active.len()
    }

    pub fn active(&self) -> &[ActiveJoint] {
        &self.active
    }

    /// The robot's name in its URDF.
    pub fn name(&self) -> &str {
        &self.name
    }

    pub fn root_link(&self) -> &str {
        &self.links[self.root]
    }

    pub fn effector_link(&self) -> &str {
        &self.links[self.effector_link]
    }

    /// The effector point in the effector link's frame, metres.
    pub fn effector_point_m(&self) -> [f64; 3] {
        self.effector_point_m
    }

    /// Effector position (x, y, z) in metres in the root frame for active joint values `q`
    /// (radians, or metres for prismatic joints).
    pub fn effector(&self, q: &[f64]) -> [f64; 3] {
        let mut p = self.tail_m;
        for step in self.steps.iter().rev() {
            let v = q[step.active];
            p = match step.motion {
                Move::RotX => {
                    let (s, c) = v.sin_cos();
                    [p[0], c * p[1] - s * p[2], s * p[1] + c * p[2]]
                }
                Move::RotY => {
                    let (s, c) = v.sin_cos();
                    [c * p[0] + s * p[2], p[1], -s * p[0] + c * p[2]]
                }
                Move::RotZ => {
                    let (s, c) = v.sin_cos();
                    [c * p[0] - s * p[1], s * p[0] + c * p[1], p[2]]
                }
                Move::Rot(axis) => Affine::rotation(axis, v).apply(p),
                Move::Slide(axis) => [p[0] + axis[0] * v, p[1] + axis[1] * v, p[2] + axis[2] * v],
            };
            p = step.fixed.apply(p);
        }
        p
    }

    /// Batched: `commands` holds rows of m values in the learner's units; the physical value is
    /// q_i = scale\[i\].0 + scale\[i\].1 · command_i ((mid, half) for normalised joints, (0, 1)
    /// otherwise). `axes` picks coordinates (x = 0, y = 1, z = 2); `out` receives rows of
    /// `axes.len()` values. Rows go through the path four at a time as SIMD lanes (FK_GROUPS
    /// such groups side by side), walking the effector point from the hand back to the root;
    /// joints off the path cost nothing.
    pub fn observe_batch(
        &self,
        commands: &[f64],
        scale: &[(f64, f64)],
        axes: &[usize],
        out: &mut [f64],
    ) {
        let (m, n) = (self.joints(), axes.len());
        if n == 0 {
            return;
        }
        let rows = out.len() / n;
        let x8 = Avx512::detect();
        for r in (0..rows).step_by(4 * FK_GROUPS) {
            // Past the last row, lanes repeat the final row.
            let offsets: [usize; 4 * FK_GROUPS] =
                std::array::from_fn(|k| (r + k).min(rows - 1) * m);
            let p = self.points_lanes::<FK_GROUPS>(x8, scale, |g, a| {
                f64x4::new(std::array::from_fn(|k| commands[offsets[4 * g + k] + a]))
            });
            for (g, p) in p.iter().enumerate() {
                let p = p.map(|c| c.to_array());
                let first = r + 4 * g;
                for k in 0..rows.saturating_sub(first).min(4) {
                    let slots = &mut out[(first + k) * n..(first + k + 1) * n];
                    for (slot, &axis) in slots.iter_mut().zip(axes) {
                        *slot = p[axis][k];
                    }
                }
            }
        }
    }

    /// Observes groups of four samples held in lanes: `q` holds m vectors per group (joint
    /// a's four commands), `out` receives `axes.len()` vectors per group.
    pub fn observe_lanes(
        &self,
        q: &[f64x4],
        scale: &[(f64, f64)],
        axes: &[usize],
        out: &mut [f64x4],
    ) {
        let (m, n) = (self.joints(), axes.len());
        let groups = out.len() / n.max(1);
        let write = |out: &mut [f64x4], first: usize, points: &[[f64x4; 3]]| {
            for (g, p) in points.iter().enumerate() {
                let slots = &mut out[(first + g) * n..(first + g + 1) * n];
                for (slot, &axis) in slots.iter_mut().zip(axes) {
                    *slot = p[axis];
                }
            }
        };
        let whole = groups - groups % FK_GROUPS;
        let x8 = Avx512::detect();
        for first in (0..whole).step_by(FK_GROUPS) {
            let p = self.points_lanes::<FK_GROUPS>(x8, scale, |g, a| q[(first + g) * m + a]);
            write(out, first, &p);
        }
        // The groups left over go alone rather than beside a repeated one.
        for first in whole..groups {
            let p = self.points_lanes::<1>(x8, scale, |_, a| q[first * m + a]);
            write(out, first, &p);
        }
    }

    /// The effector points of G groups of four lanes, group g's command of active
    /// joint a given by `command(g, a)`. Each group's point goes through the steps one after
    /// another, so the independent groups keep the core busy while one waits; the point walks
    /// from the hand back to the root, and joints off the path cost nothing. The sines of two
    /// groups go through one eight-lane evaluation where `x8` is given, each group's through
    /// four lanes otherwise: the same bits either way. Callers ask the CPU once, before their
    /// loop over the groups.
    #[inline(always)]
    fn points_lanes<const G: usize>(
        &self,
        x8: Option<Avx512>,
        scale: &[(f64, f64)],
        command: impl Fn(usize, usize) -> f64x4,
    ) -> [[f64x4; 3]; G] {
        #[cfg(target_arch = "x86_64")]
        if let Some(proof) = x8 {
            // SAFETY: `proof` exists only where the CPU runs AVX-512F.
            return unsafe { self.points_by_pairs::<G>(proof, scale, &command) }
                .unwrap_or_else(|| self.points_exact::<G>(scale, &command));
        }
        #[cfg(not(target_arch = "x86_64"))]
        let _ = x8;
        let mut fast = GuardedSinCos::default();
        let p = self.points_with(scale, &command, |v| v.map(|v| fast.eval(v)));
        if fast.all_in_range() {
            p
        } else {
            self.points_exact::<G>(scale, &command)
        }
    }

    /// [`KinematicTree::points_with`] with groups 2k and 2k + 1's sines in one eight-lane
    /// evaluation (a lone last group fills both halves). `None` where a lane fell outside the
    /// fast sine's range.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx512f")]
    fn points_by_pairs<const G: usize>(
        &self,
        proof: Avx512,
        scale: &[(f64, f64)],
        command: &impl Fn(usize, usize) -> f64x4,
    ) -> Option<[[f64x4; 3]; G]> {
        let mut fast = Guarded8::new(proof);
        let p = self.points_with(scale, command, |v: [f64x4; G]| {
            let mut out = [(f64x4::ZERO, f64x4::ZERO); G];
            for (out, v) in out.chunks_mut(2).zip(v.chunks(2)) {
                let (first, second) = fast.eval_pair(v[0], *v.last().unwrap_or(&v[0]));
                out[0] = first;
                if let Some(slot) = out.get_mut(1) {
                    *slot = second;
                }
            }
            out
        });
        fast.all_in_range().then_some(p)
    }

    /// The points again with `wide`'s own sine, for angles past the fast path's range.
    #[cold]
    #[inline(never)]
    fn points_exact<const G: usize>(
        &self,
        scale: &[(f64, f64)],
        command: &dyn Fn(usize, usize) -> f64x4,
    ) -> [[f64x4; 3]; G] {
        self.points_with(scale, command, |v| v.map(exact_sin_cos))
    }

    #[inline(always)]
    fn points_with<const G: usize>(
        &self,
        scale: &[(f64, f64)],
        command: impl Fn(usize, usize) -> f64x4,
        mut sin_cos: impl FnMut([f64x4; G]) -> [(f64x4, f64x4); G],
    ) -> [[f64x4; 3]; G] {
        let mut p = [self.tail_m.map(f64x4::splat); G];
        for step in self.steps.iter().rev() {
            let a = step.active;
            let (mid, half) = (f64x4::splat(scale[a].0), f64x4::splat(scale[a].1));
            let v: [f64x4; G] = std::array::from_fn(|g| mid + half * command(g, a));
            p = step.apply_groups(v, p, &mut sin_cos);
        }
        p
    }

    /// Every link's frame in the root frame, for the whole tree.
    fn link_frames(&self, q: &[f64]) -> Vec<Affine> {
        let mut frames = vec![Affine::IDENTITY; self.links.len()];
        for joint in &self.joints {
            let v = joint.active.map_or(joint.frozen, |a| q[a]);
            frames[joint.child] = frames[joint.parent]
                .then(&joint.origin)
                .then(&motion(joint.kind, joint.axis, v));
        }
        frames
    }

    /// Positional Jacobian ∂p/∂q (radians, metres), row-major 3 × m; zero columns for joints
    /// that don't move the effector.
    pub fn jacobian(&self, q: &[f64]) -> Vec<f64> {
        let m = self.joints();
        let frames = self.link_frames(q);
        let tip = frames[self.effector_link].apply(self.effector_point_m);
        let mut jac = vec![0.0; 3 * m];
        for (a, joint) in self.active.iter().enumerate() {
            if !joint.moves_effector {
                continue;
            }
            let tj = &self.joints[self.active_index[a]];
            // The joint's own frame: its parent's frame and origin, before its motion.
            let frame = frames[tj.parent].then(&tj.origin);
            let k = frame.rotate(tj.axis);
            let column = match tj.kind {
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
            };
            for (row, value) in column.iter().enumerate() {
                jac[row * m + a] = *value;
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::engine::urdf::{RobotSpec, built_in_tree, load_tree, normalising_scales};

    fn humanoid() -> KinematicTree {
        match built_in_tree("humanoid15") {
            Some(Ok(tree)) => tree,
            other => panic!("humanoid15 does not load: {other:?}"),
        }
    }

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
        let tree = humanoid();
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
        let tree = humanoid();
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
        let tree = humanoid();
        let moving: Vec<&str> = tree
            .active()
            .iter()
            .filter(|j| j.moves_effector)
            .map(|j| j.name.as_str())
            .collect();
        assert_eq!(moving.len(), 9, "{moving:?}");
        assert!(!moving.contains(&"NECK_Y") && !moving.contains(&"L_ELBOW_P"));
    }

    /// A chain with a prismatic joint, a general axis and rotated origins, for the Jacobian
    /// and the batch.
    const SKEW: &str = r#"<robot name="skew">
      <link name="a"/><link name="b"/><link name="c"/><link name="d"/><link name="e"/>
      <joint name="slide" type="prismatic"><parent link="a"/><child link="b"/>
        <origin xyz="0.1 0 0.2" rpy="0.3 -0.2 0.5"/><axis xyz="1 1 0"/>
        <limit lower="-0.2" upper="0.3" effort="1" velocity="1"/></joint>
      <joint name="tilt" type="revolute"><parent link="b"/><child link="c"/>
        <origin xyz="0 0.3 0" rpy="0 0.4 0"/><axis xyz="0.2 -0.5 1"/>
        <limit lower="-2" upper="1.5" effort="1" velocity="1"/></joint>
      <joint name="bolt" type="fixed"><parent link="c"/><child link="d"/>
        <origin xyz="0.05 0 -0.1" rpy="0.1 0.2 0.3"/></joint>
      <joint name="spin" type="continuous"><parent link="d"/><child link="e"/>
        <origin xyz="0.2 0 0" rpy="0 0 -0.7"/><axis xyz="0 1 0"/></joint>
    </robot>"#;

    fn skew() -> KinematicTree {
        let spec = RobotSpec {
            effector_link: "e".into(),
            effector_point: [0.1, 0.05, -0.02],
            active_joints: None,
            frozen_joints: Vec::new(),
        };
        match load_tree(SKEW, &spec) {
            Ok(tree) => tree,
            Err(e) => panic!("{e}"),
        }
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
        let tree = humanoid();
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
        let tree = skew();
        assert_eq!(tree.active()[0].kind, JointKind::Prismatic);
        for q in [[0.0, 0.0, 0.0], [0.1, -0.7, 2.0], [-0.15, 1.2, -0.4]] {
            check_jacobian(&tree, &q);
        }
    }

    #[test]
    fn batch_matches_one_at_a_time() {
        for tree in [humanoid(), skew()] {
            let m = tree.joints();
            let scale: Vec<(f64, f64)> = match normalising_scales(&tree) {
                Ok(s) => s,
                // The continuous joint has no limits: command it in radians.
                Err(_) => tree
                    .active()
                    .iter()
                    .map(|j| {
                        j.limits
                            .map_or((0.0, 1.0), |(l, u)| ((l + u) / 2.0, (u - l) / 2.0))
                    })
                    .collect(),
            };
            let commands: Vec<f64> = (0..7 * m).map(|k| (k as f64 * 0.61).sin()).collect();
            for axes in [&[0, 1, 2][..], &[0, 2], &[2], &[1, 0]] {
                let n = axes.len();
                let mut out = vec![f64::NAN; 7 * n];
                tree.observe_batch(&commands, &scale, axes, &mut out);
                for (row, x) in commands.chunks(m).zip(out.chunks(n)) {
                    let q: Vec<f64> = row
                        .iter()
                        .zip(&scale)
                        .map(|(c, (mid, half))| mid + half * c)
                        .collect();
                    let p = tree.effector(&q);
                    for (a, &axis) in x.iter().zip(axes) {
                        assert!((a - p[axis]).abs() < 1e-12, "{a} vs {}", p[axis]);
                    }
                }
            }
        }
    }

    #[test]
    fn lanes_past_the_fast_sines_range_are_wides_bit_for_bit() {
        let tree = humanoid();
        let scale = match normalising_scales(&tree) {
            Ok(scale) => scale,
            Err(e) => panic!("humanoid15 scales: {e}"),
        };
        let ordinary = |g: usize, a: usize| {
            f64x4::new(std::array::from_fn(|k| {
                ((g * 31 + a * 4 + k) as f64 * 0.37).sin()
            }))
        };
        // In range, the fast sine is wide's to the bit.
        assert_eq!(
            bits(&tree.points_lanes::<2>(Avx512::detect(), &scale, ordinary)),
            bits(&tree.points_exact::<2>(&scale, &ordinary))
        );
        // One huge command in one lane of one joint: every lane is wide's.
        let huge = |g: usize, a: usize| {
            let v = ordinary(g, a);
            let mut lanes = v.to_array();
            if (g, a) == (1, 3) {
                lanes[2] = 1e17;
            }
            f64x4::new(lanes)
        };
        let fast = tree.points_lanes::<2>(Avx512::detect(), &scale, huge);
        assert_eq!(bits(&fast), bits(&tree.points_exact::<2>(&scale, &huge)));
        assert_ne!(
            bits(&fast),
            bits(&tree.points_lanes::<2>(Avx512::detect(), &scale, ordinary))
        );
    }

    #[test]
    fn eight_lane_sines_give_the_four_lane_bits() {
        let Some(x8) = Avx512::detect() else {
            eprintln!("this CPU has no AVX-512: the eight-lane tree is not exercised");
            return;
        };
        let tree = humanoid();
        let scale = match normalising_scales(&tree) {
            Ok(scale) => scale,
            Err(e) => panic!("humanoid15 scales: {e}"),
        };
        for seed in 0..200u64 {
            // Commands of growing size; the last seeds put lanes past the fast sine's range.
            let size = if seed < 190 {
                0.5 + seed as f64 * 0.05
            } else {
                1e16
            };
            let command = |g: usize, a: usize| {
                f64x4::new(std::array::from_fn(|k| {
                    size * ((seed as usize * 97 + g * 31 + a * 4 + k) as f64 * 0.73).sin()
                }))
            };
            assert_eq!(
                bits(&tree.points_lanes::<2>(None, &scale, command)),
                bits(&tree.points_lanes::<2>(Some(x8), &scale, command)),
                "two groups, seed {seed}"
            );
            assert_eq!(
                bits(&tree.points_lanes::<1>(None, &scale, command)),
                bits(&tree.points_lanes::<1>(Some(x8), &scale, command)),
                "one group, seed {seed}"
            );
        }
    }

    fn bits(points: &[[f64x4; 3]]) -> Vec<[u64; 4]> {
        points
            .iter()
            .flatten()
            .map(|v| v.to_array().map(f64::to_bits))
            .collect()
    }

    #[test]
    fn segments_cover_the_whole_tree() {
        let tree = humanoid();
        let q = vec![0.0; 15];
        let segments = tree.segments(&q);
        // 19 joints plus the hand point.
        assert_eq!(segments.len(), 20);
        assert_eq!(tree.joint_origins(&q).len(), 15);
        assert_eq!(tree.root_link(), "base");
        assert_eq!(tree.effector_link(), "r_wrist");
    }
}
