//! Issue 13 through the binary: the reproducers of each class, plus one more case of each.
//!
//! Time bounds: a run that is bounded takes milliseconds to a few seconds here (the step
//! budget is ~3 s of work at worst in a release build, a few times that unoptimised); the
//! bounds below are generous multiples of that and far below "never returns" (the reproducers
//! ran for minutes or forever).

use crate::support::{CONTRACT_CASE, fixture, run, run_json, temp_case};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

const FLYING_WING: &str = include_str!("../../../fixtures/flying_wing_3dof.toml");

fn edit(base: &str, from: &str, to: &str) -> String {
    assert!(base.contains(from), "fixture contains {from:?}");
    base.replacen(from, to, 1)
}

/// A failure with one line on stderr containing every `expect`, nothing on stdout, no panic.
#[track_caller]
fn one_line_failure(out: &std::process::Output, expect: &[&str]) -> String {
    let stderr = String::from_utf8_lossy(&out.stderr).into_owned();
    assert!(!out.status.success(), "expected failure: {stderr}");
    assert!(!stderr.contains("panicked"), "{stderr}");
    assert_eq!(stderr.trim_end().lines().count(), 1, "{stderr:?}");
    for e in expect {
        assert!(stderr.contains(e), "{stderr:?} lacks {e:?}");
    }
    assert!(
        out.stdout.is_empty(),
        "stdout: {}",
        String::from_utf8_lossy(&out.stdout)
    );
    stderr
}

#[track_caller]
fn timed(args: &[&str], bound: Duration) -> std::process::Output {
    let t = Instant::now();
    let out = run(args);
    assert!(t.elapsed() < bound, "{args:?} took {:?}", t.elapsed());
    out
}

// ---- work without a bound -------------------------------------------------------------------

/// Issue 13: `Cn_beta = 1e308` never returned from 3-DOF `predict`. The overflow is caught when
/// the case is read, naming the key, by every command; `Cl_beta = -1e307` is a second case.
#[test]
fn overflowing_lateral_derivatives_fail_fast_naming_the_key() {
    for (from, to, key) in [
        ("Cn_beta = 0.1", "Cn_beta = 1e308", "Cn_beta"),
        ("Cl_beta = -0.12", "Cl_beta = -1e307", "Cl_beta"),
    ] {
        let path = temp_case(&format!("overflow-{key}"), &edit(FLYING_WING, from, to));
        for cmd in ["predict", "simulate", "sweep"] {
            let out = timed(&[cmd, path.to_str().unwrap()], Duration::from_secs(10));
            let line = one_line_failure(&out, &[key]);
            assert!(!line.contains("NaN"), "{line}");
        }
    }
}

/// Issue 13: `Cl_p0 = -1e5` ran `simulate` for minutes. It is stiff and says so; the second
/// case is the 3-DOF fixture with the same stiff roll damping.
#[test]
fn stiff_simulations_end_and_say_so() {
    let one = temp_case("stiff-1dof", &edit(CONTRACT_CASE, "Cl_p0 = 0.05", "Cl_p0 = -1e5"));
    let three = temp_case("stiff-3dof", &edit(FLYING_WING, "Cl_p0 = 0.02", "Cl_p0 = -1e4"));
    for path in [one, three] {
        let t = Instant::now();
        let v = run_json(&["simulate", path.to_str().unwrap(), "--json"]);
        assert!(t.elapsed() < Duration::from_secs(60), "{:?}", t.elapsed());
        let r = &v[0];
        assert_ne!(r["status"], "limit_cycle", "{r}");
        assert_eq!(r["settled"], false, "{r}");
        let stop = r["stop"].as_str().unwrap();
        assert!(stop == "stiff" || stop == "step_budget", "{r}");
        assert!(
            r["note"]
                .as_str()
                .unwrap()
                .contains(if stop == "stiff" { "stiff" } else { "budget" })
        );
    }
}

#[test]
fn the_step_budget_is_user_settable() {
    let path = fixture("delta80_derivatives.toml");
    let v = run_json(&["simulate", path.to_str().unwrap(), "--max-steps", "2000", "--json"]);
    assert_eq!(v[0]["stop"], "step_budget");
    assert!(v[0]["steps"].as_u64().unwrap() <= 2000);
    assert_ne!(v[0]["status"], "limit_cycle");
    // Budgets that stop the run inside its first swing (the fixture's period is ~1.07 s and
    // DOPRI5 takes ~200 steps per period, so 1, 10 and 100 steps stay below one cycle): no
    // evidence of decay or divergence exists, so the verdict is unresolved and no amplitude or
    // period is reported.
    for n in ["1", "10", "100"] {
        let v = run_json(&["simulate", path.to_str().unwrap(), "--max-steps", n, "--json"]);
        assert_eq!(v[0]["cycles"], 0, "{n}: {}", v[0]);
        assert_eq!(v[0]["status"], "unresolved", "{n}: {}", v[0]);
        assert!(
            v[0]["amplitude_deg"].is_null() && v[0]["period_s"].is_null(),
            "{n}: {}",
            v[0]
        );
    }
    // The run-wide budget: the reference point takes ~6e4 steps, so 1e5 covers the first of
    // four and part of the second; the rest are error rows, and the run still exits 0.
    let four = temp_case(
        "four-alphas",
        &edit(
            CONTRACT_CASE,
            "alpha_deg = 30.0",
            "alpha_deg = [20.0, 25.0, 30.0, 35.0]",
        ),
    );
    let v = run_json(&[
        "simulate",
        four.to_str().unwrap(),
        "--max-total-steps",
        "100000",
        "--json",
    ]);
    let rows = v.as_array().unwrap();
    let used: u64 = rows.iter().filter_map(|r| r["steps"].as_u64()).sum();
    assert!(used <= 100_000, "{used}");
    assert_eq!(rows[3]["status"], "error", "{}", rows[3]);
    assert!(rows[3]["reason"].as_str().unwrap().contains("--max-total-steps"));
    let out = run(&["simulate", path.to_str().unwrap(), "--max-steps", "0"]);
    one_line_failure(&out, &["--max-steps"]);
    let out = run(&["simulate", path.to_str().unwrap(), "--max-seconds", "-1"]);
    one_line_failure(&out, &["--max-seconds"]);
}

/// Issue 13: `wingrock predict /dev/urandom` grew until killed. A file above the cap, or not
/// text, is one line at once.
#[test]
fn case_files_are_read_with_a_size_bound() {
    if std::path::Path::new("/dev/urandom").exists() {
        let out = timed(&["predict", "/dev/urandom"], Duration::from_secs(10));
        one_line_failure(&out, &["/dev/urandom"]);
        let out = timed(&["sweep", "/dev/urandom"], Duration::from_secs(10));
        one_line_failure(&out, &["/dev/urandom"]);
    }
    let big = temp_case("big", &format!("{CONTRACT_CASE}\n{}", "#".repeat(2 << 20)));
    let out = timed(&["predict", big.to_str().unwrap()], Duration::from_secs(10));
    one_line_failure(&out, &["larger than 1 MiB"]);
    let dir = std::env::temp_dir().join(format!("wingrock-cli-tests-{}", std::process::id()));
    let binary = dir.join("binary.toml");
    std::fs::write(&binary, [0xffu8, 0xfe, 0x00, 0x41]).unwrap();
    one_line_failure(&run(&["predict", binary.to_str().unwrap()]), &["not UTF-8"]);
}

/// Issue 13: `RAYON_NUM_THREADS=100000` spent minutes spawning threads.
#[test]
fn absurd_thread_counts_are_clamped_with_a_warning() {
    let path = fixture("delta80_table_sweep.toml");
    let t = Instant::now();
    let out = Command::new(env!("CARGO_BIN_EXE_wingrock"))
        .args(["sweep", path.to_str().unwrap(), "--json"])
        .env("RAYON_NUM_THREADS", "100000")
        .output()
        .unwrap();
    assert!(t.elapsed() < Duration::from_secs(30), "{:?}", t.elapsed());
    assert!(out.status.success());
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(stderr.lines().count(), 1, "{stderr}");
    assert!(stderr.starts_with("warning: RAYON_NUM_THREADS = 100000"), "{stderr}");
    // Same numbers as an unclamped run.
    let reference = run(&["sweep", path.to_str().unwrap(), "--json"]);
    assert_eq!(out.stdout, reference.stdout);
}

/// 16 configurations at the vortex cap would need ~4.3 GB; any sweep whose models exceed the
/// budget fails before building anything. A 1 MiB budget refuses even the fixture's 40 × 24
/// lattice (1920 vortices, 4 · 1920² B = 14 MiB).
#[test]
fn sweeps_are_refused_when_the_memory_estimate_exceeds_the_budget() {
    let text = std::fs::read_to_string(fixture("delta80_sweep.toml")).unwrap();
    let tight = temp_case("tight-memory", &edit(&text, "[sweep]", "[sweep]\nmax_memory_mib = 1"));
    let out = timed(&["sweep", tight.to_str().unwrap()], Duration::from_secs(10));
    one_line_failure(&out, &["MiB", "max_memory_mib"]);
    let huge = edit(
        &text,
        "# [lattice] omitted: the default 40 x 24 per semispan (uniform span, cosine chord)",
        "[lattice]\nn_span = 128\nn_chord = 32",
    );
    let mut huge = huge;
    for k in 0..16 {
        huge.push_str(&format!("[[sweep.configuration]]\nname = \"copy {k}\"\n"));
    }
    let path = temp_case("huge-memory", &huge);
    let out = timed(&["sweep", path.to_str().unwrap()], Duration::from_secs(10));
    one_line_failure(&out, &["17 configuration(s)", "MiB"]);
}

// ---- wrong or lost answers ------------------------------------------------------------------

/// Issue 13: one α without a trim (Cl_0 = 0.1 at 10 deg) killed the whole run.
#[test]
fn one_failing_alpha_is_a_row_not_the_end_of_the_run() {
    let text = edit(
        &edit(CONTRACT_CASE, "Cl_beta = -0.10", "Cl_0 = 0.1\nCl_beta = -0.10"),
        "alpha_deg = 30.0",
        "alpha_deg = [10.0, 30.0, 60.0]",
    );
    let path = temp_case("lost-alpha", &text);
    for cmd in ["predict", "sweep"] {
        let v = run_json(&[cmd, path.to_str().unwrap(), "--json"]);
        let rows = v.as_array().unwrap();
        assert_eq!(rows.len(), 3, "{cmd}");
        assert_eq!(rows[0]["status"], "error", "{cmd}: {}", rows[0]);
        assert!(rows[0]["reason"].as_str().unwrap().contains("equilibrium"), "{cmd}");
        for r in &rows[1..] {
            assert_ne!(r["status"], "error", "{cmd}: {r}");
        }
        let out = run(&[cmd, path.to_str().unwrap(), "--strict"]);
        assert!(!out.status.success(), "{cmd} --strict");
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert!(
            stderr.contains("1 of 3 points") && stderr.lines().count() == 1,
            "{stderr}"
        );
        assert!(!out.stdout.is_empty(), "{cmd} --strict still prints the rows");
    }
    // Every α failing: nothing computed, one line and a failure.
    let all = temp_case(
        "all-fail",
        &edit(&text, "alpha_deg = [10.0, 30.0, 60.0]", "alpha_deg = [5.0, 10.0]"),
    );
    one_line_failure(&run(&["predict", all.to_str().unwrap()]), &["alpha = 5 deg"]);
}

/// Issue 13: `Cl_p0 = 0.5` gave a 352.9 deg "stable wing rock" from `predict` (and α = 1e-9
/// deg 27 million degrees) while `sweep` rejected it. One rule, every command.
#[test]
fn cycles_beyond_ninety_degrees_are_inadmissible_everywhere() {
    let big = temp_case("big-amplitude", &edit(CONTRACT_CASE, "Cl_p0 = 0.05", "Cl_p0 = 0.5"));
    let tiny = temp_case(
        "tiny-alpha",
        &edit(CONTRACT_CASE, "alpha_deg = 30.0", "alpha_deg = 1e-9"),
    );
    for path in [big, tiny] {
        for cmd in ["predict", "sweep"] {
            let v = run_json(&[cmd, path.to_str().unwrap(), "--json"]);
            assert_eq!(v[0]["status"], "no_limit_cycle", "{cmd}: {}", v[0]);
            assert!(v[0]["reason"].as_str().unwrap().contains("90 deg"), "{cmd}: {}", v[0]);
        }
    }
}

/// Issue 13: a decaying motion from 1e-6 deg was `limit_cycle`; the reference cycle from
/// 1e-300 deg was a "limit cycle" with P = 684 465 s.
#[test]
fn simulate_verdicts_need_evidence() {
    let decaying = temp_case("decaying", &edit(CONTRACT_CASE, "Cl_p0 = 0.05", "Cl_p0 = -0.05"));
    for phi0 in ["1e-6", "1e-4"] {
        let v = run_json(&["simulate", decaying.to_str().unwrap(), "--phi0-deg", phi0, "--json"]);
        assert_eq!(v[0]["status"], "decays", "{phi0}: {}", v[0]);
    }
    let path = fixture("delta80_derivatives.toml");
    for phi0 in ["1e-300", "1e-250"] {
        let v = run_json(&["simulate", path.to_str().unwrap(), "--phi0-deg", phi0, "--json"]);
        assert_ne!(v[0]["status"], "limit_cycle", "{phi0}: {}", v[0]);
        assert!(v[0]["note"].is_string(), "{}", v[0]);
    }
    // And the table header does not print 300 digits.
    let out = run(&["simulate", path.to_str().unwrap(), "--phi0-deg", "1e-300"]);
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(
        text.contains("phi0 = 1e-300 deg") && !text.contains("0.000000000000"),
        "{text}"
    );
}

// ---- messages and output --------------------------------------------------------------------

/// Issue 13: `> /dev/full` panicked with exit 101. It is one line and a failure.
#[test]
fn a_full_disk_is_one_line_not_a_panic() {
    let Ok(full) = std::fs::OpenOptions::new().write(true).open("/dev/full") else {
        return; // not a Linux machine
    };
    for args in [
        vec!["predict", "fixtures"],
        vec!["simulate", "fixtures"],
        vec!["sweep", "fixtures"],
    ] {
        let path = fixture("delta80_derivatives.toml");
        let args: Vec<&str> = args
            .iter()
            .map(|a| if *a == "fixtures" { path.to_str().unwrap() } else { a })
            .collect();
        let out = Command::new(env!("CARGO_BIN_EXE_wingrock"))
            .args(&args)
            .stdout(full.try_clone().unwrap())
            .stderr(Stdio::piped())
            .output()
            .unwrap();
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(1), "{args:?}: {stderr}");
        assert!(!stderr.contains("panicked"), "{stderr}");
        assert_eq!(stderr.trim_end().lines().count(), 1, "{stderr}");
        assert!(stderr.contains("cannot write to stdout"), "{stderr}");
    }
}

/// Issue 13: a closed pipe (`| head -c 100`) panicked. It ends quietly with success.
#[test]
fn a_closed_pipe_ends_quietly() {
    for cmd in ["predict", "sweep"] {
        let path = fixture(if cmd == "sweep" {
            "delta80_table_sweep.toml"
        } else {
            "delta80_derivatives.toml"
        });
        let mut child = Command::new(env!("CARGO_BIN_EXE_wingrock"))
            .args([cmd, path.to_str().unwrap(), "--json"])
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .unwrap();
        // Close the read end before the child writes (it reads and computes first).
        drop(child.stdout.take());
        let out = child.wait_with_output().unwrap();
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert!(out.status.success(), "{cmd}: {:?} {stderr}", out.status);
        assert!(stderr.is_empty(), "{cmd}: {stderr}");
    }
}

/// Issue 13: `speed = 1e160` ended in "invalid roll.l0 = NaN". The derived quantities are
/// checked when the case is read, naming the user's keys; also an underflow to 0.
#[test]
fn derived_overflow_names_the_user_keys() {
    for (from, to, expect) in [
        ("speed = 50.0", "speed = 1e160", "flight.speed"),
        ("Ixx = 2.7e-4", "Ixx = 1e-305", "mass.Ixx"),
        ("speed = 50.0", "speed = 1e-170", "flight.speed"),
    ] {
        let path = temp_case("derived", &edit(CONTRACT_CASE, from, to));
        let line = one_line_failure(&run(&["predict", path.to_str().unwrap()]), &[expect]);
        assert!(!line.contains("NaN") && !line.contains("roll."), "{line}");
    }
    // A geometry sweep checks its scales too (the derivatives come later, from the model).
    let text = std::fs::read_to_string(fixture("delta80_sweep.toml")).unwrap();
    let path = temp_case("derived-sweep", &edit(&text, "speed = 50.0", "speed = 1e160"));
    let line = one_line_failure(&run(&["sweep", path.to_str().unwrap()]), &["flight.speed"]);
    assert!(!line.contains("pbar_ave"), "{line}");
}

/// Issue 13: `Cl_pbeta = Cl_pp = 0` said "A = -inf ... same sign".
#[test]
fn no_cycle_reasons_say_which_derivative_is_zero() {
    let text = edit(
        &edit(CONTRACT_CASE, "Cl_pbeta = -0.30", "Cl_pbeta = 0.0"),
        "Cl_pp = -1.0",
        "Cl_pp = 0.0",
    );
    let v = run_json(&[
        "predict",
        temp_case("zero-nonlinear", &text).to_str().unwrap(),
        "--json",
    ]);
    let reason = v[0]["reason"].as_str().unwrap();
    assert!(reason.contains("Cl_pbeta") && reason.contains("Cl_pp"), "{reason}");
    assert!(!reason.contains("inf") && !reason.contains("NaN"), "{reason}");
    let text = edit(CONTRACT_CASE, "Cl_p0 = 0.05", "Cl_p0 = 0.0");
    let v = run_json(&["predict", temp_case("zero-linear", &text).to_str().unwrap(), "--json"]);
    assert!(v[0]["reason"].as_str().unwrap().contains("Cl_p0 = 0"), "{}", v[0]);
}

/// Issue 13: `[x, y, "junk"]` and `[x, y, 3.0]` polygon points were accepted.
#[test]
fn extra_polygon_point_elements_are_rejected() {
    let base = "name = \"poly\"\nunits = \"US\"\n[geometry]\nplanform = \"polygon\"\nmoment_ref_x = 0.5\n\
        leading_edge = [[0.0, 0.0], [1.0, 0.5]]\ntrailing_edge = [[1.0, 0.0], [1.0, 0.5]]\n\
        [lattice]\nn_span = 4\nn_chord = 2\n[flight]\nalpha_deg = 10.0\n";
    let ok = temp_case("poly-ok", base);
    assert!(run(&["derivatives", ok.to_str().unwrap()]).status.success());
    for (tag, bad) in [
        ("poly-number", "[[0.0, 0.0, 3.0], [1.0, 0.5]]"),
        ("poly-junk", "[[0.0, 0.0], [1.0, 0.5, \"junk\"]]"),
        ("poly-short", "[[0.0], [1.0, 0.5]]"),
    ] {
        let path = temp_case(tag, &base.replace("[[0.0, 0.0], [1.0, 0.5]]", bad));
        one_line_failure(&run(&["derivatives", path.to_str().unwrap()]), &["leading_edge"]);
    }
}

/// Issue 13: two configuration names with the same file name ("Wing A", "wing-a") made their
/// plots overwrite each other.
#[test]
fn plot_file_names_do_not_collide() {
    let text = format!(
        "{}\n[sweep]\n[[sweep.configuration]]\nname = \"wing-a\"\nmass = {{ Ixx = 3.0e-4 }}\n\
         [[sweep.configuration]]\nname = \"WING_A\"\nmass = {{ Ixx = 3.3e-4 }}\n",
        edit(
            &edit(
                CONTRACT_CASE,
                "name = \"80-deg delta free-to-roll model, derivative set\"",
                "name = \"Wing A\""
            ),
            "alpha_deg = 30.0",
            "alpha_deg = [25.0, 30.0]",
        )
    );
    let path = temp_case("collide", &text);
    let dir = std::env::temp_dir().join(format!("wingrock-collide-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let out = run(&["sweep", path.to_str().unwrap(), "--out", dir.to_str().unwrap()]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let mut names: Vec<String> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n.starts_with("derivatives"))
        .collect();
    names.sort();
    assert_eq!(
        names,
        [
            "derivatives_wing-a-2.svg",
            "derivatives_wing-a-3.svg",
            "derivatives_wing-a.svg"
        ],
        "{names:?}"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

/// Issue 13: 300-digit numbers appeared in messages (`Ixz = 1e300` printed every digit).
#[test]
fn messages_print_extreme_numbers_in_exponent_form() {
    for (base, from, to, expect) in [
        (FLYING_WING, "Ixz = 150.0", "Ixz = 1e300", "1e300"),
        (CONTRACT_CASE, "alpha_deg = 30.0", "alpha_deg = 1e300", "1e300"),
        (CONTRACT_CASE, "speed = 50.0", "speed = -1e-300", "-1e-300"),
    ] {
        let path = temp_case("digits", &edit(base, from, to));
        let line = one_line_failure(&run(&["predict", path.to_str().unwrap()]), &[expect]);
        assert!(line.len() < 300 && !line.contains("00000000"), "{line}");
    }
}
