//! Learn a robot babble does not know: a three-link planar arm whose forward kinematics is a
//! closure written here, standing in for a simulator or a real robot with a camera. The
//! learner asks for one epoch's postures at a time, the closure says where each put the
//! effector, and the learner learns the epoch from that; the error on X* is measured the same
//! way, by asking for g(X*) and being told what it reached.
//!
//! ```sh
//! cargo run --release --example ask_tell [-- EPOCHS]
//! ```
//!
//! EPOCHS defaults to 300 (under a second). Only the library is needed: no default features.

use std::error::Error;

use babble::ask_tell::{BatchAskTell, Joints, PerformanceError};
use babble::experiment::ConfigSource;

/// The robot: links of 0.5, 0.3 and 0.2 m, joints limited to ±2.5 rad; where its effector is
/// (x, y in metres) for a posture in radians.
fn effector_m(q_rad: &[f64]) -> [f64; 2] {
    let (mut angle, mut x, mut y) = (0.0, 0.0, 0.0);
    for (q, length_m) in q_rad.iter().zip([0.5, 0.3, 0.2]) {
        angle += q;
        x += length_m * angle.cos();
        y += length_m * angle.sin();
    }
    [x, y]
}

/// Executes rows of postures: the points they reached, row by row.
fn execute(postures_rad: &[f64]) -> Vec<f64> {
    postures_rad.chunks(3).flat_map(effector_m).collect()
}

fn main() -> Result<(), Box<dyn Error>> {
    let epochs: u64 = match std::env::args().nth(1) {
        Some(text) => text.parse().map_err(|e| format!("EPOCHS {text:?}: {e}"))?,
        None => 300,
    };
    let (before, after) = learn(epochs)?;
    println!(
        "error on X* before learning: mean {:.4} m, rms {:.4} m",
        before.mean_m, before.rms_m
    );
    println!(
        "after {epochs} epochs:        mean {:.4} m, rms {:.4} m",
        after.mean_m, after.rms_m
    );
    Ok(())
}

/// The error on X* before and after `epochs` epochs.
fn learn(epochs: u64) -> Result<(PerformanceError, PerformanceError), Box<dyn Error>> {
    // Fig. 8's learning keys, with X* where this smaller arm reaches and the exact solver.
    let config = ConfigSource::preset(
        "fig8-position",
        &[
            "solver=least-squares",
            "targets_x=[0.2, 0.6, 9]",
            "targets_y=[0.1, 0.5, 9]",
        ],
    )
    .load()?;
    let joints = Joints {
        lower: vec![-2.5; 3],
        upper: vec![2.5; 3],
        home: vec![0.0, 1.2, 1.0],
        normalised: false,
    };
    let mut learner = BatchAskTell::new(&config, &joints, config.seed, 0)?;
    let before = error_on_targets(&mut learner)?;
    for _ in 0..epochs {
        let postures = learner.ask()?;
        learner.tell(&execute(&postures))?;
    }
    Ok((before, error_on_targets(&mut learner)?))
}

/// The performance error on X*: g(X*) executed, and what it reached told.
fn error_on_targets(learner: &mut BatchAskTell) -> Result<PerformanceError, Box<dyn Error>> {
    let postures = learner.ask_evaluation()?;
    Ok(learner.tell_evaluation(&execute(&postures))?)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_short_run_learns() {
        let (before, after) = learn(100).expect("learns");
        assert!(
            after.mean_m < 0.5 * before.mean_m,
            "{before:?}, then {after:?}"
        );
    }
}
