//! The `babble` binary: parses the command line and maps errors to exit statuses
//! (2: bad input, 3: no GPU or software adapter, or no display, 1: anything else).

mod cli;

use std::process::ExitCode;

use clap::Parser;

use babble::app::AppError;
use babble::experiment::ConfigError;
use babble::figures::FigureError;
use babble::render::GpuError;
use cli::{Cli, Command, UsageError};

fn main() -> ExitCode {
    restore_sigpipe();
    let cli = Cli::parse();
    let result = match cli
        .command
        .unwrap_or_else(|| Command::Gui(Default::default()))
    {
        Command::Gui(args) => cli::gui::main(args),
        Command::Presets => {
            cli::presets::main();
            Ok(())
        }
        Command::Run(args) => cli::run::main(args),
        Command::Bench(args) => cli::bench::main(args),
        Command::Render(args) => cli::render::main(args),
        Command::Sweep(args) => cli::sweep::main(args),
        Command::Figure(args) => cli::figure::main(args),
        Command::Robot(args) => cli::robot::main(args),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {}", one_line(&e));
            if e.is::<ConfigError>()
                || e.is::<UsageError>()
                || matches!(
                    e.downcast_ref::<FigureError>(),
                    Some(FigureError::UnknownFigure { .. } | FigureError::Config(_))
                )
            {
                ExitCode::from(2)
            } else if e.is::<GpuError>()
                || matches!(e.downcast_ref::<AppError>(), Some(AppError::NoDisplay(_)))
            {
                ExitCode::from(3)
            } else {
                ExitCode::FAILURE
            }
        }
    }
}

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
