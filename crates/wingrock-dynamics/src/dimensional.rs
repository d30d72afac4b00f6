//! Dimensional derivatives (the paper's nomenclature) and the barred derivatives of Eq. 15.
//!
//! Both are pure conversions from a [`Case`]. With $\bar q = \rho V^2/2$:
//!
//! | symbol | definition | units |
//! |---|---|---|
//! | $L_0$ | $\bar q S b C_{l_0}/I_{xx}$ | s⁻² |
//! | $L_\beta$ | $\bar q S b C_{l_\beta}/I_{xx}$ | s⁻² rad⁻¹ |
//! | $L_{p0}$ | $\bar q S b^2 C_{l_{p0}}/(2 I_{xx} V)$ | s⁻¹ |
//! | $L_{p\beta}$ | $\bar q S b^2 C_{l_{p\beta}}/(2 I_{xx} V)$ | s⁻¹ rad⁻¹ |
//! | $L_{pp}$ | $\bar q S b^3 C_{l_{pp}}/(4 I_{xx} V^2)$ | 1 |
//! | $L_r$ | $\bar q S b^2 C_{l_r}\cos\alpha_s/(2 I_{xx} V)$ | s⁻¹ |
//! | $N_X$ | the same with $I_{zz}$, $C_n$ | |
//! | $Y_0, Y_\beta$ | $\bar q S C_{Y_{0,\beta}}/(m V)$ | s⁻¹ |
//! | $Y_p, Y_r$ | $\bar q S b C_{Y_{p,r}}/(2 m V^2)$ | 1 |
//!
//! (docs/theory.md §1.1: $Y_r$ uses $C_{Y_r}$.)

use crate::types::Case;
use serde::{Deserialize, Serialize};

/// One moment's six dimensional (or barred) derivatives: 0, β, p0, pβ, pp, r.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct MomentDerivatives {
    /// X_0, s⁻².
    pub x0: f64,
    /// X_β, s⁻² rad⁻¹.
    pub beta: f64,
    /// X_p0, s⁻¹.
    pub p0: f64,
    /// X_pβ, s⁻¹ rad⁻¹.
    pub pbeta: f64,
    /// X_pp, dimensionless.
    pub pp: f64,
    /// X_r (includes the cos α_s of Eq. 11), s⁻¹.
    pub r: f64,
}

impl MomentDerivatives {
    fn combine(a: &Self, ka: f64, b: &Self, kb: f64) -> Self {
        Self {
            x0: ka * a.x0 + kb * b.x0,
            beta: ka * a.beta + kb * b.beta,
            p0: ka * a.p0 + kb * b.p0,
            pbeta: ka * a.pbeta + kb * b.pbeta,
            pp: ka * a.pp + kb * b.pp,
            r: ka * a.r + kb * b.r,
        }
    }
}

/// The dimensional derivatives of the nomenclature.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct DimensionalDerivatives {
    /// Rolling-moment derivatives L_X (divided by I_xx).
    pub l: MomentDerivatives,
    /// Yawing-moment derivatives N_X (divided by I_zz). NaN-free only if I_zz is given.
    pub n: MomentDerivatives,
    /// Y_0, s⁻¹.
    pub y0: f64,
    /// Y_β, s⁻¹ rad⁻¹.
    pub y_beta: f64,
    /// Y_p, dimensionless.
    pub y_p: f64,
    /// Y_r, dimensionless (docs/theory.md §1.1: from C_Yr).
    pub y_r: f64,
}

impl DimensionalDerivatives {
    /// Convert the nondimensional set of `case` (nomenclature, docs/theory.md §1.1).
    pub fn from_case(case: &Case) -> Self {
        let f = &case.flight;
        let d = &case.derivatives;
        let q = f.dynamic_pressure();
        let (s, b, v) = (case.reference.area, case.reference.span, f.speed);
        let ca = f.alpha_s.cos();
        let moment = |inertia: f64, c0: f64, cb: f64, cp0: f64, cpb: f64, cpp: f64, cr: f64| {
            let k = q * s * b / inertia; // s⁻² per unit coefficient
            let kp = k * b / (2.0 * v); // per unit p̄ → per rad/s
            MomentDerivatives {
                x0: k * c0,
                beta: k * cb,
                p0: kp * cp0,
                pbeta: kp * cpb,
                pp: kp * b / (2.0 * v) * cpp,
                r: kp * cr * ca,
            }
        };
        let l = moment(case.mass.ixx, d.cl0, d.cl_beta, d.cl_p0, d.cl_pbeta, d.cl_pp, d.cl_r);
        let n = moment(case.mass.izz, d.cn0, d.cn_beta, d.cn_p0, d.cn_pbeta, d.cn_pp, d.cn_r);
        let m = case.mass.mass;
        Self {
            l,
            n,
            y0: q * s * d.cy0 / (m * v),
            y_beta: q * s * d.cy_beta / (m * v),
            y_p: q * s * b * d.cy_p / (2.0 * m * v * v),
            y_r: q * s * b * d.cy_r / (2.0 * m * v * v),
        }
    }
}

/// The barred derivatives of Eq. 15, the coefficients of Eqs. 12–14.
///
/// $$\bar Y_p = Y_p + \sin\alpha_s,\quad \bar Y_r = (Y_r - \cos\alpha_s)\cos\alpha_s,\quad
///   \bar Y_\varphi = \frac{g}{V}\cos\theta$$
/// $$\bar I = \Big(1 - \frac{I_{xz}^2}{I_{xx}I_{zz}}\Big)^{-1},\quad
///   \bar L_X = \bar I\Big(L_X + \frac{I_{xz}}{I_{xx}}N_X\Big),\quad
///   \bar N_X = \frac{\bar I}{\cos\alpha_s}\Big(\frac{I_{xz}}{I_{zz}}L_X + N_X\Big)$$
/// for X ∈ {0, β, p0, pβ, pp, r} (docs/theory.md §1.3: the printed "rβ" is pβ).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct BarredDerivatives {
    /// L̄_X, coefficients of Eq. 13.
    pub l: MomentDerivatives,
    /// N̄_X, coefficients of Eq. 14.
    pub n: MomentDerivatives,
    /// Ȳ_0 = Y_0 (docs/theory.md §1.3), rad/s.
    pub y0: f64,
    /// Ȳ_β = Y_β, s⁻¹.
    pub y_beta: f64,
    /// Ȳ_p = Y_p + sin α_s.
    pub y_p: f64,
    /// Ȳ_r = (Y_r − cos α_s) cos α_s.
    pub y_r: f64,
    /// Ȳ_φ = (g/V) cos θ, s⁻¹.
    pub y_phi: f64,
}

impl BarredDerivatives {
    /// Eq. 15 from a case.
    pub fn from_case(case: &Case) -> Self {
        let dim = DimensionalDerivatives::from_case(case);
        Self::from_dimensional(&dim, case)
    }

    /// Eq. 15 from already-computed dimensional derivatives.
    pub fn from_dimensional(dim: &DimensionalDerivatives, case: &Case) -> Self {
        let (ixx, izz, ixz) = (case.mass.ixx, case.mass.izz, case.mass.ixz);
        let (sa, ca) = case.flight.alpha_s.sin_cos();
        let ibar = 1.0 / (1.0 - ixz * ixz / (ixx * izz));
        let l = MomentDerivatives::combine(&dim.l, ibar, &dim.n, ibar * ixz / ixx);
        let n = MomentDerivatives::combine(&dim.l, ibar * ixz / izz / ca, &dim.n, ibar / ca);
        Self {
            l,
            n,
            y0: dim.y0,
            y_beta: dim.y_beta,
            y_p: dim.y_p + sa,
            y_r: (dim.y_r - ca) * ca,
            y_phi: case.flight.gravity / case.flight.speed * case.flight.theta.cos(),
        }
    }
}
