//! The 3-D workspace's drawing: a scene with no GPU in it (`scene`), the orbit camera that
//! looks at it (`camera`), and the paint callback that draws it with depth and multisampling
//! into the view's own targets (`draw`). `views::workspace3d` builds the scene from a snapshot.

pub mod camera;
pub mod draw;
pub mod scene;

pub use camera::{Bounds3, Camera, CameraAngle, CameraChoice};
pub use draw::{DRAW_PICTURES_ENV, Scene3dCallback, Scene3dResources, msaa_samples};
pub use scene::Scene3d;
