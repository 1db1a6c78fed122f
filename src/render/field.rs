//! The joint-space field of the 2-DOF height task, drawn per pixel by `shaders/field.wgsl`.

use std::sync::Mutex;

use bytemuck::{Pod, Zeroable};

use super::pipeline::{PipelineSpec, create_pipeline};
use super::uniform::{UniformBinding, shader_source};

/// What the field shows: the arm's two segment lengths, the contour spacing and the joint
/// range of the view (both axes).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FieldView {
    pub segments_m: [f64; 2],
    pub contour_spacing_m: f64,
    /// 0 draws no contours.
    pub contour_width_px: f64,
    pub q_min_rad: [f64; 2],
    pub q_max_rad: [f64; 2],
}

impl FieldView {
    /// The paper's view: [-π, π]² with contours every 10 cm.
    pub fn paper(segments_m: [f64; 2]) -> Self {
        let pi = std::f64::consts::PI;
        Self {
            segments_m,
            contour_spacing_m: 0.1,
            contour_width_px: 1.5,
            q_min_rad: [-pi, -pi],
            q_max_rad: [pi, pi],
        }
    }
}

#[repr(C)]
#[derive(Clone, Copy, Pod, Zeroable)]
struct FieldUniform {
    arm: [f32; 4],
    q_min: [f32; 2],
    q_max: [f32; 2],
}

/// The pipeline, and a uniform buffer for each field drawn in a frame: two views on one screen
/// (compare mode) each keep their own parameters.
pub struct FieldPipeline {
    pipeline: wgpu::RenderPipeline,
    layout: wgpu::BindGroupLayout,
    uniforms: Vec<UniformBinding>,
    /// Buffers handed out since the frame's callbacks began preparing.
    used: usize,
}

impl FieldPipeline {
    pub fn new(device: &wgpu::Device, format: wgpu::TextureFormat) -> Self {
        let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("field.wgsl"),
            source: wgpu::ShaderSource::Wgsl(
                shader_source(include_str!("../../shaders/field.wgsl")).into(),
            ),
        });
        let layout = UniformBinding::layout(device, "field", wgpu::ShaderStages::FRAGMENT);
        let pipeline_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("field"),
            bind_group_layouts: &[Some(&layout)],
            immediate_size: 0,
        });
        let pipeline = create_pipeline(
            device,
            PipelineSpec {
                label: "field",
                layout: &pipeline_layout,
                module: &module,
                format,
                vertex_buffers: &[],
                fragment_entry: "fs_main",
                blend: None,
                vertex_entry: "vs_main",
                depth_stencil: None,
                sample_count: 1,
            },
        );
        Self {
            pipeline,
            layout,
            uniforms: Vec::new(),
            used: 0,
        }
    }

    /// Uploads the view's parameters into a buffer of its own, whose index `paint` takes;
    /// call before the pass that draws.
    pub fn prepare(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        view: &FieldView,
    ) -> usize {
        let slot = self.used;
        self.used += 1;
        if slot == self.uniforms.len() {
            self.uniforms.push(UniformBinding::with_layout(
                device,
                "field",
                std::mem::size_of::<FieldUniform>() as u64,
                &self.layout,
            ));
        }
        let data = FieldUniform {
            arm: [
                view.segments_m[0] as f32,
                view.segments_m[1] as f32,
                view.contour_spacing_m as f32,
                view.contour_width_px as f32,
            ],
            q_min: view.q_min_rad.map(|q| q as f32),
            q_max: view.q_max_rad.map(|q| q as f32),
        };
        queue.write_buffer(&self.uniforms[slot].buffer, 0, bytemuck::bytes_of(&data));
        slot
    }

    /// Every field of the frame is prepared: the next frame hands out buffers from the first.
    pub fn frame_prepared(&mut self) {
        self.used = 0;
    }

    /// Fills the pass's viewport with the field prepared in `slot`.
    pub fn paint(&self, pass: &mut wgpu::RenderPass<'_>, slot: usize) {
        let Some(uniform) = self.uniforms.get(slot) else {
            return;
        };
        pass.set_pipeline(&self.pipeline);
        pass.set_bind_group(0, &uniform.bind_group, &[]);
        pass.draw(0..3, 0..1);
    }
}

/// The field as an egui paint callback: fills the callback's rectangle.
pub struct FieldCallback {
    pub view: FieldView,
    /// The uniform buffer `prepare` filled for this callback.
    slot: Mutex<usize>,
}

impl FieldCallback {
    pub fn new(view: FieldView) -> Self {
        Self {
            view,
            slot: Mutex::new(0),
        }
    }
}

impl egui_wgpu::CallbackTrait for FieldCallback {
    fn prepare(
        &self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        _screen: &egui_wgpu::ScreenDescriptor,
        _encoder: &mut wgpu::CommandEncoder,
        resources: &mut egui_wgpu::CallbackResources,
    ) -> Vec<wgpu::CommandBuffer> {
        if let Some(field) = resources.get_mut::<FieldPipeline>() {
            let slot = field.prepare(device, queue, &self.view);
            if let Ok(mut s) = self.slot.lock() {
                *s = slot;
            }
        }
        Vec::new()
    }

    // egui-wgpu calls every callback's `prepare` before any `finish_prepare`.
    fn finish_prepare(
        &self,
        _device: &wgpu::Device,
        _queue: &wgpu::Queue,
        _encoder: &mut wgpu::CommandEncoder,
        resources: &mut egui_wgpu::CallbackResources,
    ) -> Vec<wgpu::CommandBuffer> {
        if let Some(field) = resources.get_mut::<FieldPipeline>() {
            field.frame_prepared();
        }
        Vec::new()
    }

    fn paint(
        &self,
        _info: egui::PaintCallbackInfo,
        pass: &mut wgpu::RenderPass<'static>,
        resources: &egui_wgpu::CallbackResources,
    ) {
        if let Some(field) = resources.get::<FieldPipeline>() {
            let slot = self.slot.lock().map(|s| *s).unwrap_or(0);
            field.paint(pass, slot);
        }
    }
}
