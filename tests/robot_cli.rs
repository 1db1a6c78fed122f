//! `babble robot` as a user runs it: the built-ins, a robot's joints, forward kinematics and
//! the one-line errors for bad input.

mod common;

use std::path::Path;

use babble::engine::urdf::{RobotSpec, load_tree_file};
use common::{babble, stderr};

fn stdout(o: &std::process::Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

/// Bad input: exit status 2 and one line on stderr.
fn assert_usage_error(args: &[&str], needle: &str) {
    let o = babble(args);
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
    assert_eq!(err.trim_end().lines().count(), 1, "{args:?}: {err}");
    assert!(err.contains(needle), "{args:?}: {err}");
}

#[test]
fn list_names_the_built_ins() {
    let o = babble(&["robot", "list"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = stdout(&o);
    assert!(
        text.contains("humanoid15") && text.contains("15 joints"),
        "{text}"
    );
    assert!(text.contains("r_wrist"), "{text}");
}

#[test]
fn show_humanoid15_lists_its_joints() {
    let o = babble(&["robot", "show", "humanoid15"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = stdout(&o);
    let names = [
        "hip_z",
        "WAIST_Y",
        "WAIST_P",
        "WAIST_R",
        "NECK_Y",
        "R_SHOULDER_P",
        "R_SHOULDER_R",
        "R_SHOULDER_Y",
        "R_ELBOW_P",
        "R_ELBOW_Y",
        "L_SHOULDER_P",
        "L_SHOULDER_R",
        "L_SHOULDER_Y",
        "L_ELBOW_P",
        "L_ELBOW_Y",
    ];
    // The joint rows, in order: index, name, type, axis, limits, moves effector.
    let rows: Vec<Vec<&str>> = text
        .lines()
        .map(|l| l.split_whitespace().collect::<Vec<_>>())
        .filter(|w| w.first().is_some_and(|i| i.parse::<usize>().is_ok()))
        .collect();
    assert_eq!(rows.len(), 15, "{text}");
    for (i, (row, name)) in rows.iter().zip(names).enumerate() {
        assert_eq!(row[0], (i + 1).to_string());
        assert_eq!(row[1], name, "{text}");
    }
    let moving = rows.iter().filter(|r| r.last() == Some(&"yes")).count();
    assert_eq!(moving, 9, "{text}");
    assert!(
        text.contains("[-0.1, 0.02] m") && text.contains("prismatic"),
        "{text}"
    );
    assert!(
        text.contains("r_wrist") && text.contains("(0, 0.033, -0.084)"),
        "{text}"
    );
}

#[test]
fn fk_meets_the_second_regression_vector() {
    // WAIST_Y, WAIST_P, WAIST_R, R_SHOULDER_P … R_ELBOW_Y from humanoid15.md; the rest 0.
    let q = "0,0.3,0.2,-0.1,0,-0.8,-0.4,0.5,-1.0,0.7,0,0,0,0,0";
    let o = babble(&["robot", "fk", "humanoid15", "--q", q]);
    assert!(o.status.success(), "{}", stderr(&o));
    let p: Vec<f64> = stdout(&o)
        .split_whitespace()
        .filter_map(|v| v.parse().ok())
        .collect();
    let rounded: Vec<String> = p.iter().map(|v| format!("{v:.5}")).collect();
    assert_eq!(rounded, ["0.60408", "-0.11134", "0.23893"]);
}

#[test]
fn fk_normalised_and_from_a_file() {
    let zeros = vec!["0"; 15].join(",");
    let o = babble(&["robot", "fk", "humanoid15", "--q", &zeros, "--normalised"]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(stdout(&o).starts_with("0.52468"), "{}", stdout(&o));
    let planar = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/robots/planar3.urdf");
    let q = ["--q", "1.5707963267948966,0,0"];
    let o = babble(&[&["robot", "fk", planar][..], &q, &["--precision", "6"]].concat());
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(stdout(&o).trim(), "0.000000 1.000000 0.000000");
}

#[test]
fn fk_prints_every_digit_unless_told_how_many() {
    let planar = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/robots/planar3.urdf");
    let spec = RobotSpec {
        effector_link: "tip".into(),
        effector_point: [0.0; 3],
        active_joints: None,
        frozen_joints: Vec::new(),
    };
    let tree = load_tree_file(Path::new(planar), &spec).unwrap_or_else(|e| panic!("{e}"));
    let p = tree.effector(&[0.3, -0.7, 1.1]);
    let o = babble(&["robot", "fk", planar, "--q", "0.3,-0.7,1.1"]);
    assert!(o.status.success(), "{}", stderr(&o));
    // Read back, the numbers are the ones computed, to the bit.
    let printed: Vec<f64> = stdout(&o)
        .split_whitespace()
        .filter_map(|v| v.parse().ok())
        .collect();
    assert_eq!(printed, p, "{}", stdout(&o));
    for (n, decimals) in [("0", 0), ("3", 3), ("12", 12)] {
        let o = babble(&[
            "robot",
            "fk",
            planar,
            "--q",
            "0.3,-0.7,1.1",
            "--precision",
            n,
        ]);
        assert!(o.status.success(), "{}", stderr(&o));
        let want = p.map(|v| format!("{v:.decimals$}")).join(" ");
        assert_eq!(stdout(&o).trim(), want);
    }
    let o = babble(&["robot", "fk", planar, "--q", "0,0,0", "--precision", "41"]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains("--precision"), "{}", stderr(&o));
}

/// The joint table's rows, split at the columns the header's labels start at.
fn columns(text: &str) -> Vec<Vec<String>> {
    let lines: Vec<&str> = text.lines().collect();
    let header = lines
        .iter()
        .position(|l| l.trim_start().starts_with("# "))
        .unwrap_or_else(|| panic!("no joint table: {text}"));
    let labels = ["name", "type", "axis", "limits", "moves effector"];
    let starts: Vec<usize> = labels
        .iter()
        .map(|l| lines[header].find(l).unwrap_or(usize::MAX))
        .collect();
    lines[header + 1..]
        .iter()
        .take_while(|l| l.trim_start().starts_with(|c: char| c.is_ascii_digit()))
        .map(|row| {
            let chars: Vec<char> = row.chars().collect();
            let mut cells = Vec::new();
            for (k, &start) in starts.iter().enumerate() {
                let end = starts.get(k + 1).copied().unwrap_or(chars.len());
                let cell: String = chars[start.min(chars.len())..end.min(chars.len())]
                    .iter()
                    .collect();
                // A cell neither starts mid-word nor runs into the next column.
                assert!(
                    start == 0 || chars.get(start - 1) == Some(&' '),
                    "{row:?}\n{text}"
                );
                cells.push(cell.trim().to_owned());
            }
            cells
        })
        .collect()
}

#[test]
fn show_fits_its_columns_to_long_names_and_lists_the_mimic_joints() {
    let panda = concat!(env!("CARGO_MANIFEST_DIR"), "/assets/robots/panda.urdf");
    let o = babble(&["robot", "show", panda, "--effector-link", "panda_hand_tcp"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = stdout(&o);
    let rows = columns(&text);
    assert_eq!(rows.len(), 8, "{text}");
    assert_eq!(rows[7][0], "panda_finger_joint1", "{text}");
    assert_eq!(rows[7][1], "prismatic", "{text}");
    assert_eq!(rows[7][3], "[0, 0.04] m", "{text}");
    assert_eq!(rows[7][4], "no", "{text}");
    assert!(
        rows.iter()
            .all(|r| r[1] == "revolute" || r[1] == "prismatic"),
        "{text}"
    );
    let mimic: Vec<&str> = text
        .lines()
        .skip_while(|l| !l.starts_with("mimic "))
        .collect();
    assert_eq!(mimic.len(), 3, "{text}");
    assert!(mimic[0].contains("1 joint follows another"), "{text}");
    let words: Vec<&str> = mimic[2].split_whitespace().collect();
    assert_eq!(
        words,
        ["panda_finger_joint2", "panda_finger_joint1", "1", "0"],
        "{text}"
    );
    // Behind the mimic finger, the master finger moves the effector.
    let o = babble(&[
        "robot",
        "show",
        panda,
        "--effector-link",
        "panda_rightfinger",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let rows = columns(&stdout(&o));
    assert!(rows.iter().all(|r| r[4] == "yes"), "{}", stdout(&o));
}

#[test]
fn bad_input_is_one_line_and_status_2() {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/robots/bad/");
    let bad = |name: &str| format!("{dir}{name}");
    assert_usage_error(
        &["robot", "fk", "humanoid15", "--q", "0.1,0.2"],
        "needs 15 values",
    );
    assert_usage_error(&["robot", "fk", "humanoid15", "--q", "0,x"], "\"x\"");
    assert_usage_error(
        &["robot", "show", "no-such-robot"],
        "no built-in robot or file",
    );
    assert_usage_error(&["robot", "show", &bad("not_urdf.urdf")], "not a URDF");
    assert_usage_error(&["robot", "show", "/dev/zero"], "not a regular file");
    assert_usage_error(&["robot", "show", &bad("malformed.urdf")], "malformed XML");
    assert_usage_error(&["robot", "show", &bad("loop.urdf")], "loop");
    assert_usage_error(&["robot", "show", &bad("two_leaves.urdf")], "left, right");
    assert_usage_error(
        &["robot", "show", "humanoid15", "--effector-link", "hand"],
        "unknown effector link",
    );
    assert_usage_error(
        &["robot", "show", "humanoid15", "--effector-point", "1,2"],
        "3 values",
    );
    assert_usage_error(
        &[
            "robot",
            "fk",
            &bad("unlimited_revolute.urdf"),
            "--q",
            "0",
            "--normalised",
        ],
        "\"j\" has no finite limits",
    );
    // A continuous joint is normalised over one turn: q_n = 1 is π.
    let o = babble(&[
        "robot",
        "fk",
        &bad("two_leaves.urdf"),
        "--effector-link",
        "right",
        "--q",
        "0,1",
        "--normalised",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
}

/// The headless frame of a 3-D robot: its front projection in the workspace. The links are
/// drawn there (a frame without them has no blue in the workspace).
#[test]
fn render_draws_the_humanoid() {
    let dir = tempfile::tempdir().expect("tempdir");
    let out = dir.path().join("frames");
    let o = babble(&[
        "render",
        "--preset",
        "fig10-humanoid",
        "--epochs",
        "5",
        "--size",
        "640x360",
        "--out",
        out.to_str().expect("utf-8"),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let frame = image::open(out.join("final.png"))
        .expect("final.png")
        .to_rgb8();
    assert_eq!(frame.dimensions(), (640, 360));
    // In the workspace (the left half below the header), the links are the only blue: the
    // reached lattice is black, X* grey, the samples green, the text dark grey.
    let in_workspace = |f: &dyn Fn([u8; 3]) -> bool| {
        (0..320)
            .flat_map(|x| (40..360).map(move |y| (x, y)))
            .filter(|&(x, y)| f(frame.get_pixel(x, y).0))
            .count()
    };
    let blue = in_workspace(&|[r, g, b]| r < 90 && (80..170).contains(&g) && b > 150);
    assert!(blue > 300, "the robot's links are drawn: {blue} pixels");
}

/// A robot with no joint left to command is refused when the config is read, with one line
/// naming what is allowed, by every command that learns and by the window, and leaves no
/// output behind: an empty `active_joints`, a URDF of fixed joints only, a URDF of one link.
#[test]
fn a_robot_with_no_joint_to_command_is_refused() {
    let dir = tempfile::tempdir().expect("tempdir");
    let fixed_only = dir.path().join("fixed.urdf");
    std::fs::write(
        &fixed_only,
        r#"<robot name="stiff"><link name="a"/><link name="b"/>
           <joint name="weld" type="fixed"><parent link="a"/><child link="b"/></joint></robot>"#,
    )
    .expect("write");
    let one_link = dir.path().join("one.urdf");
    std::fs::write(&one_link, r#"<robot name="one"><link name="a"/></robot>"#).expect("write");
    let robots = [
        (
            "humanoid15",
            "active_joints = []\n",
            "active joints: none given",
        ),
        (fixed_only.to_str().expect("utf-8"), "", "no movable joint"),
        (one_link.to_str().expect("utf-8"), "", "no movable joint"),
    ];
    for (k, (robot, extra, why)) in robots.into_iter().enumerate() {
        let config = dir.path().join(format!("robot-{k}.toml"));
        std::fs::write(&config, format!("robot = {robot:?}\n{extra}")).expect("write");
        for command in ["run", "render", "sweep"] {
            let out = dir.path().join(format!("out-{command}"));
            let mut args = vec![command, "--config", config.to_str().expect("utf-8")];
            match command {
                "sweep" => args.extend(["--param", "range_rad", "--values", "0.1,0.2"]),
                "render" => args.extend(["--epochs", "2"]),
                _ => {}
            }
            args.extend(["--out", out.to_str().expect("utf-8")]);
            assert_usage_error(&args, why);
            assert_usage_error(
                &args,
                "at least one active revolute, continuous or prismatic",
            );
            assert!(
                !out.exists(),
                "{command} {robot}: the output is left behind"
            );
        }
        // The window reads its config the same way, before it opens.
        assert_usage_error(&["gui", "--config", config.to_str().expect("utf-8")], why);
    }
}

/// `--normalised` values span each joint's limits with [−1, 1], and plain values must lie
/// within the limits: outside, one line names the joint and its range, and nothing is printed.
#[test]
fn fk_refuses_values_outside_the_joints_range() {
    let mut q = vec!["0"; 15];
    q[1] = "1e308";
    let q = q.join(",");
    let o = babble(&["robot", "fk", "humanoid15", "--q", &q, "--normalised"]);
    assert!(o.stdout.is_empty(), "{}", stdout(&o));
    assert_usage_error(
        &["robot", "fk", "humanoid15", "--q", &q, "--normalised"],
        "WAIST_Y",
    );
    assert_usage_error(
        &["robot", "fk", "humanoid15", "--q", &q, "--normalised"],
        "[-1, 1]",
    );
    let o = babble(&["robot", "fk", "humanoid15", "--q", &q]);
    assert!(o.stdout.is_empty(), "{}", stdout(&o));
    assert_usage_error(&["robot", "fk", "humanoid15", "--q", &q], "WAIST_Y");
    assert_usage_error(&["robot", "fk", "humanoid15", "--q", &q], "limits");
    // The ends of the ranges are allowed.
    let ones = vec!["1"; 15].join(",");
    let o = babble(&["robot", "fk", "humanoid15", "--q", &ones, "--normalised"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let planar = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/robots/planar3.urdf");
    let o = babble(&["robot", "fk", planar, "--q", "3.141593,-3.141593,0"]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_usage_error(&["robot", "fk", planar, "--q", "3.2,0,0"], "\"j1\"");
}

#[test]
fn deeply_nested_urdf_is_refused_with_status_2() {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let file = dir.path().join("deep.urdf");
    // 15 000 nested elements, about 105 KB: deep enough to overflow the stack if converted.
    let levels = 15_000;
    let text = format!(
        r#"<robot name="deep"><link name="a">{}{}</link></robot>"#,
        "<x>".repeat(levels),
        "</x>".repeat(levels)
    );
    std::fs::write(&file, text).expect("writing the URDF");
    let path = file.to_str().expect("utf-8");
    assert_usage_error(&["robot", "show", path], "nested more than 256 levels deep");
    assert_eq!(
        std::fs::read_dir(dir.path()).map(|d| d.count()).ok(),
        Some(1)
    );
}
