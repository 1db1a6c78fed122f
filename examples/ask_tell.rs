//! Learn a robot babble does not know: a three-link planar arm whose forward kinematics is a
//! function written here, standing in for a simulator or a real robot with a camera. The
//! learner asks for one epoch's postures at a time, the function says where each put the
//! effector, and the learner learns the epoch from that; the error on X* is measured the same
//! way, by asking for g(X*) and being told what it reached. Then the same arm learns online,
//! one posture at a time.
//!
//! ```sh
//! cargo run --release --example ask_tell [-- EPOCHS]
//! ```
//!
//! EPOCHS defaults to 300 (under a second), the online samples to 100 per epoch. Only the
//! library is needed: no default features.

use std::error::Error;

use babble::ask_tell::{BatchAskTell, Joints, OnlineAskTell, PerformanceError};
use babble::experiment::Config;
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
    let samples = 100 * epochs;
    let online = learn_online(samples)?;
    println!(
        "online, after {samples} samples: mean {:.4} m, rms {:.4} m",
        online.mean_m, online.rms_m
    );
    Ok(())
}

/// Fig. 8's learning keys, with X* where this smaller arm reaches, and `more`.
fn config(more: &[&str]) -> Result<Config, Box<dyn Error>> {
    let mut sets = vec!["targets_x=[0.2, 0.6, 9]", "targets_y=[0.1, 0.5, 9]"];
    sets.extend(more);
    Ok(ConfigSource::preset("fig8-position", &sets).load()?)
}

/// The robot's joints as the learner needs them, in radians.
fn joints() -> Joints {
    Joints {
        lower: vec![-2.5; 3],
        upper: vec![2.5; 3],
        home: vec![0.0, 1.2, 1.0],
        normalised: false,
    }
}

/// The error on X* before and after `epochs` epochs, with the exact solver.
fn learn(epochs: u64) -> Result<(PerformanceError, PerformanceError), Box<dyn Error>> {
    let config = config(&["solver=least-squares"])?;
    let mut learner = BatchAskTell::new(&config, &joints(), config.seed, 0)?;
    let before = error_on_targets(&mut learner)?;
    for _ in 0..epochs {
        let postures = learner.ask()?;
        learner.tell(&execute(&postures))?;
    }
    Ok((before, error_on_targets(&mut learner)?))
}

/// The error on X* after `samples` samples of online goal babbling, one posture at a time.
fn learn_online(samples: u64) -> Result<PerformanceError, Box<dyn Error>> {
    let config = config(&["learning=online"])?;
    let mut learner = OnlineAskTell::new(&config, &joints(), config.seed, 0)?;
    // The first posture asked is the home posture: what it reaches starts the model.
    for _ in 0..=samples {
        let posture = learner.ask()?;
        learner.tell(&execute(&posture))?;
    }
    let postures = learner.ask_evaluation()?;
    Ok(learner.tell_evaluation(&execute(&postures))?)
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
    fn short_runs_learn() {
        let (before, after) = learn(100).expect("learns");
        assert!(
            after.mean_m < 0.5 * before.mean_m,
            "{before:?}, then {after:?}"
        );
        let online = learn_online(10_000).expect("learns online");
        assert!(online.mean_m < 0.5 * before.mean_m, "online: {online:?}");
    }
}
