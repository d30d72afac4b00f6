//! An independent solution of the first-harmonic balance HB1 (docs/theory.md §2.5), written
//! from the equations and the nomenclature (§1.1, Eq. 15) with nothing of the solver or the
//! dynamics crate but the input struct: the expected value of the 3-DOF sweep test.
//!
//! Unknowns $x = (\omega, A, \mathrm{Re}\,b, \mathrm{Im}\,b, \mathrm{Re}\,s, \mathrm{Im}\,s)$ with
//! $\varphi = A\cos\omega t$, $\beta = A\,\mathrm{Re}(be^{i\omega t})$, $\psi = A\,\mathrm{Re}(se^{i\omega t})$;
//! the six real equations are the real and imaginary parts of
//!
//! $$i\omega b = \bar Y_\beta b + i\omega\bar Y_p + i\omega\bar Y_r s + \bar Y_\varphi,$$
//! $$-\omega^2 = \bar L_\beta b + i\omega\bar L_{p0} + \bar L_{p\beta}n_1 + \bar L_{pp}n_2 + i\omega\bar L_r s,$$
//! $$-\omega^2 s = \bar N_\beta b + i\omega\bar N_{p0} + \bar N_{p\beta}n_1 + \bar N_{pp}n_2 + i\omega\bar N_r s,$$
//!
//! $n_1 = i\omega(2A|b|/\pi)(1 - e^{2i\arg b}/3)$, $n_2 = i\omega(8A\omega/3\pi)$, solved by
//! Newton with a central-difference Jacobian and step halving.

use std::f64::consts::PI;
use wingrock_dynamics::Case;

#[derive(Clone, Copy, Debug)]
struct C(f64, f64);

impl C {
    fn add(self, o: C) -> C {
        C(self.0 + o.0, self.1 + o.1)
    }
    fn mul(self, o: C) -> C {
        C(self.0 * o.0 - self.1 * o.1, self.0 * o.1 + self.1 * o.0)
    }
    fn scale(self, k: f64) -> C {
        C(self.0 * k, self.1 * k)
    }
    fn abs(self) -> f64 {
        self.0.hypot(self.1)
    }
}

/// The barred derivatives of Eq. 15 for the lateral set, from the nomenclature of §1.1.
struct Barred {
    y: [f64; 4], // Ȳ_β, Ȳ_p, Ȳ_r, Ȳ_φ
    l: [f64; 5], // L̄_β, L̄_p0, L̄_pβ, L̄_pp, L̄_r
    n: [f64; 5], // N̄_β, N̄_p0, N̄_pβ, N̄_pp, N̄_r
}

fn barred(case: &Case) -> Barred {
    let (f, m, r, d) = (&case.flight, &case.mass, &case.reference, &case.derivatives);
    let (v, b, s_ref) = (f.speed, r.span, r.area);
    let q = 0.5 * f.density * v * v;
    let (sa, ca) = f.alpha_s.sin_cos();
    // Per unit of the derivative: β, p0 and pβ (rate over 2V), pp (rate squared), r (with cos α).
    let scales = |inertia: f64| {
        let k = q * s_ref * b / inertia;
        [
            k,
            k * b / (2.0 * v),
            k * b / (2.0 * v),
            k * b * b / (4.0 * v * v),
            k * b / (2.0 * v) * ca,
        ]
    };
    let (kl, kn) = (scales(m.ixx), scales(m.izz));
    let cl = [d.cl_beta, d.cl_p0, d.cl_pbeta, d.cl_pp, d.cl_r];
    let cn = [d.cn_beta, d.cn_p0, d.cn_pbeta, d.cn_pp, d.cn_r];
    let i_bar = 1.0 / (1.0 - m.ixz * m.ixz / (m.ixx * m.izz));
    let mut l = [0.0; 5];
    let mut n = [0.0; 5];
    for k in 0..5 {
        let (lx, nx) = (kl[k] * cl[k], kn[k] * cn[k]);
        l[k] = i_bar * (lx + m.ixz / m.ixx * nx);
        n[k] = i_bar * (m.ixz / m.izz * lx + nx) / ca;
    }
    let ky = q * s_ref / (m.mass * v);
    let (y_p, y_r) = (ky * b / (2.0 * v) * d.cy_p, ky * b / (2.0 * v) * d.cy_r);
    Barred {
        y: [ky * d.cy_beta, y_p + sa, (y_r - ca) * ca, f.gravity / v * f.theta.cos()],
        l,
        n,
    }
}

fn residual(k: &Barred, x: &[f64; 6]) -> [f64; 6] {
    let (w, a) = (x[0], x[1]);
    let (b, s) = (C(x[2], x[3]), C(x[4], x[5]));
    let iw = C(0.0, w);
    let unit = C(b.0 / b.abs(), b.1 / b.abs());
    let n1 = iw
        .mul(C(1.0, 0.0).add(unit.mul(unit).scale(-1.0 / 3.0)))
        .scale(2.0 * a * b.abs() / PI);
    let n2 = iw.scale(8.0 * a * w / (3.0 * PI));
    let [yb, yp, yr, yphi] = k.y;
    let side = iw
        .mul(b)
        .add(b.scale(-yb))
        .add(iw.scale(-yp))
        .add(iw.mul(s).scale(-yr))
        .add(C(-yphi, 0.0));
    let moment = |c: &[f64; 5], lhs: C| {
        lhs.add(b.scale(-c[0]))
            .add(iw.scale(-c[1]))
            .add(n1.scale(-c[2]))
            .add(n2.scale(-c[3]))
            .add(iw.mul(s).scale(-c[4]))
    };
    let roll = moment(&k.l, C(-w * w, 0.0));
    let yaw = moment(&k.n, s.scale(-w * w));
    // Scaled by ω² so that the three balances weigh alike.
    let w2 = w * w;
    [side.0 / w, side.1 / w, roll.0 / w2, roll.1 / w2, yaw.0 / w2, yaw.1 / w2]
}

fn norm(r: &[f64; 6]) -> f64 {
    r.iter().map(|x| x * x).sum::<f64>().sqrt()
}

/// Gaussian elimination with partial pivoting.
// Index loops mirror the row operations of the elimination.
#[allow(clippy::needless_range_loop)]
fn solve(mut m: [[f64; 6]; 6], mut v: [f64; 6]) -> [f64; 6] {
    for c in 0..6 {
        let p = (c..6).max_by(|&i, &j| m[i][c].abs().total_cmp(&m[j][c].abs())).unwrap();
        m.swap(c, p);
        v.swap(c, p);
        for r in c + 1..6 {
            let f = m[r][c] / m[c][c];
            for k in c..6 {
                m[r][k] -= f * m[c][k];
            }
            v[r] -= f * v[c];
        }
    }
    let mut x = [0.0; 6];
    for c in (0..6).rev() {
        x[c] = (v[c] - (c + 1..6).map(|k| m[c][k] * x[k]).sum::<f64>()) / m[c][c];
    }
    x
}

/// The HB1 root reached by Newton from `start`, with its scaled residual.
pub fn hb1_by_hand(case: &Case, start: [f64; 6]) -> ([f64; 6], f64) {
    let k = barred(case);
    let mut x = start;
    let mut r = residual(&k, &x);
    for _ in 0..100 {
        if norm(&r) < 1e-14 {
            break;
        }
        let mut jac = [[0.0; 6]; 6];
        for j in 0..6 {
            let h = 1e-7 * x[j].abs().max(1e-3);
            let (mut xp, mut xm) = (x, x);
            xp[j] += h;
            xm[j] -= h;
            let (rp, rm) = (residual(&k, &xp), residual(&k, &xm));
            for i in 0..6 {
                jac[i][j] = (rp[i] - rm[i]) / (2.0 * h);
            }
        }
        let dx = solve(jac, r.map(|v| -v));
        let mut t = 1.0;
        loop {
            let trial: [f64; 6] = std::array::from_fn(|i| x[i] + t * dx[i]);
            let rt = residual(&k, &trial);
            if norm(&rt) < norm(&r) || t < 1e-6 {
                (x, r) = (trial, rt);
                break;
            }
            t *= 0.5;
        }
    }
    (x, norm(&r))
}

/// The paper's in-phase guess (docs/theory.md §2.3 (b)): $b = \sin\alpha_s$, $s = 0$, Ω from
/// Eq. 20 with $G = \sin\alpha_s$, and amplitude `a`.
pub fn in_phase_start(case: &Case, a: f64) -> [f64; 6] {
    let k = barred(case);
    let s = case.flight.alpha_s.sin();
    [(-s * k.l[0]).sqrt(), a, s, 0.0, 0.0, 0.0]
}
