//! `babble model`: what a model file holds, and a saved session's model as a model file.

use std::path::PathBuf;

use clap::{Args, Subcommand};

use babble::engine::text_file::read_text_file;
use babble::experiment::session::{FILE_LIMIT_BYTES, Session};
use babble::ik::IkModel;
use babble::ik::model_file::ModelEntry;

use super::args::UsageError;
use super::stdout;

#[derive(Args)]
pub struct ModelArgs {
    #[command(subcommand)]
    pub command: ModelCommand,
}

#[derive(Subcommand)]
pub enum ModelCommand {
    /// Show a model's robot, joints and limits, the region it was trained on and its error there.
    Show {
        /// A model file.
        #[arg(value_name = "MODEL")]
        model: PathBuf,
        /// The robot's URDF file, if it is not where the model recorded it nor beside the model.
        #[arg(long, value_name = "FILE")]
        robot: Option<PathBuf>,
    },
    /// Write the model of a session file (`babble gui`'s Save) as a model file.
    Export {
        /// A session file.
        #[arg(value_name = "SESSION")]
        session: PathBuf,
        /// The model file to write (atomically).
        #[arg(long, value_name = "FILE")]
        out: PathBuf,
    },
}

pub fn main(args: ModelArgs) -> anyhow::Result<()> {
    match args.command {
        ModelCommand::Show { model, robot } => {
            let model = IkModel::load_with_robot_file(&model, robot.as_deref())?;
            stdout::print(&describe(&model))
        }
        ModelCommand::Export { session, out } => {
            let origin = session.display().to_string();
            let text = read_text_file(&session, FILE_LIMIT_BYTES, "session")?;
            let usage = |e: &dyn std::fmt::Display| UsageError(e.to_string());
            let saved = Session::from_toml(&text, &origin).map_err(|e| usage(&e))?;
            let trial = saved.trial(&origin).map_err(|e| usage(&e))?;
            let learned = trial.snapshot();
            let model = IkModel::from_learned(&saved.config, &learned.model, 0, learned.epoch)?;
            model.save(&out)?;
            stdout::line(format_args!(
                "{}: the model after {} {}, mean error {:.2} mm on X*",
                out.display(),
                learned.epoch,
                saved.config.length_unit(),
                model.file().region.error.mean_m * 1e3
            ))
        }
    }
}

fn describe(model: &IkModel) -> String {
    let file = model.file();
    let robot = &file.robot;
    let mut out = format!(
        "robot    {}{}\n",
        robot.name,
        match (&robot.built_in, model.robot_file()) {
            (true, _) => " (built-in)".to_string(),
            (false, Some(path)) => format!(" ({}, SHA-256 matches)", path.display()),
            (false, None) => String::new(),
        }
    );
    if let Some(link) = &robot.effector_link {
        let p = robot.effector_point_m.unwrap_or_default();
        out.push_str(&format!(
            "effector {link} at ({}, {}, {}) m\n",
            p[0], p[1], p[2]
        ));
    }
    let provenance = &file.provenance;
    let learned = match provenance.is_online() {
        true => format!(
            "learned online from {} samples",
            provenance.samples.unwrap_or(0)
        ),
        false => format!("learned in {} epochs", provenance.epochs),
    };
    let shape = match &file.model {
        ModelEntry::Polynomial(polynomial) => format!(
            "polynomial of degree {}, {} features × {} joints",
            polynomial.degree,
            polynomial.exponents.len(),
            model.joints()
        ),
        ModelEntry::Llm(llm) => format!(
            "local linear map (llm) of {} prototypes, radius {} m, {} axes → {} joints",
            llm.prototypes,
            llm.radius_m,
            model.inputs(),
            model.joints()
        ),
    };
    out.push_str(&format!(
        "model    {shape}, {learned} (seed {}, trial {}, babble {})\n",
        provenance.seed, provenance.trial, provenance.babble_version
    ));
    let region: Vec<String> = model
        .axis_names()
        .iter()
        .zip(&file.region.bounds)
        .map(|(axis, [lo, hi])| format!("{axis} ∈ [{lo:.4}, {hi:.4}]"))
        .collect();
    let error = &file.region.error;
    out.push_str(&format!(
        "region   {} m; on its {} points: mean error {:.3} mm, largest {:.3} mm\n",
        region.join(", "),
        error.points,
        error.mean_m * 1e3,
        error.max_m * 1e3
    ));
    out.push_str("joints\n");
    let width = model
        .joint_names()
        .iter()
        .map(|n| n.len())
        .max()
        .unwrap_or(0);
    for joint in &robot.joints {
        let limits = joint
            .limits
            .map_or("no limits".to_string(), |[lo, hi]| format!("[{lo}, {hi}]"));
        out.push_str(&format!(
            "  {:<width$}  {:<10}  {} {}\n",
            joint.name, joint.kind, limits, joint.unit
        ));
    }
    out
}
