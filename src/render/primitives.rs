//! Thick lines, discs, rings and crosses, drawn by one instanced pipeline
//! (`shaders/primitives.wgsl`) as an egui paint callback, so the window and headless frames use
//! the same code.
//!
//! egui-wgpu calls `prepare` for every callback before the pass and `paint` inside it. Each
//! callback appends its instances to one shared buffer in `prepare` and remembers its range;
//! the first `finish_prepare` of a frame uploads the whole buffer once.

use std::ops::Range;
use std::sync::Mutex;

use bytemuck::{Pod, Zeroable};

use super::target::srgb_constant;
use super::uniform::{UniformBinding, shader_source};

/// One primitive, in egui points. Colours are sRGB with straight alpha, 0..1.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Pod, Zeroable)]
pub struct Primitive {
    pub a: [f32; 2],
    pub b: [f32; 2],
    /// x: radius (half the line width); y: ring width (0 for a filled shape, < 0 for a box).
    pub size: [f32; 2],
    pub colour: [f32; 4],
}

/// A list of primitives to draw in one rectangle of the screen.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Primitives {
    pub items: Vec<Primitive>,
}

impl Primitives {
    pub fn line(&mut self, a: egui::Pos2, b: egui::Pos2, width: f32, colour: [f32; 4]) {
        self.items.push(Primitive {
            a: [a.x, a.y],
            b: [b.x, b.y],
            size: [0.5 * width, 0.0],
            colour,
        });
    }

    /// A polyline through `points`.
    pub fn path(&mut self, points: &[egui::Pos2], width: f32, colour: [f32; 4]) {
        for pair in points.windows(2) {
            self.line(pair[0], pair[1], width, colour);
        }
    }

    pub fn disc(&mut self, centre: egui::Pos2, radius: f32, colour: [f32; 4]) {
        self.items.push(Primitive {
            a: [centre.x, centre.y],
            b: [centre.x, centre.y],
            size: [radius, 0.0],
            colour,
        });
    }

    pub fn ring(&mut self, centre: egui::Pos2, radius: f32, width: f32, colour: [f32; 4]) {
        self.items.push(Primitive {
            a: [centre.x, centre.y],
            b: [centre.x, centre.y],
            size: [radius, width],
            colour,
        });
    }

    /// A filled axis-aligned rectangle (no anti-aliasing; meant for backgrounds).
    pub fn rect(&mut self, rect: egui::Rect, colour: [f32; 4]) {
        self.items.push(Primitive {
            a: [rect.min.x, rect.min.y],
            b: [rect.max.x, rect.max.y],
            size: [0.0, -1.0],
            colour,
        });
    }

    /// `outer` minus `inner` as up to four strips: a panel around its plot without filling the
    /// pixels the plot covers anyway (a software rasterizer pays for every pixel drawn twice).
    pub fn rect_around(&mut self, outer: egui::Rect, inner: egui::Rect, colour: [f32; 4]) {
        let inner = inner.intersect(outer);
        if !inner.is_positive() {
            self.rect(outer, colour);
            return;
        }
        let pos2 = egui::pos2;
        let strips = [
            egui::Rect::from_min_max(outer.min, pos2(outer.max.x, inner.min.y)),
            egui::Rect::from_min_max(pos2(outer.min.x, inner.max.y), outer.max),
            egui::Rect::from_min_max(
                pos2(outer.min.x, inner.min.y),
                pos2(inner.min.x, inner.max.y),
            ),
            egui::Rect::from_min_max(
                pos2(inner.max.x, inner.min.y),
                pos2(outer.max.x, inner.max.y),
            ),
        ];
        for strip in strips.into_iter().filter(|r| r.is_positive()) {
            self.rect(strip, colour);
        }
    }

    /// An axis-aligned × of half-size `arm`.
    pub fn cross(&mut self, centre: egui::Pos2, arm: f32, width: f32, colour: [f32; 4]) {
        let d = egui::vec2(arm, arm);
        let e = egui::vec2(arm, -arm);
        self.line(centre - d, centre + d, width, colour);
        self.line(centre - e, centre + e, width, colour);
    }
}

#[repr(C)]
#[derive(Clone, Copy, Pod, Zeroable)]
struct ScreenUniform {
    size_points: [f32; 2],
    pixels_per_point: f32,
    _pad: f32,
}

/// GPU state shared by every primitives callback, kept in egui-wgpu's callback resources.
pub struct PrimitiveResources {
    pipeline: wgpu::RenderPipeline,
    uniform: UniformBinding,
    instances: wgpu::Buffer,
    staged: Vec<Primitive>,
    frame: u64,
    uploaded: bool,
}

impl PrimitiveResources {
    pub fn new(device: &wgpu::Device, format: wgpu::TextureFormat) -> Self {
        let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("primitives.wgsl"),
            source: wgpu::ShaderSource::Wgsl(
                shader_source(include_str!("../../shaders/primitives.wgsl")).into(),
            ),
        });
        let uniform = UniformBinding::new(
            device,
            "primitives",
            std::mem::size_of::<ScreenUniform>() as u64,
            wgpu::ShaderStages::VERTEX | wgpu::ShaderStages::FRAGMENT,
        );
        let pipeline_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("primitives"),
            bind_group_layouts: &[Some(&uniform.layout)],
            immediate_size: 0,
        });
        let pipeline = device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
            label: Some("primitives"),
            layout: Some(&pipeline_layout),
            vertex: wgpu::VertexState {
                module: &module,
                entry_point: Some("vs_main"),
                compilation_options: wgpu::PipelineCompilationOptions { constants: &srgb_constant(format), ..Default::default() },
                buffers: &[Some(wgpu::VertexBufferLayout {
                    array_stride: std::mem::size_of::<Primitive>() as u64,
                    step_mode: wgpu::VertexStepMode::Instance,
                    attributes: &wgpu::vertex_attr_array![0 => Float32x2, 1 => Float32x2, 2 => Float32x2, 3 => Float32x4],
                })],
            },
            primitive: wgpu::PrimitiveState {
                topology: wgpu::PrimitiveTopology::TriangleStrip,
                ..Default::default()
            },
            depth_stencil: None,
            multisample: wgpu::MultisampleState::default(),
            fragment: Some(wgpu::FragmentState {
                module: &module,
                entry_point: Some("fs_main"),
                compilation_options: wgpu::PipelineCompilationOptions { constants: &srgb_constant(format), ..Default::default() },
                targets: &[Some(wgpu::ColorTargetState {
                    format,
                    blend: Some(wgpu::BlendState::ALPHA_BLENDING),
                    write_mask: wgpu::ColorWrites::ALL,
                })],
            }),
            multiview_mask: None,
            cache: None,
        });
        Self {
            pipeline,
            uniform,
            instances: instance_buffer(device, 4096),
            staged: Vec::new(),
            frame: u64::MAX,
            uploaded: false,
        }
    }
}

fn instance_buffer(device: &wgpu::Device, count: usize) -> wgpu::Buffer {
    device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("primitives instances"),
        size: (count * std::mem::size_of::<Primitive>()) as u64,
        usage: wgpu::BufferUsages::VERTEX | wgpu::BufferUsages::COPY_DST,
        mapped_at_creation: false,
    })
}

/// The paint callback for one rectangle's primitives. `frame` must change every frame so the
/// shared buffer is refilled.
pub struct PrimitivesCallback {
    pub primitives: Primitives,
    pub frame: u64,
    range: Mutex<Range<u32>>,
}

impl PrimitivesCallback {
    pub fn new(primitives: Primitives, frame: u64) -> Self {
        Self {
            primitives,
            frame,
            range: Mutex::new(0..0),
        }
    }
}

impl egui_wgpu::CallbackTrait for PrimitivesCallback {
    fn prepare(
        &self,
        _device: &wgpu::Device,
        queue: &wgpu::Queue,
        screen: &egui_wgpu::ScreenDescriptor,
        _encoder: &mut wgpu::CommandEncoder,
        resources: &mut egui_wgpu::CallbackResources,
    ) -> Vec<wgpu::CommandBuffer> {
        let Some(res) = resources.get_mut::<PrimitiveResources>() else {
            return Vec::new();
        };
        if res.frame != self.frame {
            res.frame = self.frame;
            res.staged.clear();
            res.uploaded = false;
            let ppp = screen.pixels_per_point;
            let uniform = ScreenUniform {
                size_points: [
                    screen.size_in_pixels[0] as f32 / ppp,
                    screen.size_in_pixels[1] as f32 / ppp,
                ],
                pixels_per_point: ppp,
                _pad: 0.0,
            };
            queue.write_buffer(&res.uniform.buffer, 0, bytemuck::bytes_of(&uniform));
        }
        let start = res.staged.len() as u32;
        res.staged.extend_from_slice(&self.primitives.items);
        if let Ok(mut range) = self.range.lock() {
            *range = start..res.staged.len() as u32;
        }
        Vec::new()
    }

    fn finish_prepare(
        &self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        _encoder: &mut wgpu::CommandEncoder,
        resources: &mut egui_wgpu::CallbackResources,
    ) -> Vec<wgpu::CommandBuffer> {
        let Some(res) = resources.get_mut::<PrimitiveResources>() else {
            return Vec::new();
        };
        if !res.uploaded {
            let bytes: &[u8] = bytemuck::cast_slice(&res.staged);
            if bytes.len() as u64 > res.instances.size() {
                res.instances = instance_buffer(device, res.staged.len().next_power_of_two());
            }
            queue.write_buffer(&res.instances, 0, bytes);
            res.uploaded = true;
        }
        Vec::new()
    }

    fn paint(
        &self,
        info: egui::PaintCallbackInfo,
        pass: &mut wgpu::RenderPass<'static>,
        resources: &egui_wgpu::CallbackResources,
    ) {
        let Some(res) = resources.get::<PrimitiveResources>() else {
            return;
        };
        let range = self.range.lock().map(|r| r.clone()).unwrap_or(0..0);
        if range.is_empty() {
            return;
        }
        // Positions are screen points, so draw through a full-screen viewport; egui's scissor
        // still clips to this callback's rectangle.
        let [w, h] = info.screen_size_px;
        pass.set_viewport(0.0, 0.0, w as f32, h as f32, 0.0, 1.0);
        pass.set_pipeline(&res.pipeline);
        pass.set_bind_group(0, &res.uniform.bind_group, &[]);
        pass.set_vertex_buffer(0, res.instances.slice(..));
        pass.draw(0..4, range);
    }
}
