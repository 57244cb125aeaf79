//! The layering: the application crate (`src/`: cli, studies) uses the library crate (`crates/granular/src/`) and
//! never the other way, in the manifests and in the sources; no module imports one that imports it back, inside a
//! layer either; and `docs/ARCHITECTURE.md` lists exactly the edges found here. The check reads the sources
//! themselves, so it needs nothing outside the repository.
//!
//! A module is a first-level file or folder of a crate's `src/` (`crates/granular/src/engine/queue.rs` belongs to
//! `engine`). An edge A -> B is any `crate::B` path (or a `crate::{B::…, …}` group) in A's files outside
//! `#[cfg(test)]` modules and comments, and in the application also any `granular::B` path (B of the library).

use std::collections::{BTreeMap, BTreeSet};
use std::path::Path;

/// Module name -> the modules it uses.
type Edges = BTreeMap<String, BTreeSet<String>>;

/// The text before the file's `#[cfg(test)] mod …` (test modules sit last by convention), without `//` comments.
fn code_of(text: &str) -> String {
    let mut end = text.len();
    let mut from = 0;
    while let Some(i) = text[from..].find("#[cfg(test)]") {
        let at = from + i;
        let rest = text[at + "#[cfg(test)]".len()..].trim_start();
        if rest.strip_prefix("mod").is_some_and(|r| r.starts_with(char::is_whitespace)) {
            end = at;
            break;
        }
        from = at + 1;
    }
    text[..end].lines().map(|l| l.find("//").map_or(l, |c| &l[..c])).collect::<Vec<_>>().join("\n")
}

fn leading_ident(s: &str) -> &str {
    let s = s.trim_start();
    let n = s.find(|c: char| !(c.is_alphanumeric() || c == '_')).unwrap_or(s.len());
    &s[..n]
}

/// The first-level modules named by the `prefix` paths of `code` (`crate::`, or `granular::` for the library).
fn used_modules(code: &str, prefix: &str) -> BTreeSet<String> {
    let mut used = BTreeSet::new();
    for (i, _) in code.match_indices(prefix) {
        if code[..i].ends_with(|c: char| c.is_alphanumeric() || c == '_') {
            continue;
        }
        let rest = &code[i + prefix.len()..];
        if let Some(group) = rest.strip_prefix('{') {
            // Split the group's top-level items at commas outside nested braces.
            let (mut depth, mut start) = (0usize, 0usize);
            for (j, c) in group.char_indices() {
                match c {
                    '{' => depth += 1,
                    '}' if depth == 0 => {
                        used.insert(leading_ident(&group[start..j]).to_string());
                        break;
                    }
                    '}' => depth -= 1,
                    ',' if depth == 0 => {
                        used.insert(leading_ident(&group[start..j]).to_string());
                        start = j + 1;
                    }
                    _ => {}
                }
            }
        } else {
            used.insert(leading_ident(rest).to_string());
        }
    }
    used.remove("");
    used
}

/// Every edge among the first-level modules of the source folder `src`, from paths starting with one of `prefixes`.
fn module_edges(src: &Path, prefixes: &[&str]) -> Edges {
    fn walk(dir: &Path, files: &mut Vec<std::path::PathBuf>) {
        for entry in std::fs::read_dir(dir).unwrap() {
            let p = entry.unwrap().path();
            if p.is_dir() {
                walk(&p, files);
            } else if p.extension().is_some_and(|e| e == "rs") {
                files.push(p);
            }
        }
    }
    let mut files = Vec::new();
    walk(src, &mut files);
    let mut edges = Edges::new();
    for p in files {
        let rel = p.strip_prefix(src).unwrap();
        let first = rel.components().next().unwrap().as_os_str().to_string_lossy();
        let module = first.strip_suffix(".rs").unwrap_or(&first).to_string();
        if module == "lib" || module == "main" {
            continue;
        }
        let code = code_of(&std::fs::read_to_string(&p).unwrap());
        let targets = edges.entry(module.clone()).or_default();
        for prefix in prefixes {
            targets.extend(used_modules(&code, prefix).into_iter().filter(|t| *t != module));
        }
    }
    edges.retain(|_, t| !t.is_empty());
    edges
}

/// The strongly connected groups of two or more modules (Tarjan), each sorted.
fn circles(edges: &Edges) -> Vec<Vec<String>> {
    struct Tarjan<'a> {
        edges: &'a Edges,
        index: BTreeMap<&'a str, usize>,
        low: BTreeMap<&'a str, usize>,
        stack: Vec<&'a str>,
        found: Vec<Vec<String>>,
    }
    impl<'a> Tarjan<'a> {
        fn visit(&mut self, v: &'a str) {
            let i = self.index.len();
            self.index.insert(v, i);
            self.low.insert(v, i);
            self.stack.push(v);
            for w in self.edges.get(v).into_iter().flatten() {
                let w = w.as_str();
                if !self.index.contains_key(w) {
                    self.visit(w);
                    let lw = self.low[w];
                    self.low.entry(v).and_modify(|l| *l = (*l).min(lw));
                } else if self.stack.contains(&w) {
                    let iw = self.index[w];
                    self.low.entry(v).and_modify(|l| *l = (*l).min(iw));
                }
            }
            if self.low[v] == self.index[v] {
                let at = self.stack.iter().position(|&x| x == v).unwrap();
                let mut group: Vec<String> = self.stack.drain(at..).map(str::to_string).collect();
                if group.len() > 1 {
                    group.sort();
                    self.found.push(group);
                }
            }
        }
    }
    let mut t = Tarjan { edges, index: BTreeMap::new(), low: BTreeMap::new(), stack: Vec::new(), found: Vec::new() };
    let nodes: BTreeSet<&str> =
        edges.iter().flat_map(|(a, bs)| std::iter::once(a.as_str()).chain(bs.iter().map(String::as_str))).collect();
    for v in nodes {
        if !t.index.contains_key(v) {
            t.visit(v);
        }
    }
    t.found
}

fn listing(edges: &Edges) -> Vec<String> {
    edges.iter().map(|(a, bs)| format!("{a} -> {}", bs.iter().cloned().collect::<Vec<_>>().join(", "))).collect()
}

/// The library's source folder and the application's, under the workspace root.
const LIBRARY: &str = "crates/granular/src";
const APPLICATION: &str = "src";

/// The edges of the library's modules and the application's, one graph (their names are disjoint).
fn workspace_edges(root: &Path) -> Edges {
    let mut edges = module_edges(&root.join(LIBRARY), &["crate::"]);
    for (module, targets) in module_edges(&root.join(APPLICATION), &["crate::", "granular::"]) {
        assert!(!edges.contains_key(&module), "{module} is a module of both crates");
        edges.insert(module, targets);
    }
    edges
}

/// The first-level modules of a source folder.
fn first_level(src: &Path) -> BTreeSet<String> {
    let names = std::fs::read_dir(src).unwrap().map(|e| e.unwrap().file_name().to_string_lossy().into_owned());
    names.map(|n| n.strip_suffix(".rs").unwrap_or(&n).to_string()).filter(|n| n != "lib" && n != "main").collect()
}

/// The packages a manifest depends on, in any `[…dependencies]` table (`name = …` or `[dependencies.name]`).
fn dependencies(manifest: &str) -> BTreeSet<String> {
    let (mut out, mut in_deps) = (BTreeSet::new(), false);
    for line in manifest.lines().map(str::trim) {
        if let Some(header) = line.strip_prefix('[') {
            let header = header.trim_end_matches(']');
            in_deps = header.ends_with("dependencies");
            if let Some((table, name)) = header.rsplit_once('.')
                && table.ends_with("dependencies")
            {
                out.insert(name.to_string());
            }
        } else if in_deps && let Some((name, _)) = line.split_once('=') {
            out.insert(name.trim().to_string());
        }
    }
    out
}

/// What breaks the crates' direction: a library manifest that depends on the application, a library module that
/// names an application module or the application crate, a plug-in crate that needs the application.
fn direction_faults(root: &Path) -> Vec<String> {
    let mut faults = vec![];
    let library = first_level(&root.join(LIBRARY));
    let lib_deps = dependencies(&std::fs::read_to_string(root.join("crates/granular/Cargo.toml")).unwrap());
    faults.extend(lib_deps.iter().filter(|d| d.starts_with("granular")).map(|d| format!("the library depends on {d}")));
    for (module, targets) in module_edges(&root.join(LIBRARY), &["crate::"]) {
        let outside: Vec<_> = targets.difference(&library).collect();
        if !outside.is_empty() {
            faults.push(format!("library module {module} uses {outside:?}, not library modules"));
        }
    }
    for p in rust_files(&root.join(LIBRARY)) {
        if code_of(&std::fs::read_to_string(&p).unwrap()).contains("granular_app") {
            faults.push(format!("{} names the application crate", p.display()));
        }
    }
    let plugin = root.join("examples/custom_plugin");
    let deps = dependencies(&std::fs::read_to_string(plugin.join("Cargo.toml")).unwrap());
    if !deps.contains("granular") || deps.contains("granular-app") {
        faults.push(format!("examples/custom_plugin must depend on the library alone: {deps:?}"));
    }
    for p in rust_files(&plugin.join("src")) {
        if code_of(&std::fs::read_to_string(&p).unwrap()).contains("granular_app") {
            faults.push(format!("{} names the application crate", p.display()));
        }
    }
    faults
}

#[test]
fn the_application_uses_the_library_and_never_the_other_way() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    assert_eq!(direction_faults(root), Vec::<String>::new());
    let app = dependencies(&std::fs::read_to_string(root.join("Cargo.toml")).unwrap());
    assert!(app.contains("granular"), "{app:?}");
    let edges = workspace_edges(root);
    assert!(edges["studies"].contains("engine") && edges["cli"].contains("studies"), "{edges:?}");
}

#[test]
fn a_library_that_reaches_into_the_application_is_caught() {
    let files = [
        ("Cargo.toml", "[dependencies]\nserde = \"1\"\n"),
        (
            "crates/granular/Cargo.toml",
            "[package]\nname = \"granular\"\n[dev-dependencies.granular-app]\npath = \"../..\"\n",
        ),
        ("crates/granular/src/lib.rs", "pub mod engine; pub mod types;"),
        (
            "crates/granular/src/engine.rs",
            "use crate::types::X;\nfn f() { crate::studies::run(); granular_app::cli::main(); }\n",
        ),
        ("crates/granular/src/types.rs", "// granular_app in a comment is no use\npub struct X;\n"),
        (
            "examples/custom_plugin/Cargo.toml",
            "[dependencies]\ngranular = { path = \"../../crates/granular\" }\ngranular-app = { path = \"../..\" }\n",
        ),
        ("examples/custom_plugin/src/main.rs", "fn main() {}\n"),
    ];
    let faults = planted("direction", &files, direction_faults);
    assert_eq!(faults.len(), 4, "{faults:#?}");
    for needle in ["depends on granular-app", "engine uses [\"studies\"]", "engine.rs names", "custom_plugin must"] {
        assert!(faults.iter().any(|f| f.contains(needle)), "{needle}: {faults:#?}");
    }
}

#[test]
fn modules_form_layers_without_a_circle_as_the_architecture_document_says() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let edges = workspace_edges(root);
    assert!(edges.len() >= 10, "{edges:?}");
    let found = circles(&edges);
    assert!(found.is_empty(), "circles among the modules: {found:?}\n{}", listing(&edges).join("\n"));
    let doc = std::fs::read_to_string(root.join("docs/ARCHITECTURE.md")).unwrap();
    let listed: Vec<&str> = doc.lines().filter(|l| l.contains(" -> ") && !l.contains('|')).map(str::trim).collect();
    assert_eq!(listed, listing(&edges), "docs/ARCHITECTURE.md's listing differs from the modules' edges");
}

#[test]
fn a_planted_circle_and_its_edges_are_found() {
    let edges = planted(
        "layers",
        &[
            ("lib.rs", "pub mod a; pub mod b; pub mod c; use crate::c::X;"),
            ("a/mod.rs", "use crate::{b::{Y, Z}, c};\n// crate::d in a comment\n"),
            ("b.rs", "fn f() { crate::a::g() }\n#[cfg(test)]\nmod tests { use crate::c; }\n"),
            ("c.rs", "#[cfg(test)] fn only_in_tests() {}\npub struct X(crate::b::Y);\n"),
        ],
        |src| module_edges(src, &["crate::"]),
    );
    assert_eq!(listing(&edges), ["a -> b, c", "b -> a", "c -> b"]);
    assert_eq!(circles(&edges), [vec!["a".to_string(), "b".into(), "c".into()]]);
    let acyclic: Edges =
        [("a".to_string(), ["b".to_string()].into()), ("b".to_string(), ["c".to_string()].into())].into();
    assert!(circles(&acyclic).is_empty());
}

/// A file's module path under the source folder (`driver/run_loop.rs` → driver::run_loop, `driver/mod.rs` → driver).
fn module_path(rel: &Path) -> Vec<String> {
    let mut parts: Vec<String> = rel.iter().map(|c| c.to_string_lossy().into_owned()).collect();
    let file = parts.pop().unwrap();
    let stem = file.strip_suffix(".rs").unwrap_or(&file).to_string();
    if !["mod", "lib", "main"].contains(&stem.as_str()) {
        parts.push(stem);
    }
    parts
}

/// The identifiers of the path that `s` starts with (`a::b::{c}` → a, b).
fn leading_path(s: &str) -> Vec<String> {
    let mut out = vec![];
    let mut rest = s.trim_start();
    loop {
        let id = leading_ident(rest);
        if id.is_empty() {
            return out;
        }
        out.push(id.to_string());
        match rest.trim_start()[id.len()..].strip_prefix("::") {
            Some(r) => rest = r,
            None => return out,
        }
    }
}

/// The items of a `{…}` group (after its opening brace), split at its top-level commas.
fn group_items(group: &str) -> Vec<&str> {
    let (mut depth, mut start, mut items) = (0usize, 0usize, vec![]);
    for (j, c) in group.char_indices() {
        match c {
            '{' => depth += 1,
            '}' if depth == 0 => {
                items.push(&group[start..j]);
                break;
            }
            '}' => depth -= 1,
            ',' if depth == 0 => {
                items.push(&group[start..j]);
                start = j + 1;
            }
            _ => {}
        }
    }
    items
}

/// Edges between sibling modules at every level, keyed by their parent (`driver` → run_loop -> checkpoint): a
/// `crate::`, `super::` or `self::` path in a file, resolved to the deepest module it names; a path into one's
/// own ancestor or descendant is no edge between siblings.
fn sibling_edges(src: &Path) -> BTreeMap<String, Edges> {
    let files = rust_files(src);
    let rel: Vec<&Path> = files.iter().map(|p| p.strip_prefix(src).unwrap()).collect();
    let modules: BTreeSet<Vec<String>> = rel.iter().map(|r| module_path(r)).collect();
    let mut out: BTreeMap<String, Edges> = BTreeMap::new();
    for (p, r) in files.iter().zip(&rel) {
        let at = module_path(r);
        let code = code_of(&std::fs::read_to_string(p).unwrap());
        for start in ["crate::", "super::", "self::"] {
            for (i, _) in code.match_indices(start) {
                if code[..i].ends_with(|c: char| c.is_alphanumeric() || c == '_' || c == ':') {
                    continue;
                }
                let mut base = match start {
                    "crate::" => vec![],
                    "self::" => at.clone(),
                    _ => at[..at.len().saturating_sub(1)].to_vec(),
                };
                let mut rest = &code[i + start.len()..];
                while let Some(r) = rest.strip_prefix("super::") {
                    base.pop();
                    rest = r;
                }
                let items = rest.strip_prefix('{').map_or(vec![rest], group_items);
                for item in items {
                    let mut target = base.clone();
                    target.extend(leading_path(item));
                    while !target.is_empty() && !modules.contains(&target) {
                        target.pop();
                    }
                    let k = at.iter().zip(&target).take_while(|(a, b)| a == b).count();
                    if k < at.len() && k < target.len() {
                        let edges = out.entry(at[..k].join("::")).or_default();
                        edges.entry(at[k].clone()).or_default().insert(target[k].clone());
                    }
                }
            }
        }
    }
    out
}

#[test]
fn no_circle_among_the_modules_of_a_layer_either() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let library = sibling_edges(&root.join(LIBRARY));
    assert!(library.get("driver").is_some_and(|e| e.contains_key("checkpoint")), "{library:?}");
    let application = sibling_edges(&root.join(APPLICATION));
    assert!(application.get("studies").is_some_and(|e| e.len() >= 3), "{application:?}");
    for (krate, edges) in [("granular", library), ("granular-app", application)] {
        for (parent, e) in &edges {
            let found = circles(e);
            assert!(found.is_empty(), "circles inside {krate} {parent:?}: {found:?}\n{}", listing(e).join("\n"));
        }
    }
}

#[test]
fn a_planted_circle_inside_a_layer_is_found() {
    let edges = planted(
        "inner",
        &[
            ("lib.rs", "pub mod a;"),
            ("a/mod.rs", "mod x; mod y; mod deep; use x::X;"),
            ("a/x.rs", "use super::*;\nuse super::{y::Y, deep};\n"),
            ("a/y.rs", "pub struct Y(crate::a::deep::Z);\n"),
            ("a/deep/mod.rs", "pub struct Z(super::super::a::x::X);\n"),
        ],
        sibling_edges,
    );
    assert_eq!(listing(&edges["a"]), ["deep -> x", "x -> deep, y", "y -> deep"]);
    assert_eq!(circles(&edges["a"]), [vec!["deep".to_string(), "x".into(), "y".into()]]);
}

/// `read` of a source tree planted in a fresh temporary folder from `files` (path, text), removed afterwards.
fn planted<T>(name: &str, files: &[(&str, &str)], read: impl Fn(&Path) -> T) -> T {
    let dir = std::env::temp_dir().join(format!("granular-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    for (path, text) in files {
        let file = dir.join(path);
        std::fs::create_dir_all(file.parent().unwrap()).unwrap();
        std::fs::write(file, text).unwrap();
    }
    let found = read(&dir);
    std::fs::remove_dir_all(&dir).unwrap();
    found
}

/// Every `.rs` file under `dir`, sorted.
fn rust_files(dir: &Path) -> Vec<std::path::PathBuf> {
    let mut out = vec![];
    for entry in std::fs::read_dir(dir).unwrap() {
        let p = entry.unwrap().path();
        if p.is_dir() {
            out.extend(rust_files(&p));
        } else if p.extension().is_some_and(|e| e == "rs") {
            out.push(p);
        }
    }
    out.sort();
    out
}

/// The functions of a rustfmt-formatted file longer than `limit` lines: (name, lines), a function running from its
/// `fn` line to the first line that closes it at the same indentation.
fn long_functions(text: &str, limit: usize) -> Vec<(String, usize)> {
    let lines: Vec<&str> = text.lines().collect();
    let mut out = vec![];
    for (i, l) in lines.iter().enumerate() {
        let body = l.trim_start();
        let indent = &l[..l.len() - body.len()];
        let rest = ["pub ", "pub(crate) ", "pub(super) ", "const ", "async ", "unsafe "]
            .iter()
            .fold(body, |b, p| b.strip_prefix(p).unwrap_or(b));
        let Some(sig) = rest.strip_prefix("fn ") else { continue };
        if l.trim_end().ends_with(';') {
            continue;
        }
        let close = format!("{indent}}}");
        if let Some(end) = lines[i + 1..].iter().position(|m| *m == close) {
            let len = end + 2;
            if len > limit {
                out.push((sig.split(['(', '<']).next().unwrap_or("").to_string(), len));
            }
        }
    }
    out
}

#[test]
fn files_and_functions_stay_short() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut long = vec![];
    for p in [LIBRARY, APPLICATION].iter().flat_map(|src| rust_files(&root.join(src))) {
        let text = std::fs::read_to_string(&p).unwrap();
        let rel = p.strip_prefix(root).unwrap().display().to_string();
        let n = text.lines().count();
        assert!(n <= 650, "{rel} has {n} lines; at most 650 (split it by role)");
        long.extend(long_functions(&text, 80).into_iter().map(|(f, n)| format!("{rel}: {f} ({n} lines)")));
    }
    assert!(long.len() <= 6, "{} functions over 80 lines, at most 6:\n{}", long.len(), long.join("\n"));
}

#[test]
fn a_long_function_is_counted_and_a_short_one_is_not() {
    let short = "fn a() {\n    let x = 1;\n}\n";
    let body: String = (0..81).map(|k| format!("    let x{k} = {k};\n")).collect();
    let long = format!("impl S {{\n    pub fn long(&self) -> u8 {{\n{body}    }}\n}}\nfn decl();\n");
    assert!(long_functions(short, 80).is_empty());
    assert_eq!(long_functions(&long, 80), [("long".to_string(), 83)]);
}
