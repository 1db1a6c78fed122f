//! Thick lines, discs, rings, crosses and flat boxes, drawn by `shaders/primitives.wgsl` as an
//! egui paint callback, so the window and headless frames use the same code.
//!
//! What a software rasterizer (lavapipe, llvmpipe) pays for decides the shape of this code:
//! - each primitive becomes a quad of four vertices that all carry it, not one instance each:
//!   the vertex stage runs per instance there, so thousands of instanced quads cost several
//!   times more than one indexed list of the same quads;
//! - a cross is one quad, not two lines, and every pixel a quad covers is shaded, so quads are
//!   kept tight;
//! - opaque background boxes go through a second pipeline with no blending
//!   ([`PrimitivesCallback::fills`]): no read of the target, no anti-aliasing.
//!
//! egui-wgpu calls `prepare` for every callback before the pass and `paint` inside it. Each
//! callback appends its quads to one shared buffer in `prepare` and remembers its range; the
//! first `finish_prepare` of a frame uploads the whole buffer once.

use std::ops::Range;
use std::sync::Mutex;

use bytemuck::{Pod, Zeroable};

use super::pipeline::{PipelineSpec, create_pipeline};
use super::uniform::{UniformBinding, shader_source};

/// What a [`Primitive`] is; the numbers are the shader's `SHAPE_*` constants.
#[repr(u32)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Shape {
    /// A thick line from `a` to `b` with round caps; a disc when `a == b`.
    Capsule = 0,
    /// The outline of the capsule, `size[1]` wide.
    Ring = 1,
    /// The axis-aligned box with corners `a` and `b`, not anti-aliased.
    Box = 2,
    /// An × centred on `a`, its arms reaching to `a ± (b − a)`.
    Cross = 3,
}

/// One primitive, in egui points. Colours are sRGB with straight alpha, 0..1.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Pod, Zeroable)]
pub struct Primitive {
    pub a: [f32; 2],
    pub b: [f32; 2],
    /// x: radius (half the line width); y: ring width (rings only).
    pub size: [f32; 2],
    pub colour: [f32; 4],
    /// A [`Shape`].
    pub shape: u32,
}

/// A list of primitives to draw in one rectangle of the screen.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Primitives {
    pub items: Vec<Primitive>,
}

impl Primitives {
    /// The box around every primitive, its width included; None when there are none.
    pub fn bounds(&self) -> Option<egui::Rect> {
        self.items
            .iter()
            .map(|p| {
                let (a, b): (egui::Pos2, egui::Pos2) = (p.a.into(), p.b.into());
                let reach = p.size[0] + p.size[1];
                match p.shape == Shape::Cross as u32 {
                    // A cross's b is its corner: it spans its centre ± (b − a).
                    true => egui::Rect::from_two_pos(a - (b - a), b),
                    false => egui::Rect::from_two_pos(a, b),
                }
                .expand(reach)
            })
            .reduce(|a, b| a.union(b))
    }

    pub fn line(&mut self, a: egui::Pos2, b: egui::Pos2, width: f32, colour: [f32; 4]) {
        self.items.push(Primitive {
            a: [a.x, a.y],
            b: [b.x, b.y],
            size: [0.5 * width, 0.0],
            colour,
            shape: Shape::Capsule as u32,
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
            shape: Shape::Capsule as u32,
        });
    }

    pub fn ring(&mut self, centre: egui::Pos2, radius: f32, width: f32, colour: [f32; 4]) {
        self.items.push(Primitive {
            a: [centre.x, centre.y],
            b: [centre.x, centre.y],
            size: [radius, width],
            colour,
            shape: Shape::Ring as u32,
        });
    }

    /// A filled axis-aligned rectangle (no anti-aliasing; meant for opaque backgrounds drawn
    /// with [`PrimitivesCallback::fills`]).
    pub fn rect(&mut self, rect: egui::Rect, colour: [f32; 4]) {
        self.items.push(Primitive {
            a: [rect.min.x, rect.min.y],
            b: [rect.max.x, rect.max.y],
            size: [0.0, 0.0],
            colour,
            shape: Shape::Box as u32,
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
        self.items.push(Primitive {
            a: [centre.x, centre.y],
            b: [centre.x + arm, centre.y + arm],
            size: [0.5 * width, 0.0],
            colour,
            shape: Shape::Cross as u32,
        });
    }
}

/// One corner of a primitive's quad: which corner (±1, ±1) and the primitive itself.
#[repr(C)]
#[derive(Clone, Copy, Debug, Pod, Zeroable)]
struct Corner {
    corner: [f32; 2],
    primitive: Primitive,
}

const CORNERS: [[f32; 2]; 4] = [[-1.0, -1.0], [1.0, -1.0], [-1.0, 1.0], [1.0, 1.0]];
/// Two triangles per quad, as offsets into its four corners.
const QUAD_INDICES: [u32; 6] = [0, 1, 2, 2, 1, 3];

#[repr(C)]
#[derive(Clone, Copy, Pod, Zeroable)]
struct ScreenUniform {
    size_points: [f32; 2],
    pixels_per_point: f32,
    _pad: f32,
}

/// GPU state shared by every primitives callback, kept in egui-wgpu's callback resources.
pub struct PrimitiveResources {
    /// Anti-aliased, blended.
    shapes: wgpu::RenderPipeline,
    /// Opaque boxes, no blending.
    fills: wgpu::RenderPipeline,
    uniform: UniformBinding,
    corners: wgpu::Buffer,
    /// `QUAD_INDICES` repeated for as many quads as `corners` holds.
    indices: wgpu::Buffer,
    staged: Vec<Corner>,
    /// Indices of `staged` that fit in the buffers.
    drawable: u32,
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
        let vertex_buffers = [Some(wgpu::VertexBufferLayout {
            array_stride: std::mem::size_of::<Corner>() as u64,
            step_mode: wgpu::VertexStepMode::Vertex,
            attributes: &wgpu::vertex_attr_array![
                0 => Float32x2, 1 => Float32x2, 2 => Float32x2,
                3 => Float32x2, 4 => Float32x4, 5 => Uint32
            ],
        })];
        let pipeline = |label, fragment_entry, blend| {
            create_pipeline(
                device,
                PipelineSpec {
                    label,
                    layout: &pipeline_layout,
                    module: &module,
                    format,
                    vertex_buffers: &vertex_buffers,
                    fragment_entry,
                    blend,
                    vertex_entry: "vs_main",
                    depth_stencil: None,
                    sample_count: 1,
                },
            )
        };
        let shapes = pipeline(
            "primitives",
            "fs_main",
            Some(wgpu::BlendState::ALPHA_BLENDING),
        );
        let fills = pipeline("primitives fills", "fs_fill", None);
        let quads = 4096;
        Self {
            shapes,
            fills,
            uniform,
            corners: corner_buffer(device, quads),
            indices: index_buffer(device, quads),
            staged: Vec::new(),
            drawable: 0,
            frame: u64::MAX,
            uploaded: false,
        }
    }
}

fn corner_buffer(device: &wgpu::Device, quads: usize) -> wgpu::Buffer {
    device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("primitives corners"),
        size: (4 * quads * std::mem::size_of::<Corner>()) as u64,
        usage: wgpu::BufferUsages::VERTEX | wgpu::BufferUsages::COPY_DST,
        mapped_at_creation: false,
    })
}

fn index_buffer(device: &wgpu::Device, quads: usize) -> wgpu::Buffer {
    use wgpu::util::DeviceExt;
    let indices: Vec<u32> = (0..quads as u32)
        .flat_map(|q| QUAD_INDICES.map(|i| 4 * q + i))
        .collect();
    device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
        label: Some("primitives indices"),
        contents: bytemuck::cast_slice(&indices),
        usage: wgpu::BufferUsages::INDEX,
    })
}

/// The paint callback for one rectangle's primitives. `frame` must change every frame so the
/// shared buffer is refilled.
pub struct PrimitivesCallback {
    pub primitives: Primitives,
    pub frame: u64,
    /// Drawn as opaque boxes (see [`Self::fills`]).
    opaque: bool,
    range: Mutex<Range<u32>>,
}

impl PrimitivesCallback {
    /// Anti-aliased shapes, blended over what is below.
    pub fn new(primitives: Primitives, frame: u64) -> Self {
        Self {
            primitives,
            frame,
            opaque: false,
            range: Mutex::new(0..0),
        }
    }

    /// Background boxes ([`Primitives::rect`]), replacing what is below: no blending, no
    /// anti-aliasing, alpha ignored.
    pub fn fills(primitives: Primitives, frame: u64) -> Self {
        Self {
            opaque: true,
            ..Self::new(primitives, frame)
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
        // The range is in indices: six per quad, four corners per quad staged.
        let start = res.staged.len() as u32 / 4 * 6;
        res.staged.extend(
            self.primitives
                .items
                .iter()
                .flat_map(|&primitive| CORNERS.map(|corner| Corner { corner, primitive })),
        );
        if let Ok(mut range) = self.range.lock() {
            *range = start..res.staged.len() as u32 / 4 * 6;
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
            // Never more than the device allows in one buffer: the views thin what they draw
            // (`views::drawn`) far below this, so it only cuts off a frame no view makes.
            let quad_bytes = 4 * std::mem::size_of::<Corner>() as u64;
            let max_quads = (device.limits().max_buffer_size / quad_bytes) as usize;
            res.staged.truncate(4 * max_quads);
            res.drawable = (res.staged.len() / 4 * 6) as u32;
            let bytes: &[u8] = bytemuck::cast_slice(&res.staged);
            if bytes.len() as u64 > res.corners.size() {
                let quads = (res.staged.len() / 4).next_power_of_two().min(max_quads);
                res.corners = corner_buffer(device, quads);
                res.indices = index_buffer(device, quads);
            }
            queue.write_buffer(&res.corners, 0, bytes);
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
        let range = range.start.min(res.drawable)..range.end.min(res.drawable);
        if range.is_empty() {
            return;
        }
        // Positions are screen points, so draw through a full-screen viewport; egui's scissor
        // still clips to this callback's rectangle.
        let [w, h] = info.screen_size_px;
        pass.set_viewport(0.0, 0.0, w as f32, h as f32, 0.0, 1.0);
        pass.set_pipeline(if self.opaque { &res.fills } else { &res.shapes });
        pass.set_bind_group(0, &res.uniform.bind_group, &[]);
        pass.set_vertex_buffer(0, res.corners.slice(..));
        pass.set_index_buffer(res.indices.slice(..), wgpu::IndexFormat::Uint32);
        pass.draw_indexed(range, 0, 0..1);
    }
}
