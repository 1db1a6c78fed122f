//! The elements babble does not read, blanked out before urdf-rs reads the text: a link's
//! visuals, collisions and inertia, materials and textures, simulator and transmission
//! extensions, and anything unknown. urdf-rs would refuse a robot for a mistake in one of them
//! (an empty `<texture/>`, say) although babble never uses them; what babble uses (links'
//! names, joints with their origins, axes, limits and mimic elements) is left for urdf-rs to
//! check strictly.

use std::borrow::Cow;

/// What a joint holds that babble reads.
const JOINT_PARTS_READ: [&[u8]; 6] = [b"origin", b"parent", b"child", b"axis", b"limit", b"mimic"];

/// Whether babble reads an element named `name` at `depth` (the root being 0), inside a
/// `<joint>` (`in_joint`) or not.
pub(super) fn is_read(depth: usize, in_joint: bool, name: &[u8]) -> bool {
    match depth {
        0 => true,
        1 => matches!(name, b"link" | b"joint"),
        2 => in_joint && JOINT_PARTS_READ.contains(&name),
        // Inside an element read, urdf-rs skips what it does not know.
        _ => true,
    }
}

/// The byte ranges of the elements not read, found during the first pass over the text.
#[derive(Default)]
pub(super) struct UnusedElements {
    ranges: Vec<(usize, usize)>,
    /// The element being skipped: where it starts, and the names opened inside it, its own
    /// first, to check each end tag against.
    open: Option<(usize, Vec<Vec<u8>>)>,
    /// An end tag inside a skipped element did not match: the text is handed over whole, for
    /// urdf-rs to report the mistake.
    spoiled: bool,
}

impl UnusedElements {
    /// Whether an element not read is open, so that whatever starts now lies inside it.
    pub(super) fn skipping(&self) -> bool {
        self.open.is_some()
    }

    /// An element named `name` starts at byte `start`; `opens` unless it is empty (`<a/>`),
    /// then it ends at byte `end`.
    pub(super) fn start(&mut self, name: &[u8], start: usize, end: usize, opens: bool) {
        match &mut self.open {
            Some((_, names)) => {
                if opens {
                    names.push(name.to_vec());
                }
            }
            None if opens => self.open = Some((start, vec![name.to_vec()])),
            None => self.ranges.push((start, end)),
        }
    }

    /// An end tag named `name` inside a skipped element, ending at byte `end`.
    pub(super) fn end(&mut self, name: &[u8], end: usize) {
        let Some((start, names)) = &mut self.open else {
            return;
        };
        if names.pop().as_deref() != Some(name) {
            self.spoiled = true;
        }
        if names.is_empty() {
            self.ranges.push((*start, end));
            self.open = None;
        }
    }

    /// Forgets every range: the text could not be read through, so it goes to urdf-rs whole.
    pub(super) fn clear(&mut self) {
        self.ranges.clear();
        self.spoiled = true;
    }

    /// `text` with the elements not read replaced by spaces, line breaks kept so that positions
    /// in urdf-rs's messages stay those of the file.
    pub(super) fn blanked<'t>(&self, text: &'t str) -> Cow<'t, str> {
        if self.spoiled || self.open.is_some() || self.ranges.is_empty() {
            return Cow::Borrowed(text);
        }
        let mut bytes = text.as_bytes().to_vec();
        for &(start, end) in &self.ranges {
            for b in bytes.get_mut(start..end).unwrap_or_default() {
                if !matches!(*b, b'\n' | b'\r') {
                    *b = b' ';
                }
            }
        }
        // Each range runs from a '<' to a '>', so the rest stays UTF-8.
        String::from_utf8(bytes).map_or(Cow::Borrowed(text), Cow::Owned)
    }
}
