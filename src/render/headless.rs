//! Frames without a window: egui lays the frame out, egui-wgpu draws it (our pipelines through
//! their callbacks) into an offscreen texture, and the pixels come back as an image.

use egui_wgpu::{Renderer, RendererOptions, ScreenDescriptor};
use image::RgbaImage;

use super::field::FieldPipeline;
use super::frame::{self, View};
use super::frame_options::FrameOptions;
use super::gpu::Gpu;
use super::primitives::PrimitiveResources;
use super::scene3d::Scene3dResources;
use super::target::{Offscreen, ReadbackError, TARGET_FORMAT};
use crate::engine::Snapshot;

pub struct FrameRenderer {
    gpu: Gpu,
    renderer: Renderer,
    ctx: egui::Context,
    target: Offscreen,
    frame: u64,
}

impl FrameRenderer {
    pub fn new(gpu: Gpu, width: u32, height: u32) -> Self {
        let mut renderer = Renderer::new(&gpu.device, TARGET_FORMAT, RendererOptions::default());
        install_resources(&mut renderer, &gpu.device, TARGET_FORMAT, gpu.msaa_samples);
        let target = Offscreen::new(&gpu.device, width, height);
        let ctx = egui::Context::default();
        ctx.set_visuals(egui::Visuals::light());
        Self {
            gpu,
            renderer,
            ctx,
            target,
            frame: 0,
        }
    }

    pub fn gpu(&self) -> &Gpu {
        &self.gpu
    }

    pub fn size(&self) -> (u32, u32) {
        self.target.size()
    }

    /// How many times a 3-D view's picture has been drawn, not kept from the frame before.
    pub fn scene_pictures_drawn(&self) -> u64 {
        self.renderer
            .callback_resources
            .get::<Scene3dResources>()
            .map_or(0, Scene3dResources::pictures_drawn)
    }

    /// Draws `view` of `snap` and reads it back.
    pub fn render(
        &mut self,
        snap: &Snapshot,
        opts: &FrameOptions,
        view: View,
    ) -> Result<RgbaImage, ReadbackError> {
        self.submit(|ctx, screen, frame_id| {
            frame::paint(ctx, screen, snap, opts, view, frame_id);
        });
        self.target.read(&self.gpu.device)
    }

    /// Draws what the window's frame area shows, all views or one `maximised` under the
    /// header (presentation mode), and reads it back.
    pub fn render_arranged(
        &mut self,
        snap: &Snapshot,
        opts: &FrameOptions,
        maximised: Option<View>,
    ) -> Result<RgbaImage, ReadbackError> {
        self.submit(|ctx, screen, frame_id| {
            frame::paint_arranged(ctx, screen, snap, opts, maximised, frame_id);
        });
        self.target.read(&self.gpu.device)
    }

    /// Draws what `paint` paints and queues the copy to the readback buffer, without waiting
    /// for it.
    fn submit(&mut self, paint: impl Fn(&egui::Context, egui::Rect, u64)) {
        self.frame += 1;
        let (width, height) = self.target.size();
        let screen =
            egui::Rect::from_min_size(egui::Pos2::ZERO, egui::vec2(width as f32, height as f32));
        let input = egui::RawInput {
            screen_rect: Some(screen),
            ..Default::default()
        };
        let frame_id = self.frame;
        let mut output = self.ctx.run_pass(input, |ctx| paint(ctx, screen, frame_id));
        let jobs = self.ctx.tessellate(output.shapes, output.pixels_per_point);
        let descriptor = ScreenDescriptor {
            size_in_pixels: [width, height],
            pixels_per_point: output.pixels_per_point,
        };
        let (device, queue) = (&self.gpu.device, &self.gpu.queue);
        for (id, deltas) in &output.textures_delta.set {
            for delta in deltas {
                self.renderer.update_texture(device, queue, *id, delta);
            }
        }
        let mut encoder = device.create_command_encoder(&wgpu::CommandEncoderDescriptor {
            label: Some("babble frame"),
        });
        let mut commands =
            self.renderer
                .update_buffers(device, queue, &mut encoder, &jobs, &descriptor);
        {
            let pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
                label: Some("babble frame"),
                color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                    view: &self.target.view,
                    depth_slice: None,
                    resolve_target: None,
                    ops: wgpu::Operations {
                        load: wgpu::LoadOp::Clear(background()),
                        store: wgpu::StoreOp::Store,
                    },
                })],
                ..Default::default()
            });
            self.renderer
                .render(&mut pass.forget_lifetime(), &jobs, &descriptor);
        }
        self.target.copy_out(&mut encoder);
        commands.push(encoder.finish());
        queue.submit(commands);
        for id in &output.textures_delta.free {
            self.renderer.free_texture(id);
        }
        // Every delta is applied above; egui checks that none is dropped unapplied.
        output.textures_delta.clear();
    }
}

/// Puts our pipelines where their paint callbacks find them; `msaa_samples` for the 3-D
/// workspace (`scene3d::msaa_samples`).
pub fn install_resources(
    renderer: &mut Renderer,
    device: &wgpu::Device,
    format: wgpu::TextureFormat,
    msaa_samples: u32,
) {
    renderer
        .callback_resources
        .insert(FieldPipeline::new(device, format));
    renderer
        .callback_resources
        .insert(PrimitiveResources::new(device, format));
    renderer
        .callback_resources
        .insert(Scene3dResources::new(device, format, msaa_samples));
}

/// `style::BACKGROUND` as a clear colour: the window clears to the same (`clear_color`).
fn background() -> wgpu::Color {
    let [r, g, b, a] = super::style::BACKGROUND.map(f64::from);
    wgpu::Color { r, g, b, a }
}
