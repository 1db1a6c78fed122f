//! Why a URDF can't be used, one line per reason.

use crate::engine::text_file::TextFileError;

/// Why a URDF can't be used; each message is one line.
#[derive(Debug, thiserror::Error)]
pub enum UrdfError {
    /// The URDF file can't be read.
    #[error(transparent)]
    Io(#[from] TextFileError),
    /// The text is not well-formed XML.
    #[error("malformed XML: {0}")]
    MalformedXml(String),
    /// The elements nest deeper than
    /// [`URDF_DEPTH_LIMIT`](super::scan::URDF_DEPTH_LIMIT) levels, the limit given.
    #[error("the URDF has elements nested more than {0} levels deep; at most {0} are allowed")]
    TooDeep(usize),
    /// The text holds more than [`URDF_ELEMENT_LIMIT`](super::scan::URDF_ELEMENT_LIMIT)
    /// elements, the limit given.
    #[error("the URDF has more than {0} elements; at most {0} are allowed")]
    TooManyElements(usize),
    /// The root element is not `<robot>`, or there is no element at all.
    #[error("not a URDF file: the root element is <{0}>, a URDF's is <robot>")]
    NotUrdf(String),
    /// The XML does not describe a robot as urdf-rs reads one (a required element or
    /// attribute is missing or malformed), or the robot has no links.
    #[error("invalid URDF: {0}")]
    Invalid(String),
    /// Two links share a name.
    #[error("link {0:?} is defined twice; link names must be unique")]
    DuplicateLink(String),
    /// Two joints share a name.
    #[error("joint {0:?} is defined twice; joint names must be unique")]
    DuplicateJoint(String),
    #[error("joint {joint:?} names link {link:?}, which the URDF does not define")]
    /// A joint's parent or child names a link the URDF does not define.
    UnknownLinkInJoint {
        /// The joint's name.
        joint: String,
        /// The link name the joint gives.
        link: String,
    },
    /// A link is the child of two joints.
    #[error("link {link:?} has two parent joints, {first:?} and {second:?}; a URDF must be a tree")]
    TwoParents {
        /// The link's name.
        link: String,
        /// The first joint, in file order, with the link as its child.
        first: String,
        /// The second joint with the link as its child.
        second: String,
    },
    /// More than one link has no parent joint.
    #[error("the URDF has several root links ({0}); it must have exactly one")]
    SeveralRoots(String),
    /// Every link has a parent joint, or some links can't be reached from the root.
    #[error("kinematic loop through links {0}; a URDF must be a tree")]
    Loop(String),
    #[error("unknown effector link {link:?}; the links are {known}")]
    /// The [`RobotSpec`](super::RobotSpec)'s effector link is not a link of the URDF.
    UnknownEffectorLink {
        /// The effector link's name as given.
        link: String,
        /// Every link of the URDF, comma-separated.
        known: String,
    },
    /// A joint the [`RobotSpec`](super::RobotSpec) lists as active or frozen is not a joint of
    /// the URDF.
    #[error("unknown {role} joint {name:?}; the movable joints are {known}")]
    UnknownJoint {
        /// "active" or "frozen": the list that names the joint.
        role: &'static str,
        /// The joint's name as given.
        name: String,
        /// The revolute, continuous and prismatic joints of the URDF, comma-separated.
        known: String,
    },
    /// A joint is listed twice among the active joints, twice among the frozen ones, or in both.
    #[error("joint {0:?} is listed twice among the active and frozen joints")]
    RepeatedJoint(String),
    /// A joint listed as active is fixed, floating, planar or spherical.
    #[error(
        "active joint {joint:?} is {kind}; active joints must be revolute, continuous or prismatic"
    )]
    ActiveKind {
        /// The joint's name.
        joint: String,
        /// The joint's URDF type, such as "fixed".
        kind: &'static str,
    },
    /// A joint listed as frozen is fixed, floating, planar or spherical.
    #[error(
        "frozen joint {joint:?} is {kind}; only revolute, continuous and prismatic joints can be frozen"
    )]
    FrozenKind {
        /// The joint's name.
        joint: String,
        /// The joint's URDF type, such as "fixed".
        kind: &'static str,
    },
    /// An active joint, listed or chosen by default, has a `<mimic>` element.
    #[error("active joint {0:?} is a mimic joint; babble commands every active joint itself")]
    MimicActive(String),
    /// A joint on the chain from the root to the effector link is floating, planar or
    /// spherical.
    #[error(
        "joint {joint:?} between the root and the effector link is {kind}; allowed there: revolute, continuous, prismatic, fixed"
    )]
    UnsupportedOnPath {
        /// The joint's name.
        joint: String,
        /// The joint's URDF type: "floating", "planar" or "spherical".
        kind: &'static str,
    },
    /// A joint listed as frozen has a `<mimic>` element: it follows its master instead.
    #[error(
        "frozen joint {joint:?} is a mimic joint; it follows joint {master:?}, which can be frozen instead"
    )]
    FrozenMimic {
        /// The joint's name.
        joint: String,
        /// The joint its `<mimic>` names.
        master: String,
    },
    /// A `<mimic>` names a joint the URDF does not define.
    #[error("joint {joint:?} mimics joint {master:?}, which the URDF does not define")]
    UnknownMimicMaster {
        /// The mimic joint's name.
        joint: String,
        /// The name its `<mimic>` gives.
        master: String,
    },
    /// A `<mimic>` names a joint that does not move.
    #[error(
        "joint {joint:?} mimics joint {master:?}, which is {kind}; a mimic joint's master must be revolute, continuous or prismatic"
    )]
    MimicMasterKind {
        /// The mimic joint's name.
        joint: String,
        /// Its master's name.
        master: String,
        /// The master's URDF type, such as "fixed".
        kind: &'static str,
    },
    /// Mimic joints follow one another round in a circle.
    #[error(
        "joint {joint:?} follows itself through a cycle of mimic joints ({cycle}); a chain of mimic joints must end at a joint that is no mimic"
    )]
    MimicCycle {
        /// A joint on the cycle.
        joint: String,
        /// The joints on the cycle, comma-separated, each followed by its master.
        cycle: String,
    },
    /// The effector point, a frozen value, or a joint's origin (`xyz`, `rpy` or `quat_xyzw`),
    /// axis or limits holds a NaN or an infinity.
    #[error("non-finite number in {0}; every number must be finite")]
    NonFinite(String),
    /// A joint's origin has `quat_xyzw="0 0 0 0"`, which is no rotation.
    #[error(
        "joint {0:?} has the zero quaternion as its origin quat_xyzw; a rotation's quaternion must be non-zero"
    )]
    ZeroQuaternion(String),
    /// A revolute, continuous or prismatic joint's axis is the zero vector.
    #[error("joint {0:?} has a zero axis; its axis must be a non-zero vector")]
    ZeroAxis(String),
    /// A joint's `<limit>` has its lower bound above its upper bound.
    #[error("joint {joint:?} has lower limit {lower} above upper limit {upper}")]
    LowerAboveUpper {
        /// The joint's name.
        joint: String,
        /// The lower limit as written: radians for a revolute joint, metres for a prismatic one.
        lower: f64,
        /// The upper limit as written: radians for a revolute joint, metres for a prismatic one.
        upper: f64,
    },
    /// An active joint, about to be normalised, is continuous, has no `<limit>`, is unbounded,
    /// or has equal lower and upper limits.
    #[error(
        "joint {0:?} has no finite limits (lower < upper); babble learns robots from URDF in normalised joint units, which need them (a continuous joint spans one turn)"
    )]
    NoLimits(String),
    /// No joint is left for the learner to command: `active_joints` is empty, or the URDF has
    /// no revolute, continuous or prismatic joint that is not a mimic joint.
    #[error(
        "{0}; the learner needs at least one active revolute, continuous or prismatic joint to command"
    )]
    NoActiveJoints(String),
    /// No effector link is named and the URDF has more than one leaf link to choose from.
    #[error("the URDF has several leaf links ({0}); name the effector link")]
    SeveralLeaves(String),
}
