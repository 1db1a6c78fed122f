//! A 3-D view keeps its picture while its scene, camera and size stay as they were, and draws
//! it again as soon as any of them changes.

mod drivers;

use babble::experiment::ConfigSource;
use babble::experiment::record::RecordedTrial;
use babble::render::scene3d::{CameraAngle, CameraChoice};
use babble::render::{AdapterChoice, FrameOptions, FrameRenderer, Gpu, View};

fn humanoid_after(trial: &mut RecordedTrial, epochs: u64) -> babble::engine::Snapshot {
    trial.advance_to(epochs);
    trial.record_now();
    trial.snapshot()
}

#[test]
fn unchanged_views_are_kept_and_changed_ones_redrawn() {
    if drivers::no_adapter() {
        return;
    }
    let config = ConfigSource::preset("fig10-humanoid", &[])
        .load()
        .expect("config");
    let mut trial = RecordedTrial::new(&config, 0);
    let early = humanoid_after(&mut trial, 20);
    let later = humanoid_after(&mut trial, 21);
    let gpu = Gpu::headless(AdapterChoice::Auto).unwrap_or_else(|e| panic!("{e}"));
    let mut renderer = FrameRenderer::new(gpu, 480, 360);
    let oblique = FrameOptions::default();
    let front = FrameOptions {
        camera: CameraChoice::Framed(CameraAngle::FRONT),
        ..Default::default()
    };
    let mut draw = |snap, opts: &FrameOptions| {
        let image = renderer
            .render(snap, opts, View::Workspace)
            .expect("render");
        (image, renderer.scene_pictures_drawn())
    };

    let (first, drawn) = draw(&early, &oblique);
    assert_eq!(drawn, 1, "the first frame draws its picture");
    let (again, drawn) = draw(&early, &oblique);
    assert_eq!(drawn, 1, "the same scene and camera keep the picture");
    assert!(first == again, "a kept picture shows what was drawn");

    let (turned, drawn) = draw(&early, &front);
    assert_eq!(drawn, 2, "a new camera draws again");
    assert!(
        turned != first,
        "the front view differs from the oblique one"
    );

    let (learned, drawn) = draw(&later, &front);
    assert_eq!(drawn, 3, "a new epoch draws again");
    assert!(
        learned != turned,
        "an epoch later, the samples and the robot differ"
    );

    let (back, drawn) = draw(&early, &oblique);
    assert_eq!(drawn, 4);
    assert!(
        back == first,
        "drawing the first frame again gives the same picture"
    );
}
