//! The app's rooms import each other without a loop: every `crate::…` and `super::…` path in
//! `src/` is read per folder (`state/`, `view3d/`, `runs/`, `diagnostics/`, `panels/`,
//! `style/`; `lib.rs` and `main.rs` are the root, which may use every folder and which no folder
//! may use), and the folder graph must have no cycle. Comments are not read (a doc link is not
//! an import). Also: every source file but `lib.rs` and `main.rs` lives in a folder.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

/// The folder graph: for each folder, the folders it uses, each with the files that do.
type Graph = BTreeMap<String, BTreeMap<String, BTreeSet<String>>>;

const ROOT: &str = "(root)";

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    for entry in std::fs::read_dir(dir).expect("src/ is readable") {
        let path = entry.expect("a directory entry").path();
        if path.is_dir() {
            rust_files(&path, out);
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
}

/// The text of `source` without its comments (line comments and block comments; string
/// literals are kept as they are, which is enough for the paths this reads).
fn code_of(source: &str) -> String {
    let mut out = String::with_capacity(source.len());
    let mut rest = source;
    while !rest.is_empty() {
        if let Some(r) = rest.strip_prefix("//") {
            rest = r.find('\n').map_or("", |i| &r[i..]);
        } else if let Some(r) = rest.strip_prefix("/*") {
            rest = r.find("*/").map_or("", |i| &r[i + 2..]);
        } else {
            let c = rest.chars().next().expect("non-empty");
            out.push(c);
            rest = &rest[c.len_utf8()..];
        }
    }
    out
}

fn ident_at(s: &str) -> &str {
    let end = s
        .find(|c: char| !(c.is_ascii_alphanumeric() || c == '_'))
        .unwrap_or(s.len());
    &s[..end]
}

/// The first segments named after `prefix` (`crate::`, or `self::` in the crate root) in
/// `code`: `crate::a::b` gives `a`, `crate::{a::x, b}` gives `a` and `b`.
fn heads_after(code: &str, prefix: &str) -> Vec<String> {
    let mut heads = Vec::new();
    for (i, _) in code.match_indices(prefix) {
        let before = code[..i].chars().next_back();
        if before.is_some_and(|c| c.is_ascii_alphanumeric() || c == '_' || c == ':') {
            continue;
        }
        let after = &code[i + prefix.len()..];
        if let Some(group) = after.strip_prefix('{') {
            let mut depth = 0usize;
            let mut start = true;
            for (j, c) in group.char_indices() {
                match c {
                    '{' => depth += 1,
                    '}' if depth == 0 => break,
                    '}' => depth -= 1,
                    ',' if depth == 0 => start = true,
                    c if start && !c.is_whitespace() => {
                        heads.push(ident_at(&group[j..]).to_owned());
                        start = false;
                    }
                    _ => {}
                }
            }
        } else {
            heads.push(ident_at(after).to_owned());
        }
    }
    heads.retain(|h| !h.is_empty());
    heads
}

/// The folder of a file, given its path relative to `src/`.
fn folder_of(rel: &Path) -> String {
    let mut parts = rel.components();
    let first = parts.next().expect("a file name");
    if parts.next().is_some() {
        first.as_os_str().to_string_lossy().into_owned()
    } else {
        ROOT.to_owned()
    }
}

/// The folder graph of the files `(path relative to src/, text)`.
fn graph_of(files: &[(PathBuf, String)]) -> Graph {
    let folders: BTreeSet<String> = files.iter().map(|(p, _)| folder_of(p)).collect();
    let mut graph = Graph::new();
    for (path, text) in files {
        let from = folder_of(path);
        let code = code_of(text);
        let is_mod = path.file_name().is_some_and(|n| n == "mod.rs");
        let mut heads = heads_after(&code, "crate::");
        if from == ROOT {
            // The root's own paths, and the folders it declares (`pub mod state;`).
            heads.extend(heads_after(&code, "self::"));
            heads.extend(
                heads_after(&code, "mod ")
                    .into_iter()
                    .filter(|h| h != "tests"),
            );
        }
        let mut targets: Vec<String> = heads
            .into_iter()
            .map(|h| {
                if folders.contains(&h) && h != ROOT {
                    h
                } else {
                    ROOT.to_owned()
                }
            })
            .collect();
        // `super::` from a folder's file is that folder (its mod.rs); from mod.rs, the root.
        if code.contains("super::") && is_mod {
            targets.push(ROOT.to_owned());
        }
        let node = graph.entry(from.clone()).or_default();
        for to in targets.into_iter().filter(|t| *t != from) {
            node.entry(to)
                .or_default()
                .insert(path.display().to_string());
        }
    }
    graph
}

/// A cycle of the graph, as the folders along it (first = last), if there is one.
fn find_cycle(graph: &Graph) -> Option<Vec<String>> {
    fn visit(
        graph: &Graph,
        node: &str,
        stack: &mut Vec<String>,
        done: &mut BTreeSet<String>,
    ) -> Option<Vec<String>> {
        if let Some(i) = stack.iter().position(|s| s == node) {
            let mut cycle = stack[i..].to_vec();
            cycle.push(node.to_owned());
            return Some(cycle);
        }
        if done.contains(node) {
            return None;
        }
        stack.push(node.to_owned());
        for next in graph.get(node).into_iter().flat_map(BTreeMap::keys) {
            if let Some(c) = visit(graph, next, stack, done) {
                return Some(c);
            }
        }
        stack.pop();
        done.insert(node.to_owned());
        None
    }
    let mut done = BTreeSet::new();
    graph
        .keys()
        .find_map(|n| visit(graph, n, &mut Vec::new(), &mut done))
}

fn app_sources() -> Vec<(PathBuf, String)> {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut paths = Vec::new();
    rust_files(&src, &mut paths);
    paths.sort();
    paths
        .into_iter()
        .map(|p| {
            let text = std::fs::read_to_string(&p).expect("a readable source file");
            (
                p.strip_prefix(&src).expect("under src/").to_path_buf(),
                text,
            )
        })
        .collect()
}

#[test]
fn the_apps_folders_import_each_other_without_a_loop() {
    let files = app_sources();
    let graph = graph_of(&files);
    for (from, tos) in &graph {
        let names: Vec<&str> = tos.keys().map(String::as_str).collect();
        println!("{from} → {}", names.join(", "));
    }
    if let Some(cycle) = find_cycle(&graph) {
        let edges: Vec<String> = cycle
            .windows(2)
            .map(|w| {
                let files = &graph[&w[0]][&w[1]];
                format!("{} → {} (in {:?})", w[0], w[1], files)
            })
            .collect();
        panic!(
            "import loop between the app's folders:\n{}",
            edges.join("\n")
        );
    }
    // Every room is reached from the root, and there are at least the six of them.
    let mut reached = BTreeSet::from([ROOT.to_owned()]);
    let mut todo = vec![ROOT.to_owned()];
    while let Some(n) = todo.pop() {
        for next in graph.get(&n).into_iter().flat_map(BTreeMap::keys) {
            if reached.insert(next.clone()) {
                todo.push(next.clone());
            }
        }
    }
    let all: BTreeSet<String> = graph.keys().cloned().collect();
    assert_eq!(reached, all, "folders the root never reaches");
    assert!(all.len() > 6, "folders: {all:?}");
}

#[test]
fn every_source_file_but_the_roots_lives_in_a_folder() {
    let loose: Vec<String> = app_sources()
        .into_iter()
        .filter(|(p, _)| folder_of(p) == ROOT)
        .map(|(p, _)| p.display().to_string())
        .filter(|p| p != "lib.rs" && p != "main.rs")
        .collect();
    assert!(loose.is_empty(), "files outside the folders: {loose:?}");
}

fn chain_without_loop() -> Vec<(PathBuf, String)> {
    let file = |p: &str, t: &str| (PathBuf::from(p), t.to_owned());
    vec![
        file("lib.rs", "mod a; pub mod b; use self::c::z;"),
        file(
            "a/x.rs",
            "use crate::b::y::Y; // crate::c is only named here",
        ),
        file("b/y.rs", "fn f() { let _ = crate::{c::z::Z, c}; }"),
        file("c/z.rs", "/* crate::a */ fn g() -> u8 { self::FOO }"),
    ]
}

/// The check itself finds a loop, and only a real one: a three-folder loop made of `use`
/// lines, grouped paths and a path in an expression; comments that name another folder are
/// not imports.
#[test]
fn the_check_finds_a_loop_and_ignores_comments() {
    let file = |p: &str, t: &str| (PathBuf::from(p), t.to_owned());
    let chain = chain_without_loop();
    let graph = graph_of(&chain);
    assert!(find_cycle(&graph).is_none(), "{graph:?}");
    assert_eq!(graph[ROOT].keys().collect::<Vec<_>>(), ["a", "b", "c"]);
    assert_eq!(
        graph["a"].keys().collect::<Vec<_>>(),
        ["b"],
        "the comment is not an import"
    );
    assert_eq!(graph["b"].keys().collect::<Vec<_>>(), ["c"]);
    assert!(graph["c"].is_empty(), "a block comment is not an import");
    let mut looped = chain;
    looped.push(file("c/w.rs", "fn h() { crate::a::x::run(); }"));
    let cycle = find_cycle(&graph_of(&looped)).expect("a → b → c → a");
    assert_eq!(cycle, ["a", "b", "c", "a"]);
    // A folder that uses the root (which uses every folder) is a loop too.
    let mut up = chain_without_loop();
    up.push(file("c/v.rs", "use crate::FtApp;"));
    let cycle = find_cycle(&graph_of(&up)).expect("root → a → b → c → root");
    assert_eq!(cycle.first(), cycle.last());
    assert!(cycle.contains(&ROOT.to_owned()), "{cycle:?}");
}
