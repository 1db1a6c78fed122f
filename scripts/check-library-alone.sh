#!/usr/bin/env bash
# Builds and runs a crate that depends on babble without its default features, the way another
# project would: made in a temporary directory outside this repository, with no [patch]
# section and a target directory of its own. It loads two presets (the planar arm, and the
# humanoid's URDF) and steps their learners, then checks that none of the GPU, window or
# plotting crates is in its build.
#
#   scripts/check-library-alone.sh           (prints the errors reached; exits non-zero on failure)
#   KEEP=1 scripts/check-library-alone.sh    (leaves the temporary crate in place)
set -euo pipefail
repo=$(cd "$(dirname "$0")/.." && pwd)
dir=$(mktemp -d "${TMPDIR:-/tmp}/babble-dependent.XXXXXX")
if [[ -z "${KEEP:-}" ]]; then
    trap 'rm -rf "$dir"' EXIT
else
    echo "crate in $dir"
fi

mkdir -p "$dir/src"
cat >"$dir/Cargo.toml" <<EOF
[package]
name = "babble-dependent"
version = "0.1.0"
edition = "2024"
publish = false

[dependencies]
babble = { path = "$repo", default-features = false }
EOF

cat >"$dir/src/main.rs" <<'EOF'
use babble::engine::Learner;
use babble::experiment::ConfigSource;

/// Learns `epochs` of a preset and returns its performance error before and after.
fn learn(preset: &str, sets: &[&str], epochs: u64) -> (f64, f64) {
    let config = ConfigSource::preset(preset, sets)
        .load()
        .unwrap_or_else(|e| panic!("{preset}: {e}"));
    let mut learner = Learner::new(config.learner_params(), config.seed, 1);
    let before = learner.error().mean_m;
    learner.run(epochs);
    (before, learner.error().mean_m)
}

fn main() {
    for (preset, sets, epochs) in [
        ("fig7-height", &[][..], 300),
        ("fig10-humanoid", &["eval_every=5"][..], 5),
    ] {
        let (before, after) = learn(preset, sets, epochs);
        println!("{preset}: error {before:.4} m at epoch 0, {after:.4} m after {epochs}");
        assert!(after.is_finite(), "{preset} diverged");
        assert!(epochs < 100 || after < before, "{preset} did not learn");
    }
}
EOF

cd "$dir"
cargo run --quiet --target-dir "$dir/target"
graphics=$(cargo tree -e normal --prefix none |
    grep -E '^(wgpu|egui|egui-wgpu|eframe|winit|epaint|pollster|plotters|image|clap) ' || true)
if [[ -n "$graphics" ]]; then
    echo "babble without default features still brings:" >&2
    echo "$graphics" >&2
    exit 1
fi
echo "babble builds and learns without its default features and without [patch]"
