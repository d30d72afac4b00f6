//! Sharded sweeps (docs/cluster.md): the shares of `sweep --shard K/N`, joined by `merge`,
//! give the single run's results.csv, results.json and plots byte for byte; the Slurm
//! job-array script's shard commands, run locally, do the same.

use crate::support::{fixture, run};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

fn tmp(tag: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("wingrock-cli-shard-{}-{tag}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

fn ok(args: &[&str]) {
    let o = run(args);
    assert!(
        o.status.success(),
        "wingrock {args:?}: {}",
        String::from_utf8_lossy(&o.stderr)
    );
}

/// Every file of a directory: name -> bytes.
fn files(dir: &Path) -> BTreeMap<String, Vec<u8>> {
    std::fs::read_dir(dir)
        .unwrap()
        .map(|e| {
            let p = e.unwrap().path();
            (
                p.file_name().unwrap().to_string_lossy().into_owned(),
                std::fs::read(&p).unwrap(),
            )
        })
        .collect()
}

fn assert_same_outputs(single: &Path, merged: &Path) {
    let (a, b) = (files(single), files(merged));
    assert_eq!(a.keys().collect::<Vec<_>>(), b.keys().collect::<Vec<_>>());
    assert!(a.contains_key("results.csv") && a.contains_key("results.json"));
    assert!(a.keys().any(|k| k.ends_with(".svg")));
    for (name, bytes) in &a {
        assert!(bytes == &b[name], "{name} differs between the single run and the merge");
    }
}

#[test]
fn merged_shards_equal_the_single_run_bit_for_bit() {
    // the table sweep with its cycle details (loops): points, onsets and details all in play
    let case = fixture("delta80_table_sweep.toml");
    let case = case.to_str().unwrap();
    let single = tmp("single");
    ok(&["sweep", case, "--out", single.to_str().unwrap()]);
    // 3 shards of 26 points and 1 onset search, each into its own directory (one per machine);
    // and 40 shards, more than the tasks, so that some shares are empty
    for n in [3usize, 40] {
        let dirs: Vec<PathBuf> = (1..=n).map(|k| tmp(&format!("n{n}-k{k}"))).collect();
        for (k, d) in dirs.iter().enumerate() {
            ok(&[
                "sweep",
                case,
                "--shard",
                &format!("{}/{n}", k + 1),
                "--out",
                d.to_str().unwrap(),
            ]);
        }
        let merged = tmp(&format!("merged-{n}"));
        let mut args = vec!["merge"];
        args.extend(dirs.iter().map(|d| d.to_str().unwrap()));
        args.extend(["--out", merged.to_str().unwrap()]);
        ok(&args);
        assert_same_outputs(&single, &merged);
    }
}

#[test]
fn a_missing_or_repeated_shard_is_an_error() {
    let case = fixture("delta80_table_sweep.toml");
    let case = case.to_str().unwrap();
    let d = tmp("missing");
    ok(&["sweep", case, "--shard", "1/2", "--out", d.to_str().unwrap()]);
    let o = run(&["merge", d.to_str().unwrap()]);
    assert!(!o.status.success());
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("shard 2/2 is missing"), "{err}");
    let o = run(&["merge", d.to_str().unwrap(), d.to_str().unwrap()]);
    assert!(String::from_utf8_lossy(&o.stderr).contains("given twice"));
    for bad in ["0/2", "3/2", "1/0", "x"] {
        let o = run(&["sweep", case, "--shard", bad, "--out", d.to_str().unwrap()]);
        assert!(!o.status.success(), "{bad}");
        assert!(String::from_utf8_lossy(&o.stderr).contains("--shard"), "{bad}");
    }
}

#[test]
fn the_slurm_script_runs_its_shards_locally() {
    // scripts/slurm_sweep.sh is what `sbatch --array=1-N` runs on each node; here its N tasks
    // run one after the other with the variables Slurm would set, then the merge step
    let script = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scripts/slurm_sweep.sh");
    let case = fixture("delta80_table_sweep.toml");
    let out = tmp("slurm");
    let n = 4;
    for k in 1..=n {
        let o = std::process::Command::new("bash")
            .arg(&script)
            .arg(&case)
            .arg(&out)
            .env("WINGROCK", env!("CARGO_BIN_EXE_wingrock"))
            .env("SLURM_ARRAY_TASK_ID", k.to_string())
            .env("SLURM_ARRAY_TASK_COUNT", n.to_string())
            .env("SLURM_ARRAY_TASK_MIN", "1")
            .output()
            .unwrap();
        assert!(o.status.success(), "task {k}: {}", String::from_utf8_lossy(&o.stderr));
    }
    let o = std::process::Command::new("bash")
        .arg(&script)
        .arg(&case)
        .arg(&out)
        .arg("merge")
        .env("WINGROCK", env!("CARGO_BIN_EXE_wingrock"))
        .output()
        .unwrap();
    assert!(o.status.success(), "merge: {}", String::from_utf8_lossy(&o.stderr));
    let single = tmp("slurm-single");
    ok(&["sweep", case.to_str().unwrap(), "--out", single.to_str().unwrap()]);
    assert_same_outputs(&single, &out.join("merged"));
}
