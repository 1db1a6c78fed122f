//! `learning = "online"` from the command line: runs and sweeps, their files, the same numbers
//! on any thread count, and what is refused.

mod common;

use std::path::Path;
use std::process::Command;

use common::{babble, file_names, stderr};

fn read(dir: &Path, name: &str) -> String {
    std::fs::read_to_string(dir.join(name)).unwrap_or_else(|e| panic!("{name}: {e}"))
}

/// The rows of a curves.csv after its header, which it checks.
fn curve_rows(csv: &str) -> Vec<Vec<f64>> {
    let mut lines = csv.lines();
    assert_eq!(
        lines.next(),
        Some("trial,epoch,samples,error_mean_m,error_rms_m")
    );
    lines
        .map(|l| l.split(',').map(|v| v.parse().expect("number")).collect())
        .collect()
}

/// The figure: planar m = 5, σ = 0.1 rad, η = 0.5, radius 0.1 m, 50 000 samples.
#[test]
fn five_joints_learn_online_from_27_cm_to_under_3_cm() {
    let dir = tempfile::tempdir().expect("tempdir");
    let out = dir.path().join("online");
    let o = babble(&[
        "run",
        "--preset",
        "fig8-position",
        "--set",
        "learning=online",
        "--set",
        "joints=5",
        "--set",
        "exploration_sigma=0.1",
        "--set",
        "learning_rate=0.5",
        "--set",
        "samples=50000",
        "--set",
        "eval_every_samples=10000",
        "--trials",
        "2",
        "--out",
        out.to_str().expect("utf-8"),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(
        file_names(&out),
        [
            "config.toml",
            "curves.csv",
            "model-trial-0.json",
            "model-trial-1.json",
            "summary.json"
        ],
        "a model file per trial online too"
    );
    let rows = curve_rows(&read(&out, "curves.csv"));
    assert_eq!(rows.len(), 2 * 6, "samples 0, 10 000, … 50 000 per trial");
    for trial in rows.chunks(6) {
        assert_eq!(trial[0][2], 0.0);
        assert_eq!(trial[5][2], 50_000.0);
        assert_eq!(trial[5][1], trial[5][2], "online, epoch counts samples");
        assert!(trial[0][3] > 0.25, "starts near 27 cm: {}", trial[0][3]);
        assert!(trial[5][3] < 0.03, "ends under 3 cm: {}", trial[5][3]);
    }
    let config: toml::Table = read(&out, "config.toml").parse().expect("toml");
    assert_eq!(config["learning"].as_str(), Some("online"));
    assert_eq!(config["inverse_model"].as_str(), Some("llm"));
    assert_eq!(config["samples"].as_integer(), Some(50_000));
    let summary: serde_json::Value =
        serde_json::from_str(&read(&out, "summary.json")).expect("json");
    assert_eq!(summary["samples"], 50_000);
    let line = String::from_utf8_lossy(&o.stdout);
    assert!(line.contains("2 trials × 50000 samples"), "{line}");
}

/// Goals chosen by their error, and a trial that stops at a mean error, saying so.
#[test]
fn goals_by_error_and_a_stop_at_an_error_are_reported() {
    let dir = tempfile::tempdir().expect("tempdir");
    let out = dir.path().join("stop");
    let o = babble(&[
        "run",
        "--preset",
        "fig8-position",
        "--set",
        "learning=online",
        "--set",
        "learning_rate=0.5",
        "--set",
        "goal_selection=error",
        "--set",
        "stop=error=0.03",
        "--set",
        "samples=50000",
        "--trials",
        "2",
        "--out",
        out.to_str().expect("utf-8"),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let rows = curve_rows(&read(&out, "curves.csv"));
    let summary: serde_json::Value =
        serde_json::from_str(&read(&out, "summary.json")).expect("json");
    let reasons = summary["stop_reasons"].as_array().expect("reasons");
    assert_eq!(reasons.len(), 2);
    for (trial, reason) in reasons.iter().enumerate() {
        let last = rows.iter().rfind(|r| r[0] == trial as f64).expect("rows");
        assert!(last[2] < 50_000.0 && last[3] <= 0.03, "{last:?}");
        let reason = reason.as_str().expect("text");
        assert!(
            reason.starts_with("error: ") && reason.contains(&format!("sample {}", last[2])),
            "{reason}"
        );
    }
    let config: toml::Table = read(&out, "config.toml").parse().expect("toml");
    assert_eq!(config["stop"].as_str(), Some("error=0.03"));
    assert_eq!(config["goal_selection"].as_str(), Some("error"));
}

#[test]
fn online_curves_are_the_same_on_one_thread_and_two() {
    let dir = tempfile::tempdir().expect("tempdir");
    let curves = |threads: &str| {
        let out = dir.path().join(format!("threads-{threads}"));
        let o = Command::new(env!("CARGO_BIN_EXE_babble"))
            .env("RAYON_NUM_THREADS", threads)
            .args([
                "run",
                "--preset",
                "fig8-position",
                "--set",
                "learning=online",
                "--set",
                "samples=3000",
                "--set",
                "eval_every_samples=500",
                "--set",
                "goal_selection=error",
                "--trials",
                "3",
                "--out",
                out.to_str().expect("utf-8"),
            ])
            .output()
            .expect("babble runs");
        assert!(o.status.success(), "{}", stderr(&o));
        read(&out, "curves.csv")
    };
    let one = curves("1");
    assert_eq!(curve_rows(&one).len(), 3 * 7);
    assert_eq!(one, curves("2"));
}

#[test]
fn a_sweep_runs_online_values_with_a_samples_column() {
    let dir = tempfile::tempdir().expect("tempdir");
    let out = dir.path().join("sweep");
    let o = babble(&[
        "sweep",
        "--preset",
        "fig8-position",
        "--set",
        "learning=online",
        "--set",
        "samples=1000",
        "--set",
        "trials=1",
        "--param",
        "llm_radius_m",
        "--values",
        "0.1,0.2",
        "--out",
        out.to_str().expect("utf-8"),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let csv = read(&out, "sweep.csv");
    let mut lines = csv.lines();
    assert_eq!(
        lines.next(),
        Some("value,trial,epoch,samples,error_mean_m,error_rms_m")
    );
    assert!(lines.any(|l| l.starts_with("0.2,0,1000,1000,")), "{csv}");
}

/// A bad or meaningless value: status 2, one line naming the key, nothing written.
fn refused(args: &[&str], key: &str) {
    let dir = tempfile::tempdir().expect("tempdir");
    let out = dir.path().join("out");
    let mut all = args.to_vec();
    all.extend(["--out", out.to_str().expect("utf-8")]);
    let o = babble(&all);
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
    assert_eq!(err.trim_end().lines().count(), 1, "{args:?}: {err}");
    assert!(err.contains(key) && !err.contains("panicked"), "{err}");
    assert!(!out.exists(), "{args:?} wrote nothing");
}

fn run_with(sets: &[&'static str]) -> Vec<&'static str> {
    let mut args = vec!["run", "--preset", "fig8-position", "--trials", "1"];
    for set in sets {
        args.extend(["--set", set]);
    }
    args
}

#[test]
fn bad_online_values_are_refused_with_one_line() {
    for (sets, key) in [
        (&["learning=offline"][..], "learning"),
        (&["learning=online", "samples=0"], "samples"),
        (
            &["learning=online", "eval_every_samples=0"],
            "eval_every_samples",
        ),
        (&["learning=online", "movement_steps=0"], "movement_steps"),
        (
            &["learning=online", "home_probability=1.5"],
            "home_probability",
        ),
        (
            &["learning=online", "exploration_sigma=0"],
            "exploration_sigma",
        ),
        (&["learning=online", "sigma_delta=-0.1"], "sigma_delta"),
        (&["learning=online", "llm_radius_m=nan"], "llm_radius_m"),
        (&["learning=online", "inverse_model=cubic"], "inverse_model"),
        (&["learning=online", "strategy=motor"], "strategy"),
        (
            &["learning=online", "goal_selection=worst"],
            "goal_selection",
        ),
        (&["learning=online", "stop=error=0"], "stop"),
        (&["learning=online", "stop=never"], "stop"),
        (
            &[
                "learning=online",
                "samples=1000000000000",
                "eval_every_samples=1",
            ],
            "eval_every_samples",
        ),
        // Online keys mean nothing to batch learning.
        (&["goal_selection=error"], "goal_selection"),
        (&["samples=1000"], "samples"),
        (&["exploration_sigma=0.1"], "exploration_sigma"),
        (&["inverse_model=llm"], "inverse_model"),
    ] {
        refused(&run_with(sets), key);
    }
}

#[test]
fn a_figure_sets_its_own_learning() {
    let online = ["--set", "learning=online"];
    refused(
        &[&["figure", "fig7a"][..], &online].concat(),
        "babble figure",
    );
}

/// A corrupt session of an online learner is refused before the window opens, and by
/// `babble model export`, in one line naming the file, with status 2.
#[test]
fn a_corrupt_online_session_is_refused_in_one_line() {
    use babble::experiment::ConfigSource;
    use babble::experiment::session::Session;
    use babble::experiment::stepped_trial::SteppedTrial;

    let config = ConfigSource::preset("fig8-position", &["learning=online"])
        .load()
        .expect("preset");
    let mut trial = SteppedTrial::new(&config, 0);
    trial.advance_to(200);
    let good = Session::of(&config, &trial).to_toml();
    let dir = tempfile::tempdir().expect("tempdir");
    for (name, bad) in [
        (
            "short.toml",
            good.replacen("last_x = [", "last_x = [0.25, ", 1),
        ),
        ("kind.toml", good.replacen("kind = \"", "kind = \"back-", 1)),
        ("cut.toml", good[..good.len() * 2 / 3].to_string()),
    ] {
        let path = dir.path().join(name);
        std::fs::write(&path, &bad).expect("write");
        let session = path.to_str().expect("utf-8");
        let out = dir.path().join("model.json");
        for args in [
            vec!["gui", "--session", session],
            vec![
                "model",
                "export",
                session,
                "--out",
                out.to_str().expect("utf-8"),
            ],
        ] {
            let o = babble(&args);
            let err = stderr(&o);
            assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
            assert_eq!(err.trim_end().lines().count(), 1, "{err}");
            assert!(err.contains(name), "{err}");
            assert!(!out.exists(), "no model written");
        }
    }
}

/// An online sweep run as two shards and merged writes the curves of the sweep run whole, bit
/// for bit (up to the times), also when a stop rule ends trials early.
#[test]
fn an_online_sweep_in_shards_merges_to_the_whole_sweep() {
    let dir = tempfile::tempdir().expect("tempdir");
    let path = |name: &str| dir.path().join(name).to_str().expect("utf-8").to_string();
    let sweep = [
        "sweep",
        "--preset",
        "fig8-position",
        "--set",
        "learning=online",
        "--set",
        "samples=6000",
        "--set",
        "trials=3",
        "--set",
        "stop=error=0.05",
        "--param",
        "joints",
        "--values",
        "3,5",
    ];
    let curves = |dir: &str| -> Vec<String> {
        let text = std::fs::read_to_string(Path::new(dir).join("sweep.csv")).expect("sweep.csv");
        // The columns before elapsed_secs.
        text.lines()
            .map(|l| l.rsplit_once(',').expect("a row").0.to_string())
            .collect()
    };
    let whole = path("whole");
    let o = babble(&[&sweep[..], &["--out", &whole]].concat());
    assert!(o.status.success(), "{}", stderr(&o));
    let (one, two, merged) = (path("one"), path("two"), path("merged"));
    for (spec, out) in [("1/2", &one), ("2/2", &two)] {
        let o = babble(&[&sweep[..], &["--shard", spec, "--out", out]].concat());
        assert!(o.status.success(), "{}", stderr(&o));
    }
    let o = babble(&["merge", &one, &two, "--out", &merged]);
    assert!(o.status.success(), "{}", stderr(&o));
    let expected = curves(&whole);
    assert!(expected.len() > 3, "{expected:?}");
    // The stop rule ended the three-joint trials before 6000 samples.
    let at_the_end = |l: &&String| l.starts_with("3,") && l.contains(",6000,6000,");
    assert!(!expected.iter().any(|l| at_the_end(&l)), "{expected:?}");
    assert_eq!(curves(&merged), expected);
}

/// A saved online session exports its local linear map as a model file that `babble ik`
/// answers.
#[test]
fn an_online_session_exports_its_map() {
    use babble::experiment::ConfigSource;
    use babble::experiment::session::Session;
    use babble::experiment::stepped_trial::SteppedTrial;

    let config = ConfigSource::preset("fig8-position", &["learning=online"])
        .load()
        .expect("preset");
    let mut trial = SteppedTrial::new(&config, 0);
    trial.advance_to(2000);
    let dir = tempfile::tempdir().expect("tempdir");
    let session = dir.path().join("online.toml");
    std::fs::write(&session, Session::of(&config, &trial).to_toml()).expect("written");
    let out = dir.path().join("model.json");
    let o = babble(&[
        "model",
        "export",
        session.to_str().expect("utf-8"),
        "--out",
        out.to_str().expect("utf-8"),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let o = babble(&["model", "show", out.to_str().expect("utf-8")]);
    let shown = String::from_utf8_lossy(&o.stdout);
    assert!(shown.contains("local linear map"), "{shown}");
    assert!(shown.contains("2000 samples"), "{shown}");
    let o = babble(&["ik", out.to_str().expect("utf-8"), "--target", "0.1,0.5"]);
    assert!(o.status.success(), "{}", stderr(&o));
}
