//! No import circles between the files of `src/`, of `xtask/src/`, of the exporter's crates
//! (`fmi-export/src/`, `fmi-export/build/src/`) and of the FMU crates (`fmus/*/src/`): the
//! module graph of each crate, where
//! file A depends on file B when A's code (outside its `#[cfg(test)] mod tests`, comments
//! removed) names B by a `crate::` or `super::` path, has no cycle. The crate roots (`lib.rs`,
//! `main.rs`) and a directory's `mod.rs` declare their children, so edges into a root are not
//! counted.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

/// Module path (`fmi::core::model`) of every `.rs` file below `root`, with its source.
fn modules(root: &Path) -> BTreeMap<String, String> {
    let mut out = BTreeMap::new();
    let mut dirs = vec![root.to_path_buf()];
    while let Some(dir) = dirs.pop() {
        for entry in std::fs::read_dir(&dir).unwrap() {
            let path = entry.unwrap().path();
            if path.is_dir() {
                dirs.push(path);
            } else if path.extension().is_some_and(|e| e == "rs") {
                let rel = path.strip_prefix(root).unwrap().with_extension("");
                let mut parts: Vec<String> = rel
                    .components()
                    .map(|c| c.as_os_str().to_string_lossy().into_owned())
                    .collect();
                if matches!(
                    parts.last().map(String::as_str),
                    Some("mod" | "lib" | "main")
                ) {
                    parts.pop();
                }
                let source = std::fs::read_to_string(&path).unwrap();
                out.insert(parts.join("::"), code_without_tests(&source));
            }
        }
    }
    out
}

/// The source without its test module and without `//` comments (doc links are not imports).
fn code_without_tests(source: &str) -> String {
    let code = source
        .find("#[cfg(test)]\nmod tests")
        .map_or(source, |i| &source[..i]);
    code.lines()
        .map(|l| l.find("//").map_or(l, |i| &l[..i]))
        .collect::<Vec<_>>()
        .join("\n")
}

/// The module paths `code` names after `prefix` (`crate::` or `super::`), one per occurrence,
/// including each name of a `{a, b::c}` group.
fn paths_after(code: &str, prefix: &str) -> Vec<Vec<String>> {
    let ident = |c: char| c.is_ascii_alphanumeric() || c == '_';
    let mut out = Vec::new();
    for (i, _) in code.match_indices(prefix) {
        if code[..i]
            .chars()
            .next_back()
            .is_some_and(|c| ident(c) || c == ':')
        {
            continue;
        }
        let rest = &code[i + prefix.len()..];
        let head_text: String = rest.chars().take_while(|&c| ident(c) || c == ':').collect();
        let head: Vec<String> = head_text
            .split("::")
            .filter(|s| !s.is_empty())
            .map(str::to_string)
            .collect();
        let after = &rest[head_text.len()..];
        match after.strip_prefix('{') {
            Some(group) if head_text.is_empty() || head_text.ends_with("::") => {
                let group = &group[..group.find('}').unwrap_or(group.len())];
                for name in group.split(',') {
                    let mut path = head.clone();
                    path.extend(name.trim().split("::").map(|s| s.trim().to_string()));
                    out.push(path);
                }
            }
            _ => out.push(head),
        }
    }
    out
}

/// The cycles (strongly connected components of more than one file) of the crate at `root`.
fn cycles(root: &Path) -> Vec<BTreeSet<String>> {
    let modules = modules(root);
    let resolve = |path: &[String]| -> Option<String> {
        (1..=path.len())
            .rev()
            .map(|k| path[..k].join("::"))
            .find(|m| modules.contains_key(m))
    };
    let mut edges: BTreeMap<&str, BTreeSet<String>> = BTreeMap::new();
    for (name, code) in &modules {
        let parent: Vec<String> = name.split("::").map(str::to_string).collect();
        let parent = &parent[..parent.len().saturating_sub(1)];
        let mut targets = BTreeSet::new();
        for path in paths_after(code, "crate::") {
            targets.extend(resolve(&path));
        }
        for path in paths_after(code, "super::") {
            // `super::super::x`: one level up per leading `super`.
            let ups = path.iter().take_while(|p| *p == "super").count();
            let base = &parent[..parent.len().saturating_sub(ups)];
            let full: Vec<String> = base.iter().cloned().chain(path[ups..].to_vec()).collect();
            targets.extend(resolve(&full));
        }
        targets.retain(|t| !t.is_empty() && t != name);
        edges.insert(name, targets);
    }
    // Files that reach each other are one component; a component of two or more is a cycle.
    let reach = |from: &str| -> BTreeSet<String> {
        let mut seen = BTreeSet::new();
        let mut todo = vec![from.to_string()];
        while let Some(m) = todo.pop() {
            for t in edges.get(m.as_str()).into_iter().flatten() {
                if seen.insert(t.clone()) {
                    todo.push(t.clone());
                }
            }
        }
        seen
    };
    let reached: BTreeMap<&str, BTreeSet<String>> = edges.keys().map(|&m| (m, reach(m))).collect();
    let mut out: Vec<BTreeSet<String>> = Vec::new();
    for (&m, r) in &reached {
        let component: BTreeSet<String> = r
            .iter()
            .filter(|o| reached.get(o.as_str()).is_some_and(|back| back.contains(m)))
            .cloned()
            .collect();
        if component.len() > 1 && !out.contains(&component) {
            out.push(component);
        }
    }
    out
}

fn repository() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

#[test]
fn no_import_circle_in_src_or_xtask() {
    for root in [
        "src",
        "xtask/src",
        "fmi-export/src",
        "fmi-export/build/src",
        "fmi-export/examples/mass-spring-damper/src",
        "fmus/autopilot/src",
        "fmus/turbulence/src",
    ] {
        let found = cycles(&repository().join(root));
        assert!(found.is_empty(), "import circles in {root}/: {found:?}");
    }
}

/// The check finds a circle where there is one (two files naming each other, as
/// `crate::` paths, a `super::` path and a `{..}` group), and none in a chain.
#[test]
fn the_check_finds_a_circle() {
    let dir = std::env::temp_dir().join(format!("import-circles-{}", std::process::id()));
    let write = |file: &str, text: &str| {
        let path = dir.join(file);
        std::fs::create_dir_all(path.parent().unwrap()).unwrap();
        std::fs::write(path, text).unwrap();
    };
    write("lib.rs", "pub mod a;\npub mod b;\npub mod c;\n");
    write("a/mod.rs", "pub mod x;\nuse crate::b::Thing;\n");
    write("a/x.rs", "use super::super::c::{self, Other};\n");
    write(
        "b.rs",
        "use crate::c::Other;\n// crate::a is only a comment\n",
    );
    write(
        "c.rs",
        "pub struct Other;\n#[cfg(test)]\nmod tests {\n    use crate::a::x;\n}\n",
    );
    assert_eq!(cycles(&dir), Vec::<BTreeSet<String>>::new(), "a chain");
    write("c.rs", "use crate::{a::x::Y, b};\n");
    let found = cycles(&dir);
    assert_eq!(found.len(), 1, "{found:?}");
    assert!(
        found[0].contains("a::x") && found[0].contains("c"),
        "{found:?}"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}
