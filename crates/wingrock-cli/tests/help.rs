//! Snapshot tests of `wingrock --help` and every `wingrock <command> --help`: the help text is
//! part of the interface, so a change to it must be a reviewed change of the snapshot. Run with
//! `WINGROCK_BLESS=1` to rewrite the snapshots after an intended change.

use crate::support::run;
use std::path::PathBuf;

const COMMANDS: [&str; 11] = [
    "",
    "predict",
    "simulate",
    "derivatives",
    "sweep",
    "continue",
    "aero",
    "unsteady",
    "identify",
    "validate",
    "merge",
];

fn snapshot(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("tests/snapshots")
        .join(format!("help_{name}.txt"))
}

#[test]
fn help_texts_match_their_snapshots() {
    let bless = std::env::var_os("WINGROCK_BLESS").is_some();
    for cmd in COMMANDS {
        let args: Vec<&str> = if cmd.is_empty() {
            vec!["--help"]
        } else {
            vec![cmd, "--help"]
        };
        let o = run(&args);
        assert!(o.status.success(), "wingrock {cmd} --help failed");
        let text = String::from_utf8(o.stdout).expect("UTF-8 help");
        let name = if cmd.is_empty() { "wingrock" } else { cmd };
        let path = snapshot(name);
        if bless {
            std::fs::write(&path, &text).expect("write snapshot");
            continue;
        }
        let want = std::fs::read_to_string(&path).unwrap_or_else(|_| panic!("missing snapshot {}", path.display()));
        assert_eq!(
            text, want,
            "help of `wingrock {cmd}` changed; rerun with WINGROCK_BLESS=1 if intended"
        );
    }
}

/// Every command and every flag has a help line (no empty entries in the listing).
#[test]
fn every_command_and_flag_has_help() {
    for cmd in COMMANDS {
        let name = if cmd.is_empty() { "wingrock" } else { cmd };
        let text = std::fs::read_to_string(snapshot(name)).expect("snapshot");
        for line in text.lines() {
            let t = line.trim_start();
            if t.starts_with("--") || (t.starts_with('-') && t.len() > 1) {
                // "  --flag <X>  help": a flag line must carry text after the flag itself
                let parts: Vec<&str> = t.split("  ").filter(|p| !p.trim().is_empty()).collect();
                assert!(
                    parts.len() >= 2 || text.contains(&format!("{t}\n          ")),
                    "`wingrock {cmd}`: no help for {t}"
                );
            }
        }
    }
}
