//! # wingrock-asymptotic
//!
//! The first-order (Krylov–Bogoliubov / Beecham–Titchener) theory of wing rock of Hsu & Lan
//! (1985) for the one-degree-of-freedom roll models:
//!
//! * [`closed_form`]: Eqs. 7–9 and the four-case table of docs/theory.md §2.2 for the paper's Eq. 5
//!   ($L_0 = 0$), the limit-cycle stability $F'(A) = -L_{p0}/2$, the small parameter
//!   $\epsilon = L_{p0}/\Omega$ and the amplitude sensitivities of docs/theory.md §5.7;
//! * [`averaging`]: the general first-order averaging of docs/theory.md §2.1 for any
//!   [`RollModel`](wingrock_dynamics::eom::RollModel) by piecewise Gauss–Legendre quadrature:
//!   every limit cycle on $(0, a_{max}]$, with an offset equilibrium ($C_{l_0} \ne 0$) and
//!   amplitude-dependent frequency (cubic stiffness);
//! * [`roll_loop`]: the $C_l$–$\varphi$ hysteresis loop of Figs. 3–4 (docs/theory.md §5.8) and its net
//!   work $\oint C_l\,d\varphi$, which vanishes at the limit-cycle amplitude;
//! * [`quadrature`]: the 16-node Gauss–Legendre rule all cycle integrals use.
//!
//! Units: radians inside, body axes, $\bar p = pb/2V$, derivatives per radian. The paper's sign
//! convention holds: a *positive* damping derivative is destabilising.
#![cfg_attr(docsrs, feature(doc_cfg))]

pub mod averaging;
pub mod closed_form;
pub mod error;
pub mod quadrature;
pub mod regime;
pub mod roll_loop;

pub use averaging::{AveragedCycle, AveragedRates, averaged_rates, limit_cycles, offset_equilibrium};
pub use closed_form::{
    BtLimitCycle, BtRegime, CycleStability, Sensitivities, amplitude, amplitude_from_case, amplitude_rate,
    amplitude_sensitivities, limit_cycle, limit_cycle_from_case, nonlinear_damping, omega, regime,
};
pub use error::AsymptoticError;
pub use roll_loop::{RollLoop, RollMomentCoefficient, net_roll_work, roll_moment_loop, sampled_roll_loop};
