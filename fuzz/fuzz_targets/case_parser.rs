//! Fuzz the case schema (`wingrock-case`) with arbitrary text: every view must return a value
//! or an error, never panic, and never hand a non-finite number or an angle of attack outside
//! (0, 90) deg to the library crates. The corpus (`corpus/case_parser/`) holds every fixture
//! and a case with every section.
#![no_main]

use libfuzzer_sys::fuzz_target;
use wingrock_case::{PlanformCase, RollCase, SweepCase, UnsteadyCase};

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else { return };
    match RollCase::parse(text, "fuzz", "fuzz") {
        Ok(RollCase::Derivatives(c)) => {
            for &a in &c.alphas_deg {
                assert!(a.is_finite() && a > 0.0 && a < 90.0, "predict alpha {a}");
                let case = c.case_at(a).expect("a parsed alpha is valid");
                assert!(case.flight.speed.is_finite() && case.flight.speed > 0.0);
            }
        }
        Ok(RollCase::Polynomial(p)) => {
            assert!(p.alpha_deg.is_finite() && p.alpha_deg > 0.0 && p.alpha_deg < 90.0);
            assert!(p.model.phi.is_finite() && p.model.phi < 0.0, "{:?}", p.model);
        }
        Err(_) => {}
    }
    if let Ok(s) = SweepCase::parse(text, "fuzz") {
        assert!(!s.spec.alphas.is_empty());
        for &a in &s.spec.alphas {
            assert!(a.is_finite() && a > 0.0 && a < std::f64::consts::FRAC_PI_2, "sweep alpha {a}");
        }
        // The model-memory estimate is checked when the sweep runs, not when it is parsed: a
        // parsed spec may exceed the budget, and nothing else.
        match s.spec.validate() {
            Ok(()) | Err(wingrock_sweep::SweepError::MemoryBudget { .. }) => {}
            Err(e) => panic!("a parsed sweep spec validates: {e}"),
        }
    }
    if let Ok(p) = PlanformCase::parse(text, "fuzz", &[], "fuzz") {
        assert!(p.alphas_deg.iter().all(|a| a.is_finite() && a.abs() < 90.0));
        assert!(p.geometry.reference().area.is_finite());
    }
    // Parsing only: building the lattice factors a matrix (the unsteady tests cover it).
    if let Ok(u) = UnsteadyCase::parse(text, None, None) {
        assert!(u.alpha_deg.is_finite() && u.alpha_deg.abs() < 89.0);
    }
});
