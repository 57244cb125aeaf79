//! Every file in tests/configs/bad/ states on its first line (`# error: …`) text its error must contain; the CLI
//! must refuse it with that text and a non-zero exit code, without panicking.

use std::path::Path;
use std::process::Command;

#[test]
fn every_bad_scene_is_refused_with_its_stated_error() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/configs/bad");
    let mut checked = 0;
    let mut entries: Vec<_> = std::fs::read_dir(&dir).unwrap().map(|e| e.unwrap().path()).collect();
    entries.sort();
    for path in entries.into_iter().filter(|p| p.extension().is_some_and(|e| e == "toml")) {
        let text = std::fs::read_to_string(&path).unwrap();
        let expected = text
            .lines()
            .next()
            .and_then(|l| l.strip_prefix("# error: "))
            .unwrap_or_else(|| panic!("{} lacks a `# error: …` first line", path.display()));
        let out = Command::new(env!("CARGO_BIN_EXE_granular"))
            .args(["run", path.to_str().unwrap(), "--out"])
            .arg(std::env::temp_dir().join("granular-bad-config"))
            .output()
            .unwrap();
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{}: exit {:?}, stderr {stderr}", path.display(), out.status);
        assert!(!stderr.contains("panicked"), "{}: panicked: {stderr}", path.display());
        assert!(stderr.contains(expected), "{}: expected `{expected}` in:\n{stderr}", path.display());
        checked += 1;
    }
    assert!(checked >= 31, "only {checked} bad scenes found");
}
