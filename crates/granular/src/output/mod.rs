//! Writers: every file is written to a temporary name and renamed into place, so an interrupted run never leaves
//! a truncated output behind.

pub mod gsd;
pub mod movie;
pub mod picture;
pub mod render;
pub mod svg;
pub mod vtk;
pub mod xyz;

use crate::types::math::Vector;
use std::fmt::Write as _;
use std::io::Write;
use std::path::Path;

/// A position's or velocity's three components as the XYZ and VTK writers print them, each followed by a space: a
/// disc's z is written `0`.
fn triple(out: &mut String, v: &Vector) {
    let _ = write!(out, "{:.17e} {:.17e} ", v[0], v[1]);
    match v.get(2) {
        Some(z) => {
            let _ = write!(out, "{z:.17e} ");
        }
        None => out.push_str("0 "),
    }
}

/// What [`write_atomic`] puts between a file's name and the writer's process id in its temporary's name.
const TEMPORARY: &str = ".tmp";

/// Write `bytes` to `path` atomically (temporary file in the same folder, flushed, then renamed).
///
/// ```
/// let path = std::env::temp_dir().join(format!("granular-doc-{}", std::process::id())).join("a.csv");
/// granular::output::write_atomic(&path, b"x,y\n1,2\n")?;
/// assert_eq!(std::fs::read_to_string(&path)?, "x,y\n1,2\n");
/// # std::fs::remove_dir_all(path.parent().unwrap())?;
/// # Ok::<(), std::io::Error>(())
/// ```
pub fn write_atomic(path: &Path, bytes: &[u8]) -> std::io::Result<()> {
    let dir = path.parent().filter(|p| !p.as_os_str().is_empty()).unwrap_or(Path::new("."));
    std::fs::create_dir_all(dir)?;
    let name = path.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
    let tmp = dir.join(format!(".{name}{TEMPORARY}{}", std::process::id()));
    {
        let mut f = std::fs::File::create(&tmp)?;
        f.write_all(bytes)?;
        f.sync_all()?;
    }
    std::fs::rename(&tmp, path)
}

/// Remove the temporaries of [`write_atomic`] (`.NAME.tmpPID`) that a killed process left in `dir`; returns how
/// many. A missing folder has none.
pub fn remove_stale_temporaries(dir: &Path) -> std::io::Result<usize> {
    let Ok(entries) = std::fs::read_dir(dir) else { return Ok(0) };
    let own = std::process::id().to_string();
    let mut removed = 0;
    for entry in entries {
        let entry = entry?;
        let name = entry.file_name().to_string_lossy().into_owned();
        let stale = name.starts_with('.')
            && name
                .rsplit_once(TEMPORARY)
                .is_some_and(|(_, pid)| !pid.is_empty() && pid.bytes().all(|b| b.is_ascii_digit()) && pid != own);
        if stale && entry.file_type()?.is_file() {
            std::fs::remove_file(entry.path())?;
            removed += 1;
        }
    }
    Ok(removed)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn atomic_write_replaces_and_leaves_no_temporary() {
        let dir = std::env::temp_dir().join(format!("granular-atomic-{}", std::process::id()));
        let path = dir.join("a.txt");
        write_atomic(&path, b"one").unwrap();
        write_atomic(&path, b"two").unwrap();
        assert_eq!(std::fs::read_to_string(&path).unwrap(), "two");
        assert_eq!(std::fs::read_dir(&dir).unwrap().count(), 1);
        std::fs::remove_dir_all(dir).unwrap();
    }

    #[test]
    fn only_other_processes_temporaries_are_stale() {
        let dir = std::env::temp_dir().join(format!("granular-stale-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let own = format!(".b.txt.tmp{}", std::process::id());
        for name in [".a.txt.tmp1", own.as_str(), ".hidden", "c.tmp2", ".d.tmpx"] {
            std::fs::write(dir.join(name), b"").unwrap();
        }
        assert_eq!(remove_stale_temporaries(&dir).unwrap(), 1);
        assert!(!dir.join(".a.txt.tmp1").exists());
        assert_eq!(std::fs::read_dir(&dir).unwrap().count(), 4);
        assert_eq!(remove_stale_temporaries(&dir.join("missing")).unwrap(), 0);
        std::fs::remove_dir_all(dir).unwrap();
    }
}
