//! The weights of eqs. (9)–(11) four samples at a time, one per lane: the same rule as
//! [`crate::engine::learn::weights::sample_weight`], folded into one expression, or the
//! factors of another [`Weighting`] one by one.

use wide::f64x4;

use crate::engine::learn::weights::{WeightFactor, Weighting};

/// The weights of four samples t ≥ 1, one per lane, each against its predecessor t − 1 on
/// its own path: eqs. (9)–(11) with the edge cases above, folded into
/// w = ½ (‖Δx‖ + Δx·Δx*/‖Δx*‖)⁺ / ‖Δq‖ (0 when the joints did not move), which needs no angle
/// and no division by ‖Δx‖ (tested against the step-by-step definition). The lanes share the
/// target step Δx* (n values) and its `inv_target_step` 1/‖Δx*‖ (0 where the targets repeat);
/// `x`, `q` are the observed inputs and joints of step t, one vector each, `previous_*` those
/// of step t − 1. Each lane adds its terms in the order a sample on its own would.
#[inline(always)]
pub(crate) fn step_weights(
    weighting: Weighting,
    target_step: &[f64],
    inv_target_step: f64,
    x: &[f64x4],
    previous_x: &[f64x4],
    q: &[f64x4],
    previous_q: &[f64x4],
) -> f64x4 {
    lane_step_weights(
        weighting,
        |k| f64x4::splat(target_step[k]),
        f64x4::splat(inv_target_step),
        x,
        previous_x,
        q,
        previous_q,
    )
}

/// [`step_weights`] for four samples each at a step of its own: lane k's target step Δx* is
/// lane k of `target_step(i)` for input i, its 1/‖Δx*‖ lane k of `inv_target_step`.
#[inline(always)]
pub(crate) fn lane_step_weights(
    weighting: Weighting,
    target_step: impl Fn(usize) -> f64x4,
    inv_target_step: f64x4,
    x: &[f64x4],
    previous_x: &[f64x4],
    q: &[f64x4],
    previous_q: &[f64x4],
) -> f64x4 {
    let (mut dot, mut dx2) = (f64x4::ZERO, f64x4::ZERO);
    for (i, (x, previous)) in x.iter().zip(previous_x).enumerate() {
        let dx = *x - *previous;
        dot += dx * target_step(i);
        dx2 += dx * dx;
    }
    let mut dq2 = f64x4::ZERO;
    for (q, previous) in q.iter().zip(previous_q) {
        let d = *q - *previous;
        dq2 += d * d;
    }
    let projected = dot * inv_target_step;
    if weighting != Weighting::PAPER {
        return factor_product(weighting, projected, dx2, dq2);
    }
    let weight = (f64x4::splat(0.5) * (dx2.sqrt() + projected)).max(f64x4::ZERO) / dq2.sqrt();
    dq2.simd_gt(f64x4::ZERO).select(weight, f64x4::ZERO)
}

/// The product of `weighting`'s factors, each with the edge cases of its definition, from
/// Δx·Δx*/‖Δx*‖ (`projected`), ‖Δx‖² and ‖Δq‖².
#[inline(never)]
fn factor_product(weighting: Weighting, projected: f64x4, dx2: f64x4, dq2: f64x4) -> f64x4 {
    let (dx, dq) = (dx2.sqrt(), dq2.sqrt());
    let (zero, half, one) = (f64x4::ZERO, f64x4::splat(0.5), f64x4::splat(1.0));
    weighting.factors().fold(one, |weight, factor| {
        weight
            * match factor {
                // ½ (1 + cos): the cosine is 0 where no motion was intended (projected = 0),
                // and undefined, giving ½, where the effector did not move.
                WeightFactor::Direction => {
                    let cos = (projected / dx).max(-one).min(one);
                    dx.simd_gt(zero).select(half * (one + cos), half)
                }
                WeightFactor::Efficiency => dq2.simd_gt(zero).select(dx / dq, zero),
            }
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::engine::learn::weights::{inverse_target_steps, sample_weight};

    /// Every weighting: no factor, each alone, and the paper's.
    fn weightings() -> Vec<Weighting> {
        let names: [&[&str]; 4] = [
            &[],
            &["direction"],
            &["efficiency"],
            &["direction", "efficiency"],
        ];
        names
            .iter()
            .map(|list| {
                let list: Vec<String> = list.iter().map(|s| s.to_string()).collect();
                Weighting::from_names(&list).expect("valid names")
            })
            .collect()
    }

    /// The weights of one path's rows (targets and observed x, n each; observed q, m each), by
    /// [`step_weights`] one row at a time: the weights the lanes give each variation's path.
    fn path_weights(
        weighting: Weighting,
        targets: &[f64],
        inv_target_steps: &[f64],
        observed: &[f64],
        commands: &[f64],
        (n, m): (usize, usize),
        weights: &mut [f64],
    ) {
        let lanes =
            |values: &[f64]| -> Vec<f64x4> { values.iter().map(|&v| f64x4::splat(v)).collect() };
        for (t, weight) in weights.iter_mut().enumerate() {
            *weight = if t == 0 {
                0.0
            } else {
                let step: Vec<f64> = (0..n)
                    .map(|k| targets[t * n + k] - targets[(t - 1) * n + k])
                    .collect();
                let w = step_weights(
                    weighting,
                    &step,
                    inv_target_steps[t],
                    &lanes(&observed[t * n..(t + 1) * n]),
                    &lanes(&observed[(t - 1) * n..t * n]),
                    &lanes(&commands[t * m..(t + 1) * m]),
                    &lanes(&commands[(t - 1) * m..t * m]),
                );
                w.to_array()[0]
            };
        }
    }

    #[test]
    fn one_pass_matches_the_definition() {
        let (n, m) = (2, 3);
        let targets = [0.0, 0.0, 0.1, 0.0, 0.1, 0.0, 0.1, 0.2, 0.3, 0.1, 0.2, -0.1];
        let observed = [
            0.0, 0.0, 0.05, 0.01, 0.07, -0.02, 0.06, 0.1, 0.06, 0.1, 0.3, 0.2,
        ];
        let commands = [
            0.0, 0.0, 0.0, 0.1, 0.0, 0.1, 0.2, 0.1, 0.1, 0.2, 0.1, 0.1, 0.2, 0.1, 0.1, 0.3, 0.2,
            0.0,
        ];
        let mut inv = Vec::new();
        inverse_target_steps(&targets, n, &mut inv);
        assert_eq!(inv.len(), 6);
        let step = |values: &[f64], width: usize, t: usize| -> Vec<f64> {
            (0..width)
                .map(|k| values[t * width + k] - values[(t - 1) * width + k])
                .collect()
        };
        let mut fast = [0.0; 6];
        for weighting in weightings() {
            path_weights(
                weighting,
                &targets,
                &inv,
                &observed,
                &commands,
                (n, m),
                &mut fast,
            );
            assert_eq!(fast[0], 0.0, "a path's first sample");
            for (t, fast) in fast.iter().enumerate().skip(1) {
                let slow = weighting.weight(
                    &step(&targets, n, t),
                    &step(&observed, n, t),
                    &step(&commands, m, t),
                );
                assert!(
                    (fast - slow).abs() < 1e-12,
                    "{weighting:?}, t={t}: {fast} vs {slow}"
                );
            }
        }
        path_weights(
            Weighting::PAPER,
            &targets,
            &inv,
            &observed,
            &commands,
            (n, m),
            &mut fast,
        );
        for (t, fast) in fast.iter().enumerate().skip(1) {
            let slow = sample_weight(
                &step(&targets, n, t),
                &step(&observed, n, t),
                &step(&commands, m, t),
            );
            assert!((fast - slow).abs() < 1e-12, "t={t}: {fast} vs {slow}");
        }
        // The case list: t=2 repeats a target, t=4 keeps the joints still.
        assert_eq!(inv[2], 0.0);
        assert_eq!(fast[4], 0.0);
    }
}
