//! Rigid transforms p ↦ r·p + t, in URDF's convention for a joint's origin.

/// A rigid transform: p ↦ r·p + t.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Affine {
    pub(crate) r: [[f64; 3]; 3],
    pub(crate) t: [f64; 3],
}

impl Affine {
    pub(crate) const IDENTITY: Affine = Affine {
        r: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
        t: [0.0; 3],
    };

    /// Trans(xyz) · Rz(yaw)·Ry(pitch)·Rx(roll), URDF's `<origin>`.
    pub(crate) fn from_origin(xyz: [f64; 3], rpy: [f64; 3]) -> Affine {
        let (sr, cr) = rpy[0].sin_cos();
        let (sp, cp) = rpy[1].sin_cos();
        let (sy, cy) = rpy[2].sin_cos();
        Affine {
            r: [
                [cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
                [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
                [-sp, cp * sr, cp * cr],
            ],
            t: xyz,
        }
    }

    pub(crate) fn rotation(axis: [f64; 3], q_rad: f64) -> Affine {
        // Rodrigues: R = c·I + s·[k]× + (1 − c)·k kᵀ.
        let (s, c) = q_rad.sin_cos();
        let [x, y, z] = axis;
        let v = 1.0 - c;
        Affine {
            r: [
                [c + x * x * v, x * y * v - z * s, x * z * v + y * s],
                [y * x * v + z * s, c + y * y * v, y * z * v - x * s],
                [z * x * v - y * s, z * y * v + x * s, c + z * z * v],
            ],
            t: [0.0; 3],
        }
    }

    pub(crate) fn translation(t: [f64; 3]) -> Affine {
        Affine {
            t,
            ..Affine::IDENTITY
        }
    }

    pub(crate) fn then(&self, other: &Affine) -> Affine {
        let mut out = Affine::IDENTITY;
        for i in 0..3 {
            for j in 0..3 {
                out.r[i][j] = (0..3).map(|k| self.r[i][k] * other.r[k][j]).sum();
            }
        }
        out.t = self.apply(other.t);
        out
    }

    pub(crate) fn apply(&self, p: [f64; 3]) -> [f64; 3] {
        let r = &self.r;
        [
            r[0][0] * p[0] + r[0][1] * p[1] + r[0][2] * p[2] + self.t[0],
            r[1][0] * p[0] + r[1][1] * p[1] + r[1][2] * p[2] + self.t[1],
            r[2][0] * p[0] + r[2][1] * p[1] + r[2][2] * p[2] + self.t[2],
        ]
    }

    pub(crate) fn rotate(&self, v: [f64; 3]) -> [f64; 3] {
        let r = &self.r;
        [
            r[0][0] * v[0] + r[0][1] * v[1] + r[0][2] * v[2],
            r[1][0] * v[0] + r[1][1] * v[1] + r[1][2] * v[2],
            r[2][0] * v[0] + r[2][1] * v[1] + r[2][2] * v[2],
        ]
    }
}
