//! `babble.Frame`: a learner's views drawn to an image with no display, by the same headless
//! renderer as `babble render` (a GPU, else Mesa's Vulkan lavapipe, else GL llvmpipe).

use std::sync::Mutex;

use babble::engine::Snapshot;
use babble::render::encoder::encode_png;
use babble::render::{AdapterChoice, FrameOptions, FrameRenderer, Gpu, View};
use numpy::PyArray3;
use numpy::ndarray::Array3;
use pyo3::exceptions::{PyOSError, PyRuntimeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::PyBytes;

/// One renderer for the process, kept between frames: finding an adapter and building the
/// pipelines takes far longer than a frame. A new size makes a new one.
static RENDERER: Mutex<Option<FrameRenderer>> = Mutex::new(None);

/// The smallest and largest side of a frame, pixels (as `babble render --size`).
const MIN_SIDE_PX: u32 = 16;
const MAX_SIDE_PX: u32 = 8192;

/// What `view` names: the whole frame or one view under the header.
pub fn parse_view(view: &str) -> PyResult<Option<View>> {
    match view {
        "frame" => Ok(None),
        "workspace" => Ok(Some(View::Workspace)),
        "joint-space" | "joint_space" => Ok(Some(View::JointSpace)),
        "learning-curve" | "learning_curve" => Ok(Some(View::LearningCurve)),
        _ => Err(PyValueError::new_err(format!(
            "view {view:?}: expected \"frame\", \"workspace\", \"joint-space\" or \"learning-curve\""
        ))),
    }
}

/// `snap` drawn at `width` × `height` with `options`, all views or one `maximised`.
pub fn render(
    snap: &Snapshot,
    options: &FrameOptions,
    maximised: Option<View>,
    (width, height): (u32, u32),
) -> PyResult<PyFrame> {
    let sides = MIN_SIDE_PX..=MAX_SIDE_PX;
    if !sides.contains(&width) || !sides.contains(&height) {
        return Err(PyValueError::new_err(format!(
            "size {width}x{height}: each side is from {MIN_SIDE_PX} to {MAX_SIDE_PX} pixels"
        )));
    }
    let mut cached = RENDERER
        .lock()
        .map_err(|_| PyRuntimeError::new_err("the renderer failed in another thread"))?;
    if cached.as_ref().is_none_or(|r| r.size() != (width, height)) {
        let gpu = match cached.take() {
            Some(renderer) => same_gpu(renderer.gpu()),
            None => Gpu::headless(AdapterChoice::Auto)
                .map_err(|e| PyRuntimeError::new_err(e.to_string()))?,
        };
        let max_side = gpu.device.limits().max_texture_dimension_2d;
        if width > max_side || height > max_side {
            return Err(PyValueError::new_err(format!(
                "size {width}x{height}: this adapter draws at most {max_side} pixels a side"
            )));
        }
        *cached = Some(FrameRenderer::new(gpu, width, height));
    }
    let renderer = cached
        .as_mut()
        .ok_or_else(|| PyRuntimeError::new_err("no renderer"))?;
    let image = renderer
        .render_arranged(snap, options, maximised)
        .map_err(|e| PyRuntimeError::new_err(e.to_string()))?;
    Ok(PyFrame {
        width,
        height,
        rgba: image.into_raw(),
    })
}

/// Another handle on the device and queue of `gpu`.
fn same_gpu(gpu: &Gpu) -> Gpu {
    Gpu {
        device: gpu.device.clone(),
        queue: gpu.queue.clone(),
        info: gpu.info.clone(),
        msaa_samples: gpu.msaa_samples,
    }
}

/// A drawn frame: RGBA pixels, shown by Jupyter as PNG.
#[pyclass(name = "Frame", module = "babble", frozen)]
pub struct PyFrame {
    width: u32,
    height: u32,
    rgba: Vec<u8>,
}

impl PyFrame {
    fn png(&self) -> PyResult<Vec<u8>> {
        let image = image_of(self)?;
        encode_png(&image).map_err(|e| PyRuntimeError::new_err(e.to_string()))
    }
}

fn image_of(frame: &PyFrame) -> PyResult<image::RgbaImage> {
    image::RgbaImage::from_raw(frame.width, frame.height, frame.rgba.clone())
        .ok_or_else(|| PyRuntimeError::new_err("the frame's pixels do not fill it"))
}

#[pymethods]
impl PyFrame {
    #[getter]
    fn width(&self) -> u32 {
        self.width
    }

    #[getter]
    fn height(&self) -> u32 {
        self.height
    }

    /// The pixels: a (height, width, 4) uint8 array, RGBA.
    #[getter]
    fn array<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray3<u8>>> {
        let shape = (self.height as usize, self.width as usize, 4);
        let array = Array3::from_shape_vec(shape, self.rgba.clone())
            .map_err(|e| PyRuntimeError::new_err(e.to_string()))?;
        Ok(PyArray3::from_owned_array(py, array))
    }

    /// numpy.asarray(frame) gives `.array`.
    #[pyo3(signature = (dtype = None, copy = None))]
    fn __array__<'py>(
        &self,
        py: Python<'py>,
        dtype: Option<Bound<'py, PyAny>>,
        copy: Option<bool>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let _ = copy;
        let array = self.array(py)?.into_any();
        match dtype {
            Some(dtype) => array.call_method1("astype", (dtype,)),
            None => Ok(array),
        }
    }

    /// The frame as PNG bytes.
    fn to_png<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyBytes>> {
        let png = py.detach(|| self.png())?;
        Ok(PyBytes::new(py, &png))
    }

    /// What Jupyter shows.
    fn _repr_png_<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyBytes>> {
        self.to_png(py)
    }

    /// Writes the frame as a PNG file.
    fn save(&self, py: Python<'_>, path: std::path::PathBuf) -> PyResult<()> {
        let png = py.detach(|| self.png())?;
        std::fs::write(&path, png)
            .map_err(|e| PyOSError::new_err(format!("cannot write {}: {e}", path.display())))
    }

    fn __repr__(&self) -> String {
        format!("<babble.Frame {}x{}>", self.width, self.height)
    }
}
