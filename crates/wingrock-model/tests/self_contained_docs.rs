//! The docs a user receives point only inside the repository: every crate carries the KaTeX
//! header its docs.rs build includes, and no source or doc cites the design notes that live
//! outside the repository.

use std::path::{Path, PathBuf};

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn crates() -> Vec<PathBuf> {
    let mut v: Vec<_> = std::fs::read_dir(root().join("crates"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.join("Cargo.toml").is_file())
        .collect();
    v.sort();
    v
}

/// Every `.rs`, `.md` and `.toml` file under `dir`, skipping build output.
fn text_files(dir: &Path, out: &mut Vec<PathBuf>) {
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.is_dir() {
            if path.file_name().is_some_and(|n| n != "target") {
                text_files(&path, out);
            }
        } else if path.extension().is_some_and(|x| x == "rs" || x == "md" || x == "toml") {
            out.push(path);
        }
    }
}

#[test]
fn each_crate_with_docs_rs_metadata_carries_its_katex_header() {
    // docs.rs builds one package from its own directory, so a header path outside the package
    // would not exist there; the copies must match the workspace one used by `cargo doc`.
    let reference = std::fs::read_to_string(root().join("docs/katex-header.html")).unwrap();
    for krate in crates() {
        let manifest = std::fs::read_to_string(krate.join("Cargo.toml")).unwrap();
        let Some(line) = manifest.lines().find(|l| l.starts_with("rustdoc-args")) else {
            continue;
        };
        assert!(
            line.contains(r#""--html-in-header", "katex-header.html""#),
            "{}: rustdoc-args must include the package's own katex-header.html, found {line}",
            krate.display()
        );
        let header = std::fs::read_to_string(krate.join("katex-header.html"))
            .unwrap_or_else(|e| panic!("{}/katex-header.html: {e}", krate.display()));
        assert_eq!(
            header,
            reference,
            "{}/katex-header.html differs from docs/katex-header.html",
            krate.display()
        );
    }
}

#[test]
fn no_citation_points_outside_the_repository() {
    let mut files = Vec::new();
    for dir in ["crates", "docs", "benches", "fixtures"] {
        text_files(&root().join(dir), &mut files);
    }
    files.push(root().join("README.md"));
    // Built from pieces so that this file does not match itself.
    let forbidden = [
        ["spec", " §"].concat(),
        ["../", "shared"].concat(),
        ["FLAG", " "].concat(),
        ["/work", "/"].concat(),
        ["/home", "/"].concat(),
    ];
    for file in files {
        let text = std::fs::read_to_string(&file).unwrap();
        for (n, line) in text.lines().enumerate() {
            for f in &forbidden {
                assert!(
                    !line.contains(f.as_str()),
                    "{}:{}: `{f}` in {line:?}",
                    file.display(),
                    n + 1
                );
            }
        }
    }
}
