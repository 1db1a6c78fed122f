//! The 3-D scene on the GPU, as an egui paint callback. As in rerun's view builder, each view
//! renders into its own colour and depth targets, here during `prepare`, where egui-wgpu hands
//! over a command encoder; the painter then copies the finished picture into the frame, or
//! `paint` draws it into egui's pass where the painter cannot copy (headless frames). So the
//! window and headless frames share the code, and every view has its own camera uniform: two
//! views on one screen (compare mode) never overwrite each other's.

use std::collections::HashMap;

use bytemuck::{Pod, Zeroable};

use super::camera::Camera;
use super::scene::{Ball, Mark, Scene3d, SolidVertex};
use crate::render::pipeline::{PipelineSpec, create_pipeline};
use crate::render::style;
use crate::render::uniform::{UniformBinding, shader_source};

/// Set, the 3-D views offer the painter no picture to copy, so their `paint` draws it into the
/// frame with a shader: to compare the two.
pub const DRAW_PICTURES_ENV: &str = "BABBLE_DRAW_PICTURES";

const DEPTH_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Depth32Float;

/// 4 where the adapter can multisample and resolve the pictures' `format` (the frame's) and our
/// depth format, else 1; and 1 on a software
/// rasterizer (lavapipe, llvmpipe), where clearing and resolving four samples a pixel costs
/// more than the whole rest of a frame. Lines and markers are anti-aliased by their shader
/// either way.
pub fn msaa_samples(adapter: &wgpu::Adapter, format: wgpu::TextureFormat) -> u32 {
    if adapter.get_info().device_type == wgpu::DeviceType::Cpu {
        return 1;
    }
    let colour = adapter.get_texture_format_features(format).flags;
    let depth = adapter.get_texture_format_features(DEPTH_FORMAT).flags;
    let can = colour.sample_count_supported(4)
        && colour.contains(wgpu::TextureFormatFeatureFlags::MULTISAMPLE_RESOLVE)
        && depth.sample_count_supported(4);
    if can { 4 } else { 1 }
}

#[repr(C)]
#[derive(Clone, Copy, PartialEq, Pod, Zeroable)]
struct ViewUniform {
    view_projection: [[f32; 4]; 4],
    light: [f32; 4],
    right: [f32; 4],
    up: [f32; 4],
    toward_eye: [f32; 4],
    size_points: [f32; 2],
    pixels_per_point: f32,
    _pad: f32,
}

/// One corner of a mark's quad.
#[repr(C)]
#[derive(Clone, Copy, Pod, Zeroable)]
struct MarkCorner {
    corner: [f32; 2],
    mark: Mark,
}

/// One corner of a ball's square.
#[repr(C)]
#[derive(Clone, Copy, Pod, Zeroable)]
struct BallCorner {
    corner: [f32; 2],
    ball: Ball,
}

const CORNERS: [[f32; 2]; 4] = [[-1.0, -1.0], [1.0, -1.0], [-1.0, 1.0], [1.0, 1.0]];

/// Pipelines shared by every 3-D view, and each view's targets, in egui-wgpu's callback
/// resources.
pub struct Scene3dResources {
    solids: wgpu::RenderPipeline,
    ghosts: wgpu::RenderPipeline,
    balls: wgpu::RenderPipeline,
    marks: wgpu::RenderPipeline,
    blit: wgpu::RenderPipeline,
    view_layout: wgpu::BindGroupLayout,
    blit_layout: wgpu::BindGroupLayout,
    /// The frame's format, which the pictures share so that they can be copied into it.
    format: wgpu::TextureFormat,
    /// Whether views offer their pictures for copying (see [`DRAW_PICTURES_ENV`]).
    offer_pictures: bool,
    samples: u32,
    views: HashMap<u64, ViewTargets>,
    frame: u64,
    /// How many times a view's picture was drawn (not kept), for tests.
    pictures_drawn: u64,
}

/// What one view draws into, and its buffers; kept while the view is drawn every frame.
struct ViewTargets {
    size_px: [u32; 2],
    /// The multisampled colour target, resolved into `picture` (None with one sample).
    multisampled: Option<wgpu::TextureView>,
    depth: wgpu::TextureView,
    blit_group: wgpu::BindGroup,
    uniform: UniformBinding,
    solids: GrowingBuffer,
    balls: GrowingBuffer,
    marks: GrowingBuffer,
    quad_indices: GrowingBuffer,
    /// Vertices of solids and ghosts, indices of balls and marks.
    counts: [u32; 4],
    picture: wgpu::TextureView,
    picture_texture: wgpu::Texture,
    /// What `picture` shows, so an unchanged view is copied again rather than redrawn.
    shown: Option<(ViewUniform, Scene3d)>,
    last_frame: u64,
}

/// A vertex or index buffer that grows (to powers of two) when a frame needs more.
struct GrowingBuffer {
    buffer: wgpu::Buffer,
    usage: wgpu::BufferUsages,
    label: &'static str,
}

impl GrowingBuffer {
    fn new(device: &wgpu::Device, label: &'static str, usage: wgpu::BufferUsages) -> Self {
        Self {
            buffer: Self::create(device, label, usage, 4096),
            usage,
            label,
        }
    }

    fn create(
        device: &wgpu::Device,
        label: &str,
        usage: wgpu::BufferUsages,
        size: u64,
    ) -> wgpu::Buffer {
        device.create_buffer(&wgpu::BufferDescriptor {
            label: Some(label),
            size,
            usage: usage | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        })
    }

    /// Writes `bytes`, growing first if needed; false if the device cannot hold them.
    fn write(&mut self, device: &wgpu::Device, queue: &wgpu::Queue, bytes: &[u8]) -> bool {
        let len = bytes.len() as u64;
        if len > device.limits().max_buffer_size {
            return false;
        }
        if len > self.buffer.size() {
            let size = len.next_power_of_two().min(device.limits().max_buffer_size);
            self.buffer = Self::create(device, self.label, self.usage, size);
        }
        queue.write_buffer(&self.buffer, 0, bytes);
        true
    }
}

impl Scene3dResources {
    /// `samples`: 4 for multisampling (see [`msaa_samples`]), else 1. `format`: egui's target.
    pub fn new(device: &wgpu::Device, format: wgpu::TextureFormat, samples: u32) -> Self {
        let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("scene3d.wgsl"),
            source: wgpu::ShaderSource::Wgsl(
                shader_source(include_str!("../../../shaders/scene3d.wgsl")).into(),
            ),
        });
        let blit_module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("blit.wgsl"),
            source: wgpu::ShaderSource::Wgsl(
                shader_source(include_str!("../../../shaders/blit.wgsl")).into(),
            ),
        });
        let view_layout = UniformBinding::layout(
            device,
            "scene3d view",
            wgpu::ShaderStages::VERTEX | wgpu::ShaderStages::FRAGMENT,
        );
        let layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("scene3d"),
            bind_group_layouts: &[Some(&view_layout)],
            immediate_size: 0,
        });
        let solid_buffers = [Some(wgpu::VertexBufferLayout {
            array_stride: std::mem::size_of::<SolidVertex>() as u64,
            step_mode: wgpu::VertexStepMode::Vertex,
            attributes: &wgpu::vertex_attr_array![0 => Float32x3, 1 => Float32x3, 2 => Float32x4],
        })];
        let mark_buffers = [Some(wgpu::VertexBufferLayout {
            array_stride: std::mem::size_of::<MarkCorner>() as u64,
            step_mode: wgpu::VertexStepMode::Vertex,
            attributes: &wgpu::vertex_attr_array![
                0 => Float32x2, 1 => Float32x3, 2 => Float32x3,
                3 => Float32x2, 4 => Float32x4, 5 => Uint32
            ],
        })];
        let ball_buffers = [Some(wgpu::VertexBufferLayout {
            array_stride: std::mem::size_of::<BallCorner>() as u64,
            step_mode: wgpu::VertexStepMode::Vertex,
            attributes: &wgpu::vertex_attr_array![
                0 => Float32x2, 1 => Float32x3, 2 => Float32, 3 => Float32x4
            ],
        })];
        let depth = |write: bool| wgpu::DepthStencilState {
            format: DEPTH_FORMAT,
            depth_write_enabled: Some(write),
            depth_compare: Some(wgpu::CompareFunction::LessEqual),
            stencil: wgpu::StencilState::default(),
            bias: wgpu::DepthBiasState::default(),
        };
        let pipeline = |label, vertex_entry, fragment_entry, buffers, blend, write| {
            create_pipeline(
                device,
                PipelineSpec {
                    label,
                    layout: &layout,
                    module: &module,
                    format,
                    vertex_buffers: buffers,
                    vertex_entry,
                    fragment_entry,
                    blend,
                    depth_stencil: Some(depth(write)),
                    sample_count: samples,
                },
            )
        };
        let blend = Some(wgpu::BlendState::ALPHA_BLENDING);
        let solids = pipeline(
            "scene3d solids",
            "vs_solid",
            "fs_solid",
            &solid_buffers,
            None,
            true,
        );
        // See-through and screen-space marks test depth but don't write it, so what lies
        // behind them still shows through.
        let ghosts = pipeline(
            "scene3d ghosts",
            "vs_solid",
            "fs_solid",
            &solid_buffers,
            blend,
            false,
        );
        let balls = pipeline(
            "scene3d balls",
            "vs_ball",
            "fs_ball",
            &ball_buffers,
            None,
            true,
        );
        let marks = pipeline(
            "scene3d marks",
            "vs_mark",
            "fs_mark",
            &mark_buffers,
            blend,
            false,
        );
        let blit_layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("scene3d blit"),
            entries: &[wgpu::BindGroupLayoutEntry {
                binding: 0,
                visibility: wgpu::ShaderStages::FRAGMENT,
                ty: wgpu::BindingType::Texture {
                    sample_type: wgpu::TextureSampleType::Float { filterable: false },
                    view_dimension: wgpu::TextureViewDimension::D2,
                    multisampled: false,
                },
                count: None,
            }],
        });
        let blit_pipeline_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("scene3d blit"),
            bind_group_layouts: &[Some(&blit_layout)],
            immediate_size: 0,
        });
        let blit = create_pipeline(
            device,
            PipelineSpec {
                label: "scene3d blit",
                layout: &blit_pipeline_layout,
                module: &blit_module,
                format,
                vertex_buffers: &[],
                vertex_entry: "vs_blit",
                fragment_entry: "fs_blit",
                blend: None,
                depth_stencil: None,
                sample_count: 1,
            },
        );
        Self {
            solids,
            ghosts,
            balls,
            marks,
            blit,
            view_layout,
            blit_layout,
            format,
            offer_pictures: std::env::var_os(DRAW_PICTURES_ENV).is_none(),
            samples,
            views: HashMap::new(),
            frame: u64::MAX,
            pictures_drawn: 0,
        }
    }

    /// How many times a 3-D view's picture has been drawn rather than kept.
    pub fn pictures_drawn(&self) -> u64 {
        self.pictures_drawn
    }

    fn targets(
        &self,
        device: &wgpu::Device,
        size_px: [u32; 2],
        reuse: Option<ViewTargets>,
    ) -> ViewTargets {
        let texture = |label, format, samples, usage| {
            device.create_texture(&wgpu::TextureDescriptor {
                label: Some(label),
                size: wgpu::Extent3d {
                    width: size_px[0],
                    height: size_px[1],
                    depth_or_array_layers: 1,
                },
                mip_level_count: 1,
                sample_count: samples,
                dimension: wgpu::TextureDimension::D2,
                format,
                usage,
                view_formats: &[],
            })
        };
        let view = |texture: &wgpu::Texture| texture.create_view(&Default::default());
        let attachment = wgpu::TextureUsages::RENDER_ATTACHMENT;
        // Drawn into the frame by `paint`, or copied into it where the painter can.
        let picture_texture = texture(
            "scene3d picture",
            self.format,
            1,
            attachment | wgpu::TextureUsages::TEXTURE_BINDING | wgpu::TextureUsages::COPY_SRC,
        );
        let picture = view(&picture_texture);
        let multisampled = (self.samples > 1).then(|| {
            view(&texture(
                "scene3d msaa",
                self.format,
                self.samples,
                attachment,
            ))
        });
        let depth = view(&texture(
            "scene3d depth",
            DEPTH_FORMAT,
            self.samples,
            attachment,
        ));
        let blit_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("scene3d blit"),
            layout: &self.blit_layout,
            entries: &[wgpu::BindGroupEntry {
                binding: 0,
                resource: wgpu::BindingResource::TextureView(&picture),
            }],
        });
        // Buffers outlive a resize.
        let (uniform, solids, balls, marks, quad_indices) = match reuse {
            Some(old) => (
                old.uniform,
                old.solids,
                old.balls,
                old.marks,
                old.quad_indices,
            ),
            None => {
                let uniform = UniformBinding::with_layout(
                    device,
                    "scene3d view",
                    std::mem::size_of::<ViewUniform>() as u64,
                    &self.view_layout,
                );
                let vertex = wgpu::BufferUsages::VERTEX;
                (
                    uniform,
                    GrowingBuffer::new(device, "scene3d solids", vertex),
                    GrowingBuffer::new(device, "scene3d balls", vertex),
                    GrowingBuffer::new(device, "scene3d marks", vertex),
                    GrowingBuffer::new(device, "scene3d mark indices", wgpu::BufferUsages::INDEX),
                )
            }
        };
        ViewTargets {
            size_px,
            multisampled,
            depth,
            blit_group,
            uniform,
            solids,
            balls,
            marks,
            quad_indices,
            counts: [0; 4],
            picture,
            picture_texture,
            shown: None,
            last_frame: 0,
        }
    }
}

/// One 3-D view's paint callback: `scene` seen by `camera` fills the callback's rectangle.
pub struct Scene3dCallback {
    pub scene: Scene3d,
    pub camera: Camera,
    /// The rectangle painted, in points: the view's targets are sized from it.
    pub rect: egui::Rect,
    /// Tells views apart across frames (each keeps its targets); must be unique per frame.
    pub view_id: u64,
    /// Must change every frame, so targets of views no longer drawn are dropped.
    pub frame: u64,
}

impl egui_wgpu::CallbackTrait for Scene3dCallback {
    fn prepare(
        &self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        screen: &egui_wgpu::ScreenDescriptor,
        encoder: &mut wgpu::CommandEncoder,
        resources: &mut egui_wgpu::CallbackResources,
    ) -> Vec<wgpu::CommandBuffer> {
        let Some(res) = resources.get_mut::<Scene3dResources>() else {
            return Vec::new();
        };
        if res.frame != self.frame {
            // A view not drawn last frame (compare mode turned off) gives its targets back.
            let frame = self.frame;
            res.views
                .retain(|_, v| v.last_frame.wrapping_add(1) >= frame && v.last_frame <= frame);
            res.frame = frame;
        }
        let ppp = screen.pixels_per_point;
        let max_side = device.limits().max_texture_dimension_2d;
        // Rounded as egui-wgpu rounds the viewport it paints into, so pixels map one to one.
        let span = |lo: f32, hi: f32| ((hi * ppp).round() - (lo * ppp).round()).max(1.0) as u32;
        let size_px = [
            span(self.rect.min.x, self.rect.max.x),
            span(self.rect.min.y, self.rect.max.y),
        ]
        .map(|s| s.clamp(1, max_side));
        let old = res.views.remove(&self.view_id);
        let mut view = match old {
            Some(v) if v.size_px == size_px => v,
            other => res.targets(device, size_px, other),
        };
        view.last_frame = self.frame;

        let aspect = f64::from(self.rect.width() / self.rect.height().max(1.0));
        let vp = self.camera.view_projection(aspect);
        let (right, up) = self.camera.right_up();
        let toward_eye = self.camera.backward();
        // A light from above the camera's left shoulder.
        let light = (-0.35 * right + 0.55 * up + 0.75 * toward_eye).normalize();
        let mut view_projection = [[0.0f32; 4]; 4];
        for (c, column) in view_projection.iter_mut().enumerate() {
            for (r, v) in column.iter_mut().enumerate() {
                *v = vp[(r, c)] as f32;
            }
        }
        let unit = |v: nalgebra::Vector3<f64>| [v.x as f32, v.y as f32, v.z as f32, 0.0];
        let uniform = ViewUniform {
            view_projection,
            right: unit(right),
            up: unit(up),
            toward_eye: unit(toward_eye),
            light: unit(light),
            size_points: [self.rect.width(), self.rect.height()],
            pixels_per_point: ppp,
            _pad: 0.0,
        };
        // A view whose scene, camera and size are as last drawn keeps its picture: a paused or
        // slow learner's 3-D view then costs only its copy into the frame.
        if view
            .shown
            .as_ref()
            .is_some_and(|(u, scene)| *u == uniform && *scene == self.scene)
        {
            res.views.insert(self.view_id, view);
            return Vec::new();
        }
        queue.write_buffer(&view.uniform.buffer, 0, bytemuck::bytes_of(&uniform));

        let solids: Vec<SolidVertex> = self
            .scene
            .solids
            .iter()
            .chain(&self.scene.ghosts)
            .copied()
            .collect();
        let corners: Vec<MarkCorner> = self
            .scene
            .marks
            .iter()
            .flat_map(|&mark| CORNERS.map(|corner| MarkCorner { corner, mark }))
            .collect();
        let ball_corners: Vec<BallCorner> = self
            .scene
            .balls
            .iter()
            .flat_map(|&ball| CORNERS.map(|corner| BallCorner { corner, ball }))
            .collect();
        // One index list serves both: the balls' squares and the marks' quads.
        let quads = self.scene.marks.len().max(self.scene.balls.len()) as u32;
        let indices: Vec<u32> = (0..quads)
            .flat_map(|q| [0, 1, 2, 2, 1, 3].map(|i| 4 * q + i))
            .collect();
        let fits = view
            .solids
            .write(device, queue, bytemuck::cast_slice(&solids))
            && view
                .balls
                .write(device, queue, bytemuck::cast_slice(&ball_corners))
            && view
                .marks
                .write(device, queue, bytemuck::cast_slice(&corners))
            && view
                .quad_indices
                .write(device, queue, bytemuck::cast_slice(&indices));
        // A scene no buffer can hold is left out whole rather than drawn in part.
        view.counts = if fits {
            [
                self.scene.solids.len() as u32,
                self.scene.ghosts.len() as u32,
                6 * self.scene.balls.len() as u32,
                6 * self.scene.marks.len() as u32,
            ]
        } else {
            [0; 4]
        };

        // The clear colour is what the target stores; an sRGB target stores linear values.
        let [r, g, b, a] = style::BACKGROUND;
        let [r, g, b] = [r, g, b].map(|c| {
            f64::from(if res.format.is_srgb() {
                egui::ecolor::linear_from_gamma(c)
            } else {
                c
            })
        });
        let a = f64::from(a);
        // A multisampled target is only needed until it is resolved into the picture.
        let (attachment, resolve, store) = match &view.multisampled {
            Some(ms) => (ms, Some(&view.picture), wgpu::StoreOp::Discard),
            None => (&view.picture, None, wgpu::StoreOp::Store),
        };
        {
            let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
                label: Some("scene3d"),
                color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                    view: attachment,
                    depth_slice: None,
                    resolve_target: resolve,
                    ops: wgpu::Operations {
                        load: wgpu::LoadOp::Clear(wgpu::Color { r, g, b, a }),
                        store,
                    },
                })],
                depth_stencil_attachment: Some(wgpu::RenderPassDepthStencilAttachment {
                    view: &view.depth,
                    depth_ops: Some(wgpu::Operations {
                        load: wgpu::LoadOp::Clear(1.0),
                        store: wgpu::StoreOp::Discard,
                    }),
                    stencil_ops: None,
                }),
                ..Default::default()
            });
            pass.set_bind_group(0, &view.uniform.bind_group, &[]);
            // Opaque first (tubes, balls), then what blends over them (ghosts, marks).
            let [solid, ghost, ball, mark] = view.counts;
            pass.set_index_buffer(
                view.quad_indices.buffer.slice(..),
                wgpu::IndexFormat::Uint32,
            );
            if solid > 0 {
                pass.set_vertex_buffer(0, view.solids.buffer.slice(..));
                pass.set_pipeline(&res.solids);
                pass.draw(0..solid, 0..1);
            }
            if ball > 0 {
                pass.set_pipeline(&res.balls);
                pass.set_vertex_buffer(0, view.balls.buffer.slice(..));
                pass.draw_indexed(0..ball, 0, 0..1);
            }
            if ghost > 0 {
                pass.set_vertex_buffer(0, view.solids.buffer.slice(..));
                pass.set_pipeline(&res.ghosts);
                pass.draw(solid..solid + ghost, 0..1);
            }
            if mark > 0 {
                pass.set_pipeline(&res.marks);
                pass.set_vertex_buffer(0, view.marks.buffer.slice(..));
                pass.draw_indexed(0..mark, 0, 0..1);
            }
        }
        view.shown = Some((uniform, self.scene.clone()));
        res.pictures_drawn += 1;
        res.views.insert(self.view_id, view);
        Vec::new()
    }

    fn paint(
        &self,
        _info: egui::PaintCallbackInfo,
        pass: &mut wgpu::RenderPass<'static>,
        resources: &egui_wgpu::CallbackResources,
    ) {
        let Some(res) = resources.get::<Scene3dResources>() else {
            return;
        };
        let Some(view) = res.views.get(&self.view_id) else {
            return;
        };
        // egui-wgpu has set the viewport to this callback's rectangle.
        pass.set_pipeline(&res.blit);
        pass.set_bind_group(0, &view.blit_group, &[]);
        pass.draw(0..3, 0..1);
    }

    fn picture<'a>(
        &self,
        resources: &'a egui_wgpu::CallbackResources,
    ) -> Option<&'a wgpu::Texture> {
        let res = resources.get::<Scene3dResources>()?;
        let view = res
            .views
            .get(&self.view_id)
            .filter(|_| res.offer_pictures)?;
        Some(&view.picture_texture)
    }
}
