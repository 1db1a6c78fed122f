//! A first, flat pass over a URDF's XML before urdf-rs reads it: urdf-rs converts the element
//! tree recursively, so the nesting is bounded here first, the joints' `quat_xyzw` origins,
//! which urdf-rs turns into `rpy`, are kept to be checked, and the elements babble does not
//! read are found, to be blanked out.

use quick_xml::events::{BytesStart, Event};

use super::error::UrdfError;
use super::unused_elements::{UnusedElements, is_read};

/// The deepest nesting of elements read, the `<robot>` element being level 1. urdf-rs converts
/// the element tree recursively, and a few thousand levels overflow the stack; real robots
/// nest fewer than 20.
pub const URDF_DEPTH_LIMIT: usize = 256;

/// The most elements read. Real robots have a few thousand; past this, reading would take
/// seconds for nothing a robot needs.
pub const URDF_ELEMENT_LIMIT: usize = 1_000_000;

/// What the first pass keeps for the checks after urdf-rs has read the text.
pub(super) struct Scan {
    /// `quat_xyzw` of each `<origin>` in a `<joint>`, by the joint's position among the
    /// `<robot>`'s joints; only from URDF 1.1 on, as urdf-rs ignores it before.
    pub(super) joint_quaternions: Vec<(usize, String)>,
    /// The elements babble does not read.
    pub(super) unused: UnusedElements,
}

/// Whether the `<robot>`'s `version` is 1.1 or later, read as urdf-rs reads it: a missing or
/// malformed version is 1.0.
fn reads_quaternions(robot: &BytesStart<'_>) -> bool {
    let Some(version) = attribute(robot, "version") else {
        return false;
    };
    let parsed = version
        .trim()
        .split_once('.')
        .and_then(|(major, minor)| Some((major.parse::<u32>().ok()?, minor.parse::<u32>().ok()?)));
    parsed.is_some_and(|v| v >= (1, 1))
}

/// An attribute's value with its references replaced and its tabs and line breaks made spaces
/// (neither changes the numbers in it), or None if absent or unreadable (then
/// urdf-rs reports the mistake).
fn attribute(element: &BytesStart<'_>, name: &str) -> Option<String> {
    let value = element.try_get_attribute(name).ok()??;
    let value = value.normalized_value(quick_xml::XmlVersion::default());
    value.ok().map(|v| v.into_owned())
}

/// Refuses text nesting deeper than [`URDF_DEPTH_LIMIT`] or holding more than
/// [`URDF_ELEMENT_LIMIT`] elements.
pub(super) fn scan(text: &str) -> Result<Scan, UrdfError> {
    let mut reader = quick_xml::Reader::from_str(text);
    // Mismatched end tags are left for urdf-rs to report in its own words.
    reader.config_mut().check_end_names = false;
    reader.config_mut().allow_unmatched_ends = true;
    let mut scan = Scan {
        joint_quaternions: Vec::new(),
        unused: UnusedElements::default(),
    };
    let position = |reader: &quick_xml::Reader<&[u8]>| {
        usize::try_from(reader.buffer_position()).unwrap_or(usize::MAX)
    };
    let (mut depth, mut elements, mut joints) = (0usize, 0usize, 0usize);
    let (mut quaternions, mut in_joint) = (false, false);
    loop {
        let before = position(&reader);
        let (element, opens) = match reader.read_event() {
            Ok(Event::Start(e)) => (e, true),
            Ok(Event::Empty(e)) => (e, false),
            Ok(Event::End(e)) => {
                scan.unused.end(e.name().as_ref(), position(&reader));
                depth = depth.saturating_sub(1);
                continue;
            }
            Ok(Event::Eof) => return Ok(scan),
            Ok(_) => continue,
            Err(e) => {
                // Each element still to come starts with a '<': if they can't exceed the
                // limits, urdf-rs may read on and report the mistake itself.
                let at = usize::try_from(reader.error_position()).unwrap_or(usize::MAX);
                let rest = text.as_bytes().get(at..).unwrap_or_default();
                let more = rest.iter().filter(|&&b| b == b'<').count();
                if depth + more <= URDF_DEPTH_LIMIT && elements + more <= URDF_ELEMENT_LIMIT {
                    scan.unused.clear();
                    return Ok(scan);
                }
                let line = e.to_string().replace('\n', " ");
                return Err(UrdfError::MalformedXml(format!("{line} at byte {at}")));
            }
        };
        elements += 1;
        if elements > URDF_ELEMENT_LIMIT {
            return Err(UrdfError::TooManyElements(URDF_ELEMENT_LIMIT));
        }
        if depth + 1 > URDF_DEPTH_LIMIT {
            return Err(UrdfError::TooDeep(URDF_DEPTH_LIMIT));
        }
        let name = element.local_name();
        if scan.unused.skipping() || !is_read(depth, in_joint, name.as_ref()) {
            let end = position(&reader);
            scan.unused
                .start(element.name().as_ref(), before, end, opens);
        }
        match (depth, name.as_ref()) {
            (0, _) => quaternions = reads_quaternions(&element),
            (1, kind) => {
                in_joint = kind == b"joint";
                joints += usize::from(in_joint);
            }
            (2, b"origin") if quaternions && in_joint => {
                if let Some(quat) = attribute(&element, "quat_xyzw") {
                    scan.joint_quaternions.push((joints - 1, quat));
                }
            }
            _ => {}
        }
        if opens {
            depth += 1;
        }
    }
}
