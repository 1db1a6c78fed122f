//! The config and URDF loaders against inputs nobody would write: TOML built from the real keys
//! with values of every type and size, byte-level mutations of the presets, and URDF mutated
//! from the humanoid or generated small. Whatever the input, a loader does not panic, refuses
//! with one line that names what was wrong, allocates a bounded amount, and a config it
//! accepts writes out (`Config::to_toml`) to one that loads back equal.
//!
//! The runs use a fixed seed, so `cargo test` is the same every time; `PROPTEST_RNG_SEED=N`
//! explores elsewhere. Inputs worth keeping are in `tests/fuzz/config/` and `tests/fuzz/urdf/`,
//! replayed by `the_corpus_replays` (add a file there to keep a case); failures proptest finds
//! are kept in `tests/fuzz.proptest-regressions` and replayed first.

mod fuzz_input;

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::path::{Path, PathBuf};

use proptest::test_runner::{Config as RunnerConfig, RngSeed, TestCaseError, TestRunner};

use babble::engine::urdf::{self, RobotSpec};
use babble::experiment::Config;
use babble::experiment::keys::KEYS;

// ---- allocation, counted per thread (tests run side by side) ----

struct Counting;

thread_local! {
    static LIVE_BYTES: Cell<usize> = const { Cell::new(0) };
    static PEAK_BYTES: Cell<usize> = const { Cell::new(0) };
}

fn note_alloc(bytes: usize) {
    let _ = LIVE_BYTES.try_with(|live| {
        let now = live.get().saturating_add(bytes);
        live.set(now);
        let _ = PEAK_BYTES.try_with(|peak| peak.set(peak.get().max(now)));
    });
}

fn note_free(bytes: usize) {
    let _ = LIVE_BYTES.try_with(|live| live.set(live.get().saturating_sub(bytes)));
}

// SAFETY: every call is passed on to the system allocator unchanged; the counters only read
// the sizes.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        // SAFETY: the caller's contract for `alloc`, passed on.
        let p = unsafe { System.alloc(layout) };
        if !p.is_null() {
            note_alloc(layout.size());
        }
        p
    }

    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        // SAFETY: as for `alloc`.
        let p = unsafe { System.alloc_zeroed(layout) };
        if !p.is_null() {
            note_alloc(layout.size());
        }
        p
    }

    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: `ptr` came from this allocator, which is the system's.
        unsafe { System.dealloc(ptr, layout) };
        note_free(layout.size());
    }

    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        // SAFETY: as for `dealloc` and `alloc`.
        let p = unsafe { System.realloc(ptr, layout, new_size) };
        if !p.is_null() {
            note_free(layout.size());
            note_alloc(new_size);
        }
        p
    }
}

#[global_allocator]
static ALLOCATOR: Counting = Counting;

/// What loading one input may allocate at its peak. The inputs are a few kilobytes; a loader
/// that builds something in proportion to a count it was given (the 10⁴ × 10⁴ × 10⁴ points a
/// lattice may ask for, say) would pass this by far.
const MAX_LOAD_BYTES: usize = 32 << 20;

/// `f`'s result and the most it had allocated at once beyond what was live before it.
fn peak_of<R>(f: impl FnOnce() -> R) -> (R, usize) {
    let before = LIVE_BYTES.with(Cell::get);
    PEAK_BYTES.with(|peak| peak.set(before));
    let result = f();
    let peak = PEAK_BYTES.with(Cell::get);
    (result, peak.saturating_sub(before))
}

// ---- the properties ----

/// How a refusal must read: one line, beginning with what it is about.
fn check_message(message: &str, allowed_starts: &[String]) -> Result<(), String> {
    if message.contains('\n') {
        return Err(format!("error of more than one line: {message:?}"));
    }
    if !allowed_starts
        .iter()
        .any(|start| message.starts_with(start))
    {
        return Err(format!("error naming nothing expected: {message:?}"));
    }
    Ok(())
}

/// A config error names the key (`key `k`: …`, `unknown key `k``) or the text that is not TOML.
fn config_message_starts(origin: &str) -> Vec<String> {
    let mut starts: Vec<String> = KEYS.iter().map(|k| format!("key `{k}`: ")).collect();
    starts.push("unknown key `".into());
    starts.push(format!("{origin} is not valid TOML: "));
    starts
}

/// Loads `text` as a config file would be, and checks every property. `Ok(true)` if accepted.
fn check_config_text(text: &str) -> Result<bool, String> {
    let origin = "fuzz.toml";
    let (loaded, peak_bytes) = peak_of(|| Config::from_toml(text, origin));
    if peak_bytes > MAX_LOAD_BYTES {
        return Err(format!("loading allocated {peak_bytes} bytes at once"));
    }
    let config = match loaded {
        Err(e) => {
            check_message(&e.to_string(), &config_message_starts(origin))?;
            return Ok(false);
        }
        Ok(config) => config,
    };
    // What an accepted config needs to run is built without asking for more than the budgets.
    let (_, peak_bytes) = peak_of(|| config.learner_params());
    if peak_bytes > MAX_LOAD_BYTES {
        return Err(format!(
            "learner_params allocated {peak_bytes} bytes at once"
        ));
    }
    let written = config.to_toml();
    match Config::from_toml(&written, "the written config") {
        Ok(again) if again == config => Ok(true),
        Ok(again) => Err(format!(
            "the written config loads back different:\n{written}\nfirst {config:?}\nthen {again:?}"
        )),
        Err(e) => Err(format!(
            "the written config does not load back: {e}\n{written}"
        )),
    }
}

/// Loads `text` as a URDF: its leaves, its tree with a spec named from it, and through a
/// config naming it as a file. `Ok(true)` if the config accepted it.
fn check_urdf_text(text: &str, file: &Path) -> Result<bool, String> {
    let urdf_starts: Vec<String> = [
        "malformed XML",
        "not a URDF file",
        "invalid URDF",
        "link ",
        "joint ",
        "the URDF has",
        "kinematic loop",
        "unknown ",
        "active joint",
        "frozen joint",
        "non-finite",
    ]
    .map(String::from)
    .to_vec();
    let (leaves, peak_bytes) = peak_of(|| urdf::leaf_links(text));
    if peak_bytes > MAX_LOAD_BYTES {
        return Err(format!("finding the leaves allocated {peak_bytes} bytes"));
    }
    let effector_link = match leaves {
        Err(e) => {
            check_message(&e.to_string(), &urdf_starts)?;
            String::from("no_such_link")
        }
        Ok(leaves) => leaves.into_iter().next().unwrap_or_default(),
    };
    let spec = RobotSpec {
        effector_link,
        effector_point: [0.0, 0.0, 0.1],
        active_joints: None,
        frozen_joints: Vec::new(),
    };
    if let Err(e) = urdf::load_tree(text, &spec) {
        check_message(&e.to_string(), &urdf_starts)?;
    }
    std::fs::write(file, text).map_err(|e| format!("writing {}: {e}", file.display()))?;
    let path = file.to_str().ok_or("a UTF-8 temporary path")?;
    let robot = format!("robot = {}\n", toml::Value::from(path));
    let effector = format!(
        "effector_link = {}\n",
        toml::Value::from(spec.effector_link)
    );
    let mut accepted = false;
    for keys in [
        robot.clone(),
        format!("{robot}{effector}"),
        format!("{robot}{effector}task = \"height\"\n"),
        format!("{robot}{effector}normalise_joints = false\n"),
    ] {
        accepted |= check_config_text(&keys)?;
    }
    Ok(accepted)
}

fn runner(cases: u32) -> TestRunner {
    let mut config = RunnerConfig {
        cases,
        source_file: Some(file!()),
        // Shrinking a failure to its smallest form is worth a little time, not minutes.
        max_shrink_iters: 2_000,
        ..RunnerConfig::default()
    };
    if std::env::var_os("PROPTEST_RNG_SEED").is_none() {
        config.rng_seed = RngSeed::Fixed(2010);
    }
    TestRunner::new(config)
}

/// Runs `check` on `cases` inputs of `strategy`; at least `min_accepted` of them must be
/// accepted, so the round-trip property is exercised and not only the refusals.
fn fuzz<S>(
    strategy: S,
    cases: u32,
    min_accepted: u32,
    check: impl Fn(&S::Value) -> Result<bool, String>,
) where
    S: proptest::strategy::Strategy,
    S::Value: std::fmt::Debug,
{
    let accepted = Cell::new(0u32);
    let result = runner(cases).run(&strategy, |input| {
        let ok = check(&input).map_err(TestCaseError::fail)?;
        accepted.set(accepted.get() + u32::from(ok));
        Ok(())
    });
    if let Err(e) = result {
        panic!("{e}");
    }
    eprintln!("{} of {cases} inputs accepted", accepted.get());
    assert!(
        accepted.get() >= min_accepted,
        "only {} of {cases} inputs were accepted",
        accepted.get()
    );
}

#[test]
fn configs_built_from_the_keys() {
    fuzz(fuzz_input::config_text(), 1500, 100, |text| {
        check_config_text(text)
    });
}

#[test]
fn mutated_presets() {
    fuzz(fuzz_input::mutated_preset(), 1500, 100, |text| {
        check_config_text(text)
    });
}

#[test]
fn mutated_humanoid_urdf() {
    let dir = tempfile::tempdir().expect("tempdir");
    let file = dir.path().join("robot.urdf");
    fuzz(fuzz_input::mutated_humanoid(), 300, 10, |text| {
        check_urdf_text(text, &file)
    });
}

#[test]
fn generated_small_urdfs() {
    let dir = tempfile::tempdir().expect("tempdir");
    let file = dir.path().join("robot.urdf");
    fuzz(fuzz_input::small_urdf(), 600, 20, |text| {
        check_urdf_text(text, &file)
    });
}

/// Deep nesting (past the limit, where the loader must refuse before converting) and long
/// chains, in the parts babble reads and in those it does not.
#[test]
fn deep_and_long_urdfs() {
    let dir = tempfile::tempdir().expect("tempdir");
    let file = dir.path().join("robot.urdf");
    fuzz(fuzz_input::deep_or_long_urdf(), 40, 10, |text| {
        check_urdf_text(text, &file)
    });
}

/// A saved session (a config, its learner's state, its curve and moments) with changes: it
/// loads, resumes and rebuilds its moments within the allocation bound, or is refused in one
/// line naming the session or the key.
#[test]
fn mutated_sessions() {
    use babble::experiment::ConfigSource;
    use babble::experiment::record::RecordedTrial;
    use babble::experiment::session::{MomentBound, Session};

    let config = ConfigSource::preset("fig7-height", &[])
        .load()
        .expect("preset");
    let mut saved = RecordedTrial::new(&config, 0);
    saved.advance_to(30);
    let kept: Vec<std::sync::Arc<_>> = [0, 10, 20]
        .iter()
        .map(|&epoch| {
            let mut trial = RecordedTrial::new(&config, 0);
            trial.advance_to(epoch);
            std::sync::Arc::new(trial.snapshot())
        })
        .collect();
    let base = Session::of(&config, &saved).with_moments(&kept).to_toml();
    let origin = "fuzz.toml";
    let mut starts = config_message_starts(origin);
    starts.push(format!("{origin}: not a babble session: "));
    fuzz(fuzz_input::mutated_session(base), 400, 40, |text| {
        let (loaded, peak_bytes) = peak_of(|| Session::from_toml(text, origin));
        if peak_bytes > MAX_LOAD_BYTES {
            return Err(format!("loading allocated {peak_bytes} bytes at once"));
        }
        let session = match loaded {
            Err(e) => {
                check_message(&e.to_string(), &starts)?;
                return Ok(false);
            }
            Ok(session) => session,
        };
        // As the window's history bounds them (`app::history::SESSION_MOMENTS`).
        let bound = MomentBound {
            count: 239,
            bytes: 256 << 20,
        };
        let (moments, peak_bytes) =
            peak_of(|| session.moment_snapshots(session.state.epoch, bound));
        if peak_bytes > MAX_LOAD_BYTES || moments.len() > session.moments.len() {
            return Err(format!(
                "{} moments rebuilt with {peak_bytes} bytes at once",
                moments.len()
            ));
        }
        match session.trial(origin) {
            Ok(_) => Ok(true),
            Err(e) => check_message(&e.to_string(), &starts).map(|()| false),
        }
    });
}

fn corpus(dir: &str, extension: &str) -> Vec<PathBuf> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join(dir);
    let mut files: Vec<PathBuf> = std::fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .map(|entry| entry.expect("a directory entry").path())
        .filter(|p| p.extension().is_some_and(|e| e == extension))
        .collect();
    files.sort();
    files
}

/// Every kept input, and the presets and robots the loaders ship with, pass the properties.
#[test]
fn the_corpus_replays() {
    let configs = [
        corpus("tests/fuzz/config", "toml"),
        corpus("assets/presets", "toml"),
    ]
    .concat();
    let urdfs = [
        corpus("tests/fuzz/urdf", "urdf"),
        corpus("tests/robots", "urdf"),
        corpus("tests/robots/bad", "urdf"),
        corpus("tests/robots/real", "urdf"),
        corpus("assets/robots", "urdf"),
    ]
    .concat();
    assert!(
        configs.len() > 10 && urdfs.len() > 10,
        "{configs:?} {urdfs:?}"
    );
    for path in &configs {
        let text = std::fs::read_to_string(path).expect("corpus file");
        check_config_text(&text).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    }
    let dir = tempfile::tempdir().expect("tempdir");
    let file = dir.path().join("robot.urdf");
    for path in &urdfs {
        let text = std::fs::read_to_string(path).expect("corpus file");
        check_urdf_text(&text, &file).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    }
}
