//! The functions that decide ✓ or ✗, on made-up data: each test has data that passes and data
//! that fails, so every check can tell the two apart.

use super::*;
use crate::figures::made_up::{falling, falling_to, run, trial};

fn holds(checks: &[Check]) -> Vec<bool> {
    checks.iter().map(|c| c.holds).collect()
}

#[test]
fn all_below_needs_every_trial_under_the_limit_and_none_diverged() {
    let good = [
        falling_to("0.2", 1000, 0.01),
        falling_to("0.5", 1000, 0.015),
    ];
    assert!(all_below(&good, &["0.2", "0.5"], 0.02, "c").holds);
    let one_high = [
        falling_to("0.2", 1000, 0.01),
        falling_to("0.5", 1000, 0.025),
    ];
    let check = all_below(&one_high, &["0.2", "0.5"], 0.02, "c");
    assert!(!check.holds);
    assert!(check.measured.contains("2.50 cm"), "{}", check.measured);
    // A diverged trial has no final error, so only the count can catch it.
    let curve = [(0, 0.3), (100, 0.01)];
    let diverged = [run(
        "0.2",
        vec![trial(0, &curve, None), trial(1, &curve[..1], Some(50))],
    )];
    let check = all_below(&diverged, &["0.2"], 0.02, "c");
    assert!(!check.holds && check.measured.contains("1 diverged"));
    // A value missing from the data fails rather than passing vacuously.
    assert!(!all_below(&good, &["1.0"], 0.02, "c").holds);
}

#[test]
fn faster_with_needs_times_that_never_rise_and_fall_overall() {
    // Epochs to 10 cm are two thirds of `to_zero`.
    let times = |to_zero: &[u64]| -> Vec<SweepRun> {
        to_zero
            .iter()
            .enumerate()
            .map(|(k, t)| falling(&k.to_string(), *t))
            .collect()
    };
    let labels = ["0", "1", "2"];
    assert!(faster_with(&times(&[1500, 1200, 900]), &labels, 0.1, "c").holds);
    assert!(!faster_with(&times(&[1500, 1800, 900]), &labels, 0.1, "c").holds);
    assert!(!faster_with(&times(&[1500, 1500, 1500]), &labels, 0.1, "c").holds);
    let mut last_never = times(&[1500, 1200]);
    last_never.push(falling_to("2", 1000, 0.2));
    assert!(!faster_with(&last_never, &labels, 0.1, "c").holds);
}

#[test]
fn sooner_counts_a_value_that_never_gets_there_as_slower() {
    let runs = [
        falling("fast", 600),
        falling("slow", 1500),
        falling_to("never", 900, 0.2),
    ];
    assert!(sooner(&runs, "fast", "slow", 0.1).2);
    assert!(!sooner(&runs, "slow", "fast", 0.1).2);
    assert!(sooner(&runs, "fast", "never", 0.1).2);
    assert!(!sooner(&runs, "never", "fast", 0.1).2);
    assert!(!sooner(&runs, "fast", "fast", 0.1).2, "equal is not sooner");
}

#[test]
fn similar_speed_allows_a_factor_of_four_and_no_value_that_never_arrives() {
    let within = [falling("1", 600), falling("3", 2000)];
    assert!(similar_speed(&within, 0.1, "c").holds);
    let beyond = [falling("1", 300), falling("3", 2000)];
    assert!(!similar_speed(&beyond, 0.1, "c").holds);
    let never = [falling("1", 600), falling_to("3", 900, 0.2)];
    assert!(!similar_speed(&never, 0.1, "c").holds);
}

#[test]
fn a_degree_is_less_accurate_only_with_a_higher_final_error() {
    let worse = [falling_to("1", 1000, 0.03), falling_to("3", 1000, 0.01)];
    assert!(less_accurate_than_p3(&worse, "1").holds);
    let better = [falling_to("1", 1000, 0.005), falling_to("3", 1000, 0.01)];
    assert!(!less_accurate_than_p3(&better, "1").holds);
}

#[test]
fn fig12a_checks_read_the_noise_levels_they_name() {
    // Noise speeds up bootstrapping: σ = 2 cm lower at the early epoch (200 of 2000).
    let speeds_up = [
        falling_to("0.0", 2000, 0.01),
        falling_to("0.02", 1000, 0.011),
        falling_to("0.04", 1000, 0.012),
        falling_to("0.1", 1000, 0.05),
    ];
    assert_eq!(
        holds(&sweep_checks("fig12a", &speeds_up)),
        [true, true, true]
    );
    let slows_down = [
        falling_to("0.0", 1000, 0.01),
        falling_to("0.02", 2000, 0.011),
        falling_to("0.04", 1000, 0.02),
        falling_to("0.1", 1000, 0.015),
    ];
    assert_eq!(
        holds(&sweep_checks("fig12a", &slows_down)),
        [false, false, false]
    );
}

#[test]
fn fig7a_checks_bound_speed_and_residual() {
    let labels = ["0.05", "0.1", "0.15", "0.2", "0.5", "1.0"];
    // Faster and a little less accurate with each larger R, all within 2 cm.
    let paper_like: Vec<SweepRun> = labels
        .iter()
        .enumerate()
        .map(|(k, l)| falling_to(l, 1800 - 250 * k as u64, 0.01 + 0.001 * k as f64))
        .collect();
    assert_eq!(
        holds(&sweep_checks("fig7a", &paper_like)),
        [true, true, true]
    );
    let mut missed = paper_like.clone();
    missed[5] = falling_to("1.0", 1700, 0.005);
    assert_eq!(
        holds(&sweep_checks("fig7a", &missed)),
        [true, false, false],
        "R = 1.0 slower and more accurate than R = 0.2"
    );
}

#[test]
fn snapshot_checks_follow_the_panel_errors() {
    assert_eq!(holds(&snapshot_checks("fig2", &[0.3, 0.02])), [true]);
    assert_eq!(holds(&snapshot_checks("fig2", &[0.05, 0.02])), [false]);
    assert_eq!(
        holds(&snapshot_checks("fig5", &[0.3, 0.2, 0.05, 0.01])),
        [true]
    );
    assert_eq!(
        holds(&snapshot_checks("fig5", &[0.3, 0.2, 0.05, 0.03])),
        [false]
    );
    assert_eq!(
        holds(&snapshot_checks("fig5", &[0.3, 0.05, 0.2, 0.01])),
        [false]
    );
    assert_eq!(holds(&snapshot_checks("fig6", &[0.01, 0.02])), [true]);
    assert_eq!(holds(&snapshot_checks("fig6", &[0.01, 0.04])), [false]);
    assert_eq!(
        holds(&snapshot_checks("fig6", &[])),
        [false],
        "no panel, no claim"
    );
    assert_eq!(holds(&snapshot_checks("fig3", &[0.3, 0.2])), [true]);
    assert_eq!(holds(&snapshot_checks("fig3", &[0.3, 0.05])), [false]);
    assert_eq!(holds(&snapshot_checks("fig9", &[0.3, 0.01])), [true]);
    assert_eq!(holds(&snapshot_checks("fig9", &[0.3, 0.03])), [false]);
}

#[test]
fn reach_checks_on_joint_ranges_and_corners() {
    let joint = |name: &str, moves_effector: bool, range: f64| JointUse {
        name: name.to_string(),
        moves_effector,
        home: 0.0,
        min: -range / 2.0,
        max: range / 2.0,
    };
    let mut joints = vec![
        joint("head_pan", false, 0.01),
        joint("waist_y", false, 0.02),
    ];
    joints.extend((0..7).map(|k| joint(&format!("arm{k}"), true, 0.3)));
    let corners = [0.004, 0.008, 0.012];
    assert_eq!(holds(&reach_checks(&joints, &corners)), [true, true, true]);

    let mut moved = joints.clone();
    moved[0] = joint("head_pan", false, 0.2);
    assert_eq!(holds(&reach_checks(&moved, &corners)), [false, true, true]);
    let mut idle = joints.clone();
    for j in idle.iter_mut().skip(2).take(2) {
        *j = joint(&j.name, true, 0.05);
    }
    assert_eq!(holds(&reach_checks(&idle, &corners)), [true, false, true]);
    assert_eq!(
        holds(&reach_checks(&joints, &[0.004, 0.03])),
        [true, true, false]
    );
    assert_eq!(holds(&reach_checks(&joints, &[])), [true, true, false]);
}
