//! The forward kinematics of [`KinematicTree::effector`] on groups of four samples, one per
//! lane, with the fast sine of [`super::sin_cos_x4`]. A general axis turns the point by
//! Rodrigues' formula rather than by its matrix, and the sines are `wide`'s rather than the
//! standard library's, so the points are f(q) to within rounding (tested below), not its bits.

use wide::f64x4;

use super::sin_cos_x4::{GuardedSinCos, exact_sin_cos};
use crate::engine::robot::tree::affine::Affine;
use crate::engine::robot::tree::kinematic_tree::KinematicTree;
use crate::engine::robot::tree::path::{Move, Step};

impl KinematicTree {
    /// The effector points of G groups of four lanes, group g's command of active joint a
    /// given by `command(g, a)`, with the fast four-lane sines, or `wide`'s where a lane fell
    /// outside their range.
    #[inline(always)]
    pub(crate) fn points_x4<const G: usize>(
        &self,
        scale: &[(f64, f64)],
        command: impl Fn(usize, usize) -> f64x4,
    ) -> [[f64x4; 3]; G] {
        let mut fast = GuardedSinCos::default();
        let p = self.points_with(scale, &command, |v| v.map(|v| fast.eval(v)));
        if fast.all_in_range() {
            p
        } else {
            self.points_exact::<G>(scale, &command)
        }
    }

    /// The points again with `wide`'s own sine, for angles past the fast path's range.
    #[cold]
    #[inline(never)]
    pub(crate) fn points_exact<const G: usize>(
        &self,
        scale: &[(f64, f64)],
        command: &dyn Fn(usize, usize) -> f64x4,
    ) -> [[f64x4; 3]; G] {
        self.points_with(scale, command, |v| v.map(exact_sin_cos))
    }

    #[inline(always)]
    pub(crate) fn points_with<const G: usize>(
        &self,
        scale: &[(f64, f64)],
        command: impl Fn(usize, usize) -> f64x4,
        mut sin_cos: impl FnMut([f64x4; G]) -> [(f64x4, f64x4); G],
    ) -> [[f64x4; 3]; G] {
        let mut p = [self.tail_m.map(f64x4::splat); G];
        for step in self.steps.iter().rev() {
            let a = step.active;
            let (mid, half) = (f64x4::splat(scale[a].0), f64x4::splat(scale[a].1));
            let mut v: [f64x4; G] = std::array::from_fn(|g| mid + half * command(g, a));
            if let Some(follow) = &step.follow {
                let (times, plus) = (f64x4::splat(follow.multiplier), f64x4::splat(follow.offset));
                v = v.map(|v| times * v + plus);
            }
            p = step.apply_groups(v, p, &mut sin_cos);
        }
        p
    }
}

impl Step {
    /// The step on G groups of four points, one point per lane, group g at joint values
    /// v\[g\]: the motion is matched once for all of them.
    #[inline(always)]
    pub(crate) fn apply_groups<const G: usize>(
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

impl Affine {
    /// [`Affine::apply`] on four points, one per lane.
    #[inline]
    pub(crate) fn apply4(&self, p: [f64x4; 3]) -> [f64x4; 3] {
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::engine::robot::test_robots::{humanoid_tree, skew_tree};

    /// Each lane against [`KinematicTree::effector`] at the same physical joint values.
    #[test]
    fn four_lanes_are_the_scalar_chain_within_rounding() {
        for tree in [humanoid_tree(), skew_tree()] {
            let m = tree.joints();
            let scale = vec![(0.1, 0.9); m];
            let command = |g: usize, a: usize| {
                f64x4::new(std::array::from_fn(|k| {
                    3.0 * ((g * 31 + a * 4 + k) as f64 * 0.37).sin()
                }))
            };
            for p in [
                tree.points_x4::<2>(&scale, command),
                tree.points_exact::<2>(&scale, &command),
            ] {
                for (g, p) in p.iter().enumerate() {
                    for k in 0..4 {
                        let q: Vec<f64> = (0..m)
                            .map(|a| 0.1 + 0.9 * command(g, a).to_array()[k])
                            .collect();
                        let want = tree.effector(&q);
                        for axis in 0..3 {
                            let got = p[axis].to_array()[k];
                            assert!(
                                (got - want[axis]).abs() < 1e-12,
                                "group {g}, lane {k}, axis {axis}: {got} vs {}",
                                want[axis]
                            );
                        }
                    }
                }
            }
        }
    }
}
