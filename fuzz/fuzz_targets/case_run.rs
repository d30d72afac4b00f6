//! Fuzz the numerics behind the case files: whatever text parses as a `predict` or `sweep`
//! case (`wingrock-case`) is predicted, simulated and swept, with small work budgets. Every run must end
//! (the budgets bound it) with a typed outcome, never panic, and report only finite numbers and
//! admissible limit cycles.
#![no_main]

use libfuzzer_sys::fuzz_target;
use wingrock_dynamics::{Eq5Roll, SimOptions, StopReason, ThreeDof, Verdict, simulate_3dof, simulate_roll};
use wingrock_case::{RollCase, SweepCase};
use wingrock_solver::{Dof, admissible, predict, predict_roll};
use wingrock_sweep::{DetailSelection, Silent, run};


/// Per-run budgets small enough for thousands of executions per minute: 2·10⁴ steps is a
/// fraction of a second even for 3-DOF, and far more than a reference cycle needs to show its
/// first few cycles.
const MAX_STEPS: usize = 20_000;
/// Points and model memory above which a parsed sweep is not run: a fuzz iteration must stay
/// cheap (the 31-point `delta80_sweep.toml` fixture, 14 MiB of influence matrices, takes 8 s
/// unoptimised), and the bounds themselves are tested by the CLI tests. 4 MiB is a symmetric
/// lattice of about 1000 vortices.
const MAX_SWEEP_POINTS: usize = 8;
const MAX_SWEEP_MEMORY: u64 = 4 << 20;

fn check_measurement(m: &wingrock_dynamics::LimitCycleMeasurement) {
    assert!(m.steps <= MAX_STEPS, "{m:?}");
    for x in [m.amplitude_peak, m.amplitude_first_harmonic, m.phi_mean, m.time] {
        assert!(x.is_finite(), "{m:?}");
    }
    assert!(m.period.is_none_or(f64::is_finite), "{m:?}");
    if m.verdict == Verdict::LimitCycle {
        assert_eq!(m.stop, StopReason::Settled, "{m:?}");
        assert!(m.amplitude_peak >= m.amplitude_floor, "{m:?}");
    }
}

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else { return };
    let sim = SimOptions {
        max_steps: MAX_STEPS,
        ..SimOptions::default()
    };
    let phi0 = 5f64.to_radians();
    match RollCase::parse(text, "fuzz", "fuzz") {
        Ok(RollCase::Derivatives(c)) => {
            let opts = c.predict_options();
            for &a in c.alphas_deg.iter().take(4) {
                let case = c.case_at(a).expect("a parsed alpha is valid");
                if let Ok(p) = predict(&case, &opts) {
                    for cycle in p.outcome.cycles() {
                        assert!(admissible(cycle).is_ok(), "{cycle:?}");
                    }
                }
                let m = match opts.dof {
                    Dof::One => case.validate_1dof().and_then(|()| {
                        simulate_roll(&Eq5Roll::from_case(&case, opts.kinematics), phi0, 0.0, &sim)
                    }),
                    Dof::Three => case.validate_3dof().and_then(|()| {
                        simulate_3dof(
                            &ThreeDof::from_case(&case, opts.kinematics),
                            [0.0, phi0, 0.0, 0.0, 0.0],
                            &sim,
                        )
                    }),
                };
                if let Ok(m) = m {
                    check_measurement(&m);
                }
            }
        }
        Ok(RollCase::Polynomial(p)) => {
            if let Ok(pred) = predict_roll(&p.model) {
                for cycle in pred.outcome.cycles() {
                    assert!(admissible(cycle).is_ok(), "{cycle:?}");
                }
            }
            if let Ok(m) = simulate_roll(&p.model, phi0, 0.0, &sim) {
                check_measurement(&m);
            }
        }
        Err(_) => {}
    }
    if let Ok(mut s) = SweepCase::parse(text, "fuzz") {
        let n = s.spec.configurations.len() * s.spec.flights.len() * s.spec.alphas.len();
        let small = s
            .spec
            .model_memory_estimate()
            .is_ok_and(|bytes| bytes <= MAX_SWEEP_MEMORY);
        if n <= MAX_SWEEP_POINTS && small {
            // Cycle details simulate at the default budgets; the simulations are fuzzed above.
            s.spec.options.details = DetailSelection::None;
            if let Ok(r) = run(&s.spec, &Silent) {
                assert_eq!(r.points.len(), n);
                for p in &r.points {
                    assert_eq!(p.error.is_some(), p.iteration.is_none(), "{p:?}");
                    if let Some(c) = p.cycle() {
                        assert!(admissible(c).is_ok(), "{c:?}");
                    }
                }
            }
        }
    }
});
