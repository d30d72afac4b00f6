//! Real roots of a real polynomial of low degree (the cubic in Ω of docs/theory.md §2.4).
//!
//! Why not the companion matrix: its eigenvalues are accurate, but deciding which of them are
//! real needs a threshold on the imaginary part, and a near-double root (a fold of limit cycles)
//! comes out as a complex pair with an imaginary part of order √ε. Here the real axis is split at
//! the critical points (the real roots of the derivative, found recursively; for a cubic that is
//! a quadratic) into pieces on which the polynomial is monotone. Each piece holds at most one
//! root, bracketed by a sign change and refined by safeguarded Newton–bisection to full
//! precision; a critical point where the polynomial vanishes to rounding is a double root.

/// Relative size below which a leading coefficient is treated as zero (trimmed): the
/// coefficients are computed with a few roundings, so anything at this level is noise.
const TRIM_RELATIVE: f64 = 1e-13;

/// Evaluate $p(x) = \sum_k c_k x^k$ (ascending coefficients) and $p'(x)$ by Horner's rule.
pub(crate) fn eval(c: &[f64], x: f64) -> (f64, f64) {
    let mut p = 0.0;
    let mut dp = 0.0;
    for &ck in c.iter().rev() {
        dp = dp * x + p;
        p = p * x + ck;
    }
    (p, dp)
}

/// $\sum_k |c_k||x|^k$: the size of the terms, the scale of the rounding error of `eval`.
fn magnitude(c: &[f64], x: f64) -> f64 {
    c.iter().rev().fold(0.0, |acc, &ck| acc * x.abs() + ck.abs())
}

/// Drop leading coefficients that are zero relative to the largest one.
pub(crate) fn trim(c: &[f64]) -> &[f64] {
    let max = c.iter().fold(0.0_f64, |m, &v| m.max(v.abs()));
    let mut n = c.len();
    while n > 0 && c[n - 1].abs() <= TRIM_RELATIVE * max {
        n -= 1;
    }
    &c[..n]
}

/// Every real root of $\sum_k c_k x^k$ (ascending coefficients), sorted, a multiple root once.
///
/// Leading coefficients that are zero relative to the largest are trimmed first (a cubic with
/// $p_3 = 0$ is solved as the quadratic it is). The zero polynomial and nonzero constants have
/// no roots. Non-finite coefficients give no roots.
pub(crate) fn real_roots(c: &[f64]) -> Vec<f64> {
    if c.iter().any(|v| !v.is_finite()) {
        return Vec::new();
    }
    let c = trim(c);
    let n = c.len();
    if n <= 1 {
        return Vec::new();
    }
    if n == 2 {
        return vec![-c[0] / c[1]];
    }
    let lead = c[n - 1];
    // Cauchy's bound: every root satisfies |x| < 1 + max |c_k / c_n|.
    let bound = 1.0 + c[..n - 1].iter().fold(0.0_f64, |m, &v| m.max((v / lead).abs()));
    let derivative: Vec<f64> = c.iter().enumerate().skip(1).map(|(k, &ck)| k as f64 * ck).collect();
    let critical: Vec<f64> = real_roots(&derivative)
        .into_iter()
        .filter(|x| x.abs() < bound)
        .collect();

    let mut knots = Vec::with_capacity(critical.len() + 2);
    knots.push(-bound);
    knots.extend_from_slice(&critical);
    knots.push(bound);
    // A critical point where p vanishes to rounding is a multiple root; its value is set to
    // exactly zero so that the rounding noise there does not fake a sign change next to it.
    let values: Vec<f64> = knots
        .iter()
        .map(|&x| {
            let (p, _) = eval(c, x);
            if p.abs() <= 8.0 * f64::EPSILON * magnitude(c, x) {
                0.0
            } else {
                p
            }
        })
        .collect();
    let mut roots: Vec<f64> = knots
        .iter()
        .zip(&values)
        .filter(|&(_, &p)| p == 0.0)
        .map(|(&x, _)| x)
        .collect();
    for (w, v) in knots.windows(2).zip(values.windows(2)) {
        if v[0] != 0.0 && v[1] != 0.0 && v[0].signum() != v[1].signum() {
            roots.push(refine(c, w[0], w[1], v[0]));
        }
    }
    roots.sort_by(f64::total_cmp);
    roots.dedup_by(|x, y| (*x - *y).abs() <= 4.0 * f64::EPSILON * x.abs().max(y.abs()).max(f64::MIN_POSITIVE));
    roots
}

/// Safeguarded Newton–bisection on a bracket [a, b] with a sign change (p(a) = pa).
fn refine(c: &[f64], mut a: f64, mut b: f64, pa: f64) -> f64 {
    let sa = pa.signum();
    let mut x = 0.5 * (a + b);
    for _ in 0..200 {
        let (p, dp) = eval(c, x);
        if p == 0.0 {
            return x;
        }
        if p.signum() == sa {
            a = x;
        } else {
            b = x;
        }
        let newton = x - p / dp;
        let next = if dp != 0.0 && newton > a.min(b) && newton < a.max(b) {
            newton
        } else {
            0.5 * (a + b)
        };
        if (next - x).abs() <= 2.0 * f64::EPSILON * x.abs() || (b - a).abs() <= 2.0 * f64::EPSILON * x.abs() {
            return next;
        }
        x = next;
    }
    x
}

#[cfg(test)]
mod tests {
    use super::*;

    fn from_roots(r: &[f64], lead: f64) -> Vec<f64> {
        // ascending coefficients of lead * Π (x - r_i)
        let mut c = vec![lead];
        for &ri in r {
            let mut next = vec![0.0; c.len() + 1];
            for (k, &ck) in c.iter().enumerate() {
                next[k + 1] += ck;
                next[k] -= ri * ck;
            }
            c = next;
        }
        c
    }

    #[test]
    fn three_distinct_roots() {
        let c = from_roots(&[-2.0, 0.5, 3.0], 1.7);
        let r = real_roots(&c);
        assert_eq!(r.len(), 3);
        // Well-separated simple roots of a well-scaled cubic: a few ulps.
        for (got, want) in r.iter().zip([-2.0, 0.5, 3.0]) {
            assert!((got - want).abs() < 1e-14, "{got} vs {want}");
        }
    }

    #[test]
    fn one_real_root_and_a_complex_pair() {
        // (x - 1.5)(x² + 1)
        let c = [-1.5, 1.0, -1.5, 1.0];
        let r = real_roots(&c);
        assert_eq!(r.len(), 1);
        assert!((r[0] - 1.5).abs() < 1e-14);
    }

    #[test]
    fn leading_zero_is_trimmed() {
        // 0 x³ + (x - 1)(x - 4)
        let c = [4.0, -5.0, 1.0, 0.0];
        let r = real_roots(&c);
        assert_eq!(r, vec![1.0, 4.0]);
    }

    #[test]
    fn double_root_found_once() {
        // (x - 2)² (x + 1): a fold of cycles; a double root is only accurate to √ε.
        let c = from_roots(&[2.0, 2.0, -1.0], 1.0);
        let r = real_roots(&c);
        assert_eq!(r.len(), 2, "{r:?}");
        assert!((r[0] + 1.0).abs() < 1e-14);
        assert!((r[1] - 2.0).abs() < 1e-7);
    }

    #[test]
    fn degenerate_inputs() {
        assert!(real_roots(&[]).is_empty());
        assert!(real_roots(&[0.0, 0.0]).is_empty());
        assert!(real_roots(&[3.0]).is_empty());
        assert!(real_roots(&[1.0, f64::NAN]).is_empty());
        assert_eq!(real_roots(&[-3.0, 2.0]), vec![1.5]);
    }

    #[test]
    fn widely_scaled_roots() {
        // Roots spanning six decades, as Ω in rad/s can against a small spurious root.
        let c = from_roots(&[1e-3, 1.0, 1e3], 2.0);
        let r = real_roots(&c);
        assert_eq!(r.len(), 3);
        for (got, want) in r.iter().zip([1e-3, 1.0, 1e3]) {
            // Relative accuracy of simple roots: a few ulps times the condition number (~1).
            assert!(((got - want) / want).abs() < 1e-12, "{got} vs {want}");
        }
    }
}
