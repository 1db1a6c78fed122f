//! `babble render`: one trial drawn to PNG frames with no display.

use clap::Args;

use babble::experiment::output::write_atomic;
use babble::experiment::output_dir::OutputKind;
use babble::experiment::record::RecordedTrial;
use babble::render::encoder::{PngWriter, encode_png};
use babble::render::scene3d::camera::CAMERA_HELP;
use babble::render::scene3d::{CameraAngle, CameraChoice};
use babble::render::{AdapterChoice, FrameOptions, FrameRenderer, Gpu, View};

use super::{OutArgs, SourceArgs, UsageError};

#[derive(Args)]
pub struct RenderArgs {
    #[command(flatten)]
    pub source: SourceArgs,
    /// Override a config key (repeatable), as for `babble run`.
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub set: Vec<String>,
    /// Epochs to run.
    #[arg(long)]
    pub epochs: String,
    /// Write a frame every K epochs (default: only epoch 0 and the last).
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
    /// auto (a GPU, else Vulkan lavapipe, else GL llvmpipe), vulkan or gl.
    #[arg(long, default_value = "auto")]
    pub adapter: String,
    #[command(flatten)]
    pub output: OutArgs,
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
    let config = args.source.with_overrides(&overrides).load()?;
    let (width, height) = parse_size(&args.size)?;
    let every = match args.every {
        Some(0) => return Err(UsageError("--every must be at least 1".into()).into()),
        Some(k) => k,
        None => config.epochs,
    };
    let adapter: AdapterChoice = args
        .adapter
        .parse()
        .map_err(|e| UsageError(format!("--adapter: {e}")))?;
    let mut options = FrameOptions::default();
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
    let out = args.output.claim(OutputKind::Render)?;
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
    let mut renderer = FrameRenderer::new(gpu, width, height);
    let writer = PngWriter::new(2, 4);
    let mut trial = RecordedTrial::new(&config, 0);
    let mut frames = 0;
    let mut next = 0;
    let last_image = loop {
        trial.advance_to(next);
        trial.record_now();
        // A diverged learner stops early: its last frame is named by the epoch it reached.
        let diverged = trial.learner().diverged_at().is_some();
        let epoch = trial.epoch();
        let image = renderer.render(&trial.snapshot(), &options, View::Frame)?;
        let last = epoch >= config.epochs || diverged;
        let kept = last.then(|| image.clone());
        writer
            .write(out.path().join(format!("frame_{epoch:06}.png")), image)
            .map_err(anyhow::Error::msg)?;
        frames += 1;
        if let Some(image) = kept {
            break image;
        }
        next = (epoch + every).min(config.epochs);
    };
    writer.finish().map_err(anyhow::Error::msg)?;
    // Written once every frame is: a directory holding final.png is a finished render.
    let final_png = encode_png(&last_image)?;
    write_atomic(&out.path().join("final.png"), &final_png)?;
    let snap = trial.snapshot();
    if let Some(at) = trial.learner().diverged_at() {
        anyhow::bail!(
            "the learner diverged at epoch {at} (its model became non-finite), before epoch {}; \
             {frames} frames up to epoch {} are in {}",
            config.epochs,
            snap.epoch,
            out.path().display()
        );
    }
    println!(
        "{frames} frames of {width}x{height} on {} in {}; epoch {}, error {:.2} cm",
        renderer.gpu().describe(),
        out.path().display(),
        snap.epoch,
        100.0 * snap.error.mean_m
    );
    Ok(())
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
        let readme = include_str!("../../README.md").replace('\n', " ");
        let stated = format!("each side from {min} to {max} pixels");
        assert!(readme.contains(&stated), "README should say `{stated}`");
    }
}
