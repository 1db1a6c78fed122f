//! Reading a URDF's text (parsed by `urdf-rs`) and checking that its links and joints form one
//! tree, with the helpers the loader's checks and messages share.

use std::collections::HashMap;

use super::error::UrdfError;
use super::origin_quaternion::check_quaternions;
use super::scan::scan;

/// The name of the first element, once urdf-rs has found the text well-formed: serde does not
/// check the root's name, so `<foo>` would otherwise pass for an empty robot.
fn root_element(text: &str) -> Option<&str> {
    let mut rest = text;
    loop {
        let start = rest.find('<')?;
        rest = &rest[start..];
        if let Some(body) = rest.strip_prefix("<!--") {
            rest = &body[body.find("-->")? + 3..];
        } else if rest.starts_with("<?") || rest.starts_with("<!") {
            rest = &rest[rest.find('>')? + 1..];
        } else {
            let name = &rest[1..];
            let end = name
                .find(|c: char| c.is_whitespace() || c == '>' || c == '/')
                .unwrap_or(name.len());
            return Some(&name[..end]);
        }
    }
}

pub(super) fn parse(text: &str) -> Result<urdf_rs::Robot, UrdfError> {
    let scanned = scan(text)?;
    let mut robot = parse_scanned(&scanned.unused.blanked(text), text)?;
    check_quaternions(&mut robot, &scanned)?;
    Ok(robot)
}

/// `read` is the text urdf-rs reads, `text` as given; they name the same root element.
fn parse_scanned(read: &str, text: &str) -> Result<urdf_rs::Robot, UrdfError> {
    let parsed = urdf_rs::read_from_string(read);
    let message = |e: &dyn std::fmt::Display| e.to_string().replace('\n', " ");
    match parsed {
        Err(e) => {
            let text_of_error = message(&e);
            // urdf-rs keeps its error kinds private; its XML parser's messages are these.
            let xml_error = ["Parse error", "not properly nested", "No elements found"]
                .iter()
                .any(|s| text_of_error.contains(s));
            if xml_error {
                Err(UrdfError::MalformedXml(text_of_error))
            } else {
                match root_element(text) {
                    Some(root) if root != "robot" => Err(UrdfError::NotUrdf(root.to_owned())),
                    _ => Err(UrdfError::Invalid(text_of_error)),
                }
            }
        }
        Ok(robot) => match root_element(text) {
            Some("robot") => Ok(robot),
            other => Err(UrdfError::NotUrdf(other.unwrap_or("").to_owned())),
        },
    }
}

pub(super) fn kind_name(kind: &urdf_rs::JointType) -> &'static str {
    use urdf_rs::JointType as T;
    match kind {
        T::Revolute => "revolute",
        T::Continuous => "continuous",
        T::Prismatic => "prismatic",
        T::Fixed => "fixed",
        T::Floating => "floating",
        T::Planar => "planar",
        T::Spherical => "spherical",
    }
}

pub(super) fn movable(kind: &urdf_rs::JointType) -> bool {
    use urdf_rs::JointType as T;
    matches!(kind, T::Revolute | T::Continuous | T::Prismatic)
}

pub(super) fn finite(values: &[f64], what: impl FnOnce() -> String) -> Result<(), UrdfError> {
    if values.iter().all(|v| v.is_finite()) {
        Ok(())
    } else {
        Err(UrdfError::NonFinite(what()))
    }
}

/// Names joined by commas, their control characters escaped: a name may hold a newline
/// (`&#10;`), and each message is one line.
pub(super) fn list(names: impl IntoIterator<Item = impl AsRef<str>>) -> String {
    let printable = |c: char| {
        if c.is_control() {
            c.escape_default().to_string()
        } else {
            c.to_string()
        }
    };
    names
        .into_iter()
        .map(|n| n.as_ref().chars().map(printable).collect::<String>())
        .collect::<Vec<_>>()
        .join(", ")
}

/// Links and structure checked: the links by index, each joint's (parent, child) indices, the
/// joint each link is the child of, and the root.
pub(super) struct Structure {
    pub(super) links: Vec<String>,
    pub(super) ends: Vec<(usize, usize)>,
    /// By link: the joint that has it as its child, None for the root.
    pub(super) parent_joint: Vec<Option<usize>>,
    pub(super) root: usize,
}

pub(super) fn structure(robot: &urdf_rs::Robot) -> Result<Structure, UrdfError> {
    let mut index = HashMap::new();
    for (i, link) in robot.links.iter().enumerate() {
        if index.insert(link.name.as_str(), i).is_some() {
            return Err(UrdfError::DuplicateLink(link.name.clone()));
        }
    }
    let mut joint_names = HashMap::new();
    let mut parent_of: Vec<Option<usize>> = vec![None; robot.links.len()];
    let mut ends = Vec::with_capacity(robot.joints.len());
    for (j, joint) in robot.joints.iter().enumerate() {
        if joint_names.insert(joint.name.as_str(), j).is_some() {
            return Err(UrdfError::DuplicateJoint(joint.name.clone()));
        }
        let find = |link: &str| {
            index
                .get(link)
                .copied()
                .ok_or_else(|| UrdfError::UnknownLinkInJoint {
                    joint: joint.name.clone(),
                    link: link.to_owned(),
                })
        };
        let (parent, child) = (find(&joint.parent.link)?, find(&joint.child.link)?);
        if let Some(first) = parent_of[child] {
            return Err(UrdfError::TwoParents {
                link: joint.child.link.clone(),
                first: robot.joints[first].name.clone(),
                second: joint.name.clone(),
            });
        }
        parent_of[child] = Some(j);
        ends.push((parent, child));
    }
    let roots: Vec<usize> = (0..robot.links.len())
        .filter(|&l| parent_of[l].is_none())
        .collect();
    let links: Vec<String> = robot.links.iter().map(|l| l.name.clone()).collect();
    let root = match roots.as_slice() {
        [root] => *root,
        [] if links.is_empty() => return Err(UrdfError::Invalid("the robot has no links".into())),
        [] => return Err(UrdfError::Loop(list(&links))),
        _ => {
            return Err(UrdfError::SeveralRoots(list(
                roots.iter().map(|&l| &links[l]),
            )));
        }
    };
    // With one parent each and a single root, links the root can't reach sit on a loop.
    let mut children: Vec<Vec<usize>> = vec![Vec::new(); links.len()];
    for &(p, c) in &ends {
        children[p].push(c);
    }
    let mut reached = vec![false; links.len()];
    reached[root] = true;
    let mut frontier = vec![root];
    while let Some(l) = frontier.pop() {
        for &c in &children[l] {
            if !reached[c] {
                reached[c] = true;
                frontier.push(c);
            }
        }
    }
    if reached.iter().any(|r| !r) {
        let on_loop = (0..links.len()).filter(|&l| !reached[l]).map(|l| &links[l]);
        return Err(UrdfError::Loop(list(on_loop)));
    }
    Ok(Structure {
        links,
        ends,
        parent_joint: parent_of,
        root,
    })
}

/// A URDF read and checked to be one tree, before a [`RobotSpec`] picks its effector and
/// joints: a file given without an effector link is read once for its leaves and its tree.
///
/// [`RobotSpec`]: super::load::RobotSpec
pub struct ParsedUrdf {
    pub(super) robot: urdf_rs::Robot,
    pub(super) structure: Structure,
}

impl ParsedUrdf {
    /// Reads `urdf_text` and checks its links and joints form one tree.
    pub fn parse(urdf_text: &str) -> Result<Self, UrdfError> {
        let robot = parse(urdf_text)?;
        let structure = structure(&robot)?;
        Ok(Self { robot, structure })
    }

    /// The links no joint leaves from, in file order.
    pub fn leaf_links(&self) -> Vec<String> {
        let s = &self.structure;
        let mut has_child = vec![false; s.links.len()];
        for &(p, _) in &s.ends {
            has_child[p] = true;
        }
        (0..s.links.len())
            .filter(|&l| !has_child[l])
            .map(|l| s.links[l].clone())
            .collect()
    }

    /// The only leaf link, for a file given without an effector link.
    pub fn sole_leaf_link(&self) -> Result<String, UrdfError> {
        let mut leaves = self.leaf_links();
        if leaves.len() == 1 {
            Ok(leaves.remove(0))
        } else {
            Err(UrdfError::SeveralLeaves(list(&leaves)))
        }
    }
}

/// The links no joint leaves from, in file order.
pub fn leaf_links(urdf_text: &str) -> Result<Vec<String>, UrdfError> {
    Ok(ParsedUrdf::parse(urdf_text)?.leaf_links())
}

/// The only leaf link, for a file given without an effector link.
pub fn sole_leaf_link(urdf_text: &str) -> Result<String, UrdfError> {
    ParsedUrdf::parse(urdf_text)?.sole_leaf_link()
}
