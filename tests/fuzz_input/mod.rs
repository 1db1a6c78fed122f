//! The fuzzed inputs: config text built from the key specs, mutated presets, mutated and
//! generated URDF. Values lean to the edges of what each key allows and just past them.

use proptest::collection::vec;
use proptest::prelude::*;
use proptest::sample::{Index, select, subsequence};

use babble::experiment::keys::{KeySpec, Kind, SPECS};

/// A number as TOML writes it, often at an edge: zero, tiny, huge, not finite.
fn float_text() -> BoxedStrategy<String> {
    prop_oneof![
        6 => (-2.0f64..2.0).prop_map(|x| format!("{x:?}")),
        1 => (-5i64..5).prop_map(|i| i.to_string()),
        3 => select(vec![
            "0.0", "-0.0", "1e308", "-1e308", "5e-324", "1e-300", "nan", "+inf", "-inf",
            "1.7976931348623157e308", "0.2", "1", "-1",
        ])
        .prop_map(String::from),
    ]
    .boxed()
}

/// Any TOML value, nested a little: the wrong type for most keys.
fn any_value() -> BoxedStrategy<String> {
    let leaf = prop_oneof![
        float_text(),
        any::<i64>().prop_map(|i| i.to_string()),
        any::<bool>().prop_map(|b| b.to_string()),
        "[a-z_\\-]{0,12}".prop_map(|s| format!("\"{s}\"")),
        Just("\"\\n\\u0000\\\"quoted\\\"\"".to_string()),
        Just("1979-05-27T07:32:00Z".to_string()),
        Just("99999999999999999999".to_string()),
    ];
    leaf.prop_recursive(3, 16, 4, |inner| {
        prop_oneof![
            vec(inner.clone(), 0..4).prop_map(|items| format!("[{}]", items.join(", "))),
            vec(("[a-z]{1,6}", inner), 0..3).prop_map(|pairs| {
                let fields: Vec<String> = pairs.iter().map(|(k, v)| format!("{k} = {v}")).collect();
                format!("{{ {} }}", fields.join(", "))
            }),
        ]
    })
    .boxed()
}

/// A whole number around `min..=max`: inside, at both ends, one past each.
fn count_text(min: u64, max: u64) -> BoxedStrategy<String> {
    let (min, max) = (i128::from(min), i128::from(max));
    prop_oneof![
        6 => (min..=(min + 12).min(max)).prop_map(|n| n.to_string()),
        1 => select(vec![min, max, min - 1, max + 1]).prop_map(|n| n.to_string()),
        1 => (min..=max).prop_map(|n| n.to_string()),
    ]
    .boxed()
}

fn list_of(item: BoxedStrategy<String>, len: std::ops::Range<usize>) -> BoxedStrategy<String> {
    vec(item, len)
        .prop_map(|items| format!("[{}]", items.join(", ")))
        .boxed()
}

fn names(pool: Vec<&'static str>, len: std::ops::Range<usize>) -> BoxedStrategy<String> {
    list_of(select(pool).prop_map(|n| format!("\"{n}\"")).boxed(), len)
}

/// A value of the kind the key takes (mostly one it allows), or of any other type.
fn value_for(spec: &KeySpec) -> BoxedStrategy<String> {
    let right: BoxedStrategy<String> = match spec.kind {
        Kind::Robot => select(vec![
            "\"planar\"",
            "\"planar\"",
            "\"planar\"",
            "\"humanoid15\"",
            "\"tests/robots/arm4.urdf\"",
            "\"puma\"",
            "\"/nonexistent/arm.urdf\"",
            "\"tests/robots/bad/loop.urdf\"",
            "\"\"",
        ])
        .prop_map(String::from)
        .boxed(),
        Kind::Name(_) => select(vec![
            "\"r_wrist\"",
            "\"tip\"",
            "\"link3\"",
            "\"nope\"",
            "\"\"",
        ])
        .prop_map(String::from)
        .boxed(),
        Kind::Bool => any::<bool>().prop_map(|b| b.to_string()).boxed(),
        Kind::Choice(choices) => prop_oneof![
            8 => select(choices.to_vec()).prop_map(|c| format!("\"{c}\"")),
            1 => "[a-z\\-]{1,10}".prop_map(|s| format!("\"{s}\"")),
        ]
        .boxed(),
        Kind::Count { min, max } => count_text(min, max),
        Kind::Number(_) => float_text(),
        Kind::Point => list_of(float_text(), 2..5),
        Kind::Names(_) => names(
            vec![
                "x",
                "y",
                "z",
                "w",
                "j1",
                "j2",
                "hip_z",
                "R_ELBOW_P",
                "NECK_Y",
            ],
            0..4,
        ),
        Kind::Table(_) => vec(
            (
                select(vec!["j1", "j2", "hip_z", "NECK_Y", "x"]),
                float_text(),
            ),
            0..3,
        )
        .prop_map(|pairs| {
            let fields: Vec<String> = pairs.iter().map(|(k, v)| format!("{k} = {v}")).collect();
            format!("{{ {} }}", fields.join(", "))
        })
        .boxed(),
        Kind::PerJoint(_) => list_of(float_text(), 0..5),
        Kind::Axis {
            count_min,
            count_max,
        } => (float_text(), float_text(), count_text(count_min, count_max))
            .prop_map(|(lo, hi, n)| format!("[{lo}, {hi}, {n}]"))
            .boxed(),
        Kind::Interval => list_of(float_text(), 1..4),
    };
    prop_oneof![8 => right, 1 => any_value()].boxed()
}

/// A line `key = value` for a key that does not exist: a typo of one, or anything.
fn unknown_entry() -> BoxedStrategy<String> {
    let key = prop_oneof![
        "[a-z_]{1,12}",
        Just("ragne_rad".to_string()),
        Just("\"quoted key\\nwith a newline\"".to_string()),
        Just("joints.sub".to_string()),
    ];
    (key, any_value())
        .prop_map(|(k, v)| format!("{k} = {v}\n"))
        .boxed()
}

/// A table section, which has to come after the top-level keys.
fn trailing_section() -> BoxedStrategy<String> {
    prop_oneof![
        3 => Just(String::new()),
        1 => Just("[frozen_joints]\nNECK_Y = 0.1\n".to_string()),
        1 => Just("[targets_x]\nmin = 0\n".to_string()),
        1 => Just("[[runs]]\njoints = 3\n".to_string()),
        1 => Just("[nested.deeper]\nkey = 1\n".to_string()),
    ]
    .boxed()
}

/// TOML of distinct real keys with values from `value_for`, sometimes an unknown key and a
/// table section.
pub fn config_text() -> BoxedStrategy<String> {
    let keys = subsequence(SPECS.to_vec(), 0..9)
        .prop_flat_map(|specs| {
            specs
                .iter()
                .map(|spec| {
                    let name = spec.name;
                    value_for(spec).prop_map(move |v| format!("{name} = {v}\n"))
                })
                .collect::<Vec<_>>()
        })
        .prop_map(|lines| lines.concat());
    let unknown = prop_oneof![6 => Just(String::new()), 1 => unknown_entry()];
    (keys, unknown, trailing_section())
        .prop_map(|(keys, unknown, section)| format!("{keys}{unknown}{section}"))
        .boxed()
}

/// One change to a text's bytes.
#[derive(Clone, Debug)]
enum Mutation {
    FlipBit(Index, u8),
    Insert(Index, u8),
    Delete(Index, usize),
    /// Puts a token where the text had some bytes: numbers at their edges, brackets, quotes.
    Token(Index, usize, &'static str),
    DuplicateLine(Index),
}

const TOKENS: &[&str] = &[
    "nan",
    "inf",
    "-inf",
    "1e308",
    "-1",
    "0",
    "99999999999999999999",
    "[",
    "]",
    "{",
    "}",
    "\"",
    "=",
    "\n",
    "#",
    "'''",
    "\\u0000",
    "[table]\n",
    "true",
    "<",
    ">",
    "/>",
    "</joint>",
    "<link",
    "type=\"floating\"",
    "type=\"prismatic\"",
    "&#10;",
    "&lt;",
    "<!--",
    "-->",
    "\"\"",
];

fn mutation() -> BoxedStrategy<Mutation> {
    prop_oneof![
        (any::<Index>(), 0u8..8).prop_map(|(i, bit)| Mutation::FlipBit(i, bit)),
        (any::<Index>(), any::<u8>()).prop_map(|(i, b)| Mutation::Insert(i, b)),
        (any::<Index>(), 1usize..40).prop_map(|(i, n)| Mutation::Delete(i, n)),
        (any::<Index>(), 0usize..6, select(TOKENS)).prop_map(|(i, n, t)| Mutation::Token(i, n, t)),
        any::<Index>().prop_map(Mutation::DuplicateLine),
    ]
    .boxed()
}

fn mutate(text: &str, mutations: &[Mutation]) -> String {
    let mut bytes = text.as_bytes().to_vec();
    for m in mutations {
        let at = |i: &Index, len: usize| if len == 0 { 0 } else { i.index(len) };
        match m {
            Mutation::FlipBit(i, bit) if !bytes.is_empty() => {
                let at = at(i, bytes.len());
                bytes[at] ^= 1u8 << *bit;
            }
            Mutation::Insert(i, b) => {
                let at = at(i, bytes.len() + 1);
                bytes.insert(at, *b);
            }
            Mutation::Delete(i, n) if !bytes.is_empty() => {
                let at = at(i, bytes.len());
                let end = (at + n).min(bytes.len());
                bytes.drain(at..end);
            }
            Mutation::Token(i, n, token) => {
                let at = at(i, bytes.len() + 1);
                let end = (at + n).min(bytes.len());
                drop(bytes.splice(at..end, token.bytes()));
            }
            Mutation::DuplicateLine(i) => {
                let starts: Vec<usize> = std::iter::once(0)
                    .chain(
                        bytes
                            .iter()
                            .enumerate()
                            .filter(|(_, b)| **b == b'\n')
                            .map(|(k, _)| k + 1),
                    )
                    .filter(|&k| k < bytes.len())
                    .collect();
                if !starts.is_empty() {
                    let start = starts[i.index(starts.len())];
                    let end = bytes[start..]
                        .iter()
                        .position(|b| *b == b'\n')
                        .map_or(bytes.len(), |k| start + k + 1);
                    let line = bytes[start..end].to_vec();
                    drop(bytes.splice(start..start, line));
                }
            }
            _ => {}
        }
    }
    String::from_utf8_lossy(&bytes).into_owned()
}

const PRESETS: &[&str] = &[
    include_str!("../../assets/presets/fig7-height.toml"),
    include_str!("../../assets/presets/fig8-position.toml"),
    include_str!("../../assets/presets/fig12-noise.toml"),
    include_str!("../../assets/presets/fig10-humanoid.toml"),
    include_str!("../../assets/robots/humanoid15.toml"),
];

/// A preset (or the humanoid's default keys) with a few byte-level changes.
pub fn mutated_preset() -> BoxedStrategy<String> {
    (select(PRESETS), vec(mutation(), 0..4))
        .prop_map(|(text, mutations)| mutate(text, &mutations))
        .boxed()
}

const HUMANOID: &str = include_str!("../../assets/robots/humanoid15.urdf");

/// The humanoid's URDF with a few changes.
pub fn mutated_humanoid() -> BoxedStrategy<String> {
    vec(mutation(), 0..4)
        .prop_map(|mutations| mutate(HUMANOID, &mutations))
        .boxed()
}

/// One generated joint: its parent index (any link, so loops and several roots happen), its
/// type, axis, limits and origin.
#[derive(Clone, Debug)]
struct JointText {
    parent: Index,
    kind: &'static str,
    axis: Option<&'static str>,
    limit: Option<(String, String)>,
    xyz: &'static str,
    mimic: bool,
}

fn joint_text() -> BoxedStrategy<JointText> {
    let kind = select(vec![
        "revolute",
        "revolute",
        "revolute",
        "continuous",
        "prismatic",
        "fixed",
        "floating",
        "planar",
        "spherical",
        "bogus",
    ]);
    let axis = proptest::option::of(select(vec![
        "0 0 1",
        "1 0 0",
        "0 1 1",
        "0 0 0",
        "nan 0 1",
        "1e308 1e308 0",
        "1 2",
        "inf 0 0",
    ]));
    // Mostly limits a real robot has, so that whole robots load and the round trip runs;
    // sometimes any pair of numbers, to be refused.
    let limit = proptest::option::of(prop_oneof![
        4 => Just(("-1.5".to_string(), "1.5".to_string())),
        1 => (float_text(), float_text()),
    ]);
    let xyz = select(vec![
        "0 0 0",
        "0.3 0 0",
        "0 0.2 0.1",
        "1e308 0 0",
        "nan 0 0",
        "0 0",
    ]);
    (
        any::<Index>(),
        kind,
        axis,
        limit,
        xyz,
        proptest::bool::weighted(0.1),
    )
        .prop_map(|(parent, kind, axis, limit, xyz, mimic)| JointText {
            parent,
            kind,
            axis,
            limit,
            xyz,
            mimic,
        })
        .boxed()
}

/// A URDF of up to six links, joint k joining a chosen parent to link k.
pub fn small_urdf() -> BoxedStrategy<String> {
    (vec(joint_text(), 0..6), proptest::bool::weighted(0.1))
        .prop_map(|(joints, duplicate_link)| {
            let mut text = String::from("<?xml version=\"1.0\"?>\n<robot name=\"gen\">\n");
            for k in 0..=joints.len() {
                text.push_str(&format!("  <link name=\"l{k}\"/>\n"));
            }
            if duplicate_link {
                text.push_str("  <link name=\"l0\"/>\n");
            }
            for (k, j) in joints.iter().enumerate() {
                let child = k + 1;
                // Mostly an earlier link (a tree); sometimes any (a loop, a second parent).
                let parent = if j.parent.index(4) == 0 {
                    j.parent.index(joints.len() + 1)
                } else {
                    j.parent.index(child)
                };
                text.push_str(&format!(
                    "  <joint name=\"j{child}\" type=\"{}\">\n",
                    j.kind
                ));
                text.push_str(&format!(
                    "    <parent link=\"l{parent}\"/><child link=\"l{child}\"/>\n"
                ));
                text.push_str(&format!("    <origin xyz=\"{}\" rpy=\"0 0 0\"/>\n", j.xyz));
                if let Some(axis) = j.axis {
                    text.push_str(&format!("    <axis xyz=\"{axis}\"/>\n"));
                }
                if let Some((lo, hi)) = &j.limit {
                    text.push_str(&format!(
                        "    <limit lower=\"{lo}\" upper=\"{hi}\" effort=\"1\" velocity=\"1\"/>\n"
                    ));
                }
                if j.mimic && child > 1 {
                    text.push_str("    <mimic joint=\"j1\"/>\n");
                }
                text.push_str("  </joint>\n");
            }
            text.push_str("</robot>\n");
            text
        })
        .boxed()
}

/// `base` (a saved session's text) with a few changes.
pub fn mutated_session(base: String) -> BoxedStrategy<String> {
    vec(mutation(), 0..4)
        .prop_map(move |mutations| mutate(&base, &mutations))
        .boxed()
}

/// A chain of `joints` revolute joints, with an element nested `depth` levels deep in a part
/// babble does not read (a `<gazebo>` block), or, when `in_joint`, inside the last joint.
pub fn deep_or_long_urdf() -> BoxedStrategy<String> {
    (0usize..600, 1usize..300, any::<bool>())
        .prop_map(|(depth, joints, in_joint)| {
            let mut text = String::from("<robot name=\"long\">\n<link name=\"l0\"/>\n");
            let nested = format!("{}{}", "<a>".repeat(depth), "</a>".repeat(depth));
            for i in 1..=joints {
                let extra = if in_joint && i == joints {
                    nested.as_str()
                } else {
                    ""
                };
                text.push_str(&format!(
                    "<link name=\"l{i}\"/><joint name=\"j{i}\" type=\"revolute\">\
                     <parent link=\"l{}\"/><child link=\"l{i}\"/><origin xyz=\"0.01 0 0\"/>\
                     <axis xyz=\"0 {} 1\"/><limit lower=\"-1\" upper=\"1\" effort=\"1\" \
                     velocity=\"1\"/>{extra}</joint>\n",
                    i - 1,
                    i % 2
                ));
            }
            if !in_joint {
                text.push_str(&format!("<gazebo>{nested}</gazebo>\n"));
            }
            text.push_str("</robot>\n");
            text
        })
        .boxed()
}
