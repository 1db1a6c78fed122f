//! docs/model-format.md's Python g(x*) gives babble's answers: the page's one ```python block,
//! run with python3 and numpy on the model files `babble run` writes, gives the joint values of
//! `babble ik --targets FILE.csv --json` to 1e-12, for a planar arm, the humanoid and a URDF arm
//! (normalised and in physical units), polynomials and online learning's local linear maps, on
//! targets inside the trained region and far outside it where the joint limits clamp.

mod common;
mod drivers;

use std::path::{Path, PathBuf};
use std::process::Command;

use common::{babble, stderr};
use serde_json::Value;

const INSTALL_NUMPY: &str = "apt-get install python3 python3-numpy";

/// Absolute, radians or metres: rounding apart, the page's g is babble's.
const TOLERANCE: f64 = 1e-12;

/// Where targets lie along each axis of X*'s box, in box widths from its minimum: outside on
/// both sides (far enough that the polynomial's values run into the limits), on its faces and
/// inside.
const BOX_FRACTIONS: [f64; 7] = [-3.0, -1.0, 0.0, 0.5, 1.0, 2.0, 4.0];

/// The Python block of docs/model-format.md: the page is the one source of the reader it shows.
fn documented_python() -> String {
    let page = Path::new(env!("CARGO_MANIFEST_DIR")).join("docs/model-format.md");
    let text = std::fs::read_to_string(&page).expect("docs/model-format.md");
    let mut blocks = Vec::new();
    let mut lines = text.lines();
    while let Some(line) = lines.next() {
        if line.trim_end() == "```python" {
            let block: Vec<&str> = lines
                .by_ref()
                .take_while(|l| l.trim_end() != "```")
                .collect();
            blocks.push(block.join("\n"));
        }
    }
    assert_eq!(
        blocks.len(),
        1,
        "docs/model-format.md has one ```python block"
    );
    let block = blocks.remove(0);
    assert!(block.contains("def g(model: dict, x: np.ndarray) -> np.ndarray:"));
    assert!(block.lines().count() <= 50, "the page's Python is short");
    block
}

/// The block, then what runs it: g on every row of the CSV, and on its first row alone.
fn python_script(dir: &Path) -> PathBuf {
    let driver = r#"

import sys

model = json.load(open(sys.argv[1], encoding="utf-8"))
x = np.loadtxt(sys.argv[2], delimiter=",", skiprows=1, ndmin=2)
rows, one = g(model, x), g(model, x[0])
assert rows.shape == (x.shape[0], len(model["robot"]["joints"])) and one.shape == rows.shape[1:]
print(json.dumps({"rows": rows.tolist(), "one": one.tolist()}))
"#;
    let path = dir.join("g.py");
    std::fs::write(&path, documented_python() + driver).expect("write g.py");
    path
}

/// False (after `skip`) when there is no python3 with numpy here.
fn python_with_numpy() -> bool {
    let found = Command::new("python3")
        .args(["-c", "import numpy"])
        .output()
        .is_ok_and(|o| o.status.success());
    found || !drivers::skip(&format!("no python3 with numpy ({INSTALL_NUMPY})"))
}

/// One trial of `args` for `epochs`, and its model file.
fn learn(dir: &Path, args: &[&str], epochs: u64) -> PathBuf {
    let out = dir.join("run");
    let epochs = epochs.to_string();
    let mut all: Vec<&str> = vec!["run", "--trials", "1", "--epochs", &epochs];
    all.extend(args);
    all.extend(["--out", out.to_str().expect("UTF-8 path")]);
    let o = babble(&all);
    assert!(o.status.success(), "babble run: {}", stderr(&o));
    out.join("model-trial-0.json")
}

fn numbers(value: &Value) -> Vec<f64> {
    value
        .as_array()
        .expect("an array")
        .iter()
        .map(|v| v.as_f64().expect("a number"))
        .collect()
}

fn rows(value: &Value) -> Vec<Vec<f64>> {
    value
        .as_array()
        .expect("rows")
        .iter()
        .map(numbers)
        .collect()
}

/// Targets on a lattice over X*'s box and far beyond it, as a CSV with the model's axes.
fn write_targets(model: &Value, path: &Path) -> Vec<Vec<f64>> {
    let axes: Vec<&str> = model["observed"]["axes"]
        .as_array()
        .expect("axes")
        .iter()
        .map(|a| a.as_str().expect("axis"))
        .collect();
    let bounds = rows(&model["region"]["box"]);
    let mut targets = vec![Vec::new()];
    for b in &bounds {
        targets = targets
            .iter()
            .flat_map(|t| {
                BOX_FRACTIONS.iter().map(move |f| {
                    let mut t = t.clone();
                    t.push(b[0] + f * (b[1] - b[0]));
                    t
                })
            })
            .collect();
    }
    let mut csv = axes.join(",") + "\n";
    for t in &targets {
        let row: Vec<String> = t.iter().map(f64::to_string).collect();
        csv += &(row.join(",") + "\n");
    }
    std::fs::write(path, csv).expect("write targets");
    targets
}

/// Whether babble clamped any joint of `q`: a normalised joint's v at ±1, another's q at its
/// limits, as babble computes them.
fn clamped(joints: &[Value], q: &[f64]) -> bool {
    joints.iter().zip(q).any(|(joint, &qi)| {
        let (mid, half) = (joint["mid"].as_f64(), joint["half"].as_f64());
        let (mid, half) = (mid.expect("mid"), half.expect("half"));
        if (mid, half) != (0.0, 1.0) {
            qi == mid + half || qi == mid - half
        } else {
            joint["limits"]
                .as_array()
                .is_some_and(|l| l.iter().any(|b| b.as_f64() == Some(qi)))
        }
    })
}

fn assert_python_answers_as_babble(run_args: &[&str], epochs: u64) {
    if !python_with_numpy() {
        return;
    }
    let dir = tempfile::tempdir().expect("tempdir");
    let model_path = learn(dir.path(), run_args, epochs);
    let text = std::fs::read_to_string(&model_path).expect("the model file");
    let model: Value = serde_json::from_str(&text).expect("model JSON");
    let joints = model["robot"]["joints"].as_array().expect("joints").clone();
    let csv = dir.path().join("targets.csv");
    let targets = write_targets(&model, &csv);
    let (model_arg, csv_arg) = (
        model_path.to_str().expect("UTF-8"),
        csv.to_str().expect("UTF-8"),
    );

    let o = babble(&["ik", model_arg, "--targets", csv_arg, "--json"]);
    assert!(o.status.success(), "babble ik: {}", stderr(&o));
    let answers: Value = serde_json::from_slice(&o.stdout).expect("babble ik's JSON");
    let answers = answers["answers"].as_array().expect("answers");
    let from_babble: Vec<Vec<f64>> = answers.iter().map(|a| numbers(&a["q"])).collect();
    let outside = answers.iter().filter(|a| a["in_region"] == false).count();
    assert!(
        outside > 0 && outside < answers.len(),
        "targets on both sides"
    );

    let script = python_script(dir.path());
    let o = Command::new("python3")
        .args([script.to_str().expect("UTF-8"), model_arg, csv_arg])
        .output()
        .expect("python3 runs");
    assert!(o.status.success(), "the page's Python: {}", stderr(&o));
    let from_python: Value = serde_json::from_slice(&o.stdout).expect("the Python's JSON");
    let (python_rows, python_one) = (rows(&from_python["rows"]), numbers(&from_python["one"]));

    assert_eq!(python_rows.len(), targets.len());
    let one_off = python_one
        .iter()
        .zip(&from_babble[0])
        .map(|(p, b)| (p - b).abs());
    assert!(
        one_off.fold(0.0, f64::max) <= TOLERANCE,
        "one target alone: the page's Python {python_one:?}, babble {:?}",
        from_babble[0]
    );
    let mut largest = 0.0f64;
    for ((target, b), p) in targets.iter().zip(&from_babble).zip(&python_rows) {
        assert_eq!(b.len(), p.len(), "joints at {target:?}");
        for ((name, qb), qp) in joints.iter().map(|j| &j["name"]).zip(b).zip(p) {
            let difference = (qb - qp).abs();
            assert!(
                difference <= TOLERANCE,
                "at {target:?}, joint {name}: babble {qb}, the page's Python {qp}"
            );
            largest = largest.max(difference);
        }
    }
    let clamps = from_babble.iter().filter(|q| clamped(&joints, q)).count();
    assert!(
        clamps > 0 && clamps < from_babble.len(),
        "{clamps} of {} answers clamp: the targets must test both",
        from_babble.len()
    );
    eprintln!(
        "{}: {} targets ({outside} outside X*, {clamps} clamped): largest difference {largest:e}",
        model["robot"]["name"],
        targets.len()
    );
}

#[test]
fn the_page_gives_babbles_answers_for_a_planar_arm_with_limits() {
    assert_python_answers_as_babble(
        &[
            "--preset",
            "fig8-position",
            "--set",
            "joint_limits_rad=[-0.5, 1.5]",
        ],
        500,
    );
}

#[test]
fn the_page_gives_babbles_answers_for_the_humanoid() {
    assert_python_answers_as_babble(&["--preset", "fig10-humanoid"], 50);
}

fn arm4_args(normalise: &str) -> Vec<String> {
    let urdf = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/robots/arm4.urdf");
    [
        format!("robot={}", urdf.display()),
        "effector_link=\"hand\"".into(),
        "effector_point=[0.2, 0, 0]".into(),
        format!("normalise_joints={normalise}"),
    ]
    .into_iter()
    .flat_map(|set| ["--set".to_string(), set])
    .collect()
}

#[test]
fn the_page_gives_babbles_answers_for_a_urdf_arm_normalised() {
    let args = arm4_args("true");
    let args: Vec<&str> = args.iter().map(String::as_str).collect();
    assert_python_answers_as_babble(&args, 200);
}

#[test]
fn the_page_gives_babbles_answers_for_a_urdf_arm_in_radians() {
    let args = arm4_args("false");
    let args: Vec<&str> = args.iter().map(String::as_str).collect();
    assert_python_answers_as_babble(&args, 200);
}

/// Online learning's local linear map, whose `--epochs` online ignores.
fn online(args: &[&str]) -> Vec<String> {
    let mut all: Vec<String> = args.iter().map(|a| a.to_string()).collect();
    for set in [
        "learning=online",
        "samples=20000",
        "eval_every_samples=20000",
    ] {
        all.extend(["--set".to_string(), set.to_string()]);
    }
    all
}

#[test]
fn the_page_gives_babbles_answers_for_a_local_linear_map_of_a_planar_arm() {
    let args = online(&[
        "--preset",
        "fig8-position",
        "--set",
        "joint_limits_rad=[-0.5, 1.5]",
    ]);
    let args: Vec<&str> = args.iter().map(String::as_str).collect();
    assert_python_answers_as_babble(&args, 1);
}

#[test]
fn the_page_gives_babbles_answers_for_a_local_linear_map_of_a_urdf_arm() {
    let urdf = arm4_args("true");
    let urdf: Vec<&str> = urdf.iter().map(String::as_str).collect();
    let args = online(&urdf);
    let args: Vec<&str> = args.iter().map(String::as_str).collect();
    assert_python_answers_as_babble(&args, 1);
}
