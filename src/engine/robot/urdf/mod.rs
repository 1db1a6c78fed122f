//! Robots from URDF files: which joints the learner commands, which link carries the effector
//! point, and the checks that make the result a tree babble can drive. Meshes, inertia and
//! dynamics are ignored.
//!
//! - `scan`: a first pass bounding the XML's nesting and size before urdf-rs reads it;
//! - `unused_elements`: what babble does not read (visuals, materials, ...), blanked out so
//!   that urdf-rs can't refuse a robot for it;
//! - `origin_quaternion`: the joints' `quat_xyzw` origins checked;
//! - `parse`: the text read and checked to be one tree of links and joints;
//! - `mimic`: joints that follow another, chains of them resolved;
//! - `load`: [`load_tree`], the tree the learner drives, as a [`RobotSpec`] asks for it;
//! - `built_in`: the robots babble brings along;
//! - `error`: [`UrdfError`], why a URDF can't be used.

pub(crate) mod built_in;
pub(crate) mod error;
pub(crate) mod load;
#[cfg(test)]
mod many_joints_tests;
pub(crate) mod mimic;
#[cfg(test)]
mod mimic_tests;
pub(crate) mod origin_quaternion;
pub(crate) mod parse;
pub(crate) mod scan;
#[cfg(test)]
mod tests;
pub(crate) mod unused_elements;
#[cfg(test)]
mod unused_elements_tests;

pub use built_in::{BUILT_IN_ROBOTS, built_in_spec, built_in_tree, built_in_urdf};
pub use error::UrdfError;
pub use load::{
    RobotSpec, URDF_FILE_LIMIT_BYTES, check_limits_for_normalising, joint_space, load_tree,
    load_tree_file, normalising_limits, normalising_scales, read_urdf_file,
};
pub use parse::{ParsedUrdf, leaf_links, sole_leaf_link};
pub use scan::{URDF_DEPTH_LIMIT, URDF_ELEMENT_LIMIT};
