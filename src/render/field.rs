//! The joint-space field of the 2-DOF height task, drawn per pixel by `shaders/field.wgsl`.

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

pub struct FieldPipeline {
    pipeline: wgpu::RenderPipeline,
    uniform: UniformBinding,
}

impl FieldPipeline {
    pub fn new(device: &wgpu::Device, format: wgpu::TextureFormat) -> Self {
        let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("field.wgsl"),
            source: wgpu::ShaderSource::Wgsl(
                shader_source(include_str!("../../shaders/field.wgsl")).into(),
            ),
        });
        let uniform = UniformBinding::new(
            device,
            "field",
            std::mem::size_of::<FieldUniform>() as u64,
            wgpu::ShaderStages::FRAGMENT,
        );
        let pipeline_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("field"),
            bind_group_layouts: &[Some(&uniform.layout)],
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
            },
        );
        Self { pipeline, uniform }
    }

    /// Uploads the view's parameters; call before the pass that draws.
    pub fn prepare(&self, queue: &wgpu::Queue, view: &FieldView) {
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
        queue.write_buffer(&self.uniform.buffer, 0, bytemuck::bytes_of(&data));
    }

    /// Fills the pass's viewport with the field.
    pub fn paint(&self, pass: &mut wgpu::RenderPass<'_>) {
        pass.set_pipeline(&self.pipeline);
        pass.set_bind_group(0, &self.uniform.bind_group, &[]);
        pass.draw(0..3, 0..1);
    }
}

/// The field as an egui paint callback: fills the callback's rectangle.
pub struct FieldCallback {
    pub view: FieldView,
}

impl egui_wgpu::CallbackTrait for FieldCallback {
    fn prepare(
        &self,
        _device: &wgpu::Device,
        queue: &wgpu::Queue,
        _screen: &egui_wgpu::ScreenDescriptor,
        _encoder: &mut wgpu::CommandEncoder,
        resources: &mut egui_wgpu::CallbackResources,
    ) -> Vec<wgpu::CommandBuffer> {
        if let Some(field) = resources.get::<FieldPipeline>() {
            field.prepare(queue, &self.view);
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
            field.paint(pass);
        }
    }
}
