//! The source tree's shape: no import cycles between files, and no file in src/ over 700 lines.
//!
//! The import graph is read from the sources themselves, with no parser crate: each file's
//! `use` declarations (`crate::`, `super::`, `self::`, a child module's name, `babble::` from the
//! binary, grouped trees) and the paths in its code that start with one of those, each resolved
//! to the file that defines the module it names (`a/b.rs` or `a/b/mod.rs`; an item maps to its
//! module's file, following `use` re-exports to where the item is defined). `mod` declarations
//! are not imports. A file's tests count as part of the file.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

const MAX_LINES: usize = 700;

#[test]
fn no_import_cycles_between_files() {
    let graph = ImportGraph::from_sources(&read_src());
    let report = graph.cycle_report();
    assert!(report.is_empty(), "import cycles between files:\n{report}");
}

#[test]
fn no_file_in_src_over_700_lines() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut long = Vec::new();
    for path in files_under(&root.join("src")) {
        let Ok(text) = std::fs::read_to_string(&path) else {
            continue;
        };
        let lines = text.lines().count();
        if lines > MAX_LINES {
            long.push(format!("{} ({lines} lines)", relative(root, &path)));
        }
    }
    assert!(
        long.is_empty(),
        "files in src/ over {MAX_LINES} lines:\n{}",
        long.join("\n")
    );
}

#[test]
fn every_source_file_is_reached_from_a_crate_root() {
    let sources = read_src();
    let graph = ImportGraph::from_sources(&sources);
    let unreached: Vec<&String> = sources
        .keys()
        .filter(|f| !graph.files.contains(*f))
        .collect();
    assert!(
        unreached.is_empty(),
        "not reached by any `mod` from src/lib.rs or src/main.rs, so not checked: {unreached:?}"
    );
}

#[test]
fn the_graph_builder_finds_a_cycle_through_re_exports_and_grouped_paths() {
    let cyclic = sources(&[
        (
            "src/lib.rs",
            "pub mod a;\npub mod b;\npub mod c;\npub mod leaf;\n",
        ),
        // a → b through a grouped tree; b → a::inner through the code path crate::a::...
        (
            "src/a/mod.rs",
            "mod inner;\npub use inner::Thing;\nuse crate::{b::{self, Other}, leaf};\n",
        ),
        (
            "src/a/inner.rs",
            "// use crate::c::Nothing; is a comment\npub struct Thing;\n\
             const S: &str = \"crate::c::Nothing\";\n",
        ),
        (
            "src/b.rs",
            "pub struct Other;\nfn f() { let _ = crate::a::Thing; }\n\
             #[cfg(test)]\nmod tests {\n    use super::*;\n    use super::super::leaf::L;\n}\n",
        ),
        ("src/c.rs", "use super::leaf as l;\n"),
        ("src/leaf.rs", "pub struct L;\n"),
    ]);
    let graph = ImportGraph::from_sources(&cyclic);
    assert_eq!(
        graph.edge_list(),
        [
            ("src/a/mod.rs", "src/a/inner.rs"),
            ("src/a/mod.rs", "src/b.rs"),
            ("src/a/mod.rs", "src/leaf.rs"),
            ("src/b.rs", "src/a/inner.rs"),
            ("src/b.rs", "src/leaf.rs"),
            ("src/c.rs", "src/leaf.rs"),
        ]
    );
    // b's path to a::Thing is a re-export: it leads to inner.rs, so this graph has no cycle.
    assert!(graph.cycles().is_empty(), "{}", graph.cycle_report());

    let mut cyclic = cyclic;
    cyclic.insert(
        "src/a/inner.rs".into(),
        "pub struct Thing(super::super::b::Other);\n".into(),
    );
    let graph = ImportGraph::from_sources(&cyclic);
    assert_eq!(
        graph.cycles(),
        [vec!["src/a/inner.rs".to_string(), "src/b.rs".to_string()]]
    );
    let report = graph.cycle_report();
    assert!(
        report.contains("src/b.rs -> src/a/inner.rs")
            && report.contains("src/a/inner.rs -> src/b.rs"),
        "{report}"
    );
}

#[test]
fn the_graph_builder_passes_a_layered_tree_and_follows_the_binary_into_the_library() {
    let layered = sources(&[
        ("src/lib.rs", "pub mod low;\npub mod high;\n"),
        (
            "src/low.rs",
            "pub fn f() {}\nmod x86 {\n    use super::f;\n}\n",
        ),
        (
            "src/high.rs",
            "use crate::low;\n#[path = \"high_tests.rs\"]\n#[cfg(test)]\nmod tests;\n",
        ),
        ("src/high_tests.rs", "use super::super::low::f;\n"),
        ("src/main.rs", "mod cli;\nfn main() { cli::run(); }\n"),
        (
            "src/cli/mod.rs",
            "use babble::high;\npub fn run() { babble::low::f(); }\n",
        ),
    ]);
    let graph = ImportGraph::from_sources(&layered);
    assert_eq!(
        graph.edge_list(),
        [
            ("src/cli/mod.rs", "src/high.rs"),
            ("src/cli/mod.rs", "src/low.rs"),
            ("src/high.rs", "src/low.rs"),
            ("src/high_tests.rs", "src/low.rs"),
            ("src/main.rs", "src/cli/mod.rs"),
        ]
    );
    assert!(graph.cycles().is_empty(), "{}", graph.cycle_report());
}

fn sources(files: &[(&str, &str)]) -> BTreeMap<String, String> {
    files
        .iter()
        .map(|(path, text)| (path.to_string(), text.to_string()))
        .collect()
}

/// Every file under src/, by its path relative to the crate ("src/engine/arm.rs").
fn read_src() -> BTreeMap<String, String> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    files_under(&root.join("src"))
        .into_iter()
        .filter(|p| p.extension().is_some_and(|e| e == "rs"))
        .map(|p| {
            let text = std::fs::read_to_string(&p)
                .unwrap_or_else(|e| panic!("cannot read {}: {e}", p.display()));
            (relative(root, &p), text)
        })
        .collect()
}

fn files_under(dir: &Path) -> Vec<PathBuf> {
    let mut files = Vec::new();
    let mut dirs = vec![dir.to_path_buf()];
    while let Some(d) = dirs.pop() {
        let entries = std::fs::read_dir(&d).unwrap_or_else(|e| panic!("{}: {e}", d.display()));
        for entry in entries.flatten() {
            let path = entry.path();
            if path.is_dir() {
                dirs.push(path);
            } else {
                files.push(path);
            }
        }
    }
    files.sort();
    files
}

fn relative(root: &Path, path: &Path) -> String {
    path.strip_prefix(root)
        .unwrap_or(path)
        .to_string_lossy()
        .replace('\\', "/")
}

// ---- Tokens ------------------------------------------------------------------------------

#[derive(Clone, Debug, PartialEq)]
enum Token {
    Ident(String),
    Str(String),
    /// `::`
    PathSep,
    Punct(char),
}

/// Rust source as identifiers, string literals and punctuation; comments, char literals,
/// lifetimes and numbers are dropped.
fn tokens(text: &str) -> Vec<Token> {
    let chars: Vec<char> = text.chars().collect();
    let at = |i: usize| chars.get(i).copied().unwrap_or('\0');
    let mut out = Vec::new();
    let mut i = 0;
    while i < chars.len() {
        let c = chars[i];
        if c.is_whitespace() {
            i += 1;
        } else if c == '/' && at(i + 1) == '/' {
            while i < chars.len() && chars[i] != '\n' {
                i += 1;
            }
        } else if c == '/' && at(i + 1) == '*' {
            let mut depth = 0;
            while i < chars.len() {
                if chars[i] == '/' && at(i + 1) == '*' {
                    depth += 1;
                    i += 2;
                } else if chars[i] == '*' && at(i + 1) == '/' {
                    depth -= 1;
                    i += 2;
                    if depth == 0 {
                        break;
                    }
                } else {
                    i += 1;
                }
            }
        } else if let Some((text, end)) = string_literal(&chars, i) {
            out.push(Token::Str(text));
            i = end;
        } else if c == '\'' {
            // A char literal ('a', '\n', '\u{1F600}') or a lifetime ('a), which is skipped.
            if at(i + 1) == '\\' {
                i += 3;
                while i < chars.len() && chars[i] != '\'' {
                    i += 1;
                }
                i += 1;
            } else if at(i + 2) == '\'' {
                i += 3;
            } else {
                i += 1;
                while at(i).is_alphanumeric() || at(i) == '_' {
                    i += 1;
                }
            }
        } else if c.is_alphabetic() || c == '_' {
            let start = i;
            while at(i).is_alphanumeric() || at(i) == '_' {
                i += 1;
            }
            let mut word: String = chars[start..i].iter().collect();
            if word == "r" && at(i) == '#' {
                // A raw identifier, r#type.
                i += 1;
                let start = i;
                while at(i).is_alphanumeric() || at(i) == '_' {
                    i += 1;
                }
                word = chars[start..i].iter().collect();
            }
            out.push(Token::Ident(word));
        } else if c.is_ascii_digit() {
            while at(i).is_alphanumeric() || at(i) == '_' {
                i += 1;
            }
        } else if c == ':' && at(i + 1) == ':' {
            out.push(Token::PathSep);
            i += 2;
        } else {
            out.push(Token::Punct(c));
            i += 1;
        }
    }
    out
}

/// A string literal starting at `i` ("…", r"…", r#"…"#, b"…", br"…", c"…"): its text (escapes
/// left as written) and the index after it.
fn string_literal(chars: &[char], i: usize) -> Option<(String, usize)> {
    let at = |j: usize| chars.get(j).copied().unwrap_or('\0');
    let before_is_ident = i > 0 && (chars[i - 1].is_alphanumeric() || chars[i - 1] == '_');
    if before_is_ident {
        return None;
    }
    let mut j = i;
    if at(j) == 'b' || at(j) == 'c' {
        j += 1;
    }
    let raw = at(j) == 'r';
    if raw {
        j += 1;
    }
    let mut hashes = 0;
    while raw && at(j) == '#' {
        hashes += 1;
        j += 1;
    }
    if at(j) != '"' {
        return None;
    }
    j += 1;
    let start = j;
    loop {
        if j >= chars.len() {
            return Some((chars[start..].iter().collect(), j));
        }
        if !raw && chars[j] == '\\' {
            j += 2;
            continue;
        }
        if chars[j] == '"' && (0..hashes).all(|k| at(j + 1 + k) == '#') {
            return Some((chars[start..j].iter().collect(), j + 1 + hashes));
        }
        j += 1;
    }
}

// ---- One file's declarations -------------------------------------------------------------

/// A path as written, within a module of its file (`scope`, the inline modules around it).
#[derive(Clone, Debug)]
struct WrittenPath {
    scope: Vec<String>,
    segments: Vec<String>,
    /// The name it binds (`use a::b as c` binds `c`); none for a glob or a path in code.
    binds: Option<String>,
    /// How it reads in the report.
    text: String,
}

#[derive(Debug, Default)]
struct FileDecls {
    /// `mod name;` declarations: scope, name, `#[path]`.
    file_mods: Vec<(Vec<String>, String, Option<String>)>,
    /// `mod name { … }`: the scope it opens.
    inline_mods: Vec<Vec<String>>,
    uses: Vec<WrittenPath>,
    code_paths: Vec<WrittenPath>,
}

fn declarations(text: &str) -> FileDecls {
    let toks = tokens(text);
    let ident = |i: usize| match toks.get(i) {
        Some(Token::Ident(s)) => Some(s.as_str()),
        _ => None,
    };
    let is = |i: usize, t: &Token| toks.get(i) == Some(t);
    let mut decls = FileDecls::default();
    // One entry per open brace: the inline module it opens, if any.
    let mut braces: Vec<Option<String>> = Vec::new();
    let scope = |braces: &Vec<Option<String>>| -> Vec<String> {
        braces.iter().flatten().cloned().collect()
    };
    let mut path_attr: Option<String> = None;
    let mut i = 0;
    while i < toks.len() {
        match &toks[i] {
            Token::Punct('{') => {
                braces.push(None);
                i += 1;
            }
            Token::Punct('}') => {
                braces.pop();
                i += 1;
            }
            Token::Punct('#')
                if is(i + 1, &Token::Punct('['))
                    && ident(i + 2) == Some("path")
                    && is(i + 3, &Token::Punct('=')) =>
            {
                if let Some(Token::Str(p)) = toks.get(i + 4) {
                    path_attr = Some(p.clone());
                }
                i += 5;
            }
            Token::Ident(kw) if kw == "mod" => {
                let Some(name) = ident(i + 1) else {
                    i += 1;
                    continue;
                };
                if is(i + 2, &Token::Punct(';')) {
                    decls
                        .file_mods
                        .push((scope(&braces), name.to_string(), path_attr.take()));
                    i += 3;
                } else if is(i + 2, &Token::Punct('{')) {
                    braces.push(Some(name.to_string()));
                    decls.inline_mods.push(scope(&braces));
                    path_attr = None;
                    i += 3;
                } else {
                    i += 1;
                }
            }
            Token::Ident(kw) if kw == "use" => {
                let end = (i..toks.len())
                    .find(|&j| is(j, &Token::Punct(';')))
                    .unwrap_or(toks.len());
                let mut trees = Vec::new();
                use_tree(&toks[i + 1..end], &[], &mut trees);
                let here = scope(&braces);
                for (segments, binds) in trees {
                    let text = format!("use {}", segments.join("::"));
                    decls.uses.push(WrittenPath {
                        scope: here.clone(),
                        segments,
                        binds,
                        text,
                    });
                }
                i = end + 1;
            }
            Token::Ident(first)
                if is(i + 1, &Token::PathSep)
                    && !(i > 0
                        && (is(i - 1, &Token::PathSep) || is(i - 1, &Token::Punct('.')))) =>
            {
                let mut segments = vec![first.clone()];
                let mut j = i + 1;
                while is(j, &Token::PathSep) {
                    match ident(j + 1) {
                        Some(s) => segments.push(s.to_string()),
                        None => break,
                    }
                    j += 2;
                }
                let text = segments.join("::");
                decls.code_paths.push(WrittenPath {
                    scope: scope(&braces),
                    segments,
                    binds: None,
                    text,
                });
                i = j;
            }
            _ => i += 1,
        }
    }
    decls
}

/// Flattens a use tree (the tokens after `use`) into paths and the names they bind.
fn use_tree(toks: &[Token], prefix: &[String], out: &mut Vec<(Vec<String>, Option<String>)>) {
    let mut path = prefix.to_vec();
    let mut i = 0;
    if toks.first() == Some(&Token::PathSep) {
        i += 1;
    }
    while i < toks.len() {
        match &toks[i] {
            Token::Ident(s) if s == "as" => {
                if let Some(Token::Ident(alias)) = toks.get(i + 1) {
                    let last = path.last().cloned();
                    if last.as_deref() == Some("self") {
                        path.pop();
                    }
                    out.push((path, (alias != "_").then(|| alias.clone())));
                }
                return;
            }
            Token::Ident(s) => {
                path.push(s.clone());
                i += 1;
            }
            Token::PathSep => i += 1,
            Token::Punct('*') => {
                out.push((path, None));
                return;
            }
            Token::Punct('{') => {
                // Split the group's contents at its top-level commas.
                let mut depth = 0;
                let mut start = i + 1;
                for j in i + 1..toks.len() {
                    match toks[j] {
                        Token::Punct('{') => depth += 1,
                        Token::Punct('}') if depth == 0 => {
                            if start < j {
                                use_tree(&toks[start..j], &path, out);
                            }
                            return;
                        }
                        Token::Punct('}') => depth -= 1,
                        Token::Punct(',') if depth == 0 => {
                            if start < j {
                                use_tree(&toks[start..j], &path, out);
                            }
                            start = j + 1;
                        }
                        _ => {}
                    }
                }
                return;
            }
            _ => i += 1,
        }
    }
    if path.last().map(String::as_str) == Some("self") {
        path.pop();
    }
    let binds = path.last().cloned();
    if !path.is_empty() {
        out.push((path, binds));
    }
}

// ---- The module tree and the graph -------------------------------------------------------

/// A module: the file it is written in and what is in it by name.
#[derive(Debug, Default)]
struct Module {
    file: String,
    children: BTreeMap<String, ModuleId>,
    /// Names bound by `use`, to the absolute path they name.
    imports: BTreeMap<String, (usize, Vec<String>)>,
}

type ModuleId = usize;

/// The library's crate (`babble`) is the first; the binary's (`src/main.rs`) the second.
const LIBRARY: &str = "babble";

#[derive(Debug, Default)]
struct ImportGraph {
    modules: Vec<Module>,
    /// Each crate's root module.
    roots: Vec<ModuleId>,
    files: BTreeSet<String>,
    /// From file, to file: the first path that makes the edge.
    edges: BTreeMap<String, BTreeMap<String, String>>,
}

impl ImportGraph {
    /// The graph of `sources` (paths relative to the crate, "src/…"), whose crate roots are
    /// src/lib.rs and src/main.rs where present.
    fn from_sources(sources: &BTreeMap<String, String>) -> Self {
        let mut graph = ImportGraph::default();
        let decls: BTreeMap<&String, FileDecls> =
            sources.iter().map(|(f, t)| (f, declarations(t))).collect();
        // Each module's id by (crate, file, scope within the file); each file's module.
        let mut file_module: BTreeMap<String, (usize, ModuleId)> = BTreeMap::new();
        let mut scoped: BTreeMap<(String, Vec<String>), ModuleId> = BTreeMap::new();
        for root_file in ["src/lib.rs", "src/main.rs"] {
            if !sources.contains_key(root_file) {
                continue;
            }
            let krate = graph.roots.len();
            let root = graph.add_module(root_file);
            graph.roots.push(root);
            let mut pending = vec![(root_file.to_string(), root)];
            while let Some((file, module)) = pending.pop() {
                if !graph.files.insert(file.clone()) {
                    continue;
                }
                file_module.insert(file.clone(), (krate, module));
                scoped.insert((file.clone(), Vec::new()), module);
                let Some(d) = decls.get(&file) else { continue };
                for scope in &d.inline_mods {
                    let parent = scoped[&(file.clone(), scope[..scope.len() - 1].to_vec())];
                    let id = graph.add_module(&file);
                    graph.modules[parent]
                        .children
                        .insert(scope[scope.len() - 1].clone(), id);
                    scoped.insert((file.clone(), scope.clone()), id);
                }
                for (scope, name, path_attr) in &d.file_mods {
                    let Some(child_file) = child_file(&file, scope, name, path_attr, sources)
                    else {
                        continue;
                    };
                    let id = graph.add_module(&child_file);
                    let parent = scoped[&(file.clone(), scope.clone())];
                    graph.modules[parent].children.insert(name.clone(), id);
                    pending.push((child_file, id));
                }
            }
        }
        // What each `use` binds, by absolute path.
        let mut resolved_uses = Vec::new();
        for (file, &(krate, _)) in &file_module {
            for u in &decls[file].uses {
                let module = scoped[&(file.clone(), u.scope.clone())];
                if let Some(absolute) = graph.absolute(krate, module, &u.segments) {
                    if let Some(name) = &u.binds {
                        graph.modules[module]
                            .imports
                            .insert(name.clone(), absolute.clone());
                    }
                    resolved_uses.push((file.clone(), absolute, u.text.clone()));
                }
            }
        }
        for (file, &(krate, _)) in &file_module {
            for p in &decls[file].code_paths {
                let module = scoped[&(file.clone(), p.scope.clone())];
                if let Some(absolute) = graph.absolute(krate, module, &p.segments) {
                    resolved_uses.push((file.clone(), absolute, p.text.clone()));
                }
            }
        }
        for (from, (krate, segments), text) in resolved_uses {
            let to = graph.file_of(krate, &segments, 0);
            if to != from {
                graph
                    .edges
                    .entry(from)
                    .or_default()
                    .entry(to)
                    .or_insert(text);
            }
        }
        graph
    }

    fn add_module(&mut self, file: &str) -> ModuleId {
        self.modules.push(Module {
            file: file.to_string(),
            ..Module::default()
        });
        self.modules.len() - 1
    }

    /// `segments` written in `module` of crate `krate`, as (crate, path from its root); none
    /// for a path into another crate or to a name that is not a module of this one.
    fn absolute(
        &self,
        krate: usize,
        module: ModuleId,
        segments: &[String],
    ) -> Option<(usize, Vec<String>)> {
        let first = segments.first()?;
        let mut rest = &segments[1..];
        let (krate, mut path) = match first.as_str() {
            "crate" => (krate, Vec::new()),
            LIBRARY if krate != 0 && !self.roots.is_empty() => (0, Vec::new()),
            "self" | "super" => {
                let mut path = self.path_of(krate, module)?;
                if first == "super" {
                    path.pop()?;
                }
                while rest.first().map(String::as_str) == Some("super") {
                    path.pop()?;
                    rest = &rest[1..];
                }
                (krate, path)
            }
            name if self.modules[module].children.contains_key(name) => {
                (krate, self.path_of(krate, module)?)
            }
            name => {
                let (k, p) = self.modules[module].imports.get(name)?;
                let mut p = p.clone();
                p.extend(rest.iter().cloned());
                return Some((*k, p));
            }
        };
        if first != "crate" && first != LIBRARY && first != "self" && first != "super" {
            path.push(first.clone());
        }
        path.extend(rest.iter().filter(|s| *s != "self").cloned());
        Some((krate, path))
    }

    /// A module's path from its crate's root.
    fn path_of(&self, krate: usize, target: ModuleId) -> Option<Vec<String>> {
        fn walk(g: &ImportGraph, at: ModuleId, target: ModuleId, path: &mut Vec<String>) -> bool {
            if at == target {
                return true;
            }
            for (name, &child) in &g.modules[at].children {
                path.push(name.clone());
                if walk(g, child, target, path) {
                    return true;
                }
                path.pop();
            }
            false
        }
        let mut path = Vec::new();
        walk(self, *self.roots.get(krate)?, target, &mut path).then_some(path)
    }

    /// The file that defines what `segments` (from crate `krate`'s root) names: the deepest
    /// module on the path, or, where the path goes on through a `use`, where that leads.
    fn file_of(&self, krate: usize, segments: &[String], depth: usize) -> String {
        let mut module = self.roots[krate];
        for (i, segment) in segments.iter().enumerate() {
            if let Some(&child) = self.modules[module].children.get(segment) {
                module = child;
                continue;
            }
            if let Some((k, target)) = self.modules[module].imports.get(segment)
                && depth < 16
            {
                let mut path = target.clone();
                path.extend(segments[i + 1..].iter().cloned());
                return self.file_of(*k, &path, depth + 1);
            }
            break;
        }
        self.modules[module].file.clone()
    }

    fn edge_list(&self) -> Vec<(&str, &str)> {
        self.edges
            .iter()
            .flat_map(|(from, tos)| tos.keys().map(move |to| (from.as_str(), to.as_str())))
            .collect()
    }

    /// The strongly connected components of more than one file, each sorted, in order.
    fn cycles(&self) -> Vec<Vec<String>> {
        let files: Vec<&String> = self.files.iter().collect();
        let index: BTreeMap<&String, usize> =
            files.iter().enumerate().map(|(i, f)| (*f, i)).collect();
        let next: Vec<Vec<usize>> = files
            .iter()
            .map(|f| {
                self.edges
                    .get(*f)
                    .map(|tos| tos.keys().filter_map(|t| index.get(t).copied()).collect())
                    .unwrap_or_default()
            })
            .collect();
        let mut components: Vec<Vec<String>> = strongly_connected(&next)
            .into_iter()
            .filter(|c| c.len() > 1)
            .map(|c| {
                let mut names: Vec<String> = c.iter().map(|&i| files[i].clone()).collect();
                names.sort();
                names
            })
            .collect();
        components.sort();
        components
    }

    /// Each cycle's files and the imports between them; empty when there is none.
    fn cycle_report(&self) -> String {
        let mut report = String::new();
        for component in self.cycles() {
            report.push_str(&format!("cycle of {} files:\n", component.len()));
            for from in &component {
                for (to, text) in self.edges.get(from).into_iter().flatten() {
                    if component.contains(to) {
                        report.push_str(&format!("  {from} -> {to}  ({text})\n"));
                    }
                }
            }
        }
        report
    }
}

/// The file a `mod name;` in `file` (within its inline modules `scope`) is read from.
fn child_file(
    file: &str,
    scope: &[String],
    name: &str,
    path_attr: &Option<String>,
    sources: &BTreeMap<String, String>,
) -> Option<String> {
    let (dir, stem) = match file.rsplit_once('/') {
        Some((dir, base)) => (dir.to_string(), base.trim_end_matches(".rs").to_string()),
        None => (String::new(), file.trim_end_matches(".rs").to_string()),
    };
    if let Some(p) = path_attr {
        let candidate = format!("{dir}/{p}");
        return sources.contains_key(&candidate).then_some(candidate);
    }
    let mut base = dir;
    if !matches!(stem.as_str(), "mod" | "lib" | "main") {
        base = format!("{base}/{stem}");
    }
    for s in scope {
        base = format!("{base}/{s}");
    }
    [format!("{base}/{name}.rs"), format!("{base}/{name}/mod.rs")]
        .into_iter()
        .find(|c| sources.contains_key(c))
}

/// Tarjan's algorithm: the strongly connected components of the graph `next` (each node's
/// successors).
fn strongly_connected(next: &[Vec<usize>]) -> Vec<Vec<usize>> {
    struct State<'a> {
        next: &'a [Vec<usize>],
        index: Vec<Option<usize>>,
        low: Vec<usize>,
        on_stack: Vec<bool>,
        stack: Vec<usize>,
        counter: usize,
        components: Vec<Vec<usize>>,
    }
    fn visit(s: &mut State, v: usize) {
        s.index[v] = Some(s.counter);
        s.low[v] = s.counter;
        s.counter += 1;
        s.stack.push(v);
        s.on_stack[v] = true;
        for k in 0..s.next[v].len() {
            let w = s.next[v][k];
            match s.index[w] {
                None => {
                    visit(s, w);
                    s.low[v] = s.low[v].min(s.low[w]);
                }
                Some(iw) if s.on_stack[w] => s.low[v] = s.low[v].min(iw),
                Some(_) => {}
            }
        }
        if Some(s.low[v]) == s.index[v] {
            let mut component = Vec::new();
            while let Some(w) = s.stack.pop() {
                s.on_stack[w] = false;
                component.push(w);
                if w == v {
                    break;
                }
            }
            s.components.push(component);
        }
    }
    let n = next.len();
    let mut s = State {
        next,
        index: vec![None; n],
        low: vec![0; n],
        on_stack: vec![false; n],
        stack: Vec::new(),
        counter: 0,
        components: Vec::new(),
    };
    for v in 0..n {
        if s.index[v].is_none() {
            visit(&mut s, v);
        }
    }
    s.components
}
