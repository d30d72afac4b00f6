//! Linear stability of the trim: the onset of wing rock (docs/theory.md §5.2).
//!
//! The true onset is where an eigenvalue pair of the linearization crosses the imaginary axis
//! (a Hopf bifurcation). For the 3-DOF model that is the 4×4 system on $(\beta, \varphi, p,
//! \dot\psi)$ of Eqs. 12–14 linearized about the origin (ψ itself does not appear in the
//! equations, so its zero eigenvalue is left out):
//!
//! $$\frac{d}{dt}\begin{pmatrix}\beta\\ \varphi\\ p\\ \dot\psi\end{pmatrix} =
//! \begin{pmatrix}\bar Y_\beta & \bar Y_\varphi & \bar Y_p & \bar Y_r\\ 0 & 0 & 1 & 0\\
//! \bar L_\beta & 0 & \bar L_{p0} & \bar L_r\\ \bar N_\beta & 0 & \bar N_{p0} & \bar N_r\end{pmatrix}
//! \begin{pmatrix}\beta\\ \varphi\\ p\\ \dot\psi\end{pmatrix}$$
//!
//! The paper's onset $P_0 = 0$ is not this crossing, because Eqs. 19–22 drop $\bar Y_\beta$,
//! $\bar Y_\varphi$ and $\bar N_\beta$; harmonic balance reproduces it exactly (docs/theory.md §2.5).
//!
//! For the 1-DOF model the 2×2 on $(\varphi, \dot\varphi)$ about the equilibrium $\varphi_{eq}$
//! ($\varphi_{eq} \ne 0$ when $C_{l_0} \ne 0$).

use crate::error::SolverError;
use crate::outcome::LinearStability;
use nalgebra::Matrix4;
use nalgebra::linalg::Schur;
use wingrock_dynamics::{BarredDerivatives, LateralModel, RollModel};

/// The 4×4 linearization of Eqs. 12–14 on $(\beta, \varphi, p, \dot\psi)$ (rad, rad, rad/s, rad/s).
pub fn lateral_matrix(b: &BarredDerivatives) -> Matrix4<f64> {
    Matrix4::new(
        b.y_beta, b.y_phi, b.y_p, b.y_r, //
        0.0, 0.0, 1.0, 0.0, //
        b.l.beta, 0.0, b.l.p0, b.l.r, //
        b.n.beta, 0.0, b.n.p0, b.n.r,
    )
}

/// Cap on the shifted-QR iterations of the 4×4 real Schur decomposition behind
/// [`lateral_eigenvalues`]. Francis' double-shift QR deflates a 4×4 in about 2–3 iterations per
/// eigenvalue (Golub & Van Loan §7.5.6: ~2 per eigenvalue on average), so ten or so suffice
/// for every valid case; 1000 is two orders of magnitude of margin and still costs well under
/// a millisecond. Without a cap nalgebra iterates forever on a matrix whose entries span ~300
/// decades (issue 13: `Cn_beta = 1e308`).
pub const EIGEN_MAX_ITERATIONS: usize = 1000;

/// Names of the entries of [`lateral_matrix`], row-major, as the user's derivatives enter them.
const LATERAL_ENTRY_NAMES: [[&str; 4]; 4] = [
    [
        "Y_beta (from CY_beta)",
        "Y_phi (from gravity, speed, theta_deg)",
        "Y_p (from CY_p)",
        "Y_r (from CY_r)",
    ],
    ["", "", "", ""],
    [
        "L_beta (from Cl_beta, Cn_beta)",
        "",
        "L_p0 (from Cl_p0, Cn_p0)",
        "L_r (from Cl_r, Cn_r)",
    ],
    [
        "N_beta (from Cl_beta, Cn_beta)",
        "",
        "N_p0 (from Cl_p0, Cn_p0)",
        "N_r (from Cl_r, Cn_r)",
    ],
];

/// Eigenvalues of [`lateral_matrix`] (re, im), 1/s.
///
/// Fails with [`SolverError::NonFiniteLinearization`] when an entry overflowed (e.g. a
/// derivative near `f64::MAX` times q̄Sb/I), and with [`SolverError::EigenvaluesNotConverged`]
/// after [`EIGEN_MAX_ITERATIONS`] QR iterations: never a number from an unconverged
/// decomposition, never an open-ended loop.
pub fn lateral_eigenvalues(b: &BarredDerivatives) -> Result<Vec<(f64, f64)>, SolverError> {
    matrix_eigenvalues(lateral_matrix(b), &LATERAL_ENTRY_NAMES)
}

fn matrix_eigenvalues(m: Matrix4<f64>, names: &[[&'static str; 4]; 4]) -> Result<Vec<(f64, f64)>, SolverError> {
    for i in 0..4 {
        for k in 0..4 {
            let v = m[(i, k)];
            if !v.is_finite() {
                return Err(SolverError::NonFiniteLinearization {
                    entry: names[i][k],
                    value: v,
                });
            }
        }
    }
    let schur = Schur::try_new(m, f64::EPSILON, EIGEN_MAX_ITERATIONS).ok_or(SolverError::EigenvaluesNotConverged {
        max_iterations: EIGEN_MAX_ITERATIONS,
        largest_entry: m.amax(),
    })?;
    let eig: Vec<(f64, f64)> = schur.complex_eigenvalues().iter().map(|z| (z.re, z.im)).collect();
    // A converged decomposition of a finite matrix can still overflow in the 2×2 blocks'
    // discriminants; an infinite eigenvalue is no answer either.
    if eig.iter().any(|&(re, im)| !(re.is_finite() && im.is_finite())) {
        return Err(SolverError::EigenvaluesNotConverged {
            max_iterations: EIGEN_MAX_ITERATIONS,
            largest_entry: m.amax(),
        });
    }
    Ok(eig)
}

/// Linear stability of the origin of any [`LateralModel`] from its Jacobian at $z = 0$ (the
/// 4×4 of [`lateral_matrix`] for [`wingrock_dynamics::ThreeDof`]); the errors of
/// [`lateral_eigenvalues`].
pub fn linear_stability_lateral<M: LateralModel + ?Sized>(model: &M) -> Result<LinearStability, SolverError> {
    let j = model.jacobian_reduced(&[0.0; 4]);
    let m = Matrix4::from_fn(|i, k| j[i][k]);
    matrix_eigenvalues(m, &LATERAL_ENTRY_NAMES).map(LinearStability::from_eigenvalues)
}

/// Linear stability of the 3-DOF origin (the 4×4 eigenvalues); the errors of
/// [`lateral_eigenvalues`].
pub fn linear_stability_3dof(b: &BarredDerivatives) -> Result<LinearStability, SolverError> {
    lateral_eigenvalues(b).map(LinearStability::from_eigenvalues)
}

/// Linear stability of a 1-DOF roll model $\ddot\varphi = F(\varphi, \dot\varphi)$ about its
/// equilibrium $F(\varphi_{eq}, 0) = 0$, found by Newton's method from `phi_guess` (rad).
///
/// With $k = \partial F/\partial\varphi$ and $c = \partial F/\partial\dot\varphi$ at
/// $(\varphi_{eq}, 0)$ the eigenvalues are $\lambda = c/2 \pm\sqrt{c^2/4 + k}$. For Eq. 5,
/// $k = \sin\alpha_s L_\beta$ and $c = L_{p0} + \sin\alpha_s L_{p\beta}|\varphi_{eq}|$.
///
/// Returns $\varphi_{eq}$ (rad) and the stability, or [`SolverError::NoEquilibrium`].
pub fn linear_stability_roll<M: RollModel>(model: &M, phi_guess: f64) -> Result<(f64, LinearStability), SolverError> {
    let f = |phi: f64| model.phi_ddot(phi, 0.0);
    let slope = |phi: f64| {
        // Central difference; F(·, 0) is smooth (the |·| terms multiply φ̇ = 0).
        let h = 1e-6 * (1.0 + phi.abs());
        (f(phi + h) - f(phi - h)) / (2.0 * h)
    };
    let mut phi = phi_guess;
    let mut converged = false;
    let mut iterations = 0;
    for k in 1..=50 {
        iterations = k;
        let step = f(phi) / slope(phi);
        if !step.is_finite() {
            break;
        }
        phi -= step;
        if step.abs() <= 1e-14 * (1.0 + phi.abs()) {
            converged = true;
            break;
        }
    }
    let residual = f(phi).abs();
    // The last Newton step was at rounding level; the residual must be too (relative to the
    // stiffness times the angle scale).
    if !converged || !phi.is_finite() || residual > 1e-9 * (1.0 + slope(phi).abs()) {
        return Err(SolverError::NoEquilibrium {
            phi_guess,
            iterations,
            residual,
        });
    }
    let stiffness = slope(phi);
    // The damping term c(φ)φ̇ + L_pp|φ̇|φ̇ has slope c at φ̇ = 0; the central difference removes
    // the odd part and leaves an O(h) error from the |φ̇| term, negligible at h = 1e-7.
    let hd = 1e-7;
    let damping = (model.phi_ddot(phi, hd) - model.phi_ddot(phi, -hd)) / (2.0 * hd);
    let disc = 0.25 * damping * damping + stiffness;
    let eigenvalues = if disc >= 0.0 {
        let r = disc.sqrt();
        vec![(0.5 * damping + r, 0.0), (0.5 * damping - r, 0.0)]
    } else {
        let w = (-disc).sqrt();
        vec![(0.5 * damping, w), (0.5 * damping, -w)]
    };
    Ok((phi, LinearStability::from_eigenvalues(eigenvalues)))
}
