//! `btc`: check, format, render and expand `.bt` behavior-tree files, and
//! import and export BehaviorTree.CPP v4 XML.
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
    /// Report every error in a .bt file as rustc does (file:line:col and the
    /// line), and the lints' warnings.
    Check {
        /// The .bt file.
        file: PathBuf,
        /// Exit 1 when there are warnings, as with errors.
        #[arg(long)]
        deny_warnings: bool,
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
    /// Draw the trees of a .bt file as one diagram, each tree once: an
    /// indented tree, Graphviz DOT or Mermaid.
    Render {
        /// The .bt file.
        file: PathBuf,
        /// The drawing.
        #[arg(long, value_enum, default_value_t = RenderFormat::Text)]
        format: RenderFormat,
        /// Only the tree of this name, with its subtrees drawn inside it.
        #[arg(long)]
        tree: Option<String>,
    },
    /// Print the Rust a .bt file compiles to, formatted: for reading, and for
    /// projects that generate code in a build script instead of using bt_file!.
    Expand {
        /// The .bt file.
        file: PathBuf,
    },
    /// Convert BehaviorTree.CPP v4 XML to a .bt file and the Rust its leaves
    /// need (a context struct and a trait with one method per leaf ID).
    Import {
        /// The XML file; the files its <include path=".."/> elements name
        /// are read too, relative to it.
        file: PathBuf,
        /// Where to write the .bt file (standard output without it).
        #[arg(long)]
        bt: Option<PathBuf>,
        /// Where to write the Rust for the leaves (not written without it:
        /// standard output holds the .bt text alone).
        #[arg(long)]
        rust: Option<PathBuf>,
        /// A document whose <TreeNodesModel> models the leaves the file
        /// does not (repeatable), as nav2 keeps its models in a file apart.
        #[arg(long = "models", value_name = "FILE")]
        models: Vec<PathBuf>,
    },
    /// Convert a .bt file to BehaviorTree.CPP v4 XML that Groot2 opens.
    Export {
        /// The .bt file.
        file: PathBuf,
        /// Where to write the XML (standard output without it).
        #[arg(long)]
        out: Option<PathBuf>,
        /// The tree BT.CPP runs (main_tree_to_execute); the first tree without it.
        #[arg(long, value_name = "NAME")]
        main: Option<String>,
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

fn write(path: &Path, text: &str) -> Result<(), Failure> {
    std::fs::write(path, text)
        .map_err(|e| Failure::Use(format!("cannot write {}: {e}", path.display())))
}

/// A tree the command line names must be in the file: otherwise it is a
/// mistake of the command line, with the name it probably meant.
fn known_tree(text: &str, shown: &str, name: &str) -> Result<(), Failure> {
    let names = btc::tree_names(text, shown)?;
    if names.iter().any(|n| n == name) {
        return Ok(());
    }
    let candidates: Vec<&str> = names.iter().map(String::as_str).collect();
    let hint = bt_grammar::suggest(name, &candidates)
        .map(|n| format!("; did you mean `{n}`?"))
        .unwrap_or_default();
    Err(Failure::Use(format!(
        "{shown} has no tree named `{name}`{hint}"
    )))
}

fn run(command: Command) -> Result<ExitCode, Failure> {
    match command {
        Command::Check {
            file,
            deny_warnings,
        } => {
            let shown = file.display().to_string();
            let text = read(&file)?;
            btc::check(&text, &shown)?;
            let warnings = btc::warnings(&text, &shown);
            for w in &warnings {
                eprintln!("warning: {w}");
            }
            if deny_warnings && !warnings.is_empty() {
                eprintln!("{shown}: {} warnings, denied", warnings.len());
                return Ok(ExitCode::from(1));
            }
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
            let text = read(&file)?;
            if let Some(name) = &tree {
                known_tree(&text, &shown, name)?;
            }
            let format = match format {
                RenderFormat::Text => btc::Format::Text,
                RenderFormat::Dot => btc::Format::Dot,
                RenderFormat::Mermaid => btc::Format::Mermaid,
            };
            print!("{}", btc::render(&text, &shown, format, tree.as_deref())?);
        }
        Command::Expand { file } => {
            let shown = file.display().to_string();
            print!("{}", btc::expand(&read(&file)?, &shown)?);
        }
        Command::Import {
            file,
            bt,
            rust,
            models,
        } => {
            let mut all = bt_xml::Models::default();
            for path in &models {
                all.extend(btc::models(&read(path)?, &path.display().to_string())?);
            }
            let imported = btc::import_file(&file, &all)?;
            match &bt {
                Some(path) => write(path, &imported.bt)?,
                None => print!("{}", imported.bt),
            }
            // Standard output holds the `.bt` text alone, so that
            // `btc import FILE > FILE.bt` gives a file that checks.
            match &rust {
                Some(path) => write(path, &imported.rust)?,
                None => eprintln!(
                    "btc: the leaves' Rust (a context struct and a trait) was not written; pass `--rust FILE.rs` to write it"
                ),
            }
        }
        Command::Export { file, out, main } => {
            let shown = file.display().to_string();
            let text = read(&file)?;
            if let Some(name) = &main {
                known_tree(&text, &shown, name)?;
            }
            let xml = btc::export(&text, &shown, main.as_deref())?;
            match &out {
                Some(path) => write(path, &xml)?,
                None => print!("{xml}"),
            }
        }
    }
    Ok(ExitCode::SUCCESS)
}
