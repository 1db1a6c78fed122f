//! Goal babbling's weighted sums add an epoch's samples four variations at a time, step by step
//! along the path (then the rows of the variations past the last group of four, four rows at a
//! time), and add products as fused multiply-adds (so does the planar chain); before,
//! they added the samples in row order (variation by variation), rounding every product, and
//! computed the same samples otherwise. That rounds differently, so the numbers are not the
//! same bits, but they are the same numbers: every learning curve here stays within 1e-9
//! relative of the one the row-order engine wrote.
//!
//! `tests/reference_curves/NAME.csv` is the `curves.csv` that babble 7ff6b43 (the last
//! row-order engine) wrote for the command of case NAME below.

mod common;

use common::{babble, stderr};

/// Case name and the `babble run` arguments (split at spaces) that wrote its reference.
const CASES: &[(&str, &str)] = &[
    (
        "height",
        "--preset fig7-height --trials 2 --epochs 20000 --set eval_every=500",
    ),
    (
        "position",
        "--preset fig8-position --trials 2 --epochs 10000 --set eval_every=500",
    ),
    (
        "position50",
        "--preset fig8-position --trials 1 --epochs 2000 --set joints=50 --set eval_every=100",
    ),
    (
        "humanoid",
        "--preset fig10-humanoid --trials 1 --epochs 1000 --set eval_every=50",
    ),
    (
        "limits-noise",
        "--preset fig8-position --trials 1 --epochs 5000 --set joints=7 \
         --set joint_limits_rad=[-1.0,1.5] --set noise_effector_m=0.02 \
         --set noise_joint_rad=0.01 --set eval_every=250",
    ),
    (
        "least-squares-peak",
        "--preset fig8-position --trials 1 --epochs 5000 --set solver=least-squares \
         --set variation_amplitude=peak --set eval_every=250",
    ),
    (
        "motor",
        "--preset fig8-position --trials 1 --epochs 3000 --set strategy=motor --set eval_every=250",
    ),
    (
        "direct",
        "--preset fig8-position --trials 1 --epochs 3000 --set strategy=direct --set eval_every=250",
    ),
];

const TOLERANCE: f64 = 1e-9;

/// (trial, epoch, mean, rms) rows of a curves.csv, its columns found by name (the reference
/// files predate the `samples` column).
fn curve(text: &str) -> Vec<(String, String, f64, f64)> {
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().expect("a header").split(',').collect();
    let column = |name: &str| {
        header
            .iter()
            .position(|h| *h == name)
            .unwrap_or_else(|| panic!("no column {name}"))
    };
    let [trial, epoch, mean, rms] = ["trial", "epoch", "error_mean_m", "error_rms_m"].map(column);
    lines
        .map(|line| {
            let f: Vec<&str> = line.split(',').collect();
            let number = |s: &str| s.parse::<f64>().unwrap_or_else(|e| panic!("{line}: {e}"));
            (
                f[trial].to_owned(),
                f[epoch].to_owned(),
                number(f[mean]),
                number(f[rms]),
            )
        })
        .collect()
}

/// The largest relative difference between two curves over the same trials and epochs.
fn largest_difference(ours: &str, reference: &str) -> f64 {
    let (ours, reference) = (curve(ours), curve(reference));
    assert_eq!(ours.len(), reference.len(), "the same checkpoints");
    let mut worst: f64 = 0.0;
    for (a, b) in ours.iter().zip(&reference) {
        assert_eq!((&a.0, &a.1), (&b.0, &b.1), "the same trial and epoch");
        for (x, y) in [(a.2, b.2), (a.3, b.3)] {
            worst = worst.max((x - y).abs() / y.abs());
        }
    }
    worst
}

#[test]
fn every_curve_stays_within_1e_9_of_the_row_order_engine() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let scratch = tempfile::tempdir().expect("temp dir");
    let mut report = Vec::new();
    for (name, args) in CASES {
        let out = scratch.path().join(name);
        let out_arg = out.to_string_lossy().into_owned();
        let mut all = vec!["run"];
        all.extend(args.split_whitespace());
        all.extend_from_slice(&["--out", &out_arg]);
        let run = babble(&all);
        assert!(run.status.success(), "{name}: {}", stderr(&run));
        let ours = std::fs::read_to_string(out.join("curves.csv")).expect("curves.csv");
        let reference_path = root
            .join("tests/reference_curves")
            .join(format!("{name}.csv"));
        let reference = std::fs::read_to_string(&reference_path).expect("reference curve");
        let worst = largest_difference(&ours, &reference);
        report.push(format!("{name}: {worst:.2e}"));
        assert!(
            worst <= TOLERANCE,
            "{name}: {worst:e} relative over {TOLERANCE:e}"
        );
    }
    println!(
        "largest relative difference per case: {}",
        report.join(", ")
    );
}

#[test]
fn the_comparison_sees_a_change_above_the_tolerance() {
    let reference = "trial,epoch,error_mean_m,error_rms_m\n0,0,0.25,0.5\n0,500,0.125,0.25\n";
    assert_eq!(largest_difference(reference, reference), 0.0);
    let moved = "trial,epoch,error_mean_m,error_rms_m\n0,0,0.25,0.5\n0,500,0.125,0.2500000005\n";
    assert!(largest_difference(moved, reference) > TOLERANCE);
}
