//! The layering of docs/ARCHITECTURE.md, enforced on the workspace manifests.
//!
//! `cargo metadata --no-deps` lists every workspace crate with the dependencies it declares; it
//! reads only the manifests (no resolution, no network), so the test takes well under a second.
//! Rules on a crate's *normal* dependencies are checked on its transitive closure inside the
//! workspace; third-party crates are not followed, because that needs the full resolve (every
//! package's manifest on disk). None of the third-party crates the lower layers declare
//! (serde, thiserror, nalgebra, rayon) depends on faer, so the closure inside the workspace is
//! where faer could leak in.

use serde_json::Value;
use std::collections::{BTreeMap, BTreeSet};
use std::process::Command;

/// One workspace crate: its dependencies by kind (`normal`, `dev`, `build`).
type Graph = BTreeMap<String, BTreeMap<&'static str, BTreeSet<String>>>;

fn workspace() -> Graph {
    let manifest = concat!(env!("CARGO_MANIFEST_DIR"), "/../../Cargo.toml");
    let out = Command::new(env!("CARGO"))
        .args([
            "metadata",
            "--format-version",
            "1",
            "--no-deps",
            "--manifest-path",
            manifest,
        ])
        .output()
        .expect("cargo metadata runs");
    assert!(
        out.status.success(),
        "cargo metadata failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let meta: Value = serde_json::from_slice(&out.stdout).expect("cargo metadata prints JSON");
    let mut graph = Graph::new();
    for package in meta["packages"].as_array().expect("a package list") {
        let deps = graph.entry(package["name"].as_str().unwrap().to_string()).or_default();
        for d in package["dependencies"].as_array().unwrap() {
            let kind = match d["kind"].as_str() {
                None => "normal",
                Some("dev") => "dev",
                Some("build") => "build",
                Some(other) => panic!("unknown dependency kind {other}"),
            };
            deps.entry(kind)
                .or_default()
                .insert(d["name"].as_str().unwrap().to_string());
        }
    }
    graph
}

fn direct<'g>(g: &'g Graph, krate: &str, kind: &str) -> impl Iterator<Item = &'g String> {
    g.get(krate)
        .unwrap_or_else(|| panic!("{krate} is not a workspace crate"))
        .get(kind)
        .into_iter()
        .flatten()
}

/// Every crate `krate` links in a normal build: its normal and build dependencies, followed
/// through the workspace.
fn closure(g: &Graph, krate: &str) -> BTreeSet<String> {
    let mut seen = BTreeSet::new();
    let mut todo = vec![krate.to_string()];
    while let Some(c) = todo.pop() {
        if !g.contains_key(&c) {
            continue; // third-party: not followed (module docs)
        }
        for d in direct(g, &c, "normal").chain(direct(g, &c, "build")) {
            if seen.insert(d.clone()) {
                todo.push(d.clone());
            }
        }
    }
    seen
}

fn wingrock(deps: &BTreeSet<String>) -> BTreeSet<&str> {
    deps.iter()
        .map(String::as_str)
        .filter(|d| d.starts_with("wingrock-"))
        .collect()
}

#[test]
fn the_graph_is_the_workspace() {
    let g = workspace();
    for krate in [
        "wingrock-model",
        "wingrock-dynamics",
        "wingrock-asymptotic",
        "wingrock-solver",
        "wingrock-aero",
        "wingrock-sweep",
        "wingrock-unsteady",
        "wingrock-case",
        "wingrock-validation",
        "wingrock-continuation",
        "wingrock-cli",
        "wingrock-py",
    ] {
        assert!(g.contains_key(krate), "{krate} missing from cargo metadata");
    }
}

/// The CLI is the top layer; its library has one user, the Python package, which is a second
/// front end on the same commands and nothing else: it depends on no wingrock crate but the
/// CLI (so every result it gives is the CLI's `--json`), and nothing depends on it.
#[test]
fn only_the_python_package_depends_on_the_cli() {
    let g = workspace();
    for (krate, kinds) in &g {
        for (kind, deps) in kinds {
            assert!(
                matches!(krate.as_str(), "wingrock-cli" | "wingrock-py") || !deps.contains("wingrock-cli"),
                "{krate} has a {kind} dependency on wingrock-cli: the CLI is the top layer"
            );
            assert!(
                !deps.contains("wingrock-py"),
                "{krate} has a {kind} dependency on wingrock-py: the Python package is a leaf"
            );
        }
    }
    let direct_deps: BTreeSet<String> = direct(&g, "wingrock-py", "normal")
        .chain(direct(&g, "wingrock-py", "build"))
        .cloned()
        .collect();
    assert_eq!(
        wingrock(&direct_deps),
        BTreeSet::from(["wingrock-cli"]),
        "wingrock-py declares {direct_deps:?}"
    );
}

#[test]
fn the_solver_links_neither_the_lattice_nor_faer() {
    let g = workspace();
    let linked = closure(&g, "wingrock-solver");
    for forbidden in ["wingrock-aero", "faer", "wingrock-sweep"] {
        assert!(
            !linked.contains(forbidden),
            "wingrock-solver links {forbidden}: {linked:?}"
        );
    }
    // The tests see aerodynamics through the user-data models of wingrock-model too, so that
    // `cargo test -p wingrock-solver` does not build faer either.
    for d in direct(&g, "wingrock-solver", "dev") {
        assert!(
            !closure(&g, d).contains("faer") && d != "faer" && d != "wingrock-aero",
            "solver dev-dependency {d} links faer"
        );
    }
}

#[test]
fn aero_builds_only_on_the_model_interface() {
    let g = workspace();
    let linked = closure(&g, "wingrock-aero");
    assert_eq!(
        wingrock(&linked),
        BTreeSet::from(["wingrock-model"]),
        "wingrock-aero links {linked:?}"
    );
}

#[test]
fn dynamics_and_the_model_interface_are_leaves() {
    let g = workspace();
    for krate in ["wingrock-dynamics", "wingrock-model"] {
        let linked = closure(&g, krate);
        assert!(wingrock(&linked).is_empty(), "{krate} links {linked:?}");
    }
    let model = closure(&g, "wingrock-model");
    for heavy in ["faer", "nalgebra", "rayon"] {
        assert!(!model.contains(heavy), "the interface crate links {heavy}");
    }
}

/// The unsteady lattice builds on the planforms, panels and kernels of the aero crate only; the
/// coupled loop lives in it, so nothing of the solver, sweep or CLI may come in.
#[test]
fn unsteady_builds_only_on_aero() {
    let g = workspace();
    let linked = closure(&g, "wingrock-unsteady");
    assert_eq!(
        wingrock(&linked),
        BTreeSet::from(["wingrock-aero", "wingrock-model"]),
        "wingrock-unsteady links {linked:?}"
    );
}

/// The case schema is the top library layer: it builds the input types of every library crate
/// (so it may depend on all of them), but only the CLI and the validation harness depend on it,
/// and it brings in nothing of IO or rendering (JSON, CSV, plots, terminals, argument parsing):
/// it parses text into structs, and the CLI reads the files.
#[test]
fn the_case_schema_sits_below_the_cli_and_does_no_io() {
    let g = workspace();
    for (krate, kinds) in &g {
        for (kind, deps) in kinds {
            assert!(
                matches!(krate.as_str(), "wingrock-cli" | "wingrock-validation") || !deps.contains("wingrock-case"),
                "{krate} has a {kind} dependency on wingrock-case: only the CLI and the validation harness read case files"
            );
            assert!(
                krate == "wingrock-cli" || !deps.contains("wingrock-validation"),
                "{krate} has a {kind} dependency on wingrock-validation: only the CLI runs it"
            );
        }
    }
    let harness = closure(&g, "wingrock-validation");
    for forbidden in ["wingrock-cli", "serde_json", "csv", "plotters", "indicatif", "clap"] {
        assert!(!harness.contains(forbidden), "wingrock-validation links {forbidden}");
    }
    let linked = closure(&g, "wingrock-case");
    for forbidden in ["wingrock-cli", "serde_json", "csv", "plotters", "indicatif", "clap"] {
        assert!(!linked.contains(forbidden), "wingrock-case links {forbidden}");
    }
    // No file IO in its sources: it parses `&str`.
    let src = concat!(env!("CARGO_MANIFEST_DIR"), "/../wingrock-case/src");
    for entry in std::fs::read_dir(src).unwrap() {
        let path = entry.unwrap().path();
        let text = std::fs::read_to_string(&path).unwrap();
        for line in text.lines().filter(|l| !l.trim_start().starts_with("//")) {
            for io in ["std::fs", "File::", "std::io", "read_to_string"] {
                assert!(!line.contains(io), "{}: file IO ({io}): {line}", path.display());
            }
        }
    }
}

#[test]
fn asymptotic_builds_only_on_dynamics() {
    let g = workspace();
    let linked = closure(&g, "wingrock-asymptotic");
    assert_eq!(
        wingrock(&linked),
        BTreeSet::from(["wingrock-dynamics"]),
        "wingrock-asymptotic links {linked:?}"
    );
}

/// Continuation follows the shooting problem of dynamics and draws the first-order branches of
/// asymptotic and the solver beside it; it needs no lattice, no faer and nothing above the
/// solver, so that the CLI glue can be re-pointed without touching it.
#[test]
fn continuation_builds_only_on_the_solver_stack() {
    let g = workspace();
    let linked = closure(&g, "wingrock-continuation");
    assert_eq!(
        wingrock(&linked),
        BTreeSet::from([
            "wingrock-asymptotic",
            "wingrock-dynamics",
            "wingrock-model",
            "wingrock-solver"
        ]),
        "wingrock-continuation links {linked:?}"
    );
    assert!(!linked.contains("faer"), "wingrock-continuation links faer");
}

/// The top-level modules of every library crate form no import cycle (a cycle means two
/// modules are really one, or a shared type belongs in a leaf module of its own).
///
/// An edge is any `crate::m` path outside a comment in module file `m.rs`, including grouped
/// `use crate::{a, b}` imports; `lib.rs` and `main.rs` (the crate roots) are not nodes.
#[test]
fn no_module_imports_itself_back() {
    let crates = concat!(env!("CARGO_MANIFEST_DIR"), "/..");
    for entry in std::fs::read_dir(crates).unwrap() {
        let src = entry.unwrap().path().join("src");
        if !src.is_dir() {
            continue;
        }
        let files: BTreeMap<String, String> = std::fs::read_dir(&src)
            .unwrap()
            .filter_map(|f| {
                let path = f.unwrap().path();
                let name = path.file_stem()?.to_str()?.to_string();
                let is_module = path.extension()? == "rs" && name != "lib" && name != "main";
                is_module.then(|| (name, std::fs::read_to_string(&path).unwrap()))
            })
            .collect();
        let edges: BTreeMap<&str, BTreeSet<&str>> = files
            .iter()
            .map(|(m, text)| (m.as_str(), crate_refs(text).into_iter().filter(move |r| r != m)))
            .map(|(m, refs)| {
                let known = refs.filter_map(|r| files.get_key_value(&r).map(|(k, _)| k.as_str()));
                (m, known.collect())
            })
            .collect();
        for start in edges.keys() {
            // Depth-first from each module: reaching it again is a cycle.
            let mut stack = vec![(*start, vec![*start])];
            let mut seen = BTreeSet::new();
            while let Some((m, path)) = stack.pop() {
                for &next in &edges[m] {
                    assert!(
                        next != *start,
                        "module cycle in {}: {}",
                        src.display(),
                        [path.clone(), vec![next]].concat().join(" -> ")
                    );
                    if seen.insert(next) {
                        stack.push((next, [path.clone(), vec![next]].concat()));
                    }
                }
            }
        }
    }
}

/// The module names after `crate::` in the code (not the comments) of one file.
fn crate_refs(text: &str) -> BTreeSet<String> {
    let mut refs = BTreeSet::new();
    for line in text.lines().filter(|l| !l.trim_start().starts_with("//")) {
        for (i, _) in line.match_indices("crate::") {
            let rest = &line[i + "crate::".len()..];
            let group = rest.strip_prefix('{').map(|g| g.split('}').next().unwrap_or(g));
            for item in group.map_or_else(|| vec![rest], |g| g.split(',').collect()) {
                let name: String = item
                    .trim()
                    .chars()
                    .take_while(|c| c.is_alphanumeric() || *c == '_')
                    .collect();
                if !name.is_empty() {
                    refs.insert(name);
                }
            }
        }
    }
    refs
}
