//! The joint-space field shader, drawn on whatever adapter this machine has (CI: lavapipe), read
//! back and checked against f(q) computed on the CPU.

mod drivers;

use babble::render::colormap::viridis;
use babble::render::field::{FieldPipeline, FieldView};
use babble::render::target::Offscreen;
use babble::render::{AdapterChoice, Gpu};

fn render_field(size: u32, view: &FieldView) -> image::RgbaImage {
    render_first_of(size, view, None)
}

/// Draws `view`; with `also`, a second field is prepared in the same frame after it, as a
/// second view on the screen would be.
fn render_first_of(size: u32, view: &FieldView, also: Option<&FieldView>) -> image::RgbaImage {
    let gpu = Gpu::headless(AdapterChoice::Auto).unwrap_or_else(|e| panic!("{e}"));
    let target = Offscreen::new(&gpu.device, size, size);
    let mut field = FieldPipeline::new(&gpu.device, babble::render::target::TARGET_FORMAT);
    let slot = field.prepare(&gpu.device, &gpu.queue, view);
    if let Some(other) = also {
        field.prepare(&gpu.device, &gpu.queue, other);
    }
    let mut encoder = gpu.device.create_command_encoder(&Default::default());
    {
        let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
            label: Some("field test"),
            color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                view: &target.view,
                depth_slice: None,
                resolve_target: None,
                ops: wgpu::Operations {
                    load: wgpu::LoadOp::Clear(wgpu::Color::BLACK),
                    store: wgpu::StoreOp::Store,
                },
            })],
            ..Default::default()
        });
        field.paint(&mut pass, slot);
    }
    target.copy_out(&mut encoder);
    gpu.queue.submit([encoder.finish()]);
    let image = target.read(&gpu.device).expect("readback");
    if let Ok(dir) = std::env::var("BABBLE_TEST_DUMP") {
        let name = format!("{dir}/field-{size}-{}.png", view.contour_width_px);
        image.save(name).expect("dump");
    }
    image
}

#[test]
fn two_fields_in_one_frame_keep_their_own_parameters() {
    if drivers::no_adapter() {
        return;
    }
    let short = FieldView::paper([0.5, 0.5]);
    let long = FieldView::paper([0.9, 0.4]);
    let alone = render_field(64, &short);
    assert_eq!(render_first_of(64, &short, Some(&long)), alone);
    assert_ne!(render_field(64, &long), alone, "the two fields differ");
}

#[test]
fn field_pixels_are_viridis_of_the_height() {
    if drivers::no_adapter() {
        return;
    }
    let size = 128;
    // No contours, so every pixel is the colour map alone.
    let view = FieldView {
        contour_width_px: 0.0,
        ..FieldView::paper([0.5, 0.5])
    };
    let image = render_field(size, &view);
    let pi = std::f64::consts::PI;
    let mut worst: f64 = 0.0;
    for (px, py) in [(5, 5), (64, 64), (100, 20), (20, 110), (127, 0), (77, 33)] {
        // Pixel centres; image rows go top to bottom, q2 bottom to top.
        let q1 = -pi + 2.0 * pi * (px as f64 + 0.5) / size as f64;
        let q2 = pi - 2.0 * pi * (py as f64 + 0.5) / size as f64;
        let height = 0.5 * q1.sin() + 0.5 * (q1 + q2).sin();
        let expected = viridis(0.5 + 0.5 * height);
        let got = image.get_pixel(px, py).0;
        for c in 0..3 {
            worst = worst.max((got[c] as f64 - 255.0 * expected[c]).abs());
        }
        assert_eq!(got[3], 255);
    }
    assert!(worst <= 3.0, "largest channel error {worst}");
}

#[test]
fn contours_are_drawn_where_the_height_crosses_a_level() {
    if drivers::no_adapter() {
        return;
    }
    let size = 256;
    let plain = render_field(
        size,
        &FieldView {
            contour_width_px: 0.0,
            ..FieldView::paper([0.5, 0.5])
        },
    );
    let lined = render_field(size, &FieldView::paper([0.5, 0.5]));
    let changed = plain
        .pixels()
        .zip(lined.pixels())
        .filter(|(a, b)| a != b)
        .count();
    let share = changed as f64 / (size * size) as f64;
    // 19 contour levels at 10 cm across a 2 m range, each about 1.5 px wide.
    assert!(share > 0.03 && share < 0.5, "contour pixels: {share}");
}
