//! No two files of `src/` import each other: the tree reads as the pipeline, each file
//! leaning on the ones below it. Read from the `use` declarations and the `crate::…` and
//! `super::…` paths of every file (test modules and comments left out), resolved to the
//! file that defines the module they name.
//!
//! `cargo test --release --test imports -- --nocapture` also prints the largest files.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

/// A module's path: `["bin", "cli", "run"]` for `src/cli/run.rs`, `["passes", "mixed"]` for
/// the library's `src/passes/mixed.rs`. The binary's modules (under `src/main.rs`) start
/// with `bin`, the library's with nothing.
type Module = Vec<String>;

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    let mut entries: Vec<_> = std::fs::read_dir(dir)
        .expect("src/ is readable")
        .map(|e| e.expect("a directory entry").path())
        .collect();
    entries.sort();
    for p in entries {
        if p.is_dir() {
            rust_files(&p, out);
        } else if p.extension().is_some_and(|e| e == "rs") {
            out.push(p);
        }
    }
}

/// The module a file of `src/` defines.
fn module_of(rel: &Path) -> Module {
    let mut parts: Vec<String> = rel
        .iter()
        .map(|c| c.to_string_lossy().into_owned())
        .collect();
    let last = parts.pop().expect("a file name");
    let stem = last.trim_end_matches(".rs").to_string();
    if stem != "mod" && stem != "lib" && stem != "main" {
        parts.push(stem.clone());
    }
    let binary = stem == "main" || parts.first().is_some_and(|p| p == "cli");
    if binary {
        parts.insert(0, "bin".to_string());
    }
    parts
}

/// `text` without comments, string literals and inline `mod name { … }` blocks (the test
/// modules, whose `super` is the file itself).
fn code_of(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for line in text.lines() {
        let code = line.split("//").next().unwrap_or("");
        out.push_str(code);
        out.push('\n');
    }
    // Inline modules: `mod name {` up to its matching brace.
    let mut result = String::with_capacity(out.len());
    let mut rest = out.as_str();
    while let Some(at) = find_inline_mod(rest) {
        result.push_str(&rest[..at]);
        let open = at + rest[at..].find('{').expect("the block's brace");
        let mut depth = 0;
        let mut end = rest.len();
        for (k, c) in rest[open..].char_indices() {
            match c {
                '{' => depth += 1,
                '}' => {
                    depth -= 1;
                    if depth == 0 {
                        end = open + k + 1;
                        break;
                    }
                }
                _ => {}
            }
        }
        rest = &rest[end..];
    }
    result.push_str(rest);
    result
}

/// Where the first `mod name {` of `s` starts.
fn find_inline_mod(s: &str) -> Option<usize> {
    let mut from = 0;
    while let Some(k) = s[from..].find("mod ") {
        let at = from + k;
        let before_ok = at == 0 || !s.as_bytes()[at - 1].is_ascii_alphanumeric();
        let after = &s[at + 4..];
        let name_len = after
            .find(|c: char| !(c.is_alphanumeric() || c == '_'))
            .unwrap_or(after.len());
        let tail = after[name_len..].trim_start();
        if before_ok && name_len > 0 && tail.starts_with('{') {
            return Some(at);
        }
        from = at + 4;
    }
    None
}

/// Every `use` declaration of `code` (a line that starts one, up to its `;`), as the paths
/// its tree names.
fn use_paths(code: &str) -> Vec<Vec<String>> {
    let mut paths = Vec::new();
    let mut lines = code.lines();
    while let Some(line) = lines.next() {
        let t = line.trim_start();
        let t = t.strip_prefix("pub ").unwrap_or(t);
        let t = match t.strip_prefix("pub(") {
            Some(r) => r.split_once(") ").map_or(t, |(_, r)| r),
            None => t,
        };
        let Some(mut decl) = t.strip_prefix("use ").map(str::to_string) else {
            continue;
        };
        while !decl.contains(';') {
            match lines.next() {
                Some(more) => decl.push_str(more),
                None => break,
            }
        }
        let decl = decl.split(';').next().unwrap_or("");
        // Whitespace only where it separates `as`.
        let tree = decl.split_whitespace().collect::<Vec<_>>().join(" ");
        let tree = ["::", "{", "}", ","].iter().fold(tree, |t, sep| {
            t.replace(&format!(" {sep}"), sep)
                .replace(&format!("{sep} "), sep)
        });
        flatten(&tree, &mut Vec::new(), &mut paths);
    }
    paths
}

/// The paths written out in the code (`super::validate_solids::check(…)`, `crate::x::Y`),
/// which import as a `use` does.
fn inline_paths(code: &str) -> Vec<Vec<String>> {
    let mut paths = Vec::new();
    let bytes = code.as_bytes();
    for start in ["crate::", "super::"] {
        let mut from = 0;
        while let Some(k) = code[from..].find(start) {
            let at = from + k;
            from = at + start.len();
            if at > 0
                && (bytes[at - 1].is_ascii_alphanumeric()
                    || bytes[at - 1] == b'_'
                    || bytes[at - 1] == b':')
            {
                continue;
            }
            let len = code[at..]
                .find(|c: char| !(c.is_ascii_alphanumeric() || c == '_' || c == ':'))
                .unwrap_or(code.len() - at);
            let path: Vec<String> = code[at..at + len]
                .split("::")
                .filter(|s| !s.is_empty())
                .map(str::to_string)
                .collect();
            paths.push(path);
        }
    }
    paths
}

/// The paths of a use tree `a::{b,c::{d,e}}` with `prefix` before it.
fn flatten(tree: &str, prefix: &mut Vec<String>, out: &mut Vec<Vec<String>>) {
    if let Some(open) = tree.find('{') {
        let head: Vec<String> = tree[..open]
            .split("::")
            .filter(|s| !s.is_empty())
            .map(str::to_string)
            .collect();
        let inner = &tree[open + 1..tree.rfind('}').unwrap_or(tree.len())];
        let n = prefix.len();
        prefix.extend(head);
        let (mut depth, mut start) = (0, 0);
        for (k, c) in inner.char_indices() {
            match c {
                '{' => depth += 1,
                '}' => depth -= 1,
                ',' if depth == 0 => {
                    flatten(&inner[start..k], prefix, out);
                    start = k + 1;
                }
                _ => {}
            }
        }
        flatten(&inner[start..], prefix, out);
        prefix.truncate(n);
    } else if !tree.is_empty() {
        let mut p = prefix.clone();
        let item = tree.split(" as ").next().unwrap_or(tree);
        p.extend(
            item.split("::")
                .filter(|s| !s.is_empty() && *s != "*")
                .map(str::to_string),
        );
        if p.last().is_some_and(|s| s == "self") {
            p.pop();
        }
        out.push(p);
    }
}

/// The file module that `path`, used in the file of module `from`, names; `None` for
/// another crate.
fn resolve(path: &[String], from: &Module, modules: &BTreeSet<Module>) -> Option<Module> {
    let first = path.first()?;
    let root: Module = if from.first().is_some_and(|b| b == "bin") {
        vec!["bin".to_string()]
    } else {
        Vec::new()
    };
    let mut base: Module;
    let mut rest = path;
    match first.as_str() {
        "crate" => {
            base = root;
            rest = &path[1..];
        }
        "sphfsi" => {
            base = Vec::new();
            rest = &path[1..];
        }
        "self" => {
            base = from.clone();
            rest = &path[1..];
        }
        "super" => {
            base = from.clone();
            while rest.first().is_some_and(|s| s == "super") {
                base.pop();
                rest = &rest[1..];
            }
        }
        name => {
            // A child module of this one, used by its bare name.
            let mut child = from.clone();
            child.push(name.to_string());
            if modules.contains(&child) {
                base = from.clone();
            } else {
                return None;
            }
        }
    }
    // The longest prefix that is a file's module.
    let mut best = None;
    let mut m = base.clone();
    if modules.contains(&m) {
        best = Some(m.clone());
    }
    for seg in rest {
        m.push(seg.clone());
        if modules.contains(&m) {
            best = Some(m.clone());
        }
    }
    best
}

#[test]
fn no_two_files_import_each_other() {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut files = Vec::new();
    rust_files(&src, &mut files);
    let module_file: BTreeMap<Module, PathBuf> = files
        .iter()
        .map(|f| (module_of(f.strip_prefix(&src).unwrap()), f.clone()))
        .collect();
    let modules: BTreeSet<Module> = module_file.keys().cloned().collect();
    let mut imports: BTreeMap<Module, BTreeSet<Module>> = BTreeMap::new();
    let mut sizes = Vec::new();
    for (m, f) in &module_file {
        let text = std::fs::read_to_string(f).unwrap();
        sizes.push((
            text.lines().count(),
            f.strip_prefix(&src).unwrap().to_path_buf(),
        ));
        let deps = imports.entry(m.clone()).or_default();
        let code = code_of(&text);
        for p in use_paths(&code).into_iter().chain(inline_paths(&code)) {
            if let Some(target) = resolve(&p, m, &modules)
                && &target != m
                // A file's own children are below it: `mod.rs` naming them is the tree.
                && !(target.len() > m.len() && target.starts_with(m))
            {
                deps.insert(target);
            }
        }
    }
    let mut circles = Vec::new();
    for (a, deps) in &imports {
        for b in deps {
            if a < b && imports.get(b).is_some_and(|d| d.contains(a)) {
                circles.push(format!(
                    "{} <-> {}",
                    module_file[a].display(),
                    module_file[b].display()
                ));
            }
        }
    }
    sizes.sort();
    for (n, f) in sizes.iter().rev().take(5) {
        println!("{n:5} lines  src/{}", f.display());
    }
    assert!(
        circles.is_empty(),
        "files that import each other:\n{}",
        circles.join("\n")
    );
}

#[test]
fn the_reader_sees_what_it_must() {
    let code = code_of(
        "use super::a::{B, c::{D, E as F}};\n// use crate::x;\nmod tests {\n    use super::*;\n}\nuse crate::y::Z;\n",
    );
    let paths = use_paths(&code);
    let s = |v: &[&str]| v.iter().map(|x| x.to_string()).collect::<Vec<_>>();
    assert_eq!(
        paths,
        vec![
            s(&["super", "a", "B"]),
            s(&["super", "a", "c", "D"]),
            s(&["super", "a", "c", "E"]),
            s(&["crate", "y", "Z"])
        ]
    );
    assert_eq!(
        inline_paths("let x = super::a::b(1) + crate::c::D::E;"),
        vec![s(&["crate", "c", "D", "E"]), s(&["super", "a", "b"])]
    );
    assert_eq!(
        module_of(Path::new("cli/run.rs")),
        s(&["bin", "cli", "run"])
    );
    assert_eq!(module_of(Path::new("passes/mod.rs")), s(&["passes"]));
    assert_eq!(module_of(Path::new("lib.rs")), Vec::<String>::new());
}
