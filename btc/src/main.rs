//! `btc`: check, format, render and expand `.bt` behavior-tree files.
//!
//! Exit codes: 0 success; 1 the input has errors (or `fmt --check` found a
//! file to reformat); 2 the command line or a file could not be used.

use clap::{Parser, Subcommand, ValueEnum};
use std::path::{Path, PathBuf};
use std::process::ExitCode;

#[derive(Parser)]
#[command(
    name = "btc",
    version,
    about = "Behavior trees compiled to Rust: tools for .bt files"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Report every error in a .bt file as rustc does (file:line:col and the line).
    Check {
        /// The .bt file.
        file: PathBuf,
    },
    /// Rewrite a .bt file in the canonical layout (four spaces, one node a line).
    Fmt {
        /// The .bt file.
        file: PathBuf,
        /// Change nothing; exit 1 if the file is not in the canonical layout.
        #[arg(long)]
        check: bool,
        /// Print the formatted file instead of rewriting it.
        #[arg(long, conflicts_with = "check")]
        stdout: bool,
    },
    /// Draw the trees of a .bt file: an indented tree, Graphviz DOT or Mermaid.
    Render {
        /// The .bt file.
        file: PathBuf,
        /// The drawing.
        #[arg(long, value_enum, default_value_t = RenderFormat::Text)]
        format: RenderFormat,
        /// Only the tree of this name.
        #[arg(long)]
        tree: Option<String>,
    },
    /// Print the Rust a .bt file compiles to, formatted: for reading, and for
    /// projects that generate code in a build script instead of using bt_file!.
    Expand {
        /// The .bt file.
        file: PathBuf,
    },
}

#[derive(Clone, Copy, ValueEnum)]
enum RenderFormat {
    Text,
    Dot,
    Mermaid,
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    match run(cli.command) {
        Ok(code) => code,
        Err(Failure::Input(e)) => {
            eprint!("{e}");
            ExitCode::from(1)
        }
        Err(Failure::Use(message)) => {
            eprintln!("btc: {message}");
            ExitCode::from(2)
        }
    }
}

/// Why a command failed: the input's own errors, or something it could not use.
enum Failure {
    Input(btc::Errors),
    Use(String),
}

impl From<btc::Errors> for Failure {
    fn from(e: btc::Errors) -> Self {
        Failure::Input(e)
    }
}

fn read(path: &Path) -> Result<String, Failure> {
    std::fs::read_to_string(path)
        .map_err(|e| Failure::Use(format!("cannot read {}: {e}", path.display())))
}

fn run(command: Command) -> Result<ExitCode, Failure> {
    match command {
        Command::Check { file } => {
            let shown = file.display().to_string();
            btc::check(&read(&file)?, &shown)?;
            eprintln!("{shown}: no errors");
        }
        Command::Fmt {
            file,
            check,
            stdout,
        } => {
            let shown = file.display().to_string();
            let text = read(&file)?;
            let formatted = btc::format(&text, &shown)?;
            if stdout {
                print!("{formatted}");
            } else if check {
                if formatted != text {
                    eprintln!("{shown} is not in the canonical layout; run `btc fmt {shown}`");
                    return Ok(ExitCode::from(1));
                }
            } else if formatted != text {
                std::fs::write(&file, formatted)
                    .map_err(|e| Failure::Use(format!("cannot write {shown}: {e}")))?;
            }
        }
        Command::Render { file, format, tree } => {
            let shown = file.display().to_string();
            let format = match format {
                RenderFormat::Text => btc::Format::Text,
                RenderFormat::Dot => btc::Format::Dot,
                RenderFormat::Mermaid => btc::Format::Mermaid,
            };
            print!(
                "{}",
                btc::render(&read(&file)?, &shown, format, tree.as_deref())?
            );
        }
        Command::Expand { file } => {
            let shown = file.display().to_string();
            print!("{}", btc::expand(&read(&file)?, &shown)?);
        }
    }
    Ok(ExitCode::SUCCESS)
}
