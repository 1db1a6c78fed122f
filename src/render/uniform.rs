//! A uniform buffer at group 0, binding 0, with its layout and bind group: what each of our
//! pipelines needs for its parameters.

pub struct UniformBinding {
    pub layout: wgpu::BindGroupLayout,
    pub buffer: wgpu::Buffer,
    pub bind_group: wgpu::BindGroup,
}

impl UniformBinding {
    pub fn new(
        device: &wgpu::Device,
        label: &str,
        size_bytes: u64,
        visibility: wgpu::ShaderStages,
    ) -> Self {
        let layout = Self::layout(device, label, visibility);
        Self::with_layout(device, label, size_bytes, &layout)
    }

    /// The layout alone, for pipelines whose views each bring their own buffer.
    pub fn layout(
        device: &wgpu::Device,
        label: &str,
        visibility: wgpu::ShaderStages,
    ) -> wgpu::BindGroupLayout {
        device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some(label),
            entries: &[wgpu::BindGroupLayoutEntry {
                binding: 0,
                visibility,
                ty: wgpu::BindingType::Buffer {
                    ty: wgpu::BufferBindingType::Uniform,
                    has_dynamic_offset: false,
                    min_binding_size: None,
                },
                count: None,
            }],
        })
    }

    /// A buffer of `size_bytes` and its bind group, for `layout` (from [`Self::layout`]).
    pub fn with_layout(
        device: &wgpu::Device,
        label: &str,
        size_bytes: u64,
        layout: &wgpu::BindGroupLayout,
    ) -> Self {
        let buffer = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some(label),
            size: size_bytes,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let bind_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some(label),
            layout,
            entries: &[wgpu::BindGroupEntry {
                binding: 0,
                resource: buffer.as_entire_binding(),
            }],
        });
        Self {
            layout: layout.clone(),
            buffer,
            bind_group,
        }
    }
}

/// Our shader `source` with the shared helpers in front: sRGB (`shaders/srgb.wgsl`) and the
/// marks' coverage (`shaders/coverage.wgsl`).
pub fn shader_source(source: &str) -> String {
    format!(
        "{}\n{}\n{source}",
        include_str!("../../shaders/srgb.wgsl"),
        include_str!("../../shaders/coverage.wgsl")
    )
}
