//! The fuzz corpus (`fuzz/corpus/case_parser/`) against the schema: it must use every key of
//! every section, and every seed must keep the parser target's invariants. The schema's keys are
//! read from serde itself (the `deny_unknown_fields` message lists them), so a key added to the
//! schema and not to the corpus fails here.

use std::collections::BTreeSet;
use wingrock_case::derivatives::DERIVATIVE_KEYS;
use wingrock_case::{CaseDocument, CaseError, PlanformCase, RollCase, SweepCase, UnsteadyCase};

const CORPUS: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../../fuzz/corpus/case_parser");

fn corpus() -> Vec<(String, String)> {
    let mut files: Vec<_> = std::fs::read_dir(CORPUS)
        .expect("the fuzz corpus exists")
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "toml"))
        .collect();
    files.sort();
    files
        .into_iter()
        .map(|p| {
            let name = p.file_name().unwrap().to_string_lossy().into_owned();
            (name, std::fs::read_to_string(&p).unwrap())
        })
        .collect()
}

/// The keys serde accepts in `table` (dotted, `""` for the top level).
fn schema_keys(table: &str) -> Vec<String> {
    let text = if table.is_empty() {
        "zz_not_a_key = 1\n".to_string()
    } else {
        format!("[{table}]\nzz_not_a_key = 1\n")
    };
    let Err(CaseError::Toml(e)) = CaseDocument::parse(&text) else {
        panic!("[{table}] accepted an unknown key")
    };
    let list = e
        .message
        .split_once("expected ")
        .unwrap_or_else(|| panic!("no field list in {:?}", e.message))
        .1;
    let list = list.strip_prefix("one of ").unwrap_or(list);
    list.split(", ")
        .flat_map(|k| k.split(" or "))
        .map(|k| k.trim().trim_matches('`').to_string())
        .filter(|k| !k.is_empty())
        .collect()
}

/// Every dotted key path of a TOML value (`flight.alpha_deg`), with the patches of
/// `sweep.configuration` read as tables of the document.
fn paths(prefix: &str, v: &toml::Value, out: &mut BTreeSet<String>) {
    if let toml::Value::Table(t) = v {
        for (k, v) in t {
            let p = if prefix.is_empty() {
                k.clone()
            } else {
                format!("{prefix}.{k}")
            };
            out.insert(p.clone());
            if p == "sweep.configuration"
                && let toml::Value::Array(items) = v
            {
                for item in items {
                    paths("", item, out);
                }
            }
            paths(&p, v, out);
        }
    }
}

#[test]
fn the_corpus_uses_every_key_of_the_schema() {
    let mut used = BTreeSet::new();
    for (_, text) in corpus() {
        let v: toml::Value = toml::from_str(&text).unwrap();
        paths("", &v, &mut used);
    }
    let mut missing = Vec::new();
    let sections = schema_keys("");
    for key in &sections {
        if !used.contains(key) {
            missing.push(key.clone());
        }
    }
    for table in [
        "reference",
        "mass",
        "flight",
        "polynomial",
        "model",
        "geometry",
        "geometry.fin",
        "lattice",
        "vortex_lift",
        "sweep",
        "experiment",
        "unsteady",
    ] {
        assert!(sections.iter().any(|s| table.starts_with(s.as_str())), "{table}");
        for key in schema_keys(table) {
            let p = format!("{table}.{key}");
            if !used.contains(&p) {
                missing.push(p);
            }
        }
    }
    // [uncertainty] flattens its derivative keys (serde lists no fields): its own keys, and
    // the keys of one derivative's entry and of a correlation, by name.
    for p in [
        "uncertainty.samples",
        "uncertainty.seed",
        "uncertainty.correlation",
        "uncertainty.Cl_pp.sd",
        "uncertainty.Cl_pp.relative",
        "uncertainty.Cl_pp.distribution",
    ] {
        if !used.contains(p) {
            missing.push(p.to_string());
        }
    }
    let correlation_keys = ["between", "rho"];
    let seeds_correlation = corpus().iter().any(|(_, text)| {
        let v: toml::Value = toml::from_str(text).unwrap();
        v.get("uncertainty")
            .and_then(|u| u.get("correlation"))
            .and_then(|c| c.as_array())
            .is_some_and(|c| c.iter().any(|t| correlation_keys.iter().all(|k| t.get(k).is_some())))
    });
    if !seeds_correlation {
        missing.push("uncertainty.correlation.{between, rho}".into());
    }
    for key in DERIVATIVE_KEYS.iter().chain(&["alpha_deg"]) {
        let p = format!("derivatives.{key}");
        if !used.contains(&p) {
            missing.push(p);
        }
    }
    assert!(missing.is_empty(), "keys no corpus file uses: {missing:?}");
}

/// The assertions of `fuzz/fuzz_targets/case_parser.rs`, on every seed; and every seed is a
/// valid case for at least one command (a seed every view rejects explores only error paths).
#[test]
fn every_seed_parses_and_keeps_the_parser_invariants() {
    for (name, text) in corpus() {
        let mut accepted = 0;
        match RollCase::parse(&text, "seed", "fuzz") {
            Ok(RollCase::Derivatives(c)) => {
                accepted += 1;
                for &a in &c.alphas_deg {
                    assert!(a.is_finite() && a > 0.0 && a < 90.0, "{name}: alpha {a}");
                    let case = c.case_at(a).unwrap();
                    assert!(case.flight.speed.is_finite() && case.flight.speed > 0.0, "{name}");
                }
            }
            Ok(RollCase::Polynomial(p)) => {
                accepted += 1;
                assert!(p.model.phi < 0.0, "{name}");
            }
            Err(_) => {}
        }
        if let Ok(s) = SweepCase::parse(&text, "seed") {
            accepted += 1;
            assert!(
                s.spec
                    .alphas
                    .iter()
                    .all(|a| a.is_finite() && *a > 0.0 && *a < std::f64::consts::FRAC_PI_2),
                "{name}"
            );
            match s.spec.validate() {
                Ok(()) | Err(wingrock_sweep::SweepError::MemoryBudget { .. }) => {}
                Err(e) => panic!("{name}: a parsed sweep spec validates: {e}"),
            }
        }
        if let Ok(p) = PlanformCase::parse(&text, "seed", &[], "fuzz") {
            accepted += 1;
            assert!(p.alphas_deg.iter().all(|a| a.is_finite() && a.abs() < 90.0), "{name}");
        }
        if let Ok(u) = UnsteadyCase::parse(&text, None, None) {
            accepted += 1;
            assert!(u.alpha_deg.is_finite(), "{name}");
        }
        // `[model] aero = "unsteady"` sweeps (identification per alpha): `wingrock sweep` takes them
        if let Ok(Some(us)) = wingrock_case::UnsteadySweep::detect(&text) {
            accepted += 1;
            assert!(
                us.alphas_deg.iter().all(|a| a.is_finite() && *a > 0.0 && *a < 90.0),
                "{name}"
            );
        }
        assert!(accepted > 0, "{name}: no command accepts this seed");
    }
}
