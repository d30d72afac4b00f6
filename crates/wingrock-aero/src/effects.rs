//! The contribution of each effect of the nonlinear model to the paper's derivatives: the
//! effect ladder of [`NonlinearOptions::ladder`] evaluated at one average dynamic condition
//! (docs/theory.md §3), each rung adding one effect to the one above.

use crate::nonlinear::{NonlinearOptions, VortexLatticeOracle};
use crate::solve::FlightState;
use wingrock_model::ModelError;
use wingrock_model::average_conditions::{AverageDerivatives, RecipeOptions, average_derivatives};

/// One rung of the ladder.
#[derive(Debug, Clone, PartialEq)]
pub struct EffectRung {
    /// What the rung adds ("+ vortex breakdown"); the last is "case options".
    pub label: &'static str,
    /// The average-condition derivatives with the effects up to this rung.
    pub derivatives: AverageDerivatives,
    /// C_L (stability axes) at the steady state (α, β) of [`effect_ladder`].
    pub lift: f64,
}

/// The ladder for `oracle` at α (rad) and the average condition `beta_ave` (rad), `pbar_ave`
/// (p b/2V), with `recipe`'s reading; the lift of each rung is at the steady state (α, `beta`).
///
/// The rungs keep the oracle's own vortex span fraction and retained lift after breakdown (the
/// ladder switches effects, it does not change their parameters), and core drift appears only
/// when the oracle's options give a core height ratio. The ladder of
/// [`NonlinearOptions::ladder`] ends on the defaults; this one ends on the oracle's own options,
/// the model that is reported.
pub fn effect_ladder(
    oracle: &VortexLatticeOracle,
    alpha: f64,
    beta: f64,
    beta_ave: f64,
    pbar_ave: f64,
    recipe: &RecipeOptions,
) -> Result<Vec<EffectRung>, ModelError> {
    let own = oracle.options().clone();
    let state = FlightState::steady(alpha, beta)?;
    let mut ladder = NonlinearOptions::ladder(own.geometry.core_height_ratio);
    ladder.push(("case options", own.clone()));
    ladder
        .into_iter()
        .map(|(label, mut opts)| {
            opts.geometry.span_fraction = own.geometry.span_fraction;
            opts.retained_after_breakdown = own.retained_after_breakdown;
            let o = oracle.with_options(opts)?;
            Ok(EffectRung {
                label,
                derivatives: average_derivatives(&o, alpha, beta_ave, pbar_ave, recipe)?,
                lift: o.evaluate(&state).loads.stability.lift,
            })
        })
        .collect()
}
