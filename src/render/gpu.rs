//! Finding a GPU, or a software rasterizer, for drawing without a window.
//!
//! Order of preference: a real GPU; then Vulkan lavapipe; then GL llvmpipe. `WGPU_BACKEND`
//! (vulkan, gl, ...) restricts the backends searched, as in wgpu's own examples.

/// Which adapter to use.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum AdapterChoice {
    /// The best adapter found, software ones last.
    #[default]
    Auto,
    /// Only Vulkan adapters (a GPU or lavapipe).
    Vulkan,
    /// Only GL adapters (a GPU or llvmpipe).
    Gl,
}

impl std::str::FromStr for AdapterChoice {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        match s {
            "auto" => Ok(Self::Auto),
            "vulkan" => Ok(Self::Vulkan),
            "gl" => Ok(Self::Gl),
            _ => Err(format!("expected auto, vulkan or gl, got `{s}`")),
        }
    }
}

#[derive(Debug, thiserror::Error)]
pub enum GpuError {
    #[error(
        "no GPU or software adapter found{searched}; install Mesa's software rasterizers \
         (Debian/Ubuntu: apt-get install mesa-vulkan-drivers libvulkan1 libegl1 libgl1-mesa-dri)"
    )]
    NoAdapter { searched: String },
    #[error(
        "WGPU_BACKEND={value} names no graphics backend; use vulkan or gl (also dx12, metal), \
         comma-separated, or unset it"
    )]
    UnknownBackend { value: String },
    #[error("the adapter {adapter} could not open a device: {source}")]
    Device {
        adapter: String,
        source: wgpu::RequestDeviceError,
    },
}

/// A device and queue with no surface.
pub struct Gpu {
    pub device: wgpu::Device,
    pub queue: wgpu::Queue,
    pub info: wgpu::AdapterInfo,
    /// Samples per pixel the 3-D workspace draws with (`scene3d::msaa_samples`).
    pub msaa_samples: u32,
}

impl Gpu {
    pub fn headless(choice: AdapterChoice) -> Result<Self, GpuError> {
        pollster::block_on(Self::headless_async(choice))
    }

    async fn headless_async(choice: AdapterChoice) -> Result<Self, GpuError> {
        // wgpu reads WGPU_BACKEND itself but skips names it does not know, and an empty set
        // would then look like a machine without drivers.
        let from_env = std::env::var("WGPU_BACKEND").ok();
        if let Some(value) = &from_env
            && wgpu::Backends::from_comma_list(value).is_empty()
        {
            return Err(GpuError::UnknownBackend {
                value: value.clone(),
            });
        }
        let mut desc = wgpu::InstanceDescriptor::new_without_display_handle_from_env();
        desc.backends = match choice {
            AdapterChoice::Auto => desc.backends,
            AdapterChoice::Vulkan => wgpu::Backends::VULKAN,
            AdapterChoice::Gl => wgpu::Backends::GL,
        };
        let backends = desc.backends;
        let instance = wgpu::Instance::new(desc);
        let mut adapters = instance.enumerate_adapters(backends).await;
        adapters.sort_by_key(|a| preference(&a.get_info()));
        let Some(adapter) = adapters.into_iter().next() else {
            let searched = match choice {
                AdapterChoice::Auto => from_env
                    .map(|value| format!(" among WGPU_BACKEND={value}"))
                    .unwrap_or_default(),
                AdapterChoice::Vulkan => " for Vulkan".to_string(),
                AdapterChoice::Gl => " for GL".to_string(),
            };
            return Err(GpuError::NoAdapter { searched });
        };
        let info = adapter.get_info();
        let (device, queue) = adapter
            .request_device(&wgpu::DeviceDescriptor {
                label: Some("babble"),
                required_limits: wgpu::Limits::downlevel_webgl2_defaults()
                    .using_resolution(adapter.limits()),
                ..Default::default()
            })
            .await
            .map_err(|source| GpuError::Device {
                adapter: info.name.clone(),
                source,
            })?;
        Ok(Self {
            device,
            queue,
            msaa_samples: crate::render::scene3d::msaa_samples(
                &adapter,
                crate::render::target::TARGET_FORMAT,
            ),
            info,
        })
    }

    /// "name (backend, type)", for logs and headers.
    pub fn describe(&self) -> String {
        format!(
            "{} ({:?}, {:?})",
            self.info.name, self.info.backend, self.info.device_type
        )
    }
}

/// Lower is better: hardware first, then software Vulkan, then software GL.
fn preference(info: &wgpu::AdapterInfo) -> (u8, u8) {
    let kind = match info.device_type {
        wgpu::DeviceType::DiscreteGpu => 0,
        wgpu::DeviceType::IntegratedGpu => 1,
        wgpu::DeviceType::VirtualGpu | wgpu::DeviceType::Other => 2,
        wgpu::DeviceType::Cpu => 3,
    };
    let backend = match info.backend {
        wgpu::Backend::Vulkan => 0,
        wgpu::Backend::Metal | wgpu::Backend::Dx12 => 1,
        wgpu::Backend::Gl => 2,
        _ => 3,
    };
    (kind, backend)
}
