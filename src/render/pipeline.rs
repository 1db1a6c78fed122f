//! How each of our render pipelines is made: a vertex and a fragment entry of one module, the
//! target's sRGB constant for both stages, triangle lists; the 2-D views use no depth and one
//! sample, the 3-D workspace its own depth buffer and multisampling.

use super::target::srgb_constant;

/// What differs between our pipelines.
pub struct PipelineSpec<'a> {
    pub label: &'a str,
    pub layout: &'a wgpu::PipelineLayout,
    pub module: &'a wgpu::ShaderModule,
    pub format: wgpu::TextureFormat,
    pub vertex_buffers: &'a [Option<wgpu::VertexBufferLayout<'a>>],
    pub vertex_entry: &'a str,
    pub fragment_entry: &'a str,
    /// None: the fragment replaces what is below.
    pub blend: Option<wgpu::BlendState>,
    pub depth_stencil: Option<wgpu::DepthStencilState>,
    pub sample_count: u32,
}

pub fn create_pipeline(device: &wgpu::Device, spec: PipelineSpec<'_>) -> wgpu::RenderPipeline {
    let constants = srgb_constant(spec.format);
    let compilation_options = wgpu::PipelineCompilationOptions {
        constants: &constants,
        ..Default::default()
    };
    device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
        label: Some(spec.label),
        layout: Some(spec.layout),
        vertex: wgpu::VertexState {
            module: spec.module,
            entry_point: Some(spec.vertex_entry),
            compilation_options: compilation_options.clone(),
            buffers: spec.vertex_buffers,
        },
        primitive: wgpu::PrimitiveState::default(),
        depth_stencil: spec.depth_stencil,
        multisample: wgpu::MultisampleState {
            count: spec.sample_count,
            ..Default::default()
        },
        fragment: Some(wgpu::FragmentState {
            module: spec.module,
            entry_point: Some(spec.fragment_entry),
            compilation_options,
            targets: &[Some(wgpu::ColorTargetState {
                format: spec.format,
                blend: spec.blend,
                write_mask: wgpu::ColorWrites::ALL,
            })],
        }),
        multiview_mask: None,
        cache: None,
    })
}
