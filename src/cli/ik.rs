//! `babble ik MODEL`: the joint values a learned model gives for targets, where the robot
//! arrives with them, and, with `--refine`, damped-least-squares steps on from there.

use std::path::PathBuf;

use clap::Args;
use serde::Serialize;

use babble::engine::distance;
use babble::experiment::csv_text::CsvText;
use babble::experiment::output::write_atomic;
use babble::ik::{IkModel, RefineOptions};

use super::args::UsageError;
use super::ik_targets::{one_target, targets_file};
use super::stdout;

#[derive(Args)]
#[command(group(clap::ArgGroup::new("query").required(true).args(["target", "targets"])))]
pub struct IkArgs {
    /// A model file (`babble run` writes `model-trial-K.json`; see docs/model-format.md).
    #[arg(value_name = "MODEL")]
    pub model: PathBuf,
    /// One target, its coordinates in metres, comma-separated (as many as the model observes).
    #[arg(
        long,
        value_name = "X,Y[,Z]",
        allow_hyphen_values = true,
        conflicts_with = "targets"
    )]
    pub target: Option<String>,
    /// A CSV file of targets, its header naming the model's axes (x, y, z); the answers are CSV.
    #[arg(long, value_name = "FILE.csv")]
    pub targets: Option<PathBuf>,
    /// Then up to N damped-least-squares steps on the robot's kinematics from g(x*).
    #[arg(long, value_name = "N", default_value_t = 0)]
    pub refine: usize,
    /// Refinement stops this close to the target, metres.
    #[arg(long, value_name = "METRES", default_value_t = RefineOptions::default().tolerance_m)]
    pub tolerance: f64,
    /// Answer as JSON.
    #[arg(long)]
    pub json: bool,
    /// The robot's URDF file, if it is not where the model recorded it nor beside the model.
    #[arg(long, value_name = "FILE")]
    pub robot: Option<PathBuf>,
    /// Write the answers to FILE (atomically) instead of standard output.
    #[arg(long, value_name = "FILE")]
    pub out: Option<PathBuf>,
}

/// The answer for one target.
#[derive(Serialize)]
struct Answer {
    target: Vec<f64>,
    in_region: bool,
    /// The joint values given: g(x*), or refined from it.
    q: Vec<f64>,
    reached: Vec<f64>,
    error_m: f64,
    #[serde(skip_serializing_if = "Option::is_none")]
    refine: Option<RefineReport>,
}

#[derive(Serialize)]
struct RefineReport {
    learned_error_m: f64,
    steps: usize,
    converged: bool,
}

/// The JSON document of the answers.
#[derive(Serialize)]
struct Answers<'a> {
    axes: Vec<&'static str>,
    joints: &'a [String],
    units: Vec<&'a str>,
    answers: &'a [Answer],
}

pub fn main(args: IkArgs) -> anyhow::Result<()> {
    if !(args.tolerance.is_finite() && args.tolerance > 0.0) {
        return Err(UsageError(format!(
            "--tolerance {}: expected a positive number of metres",
            args.tolerance
        ))
        .into());
    }
    let model = IkModel::load_with_robot_file(&args.model, args.robot.as_deref())?;
    let axes = model.axis_names();
    let targets = match (&args.target, &args.targets) {
        (Some(text), _) => one_target(text, &axes)?,
        (None, Some(path)) => targets_file(path, &axes)?,
        (None, None) => {
            return Err(UsageError("give --target X,Y[,Z] or --targets FILE.csv".into()).into());
        }
    };
    let options = RefineOptions {
        max_steps: args.refine,
        tolerance_m: args.tolerance,
        ..RefineOptions::default()
    };
    let answers: Vec<Answer> = targets
        .chunks_exact(model.inputs())
        .map(|target| answer(&model, target, (args.refine > 0).then_some(&options)))
        .collect();
    let text = if args.json {
        let doc = Answers {
            axes: axes.clone(),
            joints: model.joint_names(),
            units: model.joint_units(),
            answers: &answers,
        };
        let mut json = serde_json::to_string_pretty(&doc)?;
        json.push('\n');
        json
    } else if args.targets.is_some() {
        csv(&model, &answers)
    } else {
        text(&model, &answers[0])
    };
    match &args.out {
        Some(path) => Ok(write_atomic(path, text.as_bytes())?),
        None => stdout::print(&text),
    }
}

fn answer(model: &IkModel, target: &[f64], refine: Option<&RefineOptions>) -> Answer {
    let mut q = vec![0.0; model.joints()];
    model.solve(target, &mut q);
    let mut reached = vec![0.0; model.inputs()];
    model.reached(&q, &mut reached);
    let learned_error_m = distance(&reached, target);
    let refine = refine.map(|options| {
        let refined = model.refine(target, &mut q, options);
        model.reached(&q, &mut reached);
        RefineReport {
            learned_error_m,
            steps: refined.steps,
            converged: refined.converged,
        }
    });
    Answer {
        target: target.to_vec(),
        in_region: model.in_region(target),
        error_m: distance(&reached, target),
        q,
        reached,
        refine,
    }
}

/// One row per target: the target, the joint values by name, where the robot arrived, the
/// error, whether the target is in the trained region, and the refinement's figures.
fn csv(model: &IkModel, answers: &[Answer]) -> String {
    let axes = model.axis_names();
    let refined = answers.first().is_some_and(|a| a.refine.is_some());
    let mut header: Vec<String> = axes.iter().map(|a| a.to_string()).collect();
    header.extend(model.joint_names().iter().cloned());
    header.extend(axes.iter().map(|a| format!("reached_{a}")));
    header.extend(["error_m", "in_region"].map(String::from));
    if refined {
        header.extend(["learned_error_m", "refine_steps", "converged"].map(String::from));
    }
    let mut csv = CsvText::new(&header.iter().map(String::as_str).collect::<Vec<_>>());
    for a in answers {
        let mut row: Vec<String> = a.target.iter().map(f64::to_string).collect();
        row.extend(a.q.iter().map(f64::to_string));
        row.extend(a.reached.iter().map(f64::to_string));
        row.push(a.error_m.to_string());
        row.push(a.in_region.to_string());
        if let Some(r) = &a.refine {
            row.extend([
                r.learned_error_m.to_string(),
                r.steps.to_string(),
                r.converged.to_string(),
            ]);
        }
        csv.row(&row);
    }
    csv.finish()
}

fn text(model: &IkModel, a: &Answer) -> String {
    let axes = model.axis_names();
    let point = |values: &[f64]| -> String {
        axes.iter()
            .zip(values)
            .map(|(axis, v)| format!("{axis} = {v:.6}"))
            .collect::<Vec<_>>()
            .join(", ")
    };
    let region = if a.in_region {
        "inside the region the model was trained on"
    } else {
        "OUTSIDE the region the model was trained on: the answer is an extrapolation"
    };
    let mut out = format!("target   {} m  ({region})\n", point(&a.target));
    let width = model
        .joint_names()
        .iter()
        .map(|n| n.len())
        .max()
        .unwrap_or(0);
    for ((name, q), unit) in model
        .joint_names()
        .iter()
        .zip(&a.q)
        .zip(model.joint_units())
    {
        out.push_str(&format!("  {name:<width$}  {q:>12.9} {unit}\n"));
    }
    out.push_str(&format!("reached  {} m\n", point(&a.reached)));
    match &a.refine {
        Some(r) => out.push_str(&format!(
            "error    {:.4} mm after {} refinement step(s){}; g(x*) alone: {:.4} mm\n",
            a.error_m * 1e3,
            r.steps,
            if r.converged {
                ""
            } else {
                ", not within the tolerance"
            },
            r.learned_error_m * 1e3
        )),
        None => out.push_str(&format!("error    {:.4} mm\n", a.error_m * 1e3)),
    }
    out
}
