//! How many threads a software rasterizer may use beside the window.
//!
//! Mesa's llvmpipe and lavapipe (the adapters of machines without a GPU) start one rasterizer
//! thread per core by default. Beside a learner that keeps a core busy, those threads and the
//! learner take turns on the same cores: on two cores the learner then ran at about 75% of its
//! `babble bench` speed. Drawing on the render thread itself (no rasterizer threads) leaves the
//! learner its core and costs the window nothing there. GPU drivers ignore the setting.

/// Mesa's setting for the number of rasterizer threads (0: draw on the submitting thread).
pub const MESA_RASTER_THREADS_VAR: &str = "LP_NUM_THREADS";

/// Rasterizer threads that leave one core to the render thread and one to each learner.
pub fn raster_threads(cores: usize, learners: usize) -> usize {
    cores.saturating_sub(1 + learners)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_learner_and_the_render_thread_keep_a_core() {
        assert_eq!(raster_threads(2, 1), 0);
        assert_eq!(raster_threads(1, 1), 0);
        assert_eq!(raster_threads(8, 1), 6);
        assert_eq!(raster_threads(8, 2), 5);
    }
}
