//! `babble robot`: the built-in robots, a robot's joints, its forward kinematics, its task.

use std::path::Path;

use clap::{Args, Subcommand};

use babble::engine::urdf::{self, RobotSpec};
use babble::engine::{ActiveJoint, JointKind, KinematicTree};

use super::args::UsageError;
use super::robot_task::{TaskArgs, task};
use super::stdout;

#[derive(Args)]
pub struct RobotArgs {
    #[command(subcommand)]
    pub command: RobotCommand,
}

#[derive(Subcommand)]
pub enum RobotCommand {
    /// List the built-in robots.
    List,
    /// Show a robot's effector, its active joints in the learner's order and its mimic joints.
    Show(RobotSource),
    /// Print the effector position (x y z, metres) for joint values.
    Fk(FkArgs),
    /// Print the task babble chooses for a robot (home posture, X*, R) as a config to edit,
    /// with the share of X* it can reach and its manipulability at home.
    Task(TaskArgs),
}

/// Which robot, and where its effector is.
#[derive(Args)]
pub struct RobotSource {
    /// A built-in robot (see `babble robot list`) or a URDF file.
    #[arg(value_name = "NAME|PATH")]
    pub robot: String,
    /// The link carrying the effector (default: the built-in's, or a file's only leaf link).
    #[arg(long, value_name = "LINK")]
    pub effector_link: Option<String>,
    /// The effector point in that link's frame, metres (default: the built-in's, or 0,0,0).
    #[arg(long, value_name = "X,Y,Z", allow_hyphen_values = true)]
    pub effector_point: Option<String>,
}

#[derive(Args)]
pub struct FkArgs {
    #[command(flatten)]
    pub source: RobotSource,
    /// One value per active joint, comma-separated: radians, or metres for prismatic joints.
    #[arg(long, value_name = "V1,V2,...", allow_hyphen_values = true)]
    pub q: String,
    /// The values are normalised: q = mid + v · half over each joint's limits.
    #[arg(long)]
    pub normalised: bool,
    /// Decimals printed (default: as many as it takes to read the same numbers back).
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u8).range(..=MAX_PRECISION))]
    pub precision: Option<u8>,
}

/// The most decimals `--precision` prints: past 17 significant digits they carry nothing.
const MAX_PRECISION: i64 = 40;

pub fn main(args: RobotArgs) -> anyhow::Result<()> {
    match args.command {
        RobotCommand::List => list(),
        RobotCommand::Show(source) => show(&source),
        RobotCommand::Fk(args) => fk(&args),
        RobotCommand::Task(args) => task(&args),
    }
}

fn description(name: &str) -> &'static str {
    match name {
        "humanoid15" => "the paper's 15-DOF humanoid (JVRC-1 layout), right hand",
        "ur5" => "Universal Robots UR5, its tool flange (example-robot-data, BSD)",
        "panda" => "Franka Emika Panda, its hand, fingers closed (example-robot-data, Apache-2.0)",
        _ => "",
    }
}

fn usage(e: impl std::fmt::Display) -> anyhow::Error {
    UsageError(e.to_string()).into()
}

fn list() -> anyhow::Result<()> {
    for name in urdf::BUILT_IN_ROBOTS {
        let tree = urdf::built_in_tree(name)
            .ok_or_else(|| anyhow::anyhow!("built-in robot {name} is missing"))??;
        stdout::line(format_args!(
            "{name:<12} {} joints, effector {}: {}",
            tree.joints(),
            tree.effector_link(),
            description(name)
        ))?;
    }
    Ok(())
}

/// The unit of a joint's values: metres for a prismatic joint, radians otherwise.
fn unit(joint: &ActiveJoint) -> &'static str {
    if joint.kind == JointKind::Prismatic {
        "m"
    } else {
        "rad"
    }
}

/// Comma-separated finite numbers.
fn numbers(flag: &str, text: &str) -> anyhow::Result<Vec<f64>> {
    text.split(',')
        .map(|v| match v.trim().parse::<f64>() {
            Ok(x) if x.is_finite() => Ok(x),
            _ => Err(usage(format!(
                "{flag}: {:?} is not a finite number (expected comma-separated numbers)",
                v.trim()
            ))),
        })
        .collect()
}

/// The robot, and whether it is a built-in.
fn load(source: &RobotSource) -> anyhow::Result<(KinematicTree, bool)> {
    let point_m = match &source.effector_point {
        Some(text) => {
            let v = numbers("--effector-point", text)?;
            Some(<[f64; 3]>::try_from(v).map_err(|v| {
                usage(format!(
                    "--effector-point needs 3 values x,y,z (metres), got {}",
                    v.len()
                ))
            })?)
        }
        None => None,
    };
    let name = source.robot.as_str();
    let (parsed, built_in, mut spec) = match (urdf::built_in_urdf(name), urdf::built_in_spec(name))
    {
        (Some(text), Some(spec)) => (urdf::ParsedUrdf::parse(text).map_err(usage)?, true, spec),
        _ => {
            let path = Path::new(name);
            if !path.exists() {
                return Err(usage(format!(
                    "no built-in robot or file named {name:?}; the built-ins are {}",
                    urdf::BUILT_IN_ROBOTS.join(", ")
                )));
            }
            let text = urdf::read_urdf_file(path).map_err(usage)?;
            let parsed = urdf::ParsedUrdf::parse(&text).map_err(usage)?;
            let effector_link = match &source.effector_link {
                Some(link) => link.clone(),
                None => parsed.sole_leaf_link().map_err(usage)?,
            };
            let spec = RobotSpec {
                effector_link,
                effector_point: [0.0; 3],
                active_joints: None,
                frozen_joints: Vec::new(),
            };
            (parsed, false, spec)
        }
    };
    if let Some(link) = &source.effector_link {
        spec.effector_link = link.clone();
    }
    if let Some(p) = point_m {
        spec.effector_point = p;
    }
    let tree = parsed.into_tree(&spec).map_err(usage)?;
    Ok((tree, built_in))
}

fn show(source: &RobotSource) -> anyhow::Result<()> {
    let (tree, built_in) = load(source)?;
    let p = tree.effector_point_m();
    let moving = tree.active().iter().filter(|j| j.moves_effector).count();
    if built_in {
        stdout::line(format_args!("robot     {} (built-in)", tree.name()))?;
    } else {
        stdout::line(format_args!(
            "robot     {} (URDF {})",
            tree.name(),
            source.robot
        ))?;
    }
    stdout::line(format_args!("root      {}", tree.root_link()))?;
    stdout::line(format_args!(
        "effector  link {}, point ({}, {}, {}) m",
        tree.effector_link(),
        p[0],
        p[1],
        p[2]
    ))?;
    stdout::line(format_args!(
        "joints    {} active, {moving} move the effector",
        tree.joints()
    ))?;
    let header = ["#", "name", "type", "axis", "limits", "moves effector"].map(String::from);
    let rows: Vec<[String; 6]> = tree
        .active()
        .iter()
        .enumerate()
        .map(|(i, joint)| {
            let unit = unit(joint);
            let limits = match joint.limits {
                Some((lower, upper)) => format!("[{lower}, {upper}] {unit}"),
                None => format!("none ({unit})"),
            };
            let [x, y, z] = joint.axis;
            [
                (i + 1).to_string(),
                joint.name.clone(),
                joint.kind.name().to_owned(),
                format!("({x}, {y}, {z})"),
                limits,
                (if joint.moves_effector { "yes" } else { "no" }).to_owned(),
            ]
        })
        .collect();
    // At least as wide as the columns always were.
    let widths = column_widths([3, 14, 10, 11, 28, 0], &rows);
    for row in std::iter::once(&header).chain(&rows) {
        let [i, rest @ ..] = row;
        let mut line = format!("{i:>w$} ", w = widths[0]);
        for (cell, &w) in rest.iter().zip(&widths[1..]) {
            line.push_str(&format!(" {cell:<w$}"));
        }
        stdout::line(format_args!("{}", line.trim_end()))?;
    }
    show_mimics(&tree)
}

/// Each column's width: its widest cell's, or `minimum` if wider.
fn column_widths<const N: usize>(minimum: [usize; N], rows: &[[String; N]]) -> [usize; N] {
    let mut widths = minimum;
    for row in rows {
        for (width, cell) in widths.iter_mut().zip(row) {
            *width = (*width).max(cell.chars().count());
        }
    }
    widths
}

/// The joints that follow another, in a table of their own.
fn show_mimics(tree: &KinematicTree) -> anyhow::Result<()> {
    let mimics = tree.mimic_joints();
    if mimics.is_empty() {
        return Ok(());
    }
    let follow = if mimics.len() == 1 {
        "joint follows"
    } else {
        "joints follow"
    };
    stdout::line(format_args!(
        "mimic     {} {follow} another: value = multiplier · master + offset",
        mimics.len()
    ))?;
    let header = ["name", "master", "multiplier", "offset"].map(String::from);
    let rows: Vec<[String; 4]> = mimics
        .iter()
        .map(|m| {
            [
                m.name.clone(),
                m.master.clone(),
                m.multiplier.to_string(),
                m.offset.to_string(),
            ]
        })
        .collect();
    let widths = column_widths([0; 4], &[&[header.clone()][..], &rows].concat());
    for row in std::iter::once(&header).chain(&rows) {
        let mut line = String::from("    ");
        for (cell, &w) in row.iter().zip(&widths) {
            line.push_str(&format!(" {cell:<w$}"));
        }
        stdout::line(format_args!("{}", line.trim_end()))?;
    }
    Ok(())
}

fn fk(args: &FkArgs) -> anyhow::Result<()> {
    let (tree, _) = load(&args.source)?;
    let values = numbers("--q", &args.q)?;
    if values.len() != tree.joints() {
        let names: Vec<&str> = tree.active().iter().map(|j| j.name.as_str()).collect();
        return Err(usage(format!(
            "--q needs {} values, one per active joint ({}), got {}",
            tree.joints(),
            names.join(", "),
            values.len()
        )));
    }
    let q: Vec<f64> = if args.normalised {
        let scales = urdf::normalising_scales(&tree).map_err(usage)?;
        for (joint, &v) in tree.active().iter().zip(&values) {
            if !(-1.0..=1.0).contains(&v) {
                return Err(usage(format!(
                    "--q: joint {:?} is given {v:?}; --normalised values lie in [-1, 1], the \
                     joint's limits",
                    joint.name
                )));
            }
        }
        values
            .iter()
            .zip(&scales)
            .map(|(v, (mid, half))| mid + v * half)
            .collect()
    } else {
        for (joint, &v) in tree.active().iter().zip(&values) {
            if let Some((lower, upper)) = joint.limits
                && !(lower..=upper).contains(&v)
            {
                return Err(usage(format!(
                    "--q: joint {:?} is given {v:?} {unit}, outside its limits [{lower}, \
                     {upper}] {unit}",
                    joint.name,
                    unit = unit(joint)
                )));
            }
        }
        values
    };
    let p = tree.effector(&q);
    // Values of unlimited prismatic joints may be large enough to overflow.
    if p.iter().any(|x| !x.is_finite()) {
        return Err(usage(format!(
            "--q: these values put the effector at ({}, {}, {}) m, not a finite point",
            p[0], p[1], p[2]
        )));
    }
    match args.precision {
        Some(n) => {
            let n = usize::from(n);
            stdout::line(format_args!("{:.n$} {:.n$} {:.n$}", p[0], p[1], p[2]))
        }
        None => stdout::line(format_args!("{} {} {}", p[0], p[1], p[2])),
    }
}
