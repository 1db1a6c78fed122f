//! The vendored, patched crates are the ones the build uses (cargo only warns when a
//! `[patch]` goes unused) and still carry the change their PATCHED.diff records.

use std::path::Path;

/// Packages in Cargo.lock that only the `ik-baseline` feature builds: the urdf-rs the `k` crate
/// reads robots with and its quick-xml. The default build, which these tests are about, has
/// neither.
const IK_BASELINE_ONLY: &[&str] = &["urdf-rs 0.9.1", "quick-xml 0.39.4"];

/// Cargo.lock's `[[package]]` entries but the `ik-baseline` feature's own.
fn lock_entries() -> Vec<String> {
    let lock = std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("Cargo.lock"))
        .expect("Cargo.lock");
    lock.split("[[package]]")
        .filter(|e| !IK_BASELINE_ONLY.contains(&id(e).as_str()))
        .map(str::to_string)
        .collect()
}

/// "name version" of a `[[package]]` entry, as another entry's dependencies name it.
fn id(entry: &str) -> String {
    let field = |key: &str| {
        entry
            .lines()
            .find_map(|l| l.strip_prefix(&format!("{key} = \"")))
            .map(|v| v.trim_end_matches('"').to_string())
            .unwrap_or_default()
    };
    format!("{} {}", field("name"), field("version"))
}

/// The `[[package]]` entry of `name` in Cargo.lock.
fn lock_entry(name: &str) -> String {
    let entries: Vec<String> = lock_entries()
        .into_iter()
        .filter(|e| e.contains(&format!("name = \"{name}\"\n")))
        .collect();
    assert_eq!(entries.len(), 1, "one {name} in Cargo.lock: {entries:?}");
    entries[0].clone()
}

#[test]
fn only_babble_and_k_depend_on_the_ik_baseline_packages() {
    for package in IK_BASELINE_ONLY {
        let dependents: Vec<String> = lock_entries()
            .iter()
            .filter(|e| e.contains(&format!("\"{package}\"")))
            .map(|e| id(e))
            .collect();
        assert!(
            dependents
                .iter()
                .all(|d| d.starts_with("babble ") || d.starts_with("k ")),
            "{package} is depended on by {dependents:?}"
        );
    }
}

#[test]
fn patched_crates_are_built_from_vendor() {
    for name in ["egui-wgpu", "urdf-rs"] {
        let entry = lock_entry(name);
        assert!(
            !entry.contains("source ="),
            "{name} comes from vendor/, not the registry: {entry}"
        );
        let dir = Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("vendor")
            .join(name);
        assert!(
            dir.join("PATCHED.md").is_file(),
            "{name} documents its patch"
        );
    }
}

#[test]
fn urdf_rs_carries_its_recorded_change() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("vendor/urdf-rs");
    let diff = std::fs::read_to_string(dir.join("PATCHED.diff")).expect("PATCHED.diff");
    let manifest = std::fs::read_to_string(dir.join("Cargo.toml")).expect("Cargo.toml");
    let changed = |prefix: char| -> Vec<String> {
        diff.lines()
            .filter(|l| l.starts_with(prefix) && !l.starts_with(&format!("{prefix}{prefix}")))
            .map(|l| l[1..].to_string())
            .collect()
    };
    let (removed, added) = (changed('-'), changed('+'));
    assert!(!added.is_empty());
    for line in &added {
        assert!(manifest.lines().any(|l| l == line), "applied: {line}");
    }
    for line in &removed {
        assert!(!manifest.lines().any(|l| l == line), "replaced: {line}");
    }
    // And the build has one quick-xml.
    lock_entry("quick-xml");
}

/// Every line egui-wgpu's PATCHED.diff adds is in the file it adds it to, and the files it
/// creates exist: the copy still carries the recorded change.
#[test]
fn egui_wgpu_carries_its_recorded_change() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("vendor/egui-wgpu");
    let diff = std::fs::read_to_string(dir.join("PATCHED.diff")).expect("PATCHED.diff");
    let mut file: Option<(String, Vec<String>)> = None;
    let mut checked = 0;
    for line in diff.lines() {
        if let Some(path) = line.strip_prefix("+++ b/") {
            let text = std::fs::read_to_string(dir.join(path))
                .unwrap_or_else(|e| panic!("vendor/egui-wgpu/{path}: {e}"));
            file = Some((path.to_string(), text.lines().map(str::to_string).collect()));
        } else if let Some(added) = line.strip_prefix('+') {
            let (path, lines) = file.as_ref().expect("a file header before its lines");
            assert!(
                lines.iter().any(|l| l == added),
                "vendor/egui-wgpu/{path} lacks the patched line {added:?}"
            );
            checked += 1;
        }
    }
    assert!(checked > 100, "the diff adds lines: {checked}");
    for new_file in ["src/retained.rs", "src/retained_copy.wgsl"] {
        assert!(
            diff.contains(&format!("+++ b/{new_file}")),
            "{new_file} is in the diff"
        );
    }
}
