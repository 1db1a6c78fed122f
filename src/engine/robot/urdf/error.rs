//! Why a URDF can't be used, one line per reason.

use crate::engine::text_file::TextFileError;

/// Why a URDF can't be used; each message is one line.
#[derive(Debug, thiserror::Error)]
pub enum UrdfError {
    #[error(transparent)]
    Io(#[from] TextFileError),
    #[error("malformed XML: {0}")]
    MalformedXml(String),
    #[error("not a URDF file: the root element is <{0}>, a URDF's is <robot>")]
    NotUrdf(String),
    #[error("invalid URDF: {0}")]
    Invalid(String),
    #[error("link {0:?} is defined twice; link names must be unique")]
    DuplicateLink(String),
    #[error("joint {0:?} is defined twice; joint names must be unique")]
    DuplicateJoint(String),
    #[error("joint {joint:?} names link {link:?}, which the URDF does not define")]
    UnknownLinkInJoint { joint: String, link: String },
    #[error("link {link:?} has two parent joints, {first:?} and {second:?}; a URDF must be a tree")]
    TwoParents {
        link: String,
        first: String,
        second: String,
    },
    #[error("the URDF has several root links ({0}); it must have exactly one")]
    SeveralRoots(String),
    #[error("kinematic loop through links {0}; a URDF must be a tree")]
    Loop(String),
    #[error("unknown effector link {link:?}; the links are {known}")]
    UnknownEffectorLink { link: String, known: String },
    #[error("unknown {role} joint {name:?}; the movable joints are {known}")]
    UnknownJoint {
        role: &'static str,
        name: String,
        known: String,
    },
    #[error("joint {0:?} is listed twice among the active and frozen joints")]
    RepeatedJoint(String),
    #[error(
        "active joint {joint:?} is {kind}; active joints must be revolute, continuous or prismatic"
    )]
    ActiveKind { joint: String, kind: &'static str },
    #[error(
        "frozen joint {joint:?} is {kind}; only revolute, continuous and prismatic joints can be frozen"
    )]
    FrozenKind { joint: String, kind: &'static str },
    #[error("active joint {0:?} is a mimic joint; babble commands every active joint itself")]
    MimicActive(String),
    #[error(
        "joint {joint:?} between the root and the effector link is {kind}; allowed there: revolute, continuous, prismatic, fixed"
    )]
    UnsupportedOnPath { joint: String, kind: &'static str },
    #[error(
        "joint {0:?} between the root and the effector link is a mimic joint; babble does not support mimic joints there"
    )]
    MimicOnPath(String),
    #[error("non-finite number in {0}; every number must be finite")]
    NonFinite(String),
    #[error("joint {0:?} has a zero axis; its axis must be a non-zero vector")]
    ZeroAxis(String),
    #[error("joint {joint:?} has lower limit {lower} above upper limit {upper}")]
    LowerAboveUpper {
        joint: String,
        lower: f64,
        upper: f64,
    },
    #[error(
        "joint {0:?} has no finite limits (lower < upper); babble learns robots from URDF in normalised joint units, which need them"
    )]
    NoLimits(String),
    #[error("the URDF has several leaf links ({0}); name the effector link")]
    SeveralLeaves(String),
}
