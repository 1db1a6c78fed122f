//! An offscreen colour target and its readback into an image, for headless frames and tests.

use image::RgbaImage;

/// The format every view draws into: 8-bit RGBA holding sRGB values directly, so what is read
/// back is what a PNG stores.
pub const TARGET_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8Unorm;

/// The `SRGB_TARGET` pipeline constant of our shaders for a target `format`.
pub fn srgb_constant(format: wgpu::TextureFormat) -> [(&'static str, f64); 1] {
    [("SRGB_TARGET", if format.is_srgb() { 1.0 } else { 0.0 })]
}

#[derive(Debug, thiserror::Error)]
pub enum ReadbackError {
    #[error("the GPU did not finish the frame: {0}")]
    Poll(#[from] wgpu::PollError),
    #[error("the frame could not be read back: {0}")]
    Map(#[from] wgpu::BufferAsyncError),
    #[error("the frame could not be read back: the mapping callback never ran")]
    Lost,
}

pub struct Offscreen {
    pub texture: wgpu::Texture,
    pub view: wgpu::TextureView,
    width: u32,
    height: u32,
    readback: wgpu::Buffer,
    padded_row_bytes: u32,
}

impl Offscreen {
    pub fn new(device: &wgpu::Device, width: u32, height: u32) -> Self {
        let texture = device.create_texture(&wgpu::TextureDescriptor {
            label: Some("babble offscreen"),
            size: wgpu::Extent3d {
                width,
                height,
                depth_or_array_layers: 1,
            },
            mip_level_count: 1,
            sample_count: 1,
            dimension: wgpu::TextureDimension::D2,
            format: TARGET_FORMAT,
            usage: wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::COPY_SRC,
            view_formats: &[],
        });
        let view = texture.create_view(&wgpu::TextureViewDescriptor::default());
        // Buffer rows must be multiples of 256 bytes.
        let padded_row_bytes = (4 * width).div_ceil(wgpu::COPY_BYTES_PER_ROW_ALIGNMENT)
            * wgpu::COPY_BYTES_PER_ROW_ALIGNMENT;
        let readback = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("babble readback"),
            size: u64::from(padded_row_bytes) * u64::from(height),
            usage: wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ,
            mapped_at_creation: false,
        });
        Self {
            texture,
            view,
            width,
            height,
            readback,
            padded_row_bytes,
        }
    }

    pub fn size(&self) -> (u32, u32) {
        (self.width, self.height)
    }

    /// Copies the texture into the readback buffer, appended to `encoder`.
    pub fn copy_out(&self, encoder: &mut wgpu::CommandEncoder) {
        encoder.copy_texture_to_buffer(
            self.texture.as_image_copy(),
            wgpu::TexelCopyBufferInfo {
                buffer: &self.readback,
                layout: wgpu::TexelCopyBufferLayout {
                    offset: 0,
                    bytes_per_row: Some(self.padded_row_bytes),
                    rows_per_image: Some(self.height),
                },
            },
            wgpu::Extent3d {
                width: self.width,
                height: self.height,
                depth_or_array_layers: 1,
            },
        );
    }

    /// Waits for the copy submitted after `copy_out` and returns the pixels.
    pub fn read(&self, device: &wgpu::Device) -> Result<RgbaImage, ReadbackError> {
        let slice = self.readback.slice(..);
        let (sender, receiver) = std::sync::mpsc::channel();
        slice.map_async(wgpu::MapMode::Read, move |result| {
            let _ = sender.send(result);
        });
        device.poll(wgpu::PollType::wait_indefinitely())?;
        receiver.recv().map_err(|_| ReadbackError::Lost)??;
        let mut pixels = Vec::with_capacity((4 * self.width * self.height) as usize);
        {
            let data = slice.get_mapped_range().map_err(|_| ReadbackError::Lost)?;
            for row in data.chunks_exact(self.padded_row_bytes as usize) {
                pixels.extend_from_slice(&row[..(4 * self.width) as usize]);
            }
        }
        self.readback.unmap();
        RgbaImage::from_raw(self.width, self.height, pixels).ok_or(ReadbackError::Lost)
    }
}
