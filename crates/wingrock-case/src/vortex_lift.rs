//! `[vortex_lift]`: the effects of the nonlinear vortex-lattice model (read by every command
//! that builds one), and the average dynamic condition of the `derivatives` report.

use crate::error::CaseError;
use crate::schema::VortexLiftTable;
use crate::values::{choice, need};
use wingrock_aero::NonlinearOptions;
use wingrock_aero::average_conditions::Reading;

/// The average dynamic condition at which `wingrock derivatives` reports the paper's
/// derivatives (docs/theory.md §3).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AverageCondition {
    /// β_ave, deg (default 10, the paper's).
    pub beta_ave_deg: f64,
    /// p̄_ave = p b / 2V (default 0.01).
    pub pbar_ave: f64,
    /// The finite-difference reading (default R1, the paper's).
    pub reading: Reading,
}

/// The effect options of `[vortex_lift]` over the defaults (every effect on, no core drift).
pub(crate) fn effects(v: Option<&VortexLiftTable>) -> Result<NonlinearOptions, CaseError> {
    let mut o = NonlinearOptions::default();
    let Some(v) = v else { return Ok(o) };
    if let Some(b) = v.sideslip_asymmetry {
        o.sideslip_asymmetry = b;
    }
    if let Some(b) = v.rotary {
        o.rotary = b;
    }
    if let Some(b) = v.breakdown {
        o.breakdown = b;
    }
    if let Some(b) = v.side_edge {
        o.geometry.side_edge = b;
    }
    if let Some(x) = v.vortex_span_fraction {
        o.geometry.span_fraction = need("vortex_lift.vortex_span_fraction", Some(x), "a fraction in [0, 1]")?;
    }
    if let Some(x) = v.core_height_ratio {
        o.geometry.core_height_ratio = Some(need("vortex_lift.core_height_ratio", Some(x), "a ratio in [0, 2]")?);
    }
    if let Some(x) = v.retained_after_breakdown {
        o.retained_after_breakdown = need("vortex_lift.retained_after_breakdown", Some(x), "a fraction in [0, 1]")?;
    }
    o.validate().map_err(CaseError::VortexLift)?;
    Ok(o)
}

/// The average condition of `[vortex_lift]` (the paper's β_ave = 10°, p̄_ave = 0.01 and R1 by
/// default).
pub(crate) fn average_condition(v: Option<&VortexLiftTable>) -> Result<AverageCondition, CaseError> {
    let d = VortexLiftTable::default();
    let v = v.unwrap_or(&d);
    let beta_ave_deg = match v.beta_ave_deg {
        None => 10.0,
        Some(b) if b.is_finite() && b > 0.0 && b < 90.0 => b,
        Some(b) => {
            return Err(CaseError::invalid_number(
                "vortex_lift.beta_ave_deg",
                b,
                "an angle in (0, 90) deg",
            ));
        }
    };
    let pbar_ave = match v.pbar_ave {
        None => 0.01,
        Some(p) if p.is_finite() && p > 0.0 && p < 1.0 => p,
        Some(p) => {
            return Err(CaseError::invalid_number(
                "vortex_lift.pbar_ave",
                p,
                "a rate p b/2V in (0, 1)",
            ));
        }
    };
    let reading = choice(
        "vortex_lift.reading",
        v.reading.as_deref(),
        &[("paper", Reading::Paper), ("consistent", Reading::Consistent)],
    )?;
    Ok(AverageCondition {
        beta_ave_deg,
        pbar_ave,
        reading,
    })
}
