//! The layering: no module of `src/` imports one that imports it back (`../shared/tools/layers.py` finds every
//! circle), and `docs/ARCHITECTURE.md` lists exactly the edges the script prints.

use std::path::Path;
use std::process::Command;

#[test]
fn modules_form_layers_without_a_circle_as_the_architecture_document_says() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let script = root.join("../shared/tools/layers.py");
    assert!(script.exists(), "{} is missing", script.display());
    let o = Command::new("python3").arg(&script).arg(root.join("src")).output().unwrap();
    let text = String::from_utf8_lossy(&o.stdout);
    assert!(o.status.success(), "circles among the modules:\n{text}");
    let doc = std::fs::read_to_string(root.join("docs/ARCHITECTURE.md")).unwrap();
    let edges: Vec<&str> = text.lines().filter(|l| l.starts_with("  ") && l.contains(" -> ")).map(str::trim).collect();
    assert!(edges.len() >= 10, "{text}");
    let listed: Vec<&str> = doc.lines().filter(|l| l.contains(" -> ") && !l.contains('|')).map(str::trim).collect();
    assert_eq!(listed, edges, "docs/ARCHITECTURE.md's listing differs from layers.py's");
}
