//! `babble ik` and `babble model` as a user runs them: models written by `babble run`, answers
//! as text, CSV and JSON, and bad input refused in one line with status 2, nothing written.

mod common;

use std::path::{Path, PathBuf};

use common::{babble, stderr};

fn stdout(o: &std::process::Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

/// A run of the planar position task with `trials` trials into `out`; its first model.
fn run(out: &Path, trials: usize) -> PathBuf {
    let o = babble(&[
        "run",
        "--preset",
        "fig8-position",
        "--epochs",
        "300",
        "--trials",
        &trials.to_string(),
        "--out",
        &out.display().to_string(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    out.join("model-trial-0.json")
}

fn refused(args: &[&str], expect: &str) -> String {
    let o = babble(args);
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
    assert_eq!(err.trim_end().lines().count(), 1, "{err}");
    assert!(!err.contains("panicked"), "{err}");
    assert!(
        err.contains(expect),
        "{args:?}: expected {expect:?} in {err}"
    );
    err
}

#[test]
fn a_run_writes_one_model_per_trial_and_a_rerun_leaves_none_of_an_older_trial() {
    let dir = tempfile::tempdir().expect("tempdir");
    let out = dir.path().join("run");
    run(&out, 3);
    let models = |out: &Path| -> Vec<String> {
        let mut names: Vec<String> = std::fs::read_dir(out)
            .expect("dir")
            .map(|e| e.expect("entry").file_name().to_string_lossy().into_owned())
            .filter(|n| n.starts_with("model-"))
            .collect();
        names.sort();
        names
    };
    assert_eq!(
        models(&out),
        [
            "model-trial-0.json",
            "model-trial-1.json",
            "model-trial-2.json"
        ]
    );
    run(&out, 1);
    assert_eq!(models(&out), ["model-trial-0.json"]);
}

#[test]
fn one_target_is_answered_by_joint_name_with_where_the_arm_arrives() {
    let dir = tempfile::tempdir().expect("tempdir");
    let model = run(&dir.path().join("run"), 1);
    let model = model.display().to_string();
    let o = babble(&["ik", &model, "--target", "0.1,0.5"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = stdout(&o);
    for expected in ["q1", "q2", "q3", "reached", "error", "inside the region"] {
        assert!(text.contains(expected), "{expected}: {text}");
    }
    let o = babble(&["ik", &model, "--target", "-0.9,0.5"]);
    assert!(stdout(&o).contains("OUTSIDE the region"), "{}", stdout(&o));
    // Refined, the answer is within the tolerance.
    let o = babble(&["ik", &model, "--target=0.1,0.5", "--refine", "30", "--json"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let json: serde_json::Value = serde_json::from_str(&stdout(&o)).expect("json");
    let answer = &json["answers"][0];
    assert_eq!(json["joints"], serde_json::json!(["q1", "q2", "q3"]));
    assert!(
        answer["error_m"].as_f64().expect("error") <= 1e-4,
        "{answer}"
    );
    assert!(
        answer["refine"]["learned_error_m"]
            .as_f64()
            .expect("learned")
            > 1e-4,
        "{answer}"
    );
    assert_eq!(answer["in_region"], true);
}

#[test]
fn a_targets_file_is_answered_as_csv_with_a_header_and_a_region_column() {
    let dir = tempfile::tempdir().expect("tempdir");
    let model = run(&dir.path().join("run"), 1).display().to_string();
    let targets = dir.path().join("targets.csv");
    std::fs::write(&targets, "name,y,x\na,0.5,0.1\nb,0.6,-0.2\nc,0.5,-0.9\n").expect("write");
    let answers = dir.path().join("answers.csv");
    let o = babble(&[
        "ik",
        &model,
        "--targets",
        &targets.display().to_string(),
        "--refine",
        "5",
        "--out",
        &answers.display().to_string(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = std::fs::read_to_string(&answers).expect("answers");
    let mut reader = csv::Reader::from_reader(text.as_bytes());
    let header: Vec<String> = reader
        .headers()
        .expect("header")
        .iter()
        .map(String::from)
        .collect();
    assert_eq!(
        header,
        [
            "x",
            "y",
            "q1",
            "q2",
            "q3",
            "reached_x",
            "reached_y",
            "error_m",
            "in_region",
            "learned_error_m",
            "refine_steps",
            "converged"
        ]
    );
    let rows: Vec<csv::StringRecord> = reader.records().map(|r| r.expect("row")).collect();
    assert_eq!(rows.len(), 3);
    assert_eq!((&rows[0][0], &rows[0][1]), ("0.1", "0.5"), "in x, y order");
    assert_eq!(
        rows.iter().map(|r| r[8].to_string()).collect::<Vec<_>>(),
        ["true", "true", "false"]
    );
}

#[test]
fn bad_input_is_refused_in_one_line_and_nothing_is_written() {
    let dir = tempfile::tempdir().expect("tempdir");
    let model = run(&dir.path().join("run"), 1);
    let model_text = std::fs::read_to_string(&model).expect("model");
    let model = model.display().to_string();
    let out = dir.path().join("answers.csv");
    let out_arg = out.display().to_string();
    let with_out = |args: &[&str]| -> Vec<String> {
        let mut all: Vec<String> = args.iter().map(|s| s.to_string()).collect();
        all.extend(["--out".to_string(), out_arg.clone()]);
        all
    };
    let check = |args: &[&str], expect: &str| {
        let args = with_out(args);
        refused(&args.iter().map(String::as_str).collect::<Vec<_>>(), expect);
        assert!(!out.exists(), "{args:?} wrote its output");
    };
    check(
        &["ik", &model, "--target", "0.1"],
        "--target has 1 value(s)",
    );
    check(
        &["ik", &model, "--target", "0.1,0.2,0.3"],
        "this model's targets have 2 (x, y)",
    );
    check(
        &["ik", &model, "--target", "NaN,0.2"],
        "x = \"NaN\" is not a finite number",
    );
    check(&["ik", &model, "--target", "0.1,abc"], "y = \"abc\"");
    let targets = dir.path().join("targets.csv");
    std::fs::write(&targets, "x,y\n0.1,0.5\n0.2,0.5\n0.3,oops\n").expect("write");
    let targets_arg = targets.display().to_string();
    check(
        &["ik", &model, "--targets", &targets_arg],
        "line 4: y = \"oops\"",
    );
    check(
        &["ik", &model, "--target", "0.1,0.2", "--tolerance=-1"],
        "--tolerance",
    );
    // The model file itself.
    let bad = dir.path().join("bad.json");
    let bad_arg = bad.display().to_string();
    std::fs::write(&bad, &model_text[..model_text.len() / 3]).expect("write");
    check(&["ik", &bad_arg, "--target", "0.1,0.2"], "not a model file");
    std::fs::write(&bad, "\u{0}\u{1}garbage").expect("write");
    check(&["ik", &bad_arg, "--target", "0.1,0.2"], "not a model file");
    std::fs::write(&bad, model_text.replace("babble-ik/1", "babble-ik/7")).expect("write");
    check(
        &["ik", &bad_arg, "--target", "0.1,0.2"],
        "\"babble-ik/7\" is not one this babble reads",
    );
    std::fs::write(&bad, model_text.replace("\"segments_m\"", "\"segments\"")).expect("write");
    check(&["ik", &bad_arg, "--target", "0.1,0.2"], "segments_m");
    // A gigabyte, refused by its size before it is read.
    let huge = std::fs::File::create(&bad).expect("create");
    huge.set_len(1 << 30).expect("sparse file");
    check(&["ik", &bad_arg, "--target", "0.1,0.2"], "larger than");
    check(
        &[
            "ik",
            &dir.path().join("none.json").display().to_string(),
            "--target",
            "0.1,0.2",
        ],
        "cannot read",
    );
    refused(&["model", "show", &bad_arg], "larger than");
}

#[test]
fn a_session_s_model_is_exported_as_a_model_file() {
    use babble::experiment::ConfigSource;
    use babble::experiment::record::RecordedTrial;
    use babble::experiment::session::Session;
    let dir = tempfile::tempdir().expect("tempdir");
    let config = ConfigSource::preset("fig7-height", &[])
        .load()
        .expect("preset");
    let mut trial = RecordedTrial::new(&config, 0);
    trial.advance_to(200);
    let session = dir.path().join("session.toml");
    std::fs::write(&session, Session::of(&config, &trial).to_toml()).expect("write");
    let model = dir.path().join("model.json");
    let o = babble(&[
        "model",
        "export",
        &session.display().to_string(),
        "--out",
        &model.display().to_string(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(stdout(&o).contains("after 200 epochs"), "{}", stdout(&o));
    let o = babble(&["model", "show", &model.display().to_string()]);
    let shown = stdout(&o);
    assert!(
        shown.contains("robot    planar") && shown.contains("learned in 200 epochs"),
        "{shown}"
    );
    // The exported model answers as the session's learner did.
    let o = babble(&[
        "ik",
        &model.display().to_string(),
        "--target",
        "0.5",
        "--json",
    ]);
    let json: serde_json::Value = serde_json::from_str(&stdout(&o)).expect("json");
    let learner = trial.learner();
    let mut q = vec![0.0; 2];
    babble::engine::commanded(
        &learner.params().robot,
        learner.model(),
        &[0.5],
        &mut Vec::new(),
        &mut q,
    );
    let answered: Vec<f64> = json["answers"][0]["q"]
        .as_array()
        .expect("q")
        .iter()
        .map(|v| v.as_f64().expect("number"))
        .collect();
    assert_eq!(answered, q);
    refused(
        &[
            "model",
            "export",
            &model.display().to_string(),
            "--out",
            "x.json",
        ],
        "not a babble session",
    );
    assert!(!Path::new("x.json").exists());
}

#[test]
fn a_sweep_asked_for_models_writes_one_per_value_and_trial() {
    let dir = tempfile::tempdir().expect("tempdir");
    let out = dir.path().join("sweep");
    let o = babble(&[
        "sweep",
        "--preset",
        "fig8-position",
        "--set",
        "epochs=100",
        "--set",
        "trials=2",
        "--param",
        "degree",
        "--values",
        "2,3",
        "--models",
        "--out",
        &out.display().to_string(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    for (value, degree) in [(0, 2), (1, 3)] {
        for trial in 0..2 {
            let path = out.join(format!("model-value-{value}-trial-{trial}.json"));
            let json: serde_json::Value =
                serde_json::from_str(&std::fs::read_to_string(&path).expect("model"))
                    .expect("json");
            assert_eq!(json["model"]["degree"], degree, "{}", path.display());
            assert_eq!(json["provenance"]["trial"], trial);
        }
    }
    let o = babble(&[
        "sweep",
        "--preset",
        "fig8-position",
        "--param",
        "degree",
        "--values",
        "2",
        "--models",
        "--shard",
        "1/2",
        "--out",
        &dir.path().join("shard").display().to_string(),
    ]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
}

#[test]
fn an_online_run_writes_local_linear_maps_that_ik_answers_and_refuses_when_broken() {
    let dir = tempfile::tempdir().expect("tempdir");
    let out = dir.path().join("online");
    let o = babble(&[
        "run",
        "--preset",
        "fig8-position",
        "--set",
        "learning=online",
        "--set",
        "samples=10000",
        "--set",
        "eval_every_samples=5000",
        "--trials",
        "2",
        "--out",
        &out.display().to_string(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(!stderr(&o).contains("model-trial"), "{}", stderr(&o));
    let model = out.join("model-trial-1.json");
    let model_arg = model.display().to_string();
    let text = std::fs::read_to_string(&model).expect("trial 1's model");
    let json: serde_json::Value = serde_json::from_str(&text).expect("json");
    assert_eq!(json["model"]["kind"], "llm");
    assert_eq!(json["provenance"]["learning"], "online");
    assert_eq!(json["provenance"]["samples"], 10_000);
    assert_eq!(json["provenance"]["trial"], 1);

    let o = babble(&["model", "show", &model_arg]);
    let shown = stdout(&o);
    assert!(o.status.success(), "{}", stderr(&o));
    let prototypes = json["model"]["prototypes"].as_u64().expect("a count");
    assert!(
        shown.contains(&format!(
            "local linear map (llm) of {prototypes} prototypes, radius 0.1 m"
        )) && shown.contains("learned online from 10000 samples"),
        "{shown}"
    );

    let o = babble(&["ik", &model_arg, "--target", "0.1,0.5", "--refine", "20"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let answer = stdout(&o);
    assert!(answer.contains("inside the region"), "{answer}");
    assert!(
        answer.contains("refinement step(s); g(x*) alone"),
        "{answer}"
    );
    let targets = dir.path().join("targets.csv");
    std::fs::write(&targets, "x,y\n0.1,0.5\n-0.2,0.4\n2.0,2.0\n").expect("write");
    let o = babble(&[
        "ik",
        &model_arg,
        "--targets",
        &targets.display().to_string(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let csv = stdout(&o);
    assert_eq!(csv.lines().count(), 4, "{csv}");
    assert!(
        csv.lines().last().is_some_and(|l| l.ends_with(",false")),
        "{csv}"
    );

    // Broken maps: one line naming the field, status 2.
    let bad = dir.path().join("bad.json");
    let bad_arg = bad.display().to_string();
    let write = |edit: &dyn Fn(&mut serde_json::Value)| {
        let mut v = json.clone();
        edit(&mut v);
        std::fs::write(&bad, v.to_string()).expect("write");
    };
    write(&|v| v["model"]["kind"] = "spline".into());
    refused(
        &["ik", &bad_arg, "--target", "0.1,0.5"],
        "model.kind: \"spline\" is not a kind this babble reads",
    );
    write(&|v| v["model"]["radius_m"] = 0.0.into());
    refused(&["model", "show", &bad_arg], "model.radius_m");
    write(&|v| v["model"]["prototypes"] = 1_000_000.into());
    refused(&["ik", &bad_arg, "--target", "0.1,0.5"], "model.prototypes");
    write(&|v| {
        v["model"]["matrices"][0]
            .as_array_mut()
            .expect("rows")
            .pop();
    });
    refused(&["ik", &bad_arg, "--target", "0.1,0.5"], "model.matrices");

    // A sweep of online values writes its models too.
    let sweep = dir.path().join("sweep");
    let o = babble(&[
        "sweep",
        "--preset",
        "fig8-position",
        "--set",
        "learning=online",
        "--set",
        "samples=2000",
        "--set",
        "trials=1",
        "--param",
        "llm_radius_m",
        "--values",
        "0.1,0.2",
        "--models",
        "--out",
        &sweep.display().to_string(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    for (value, radius) in [(0, 0.1), (1, 0.2)] {
        let path = sweep.join(format!("model-value-{value}-trial-0.json"));
        let json: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(&path).expect("model")).expect("json");
        assert_eq!(json["model"]["radius_m"], radius, "{}", path.display());
        assert_eq!(json["provenance"]["samples"], 2000);
    }
}
