//! Stamps the commit the crate is built from into `GRANULAR_COMMIT` (read by `reproduce`'s report), so a report
//! names the code that made it, not whatever the folder it runs in holds.

use std::path::Path;
use std::process::Command;

fn git(args: &[&str]) -> Option<String> {
    let out = Command::new("git").args(args).output().ok().filter(|o| o.status.success())?;
    Some(String::from_utf8_lossy(&out.stdout).trim().to_string())
}

fn main() {
    let commit = match git(&["rev-parse", "--short=12", "HEAD"]) {
        Some(c) => {
            let dirty = git(&["status", "--porcelain", "--untracked-files=no"]).is_some_and(|s| !s.is_empty());
            format!("{c}{}", if dirty { "+changes" } else { "" })
        }
        None => "unknown (not a git checkout)".into(),
    };
    println!("cargo:rustc-env=GRANULAR_COMMIT={commit}");
    // Stamp again when the sources or the checkout change.
    println!("cargo:rerun-if-changed=src");
    println!("cargo:rerun-if-changed=crates/granular/src");
    println!("cargo:rerun-if-changed=build.rs");
    for p in [".git/HEAD", ".git/index"] {
        if Path::new(p).exists() {
            println!("cargo:rerun-if-changed={p}");
        }
    }
}
