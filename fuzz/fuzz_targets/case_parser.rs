//! Fuzz the case-file parsers of `wingrock predict` and `wingrock sweep` with arbitrary text:
//! they must return a value or an error, never panic, and never hand a non-finite number or an
//! angle of attack outside (0, 90) deg to the library crates.
#![no_main]
#![allow(dead_code, missing_docs)]

use libfuzzer_sys::fuzz_target;

// The parsers live in the CLI binary crate; compile its modules here under the same names so
// that their `crate::` paths resolve.
#[path = "../../crates/wingrock-cli/src/case.rs"]
mod case;
#[path = "../../crates/wingrock-cli/src/geometry_case.rs"]
mod geometry_case;
#[path = "../../crates/wingrock-cli/src/sweep_case.rs"]
mod sweep_case;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else { return };
    if let Ok(c) = case::CaseFile::parse(text, "fuzz") {
        for &a in &c.alphas_deg {
            assert!(a.is_finite() && a > 0.0 && a < 90.0, "predict alpha {a}");
            let case = c.case_at(a).expect("a parsed alpha is valid");
            assert!(case.flight.speed.is_finite() && case.flight.speed > 0.0);
        }
    }
    if let Ok(s) = sweep_case::parse(text, "fuzz") {
        assert!(!s.spec.alphas.is_empty());
        for &a in &s.spec.alphas {
            assert!(a.is_finite() && a > 0.0 && a < std::f64::consts::FRAC_PI_2, "sweep alpha {a}");
        }
        // The model-memory estimate is checked when the sweep runs (issue 13), not when it is
        // parsed: a parsed spec may exceed the budget, and nothing else.
        match s.spec.validate() {
            Ok(()) | Err(wingrock_sweep::SweepError::MemoryBudget { .. }) => {}
            Err(e) => panic!("a parsed sweep spec validates: {e}"),
        }
    }
});
