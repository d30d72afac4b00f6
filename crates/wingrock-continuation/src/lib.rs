//! # wingrock-continuation
//!
//! Bifurcation diagrams of wing rock: pseudo-arclength continuation of the exact limit cycle
//! (the Poincaré-section shooting problem of `wingrock_dynamics::shooting`, docs/theory.md §5.6)
//! in one parameter, with the Floquet multipliers and the stability of every orbit
//! (docs/theory.md §5.1), the Hopf points where branches are born (§5.2), the folds where
//! they turn (§5.3), and the first-order branches (Eq. 9, the quadrature averaging of §2.1,
//! Eqs. 19–22 and HB1 of §2.4–2.5) alongside. docs/continuation.md records the choices.
//!
//! * [`parameter`]: the [`Parameter`] of a derivative-set case (α, V, ρ, inertias, any
//!   derivative);
//! * [`family`]: the [`Family`] trait and its implementations: [`CaseFamily`] (1-DOF Eq. 5
//!   or 3-DOF Eqs. 12–14), [`TabulatedAlphaFamily`] (a derivative table against α),
//!   [`ModelAlphaFamily`] (any aerodynamic model, a planform's lattice for one, through its own
//!   quasi-steady roll equation), [`PolynomialFamily`] and [`LiteraturePolynomialFamily`];
//! * [`branch`]: the predictor–corrector ([`continue_from_hopf`], [`continue_from_cycle`]),
//!   the [`Branch`] with its typed [`BranchEnd`], and [`hopf_points`];
//! * [`special`]: fold, period-doubling and torus points, and the one outcome of a run,
//!   [`Diagram`] ([`diagram()`]).
//!
//! The continued residual is the deflated return map
//! $$R(u, \lambda) = \frac{P_\lambda(u) - u}{u_a},$$
//! whose zero curve reaches $u_a = 0$ at a Hopf point ([`branch`]).
//!
//! Units: radians, seconds and body axes inside; the parameter in its internal unit (rad for α).
//! No point on a branch is unconverged: a failing corrector ends the branch with
//! [`BranchEnd::NoConvergence`].
#![cfg_attr(docsrs, feature(doc_cfg))]

pub mod branch;
pub mod error;
pub mod family;
pub mod parameter;
pub mod special;

pub use branch::{
    Branch, BranchEnd, BranchPoint, BranchStart, ContinuationOptions, ParameterRange, continue_from_cycle,
    continue_from_hopf, hopf_points,
};
pub use error::ContinuationError;
pub use family::{
    CaseFamily, Family, FirstOrderCycle, FirstOrderMethod, LiteratureCoefficient, LiteraturePolynomialFamily,
    ModelAlphaFamily, PolynomialCoefficient, PolynomialFamily, TabulatedAlphaFamily,
};
pub use parameter::{DERIVATIVE_KEYS, Parameter};
pub use special::{
    CycleStart, Diagram, FirstOrderBranch, SpecialKind, SpecialPoint, branch_special_points, diagram,
    diagram_piecewise, first_order_branches,
};
