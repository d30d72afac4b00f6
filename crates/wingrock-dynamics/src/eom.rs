//! Equations of motion: the 1-DOF roll models (Eq. 5 and the literature's polynomials) and the
//! 3-DOF sideslip–roll–yaw model (Eqs. 12–14).
//!
//! Every model is a plain function of the state; none knows how its coefficients were obtained.
//! Units: rad, rad/s, rad/s²; body axes; the paper's sign convention (a positive damping
//! coefficient is destabilising).

use crate::dimensional::{BarredDerivatives, DimensionalDerivatives};
use crate::types::Case;
use serde::{Deserialize, Serialize};

/// A general one-degree-of-freedom roll model $\ddot\varphi = F(\varphi, \dot\varphi)$.
///
/// `phi` in rad, `phi_dot` in rad/s, result in rad/s².
pub trait RollModel: Sync {
    /// The roll acceleration $F(\varphi, \dot\varphi)$, rad/s².
    fn phi_ddot(&self, phi: f64, phi_dot: f64) -> f64;

    /// The gradient $(\partial F/\partial\varphi,\ \partial F/\partial\dot\varphi)$ (s⁻², s⁻¹),
    /// used by the variational equations of [`crate::shooting`].
    ///
    /// The default is a central difference with a step of $\epsilon^{1/3}$ relative (truncation
    /// and round-off errors balance there, leaving about 1e-10 relative error for smooth $F$).
    /// Models with kinks ($|\varphi|$, $|\dot\varphi|$) should override it with the one-sided
    /// analytic derivative.
    fn phi_ddot_gradient(&self, phi: f64, phi_dot: f64) -> (f64, f64) {
        let cbrt_eps = f64::EPSILON.cbrt();
        let h1 = cbrt_eps * phi.abs().max(1e-3);
        let h2 = cbrt_eps * phi_dot.abs().max(1e-3);
        let d_phi = (self.phi_ddot(phi + h1, phi_dot) - self.phi_ddot(phi - h1, phi_dot)) / (2.0 * h1);
        let d_rate = (self.phi_ddot(phi, phi_dot + h2) - self.phi_ddot(phi, phi_dot - h2)) / (2.0 * h2);
        (d_phi, d_rate)
    }
}

/// Which sideslip/gravity kinematics the equations of motion use.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Kinematics {
    /// The paper's small-angle forms: $\beta = \varphi\sin\alpha_s$ (Eq. 4) and
    /// $\bar Y_\varphi\varphi$ in Eq. 12.
    #[default]
    Paper,
    /// Exact forms: $\sin\beta = \sin\alpha_s\sin\varphi$ (free-to-roll about the wind axis,
    /// docs/theory.md §1.2) and $\bar Y_\varphi\sin\varphi$ in Eq. 12 (docs/theory.md §1.3).
    Exact,
}

/// The paper's 1-DOF wing-rock equation, Eq. 5 (docs/theory.md §1.2):
///
/// $$\ddot\varphi = L_0 + L_\beta\beta + \big(L_{p0} + L_{p\beta}|\beta| + L_{pp}|\dot\varphi|\big)\dot\varphi$$
///
/// with $\beta = s\varphi$, $s = \sin\alpha_s$ ([`Kinematics::Paper`], which is exactly Eq. 5:
/// $s L_\beta\varphi + s L_{p\beta}|\varphi|\dot\varphi$), or $\beta = \arcsin(s\sin\varphi)$
/// ([`Kinematics::Exact`]).
///
/// The coefficients are the dimensional derivatives of the nomenclature (docs/theory.md §1.1):
/// `l0` s⁻², `l_beta` s⁻² rad⁻¹, `l_p0` s⁻¹, `l_pbeta` s⁻¹ rad⁻¹, `l_pp` dimensionless.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Eq5Roll {
    /// $L_0 = \bar q S b C_{l_0}/I_{xx}$, s⁻².
    pub l0: f64,
    /// $s = \sin\alpha_s$.
    pub sin_alpha: f64,
    /// $L_\beta = \bar q S b C_{l_\beta}/I_{xx}$, s⁻² rad⁻¹.
    pub l_beta: f64,
    /// $L_{p0} = \bar q S b^2 C_{l_{p0}}/(2 I_{xx} V)$, s⁻¹.
    pub l_p0: f64,
    /// $L_{p\beta} = \bar q S b^2 C_{l_{p\beta}}/(2 I_{xx} V)$, s⁻¹ rad⁻¹.
    pub l_pbeta: f64,
    /// $L_{pp} = \bar q S b^3 C_{l_{pp}}/(4 I_{xx} V^2)$, dimensionless.
    pub l_pp: f64,
    /// Sideslip kinematics.
    pub kinematics: Kinematics,
}

impl Eq5Roll {
    /// The Eq. 5 coefficients of `case` (nomenclature, docs/theory.md §1.1). No validation is done here;
    /// call [`Case::validate_1dof`] first if the case comes from a user.
    pub fn from_case(case: &Case, kinematics: Kinematics) -> Self {
        let dim = DimensionalDerivatives::from_case(case);
        Self {
            l0: dim.l.x0,
            sin_alpha: case.flight.alpha_s.sin(),
            l_beta: dim.l.beta,
            l_p0: dim.l.p0,
            l_pbeta: dim.l.pbeta,
            l_pp: dim.l.pp,
            kinematics,
        }
    }

    /// Sideslip $\beta(\varphi)$ and $d\beta/d\varphi$, rad and rad/rad.
    #[inline]
    fn beta(&self, phi: f64) -> (f64, f64) {
        let s = self.sin_alpha;
        match self.kinematics {
            Kinematics::Paper => (s * phi, s),
            Kinematics::Exact => {
                let (sp, cp) = phi.sin_cos();
                let sb = s * sp;
                // cos β = sqrt(1 − s² sin² φ) > 0 for |s| < 1: no division by zero.
                let cb = (1.0 - sb * sb).sqrt();
                (sb.asin(), s * cp / cb)
            }
        }
    }
}

impl RollModel for Eq5Roll {
    #[inline]
    fn phi_ddot(&self, phi: f64, phi_dot: f64) -> f64 {
        let (beta, _) = self.beta(phi);
        self.l0 + self.l_beta * beta + (self.l_p0 + self.l_pbeta * beta.abs() + self.l_pp * phi_dot.abs()) * phi_dot
    }

    fn phi_ddot_gradient(&self, phi: f64, phi_dot: f64) -> (f64, f64) {
        let (beta, dbeta) = self.beta(phi);
        let d_phi = (self.l_beta + self.l_pbeta * sign(beta) * phi_dot) * dbeta;
        let d_rate = self.l_p0 + self.l_pbeta * beta.abs() + 2.0 * self.l_pp * phi_dot.abs();
        (d_phi, d_rate)
    }
}

/// The polynomial roll models of the wing-rock literature (Nayfeh, Elzebda & Mook; Nguyen):
///
/// $$\ddot\varphi = a_1\varphi + a_2\dot\varphi + a_3\varphi^3 + a_4|\varphi|\dot\varphi
///   + a_5|\dot\varphi|\dot\varphi + a_6\varphi^2\dot\varphi + a_7\varphi\dot\varphi^2$$
///
/// Field names spell the monomial; units make each term rad/s².
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct PolynomialRoll {
    /// $a_1$, s⁻² (stiffness; $a_1 < 0$ restores).
    pub phi: f64,
    /// $a_2$, s⁻¹ (linear damping; $a_2 > 0$ destabilises).
    pub phi_dot: f64,
    /// $a_3$, s⁻² rad⁻².
    pub phi3: f64,
    /// $a_4$, s⁻¹ rad⁻¹.
    pub absphi_phidot: f64,
    /// $a_5$, rad⁻¹.
    pub absphidot_phidot: f64,
    /// $a_6$, s⁻¹ rad⁻².
    pub phi2_phidot: f64,
    /// $a_7$, rad⁻¹.
    pub phi_phidot2: f64,
}

impl PolynomialRoll {
    /// The Nayfeh–Elzebda–Mook form of the literature in its own nondimensional time
    /// $\tau = t/T$:
    ///
    /// $$\varphi'' = C_1 C_l - C_2\varphi',\qquad
    ///   C_l = a_1\varphi + a_2\varphi' + a_3\varphi^3 + a_4\varphi^2\varphi' + a_5\varphi\varphi'^2,$$
    ///
    /// as a model in the time $t$ with `time_unit` $T$ (seconds per unit of $\tau$; 1 keeps the
    /// model's own time): since $d/dt = T^{-1}d/d\tau$, a term in $\varphi'^k$ gains $T^{k-2}$.
    /// `a` is $[a_1, \dots, a_5]$.
    pub fn literature(a: [f64; 5], c1: f64, c2: f64, time_unit: f64) -> Self {
        let t = time_unit;
        Self {
            phi: c1 * a[0] / (t * t),
            phi_dot: (c1 * a[1] - c2) / t,
            phi3: c1 * a[2] / (t * t),
            phi2_phidot: c1 * a[3] / t,
            phi_phidot2: c1 * a[4],
            ..Default::default()
        }
    }
}

impl RollModel for PolynomialRoll {
    #[inline]
    fn phi_ddot(&self, phi: f64, phi_dot: f64) -> f64 {
        self.phi * phi
            + self.phi_dot * phi_dot
            + self.phi3 * phi * phi * phi
            + self.absphi_phidot * phi.abs() * phi_dot
            + self.absphidot_phidot * phi_dot.abs() * phi_dot
            + self.phi2_phidot * phi * phi * phi_dot
            + self.phi_phidot2 * phi * phi_dot * phi_dot
    }

    fn phi_ddot_gradient(&self, phi: f64, phi_dot: f64) -> (f64, f64) {
        let d_phi = self.phi
            + 3.0 * self.phi3 * phi * phi
            + self.absphi_phidot * sign(phi) * phi_dot
            + 2.0 * self.phi2_phidot * phi * phi_dot
            + self.phi_phidot2 * phi_dot * phi_dot;
        let d_rate = self.phi_dot
            + self.absphi_phidot * phi.abs()
            + 2.0 * self.absphidot_phidot * phi_dot.abs()
            + self.phi2_phidot * phi * phi
            + 2.0 * self.phi_phidot2 * phi * phi_dot;
        (d_phi, d_rate)
    }
}

/// The 3-DOF sideslip–roll–yaw model, Eqs. 12–14 (docs/theory.md §1.3), with $p = \dot\varphi$ (Eq. 10)
/// and $r = \dot\psi\cos\alpha_s$ (Eq. 11) already folded into the barred derivatives (Eq. 15):
///
/// $$\dot\beta = \bar Y_0 + \bar Y_\beta\beta + \bar Y_p\dot\varphi + \bar Y_r\dot\psi + \bar Y_\varphi\varphi \qquad (12)$$
/// $$\ddot\varphi = \bar L_0 + \bar L_\beta\beta + (\bar L_{p0} + \bar L_{p\beta}|\beta| + \bar L_{pp}|\dot\varphi|)\dot\varphi + \bar L_r\dot\psi \qquad (13)$$
/// $$\ddot\psi = \bar N_0 + \bar N_\beta\beta + (\bar N_{p0} + \bar N_{p\beta}|\beta| + \bar N_{pp}|\dot\varphi|)\dot\varphi + \bar N_r\dot\psi \qquad (14)$$
///
/// [`Kinematics::Exact`] replaces $\bar Y_\varphi\varphi$ by $\bar Y_\varphi\sin\varphi$
/// (docs/theory.md §1.3). Full state $y = [\beta, \varphi, p, \psi, \dot\psi]$ (rad, rad, rad/s, rad,
/// rad/s). Nothing depends on $\psi$, so the dynamics live on the reduced state
/// $z = [\beta, \varphi, p, \dot\psi]$ ([`ThreeDof::rhs_reduced`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ThreeDof {
    /// The coefficients of Eqs. 12–14 (Eq. 15).
    pub barred: BarredDerivatives,
    /// Gravity kinematics of Eq. 12.
    pub kinematics: Kinematics,
}

impl ThreeDof {
    /// The barred derivatives of `case` (Eq. 15). No validation is done here; call
    /// [`Case::validate_3dof`] first if the case comes from a user.
    pub fn from_case(case: &Case, kinematics: Kinematics) -> Self {
        Self {
            barred: BarredDerivatives::from_case(case),
            kinematics,
        }
    }

    /// Time derivative of the full state $y = [\beta, \varphi, p, \psi, \dot\psi]$, Eqs. 12–14.
    #[inline]
    pub fn rhs(&self, y: &[f64; 5]) -> [f64; 5] {
        let z = self.rhs_reduced(&[y[0], y[1], y[2], y[4]]);
        [z[0], z[1], z[2], y[4], z[3]]
    }

    /// Time derivative of the reduced state $z = [\beta, \varphi, p, \dot\psi]$, Eqs. 12–14.
    #[inline]
    pub fn rhs_reduced(&self, z: &[f64; 4]) -> [f64; 4] {
        let b = &self.barred;
        let [beta, phi, p, psi_dot] = *z;
        let gravity = match self.kinematics {
            Kinematics::Paper => phi,
            Kinematics::Exact => phi.sin(),
        };
        let beta_dot = b.y0 + b.y_beta * beta + b.y_p * p + b.y_r * psi_dot + b.y_phi * gravity;
        let l = &b.l;
        let n = &b.n;
        let p_dot = l.x0 + l.beta * beta + (l.p0 + l.pbeta * beta.abs() + l.pp * p.abs()) * p + l.r * psi_dot;
        let r_dot = n.x0 + n.beta * beta + (n.p0 + n.pbeta * beta.abs() + n.pp * p.abs()) * p + n.r * psi_dot;
        [beta_dot, p, p_dot, r_dot]
    }

    /// Jacobian $\partial\dot z/\partial z$ of [`ThreeDof::rhs_reduced`], row-major
    /// (`jac[i][j]` = $\partial\dot z_i/\partial z_j$). At $\beta = 0$ or $p = 0$ the one-sided
    /// derivative with $\operatorname{sign}(0) = 0$ is used (the vector field is continuous there,
    /// so the kink needs no correction in the variational equations).
    pub fn jacobian_reduced(&self, z: &[f64; 4]) -> [[f64; 4]; 4] {
        let b = &self.barred;
        let [beta, phi, p, _] = *z;
        let dgrav = match self.kinematics {
            Kinematics::Paper => 1.0,
            Kinematics::Exact => phi.cos(),
        };
        let (l, n) = (&b.l, &b.n);
        let sb = sign(beta);
        [
            [b.y_beta, b.y_phi * dgrav, b.y_p, b.y_r],
            [0.0, 0.0, 1.0, 0.0],
            [
                l.beta + l.pbeta * sb * p,
                0.0,
                l.p0 + l.pbeta * beta.abs() + 2.0 * l.pp * p.abs(),
                l.r,
            ],
            [
                n.beta + n.pbeta * sb * p,
                0.0,
                n.p0 + n.pbeta * beta.abs() + 2.0 * n.pp * p.abs(),
                n.r,
            ],
        ]
    }
}

/// The lateral equations of motion on the reduced state $z = [\beta, \varphi, p, \dot\psi]$
/// (rad, rad, rad/s, rad/s): what the 3-DOF shooting of [`crate::shooting`] integrates. The
/// paper's Eqs. 12–14 ([`ThreeDof`]) are one; an aerodynamic model used directly is another
/// (`wingrock_solver::QuasiSteadyLateral`).
pub trait LateralModel: Sync {
    /// $\dot z$.
    fn rhs_reduced(&self, z: &[f64; 4]) -> [f64; 4];

    /// $\partial\dot z/\partial z$, row-major. The default is a central difference with a step
    /// of $\epsilon^{1/3}\max(|z_j|, 10^{-3})$ per coordinate (truncation and round-off balance
    /// there, about 1e-10 relative for a smooth field), as [`RollModel`]'s default.
    fn jacobian_reduced(&self, z: &[f64; 4]) -> [[f64; 4]; 4] {
        let cbrt_eps = f64::EPSILON.cbrt();
        let mut jac = [[0.0; 4]; 4];
        for j in 0..4 {
            let h = cbrt_eps * z[j].abs().max(1e-3);
            let (mut up, mut dn) = (*z, *z);
            up[j] += h;
            dn[j] -= h;
            let (fu, fd) = (self.rhs_reduced(&up), self.rhs_reduced(&dn));
            for i in 0..4 {
                jac[i][j] = (fu[i] - fd[i]) / (2.0 * h);
            }
        }
        jac
    }

    /// $\bar Y_p$, the in-phase sideslip per rad of roll of Eq. 12 with $H = 0$: the start guess
    /// $\beta = \bar Y_p\varphi$ of the shooting.
    fn sideslip_per_roll(&self) -> f64;

    /// $\bar Y_\varphi = (g/V)\cos\theta$, 1/s; zero makes $\varphi$ a neutral coordinate.
    fn gravity_term(&self) -> f64;
}

impl LateralModel for ThreeDof {
    fn rhs_reduced(&self, z: &[f64; 4]) -> [f64; 4] {
        ThreeDof::rhs_reduced(self, z)
    }
    fn jacobian_reduced(&self, z: &[f64; 4]) -> [[f64; 4]; 4] {
        ThreeDof::jacobian_reduced(self, z)
    }
    fn sideslip_per_roll(&self) -> f64 {
        self.barred.y_p
    }
    fn gravity_term(&self) -> f64 {
        self.barred.y_phi
    }
}

/// sign(x) with sign(0) = 0 (the derivative of |x| away from the kink, averaged at it).
#[inline]
fn sign(x: f64) -> f64 {
    if x > 0.0 {
        1.0
    } else if x < 0.0 {
        -1.0
    } else {
        0.0
    }
}
