//! `babble bench`

use std::time::Duration;

use clap::Args;

use babble::engine::avx512::Avx512;
use babble::experiment::bench::{Budget, CASES, cases_matching, measure};

use super::args::UsageError;
use super::stdout;

#[derive(Args)]
pub struct BenchArgs {
    /// Print the results as JSON instead of a table.
    #[arg(long)]
    pub json: bool,
    /// Also time drawing and reading back full frames on the GPU or software adapter: the 2-D
    /// height task and the humanoid in 3-D.
    #[arg(long)]
    pub render: bool,
    /// With `--render`: the frames' size in pixels.
    #[arg(
        long,
        value_name = "WxH",
        default_value = "1280x720",
        requires = "render"
    )]
    pub size: String,
    /// With `--render`: instead of timing, draw exactly N frames of each render case (after
    /// the same warm-up) and skip the learner's cases, so that `valgrind --tool=callgrind`
    /// counts the same work every time. Consecutive frames show different epochs, as while
    /// learning.
    #[arg(long, value_name = "N", requires = "render", value_parser = clap::value_parser!(u64).range(1..=100_000))]
    pub frames: Option<u64>,
    /// Seconds to measure each case for.
    #[arg(long, default_value_t = 2.0, value_parser = parse_seconds)]
    pub seconds: f64,
    /// Run each case for exactly N epochs instead (after the same warm-up): the same work every
    /// time, for counting instructions with `valgrind --tool=callgrind`.
    #[arg(long, value_name = "N", conflicts_with = "seconds", value_parser = clap::value_parser!(u64).range(1..=10_000_000))]
    pub epochs: Option<u64>,
    /// Only the cases whose name contains TEXT (e.g. `m=50`, `humanoid15 gradient`).
    #[arg(long, value_name = "TEXT")]
    pub case: Option<String>,
    /// Instead, learn planar m = 10 and 50, the humanoid and the UR5, then time inverse
    /// kinematics on one thread: the learned g(x*), damped least squares from home, the two
    /// together, and (with the `ik-baseline` feature) the `k` crate's Jacobian solver.
    #[arg(long, conflicts_with_all = ["render", "epochs", "case", "seconds"])]
    pub ik: bool,
    /// Instead, time online goal babbling with the local linear map on planar m = 20 and
    /// m = 5 (three runs of 50 000 samples from scratch each), and beside it, if `python3`
    /// with numpy is found, the same loop in plain numpy.
    #[arg(long, conflicts_with_all = ["render", "epochs", "case", "seconds", "ik"])]
    pub online: bool,
    /// With `--online`: the samples the numpy peer learns from per setup.
    #[arg(long, value_name = "N", requires = "online", default_value_t = 50_000, value_parser = clap::value_parser!(u64).range(100..=10_000_000))]
    pub peer_samples: u64,
    /// With `--ik`: learn every setup for N epochs instead of its own (20 000 or 50 000).
    #[arg(long, value_name = "N", requires = "ik", value_parser = clap::value_parser!(u64).range(1..=10_000_000))]
    pub ik_epochs: Option<u64>,
}

fn parse_seconds(s: &str) -> Result<f64, String> {
    match s.parse::<f64>() {
        Ok(v) if v.is_finite() && v > 0.0 && v <= 600.0 => Ok(v),
        _ => Err(format!(
            "expected a number of seconds in (0, 600], got `{s}`"
        )),
    }
}

pub fn main(args: BenchArgs) -> anyhow::Result<()> {
    if args.ik {
        return super::bench_ik::main(args.ik_epochs, args.json);
    }
    if args.online {
        return super::bench_online::main(args.peer_samples, args.json);
    }
    let (width, height) = super::render::parse_size(&args.size)?;
    if let Some(frames) = args.frames {
        let counted = draw_frames(frames, (width, height), args.case.as_deref())?;
        return stdout::line(format_args!(
            "drew {frames} frames of {counted} case(s) at {width}x{height}"
        ));
    }
    let cases = cases_matching(args.case.as_deref());
    if cases.is_empty() {
        let names: Vec<&str> = CASES.iter().map(|c| c.name).collect();
        return Err(UsageError(format!(
            "--case `{}` names no case; the cases are: {}",
            args.case.as_deref().unwrap_or(""),
            names.join(", ")
        ))
        .into());
    }
    let budget = match args.epochs {
        Some(n) => Budget::Epochs(n),
        None => Budget::Time(Duration::from_secs_f64(args.seconds)),
    };
    let mut results = Vec::new();
    let lanes = Avx512::lanes_here();
    if !args.json {
        match args.epochs {
            Some(n) => stdout::print(&format!("single thread, {n} epochs per case"))?,
            None => stdout::print(&format!("single thread, {:.1} s per case", args.seconds))?,
        }
        stdout::line(format_args!(
            ", sines and cross terms {lanes} lanes at a time"
        ))?;
        stdout::line(format_args!(
            "{:<30} {:>12} {:>14} {:>10}",
            "case", "epochs/s", "samples/s", "samples/ep"
        ))?;
    }
    for case in cases {
        let r = measure(case, budget)?;
        if !args.json {
            stdout::line(format_args!(
                "{:<30} {:>12.0} {:>14.0} {:>10}",
                r.case, r.epochs_per_sec, r.samples_per_sec, r.samples_per_epoch
            ))?;
        }
        results.push(r);
    }
    let frames = if args.render {
        Some(measure_frames(
            Duration::from_secs_f64(args.seconds),
            (width, height),
        )?)
    } else {
        None
    };
    if args.json {
        let json = serde_json::json!({ "learner": results, "frames": frames, "lanes": lanes });
        stdout::line(format_args!("{}", serde_json::to_string_pretty(&json)?))?;
    } else {
        for f in frames.iter().flatten() {
            stdout::line(format_args!(
                "frame {}x{} ({}) on {}: render + readback mean {:.1} ms, p95 {:.1} ms over {} \
                 frames",
                f.width, f.height, f.case, f.adapter, f.mean_ms, f.p95_ms, f.frames
            ))?;
        }
    }
    Ok(())
}

#[derive(serde::Serialize)]
pub struct FrameBench {
    /// What the frame shows.
    pub case: &'static str,
    pub adapter: String,
    pub width: u32,
    pub height: u32,
    pub frames: usize,
    pub mean_ms: f64,
    pub p95_ms: f64,
}

/// The frames timed: the 2-DOF height task after 150 epochs (all views, 500+ samples drawn),
/// and the humanoid in 3-D after 300 epochs (12 300 samples, X* and f(g(X*)), the robot and
/// its ghosts). Each is drawn from two snapshots an epoch apart in turn, so that no frame
/// repeats the one before.
const FRAME_CASES: [(&str, &str, u64); 2] = [
    ("height m=2, 2-D", "fig7-height", 150),
    ("humanoid15, 3-D", "fig10-humanoid", 300),
];

/// Two snapshots of a frame case, an epoch apart, so that frames drawn from them in turn
/// differ as while learning.
fn frame_case_snapshots(
    preset: &str,
    epochs: u64,
) -> anyhow::Result<[babble::engine::Snapshot; 2]> {
    use babble::experiment::ConfigSource;
    use babble::experiment::record::RecordedTrial;
    let config = ConfigSource::preset(preset, &[]).load()?;
    let mut trial = RecordedTrial::new(&config, 0);
    trial.advance_to(epochs);
    trial.record_now();
    let first = trial.snapshot();
    trial.advance_to(epochs + 1);
    trial.record_now();
    Ok([first, trial.snapshot()])
}

/// Draws `frames` frames of each frame case whose name contains `case` (all without), after a
/// warm-up; the number of cases drawn.
fn draw_frames(
    frames: u64,
    (width, height): (u32, u32),
    case: Option<&str>,
) -> anyhow::Result<usize> {
    use babble::render::{AdapterChoice, FrameOptions, FrameRenderer, Gpu, View};
    let chosen: Vec<_> = FRAME_CASES
        .iter()
        .filter(|(name, ..)| case.is_none_or(|c| name.contains(c)))
        .collect();
    if chosen.is_empty() {
        let names: Vec<&str> = FRAME_CASES.iter().map(|c| c.0).collect();
        return Err(UsageError(format!(
            "--case `{}` names no render case; they are: {}",
            case.unwrap_or(""),
            names.join(", ")
        ))
        .into());
    }
    let mut renderer = FrameRenderer::new(Gpu::headless(AdapterChoice::Auto)?, width, height);
    let options = FrameOptions::default();
    for (_, preset, epochs) in &chosen {
        let snaps = frame_case_snapshots(preset, *epochs)?;
        for k in 0..3 + frames {
            renderer.render(&snaps[(k % 2) as usize], &options, View::Frame)?;
        }
    }
    Ok(chosen.len())
}

fn measure_frames(
    budget: Duration,
    (width, height): (u32, u32),
) -> anyhow::Result<Vec<FrameBench>> {
    use babble::render::{AdapterChoice, FrameOptions, FrameRenderer, Gpu, View};
    let mut renderer = FrameRenderer::new(Gpu::headless(AdapterChoice::Auto)?, width, height);
    let options = FrameOptions::default();
    let mut results = Vec::new();
    for (case, preset, epochs) in FRAME_CASES {
        let snaps = frame_case_snapshots(preset, epochs)?;
        for snap in snaps.iter().cycle().take(3) {
            renderer.render(snap, &options, View::Frame)?;
        }
        let mut times_ms = Vec::new();
        let start = std::time::Instant::now();
        while start.elapsed() < budget || times_ms.len() < 10 {
            let t = std::time::Instant::now();
            renderer.render(&snaps[times_ms.len() % 2], &options, View::Frame)?;
            times_ms.push(t.elapsed().as_secs_f64() * 1e3);
        }
        let mean_ms = times_ms.iter().sum::<f64>() / times_ms.len() as f64;
        times_ms.sort_by(f64::total_cmp);
        let p95_ms = times_ms[(times_ms.len() * 95 / 100).min(times_ms.len() - 1)];
        results.push(FrameBench {
            case,
            adapter: renderer.gpu().describe(),
            width,
            height,
            frames: times_ms.len(),
            mean_ms,
            p95_ms,
        });
    }
    Ok(results)
}
