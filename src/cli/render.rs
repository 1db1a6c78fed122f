//! `babble render`: one trial drawn to PNG frames with no display.

use std::path::PathBuf;

use clap::{Args, ValueEnum};
use image::codecs::gif::{GifEncoder, Repeat};
use image::{Delay, Frame};

use babble::app::history::History;
use babble::experiment::learning::Learning;
use babble::experiment::output::{PendingFile, check_writable_target, write_atomic};
use babble::experiment::output_dir::OutputDir;
use babble::experiment::output_files::OutputKind;
use babble::experiment::stepped_trial::SteppedTrial;
use babble::render::encoder::{PngWriter, encode_png};
use babble::render::scene3d::camera::CAMERA_HELP;
use babble::render::scene3d::{CameraAngle, CameraChoice};
use babble::render::{AdapterChoice, FrameOptions, FrameRenderer, Gpu, View};

use babble::render::views::default_target;
use babble::render::views::reach_marks::ReachRequest;

use super::args::{OutArgs, SourceArgs, UsageError};
use super::reach_arg::parse_reach;
use super::stdout;

#[derive(Args)]
pub struct RenderArgs {
    #[command(flatten)]
    pub source: SourceArgs,
    /// Override a config key (repeatable), as for `babble run`.
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub set: Vec<String>,
    /// Epochs to run (with `learning = "online"`: samples).
    #[arg(long)]
    pub epochs: String,
    /// Write a frame every K epochs, or K samples online (default: only epoch 0 and the
    /// last; online, the samples the window's history keeps: each up to 10, then 20 a
    /// decade, so the first movement is seen sample by sample and the map as it grows).
    #[arg(long, value_name = "K")]
    pub every: Option<u64>,
    #[arg(long, default_value = "1280x720", value_name = "WxH", help = size_help())]
    pub size: String,
    /// Seed (same as `--set seed=S`).
    #[arg(long)]
    pub seed: Option<String>,
    /// How a 3-D robot's workspace is looked at (default: oblique, framing the robot and X*).
    #[arg(long, value_name = "AZ,EL,DIST", help = camera_help(), allow_hyphen_values = true)]
    pub camera: Option<String>,
    /// Each view says what its marks mean, and the field gets a colour bar (as in the window).
    #[arg(long)]
    pub legend: bool,
    /// Each frame reaches for this target x* (metres, one number per observed coordinate, as
    /// the window's Reach mode): the posture g(x*), where it arrived and the error in mm.
    #[arg(long, value_name = "X,Y[,Z]", allow_hyphen_values = true)]
    pub reach: Option<String>,
    /// With --reach: also the posture damped least squares reach from g(x*), and its error.
    #[arg(long, requires = "reach")]
    pub refine: bool,
    /// What each frame shows: every view, or one under the header as the window's keys 1, 2
    /// and 3 show it (for slides).
    #[arg(long, value_enum, default_value_t = ShownView::Frame)]
    pub view: ShownView,
    /// Also write the frames as one looping animated GIF. Without --every its frames are the
    /// epochs the window's history keeps (each up to 10, then 20 a decade), so every stage
    /// gets its share. An existing file is replaced only with --force.
    #[arg(long, value_name = "OUT.gif")]
    pub gif: Option<PathBuf>,
    #[arg(long, default_value_t = 10, value_name = "N", help = fps_help())]
    pub fps: u32,
    /// auto (a GPU, else Vulkan lavapipe, else GL llvmpipe), vulkan or gl.
    #[arg(long, default_value = "auto")]
    pub adapter: String,
    #[command(flatten)]
    pub output: OutArgs,
}

/// What `--view` names.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum ShownView {
    Frame,
    Workspace,
    JointSpace,
    LearningCurve,
}

impl ShownView {
    /// The view maximised under the header, or None for all of them.
    fn maximised(self) -> Option<View> {
        match self {
            ShownView::Frame => None,
            ShownView::Workspace => Some(View::Workspace),
            ShownView::JointSpace => Some(View::JointSpace),
            ShownView::LearningCurve => Some(View::LearningCurve),
        }
    }
}

/// The GIF's frame rates: a GIF's delays are whole hundredths of a second.
pub const MIN_FPS: u32 = 1;
/// The most frames one render writes.
pub const MAX_FRAMES: usize = 1_000_000;

pub const MAX_FPS: u32 = 50;

fn fps_help() -> String {
    format!("Frames per second of the --gif animation, from {MIN_FPS} to {MAX_FPS}")
}

/// The smallest and largest side of a frame, pixels.
pub const MIN_SIDE_PX: u32 = 16;
pub const MAX_SIDE_PX: u32 = 8192;

fn camera_help() -> String {
    format!(
        "How a 3-D robot's workspace is looked at: {CAMERA_HELP}; azimuth 0 looks back along -x, \
         -90 along +y (default: oblique, framing the robot and X*)"
    )
}

fn size_help() -> String {
    format!("Frame size in pixels, each side from {MIN_SIDE_PX} to {MAX_SIDE_PX}")
}

/// "WxH" with both sides from `MIN_SIDE_PX` to `MAX_SIDE_PX`.
pub fn parse_size(text: &str) -> Result<(u32, u32), UsageError> {
    let bad = || {
        UsageError(format!(
            "--size `{text}`: expected WxH with each side from {MIN_SIDE_PX} to {MAX_SIDE_PX}, \
             e.g. 1280x720"
        ))
    };
    let (w, h) = text.split_once(['x', 'X']).ok_or_else(bad)?;
    let (w, h): (u32, u32) = (
        w.trim().parse().map_err(|_| bad())?,
        h.trim().parse().map_err(|_| bad())?,
    );
    let sides = MIN_SIDE_PX..=MAX_SIDE_PX;
    if !sides.contains(&w) || !sides.contains(&h) {
        return Err(bad());
    }
    Ok((w, h))
}

pub fn main(args: RenderArgs) -> anyhow::Result<()> {
    let overrides = super::run::overrides(
        &args.set,
        &[("epochs", &Some(args.epochs.clone())), ("seed", &args.seed)],
    );
    let (mut config, _) = args.source.load(&overrides)?;
    if config.learning == Learning::Online {
        // --epochs is the trial's length in its own steps: samples.
        let overrides = super::run::overrides(
            &args.set,
            &[
                ("samples", &Some(args.epochs.clone())),
                ("seed", &args.seed),
            ],
        );
        config = args.source.load(&overrides)?.0;
    }
    let length = config.trial_length();
    let online = config.learning == Learning::Online;
    let (width, height) = parse_size(&args.size)?;
    let every = match args.every {
        Some(0) => return Err(UsageError("--every must be at least 1".into()).into()),
        Some(k) => Some(k),
        None => None,
    };
    if !(MIN_FPS..=MAX_FPS).contains(&args.fps) {
        return Err(UsageError(format!(
            "--fps {}: a GIF's frame rate is from {MIN_FPS} to {MAX_FPS} frames per second",
            args.fps
        ))
        .into());
    }
    if let Some(gif) = &args.gif {
        check_gif_path(gif, &args.output.out)?;
    }
    let adapter: AdapterChoice = args
        .adapter
        .parse()
        .map_err(|e| UsageError(format!("--adapter: {e}")))?;
    let log_spaced = (args.gif.is_some() || online) && every.is_none();
    // Without --every: epoch 0 and the last, or for a GIF or online learning the history's
    // log-spaced steps.
    let next_after = |epoch: u64| -> u64 {
        match every {
            Some(k) => epoch + k,
            None if log_spaced => (epoch + 1..length)
                .find(|e| History::keeps(*e))
                .unwrap_or(length),
            None => length,
        }
        .min(length)
    };
    let mut options = FrameOptions {
        show_legend: args.legend,
        ..FrameOptions::default()
    };
    if let Some(text) = &args.camera {
        let angle: CameraAngle = text
            .parse()
            .map_err(|e| UsageError(format!("--camera {e}")))?;
        if config.robot().is_planar() {
            return Err(UsageError(
                "--camera: the planar arm is drawn in 2-D; --camera is for 3-D robots (robot = ...)"
                    .into(),
            )
            .into());
        }
        options.camera = CameraChoice::Framed(angle);
    }
    if let Some(text) = &args.reach {
        let observation = config.observation()?;
        let example = default_target(&config.learner_params().targets);
        options.reach = Some(ReachRequest {
            target: parse_reach(text, observation, &example)?,
            refine: args.refine,
        });
    }
    // A GIF written into the output directory is one of the render's files.
    let gif_here = args
        .gif
        .as_deref()
        .and_then(|gif| gif_in(gif, &args.output.out));
    let frames = frame_epochs(length, &next_after).count();
    if frames > MAX_FRAMES {
        return Err(UsageError(format!(
            "--every: {length} {} make more than {MAX_FRAMES} frames, the most a render \
             writes; raise --every or lower --epochs",
            config.length_unit()
        ))
        .into());
    }
    let out = OutputDir::claim(
        &args.output.out,
        OutputKind::Render,
        gif_here.as_slice(),
        args.output.force,
    )?;
    if let Some(gif) = &args.gif {
        let earlier = gif_here
            .as_deref()
            .is_some_and(|name| out.is_earlier_output(name));
        if gif.exists() && !args.output.force && !earlier {
            return Err(UsageError(format!(
                "--gif {}: the file exists; --force replaces it",
                gif.display()
            ))
            .into());
        }
    }
    let gpu = Gpu::headless(adapter)?;
    let max_side = gpu.device.limits().max_texture_dimension_2d;
    if width > max_side || height > max_side {
        return Err(UsageError(format!(
            "--size {width}x{height}: this adapter draws at most {max_side} pixels a side"
        ))
        .into());
    }
    // Frames are written as they are drawn: an earlier render's go first, so none survives.
    out.remove_earlier_output()?;
    let mut planned = vec!["final.png".to_string()];
    planned.extend(gif_here.iter().cloned());
    planned.extend(frame_epochs(length, &next_after).map(frame_name));
    out.expect(&planned)?;
    let mut renderer = FrameRenderer::new(gpu, width, height);
    let writer = PngWriter::new(2, 4);
    // Written frame by frame to a temporary file, renamed into place only once complete.
    let mut gif_file = args.gif.as_deref().map(PendingFile::create).transpose()?;
    let mut gif = gif_file.as_mut().map(|file| {
        let mut encoder = GifEncoder::new_with_speed(file.writer(), GIF_QUANTISER_SPEED);
        encoder.set_repeat(Repeat::Infinite).map(|()| encoder)
    });
    if let Some(Err(e)) = &gif {
        anyhow::bail!("cannot write the GIF: {e}");
    }
    let delay = Delay::from_numer_denom_ms(1000, args.fps);
    let maximised = args.view.maximised();
    let mut trial = SteppedTrial::new(&config, 0);
    let mut frames = 0;
    let mut next = 0;
    let last_image = loop {
        trial.advance_to(next);
        trial.record_now();
        // A diverged learner stops early: its last frame is named by the step it reached.
        let diverged = trial.diverged_at().is_some();
        let epoch = trial.steps();
        let image = renderer.render_arranged(&trial.snapshot(), &options, maximised)?;
        if let Some(Ok(encoder)) = gif.as_mut() {
            encoder
                .encode_frame(Frame::from_parts(image.clone(), 0, 0, delay))
                .map_err(|e| anyhow::anyhow!("cannot write the GIF: {e}"))?;
        }
        let last = epoch >= length || diverged;
        let kept = last.then(|| image.clone());
        writer
            .write(out.path().join(frame_name(epoch)), image)
            .map_err(anyhow::Error::msg)?;
        frames += 1;
        if let Some(image) = kept {
            break image;
        }
        next = next_after(epoch);
    };
    writer.finish().map_err(anyhow::Error::msg)?;
    drop(gif);
    if let Some(file) = gif_file {
        file.commit()?;
    }
    // Written once every frame is: a directory holding final.png is a finished render.
    let final_png = encode_png(&last_image)?;
    write_atomic(&out.path().join("final.png"), &final_png)?;
    out.settle()?;
    let snap = trial.snapshot();
    let step = match online {
        true => "sample",
        false => "epoch",
    };
    if let Some(at) = trial.diverged_at() {
        anyhow::bail!(
            "the learner diverged at {step} {at} (its model became non-finite), before {step} \
             {length}; {frames} frames up to {step} {} are in {}",
            snap.epoch,
            out.path().display()
        );
    }
    stdout::line(format_args!(
        "{frames} frames of {width}x{height} on {} in {}; {step} {}, error {:.2} cm",
        renderer.gpu().describe(),
        out.path().display(),
        snap.epoch,
        100.0 * snap.error.mean_m
    ))?;
    if let Some(path) = &args.gif {
        stdout::line(format_args!(
            "the same {frames} frames at {} frames/s in {}",
            args.fps,
            path.display()
        ))?;
    }
    Ok(())
}

/// NeuQuant's speed for each frame's 256 colours: 10 is its fast end, good for plots.
const GIF_QUANTISER_SPEED: i32 = 10;

/// Refuses, before any work, a GIF path babble would not write: not ending in .gif, in a
/// directory that does not exist, an existing file without --force, or anything but a file.
fn check_gif_path(path: &std::path::Path, out: &std::path::Path) -> Result<(), UsageError> {
    let shown = path.display();
    if path.extension().and_then(|e| e.to_str()) != Some("gif") {
        return Err(UsageError(format!(
            "--gif {shown}: the file name must end in .gif"
        )));
    }
    let dir = path
        .parent()
        .filter(|p| !p.as_os_str().is_empty())
        .unwrap_or(std::path::Path::new("."));
    // The output directory is made if need be.
    if !dir.is_dir() && gif_in(path, out).is_none() {
        return Err(UsageError(format!(
            "--gif {shown}: its directory {} does not exist",
            dir.display()
        )));
    }
    if let Err(e) = check_writable_target(path) {
        return Err(UsageError(format!("--gif: {e}")));
    }
    Ok(())
}

/// The epochs a render draws a frame at: 0, then `next_after` each until `epochs`. Stops
/// counting past [`MAX_FRAMES`].
fn frame_epochs(epochs: u64, next_after: &impl Fn(u64) -> u64) -> impl Iterator<Item = u64> {
    let mut next = Some(0);
    std::iter::from_fn(move || {
        let epoch = next?;
        next = (epoch < epochs).then(|| next_after(epoch));
        Some(epoch)
    })
    .take(MAX_FRAMES + 1)
}

/// A frame's file name: its epoch, six digits or more.
fn frame_name(epoch: u64) -> String {
    format!("frame_{epoch:06}.png")
}

/// The GIF's file name if it is to be written into the output directory `out`.
fn gif_in(gif: &std::path::Path, out: &std::path::Path) -> Option<String> {
    let dir = gif
        .parent()
        .filter(|p| !p.as_os_str().is_empty())
        .unwrap_or(std::path::Path::new("."));
    let same = match (dir.canonicalize(), out.canonicalize()) {
        (Ok(a), Ok(b)) => a == b,
        _ => dir == out,
    };
    same.then(|| gif.file_name().map(|n| n.to_string_lossy().into_owned()))
        .flatten()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sizes() {
        assert_eq!(parse_size("1280x720").ok().map(|_| ()), Some(()));
        assert!(parse_size("0x720").is_err());
        assert!(parse_size("100000x720").is_err());
        assert!(parse_size("wide").is_err());
        assert!(parse_size("12x").is_err());
    }

    #[test]
    fn size_limits_are_the_ones_help_states() {
        let (min, max) = (MIN_SIDE_PX, MAX_SIDE_PX);
        assert_eq!(parse_size(&format!("{min}x{max}")).ok(), Some((min, max)));
        for bad in [format!("{}x100", min - 1), format!("100x{}", max + 1)] {
            let e = parse_size(&bad)
                .expect_err("outside the limits")
                .to_string();
            assert!(e.contains(&format!("from {min} to {max}")), "{e}");
        }
        assert!(size_help().contains(&format!("from {min} to {max}")));
        let page = include_str!("../../docs/render.md").replace('\n', " ");
        let stated = format!("each side from {min} to {max} pixels");
        assert!(
            page.contains(&stated),
            "docs/render.md should say `{stated}`"
        );
    }
}
