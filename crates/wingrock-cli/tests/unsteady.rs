//! `wingrock unsteady`: the three motions through the binary, the JSON contract, and one-line
//! errors that name the key.

use crate::support::{fixture, run, run_json, temp_case};

/// A small, fast case: 2 x 2 panels per semispan and a short wake keep each run well under a
/// second in the test profile.
const SMALL: &str = r#"name = "small delta"
[geometry]
planform = "delta"
sweep_deg = 80.0
root_chord = 1.0
moment_ref_x = 0.6
[lattice]
n_span = 2
n_chord = 2
[mass]
Ixx = 2.7e-4
[flight]
speed = 50.0
density = 0.002377
alpha_deg = 20.0
[unsteady]
time_step = 0.25
wake_length = 1.0
duration = 2.0
"#;

#[test]
fn impulsive_json_has_the_contract_keys() {
    let path = temp_case("unsteady_small", SMALL);
    let v = run_json(&["unsteady", path.to_str().unwrap(), "--motion", "impulsive", "--json"]);
    assert_eq!(v["motion"], "impulsive");
    assert_eq!(v["status"], "completed");
    let n = v["time"].as_array().unwrap().len();
    // duration 2 at a step of 0.25: eight steps plus t = 0
    assert_eq!(n, 9);
    for key in ["phi_deg", "CL", "Cl"] {
        assert_eq!(v[key].as_array().unwrap().len(), n, "{key}");
    }
    assert!(v["CL"][n - 1].as_f64().unwrap() > 0.0);
    // the count of wake-node steps through the wing is part of the record, zero or not
    assert!(v["wake_crossings"].is_u64(), "{}", v["wake_crossings"]);
}

#[test]
fn forced_roll_runs_its_cycles() {
    let path = temp_case("unsteady_forced", SMALL);
    let v = run_json(&["unsteady", path.to_str().unwrap(), "--motion", "forced-roll", "--json"]);
    assert_eq!(v["status"], "completed");
    let phi: Vec<f64> = v["phi_deg"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect();
    // the default amplitude is 10 deg: the prescribed motion reaches it to within the sampling
    let max = phi.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    assert!((max - 10.0).abs() < 0.05, "max phi {max}");
}

#[test]
fn free_roll_reports_a_verdict_and_period_keys() {
    let text = format!("{SMALL}max_time = 60.0\n");
    let path = temp_case("unsteady_free", &text);
    let v = run_json(&["unsteady", path.to_str().unwrap(), "--motion", "free-roll", "--json"]);
    let status = v["status"].as_str().unwrap();
    assert!(
        ["limit_cycle", "decays", "diverges", "unsettled"].contains(&status),
        "{status}"
    );
    for key in ["amplitude_deg", "period", "period_s"] {
        assert!(v.get(key).is_some(), "{key}");
    }
}

#[test]
fn out_dir_gets_history_and_plots() {
    let path = temp_case("unsteady_out", SMALL);
    let dir = std::env::temp_dir().join(format!("wingrock_unsteady_out_{}", std::process::id()));
    let o = run(&["unsteady", path.to_str().unwrap(), "--out", dir.to_str().unwrap()]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    for f in [
        "history.csv",
        "result.json",
        "wake.json",
        "history.svg",
        "loop.svg",
        "wake_top.svg",
        "wake_rear.svg",
    ] {
        assert!(dir.join(f).exists(), "{f}");
    }
    let csv = std::fs::read_to_string(dir.join("history.csv")).unwrap();
    assert_eq!(csv.lines().count(), 10);
    let _ = std::fs::remove_dir_all(dir);
}

#[test]
fn bad_input_is_one_line_naming_the_key() {
    for (extra, key) in [
        ("time_step = 2.0\n", "time_step"),
        ("wake_length = -1.0\n", "wake_length"),
        ("motion = \"wobble\"\n", "motion"),
        ("unknown_key = 1\n", "unknown_key"),
        ("core_fraction = nan\n", "core_fraction"),
        ("wake_convection = \"half\"\n", "wake_convection"),
        ("wake_influence = \"f16\"\n", "wake_influence"),
        ("wake_penetration = \"forbidden\"\n", "wake_penetration"),
        ("sheet_core = 2.0\n", "sheet_core"),
        ("core_fraction = 20.0\n", "core_fraction"),
    ] {
        let text = format!("{SMALL}{extra}");
        let path = temp_case("unsteady_bad", &text);
        let o = run(&["unsteady", path.to_str().unwrap()]);
        assert!(!o.status.success());
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(err.trim().lines().count(), 1, "{err}");
        assert!(err.contains(key), "{err} should name {key}");
        assert!(o.stdout.is_empty());
    }
}

#[test]
fn the_fixtures_parse() {
    for f in ["delta80_unsteady.toml", "delta76_unsteady.toml"] {
        // a zero-length run is refused with the duration named, after the whole case parsed
        let o = run(&[
            "unsteady",
            fixture(f).to_str().unwrap(),
            "--motion",
            "impulsive",
            "--alpha-deg",
            "100",
        ]);
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(err.contains("alpha_deg"), "{f}: {err}");
    }
}

/// The fast sweep fixtures are their default twins with exactly two numerical settings changed
/// (their headers and docs/unsteady.md say so, and the timing comparison there rests on it):
/// every other key line is the same. Both parse: a spread out of range is then refused by name,
/// before any forced roll runs, and so is a start whose design would roll past 90 deg at the
/// given spread.
#[test]
fn the_fast_sweep_fixtures_differ_from_the_defaults_in_two_settings_only() {
    let keys = |f: &str| -> Vec<String> {
        std::fs::read_to_string(fixture(f))
            .unwrap()
            .lines()
            .map(|l| l.split('#').next().unwrap().trim().to_string())
            .filter(|l| !l.is_empty() && !l.starts_with("name ="))
            .collect()
    };
    for w in ["80", "76"] {
        let (d, f) = (
            keys(&format!("delta{w}_unsteady_sweep.toml")),
            keys(&format!("delta{w}_unsteady_sweep_fast.toml")),
        );
        let only_default: Vec<&String> = d.iter().filter(|l| !f.contains(l)).collect();
        let only_fast: Vec<&String> = f.iter().filter(|l| !d.contains(l)).collect();
        assert_eq!(only_default, ["wake_length = 3.0"], "delta{w}");
        assert_eq!(
            only_fast,
            ["wake_length = 1.5", "wake_influence = \"single\""],
            "delta{w}"
        );
        let fast = fixture(&format!("delta{w}_unsteady_sweep_fast.toml"));
        let fast = fast.to_str().unwrap();
        for (extra, names) in [
            (["--at-iterate=65", "--spread", "0.7"], "--spread = 0.7"),
            (["--at-iterate=89", "--spread", "0.05"], "1.05 times"),
        ] {
            let o = run(&[&["identify", fast, "--alpha-deg", "35"][..], &extra[..]].concat());
            assert!(!o.status.success());
            let err = String::from_utf8_lossy(&o.stderr);
            assert_eq!(err.trim().lines().count(), 1, "{err}");
            assert!(err.contains(names), "{err} should contain {names}");
            assert!(o.stdout.is_empty());
        }
    }
}

/// `wingrock identify` writes a derivative-table case that `sweep` runs (the paper's outer
/// iteration on the identified derivatives), and a rerun of the same case and design reads the
/// cache.
#[test]
fn identify_writes_a_table_case_that_predict_runs_and_reruns_from_the_cache() {
    let path = temp_case("identify_small", SMALL);
    let dir = path.with_extension("identified");
    let _ = std::fs::remove_dir_all(&dir);
    let args = [
        "identify",
        path.to_str().unwrap(),
        "--alpha-deg",
        "20",
        "--alpha-deg",
        "30",
        "--reduced-frequency",
        "0.1",
        "--out",
        dir.to_str().unwrap(),
        "--json",
    ];
    let first = run(&args);
    assert!(first.status.success(), "{}", String::from_utf8_lossy(&first.stderr));
    let rows: serde_json::Value = serde_json::from_slice(&first.stdout).unwrap();
    let rows = rows.as_array().unwrap();
    assert_eq!(rows.len(), 2);
    for (r, a) in rows.iter().zip([20.0, 30.0]) {
        assert_eq!(r["alpha_deg"].as_f64(), Some(a));
        for k in ["Cl_beta", "Cl_p0", "Cl_pbeta", "Cl_pp", "damping_residual"] {
            assert!(r[k].as_f64().is_some_and(f64::is_finite), "{k} in {r}");
        }
        // a restoring roll stiffness: the in-phase loop of a flat delta at alpha > 0
        assert!(r["Cl_beta"].as_f64().unwrap() < 0.0, "{r}");
        // the lag candidates: fitted with a positive time constant, or refused with the reason
        for split in ["lag_vortex", "lag_total"] {
            let l = &r[split];
            match l["fit"]["tau"].as_f64() {
                Some(tau) => assert!(tau > 0.0, "{r}"),
                None => assert!(l["note"].as_str().is_some_and(|n| n.contains("lag")), "{r}"),
            }
        }
    }
    let table = std::fs::read_to_string(dir.join("identified.toml")).unwrap();
    assert!(
        table.contains("[derivatives]") && table.contains("Cl_pp = ["),
        "{table}"
    );
    // the theory runs on it unchanged
    let p = run_json(&["sweep", dir.join("identified.toml").to_str().unwrap(), "--json"]);
    eprintln!("{p}");
    // the rerun reads the cache and answers the same, bit for bit
    let second = run(&args);
    assert!(second.status.success());
    assert!(
        String::from_utf8_lossy(&second.stderr).contains("read from the cache"),
        "{}",
        String::from_utf8_lossy(&second.stderr)
    );
    assert_eq!(first.stdout, second.stdout);
    // an entry written before the lag candidates (no `attached`) keeps its separated
    // cycles: only the attached twins run, and the answer is the same, bit for bit
    let cache_path = dir.join("identified.json");
    let mut cache: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&cache_path).unwrap()).unwrap();
    for e in cache["entries"].as_array_mut().unwrap() {
        let e = e.as_object_mut().unwrap();
        e.remove("attached");
        e.remove("attached_note");
    }
    std::fs::write(&cache_path, serde_json::to_string(&cache).unwrap()).unwrap();
    let third = run(&args);
    assert!(third.status.success());
    assert_eq!(first.stdout, third.stdout);
    let refilled = std::fs::read_to_string(&cache_path).unwrap();
    assert!(refilled.contains("\"attached\""), "{refilled}");
}

/// `identify --at-iterate`: the paper's outer iteration with the derivatives re-identified at
/// each iterate. Every row says why it stopped; a converged row's last iterate moved by less
/// than the 1 % tolerance and no other row carries a number; the rerun reads the iteration from
/// the cache (a doctored cache entry shows through), and without the flag no row has the key.
#[test]
fn identify_at_iterate_stops_with_a_reason_and_reruns_from_the_cache() {
    let path = temp_case("identify_iterate_small", SMALL);
    let dir = path.with_extension("identified");
    let _ = std::fs::remove_dir_all(&dir);
    let args = [
        "identify",
        path.to_str().unwrap(),
        "--alpha-deg",
        "20",
        "--alpha-deg",
        "30",
        "--reduced-frequency",
        "0.1",
        "--out",
        dir.to_str().unwrap(),
        "--json",
        // the small lattice's fixed design finds no cycle to start from: start at 20 deg
        "--at-iterate=20",
    ];
    let first = run(&args);
    assert!(first.status.success(), "{}", String::from_utf8_lossy(&first.stderr));
    let rows: serde_json::Value = serde_json::from_slice(&first.stdout).unwrap();
    let mut converged = 0;
    for r in rows.as_array().unwrap() {
        let it = &r["average_conditions"];
        let reason = it["end"]["reason"].as_str().unwrap_or_else(|| panic!("{r}"));
        let iterates = it["iterates"].as_array().unwrap();
        match reason {
            "converged" => {
                converged += 1;
                let a = it["amplitude_deg"].as_f64().unwrap();
                assert!(a > 0.0 && a < 90.0, "{it}");
                assert!(it["period_s"].as_f64().is_some_and(|p| p > 0.0), "{it}");
                let last = iterates.last().unwrap();
                let (a_i, a_next) = (
                    last["amplitude_deg"].as_f64().unwrap(),
                    last["next_amplitude_deg"].as_f64().unwrap(),
                );
                assert!(((a_next - a_i) / a_i).abs() < 0.01, "{it}");
                assert_eq!(a, a_next, "the cycle is the last iterate's Eq. 9 root");
            }
            "no_cycle"
            | "no_restoring_stiffness"
            | "amplitude_beyond_limit"
            | "max_iterations"
            | "error"
            | "not_run" => {
                assert!(it["amplitude_deg"].is_null() && it["period_s"].is_null(), "{it}");
                assert!(it["note"].as_str().is_some(), "{it}");
            }
            other => panic!("unknown end {other}: {it}"),
        }
        for i in iterates {
            assert!(i["Cl_p_eq"].as_f64().is_some_and(f64::is_finite), "{i}");
        }
    }
    eprintln!("{converged} converged: {rows}");
    // the rerun answers from the cache, bit for bit
    let second = run(&args);
    assert!(second.status.success());
    assert_eq!(first.stdout, second.stdout);
    // a doctored cached iteration shows through: nothing was recomputed
    let cache_path = dir.join("identified.json");
    let mut cache: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&cache_path).unwrap()).unwrap();
    let stored = cache["average_conditions"].as_array_mut().unwrap();
    assert_eq!(stored.len(), 2, "one cached iteration per angle");
    for e in stored.iter_mut() {
        e["result"]["iterates"][0]["amplitude"] = serde_json::json!(0.123);
    }
    std::fs::write(&cache_path, serde_json::to_string(&cache).unwrap()).unwrap();
    let third: serde_json::Value = serde_json::from_slice(&run(&args).stdout).unwrap();
    for r in third.as_array().unwrap() {
        let a0 = r["average_conditions"]["iterates"][0]["amplitude_deg"]
            .as_f64()
            .unwrap();
        assert!((a0 - 0.123f64.to_degrees()).abs() < 1e-9, "{r}");
    }
    // without the flag the rows keep their contract
    let plain: serde_json::Value = serde_json::from_slice(&run(&args[..args.len() - 1]).stdout).unwrap();
    for r in plain.as_array().unwrap() {
        assert!(r.get("average_conditions").is_none(), "{r}");
    }
}

/// `[sweep] average_conditions = true`: every point of an unsteady sweep carries the iteration's
/// object, with a number only when it converged, the text output has its table, and the key is
/// refused outside an unsteady sweep.
#[test]
fn unsteady_sweep_carries_the_average_conditions_iteration() {
    let text = SMALL.replace("alpha_deg = 20.0", "alpha_deg = [20.0, 30.0]")
        + "[model]\naero = \"unsteady\"\n[sweep]\naverage_conditions = true\n";
    let path = temp_case("unsteady_sweep_average_conditions", &text);
    let v = run_json(&["sweep", path.to_str().unwrap(), "--json"]);
    let points = v.as_array().unwrap();
    assert_eq!(points.len(), 2);
    for p in points {
        let it = &p["average_conditions"];
        let reason = it["end"]["reason"].as_str().unwrap_or_else(|| panic!("{p}"));
        if reason == "converged" {
            assert!(it["amplitude_deg"].as_f64().is_some_and(|a| a > 0.0 && a < 75.0), "{p}");
        } else {
            assert!(it["amplitude_deg"].is_null() && it["note"].is_string(), "{p}");
        }
        assert!(p.get("free_roll").is_none(), "no free roll was asked: {p}");
    }
    let out = run(&["sweep", path.to_str().unwrap()]);
    assert!(out.status.success());
    assert!(String::from_utf8_lossy(&out.stdout).contains("average-conditions iteration"));
    // outside an unsteady sweep the key is an error that names it
    let table = temp_case(
        "average_conditions_elsewhere",
        &(std::fs::read_to_string(fixture("delta80_table_sweep.toml")).unwrap()
            + "\n[sweep]\naverage_conditions = true\n"),
    );
    let bad = run(&["sweep", table.to_str().unwrap()]);
    assert!(!bad.status.success());
    let err = String::from_utf8_lossy(&bad.stderr);
    assert!(err.contains("sweep.average_conditions"), "{err}");
}

/// `[model] aero = "unsteady"` in a sweep: the identification, the theory through the ordinary
/// sweep (its JSON keys are those of any sweep), and with `[sweep] free_roll = true` a
/// `free_roll` object per α; a rerun reads the identification from the cache and answers the
/// same, bit for bit.
#[test]
fn unsteady_sweep_identifies_predicts_and_confirms_by_free_roll() {
    let text = SMALL.replace("alpha_deg = 20.0", "alpha_deg = [20.0, 30.0]")
        + "max_time = 40.0\n[model]\naero = \"unsteady\"\n[sweep]\nfree_roll = true\n";
    let path = temp_case("unsteady_sweep_small", &text);
    let dir = path.with_extension("out");
    let _ = std::fs::remove_dir_all(&dir);
    let args = [
        "sweep",
        path.to_str().unwrap(),
        "--out",
        dir.to_str().unwrap(),
        "--json",
    ];
    let first = run(&args);
    assert!(first.status.success(), "{}", String::from_utf8_lossy(&first.stderr));
    let v: serde_json::Value = serde_json::from_slice(&first.stdout).unwrap();
    let points = v.as_array().unwrap();
    assert_eq!(points.len(), 2);
    // the theory's keys are those of a derivative-table sweep of the identified table
    let table = run_json(&["sweep", dir.join("identified.toml").to_str().unwrap(), "--json"]);
    for (p, t) in points.iter().zip(table.as_array().unwrap()) {
        let mut keys: Vec<&String> = p.as_object().unwrap().keys().filter(|k| *k != "free_roll").collect();
        let mut tkeys: Vec<&String> = t.as_object().unwrap().keys().collect();
        keys.sort();
        tkeys.sort();
        assert_eq!(keys, tkeys);
        assert_eq!(p["status"], t["status"], "{p}");
        let f = &p["free_roll"];
        let status = f["status"].as_str().unwrap();
        assert!(
            ["limit_cycle", "decays", "diverges", "unsettled"].contains(&status),
            "{f}"
        );
        // a number only for a settled cycle, never for a run that grew or decayed
        assert_eq!(f["amplitude_deg"].is_number(), status == "limit_cycle", "{f}");
    }
    // results.json carries the same free_roll objects under its "points"
    let saved: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("results.json")).unwrap()).unwrap();
    for (s, p) in saved["points"].as_array().unwrap().iter().zip(points) {
        assert_eq!(s["free_roll"], p["free_roll"], "{s}");
    }
    for file in [
        "results.csv",
        "results.json",
        "identified.json",
        "free_roll.csv",
        "amplitude_theory_vs_free_roll.svg",
    ] {
        assert!(dir.join(file).exists(), "{file}");
    }
    let second = run(&args);
    assert!(second.status.success());
    let err = String::from_utf8_lossy(&second.stderr);
    // the identification and the free rolls both come back from the cache, bit for bit
    assert!(err.contains("2 of 2 angles read from the cache"), "{err}");
    assert!(err.contains("2 free rolls read from the cache"), "{err}");
    assert_eq!(first.stdout, second.stdout);
}

/// A sharded unsteady sweep: two shares (`--shard 1/2`, `2/2`) each identify and free-roll
/// their own angles into their own directory, and `wingrock merge` joins the caches and gives
/// the single run's `--json`, bit for bit, computing nothing (both stages come from the cache).
#[test]
fn a_sharded_unsteady_sweep_merges_to_the_single_run() {
    let text = SMALL.replace("alpha_deg = 20.0", "alpha_deg = [20.0, 25.0, 30.0]")
        + "max_time = 40.0\n[model]\naero = \"unsteady\"\n[sweep]\nfree_roll = true\n";
    let path = temp_case("unsteady_shard_small", &text);
    let single = path.with_extension("single");
    let dirs = [1, 2].map(|k| path.with_extension(format!("share{k}")));
    let merged = path.with_extension("merged");
    for d in dirs.iter().chain([&single, &merged]) {
        let _ = std::fs::remove_dir_all(d);
    }
    let one = run(&[
        "sweep",
        path.to_str().unwrap(),
        "--out",
        single.to_str().unwrap(),
        "--json",
    ]);
    assert!(one.status.success(), "{}", String::from_utf8_lossy(&one.stderr));
    for (k, d) in dirs.iter().enumerate() {
        let share = format!("{}/2", k + 1);
        let o = run(&[
            "sweep",
            path.to_str().unwrap(),
            "--shard",
            &share,
            "--out",
            d.to_str().unwrap(),
        ]);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        assert!(d.join(format!("shard-{}-of-2.unsteady.json", k + 1)).exists());
    }
    // the partition: every second angle from the first (1/2 holds 20 and 30, 2/2 holds 25)
    let first: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dirs[0].join("shard-1-of-2").join("identified.json")).unwrap())
            .unwrap();
    assert_eq!(first["entries"].as_array().unwrap().len(), 2);
    assert_eq!(first["free_roll"].as_array().unwrap().len(), 2);
    let m = run(&[
        "merge",
        dirs[0].to_str().unwrap(),
        dirs[1].to_str().unwrap(),
        "--out",
        merged.to_str().unwrap(),
        "--json",
    ]);
    assert!(m.status.success(), "{}", String::from_utf8_lossy(&m.stderr));
    let err = String::from_utf8_lossy(&m.stderr);
    assert!(err.contains("3 of 3 angles read from the cache"), "{err}");
    assert!(err.contains("3 free rolls read from the cache"), "{err}");
    assert_eq!(one.stdout, m.stdout);
    // an unsteady merge needs --out: the joined cache is written there
    let o = run(&["merge", dirs[0].to_str().unwrap(), dirs[1].to_str().unwrap()]);
    assert!(!o.status.success());
    assert!(String::from_utf8_lossy(&o.stderr).contains("--out"));
}

/// The unsteady sweep's keys are errors where they cannot be honoured.
#[test]
fn unsteady_sweep_keys_are_checked() {
    for (extra, key) in [
        ("[model]\naero = \"unsteady\"\nreading = \"paper\"\n", "model.reading"),
        ("[model]\naero = \"unsteady\"\ndof = 3\n", "model.dof"),
        (
            "[model]\naero = \"unsteady\"\n[sweep]\nspeeds = [40.0]\n",
            "sweep.speeds",
        ),
        ("[sweep]\nfree_roll = true\n", "sweep.free_roll"),
    ] {
        // units given, so that the steady sweep's own first check passes and the key is reached
        let path = temp_case("unsteady_sweep_bad", &format!("units = \"US\"\n{SMALL}{extra}"));
        let out = run(&["sweep", path.to_str().unwrap()]);
        assert!(!out.status.success(), "{extra}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains(key), "{extra}: {err}");
        assert_eq!(err.trim().lines().count(), 1, "{err}");
    }
}

/// One α whose identification fails (here a node-speed limit of 1.5 V, which the wake near the
/// edges passes at α = 60° but not at 5°) is an error point with its reason: the other α is
/// still identified, predicted, cached and printed, and the exit status is 0.
#[test]
fn unsteady_sweep_keeps_the_angles_that_did_not_fail() {
    let text = SMALL.replace("alpha_deg = 20.0", "alpha_deg = [5.0, 60.0]")
        + "max_node_speed = 1.5\n[model]\naero = \"unsteady\"\n";
    let path = temp_case("unsteady_sweep_one_fails", &text);
    let dir = path.with_extension("out");
    let _ = std::fs::remove_dir_all(&dir);
    let out = run(&[
        "sweep",
        path.to_str().unwrap(),
        "--out",
        dir.to_str().unwrap(),
        "--json",
    ]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let points = v.as_array().unwrap();
    assert_eq!(points.len(), 2, "{v}");
    assert_eq!(points[0]["alpha_deg"].as_f64(), Some(5.0));
    assert_ne!(points[0]["status"], "error", "{v}");
    assert_eq!(points[1]["alpha_deg"].as_f64(), Some(60.0));
    assert_eq!(points[1]["status"], "error");
    assert!(points[1]["reason"].as_str().unwrap().contains("wake blow-up"), "{v}");
    // the good angle is in the cache
    let cache = std::fs::read_to_string(dir.join("identified.json")).unwrap();
    assert_eq!(cache.matches("\"key\"").count(), 1, "{cache}");
}

/// A sheet core of a whole 8 × 8 panel presses the separated sheet into the wing (docs/unsteady.md,
/// "Wake nodes through the wing"): the summary names the reflected steps, and their number is the
/// JSON record's `wake_crossings`.
#[test]
fn reflected_wake_steps_are_reported_in_the_summary_and_the_json() {
    let text = std::fs::read_to_string(fixture("delta80_unsteady.toml"))
        .unwrap()
        .replace(
            "[unsteady]\n",
            "[unsteady]\nsheet_core = 0.0371\nwake_penetration = \"reflected\"\nbeta_deg = 5.0\n",
        );
    let path = temp_case("unsteady_reflected", &text);
    let args = [
        "unsteady",
        path.to_str().unwrap(),
        "--motion",
        "impulsive",
        "--alpha-deg",
        "20",
    ];
    let o = run(&args);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let text = String::from_utf8_lossy(&o.stdout);
    let line = text
        .lines()
        .find(|l| l.starts_with("wake-node steps that would have passed through the wing and were reflected: "))
        .unwrap_or_else(|| panic!("no reflection line in\n{text}"));
    let n: u64 = line.rsplit(' ').next().unwrap().parse().unwrap();
    assert!(n > 0);
    let v = run_json(&[&args[..], &["--json"]].concat());
    assert_eq!(v["wake_crossings"].as_u64(), Some(n));
}
