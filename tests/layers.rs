//! The crate's modules depend on each other one way only: error ← grid ← heuristic ←
//! search ← the planners (aco, milp) ← planner ← admissible ← experiment ← cli / wasm.
//! Read off the source: every `crate::…` path in code (comments and doc links do not
//! count) must name a module of a lower layer or the module itself, so no cycle can form.

use std::fs;
use std::path::Path;

/// The layers, bottom first; modules of one layer must not use each other.
const LAYERS: &[&[&str]] = &[
    &["error"],
    &["grid"],
    &["heuristic", "movingai"],
    &["search"],
    &["aco", "milp"],
    &["planner"],
    &["admissible"],
    &["experiment"],
    &["cli", "wasm"],
];

fn layer(module: &str) -> Option<usize> {
    LAYERS.iter().position(|l| l.contains(&module))
}

/// The top-level module a file of `src/` belongs to (`src/search/bfs.rs` → `search`).
fn module_of(rel: &Path) -> String {
    let first = rel
        .components()
        .next()
        .unwrap()
        .as_os_str()
        .to_string_lossy();
    first.trim_end_matches(".rs").to_string()
}

/// The code of `text` without comments: line comments (`//`, `///`, `//!`) are cut; the
/// crate has no block comments in code.
fn code(text: &str) -> String {
    text.lines()
        .map(|l| match l.find("//") {
            // Not inside a string: good enough for paths, which never contain `//`.
            Some(i) if !l[..i].contains('"') => &l[..i],
            Some(_) | None => l,
        })
        .collect::<Vec<_>>()
        .join("\n")
}

/// The modules named by `prefix::name` in `code`.
fn named(code: &str, prefix: &str) -> Vec<String> {
    code.match_indices(prefix)
        .filter(|(i, _)| {
            // A whole path segment: `crate::x`, not `my_crate::x`.
            code[..*i]
                .chars()
                .last()
                .is_none_or(|c| !c.is_alphanumeric() && c != '_')
        })
        .flat_map(|(i, _)| {
            let rest = &code[i + prefix.len()..];
            let segment = |s: &str| -> String {
                s.trim()
                    .chars()
                    .take_while(|c| c.is_alphanumeric() || *c == '_')
                    .collect()
            };
            match rest.strip_prefix('{') {
                // `crate::{grid::Grid, Error}`: each item's first segment.
                Some(list) => list[..list.find('}').unwrap_or(list.len())]
                    .split(',')
                    .map(segment)
                    .filter(|s| !s.is_empty())
                    .collect(),
                None => vec![segment(rest)],
            }
        })
        .collect()
}

fn files(dir: &Path, out: &mut Vec<std::path::PathBuf>) {
    for entry in fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.is_dir() {
            files(&path, out);
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
}

#[test]
fn modules_depend_on_lower_layers_only() {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut all = Vec::new();
    files(&src, &mut all);
    let mut checked = 0;
    let mut wrong = Vec::new();
    for path in &all {
        let rel = path.strip_prefix(&src).unwrap();
        let module = module_of(rel);
        if module == "lib" || module == "main" {
            continue;
        }
        let own = layer(&module).unwrap_or_else(|| panic!("{rel:?}: module {module} has no layer"));
        let text = code(&fs::read_to_string(path).unwrap());
        // The CLI is part of the binary and names the library `cosine_astar::`.
        for dep in named(&text, "crate::")
            .into_iter()
            .chain(named(&text, "cosine_astar::"))
        {
            if dep == module || dep.chars().next().is_some_and(|c| c.is_uppercase()) {
                continue; // itself, or a re-export at the crate root (`crate::Error`)
            }
            checked += 1;
            match layer(&dep) {
                Some(l) if l < own => {}
                _ => wrong.push(format!("{}: {module} uses {dep}", rel.display())),
            }
        }
    }
    assert!(
        checked > 50,
        "only {checked} paths found: is the parser broken?"
    );
    assert!(
        wrong.is_empty(),
        "dependencies pointing up or sideways:\n{}",
        wrong.join("\n")
    );
}

#[test]
fn the_checker_sees_an_upward_path() {
    // What the test above would catch: search naming the MILP planner.
    let text = code("use crate::grid::Grid;\n// crate::planner in a comment\nfn f(m: &crate::milp::Milp) {}\nuse crate::{aco::Aco, Error};");
    assert_eq!(named(&text, "crate::"), ["grid", "milp", "aco", "Error"]);
    assert!(layer("milp") > layer("search"));
}
