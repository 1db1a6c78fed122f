//! A 3-D scene in metres, with no GPU in it: shaded solids (tubes as triangles, spheres as squares
//! shaded round), and lines and markers whose widths are in screen points. Built from a snapshot by
//! `views::workspace3d` and drawn by `scene3d::draw`.

use bytemuck::{Pod, Zeroable};

use crate::render::style::Rgba;

/// One vertex of a shaded solid.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Pod, Zeroable)]
pub struct SolidVertex {
    pub position_m: [f32; 3],
    pub normal: [f32; 3],
    /// sRGB with straight alpha.
    pub colour: [f32; 4],
}

/// What a [`Mark`] is; the numbers are the shader's `MARK_*` constants.
#[repr(u32)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MarkShape {
    /// A line from `a` to `b` with round caps, `size_pt` wide; a disc when `a == b`.
    Line = 0,
    /// A ring of radius `size_pt`, `ring_pt` wide, at `a`.
    Ring = 1,
    /// An × at `a`, its arms `size_pt` long, `ring_pt` wide.
    Cross = 3,
}

/// A line or marker, depth-tested at its place in the scene but drawn at a width in points.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Pod, Zeroable)]
pub struct Mark {
    pub a_m: [f32; 3],
    pub b_m: [f32; 3],
    /// Half the line width, a ring's radius or a cross's arm, in points.
    pub size_pt: f32,
    /// A ring's or a cross's stroke width, in points.
    pub ring_pt: f32,
    pub colour: [f32; 4],
    pub shape: u32,
}

/// An opaque sphere, drawn as one square facing the camera that its fragment shader shades and
/// gives depth: a software rasterizer pays per triangle, and a tessellated sphere has hundreds.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Pod, Zeroable)]
pub struct Ball {
    pub centre_m: [f32; 3],
    pub radius_m: f32,
    pub colour: [f32; 4],
}

#[derive(Clone, Debug, Default, PartialEq)]
pub struct Scene3d {
    /// Opaque triangles, three vertices each.
    pub solids: Vec<SolidVertex>,
    /// See-through triangles, drawn after the opaque ones.
    pub ghosts: Vec<SolidVertex>,
    pub balls: Vec<Ball>,
    pub marks: Vec<Mark>,
}

/// Sides of a tube: round enough at a few hundred pixels, few triangles for a software
/// rasterizer.
const TUBE_SIDES: usize = 8;

fn f32s(p: [f64; 3]) -> [f32; 3] {
    p.map(|v| v as f32)
}

fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

fn unit(v: [f64; 3]) -> Option<[f64; 3]> {
    let n = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
    (n > 1e-12 && n.is_finite()).then(|| v.map(|x| x / n))
}

impl Scene3d {
    fn target(&mut self, colour: Rgba) -> &mut Vec<SolidVertex> {
        if colour[3] < 1.0 {
            &mut self.ghosts
        } else {
            &mut self.solids
        }
    }

    /// A cylinder of `radius_m` from `a` to `b` (no caps: joints put spheres there).
    pub fn tube(&mut self, a: [f64; 3], b: [f64; 3], radius_m: f64, colour: Rgba) {
        let Some(axis) = unit(sub(b, a)) else {
            return;
        };
        // Any vector not along the axis gives the tube's cross-section.
        let helper = if axis[2].abs() < 0.9 {
            [0.0, 0.0, 1.0]
        } else {
            [1.0, 0.0, 0.0]
        };
        let (Some(u), out) = (unit(cross(axis, helper)), self.target(colour)) else {
            return;
        };
        let v = cross(axis, u);
        let ring = |k: usize| {
            let t = std::f64::consts::TAU * k as f64 / TUBE_SIDES as f64;
            [0, 1, 2].map(|i| t.cos() * u[i] + t.sin() * v[i])
        };
        let vertex = |centre: [f64; 3], n: [f64; 3]| SolidVertex {
            position_m: f32s([0, 1, 2].map(|i| centre[i] + radius_m * n[i])),
            normal: f32s(n),
            colour,
        };
        for k in 0..TUBE_SIDES {
            let (n0, n1) = (ring(k), ring(k + 1));
            let quad = [
                vertex(a, n0),
                vertex(b, n0),
                vertex(b, n1),
                vertex(a, n0),
                vertex(b, n1),
                vertex(a, n1),
            ];
            out.extend_from_slice(&quad);
        }
    }

    pub fn sphere(&mut self, centre: [f64; 3], radius_m: f64, colour: Rgba) {
        if centre.iter().all(|v| v.is_finite()) && radius_m > 0.0 {
            self.balls.push(Ball {
                centre_m: f32s(centre),
                radius_m: radius_m as f32,
                colour: [colour[0], colour[1], colour[2], 1.0],
            });
        }
    }

    fn mark(
        &mut self,
        a: [f64; 3],
        b: [f64; 3],
        size_pt: f32,
        ring_pt: f32,
        colour: Rgba,
        shape: MarkShape,
    ) {
        self.marks.push(Mark {
            a_m: f32s(a),
            b_m: f32s(b),
            size_pt,
            ring_pt,
            colour,
            shape: shape as u32,
        });
    }

    pub fn line(&mut self, a: [f64; 3], b: [f64; 3], width_pt: f32, colour: Rgba) {
        self.mark(a, b, 0.5 * width_pt, 0.0, colour, MarkShape::Line);
    }

    pub fn disc(&mut self, centre: [f64; 3], radius_pt: f32, colour: Rgba) {
        self.mark(centre, centre, radius_pt, 0.0, colour, MarkShape::Line);
    }

    pub fn ring(&mut self, centre: [f64; 3], radius_pt: f32, width_pt: f32, colour: Rgba) {
        self.mark(centre, centre, radius_pt, width_pt, colour, MarkShape::Ring);
    }

    pub fn cross(&mut self, centre: [f64; 3], arm_pt: f32, width_pt: f32, colour: Rgba) {
        self.mark(centre, centre, arm_pt, width_pt, colour, MarkShape::Cross);
    }

    pub fn is_empty(&self) -> bool {
        self.solids.is_empty()
            && self.ghosts.is_empty()
            && self.balls.is_empty()
            && self.marks.is_empty()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn solids_are_whole_triangles_on_their_surface() {
        let mut scene = Scene3d::default();
        scene.tube([0.0; 3], [0.0, 0.0, 1.0], 0.1, [0.0, 0.0, 0.0, 1.0]);
        scene.tube([0.0; 3], [1.0, 0.0, 0.0], 0.1, [0.0, 0.0, 0.0, 0.5]);
        scene.sphere([1.0, 0.0, 0.0], 0.2, [0.0, 0.0, 0.0, 1.0]);
        assert_eq!(scene.solids.len(), 6 * TUBE_SIDES);
        assert_eq!(scene.ghosts.len(), 6 * TUBE_SIDES);
        assert_eq!(scene.balls.len(), 1);
        for v in &scene.solids {
            let r = (v.position_m[0].powi(2) + v.position_m[1].powi(2)).sqrt();
            assert!((r - 0.1).abs() < 1e-6, "{v:?}");
        }
        // A tube of no length and a sphere at infinity draw nothing.
        let mut empty = Scene3d::default();
        empty.tube([1.0; 3], [1.0; 3], 0.1, [0.0; 4]);
        empty.sphere([f64::NAN; 3], 0.1, [0.0, 0.0, 0.0, 1.0]);
        assert!(empty.is_empty());
    }
}
