//! The orbit camera of the 3-D workspace: it looks at a point from an azimuth and elevation
//! (degrees) and a distance (metres), z up. Azimuth 0 looks back along −x (the front view: y to
//! the right, z up), azimuth −90 along +y (the side view: x to the right).

use egui::{Pos2, Rect};
use nalgebra::{Matrix4, Point3, Vector3};

/// Vertical field of view, degrees.
pub const FIELD_OF_VIEW_DEG: f64 = 30.0;
/// Elevations stop short of the poles, where orbiting would flip the picture.
pub const MAX_ELEVATION_DEG: f64 = 89.9;

/// Where the camera looks from; the distance, if not given, frames what is shown.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CameraAngle {
    pub azimuth_deg: f64,
    pub elevation_deg: f64,
    pub distance_m: Option<f64>,
}

impl CameraAngle {
    /// Looking back along −x: y to the right, z up.
    pub const FRONT: Self = Self::named(0.0, 0.0);
    /// Looking along +y: x to the right, z up.
    pub const SIDE: Self = Self::named(-90.0, 0.0);
    /// Looking down: x to the right, y up.
    pub const TOP: Self = Self::named(-90.0, MAX_ELEVATION_DEG);
    /// From the front right and above: every axis shows.
    pub const OBLIQUE: Self = Self::named(-35.0, 25.0);

    const fn named(azimuth_deg: f64, elevation_deg: f64) -> Self {
        Self {
            azimuth_deg,
            elevation_deg,
            distance_m: None,
        }
    }

    pub const NAMES: [(&'static str, Self); 4] = [
        ("front", Self::FRONT),
        ("side", Self::SIDE),
        ("top", Self::TOP),
        ("oblique", Self::OBLIQUE),
    ];

    /// The name of a named view ("view" for any other angle).
    pub fn name(self) -> &'static str {
        Self::NAMES
            .iter()
            .find(|(_, a)| *a == self)
            .map_or("view", |(n, _)| n)
    }
}

impl Default for CameraAngle {
    fn default() -> Self {
        Self::OBLIQUE
    }
}

/// What `--camera` accepts, for its error line and help.
pub const CAMERA_HELP: &str = "AZIMUTH,ELEVATION,DISTANCE (degrees, degrees from -90 to 90, \
     metres above 0) or front, side, top, oblique";

impl std::str::FromStr for CameraAngle {
    type Err = String;

    /// `front`, `side`, `top`, `oblique`, or `AZ,EL,DIST`.
    fn from_str(text: &str) -> Result<Self, String> {
        let bad = || format!("`{text}`: expected {CAMERA_HELP}");
        let name = text.trim().to_ascii_lowercase();
        if let Some((_, angle)) = Self::NAMES.iter().find(|(n, _)| *n == name) {
            return Ok(*angle);
        }
        let parts: Vec<f64> = name
            .split(',')
            .map(|p| p.trim().parse::<f64>().map_err(|_| bad()))
            .collect::<Result<_, _>>()?;
        let [azimuth_deg, elevation_deg, distance_m] = parts[..] else {
            return Err(bad());
        };
        let ok = azimuth_deg.is_finite()
            && (-90.0..=90.0).contains(&elevation_deg)
            && distance_m.is_finite()
            && distance_m > 0.0;
        if !ok {
            return Err(bad());
        }
        Ok(Self {
            azimuth_deg,
            elevation_deg: elevation_deg.clamp(-MAX_ELEVATION_DEG, MAX_ELEVATION_DEG),
            distance_m: Some(distance_m),
        })
    }
}

/// How a 3-D view is looked at: from an angle, framing what it shows (headless frames, and
/// the window until the camera is moved), or from a camera the user placed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum CameraChoice {
    Framed(CameraAngle),
    Fixed(Camera),
}

impl Default for CameraChoice {
    fn default() -> Self {
        Self::Framed(CameraAngle::default())
    }
}

impl CameraChoice {
    /// The camera for a view of `aspect` showing `bounds`.
    pub fn camera(&self, bounds: &Bounds3, aspect: f64) -> Camera {
        match self {
            Self::Framed(angle) => Camera::framing(*angle, bounds, aspect),
            Self::Fixed(camera) => *camera,
        }
    }
}

/// An axis-aligned box in metres.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Bounds3 {
    pub min: [f64; 3],
    pub max: [f64; 3],
}

impl Bounds3 {
    pub fn around(points: impl IntoIterator<Item = [f64; 3]>) -> Option<Self> {
        let mut points = points
            .into_iter()
            .filter(|p| p.iter().all(|v| v.is_finite()));
        let first = points.next()?;
        let mut b = Self {
            min: first,
            max: first,
        };
        for p in points {
            b.min = [0, 1, 2].map(|k| b.min[k].min(p[k]));
            b.max = [0, 1, 2].map(|k| b.max[k].max(p[k]));
        }
        Some(b)
    }

    pub fn centre(&self) -> [f64; 3] {
        [0, 1, 2].map(|k| 0.5 * (self.min[k] + self.max[k]))
    }

    /// Half the diagonal: the radius of a sphere holding the box.
    pub fn radius(&self) -> f64 {
        0.5 * (0..3)
            .map(|k| (self.max[k] - self.min[k]).powi(2))
            .sum::<f64>()
            .sqrt()
    }
}

/// A camera in the scene.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Camera {
    pub azimuth_deg: f64,
    pub elevation_deg: f64,
    pub distance_m: f64,
    /// The point looked at, metres.
    pub target_m: [f64; 3],
}

impl Camera {
    /// `angle` looking at the centre of `bounds`, from its distance or from far enough that
    /// the box fits a view of `aspect` (width / height).
    pub fn framing(angle: CameraAngle, bounds: &Bounds3, aspect: f64) -> Self {
        let half_fov = (0.5 * FIELD_OF_VIEW_DEG).to_radians();
        // The narrower of the two fields of view must hold the bounding sphere.
        let half_narrow = if aspect < 1.0 {
            (half_fov.tan() * aspect.max(0.1)).atan()
        } else {
            half_fov
        };
        let radius = bounds.radius().max(0.05);
        Self {
            azimuth_deg: angle.azimuth_deg,
            elevation_deg: angle.elevation_deg,
            distance_m: angle
                .distance_m
                .unwrap_or(1.05 * radius / half_narrow.sin()),
            target_m: bounds.centre(),
        }
    }

    /// Unit vector from the target to the eye.
    pub fn backward(&self) -> Vector3<f64> {
        let (az, el) = (
            self.azimuth_deg.to_radians(),
            self.elevation_deg.to_radians(),
        );
        Vector3::new(el.cos() * az.cos(), el.cos() * az.sin(), el.sin())
    }

    /// Screen right and up in the scene, unit vectors.
    pub fn right_up(&self) -> (Vector3<f64>, Vector3<f64>) {
        let az = self.azimuth_deg.to_radians();
        let right = Vector3::new(-az.sin(), az.cos(), 0.0);
        let up = self.backward().cross(&right);
        (right, up)
    }

    pub fn eye_m(&self) -> [f64; 3] {
        let e = Vector3::from(self.target_m) + self.distance_m * self.backward();
        [e.x, e.y, e.z]
    }

    /// Scene to clip space for a view of `aspect` (width / height), wgpu's depth range 0..1.
    pub fn view_projection(&self, aspect: f64) -> Matrix4<f64> {
        let (right, up) = self.right_up();
        let back = self.backward();
        let eye = Vector3::from(self.eye_m());
        #[rustfmt::skip]
        let view = Matrix4::new(
            right.x, right.y, right.z, -right.dot(&eye),
            up.x, up.y, up.z, -up.dot(&eye),
            back.x, back.y, back.z, -back.dot(&eye),
            0.0, 0.0, 0.0, 1.0,
        );
        let (near, far) = self.depth_range_m();
        let f = 1.0 / (0.5 * FIELD_OF_VIEW_DEG).to_radians().tan();
        #[rustfmt::skip]
        let projection = Matrix4::new(
            f / aspect, 0.0, 0.0, 0.0,
            0.0, f, 0.0, 0.0,
            0.0, 0.0, far / (near - far), near * far / (near - far),
            0.0, 0.0, -1.0, 0.0,
        );
        projection * view
    }

    /// Near and far planes: what lies within the framing sphere, with room to spare.
    fn depth_range_m(&self) -> (f64, f64) {
        (0.02 * self.distance_m, 20.0 * self.distance_m)
    }

    /// Where a scene point lands in `rect` (egui points); None behind the camera.
    pub fn project(&self, p: [f64; 3], rect: Rect) -> Option<Pos2> {
        let aspect = f64::from(rect.width() / rect.height().max(1.0));
        let clip = self.view_projection(aspect) * Point3::from(p).to_homogeneous();
        if clip.w <= 1e-9 {
            return None;
        }
        let (x, y) = (clip.x / clip.w, clip.y / clip.w);
        Some(egui::pos2(
            rect.left() + (0.5 + 0.5 * x as f32) * rect.width(),
            rect.top() + (0.5 - 0.5 * y as f32) * rect.height(),
        ))
    }

    /// Turns the camera about the target by a drag of (dx, dy) points.
    pub fn orbit(&mut self, drag: egui::Vec2) {
        const DEG_PER_POINT: f64 = 0.4;
        self.azimuth_deg = (self.azimuth_deg - DEG_PER_POINT * f64::from(drag.x)) % 360.0;
        self.elevation_deg = (self.elevation_deg + DEG_PER_POINT * f64::from(drag.y))
            .clamp(-MAX_ELEVATION_DEG, MAX_ELEVATION_DEG);
    }

    /// Moves closer by `factor` > 1, away by < 1.
    pub fn zoom(&mut self, factor: f64) {
        if factor.is_finite() && factor > 0.0 {
            self.distance_m = (self.distance_m / factor).clamp(1e-3, 1e3);
        }
    }

    /// Shifts what is looked at so the scene follows a drag of (dx, dy) points in a view
    /// `height_points` tall.
    pub fn pan(&mut self, drag: egui::Vec2, height_points: f32) {
        let (right, up) = self.right_up();
        // Metres per point at the target's depth.
        let scale = 2.0 * self.distance_m * (0.5 * FIELD_OF_VIEW_DEG).to_radians().tan()
            / f64::from(height_points.max(1.0));
        let shift = (-f64::from(drag.x) * right + f64::from(drag.y) * up) * scale;
        for k in 0..3 {
            self.target_m[k] += shift[k];
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rect() -> Rect {
        Rect::from_min_size(egui::pos2(0.0, 0.0), egui::vec2(400.0, 300.0))
    }

    fn cube() -> Bounds3 {
        Bounds3 {
            min: [-0.1, -0.1, -0.1],
            max: [0.1, 0.1, 0.1],
        }
    }

    #[test]
    fn named_angles_show_the_axes_they_promise() {
        let front = Camera::framing(CameraAngle::FRONT, &cube(), 4.0 / 3.0);
        let c = front.project([0.0; 3], rect()).expect("in front");
        assert!(
            (c.x - 200.0).abs() < 1e-3 && (c.y - 150.0).abs() < 1e-3,
            "{c:?}"
        );
        // Front: +y to the right, +z up.
        let y = front.project([0.0, 0.1, 0.0], rect()).expect("visible");
        let z = front.project([0.0, 0.0, 0.1], rect()).expect("visible");
        assert!(y.x > c.x + 10.0 && (y.y - c.y).abs() < 1e-3);
        assert!(z.y < c.y - 10.0 && (z.x - c.x).abs() < 1e-3);
        // Side: +x to the right. Top: +x right, +y up.
        let side = Camera::framing(CameraAngle::SIDE, &cube(), 4.0 / 3.0);
        assert!(side.project([0.1, 0.0, 0.0], rect()).expect("visible").x > c.x + 10.0);
        let top = Camera::framing(CameraAngle::TOP, &cube(), 4.0 / 3.0);
        assert!(top.project([0.1, 0.0, 0.0], rect()).expect("visible").x > c.x + 10.0);
        assert!(top.project([0.0, 0.1, 0.0], rect()).expect("visible").y < c.y - 10.0);
    }

    #[test]
    fn framing_keeps_the_box_inside_the_view() {
        for aspect in [0.5, 1.0, 2.0] {
            let r = Rect::from_min_size(egui::Pos2::ZERO, egui::vec2(300.0 * aspect, 300.0));
            for (_, angle) in CameraAngle::NAMES {
                let camera = Camera::framing(angle, &cube(), f64::from(aspect));
                for corner in 0..8 {
                    let p = [0, 1, 2].map(|k| if corner >> k & 1 == 0 { -0.1 } else { 0.1 });
                    let s = camera.project(p, r).expect("in front");
                    assert!(r.contains(s), "{angle:?} {aspect}: {p:?} at {s:?}");
                }
            }
        }
    }

    #[test]
    fn parses_names_and_numbers_and_refuses_the_rest() {
        assert_eq!("front".parse(), Ok(CameraAngle::FRONT));
        assert_eq!(" Oblique ".parse(), Ok(CameraAngle::OBLIQUE));
        let a: CameraAngle = "30,20,1.5".parse().expect("valid");
        assert_eq!(
            (a.azimuth_deg, a.elevation_deg, a.distance_m),
            (30.0, 20.0, Some(1.5))
        );
        for bad in [
            "", "left", "30,20", "30,20,0", "30,91,1", "30,nan,1", "1,2,3,4", "a,b,c",
        ] {
            let e = bad.parse::<CameraAngle>().expect_err(bad);
            assert!(e.contains("AZIMUTH,ELEVATION,DISTANCE"), "{e}");
        }
    }

    #[test]
    fn orbit_zoom_and_pan_move_the_camera() {
        let mut camera = Camera::framing(CameraAngle::FRONT, &cube(), 1.0);
        let start = camera;
        camera.orbit(egui::vec2(50.0, 0.0));
        assert!(camera.azimuth_deg < start.azimuth_deg);
        camera.orbit(egui::vec2(0.0, 1e6));
        assert_eq!(camera.elevation_deg, MAX_ELEVATION_DEG);
        camera.zoom(2.0);
        assert!((camera.distance_m - start.distance_m / 2.0).abs() < 1e-12);
        let mut panned = start;
        panned.pan(egui::vec2(100.0, 0.0), 300.0);
        // Dragging right moves the scene right: the target moves to the scene's left (−y).
        assert!(panned.target_m[1] < 0.0 && panned.target_m[2].abs() < 1e-12);
    }
}
