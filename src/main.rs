//! The `babble` binary: parses the command line and maps errors to exit statuses
//! (2: bad input, 3: no GPU or software adapter, or no display, 1: anything else).

mod cli;

use std::process::ExitCode;

use clap::Parser;

use babble::app::AppError;
use babble::experiment::ConfigError;
use babble::experiment::cleanup;
use babble::experiment::output_dir::OutputError;
use babble::experiment::shard::{MergeError, ShardError};
use babble::figures::FigureError;
use babble::ik::ModelError;
use babble::render::GpuError;
use cli::args::UsageError;
use cli::{Cli, Command};

fn main() -> ExitCode {
    restore_sigpipe();
    let cli = Cli::parse();
    let draws = matches!(
        cli.command,
        None | Some(Command::Gui(_) | Command::Render(_) | Command::Bench(_))
    );
    // Removed when main returns (or on an interrupt).
    let _runtime_dir = draws.then(private_runtime_dir).flatten();
    if let Some(dir) = &_runtime_dir {
        cleanup::add_private_dir(dir.path());
    }
    clean_up_on_signals();
    let result = match cli
        .command
        .unwrap_or_else(|| Command::Gui(Default::default()))
    {
        Command::Gui(args) => cli::gui::main(args),
        Command::Presets => cli::presets::main(),
        Command::Keys(args) => cli::keys::main(args),
        Command::Limits => cli::limits::main(),
        Command::Run(args) => cli::run::main(args),
        Command::Bench(args) => cli::bench::main(args),
        Command::Render(args) => cli::render::main(args),
        Command::Sweep(args) => cli::sweep::main(args),
        Command::Figure(args) => cli::figure::main(args),
        Command::Merge(args) => cli::merge::main(args),
        Command::Robot(args) => cli::robot::main(args),
        Command::Ik(args) => cli::ik::main(args),
        Command::Model(args) => cli::model::main(args),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {}", one_line(&e));
            if e.is::<ConfigError>()
                || e.is::<UsageError>()
                || e.is::<OutputError>()
                || e.is::<MergeError>()
                || e.is::<ShardError>()
                || e.downcast_ref::<ModelError>()
                    .is_some_and(ModelError::is_input)
                || matches!(
                    e.downcast_ref::<GpuError>(),
                    Some(GpuError::UnknownBackend { .. })
                )
                || matches!(
                    e.downcast_ref::<FigureError>(),
                    Some(
                        FigureError::UnknownFigure { .. }
                            | FigureError::Config(_)
                            | FigureError::Merge(_)
                    )
                )
            {
                ExitCode::from(2)
            } else if e.is::<GpuError>()
                || matches!(
                    e.downcast_ref::<AppError>(),
                    Some(AppError::NoDisplay(_) | AppError::NoAdapter(_))
                )
            {
                ExitCode::from(3)
            } else {
                ExitCode::FAILURE
            }
        }
    }
}

/// Mesa's drivers print "error: XDG_RUNTIME_DIR is invalid or not set" on every start when it
/// is missing, which reads like a failure of babble's. Where it is unset or not a directory,
/// the process gets a private one (mode 0700, removed at exit), so babble's own `error:` lines
/// are the only ones a script sees.
fn private_runtime_dir() -> Option<tempfile::TempDir> {
    let usable =
        std::env::var_os("XDG_RUNTIME_DIR").is_some_and(|dir| std::path::Path::new(&dir).is_dir());
    if usable {
        return None;
    }
    let dir = tempfile::Builder::new()
        .prefix("babble-runtime-")
        .tempdir()
        .ok()?;
    // SAFETY: called from main before any thread is started, so nothing reads the environment
    // concurrently.
    unsafe {
        std::env::set_var("XDG_RUNTIME_DIR", dir.path());
    }
    Some(dir)
}

/// On SIGINT, SIGTERM or SIGHUP: remove the temporary files and unfinished outputs being
/// written, then end as that signal would have (so a shell sees the interrupt). Started after
/// `private_runtime_dir`, which must run before any thread exists.
#[cfg(unix)]
fn clean_up_on_signals() {
    use signal_hook::consts::{SIGHUP, SIGINT, SIGTERM};
    let Ok(mut signals) = signal_hook::iterator::Signals::new([SIGINT, SIGTERM, SIGHUP]) else {
        return;
    };
    let spawned = std::thread::Builder::new()
        .name("babble-signals".into())
        .spawn(move || {
            if let Some(signal) = signals.forever().next() {
                cleanup::remove_unfinished();
                let _ = signal_hook::low_level::emulate_default_handler(signal);
                std::process::exit(128 + signal);
            }
        });
    if spawned.is_err() {
        eprintln!("warning: interrupts will not clean up unfinished files");
    }
}

#[cfg(not(unix))]
fn clean_up_on_signals() {}

/// `babble bench | head` should end quietly, as other command-line tools do, instead of
/// panicking on a write to the closed pipe: restore the default SIGPIPE action that the Rust
/// runtime replaces with "ignore".
fn restore_sigpipe() {
    #[cfg(unix)]
    // SAFETY: called first thing in main, before any thread exists; SIG_DFL is a valid action.
    unsafe {
        libc::signal(libc::SIGPIPE, libc::SIG_DFL);
    }
}

/// The error and its causes on one line, skipping causes the message already quotes.
fn one_line(e: &anyhow::Error) -> String {
    let mut line = String::new();
    for cause in e.chain() {
        let text = cause.to_string();
        if !line.contains(&text) {
            if !line.is_empty() {
                line.push_str(": ");
            }
            line.push_str(&text);
        }
    }
    line.replace('\n', " ")
}
