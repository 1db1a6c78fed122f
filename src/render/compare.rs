//! Image comparison for golden-image tests, in the manner of wgpu's test harness: a pixel
//! differs when any channel is off by more than a tolerance that absorbs rasterizer
//! differences (anti-aliased edges on lavapipe versus llvmpipe); a comparison fails when more
//! than a small share of pixels differ. A failure writes the actual image and a difference
//! image next to the reference, so a person can look.

use std::path::{Path, PathBuf};

use image::{Rgba, RgbaImage};

/// Largest per-channel difference (0–255) that still counts as the same pixel.
pub const CHANNEL_TOLERANCE: u8 = 40;
/// Largest share of differing pixels a matching image may have.
pub const MAX_DIFFERING_SHARE: f64 = 2e-4;

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Comparison {
    pub differing_pixels: usize,
    pub differing_share: f64,
    pub largest_channel_difference: u8,
}

impl Comparison {
    pub fn matches(&self) -> bool {
        self.differing_share <= MAX_DIFFERING_SHARE
    }
}

/// Compares two images of the same size.
pub fn compare(expected: &RgbaImage, actual: &RgbaImage) -> Result<Comparison, String> {
    if expected.dimensions() != actual.dimensions() {
        return Err(format!(
            "size {:?} differs from the reference's {:?}",
            actual.dimensions(),
            expected.dimensions()
        ));
    }
    let mut differing_pixels = 0;
    let mut largest = 0;
    for (a, b) in expected.pixels().zip(actual.pixels()) {
        let d = channel_difference(a, b);
        largest = largest.max(d);
        if d > CHANNEL_TOLERANCE {
            differing_pixels += 1;
        }
    }
    let total = (expected.width() * expected.height()) as f64;
    Ok(Comparison {
        differing_pixels,
        differing_share: differing_pixels as f64 / total,
        largest_channel_difference: largest,
    })
}

fn channel_difference(a: &Rgba<u8>, b: &Rgba<u8>) -> u8 {
    a.0.iter()
        .zip(&b.0)
        .map(|(x, y)| x.abs_diff(*y))
        .max()
        .unwrap_or(0)
}

/// Differing pixels in red over a faded copy of the reference.
pub fn difference_image(expected: &RgbaImage, actual: &RgbaImage) -> RgbaImage {
    RgbaImage::from_fn(expected.width(), expected.height(), |x, y| {
        let (a, b) = (expected.get_pixel(x, y), actual.get_pixel(x, y));
        if channel_difference(a, b) > CHANNEL_TOLERANCE {
            Rgba([255, 0, 0, 255])
        } else {
            let grey = (a.0[0] as u16 + a.0[1] as u16 + a.0[2] as u16) / 3;
            let faded = (160 + grey * 95 / 255) as u8;
            Rgba([faded, faded, faded, 255])
        }
    })
}

/// `dir/name-actual.png` and `dir/name-difference.png`.
pub fn failure_paths(reference: &Path) -> (PathBuf, PathBuf) {
    let stem = reference.with_extension("");
    let stem = stem.to_string_lossy();
    (
        PathBuf::from(format!("{stem}-actual.png")),
        PathBuf::from(format!("{stem}-difference.png")),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tolerance_and_share() {
        let a = RgbaImage::from_pixel(100, 100, Rgba([100, 100, 100, 255]));
        let mut b = a.clone();
        b.put_pixel(0, 0, Rgba([100 + CHANNEL_TOLERANCE, 100, 100, 255]));
        assert!(compare(&a, &b).expect("same size").differing_pixels == 0);
        for x in 0..3 {
            b.put_pixel(x, 1, Rgba([255, 100, 100, 255]));
        }
        let c = compare(&a, &b).expect("same size");
        assert_eq!(c.differing_pixels, 3);
        assert!(!c.matches(), "3 of 10 000 pixels is over the share");
        assert!(compare(&a, &RgbaImage::new(10, 10)).is_err());
        assert_eq!(difference_image(&a, &b).get_pixel(1, 1).0, [255, 0, 0, 255]);
    }
}
