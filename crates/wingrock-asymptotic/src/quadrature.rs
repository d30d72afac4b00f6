//! 16-node Gauss–Legendre quadrature and the piecewise cycle integrals of docs/theory.md §2.1.
//!
//! The averaged integrands of the wing-rock models contain $|\varphi|$ and $|\dot\varphi|$,
//! whose kinks sit at known angles of the cycle ($\theta = k\pi/2$, and where
//! $\varphi_{eq} + a\cos\theta = 0$). Between kinks the integrand is analytic (trigonometric
//! polynomials for Eq. 5 and the polynomial models), so a Gauss rule per piece converges
//! super-exponentially: the 16-node error bound $(b-a)^{33}(16!)^4/[33\,(32!)^3]\max|f^{(32)}|$
//! is about $10^{-48}k^{32}$ for $\cos k\theta$ on a quarter cycle, below $10^{-19}$ for the
//! harmonics $k \le 8$ these models produce, i.e. exact to rounding.

use crate::error::AsymptoticError;

/// The positive abscissae $x_i$ and weights $w_i$ of the 16-point Gauss–Legendre rule on
/// $[-1, 1]$ (the rule is symmetric: $\pm x_i$ share $w_i$). Computed with 50-digit Newton
/// iteration on $P_{16}$ and rounded to the nearest `f64`; the rule integrates polynomials of degree $\le 31$ exactly.
pub const GAUSS_LEGENDRE_16: [(f64, f64); 8] = [
    (0.09501250983763744, 0.1894506104550685),
    (0.2816035507792589, 0.18260341504492358),
    (0.45801677765722737, 0.16915651939500254),
    (0.6178762444026438, 0.14959598881657674),
    (0.755404408355003, 0.12462897125553388),
    (0.8656312023878318, 0.09515851168249279),
    (0.9445750230732326, 0.062253523938647894),
    (0.9894009349916499, 0.027152459411754096),
];

/// $\int_a^b f(x)\,dx$ by the 16-point Gauss–Legendre rule.
pub fn gauss_legendre(mut f: impl FnMut(f64) -> f64, a: f64, b: f64) -> f64 {
    let (mid, half) = (0.5 * (a + b), 0.5 * (b - a));
    let mut sum = 0.0;
    for &(x, w) in &GAUSS_LEGENDRE_16 {
        sum += w * (f(mid - half * x) + f(mid + half * x));
    }
    sum * half
}

/// Sub-intervals of each smooth piece in [`first_harmonic`]: 16 nodes on a sub-interval of at
/// most π/4 integrate the low harmonics (and entire functions such as $\sin(A\cos\theta)$) to
/// rounding.
const FIRST_HARMONIC_SUBPANELS: usize = 8;

/// First-harmonic Fourier coefficients of a $2\pi$-periodic $g$:
/// $$a_1 = \frac1\pi\int_0^{2\pi} g(\theta)\cos\theta\,d\theta,\qquad
///   b_1 = \frac1\pi\int_0^{2\pi} g(\theta)\sin\theta\,d\theta,$$
/// integrated piecewise between `breaks` (the angles where $g$ has kinks, any values; they are
/// reduced to $[0, 2\pi)$), with the 16-point rule on sub-intervals of each smooth piece.
/// Returns $(a_1, b_1)$; $(1/\pi)\int g\,e^{-i\theta}d\theta = a_1 - i b_1$.
pub fn first_harmonic(g: impl Fn(f64) -> f64, breaks: &[f64]) -> (f64, f64) {
    let two_pi = 2.0 * std::f64::consts::PI;
    let mut knots: Vec<f64> = breaks.iter().map(|t| t.rem_euclid(two_pi)).collect();
    knots.push(0.0);
    knots.push(two_pi);
    knots.sort_by(f64::total_cmp);
    let (mut a1, mut b1) = (0.0, 0.0);
    for piece in knots.windows(2) {
        let h = (piece[1] - piece[0]) / FIRST_HARMONIC_SUBPANELS as f64;
        for k in 0..FIRST_HARMONIC_SUBPANELS {
            let (lo, hi) = (piece[0] + k as f64 * h, piece[0] + (k + 1) as f64 * h);
            a1 += gauss_legendre(|t| g(t) * t.cos(), lo, hi);
            b1 += gauss_legendre(|t| g(t) * t.sin(), lo, hi);
        }
    }
    (a1 / std::f64::consts::PI, b1 / std::f64::consts::PI)
}

/// $\int f(\theta)\,d\theta$ of a vector-valued, fallible integrand over consecutive pieces
/// `[breaks[i], breaks[i+1]]`, 16 Gauss nodes per piece. `breaks` must be sorted.
pub(crate) fn integrate_pieces<const K: usize>(
    breaks: &[f64],
    mut f: impl FnMut(f64) -> Result<[f64; K], AsymptoticError>,
) -> Result<[f64; K], AsymptoticError> {
    let mut total = [0.0; K];
    for piece in breaks.windows(2) {
        let (a, b) = (piece[0], piece[1]);
        if b <= a {
            continue;
        }
        let (mid, half) = (0.5 * (a + b), 0.5 * (b - a));
        let mut sum = [0.0; K];
        for &(x, w) in &GAUSS_LEGENDRE_16 {
            let lo = f(mid - half * x)?;
            let hi = f(mid + half * x)?;
            for k in 0..K {
                sum[k] += w * (lo[k] + hi[k]);
            }
        }
        for k in 0..K {
            total[k] += sum[k] * half;
        }
    }
    Ok(total)
}

/// The kink angles of one cycle $\theta \in [0, 2\pi]$ of $\varphi = m + a\cos\theta$,
/// $\dot\varphi = -a\omega\sin\theta$: the quarter points $k\pi/2$ ($\dot\varphi = 0$ at $0, \pi$;
/// $\varphi = 0$ there when $m = 0$) and, when $|m| < a$, the two roots of $m + a\cos\theta = 0$.
/// Sorted, first 0 and last $2\pi$.
pub(crate) fn cycle_breaks(m: f64, a: f64) -> Vec<f64> {
    use std::f64::consts::{FRAC_PI_2, PI, TAU};
    let mut breaks = vec![0.0, FRAC_PI_2, PI, 3.0 * FRAC_PI_2, TAU];
    if m != 0.0 && m.abs() < a {
        let theta = (-m / a).acos();
        breaks.push(theta);
        breaks.push(TAU - theta);
    }
    breaks.sort_by(f64::total_cmp);
    breaks
}
