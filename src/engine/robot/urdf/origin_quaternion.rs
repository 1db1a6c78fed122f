//! Joint origins given as `quat_xyzw` (URDF 1.1), which urdf-rs turns into `rpy` after
//! normalising the quaternion with its plain norm: a NaN, a zero quaternion, and one whose
//! squared norm overflows or underflows all came out as the identity rotation.

use super::error::UrdfError;
use super::scan::Scan;

/// Refuses a joint quaternion holding a NaN or an infinity, or the zero quaternion, and turns
/// one too large or too small for urdf-rs's normalising into the rotation it stands for.
pub(super) fn check_quaternions(
    robot: &mut urdf_rs::Robot,
    scanned: &Scan,
) -> Result<(), UrdfError> {
    for (j, quat) in &scanned.joint_quaternions {
        let Some(joint) = robot.joints.get_mut(*j) else {
            continue;
        };
        // urdf-rs has read these as four numbers.
        let values: Vec<f64> = quat
            .split_whitespace()
            .filter_map(|v| v.parse().ok())
            .collect();
        let Ok(q) = <[f64; 4]>::try_from(values) else {
            continue;
        };
        if !q.iter().all(|v| v.is_finite()) {
            return Err(UrdfError::NonFinite(format!(
                "the origin quat_xyzw of joint {:?}",
                joint.name
            )));
        }
        let largest = q.iter().fold(0.0f64, |m, c| m.max(c.abs()));
        if largest == 0.0 {
            return Err(UrdfError::ZeroQuaternion(joint.name.clone()));
        }
        let norm_squared: f64 = q.iter().map(|c| c * c).sum();
        if !norm_squared.is_finite() || norm_squared < f64::MIN_POSITIVE {
            joint.origin.rpy = urdf_rs::Vec3(rpy_of(q.map(|c| c / largest)));
        }
    }
    Ok(())
}

/// Roll, pitch and yaw of a quaternion whose largest component is ±1, as urdf-rs computes
/// them (after urdfdom's `Rotation::getRPY`).
fn rpy_of(q: [f64; 4]) -> [f64; 3] {
    let norm = q.iter().map(|c| c * c).sum::<f64>().sqrt();
    let [x, y, z, w] = q.map(|c| c / norm);
    let sin_pitch = -2.0 * (x * z - w * y);
    if sin_pitch <= -0.99999 {
        [0.0, -std::f64::consts::FRAC_PI_2, 2.0 * x.atan2(-y)]
    } else if sin_pitch >= 0.99999 {
        [0.0, std::f64::consts::FRAC_PI_2, 2.0 * (-x).atan2(y)]
    } else {
        let (sqx, sqy, sqz, sqw) = (x * x, y * y, z * z, w * w);
        [
            (2.0 * (y * z + w * x)).atan2(sqw - sqx - sqy + sqz),
            sin_pitch.asin(),
            (2.0 * (x * y + w * z)).atan2(sqw + sqx - sqy - sqz),
        ]
    }
}
