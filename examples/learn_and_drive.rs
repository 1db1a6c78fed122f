//! Learn a planar arm's position task (Fig. 8's 3-joint arm, with the exact least-squares
//! solver, which gets there in a few hundred epochs), save what it learned as a model file
//! (docs/model-format.md), load it again and drive the arm with it along a straight line of
//! targets across X*: per step the joint values g(x*), the point the arm reaches and the error,
//! and at the end the largest jump of a joint between neighbouring steps. An inverse learned by
//! goal babbling is smooth, so small steps along the line give small joint steps.
//!
//! ```sh
//! cargo run --release --example learn_and_drive [-- EPOCHS [MODEL.json]]
//! ```
//!
//! EPOCHS defaults to 2000 (a second or two); the model is saved to MODEL.json if given, else
//! into a temporary directory. Only the library is needed: no default features.

use std::error::Error;
use std::io::Write;
use std::path::Path;

use babble::engine::Learner;
use babble::experiment::ConfigSource;
use babble::ik::IkModel;

/// What the drive along the line came to.
#[derive(Debug)]
struct Drive {
    /// Whether the model loaded from the file is the learner's, coefficient for coefficient.
    read_back_exactly: bool,
    largest_error_m: f64,
    largest_jump_rad: f64,
}

fn main() -> Result<(), Box<dyn Error>> {
    let mut args = std::env::args().skip(1);
    let epochs: u64 = match args.next() {
        Some(text) => text.parse().map_err(|e| format!("EPOCHS {text:?}: {e}"))?,
        None => 2000,
    };
    let temporary = tempfile::tempdir()?;
    let model_path = match args.next() {
        Some(path) => path.into(),
        None => temporary.path().join("planar-position.json"),
    };
    let drive = learn_and_drive(epochs, &model_path, 21, &mut std::io::stdout().lock())?;
    if !drive.read_back_exactly {
        return Err("the model read back from its file is not the one learned".into());
    }
    println!(
        "largest error {:.2} mm; largest joint jump between neighbouring steps {:.4} rad",
        drive.largest_error_m * 1e3,
        drive.largest_jump_rad
    );
    Ok(())
}

/// Learns for `epochs`, saves the model at `model_path`, loads it and drives the arm through
/// `steps` targets on the diagonal of X*'s box, one line per step into `out`.
fn learn_and_drive(
    epochs: u64,
    model_path: &Path,
    steps: usize,
    out: &mut impl Write,
) -> Result<Drive, Box<dyn Error>> {
    let config = ConfigSource::preset("fig8-position", &["solver=\"least-squares\""]).load()?;
    let mut learner = Learner::new(config.learner_params(), config.seed, 0);
    learner.run(epochs);
    IkModel::from_learned(&config, learner.model(), 0, learner.epoch())?.save(model_path)?;
    writeln!(
        out,
        "learned {epochs} epochs (mean error {:.2} mm on X*), saved {}",
        learner.error().mean_m * 1e3,
        model_path.display()
    )?;

    let model = IkModel::load(model_path)?;
    let read_back_exactly = model.learned() == learner.model();
    writeln!(
        out,
        "loaded it again: the learner's model bit for bit: {read_back_exactly}"
    )?;
    let names = model.joint_names().join(" ");
    let (start, end): (Vec<f64>, Vec<f64>) = model.region().into_iter().unzip();
    writeln!(
        out,
        "step  target (m)   {names} (rad)   reached (m)   error (mm)"
    )?;
    let (mut q, mut previous) = (vec![0.0; model.joints()], None::<Vec<f64>>);
    let mut reached = vec![0.0; model.inputs()];
    let mut drive = Drive {
        read_back_exactly,
        largest_error_m: 0.0,
        largest_jump_rad: 0.0,
    };
    for step in 0..steps {
        let t = step as f64 / (steps.max(2) - 1) as f64;
        let target: Vec<f64> = start
            .iter()
            .zip(&end)
            .map(|(a, b)| a + t * (b - a))
            .collect();
        model.solve(&target, &mut q);
        model.reached(&q, &mut reached);
        let error_m = distance(&reached, &target);
        drive.largest_error_m = drive.largest_error_m.max(error_m);
        if let Some(previous) = &previous {
            let jump = largest_change(previous, &q);
            drive.largest_jump_rad = drive.largest_jump_rad.max(jump);
        }
        writeln!(
            out,
            "{step:>4}  {}   {}   {}   {:.3}",
            fixed(&target),
            fixed(&q),
            fixed(&reached),
            error_m * 1e3
        )?;
        previous = Some(q.clone());
    }
    Ok(drive)
}

fn distance(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y) * (x - y))
        .sum::<f64>()
        .sqrt()
}

/// The largest change of one coordinate from `a` to `b`.
fn largest_change(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
}

fn fixed(values: &[f64]) -> String {
    values
        .iter()
        .map(|v| format!("{v:>7.4}"))
        .collect::<Vec<_>>()
        .join(" ")
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A short drive: the model read back is the learner's and drives the arm along the line,
    /// smoothly.
    #[test]
    fn a_short_drive_follows_the_line() {
        let dir = tempfile::tempdir().expect("tempdir");
        let mut text = Vec::new();
        let drive = learn_and_drive(500, &dir.path().join("m.json"), 9, &mut text).expect("drives");
        let text = String::from_utf8(text).expect("UTF-8");
        assert_eq!(text.lines().count(), 3 + 9, "{text}");
        assert!(drive.read_back_exactly, "{text}");
        // After 500 epochs the corners of X* are still a few centimetres off, and neighbouring
        // targets 11 cm apart move a joint by about a quarter of a radian.
        assert!(drive.largest_error_m < 0.06, "{drive:?}\n{text}");
        assert!(drive.largest_jump_rad < 0.4, "{drive:?}\n{text}");
    }
}
