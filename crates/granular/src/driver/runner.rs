//! A plug-in crate's command line, in the library: `run`, `resume` and `config show` for scenes that use the
//! crate's own registered plug-ins, with no dependency on the application (its studies and its `clap` command
//! line). examples/custom_plugin's `main` is one call:
//!
//! ```no_run
//! std::process::exit(granular::driver::runner::main());
//! ```
//!
//! The flags are the application's (`granular run SCENE --out DIR --set K=V --checkpoint-every T --stop-at T
//! --audit-every N`, `granular resume DIR`, `granular config show SCENE --set K=V`), so a scene, its overrides and
//! its output folder mean the same in both; progress is printed as log lines.

use super::{Checkpointing, LogLines, RunError, default_out, interrupt, resume};
use crate::config::Scene;
use crate::types::ConfigError;
use std::ffi::OsString;
use std::path::PathBuf;

/// What [`parse`] read from the command line.
#[derive(Debug, PartialEq)]
pub enum Command {
    /// `run SCENE [--out DIR] [--set K=V]… [--checkpoint-every T] [--stop-at T] [--audit-every N]`.
    Run {
        /// The scene file.
        scene: PathBuf,
        /// The output folder (`out/<scene's stem>` when not given).
        out: Option<PathBuf>,
        /// `--set` overrides, in order.
        set: Vec<String>,
        /// Checkpoints and audits.
        checkpointing: Checkpointing,
    },
    /// `resume DIR`.
    Resume {
        /// The folder with the checkpoint.
        dir: PathBuf,
    },
    /// `config show SCENE [--set K=V]…`: the scene as the run would write it to `config.toml`.
    Show {
        /// The scene file.
        scene: PathBuf,
        /// `--set` overrides.
        set: Vec<String>,
    },
}

const USAGE: &str = "run SCENE [--out DIR] [--set KEY=VALUE]... [--checkpoint-every T] [--stop-at T] \
                     [--audit-every N] | resume DIR | config show SCENE [--set KEY=VALUE]...";

fn usage(what: impl std::fmt::Display) -> ConfigError {
    ConfigError::invalid("command line", what, USAGE)
}

/// Read the arguments after the program's name.
pub fn parse(args: impl IntoIterator<Item = OsString>) -> Result<Command, ConfigError> {
    let mut args = args.into_iter().map(|a| a.to_string_lossy().into_owned());
    let word = args.next().ok_or_else(|| usage("no command"))?;
    let mut path = |what: &str| args.next().map(PathBuf::from).ok_or_else(|| usage(format!("{word} needs {what}")));
    let command = match word.as_str() {
        "run" => {
            Command::Run { scene: path("SCENE")?, out: None, set: vec![], checkpointing: Checkpointing::default() }
        }
        "resume" => Command::Resume { dir: path("DIR")? },
        "config" => match args.next().as_deref() {
            Some("show") => {
                Command::Show { scene: args.next().map(PathBuf::from).ok_or_else(|| usage("no SCENE"))?, set: vec![] }
            }
            other => return Err(usage(format!("config {}", other.unwrap_or("")))),
        },
        other => return Err(usage(other)),
    };
    flags(command, args.collect())
}

/// The flags after the command's positional argument.
fn flags(mut command: Command, rest: Vec<String>) -> Result<Command, ConfigError> {
    let mut rest = rest.into_iter();
    while let Some(flag) = rest.next() {
        let value = rest.next().ok_or_else(|| ConfigError::invalid(&flag, "nothing", "a value after the flag"))?;
        let number = |v: &str| v.parse::<f64>().map_err(|_| ConfigError::invalid(&flag, v, "a number"));
        match (&mut command, flag.as_str()) {
            (Command::Run { set, .. } | Command::Show { set, .. }, "--set") => set.push(value),
            (Command::Run { out, .. }, "--out") => *out = Some(value.into()),
            (Command::Run { checkpointing, .. }, "--checkpoint-every") => checkpointing.every = Some(number(&value)?),
            (Command::Run { checkpointing, .. }, "--stop-at") => checkpointing.stop_at = Some(number(&value)?),
            (Command::Run { checkpointing, .. }, "--audit-every") => {
                let n = value.parse().map_err(|_| ConfigError::invalid(&flag, &value, "a whole number of events"))?;
                checkpointing.audit_every = Some(n);
            }
            _ => return Err(usage(format!("{flag} {value}"))),
        }
    }
    Ok(command)
}

/// Run what `command` asks for, printing the run's closing line.
pub fn execute(command: Command) -> Result<(), RunError> {
    let outcome = match command {
        Command::Run { scene: path, out, set, checkpointing } => {
            let scene = Scene::load(&path, &set)?;
            let out = out.unwrap_or_else(|| default_out(&path, "run"));
            let run = super::Run { scene: &scene, out: &out, scene_path: &path, checkpointing };
            run.start(&mut LogLines(out.display().to_string()))?
        }
        Command::Resume { dir } => resume(&dir, &mut LogLines(dir.display().to_string()))?,
        Command::Show { scene, set } => {
            print!("{}", Scene::load(&scene, &set)?.to_toml());
            return Ok(());
        }
    };
    eprintln!("{}", outcome.line);
    Ok(())
}

/// The whole command line: parse the process's arguments, install the SIGINT/SIGTERM handlers (an interrupted
/// run checkpoints and exits), run; returns the exit code (0, 2 for an error, 128 + the signal when interrupted),
/// as the application's.
pub fn main() -> i32 {
    let result = parse(std::env::args_os().skip(1)).map_err(RunError::from).and_then(|command| {
        interrupt::install().map_err(|e| RunError::CheckFailed(format!("cannot install the signal handlers: {e}")))?;
        execute(command)
    });
    exit_code(result)
}

/// A command's exit code, its error printed: 0, 128 + the signal for an interrupted run (its closing line
/// printed), 2 for any other error. The application's command line ends the same way.
pub fn exit_code(result: Result<(), RunError>) -> i32 {
    match result {
        Ok(()) => 0,
        Err(RunError::Interrupted { signal, line }) => {
            eprintln!("{line}");
            128 + signal
        }
        Err(e) => {
            eprintln!("error: {e}");
            2
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn args(line: &str) -> Vec<OsString> {
        line.split_whitespace().map(OsString::from).collect()
    }

    #[test]
    fn reads_the_applications_flags() {
        let c = parse(args("run s.toml --out o --set run.time=3 --stop-at 2.5 --audit-every 10")).unwrap();
        let Command::Run { scene, out, set, checkpointing } = c else { panic!("{c:?}") };
        assert_eq!((scene, out), (PathBuf::from("s.toml"), Some(PathBuf::from("o"))));
        assert_eq!(set, ["run.time=3"]);
        assert_eq!(
            (checkpointing.stop_at, checkpointing.audit_every, checkpointing.every),
            (Some(2.5), Some(10), None)
        );
        assert_eq!(parse(args("resume o")).unwrap(), Command::Resume { dir: "o".into() });
        let show = parse(args("config show s.toml --set a=1")).unwrap();
        assert_eq!(show, Command::Show { scene: "s.toml".into(), set: vec!["a=1".into()] });
    }

    #[test]
    fn refuses_what_it_does_not_know_naming_it() {
        for (line, needle) in [
            ("", "no command"),
            ("render x", "render"),
            ("run", "run needs SCENE"),
            ("run s.toml --frames 3", "--frames 3"),
            ("run s.toml --stop-at soon", "--stop-at"),
            ("run s.toml --out", "--out"),
            ("resume o --set a=1", "--set a=1"),
        ] {
            let e = parse(args(line)).unwrap_err().to_string();
            assert!(e.contains(needle), "{line:?}: {e}");
        }
    }
}
