//! Running the binary and reading its JSON.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// Path of a file in the workspace's `fixtures/`.
pub fn fixture(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../fixtures").join(name)
}

/// Run `wingrock` with `args`.
pub fn run(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_wingrock"))
        .args(args)
        .output()
        .expect("the wingrock binary runs")
}

/// Run and parse stdout as JSON, asserting success.
pub fn run_json(args: &[&str]) -> serde_json::Value {
    let out = run(args);
    assert!(
        out.status.success(),
        "wingrock {args:?} failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).expect("stdout is JSON")
}

/// Write `text` to a fresh temporary case file and return its path.
pub fn temp_case(tag: &str, text: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("wingrock-cli-tests-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let path = dir.join(format!("{tag}.toml"));
    // Tests run in parallel and some share a tag: write beside and rename, so that a reader
    // sees the old file or the new one, never a truncated one (a rename is atomic on one
    // file system).
    static NEXT: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);
    let k = NEXT.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    let partial = dir.join(format!("{tag}.toml.{k}.partial"));
    std::fs::write(&partial, text).expect("write temp case");
    std::fs::rename(&partial, &path).expect("rename temp case");
    path
}

/// A number field of a JSON object.
pub fn num(v: &serde_json::Value, key: &str) -> f64 {
    v[key]
        .as_f64()
        .unwrap_or_else(|| panic!("field {key} is a number in {v}"))
}

/// The contract case of the README, as text, for tests that edit one line of it.
pub const CONTRACT_CASE: &str = include_str!("../../../fixtures/delta80_derivatives.toml");
