//! The vendored, patched crates are the ones the build uses (cargo only warns when a
//! `[patch]` goes unused) and still carry the change their PATCHED.diff records.

use std::path::Path;

/// The `[[package]]` entry of `name` in Cargo.lock.
fn lock_entry(name: &str) -> String {
    let lock = std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("Cargo.lock"))
        .expect("Cargo.lock");
    let entries: Vec<&str> = lock
        .split("[[package]]")
        .filter(|e| e.contains(&format!("name = \"{name}\"\n")))
        .collect();
    assert_eq!(entries.len(), 1, "one {name} in Cargo.lock: {entries:?}");
    entries[0].to_string()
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
    let lock = std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("Cargo.lock"))
        .expect("Cargo.lock");
    assert_eq!(lock.matches("name = \"quick-xml\"\n").count(), 1);
}
