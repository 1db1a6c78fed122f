//! Model files: what a learner learned, saved, loaded and asked, bit for bit the learner's own
//! answers, and refused in one line when they do not hold together.

use std::path::Path;

use babble::engine::{InverseEstimate, Learner, commanded};
use babble::experiment::{Config, ConfigSource};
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
