//! The `granular` command line.

mod run;

use crate::config::Scene;
use clap::{Parser, Subcommand};
use std::path::PathBuf;

#[derive(Parser, Debug)]
#[command(name = "granular", version, about = "Event-driven granular dynamics of inelastic hard discs")]
pub struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand, Debug)]
enum Command {
    /// Run a scene file and write summary.json, samples.csv, config.toml and snapshots/ to the output folder.
    Run {
        scene: PathBuf,
        /// Output folder (default: out/<scene file stem>).
        #[arg(long)]
        out: Option<PathBuf>,
        /// Override a config value by dotted path, e.g. --set particles.0.count=500 (repeatable).
        #[arg(long = "set", value_name = "KEY.PATH=VALUE")]
        set: Vec<String>,
    },
    /// Scene-file utilities.
    Config {
        #[command(subcommand)]
        action: ConfigAction,
    },
}

#[derive(Subcommand, Debug)]
enum ConfigAction {
    /// Print the fully resolved scene (defaults filled in, overrides applied); the output is a valid scene file.
    Show {
        scene: PathBuf,
        #[arg(long = "set", value_name = "KEY.PATH=VALUE")]
        set: Vec<String>,
    },
}

/// Run the command line; returns the process exit code.
pub fn main() -> i32 {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Run { scene, out, set } => run::run_scene(&scene, out, &set),
        Command::Config { action: ConfigAction::Show { scene, set } } => {
            Scene::load(&scene, &set).map(|s| print!("{}", s.to_toml())).map_err(|e| e.into())
        }
    };
    match result {
        Ok(()) => 0,
        Err(e) => {
            eprintln!("error: {e}");
            2
        }
    }
}
