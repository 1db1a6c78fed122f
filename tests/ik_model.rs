//! Model files: what a learner learned, saved, loaded and asked, bit for bit the learner's own
//! answers, and refused in one line when they do not hold together.

use std::path::Path;

use babble::engine::{InverseEstimate, LearnedModel, Learner, commanded};
use babble::experiment::{Config, ConfigSource, run_trials};
use babble::ik::{IkModel, MODEL_FORMAT, ModelError, RefineOptions, SolveScratch};

fn learned(preset: &str, sets: &[&str], epochs: u64) -> (Config, Learner) {
    let config = ConfigSource::preset(preset, sets).load().expect("config");
    let mut learner = Learner::new(config.learner_params(), config.seed, 0);
    learner.run(epochs);
    (config, learner)
}

fn saved(config: &Config, learner: &Learner, dir: &Path) -> std::path::PathBuf {
    let path = dir.join("model.json");
    IkModel::from_learned(config, learner.model(), 0, learner.epoch())
        .expect("savable")
        .save(&path)
        .expect("saved");
    path
}

/// The loaded model answers as the learner's own g(x*), joint limits applied, in the robot's
/// physical units, for one target and for many.
fn assert_answers_as_the_learner(config: &Config, learner: &Learner, model: &IkModel) {
    let params = learner.params();
    let points = params.targets.evaluation_points();
    let (n, m) = (model.inputs(), model.joints());
    let mut batch = vec![0.0; points.len() / n * m];
    model.solve_batch(&points, &mut batch, &mut SolveScratch::default());
    let (mut scratch, mut v, mut q) = (Vec::new(), vec![0.0; m], vec![0.0; m]);
    for (target, from_batch) in points.chunks_exact(n).zip(batch.chunks_exact(m)) {
        commanded(&params.robot, learner.model(), target, &mut scratch, &mut v);
        let physical = match &config.loaded_robot {
            Some(tree) => tree.space.to_physical(&v),
            None => v.clone(),
        };
        model.solve(target, &mut q);
        assert_eq!(q, physical, "at {target:?}");
        assert_eq!(from_batch, &q[..], "the batch at {target:?}");
    }
}

#[test]
fn a_planar_model_reads_back_bit_for_bit_and_answers_as_its_learner() {
    let dir = tempfile::tempdir().expect("tempdir");
    let (config, learner) = learned("fig8-position", &["epochs=50"], 50);
    let path = saved(&config, &learner, dir.path());
    let model = IkModel::load(&path).expect("loads");
    assert_eq!(model.learned(), learner.model(), "coefficients bit for bit");
    assert_eq!(model.file().format, MODEL_FORMAT);
    assert_eq!(model.axis_names(), ["x", "y"]);
    assert_answers_as_the_learner(&config, &learner, &model);
    // Saved again, the file is the same text.
    let again = dir.path().join("again.json");
    model.save(&again).expect("saved");
    assert_eq!(std::fs::read(&path).ok(), std::fs::read(&again).ok());
    // The error recorded is the learner's own.
    let recorded = &model.file().region.error;
    assert_eq!(recorded.mean_m, learner.error().mean_m);
    assert_eq!(recorded.rms_m, learner.error().rms_m);
    assert!(model.config().expect("its config").epochs == config.epochs);
}

#[test]
fn a_urdf_model_in_normalised_units_answers_in_radians() {
    let dir = tempfile::tempdir().expect("tempdir");
    let (config, learner) = learned("ur5", &[], 30);
    let path = saved(&config, &learner, dir.path());
    let model = IkModel::load(&path).expect("loads");
    assert_eq!(model.joints(), 6);
    assert_eq!(model.joint_names()[0], "shoulder_pan_joint");
    assert!(model.file().robot.built_in);
    assert_answers_as_the_learner(&config, &learner, &model);
    assert_eq!(model.learned().inputs(), 3);
}

#[test]
fn refinement_reaches_a_tenth_of_a_millimetre_within_the_limits() {
    let (config, learner) = learned("ur5", &[], 200);
    let model = IkModel::from_learned(&config, learner.model(), 0, 200).expect("model");
    let points = learner.params().targets.evaluation_points();
    let options = RefineOptions::default();
    let (mut q, mut x) = (vec![0.0; model.joints()], [0.0; 3]);
    let mut converged = 0;
    for target in points.chunks_exact(3) {
        model.solve(target, &mut q);
        let refined = model.refine(target, &mut q, &options);
        model.reached(&q, &mut x);
        let d: f64 = x
            .iter()
            .zip(target)
            .map(|(a, b)| (a - b).powi(2))
            .sum::<f64>()
            .sqrt();
        assert!(
            (d - refined.error_m).abs() < 1e-12,
            "the error reported is the error"
        );
        for (qi, limits) in q.iter().zip(model.joint_limits()) {
            if let Some((lo, hi)) = limits {
                assert!(lo <= qi && qi <= hi, "{qi} outside [{lo}, {hi}]");
            }
        }
        converged += usize::from(refined.converged && d <= options.tolerance_m);
    }
    let count = points.len() / 3;
    assert!(
        converged * 100 >= 99 * count,
        "{converged} of {count} reached 0.1 mm"
    );
}

fn refusal(text: &str, dir: &Path) -> String {
    let path = dir.join("bad.json");
    std::fs::write(&path, text).expect("write");
    let e: ModelError = IkModel::load(&path).expect_err("refused");
    let line = e.to_string();
    assert_eq!(line.lines().count(), 1, "{line}");
    line
}

#[test]
fn broken_model_files_are_refused_in_one_line_naming_what_is_wrong() {
    let dir = tempfile::tempdir().expect("tempdir");
    let (config, learner) = learned("fig8-position", &["epochs=5"], 5);
    let path = saved(&config, &learner, dir.path());
    let text = std::fs::read_to_string(&path).expect("read");
    let json: serde_json::Value = serde_json::from_str(&text).expect("json");
    let with = |edit: &dyn Fn(&mut serde_json::Value)| {
        let mut v = json.clone();
        edit(&mut v);
        v.to_string()
    };
    let line = refusal(&with(&|v| v["format"] = "babble-ik/2".into()), dir.path());
    assert!(
        line.contains("babble-ik/2") && line.contains(MODEL_FORMAT),
        "{line}"
    );
    let line = refusal(&text[..text.len() / 2], dir.path());
    assert!(line.contains("not a model file"), "{line}");
    let line = refusal(
        &with(&|v| {
            v["model"]
                .as_object_mut()
                .expect("object")
                .remove("coefficients");
        }),
        dir.path(),
    );
    assert!(line.contains("coefficients"), "{line}");
    let line = refusal(
        &with(&|v| v["model"]["coefficients"][0][0] = "x".into()),
        dir.path(),
    );
    assert!(line.contains("not a model file"), "{line}");
    let line = refusal(
        &with(&|v| {
            v["model"]["coefficients"][1]
                .as_array_mut()
                .expect("row")
                .pop();
        }),
        dir.path(),
    );
    assert!(line.contains("model.coefficients"), "{line}");
    let line = refusal(
        &with(&|v| v["model"]["exponents"][1] = serde_json::json!([0, 1])),
        dir.path(),
    );
    assert!(line.contains("model.exponents"), "{line}");
    let line = refusal(
        &with(&|v| v["observed"]["axes"] = serde_json::json!(["x", "x"])),
        dir.path(),
    );
    assert!(line.contains("observed.axes"), "{line}");
    let line = refusal(
        &with(&|v| v["robot"]["segments_m"] = serde_json::json!([1.0])),
        dir.path(),
    );
    assert!(line.contains("segments_m"), "{line}");
}

#[test]
fn a_urdf_whose_bytes_differ_is_refused_and_one_beside_the_model_is_found() {
    let dir = tempfile::tempdir().expect("tempdir");
    let urdf = dir.path().join("arm4.urdf");
    let text = std::fs::read_to_string("tests/robots/arm4.urdf").expect("arm4");
    std::fs::write(&urdf, &text).expect("write");
    let robot = format!("robot={}", urdf.display());
    let config = ConfigSource {
        overrides: vec![robot, "effector_link=\"hand\"".into()],
        ..Default::default()
    }
    .load()
    .expect("config");
    let learner = Learner::new(config.learner_params(), config.seed, 0);
    let model_dir = dir.path().join("models");
    std::fs::create_dir(&model_dir).expect("dir");
    let path = saved(&config, &learner, &model_dir);
    assert!(IkModel::load(&path).is_ok());
    // Moved beside the model, the file is still found.
    std::fs::rename(&urdf, model_dir.join("arm4.urdf")).expect("move");
    let model = IkModel::load(&path).expect("found beside the model");
    assert_eq!(
        model.robot_file(),
        Some(model_dir.join("arm4.urdf").as_path())
    );
    // One byte changed, it is refused.
    std::fs::write(model_dir.join("arm4.urdf"), text.replace("hand", "hand ")).expect("write");
    let line = IkModel::load(&path).expect_err("refused").to_string();
    assert!(line.contains("SHA-256"), "{line}");
    std::fs::remove_file(model_dir.join("arm4.urdf")).expect("remove");
    let line = IkModel::load(&path).expect_err("refused").to_string();
    assert!(line.contains("--robot"), "{line}");
}

#[test]
fn the_home_posture_is_the_config_s() {
    let (config, learner) = learned("ur5", &[], 1);
    let model = IkModel::from_learned(&config, learner.model(), 0, 1).expect("model");
    assert_eq!(Some(model.home()), config.home_rad);
}

/// An online run of `sets` (one trial) and its config, its curve's last point and its model.
fn learned_online(sets: &[&str]) -> (Config, babble::experiment::TrialResult, LearnedModel) {
    let mut all = vec!["learning=online", "trials=1"];
    all.extend(sets);
    let config = ConfigSource::preset("fig8-position", &all)
        .load()
        .expect("config");
    let mut result = run_trials(&config, &|_| {});
    let model = result.models.remove(0);
    (config, result.trials.remove(0), model)
}

/// The mean of ‖f(g(x*)) − x*‖ over X*'s evaluation points, as the loaded model answers.
fn mean_error_m(config: &Config, model: &IkModel) -> f64 {
    let points = config.learner_params().targets.evaluation_points();
    let n = model.inputs();
    let (mut q, mut x) = (vec![0.0; model.joints()], vec![0.0; n]);
    let total: f64 = points
        .chunks_exact(n)
        .map(|target| {
            model.solve(target, &mut q);
            model.reached(&q, &mut x);
            x.iter()
                .zip(target)
                .map(|(a, b)| (a - b).powi(2))
                .sum::<f64>()
                .sqrt()
        })
        .sum();
    total / (points.len() / n) as f64
}

#[test]
fn an_online_local_linear_map_reads_back_bit_for_bit_and_reaches_as_the_run_said() {
    let dir = tempfile::tempdir().expect("tempdir");
    let (config, trial, learned) =
        learned_online(&["joints=5", "samples=20000", "eval_every_samples=5000"]);
    let map = learned.llm().expect("a local linear map");
    assert!(map.prototypes() > 5, "{} prototypes", map.prototypes());
    let samples = trial.curve.last().expect("a curve").samples;
    let path = dir.path().join("online.json");
    IkModel::from_learned(&config, &learned, 0, samples)
        .expect("savable")
        .save(&path)
        .expect("saved");
    let model = IkModel::load(&path).expect("loads");
    assert_eq!(model.learned(), &learned, "every prototype bit for bit");
    let file = model.file();
    assert_eq!(file.model.kind(), "llm");
    assert_eq!(file.input_conditioning.kind, "raw");
    assert!(file.provenance.is_online());
    assert_eq!(
        (file.provenance.samples, file.provenance.epochs),
        (Some(samples), 0)
    );
    let again = dir.path().join("again.json");
    model.save(&again).expect("saved");
    assert_eq!(std::fs::read(&path).ok(), std::fs::read(&again).ok());

    // One target and many give the learner's own g(x*), clamped, bit for bit.
    let params = config.learner_params();
    let points = params.targets.evaluation_points();
    let (n, m) = (model.inputs(), model.joints());
    let mut batch = vec![0.0; points.len() / n * m];
    model.solve_batch(&points, &mut batch, &mut SolveScratch::default());
    let (mut scratch, mut v, mut q) = (Vec::new(), vec![0.0; m], vec![0.0; m]);
    for (target, from_batch) in points.chunks_exact(n).zip(batch.chunks_exact(m)) {
        commanded(&params.robot, &learned, target, &mut scratch, &mut v);
        model.solve(target, &mut q);
        assert_eq!(q, v, "at {target:?}");
        assert_eq!(from_batch, &q[..], "the batch at {target:?}");
    }

    // The error on X* is the one the run reported at its last evaluation.
    let reported = trial.curve.last().expect("a curve").error.mean_m;
    let reached = mean_error_m(&config, &model);
    assert!(
        (reached - reported).abs() <= 1e-9 * reported,
        "the model reaches X* with {reached} m, the run reported {reported} m"
    );
    assert_eq!(file.region.error.mean_m, reported);
    assert!(reported < 0.1, "{reported}");

    // Refinement works from the map's answer as from a polynomial's.
    let target = &points[..n];
    model.solve(target, &mut q);
    let refined = model.refine(target, &mut q, &RefineOptions::default());
    assert!(refined.error_m <= 1e-4, "{refined:?}");
}

#[test]
fn an_online_polynomial_is_saved_as_a_polynomial_learned_online() {
    let (config, trial, learned) = learned_online(&[
        "inverse_model=polynomial",
        "samples=5000",
        "eval_every_samples=5000",
    ]);
    assert!(learned.polynomial().is_some());
    let model = IkModel::from_learned(&config, &learned, 0, 5000).expect("savable");
    let text = model.to_json().expect("json");
    let dir = tempfile::tempdir().expect("tempdir");
    let back = IkModel::from_json(&text, &dir.path().join("p.json")).expect("reads back");
    assert_eq!(back.learned(), &learned);
    assert_eq!(back.file().model.kind(), "polynomial");
    assert_eq!(back.file().provenance.samples, Some(5000));
    let reported = trial.curve.last().expect("a curve").error.mean_m;
    let reached = mean_error_m(&config, &back);
    assert!(
        (reached - reported).abs() <= 1e-9 * reported,
        "{reached} {reported}"
    );
}

#[test]
fn broken_local_linear_maps_are_refused_in_one_line_naming_what_is_wrong() {
    let dir = tempfile::tempdir().expect("tempdir");
    let (config, _, learned) = learned_online(&["samples=3000", "eval_every_samples=3000"]);
    let model = IkModel::from_learned(&config, &learned, 0, 3000).expect("savable");
    let json: serde_json::Value =
        serde_json::from_str(&model.to_json().expect("json")).expect("json");
    assert!(json["model"]["prototypes"].as_u64() > Some(1));
    let refused = |edit: &dyn Fn(&mut serde_json::Value), expect: &str| {
        let mut v = json.clone();
        edit(&mut v);
        let line = refusal(&v.to_string(), dir.path());
        assert!(line.contains(expect), "expected {expect:?} in {line}");
    };
    refused(&|v| v["model"]["kind"] = "spline".into(), "model.kind");
    refused(&|v| v["model"]["radius_m"] = 0.0.into(), "model.radius_m");
    refused(
        &|v| v["model"]["radius_m"] = (-0.1).into(),
        "model.radius_m",
    );
    refused(&|v| v["model"]["prototypes"] = 0.into(), "model.prototypes");
    refused(
        &|v| v["model"]["prototypes"] = 100_001.into(),
        "model.prototypes",
    );
    refused(&|v| v["model"]["prototypes"] = 1.into(), "model.centres");
    refused(
        &|v| {
            v["model"]["centres"][1].as_array_mut().expect("row").pop();
        },
        "model.centres",
    );
    refused(
        &|v| {
            v["model"]["offsets"].as_array_mut().expect("rows").pop();
        },
        "model.offsets",
    );
    refused(
        &|v| {
            v["model"]["matrices"][0][2]
                .as_array_mut()
                .expect("row")
                .push(0.0.into());
        },
        "model.matrices",
    );
    refused(
        &|v| {
            v["model"]
                .as_object_mut()
                .expect("model")
                .remove("matrices");
        },
        "matrices",
    );
    refused(
        &|v| v["model"]["offsets"][0][0] = serde_json::json!("1e999"),
        "not a model file",
    );
    refused(
        &|v| v["input_conditioning"]["kind"] = "targets".into(),
        "input_conditioning.kind",
    );
    refused(
        &|v| v["provenance"]["learning"] = "sometimes".into(),
        "provenance.learning",
    );
}

#[test]
fn a_map_of_more_prototypes_than_a_model_file_holds_is_not_saved() {
    use babble::engine::learn::online::local_linear_map::LocalLinearMap;
    use babble::ik::MODEL_PROTOTYPES_LIMIT;
    let config = ConfigSource::preset("fig7-height", &["learning=online"])
        .load()
        .expect("config");
    let (n, m) = (1, 2);
    let per = LocalLinearMap::parameters_per_prototype(n, m);
    let parameters = vec![0.25; (MODEL_PROTOTYPES_LIMIT + 1) * per];
    let map = LocalLinearMap::from_parameters(n, m, 0.1, &parameters).expect("a map");
    let e = IkModel::from_learned(&config, &LearnedModel::Llm(map), 0, 10)
        .expect_err("too many prototypes");
    assert!(matches!(e, ModelError::TooLarge(_)), "{e}");
    assert!(e.to_string().contains("100001 prototypes"), "{e}");
}
