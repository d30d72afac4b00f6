//! Biot–Savart sums over flat struct-of-arrays sets of vortex segments: the $O(N^2)$ core of the
//! unsteady lattice, kept free of any lattice or wake bookkeeping so that it can be tested on its
//! own against the pure kernels of `wingrock_aero::kernels`.
//!
//! A segment from $\vec a$ to $\vec b$ of circulation $\Gamma$ induces at $\vec p$
//!
//! $$\vec v = \frac{\Gamma}{4\pi}\,\frac{\vec r_1\times\vec r_2}{|\vec r_1\times\vec r_2|^2 + r_c^2|\vec r_0|^2}\;
//! \vec r_0\cdot\left(\frac{\vec r_1}{|\vec r_1|}-\frac{\vec r_2}{|\vec r_2|}\right),\qquad
//! \vec r_0 = \vec b-\vec a,\ \vec r_1 = \vec p-\vec a,\ \vec r_2 = \vec p-\vec b$$
//!
//! (Katz & Plotkin, *Low-Speed Aerodynamics*, 2nd ed., 2001, Eq. 10.115) with the bare
//! denominator $|\vec r_1\times\vec r_2|^2 = h^2|\vec r_0|^2$ ($h$ the distance from the segment's
//! line) regularised as
//!
//! $$|\vec r_1\times\vec r_2|^2 \;\to\; \sqrt{|\vec r_1\times\vec r_2|^4 + r_c^4|\vec r_0|^4},$$
//!
//! so that the swirl of a straight line vortex becomes $v_\theta = \Gamma h/2\pi\sqrt{h^4+r_c^4}$,
//! the $n = 2$ member of the Vatistas family (G. H. Vatistas, V. Kozel & W. C. Mih, "A simpler
//! model for concentrated vortices", *Experiments in Fluids* 11, 1991; the core Bagai & Leishman
//! recommend for rotor wakes). Its relative change of the far field is $(r_c/h)^4/2$, against
//! $(r_c/h)^2$ for the $n = 1$ (Scully) core, which keeps the wake's influence on the control
//! points close to the potential value while it bounds the self-induced speeds of a rolling-up
//! sheet. With $r_c = 0$ the sum returns exactly zero on a segment's line and at its end points,
//! never NaN.
//!
//! Every segment is stored once with its net circulation: where two rings share an edge, the
//! caller adds their contributions before pushing it (the "count each shared segment once" rule).

use rayon::prelude::*;

const INV_4PI: f64 = 0.25 / std::f64::consts::PI;

/// Below this squared denominator a segment contributes nothing (the point is on its line and the
/// core is zero, or the segment has zero length).
const DEN_FLOOR: f64 = 1e-300;

/// Independent partial sums in [`SegmentSet::velocity_at`].
pub const LANES: usize = 4;

/// The two precisions of the segment sums: the arithmetic [`one`] needs, and the floor below
/// which a segment contributes nothing.
trait Real:
    Copy
    + PartialOrd
    + std::ops::Add<Output = Self>
    + std::ops::Sub<Output = Self>
    + std::ops::Mul<Output = Self>
    + std::ops::Div<Output = Self>
{
    const ZERO: Self;
    /// Below this value of $q = |r_1||r_2|\,$den the quotient is not formed: [`DEN_FLOOR`] in
    /// `f64`; in `f32` the smallest normal number, below which the quotient could overflow
    /// (only points on a segment's line or end, where the contribution is zero or regularised
    /// away, get there).
    const FLOOR: Self;
    fn sqrt(self) -> Self;
    /// $ab + c$: unfused in `f64`, so that the double-precision sums keep the rounding they have
    /// always had (the generated validation tables are double precision); fused in `f32`, one
    /// rounding instead of two and one instruction instead of two in the AVX2 loop, and `mul_add`
    /// rounds exactly as the hardware instruction does, so the two copies still agree bit for bit.
    fn fma(self, b: Self, c: Self) -> Self;
}

impl Real for f64 {
    const ZERO: Self = 0.0;
    const FLOOR: Self = DEN_FLOOR;
    #[inline(always)]
    fn sqrt(self) -> Self {
        f64::sqrt(self)
    }
    #[inline(always)]
    fn fma(self, b: Self, c: Self) -> Self {
        self * b + c
    }
}

impl Real for f32 {
    const ZERO: Self = 0.0;
    const FLOOR: Self = f32::MIN_POSITIVE;
    #[inline(always)]
    fn sqrt(self) -> Self {
        f32::sqrt(self)
    }
    #[inline(always)]
    fn fma(self, b: Self, c: Self) -> Self {
        self.mul_add(b, c)
    }
}

/// One segment's scalar factor $k$ and the cross product $\vec r_1\times\vec r_2$ (the velocity is
/// $k\,\vec r_1\times\vec r_2/4\pi$), in either precision with the same operations in the same
/// order (the order the AVX2 loop follows too).
#[inline(always)]
#[allow(clippy::too_many_arguments)]
fn one<T: Real>(p: [T; 3], ax: T, ay: T, az: T, dx: T, dy: T, dz: T, ct: T, g: T) -> (T, [T; 3]) {
    let r1 = [p[0] - ax, p[1] - ay, p[2] - az];
    let r2 = [r1[0] - dx, r1[1] - dy, r1[2] - dz];
    // a b − c as fma(a, b, −c): the negation is exact, so unfused it is the plain difference
    let c = [
        r1[1].fma(r2[2], T::ZERO - r1[2] * r2[1]),
        r1[2].fma(r2[0], T::ZERO - r1[0] * r2[2]),
        r1[0].fma(r2[1], T::ZERO - r1[1] * r2[0]),
    ];
    let n1 = r1[2].fma(r1[2], r1[1].fma(r1[1], r1[0] * r1[0])).sqrt();
    let n2 = r2[2].fma(r2[2], r2[1].fma(r2[1], r2[0] * r2[0])).sqrt();
    let c2 = c[2].fma(c[2], c[1].fma(c[1], c[0] * c[0]));
    // with ct = 0 this is c2 itself; one square root either way keeps the lanes branch-free
    let den = c2.fma(c2, ct).sqrt();
    let dot1 = dz.fma(r1[2], dy.fma(r1[1], dx * r1[0]));
    let dot2 = dz.fma(r2[2], dy.fma(r2[1], dx * r2[0]));
    // r0·(r1/|r1| − r2/|r2|)/den over one division; n1 n2 = 0 only on the line, where c = 0
    // too: the select keeps the sum finite
    let q = n1 * n2 * den;
    let k = if q > T::FLOOR {
        g * dot1.fma(n2, T::ZERO - dot2 * n1) / q
    } else {
        T::ZERO
    };
    (k, c)
}

/// The AVX2 loop of both segment sums, written once so that the `f64` and `f32` copies are the
/// same formula in the same operation order (the order of [`one`]): the
/// set `$s` (fields `ax`..`gamma`), the target `$p` (already in the set's precision), the
/// element type, the lanes per register, the quotient floor and the intrinsics of that width.
/// Evaluates to the lane sums and the number of segments they cover (a multiple of the lanes).
/// To be expanded only inside a function compiled with the `avx2` target feature.
macro_rules! avx2_lane_sums {
    ($s:expr, $p:expr, $t:ty, $lanes:expr, $floor:expr, $set1:ident, $setzero:ident, $loadu:ident,
     $storeu:ident, $sub:ident, $mul:ident, $fmadd:ident, $fmsub:ident, $sqrt:ident,
     $div:ident, $and:ident, $cmp:ident) => {{
        use std::arch::x86_64::*;
        let (s, p) = ($s, $p);
        let n = s.gamma.len();
        let (ax, ay, az) = (&s.ax[..n], &s.ay[..n], &s.az[..n]);
        let (dx, dy, dz) = (&s.dx[..n], &s.dy[..n], &s.dz[..n]);
        let (ct, g) = (&s.core_term[..n], &s.gamma[..n]);
        let full = n / $lanes * $lanes;
        let (px, py, pz) = ($set1(p[0]), $set1(p[1]), $set1(p[2]));
        let floor = $set1($floor);
        let (mut sx, mut sy, mut sz) = ($setzero(), $setzero(), $setzero());
        let (sub, mul) = ($sub, $mul);
        let mut base = 0;
        while base < full {
            // SAFETY: base + lanes <= full <= n, the length of every slice
            let ld = |v: &[$t]| unsafe { $loadu(v.as_ptr().add(base)) };
            let (dxv, dyv, dzv) = (ld(dx), ld(dy), ld(dz));
            let (r1x, r1y, r1z) = (sub(px, ld(ax)), sub(py, ld(ay)), sub(pz, ld(az)));
            let (r2x, r2y, r2z) = (sub(r1x, dxv), sub(r1y, dyv), sub(r1z, dzv));
            let (fm, fs) = ($fmadd, $fmsub);
            let cx = fs(r1y, r2z, mul(r1z, r2y));
            let cy = fs(r1z, r2x, mul(r1x, r2z));
            let cz = fs(r1x, r2y, mul(r1y, r2x));
            let n1 = $sqrt(fm(r1z, r1z, fm(r1y, r1y, mul(r1x, r1x))));
            let n2 = $sqrt(fm(r2z, r2z, fm(r2y, r2y, mul(r2x, r2x))));
            let c2 = fm(cz, cz, fm(cy, cy, mul(cx, cx)));
            let den = $sqrt(fm(c2, c2, ld(ct)));
            let dot1 = fm(dzv, r1z, fm(dyv, r1y, mul(dxv, r1x)));
            let dot2 = fm(dzv, r2z, fm(dyv, r2y, mul(dxv, r2x)));
            let q = mul(mul(n1, n2), den);
            let raw = $div(mul(ld(g), fs(dot1, n2, mul(dot2, n1))), q);
            let k = $and(raw, $cmp::<_CMP_GT_OQ>(q, floor));
            sx = fm(k, cx, sx);
            sy = fm(k, cy, sy);
            sz = fm(k, cz, sz);
            base += $lanes;
        }
        let mut acc = [[0.0 as $t; $lanes]; 3];
        // SAFETY: each destination is an array of one register's lanes
        unsafe {
            $storeu(acc[0].as_mut_ptr(), sx);
            $storeu(acc[1].as_mut_ptr(), sy);
            $storeu(acc[2].as_mut_ptr(), sz);
        }
        (acc, full)
    }};
}

/// Whether the AVX2 + FMA copy of the segment sum can run here (checked once, then cached by
/// `std`'s feature detection).
#[cfg(target_arch = "x86_64")]
#[inline]
fn wide_lanes() -> bool {
    std::arch::is_x86_feature_detected!("avx2") && std::arch::is_x86_feature_detected!("fma")
}

/// $ab + c$ in `f64` lanes without fusing (the double-precision loop's historical rounding).
#[cfg(target_arch = "x86_64")]
#[inline]
#[target_feature(enable = "avx2,fma")]
fn unfused_madd_pd(
    a: std::arch::x86_64::__m256d,
    b: std::arch::x86_64::__m256d,
    c: std::arch::x86_64::__m256d,
) -> std::arch::x86_64::__m256d {
    use std::arch::x86_64::*;
    _mm256_add_pd(_mm256_mul_pd(a, b), c)
}

/// $ab - c$ in `f64` lanes without fusing.
#[cfg(target_arch = "x86_64")]
#[inline]
#[target_feature(enable = "avx2,fma")]
fn unfused_msub_pd(
    a: std::arch::x86_64::__m256d,
    b: std::arch::x86_64::__m256d,
    c: std::arch::x86_64::__m256d,
) -> std::arch::x86_64::__m256d {
    use std::arch::x86_64::*;
    _mm256_sub_pd(_mm256_mul_pd(a, b), c)
}

/// A set of straight vortex segments with one core radius, as flat arrays.
#[derive(Debug, Clone, Default)]
pub struct SegmentSet {
    ax: Vec<f64>,
    ay: Vec<f64>,
    az: Vec<f64>,
    dx: Vec<f64>,
    dy: Vec<f64>,
    dz: Vec<f64>,
    /// $r_c^4|\vec r_0|^4$, precomputed.
    core_term: Vec<f64>,
    gamma: Vec<f64>,
    core_radius: f64,
}

impl SegmentSet {
    /// An empty set whose segments all carry the core radius `core_radius` (0 for the bare kernel).
    pub fn new(core_radius: f64) -> Self {
        Self {
            core_radius,
            ..Self::default()
        }
    }

    /// Empty the set, keeping its capacity and core radius.
    pub fn clear(&mut self) {
        self.ax.clear();
        self.ay.clear();
        self.az.clear();
        self.dx.clear();
        self.dy.clear();
        self.dz.clear();
        self.core_term.clear();
        self.gamma.clear();
    }

    /// Add the segment `a` → `b` with circulation `gamma` (right-hand rule about $\vec{ab}$)
    /// and the set's core radius. Segments of zero strength or zero length are skipped: they
    /// induce nothing.
    #[inline]
    pub fn push(&mut self, a: [f64; 3], b: [f64; 3], gamma: f64) {
        self.push_cored(a, b, gamma, self.core_radius);
    }

    /// Add a segment with its own core radius.
    #[inline]
    pub fn push_cored(&mut self, a: [f64; 3], b: [f64; 3], gamma: f64, core_radius: f64) {
        let d = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
        let d2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
        if gamma == 0.0 || d2 == 0.0 {
            return;
        }
        self.ax.push(a[0]);
        self.ay.push(a[1]);
        self.az.push(a[2]);
        self.dx.push(d[0]);
        self.dy.push(d[1]);
        self.dz.push(d[2]);
        let rc2 = core_radius * core_radius;
        self.core_term.push(rc2 * rc2 * d2 * d2);
        self.gamma.push(gamma);
    }

    /// Number of segments held.
    pub fn len(&self) -> usize {
        self.gamma.len()
    }

    /// Whether the set is empty.
    pub fn is_empty(&self) -> bool {
        self.gamma.is_empty()
    }

    /// Velocity induced at `p` by every segment of the set.
    ///
    /// The sum runs in [`LANES`] independent partial sums (fixed lanes, so the result does not
    /// depend on anything but the segment order): that frees the square roots and divisions of
    /// neighbouring segments from one long dependency chain and lets the compiler use SIMD.
    ///
    /// On x86-64 processors with AVX2 and FMA (detected once at run time) the same sum runs in a
    /// copy compiled for those instructions: every lane does the same IEEE operations in the same
    /// order (Rust never contracts a multiply and an add into an FMA on its own), so the result is
    /// bit for bit that of the baseline copy, only computed four lanes at a time.
    #[inline]
    pub fn velocity_at(&self, p: [f64; 3]) -> [f64; 3] {
        #[cfg(target_arch = "x86_64")]
        {
            if wide_lanes() {
                #[allow(unsafe_code)]
                // SAFETY: `wide_lanes` checked that the processor has AVX2 and FMA.
                return unsafe { self.velocity_at_avx2(p) };
            }
        }
        self.velocity_at_baseline(p)
    }

    /// [`Self::velocity_at`] in AVX2 registers, four segments per instruction. Each lane does
    /// exactly the operations of [`one`], in its order, with no fused multiply-add, and the lanes
    /// are the baseline's [`LANES`] partial sums: the result is the baseline's bit for bit.
    ///
    /// # Safety
    /// The processor must support AVX2 and FMA.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2,fma")]
    #[allow(unsafe_code)]
    unsafe fn velocity_at_avx2(&self, p: [f64; 3]) -> [f64; 3] {
        const _: () = assert!(LANES == 4, "one AVX2 register holds the four lanes");
        let (acc, full) = avx2_lane_sums!(
            self,
            p,
            f64,
            LANES,
            <f64 as Real>::FLOOR,
            _mm256_set1_pd,
            _mm256_setzero_pd,
            _mm256_loadu_pd,
            _mm256_storeu_pd,
            _mm256_sub_pd,
            _mm256_mul_pd,
            unfused_madd_pd,
            unfused_msub_pd,
            _mm256_sqrt_pd,
            _mm256_div_pd,
            _mm256_and_pd,
            _mm256_cmp_pd
        );
        tail_and_total(
            p,
            (&self.ax, &self.ay, &self.az),
            (&self.dx, &self.dy, &self.dz),
            &self.core_term,
            &self.gamma,
            full,
            acc,
        )
    }

    /// [`Self::velocity_at`] for the baseline instruction set (also the body of the AVX2 copy,
    /// into which it is inlined).
    #[inline(always)]
    fn velocity_at_baseline(&self, p: [f64; 3]) -> [f64; 3] {
        let n = self.gamma.len();
        let (ax, ay, az) = (&self.ax[..n], &self.ay[..n], &self.az[..n]);
        let (dx, dy, dz) = (&self.dx[..n], &self.dy[..n], &self.dz[..n]);
        let (ct, g) = (&self.core_term[..n], &self.gamma[..n]);
        let mut acc = [[0.0f64; LANES]; 3];
        let full = n / LANES * LANES;
        let mut base = 0;
        while base < full {
            let mut k = [0.0; LANES];
            let mut c = [[0.0; LANES]; 3];
            for l in 0..LANES {
                let i = base + l;
                let (kk, cc) = one(p, ax[i], ay[i], az[i], dx[i], dy[i], dz[i], ct[i], g[i]);
                k[l] = kk;
                c[0][l] = cc[0];
                c[1][l] = cc[1];
                c[2][l] = cc[2];
            }
            for l in 0..LANES {
                acc[0][l] = k[l].fma(c[0][l], acc[0][l]);
                acc[1][l] = k[l].fma(c[1][l], acc[1][l]);
                acc[2][l] = k[l].fma(c[2][l], acc[2][l]);
            }
            base += LANES;
        }
        tail_and_total(p, (ax, ay, az), (dx, dy, dz), ct, g, full, acc)
    }
}

/// The segments past the last full block, added to lane 0, then the lanes summed: the common end
/// of both copies of the segment sum.
#[inline(always)]
fn tail_and_total(
    p: [f64; 3],
    a: (&[f64], &[f64], &[f64]),
    d: (&[f64], &[f64], &[f64]),
    ct: &[f64],
    g: &[f64],
    full: usize,
    mut acc: [[f64; LANES]; 3],
) -> [f64; 3] {
    for i in full..g.len() {
        let (kk, cc) = one(p, a.0[i], a.1[i], a.2[i], d.0[i], d.1[i], d.2[i], ct[i], g[i]);
        acc[0][0] = kk.fma(cc[0], acc[0][0]);
        acc[1][0] = kk.fma(cc[1], acc[1][0]);
        acc[2][0] = kk.fma(cc[2], acc[2][0]);
    }
    let sum = |a: &[f64; LANES]| a.iter().sum::<f64>();
    [INV_4PI * sum(&acc[0]), INV_4PI * sum(&acc[1]), INV_4PI * sum(&acc[2])]
}

/// Independent partial sums of [`SingleSegmentSet::velocity_at`]: eight, one AVX2 register of
/// `f32`.
pub const SINGLE_LANES: usize = 8;

/// A [`SegmentSet`] rounded to single precision, for the sums whose accuracy need is set by the
/// wake model rather than by round-off: the velocities that convect the wake nodes.
///
/// Why it is good enough there: a node moves by $\Delta t\,\vec v$ per step, and the wake's own
/// model error (the core, whose radius is half a panel) changes $\vec v$ at order one near the
/// sheet. Single precision changes it by the round-off bound of the test
/// `single_sum_is_within_its_running_error_bound` (about $10^{-6}$ relative near the sheet), and
/// the measured effect on the forced-roll damping is in `docs/unsteady.md`. Why it is worth it:
/// the sum is bound by its three square roots and one division per segment, and an AVX2 register
/// does eight of them in `f32` against four in `f64`, each faster.
///
/// The control points, the loads and the steady solve keep the double-precision [`SegmentSet`]:
/// there the attached steady limit is checked to round-off.
#[derive(Debug, Clone, Default)]
pub struct SingleSegmentSet {
    ax: Vec<f32>,
    ay: Vec<f32>,
    az: Vec<f32>,
    dx: Vec<f32>,
    dy: Vec<f32>,
    dz: Vec<f32>,
    core_term: Vec<f32>,
    gamma: Vec<f32>,
}

impl SingleSegmentSet {
    /// Replace the contents with `set` rounded to `f32` (start points, edge vectors, core terms
    /// and circulations, each rounded once), keeping the capacity.
    pub fn fill_from(&mut self, set: &SegmentSet) {
        let round = |dst: &mut Vec<f32>, src: &[f64]| {
            dst.clear();
            dst.extend(src.iter().map(|&v| v as f32));
        };
        round(&mut self.ax, &set.ax);
        round(&mut self.ay, &set.ay);
        round(&mut self.az, &set.az);
        round(&mut self.dx, &set.dx);
        round(&mut self.dy, &set.dy);
        round(&mut self.dz, &set.dz);
        round(&mut self.core_term, &set.core_term);
        round(&mut self.gamma, &set.gamma);
    }

    /// Number of segments held.
    pub fn len(&self) -> usize {
        self.gamma.len()
    }

    /// Whether the set is empty.
    pub fn is_empty(&self) -> bool {
        self.gamma.is_empty()
    }

    /// Velocity induced at `p` (rounded to `f32`) by every segment, in [`SINGLE_LANES`] fixed
    /// partial sums, returned in `f64`. As for [`SegmentSet::velocity_at`], the AVX2 copy does
    /// each lane's IEEE operations in the baseline's order: the two agree bit for bit.
    #[inline]
    pub fn velocity_at(&self, p: [f64; 3]) -> [f64; 3] {
        let p = [p[0] as f32, p[1] as f32, p[2] as f32];
        #[cfg(target_arch = "x86_64")]
        {
            if wide_lanes() {
                #[allow(unsafe_code)]
                // SAFETY: `wide_lanes` checked that the processor has AVX2 and FMA.
                return unsafe { self.velocity_at_avx2(p) };
            }
        }
        self.velocity_at_baseline(p)
    }

    /// [`Self::velocity_at`] in AVX2 registers, eight segments per instruction, with the fused
    /// multiply-adds of [`one`] in `f32`.
    ///
    /// # Safety
    /// The processor must support AVX2 and FMA.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2,fma")]
    #[allow(unsafe_code)]
    unsafe fn velocity_at_avx2(&self, p: [f32; 3]) -> [f64; 3] {
        const _: () = assert!(SINGLE_LANES == 8, "one AVX2 register holds the eight lanes");
        let (acc, full) = avx2_lane_sums!(
            self,
            p,
            f32,
            SINGLE_LANES,
            <f32 as Real>::FLOOR,
            _mm256_set1_ps,
            _mm256_setzero_ps,
            _mm256_loadu_ps,
            _mm256_storeu_ps,
            _mm256_sub_ps,
            _mm256_mul_ps,
            _mm256_fmadd_ps,
            _mm256_fmsub_ps,
            _mm256_sqrt_ps,
            _mm256_div_ps,
            _mm256_and_ps,
            _mm256_cmp_ps
        );
        self.tail_and_total(p, full, acc)
    }

    /// [`Self::velocity_at`] for the baseline instruction set.
    #[inline(always)]
    fn velocity_at_baseline(&self, p: [f32; 3]) -> [f64; 3] {
        let n = self.gamma.len();
        let mut acc = [[0.0f32; SINGLE_LANES]; 3];
        let full = n / SINGLE_LANES * SINGLE_LANES;
        let mut base = 0;
        while base < full {
            for l in 0..SINGLE_LANES {
                let i = base + l;
                let (k, c) = self.one(p, i);
                acc[0][l] = k.fma(c[0], acc[0][l]);
                acc[1][l] = k.fma(c[1], acc[1][l]);
                acc[2][l] = k.fma(c[2], acc[2][l]);
            }
            base += SINGLE_LANES;
        }
        self.tail_and_total(p, full, acc)
    }

    #[inline(always)]
    fn one(&self, p: [f32; 3], i: usize) -> (f32, [f32; 3]) {
        one(
            p,
            self.ax[i],
            self.ay[i],
            self.az[i],
            self.dx[i],
            self.dy[i],
            self.dz[i],
            self.core_term[i],
            self.gamma[i],
        )
    }

    /// The segments past the last full block, added to lane 0, then the lanes summed in `f64`.
    #[inline(always)]
    fn tail_and_total(&self, p: [f32; 3], full: usize, mut acc: [[f32; SINGLE_LANES]; 3]) -> [f64; 3] {
        for i in full..self.gamma.len() {
            let (k, c) = self.one(p, i);
            acc[0][0] = k.fma(c[0], acc[0][0]);
            acc[1][0] = k.fma(c[1], acc[1][0]);
            acc[2][0] = k.fma(c[2], acc[2][0]);
        }
        let sum = |a: &[f32; SINGLE_LANES]| a.iter().map(|&v| v as f64).sum::<f64>();
        [INV_4PI * sum(&acc[0]), INV_4PI * sum(&acc[1]), INV_4PI * sum(&acc[2])]
    }
}

/// Targets per call of the line sum's lane copy ([`SemiInfiniteSet::velocities_at`]).
const LINE_LANES: usize = 4;

/// A set of semi-infinite vortex lines: each starts at a point and runs to infinity along a unit
/// direction (vorticity along $+\hat d$). Used for the far-wake closure.
#[derive(Debug, Clone, Default)]
pub struct SemiInfiniteSet {
    start: Vec<[f64; 3]>,
    dir: Vec<[f64; 3]>,
    gamma: Vec<f64>,
    core4: Vec<f64>,
    core_radius: f64,
}

impl SemiInfiniteSet {
    /// An empty set with one core radius.
    pub fn new(core_radius: f64) -> Self {
        Self {
            core_radius,
            ..Self::default()
        }
    }

    /// Empty the set.
    pub fn clear(&mut self) {
        self.start.clear();
        self.dir.clear();
        self.gamma.clear();
        self.core4.clear();
    }

    /// Add a line from `a` along the unit vector `d` with circulation `gamma` and the set's core.
    pub fn push(&mut self, a: [f64; 3], d: [f64; 3], gamma: f64) {
        self.push_cored(a, d, gamma, self.core_radius);
    }

    /// Add a line with its own core radius.
    pub fn push_cored(&mut self, a: [f64; 3], d: [f64; 3], gamma: f64, core_radius: f64) {
        if gamma != 0.0 {
            self.start.push(a);
            self.dir.push(d);
            self.gamma.push(gamma);
            self.core4.push(core_radius.powi(4));
        }
    }

    /// Number of lines held.
    pub fn len(&self) -> usize {
        self.gamma.len()
    }

    /// Whether the set is empty.
    pub fn is_empty(&self) -> bool {
        self.gamma.is_empty()
    }

    /// Velocity induced at `p`:
    /// $\vec v = \frac{\Gamma}{4\pi}\frac{\hat d\times\vec r}{\sqrt{|\hat d\times\vec r|^4+r_c^4}}\left(1+\frac{\hat d\cdot\vec r}{|\vec r|}\right)$,
    /// $\vec r = \vec p-\vec a$ (the segment formula with its far end at infinity).
    pub fn velocity_at(&self, p: [f64; 3]) -> [f64; 3] {
        let mut out = [0.0; 3];
        for (((a, d), g), &rc4) in self.start.iter().zip(&self.dir).zip(&self.gamma).zip(&self.core4) {
            let r = [p[0] - a[0], p[1] - a[1], p[2] - a[2]];
            let e = [
                d[1] * r[2] - d[2] * r[1],
                d[2] * r[0] - d[0] * r[2],
                d[0] * r[1] - d[1] * r[0],
            ];
            let e2 = e[0] * e[0] + e[1] * e[1] + e[2] * e[2];
            let den = if rc4 > 0.0 { (e2 * e2 + rc4).sqrt() } else { e2 };
            let nr = (r[0] * r[0] + r[1] * r[1] + r[2] * r[2]).sqrt();
            if den <= DEN_FLOOR || nr == 0.0 {
                continue;
            }
            let k = INV_4PI * g * (1.0 + (d[0] * r[0] + d[1] * r[1] + d[2] * r[2]) / nr) / den;
            out[0] += k * e[0];
            out[1] += k * e[1];
            out[2] += k * e[2];
        }
        out
    }

    /// [`Self::velocity_at`] at every target. Four targets go through the lines together, each in
    /// its own lane doing exactly the scalar operations in the scalar order, so the result is
    /// the scalar sum's bit for bit (a unit test compares them); only the work per line is shared.
    /// A line the scalar sum skips adds a selected $+0$ here, which changes no sum that starts at
    /// $+0$.
    pub fn velocities_at(&self, targets: &[[f64; 3]]) -> Vec<[f64; 3]> {
        let mut out = vec![[0.0; 3]; targets.len()];
        if self.is_empty() {
            return out;
        }
        out.par_chunks_mut(LINE_LANES)
            .zip(targets.par_chunks(LINE_LANES))
            .with_min_len(4)
            .for_each(|(o, t)| {
                if let Ok(t4) = <&[[f64; 3]; LINE_LANES]>::try_from(t) {
                    o.copy_from_slice(&self.velocity_at_lanes(t4));
                } else {
                    for (oi, ti) in o.iter_mut().zip(t) {
                        *oi = self.velocity_at(*ti);
                    }
                }
            });
        out
    }

    /// Four targets at once: in AVX2 registers where the processor has them, one target per
    /// lane, otherwise [`Self::lanes_baseline`]; both do the scalar operations in the scalar order
    /// and fuse no multiply with an add.
    fn velocity_at_lanes(&self, p: &[[f64; 3]; LINE_LANES]) -> [[f64; 3]; LINE_LANES] {
        #[cfg(target_arch = "x86_64")]
        {
            if wide_lanes() {
                #[allow(unsafe_code)]
                // SAFETY: `wide_lanes` checked that the processor has AVX2 and FMA.
                return unsafe { self.lanes_avx2(p) };
            }
        }
        self.lanes_baseline(p)
    }

    /// # Safety
    /// The processor must support AVX2 and FMA.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2,fma")]
    #[allow(unsafe_code)]
    unsafe fn lanes_avx2(&self, p: &[[f64; 3]; LINE_LANES]) -> [[f64; 3]; LINE_LANES] {
        use std::arch::x86_64::*;
        const _: () = assert!(LINE_LANES == 4, "one AVX2 register holds the four targets");
        let lane = |c: usize| _mm256_setr_pd(p[0][c], p[1][c], p[2][c], p[3][c]);
        let (px, py, pz) = (lane(0), lane(1), lane(2));
        let (mut ox, mut oy, mut oz) = (_mm256_setzero_pd(), _mm256_setzero_pd(), _mm256_setzero_pd());
        let (zero, one) = (_mm256_setzero_pd(), _mm256_set1_pd(1.0));
        let (floor, inv_4pi) = (_mm256_set1_pd(DEN_FLOOR), _mm256_set1_pd(INV_4PI));
        // each expression is the scalar one's, operation for operation and in its order
        let dot3 = |a: [__m256d; 3], b: [__m256d; 3]| {
            _mm256_add_pd(
                _mm256_add_pd(_mm256_mul_pd(a[0], b[0]), _mm256_mul_pd(a[1], b[1])),
                _mm256_mul_pd(a[2], b[2]),
            )
        };
        for (((a, d), &g), &rc4) in self.start.iter().zip(&self.dir).zip(&self.gamma).zip(&self.core4) {
            let dv = [_mm256_set1_pd(d[0]), _mm256_set1_pd(d[1]), _mm256_set1_pd(d[2])];
            let r = [
                _mm256_sub_pd(px, _mm256_set1_pd(a[0])),
                _mm256_sub_pd(py, _mm256_set1_pd(a[1])),
                _mm256_sub_pd(pz, _mm256_set1_pd(a[2])),
            ];
            let e = [
                _mm256_sub_pd(_mm256_mul_pd(dv[1], r[2]), _mm256_mul_pd(dv[2], r[1])),
                _mm256_sub_pd(_mm256_mul_pd(dv[2], r[0]), _mm256_mul_pd(dv[0], r[2])),
                _mm256_sub_pd(_mm256_mul_pd(dv[0], r[1]), _mm256_mul_pd(dv[1], r[0])),
            ];
            let e2 = dot3(e, e);
            let den = if rc4 > 0.0 {
                _mm256_sqrt_pd(_mm256_add_pd(_mm256_mul_pd(e2, e2), _mm256_set1_pd(rc4)))
            } else {
                e2
            };
            let nr = _mm256_sqrt_pd(dot3(r, r));
            let skip = _mm256_or_pd(
                _mm256_cmp_pd::<_CMP_LE_OQ>(den, floor),
                _mm256_cmp_pd::<_CMP_EQ_OQ>(nr, zero),
            );
            let k = _mm256_div_pd(
                _mm256_mul_pd(
                    _mm256_mul_pd(inv_4pi, _mm256_set1_pd(g)),
                    _mm256_add_pd(one, _mm256_div_pd(dot3(dv, r), nr)),
                ),
                den,
            );
            // a skipped lane adds +0: `andnot` clears the product where `skip` is set
            ox = _mm256_add_pd(ox, _mm256_andnot_pd(skip, _mm256_mul_pd(k, e[0])));
            oy = _mm256_add_pd(oy, _mm256_andnot_pd(skip, _mm256_mul_pd(k, e[1])));
            oz = _mm256_add_pd(oz, _mm256_andnot_pd(skip, _mm256_mul_pd(k, e[2])));
        }
        let mut lanes = [[0.0; LINE_LANES]; 3];
        for (out, v) in lanes.iter_mut().zip([ox, oy, oz]) {
            // SAFETY: `out` holds the four `f64` an unaligned 256-bit store writes.
            unsafe { _mm256_storeu_pd(out.as_mut_ptr(), v) };
        }
        std::array::from_fn(|t| [lanes[0][t], lanes[1][t], lanes[2][t]])
    }

    /// The scalar [`Self::velocity_at`] for [`LINE_LANES`] targets, written lane-wise.
    #[inline(always)]
    fn lanes_baseline(&self, p: &[[f64; 3]; LINE_LANES]) -> [[f64; 3]; LINE_LANES] {
        let px: [f64; LINE_LANES] = std::array::from_fn(|t| p[t][0]);
        let py: [f64; LINE_LANES] = std::array::from_fn(|t| p[t][1]);
        let pz: [f64; LINE_LANES] = std::array::from_fn(|t| p[t][2]);
        let mut ox = [0.0; LINE_LANES];
        let mut oy = [0.0; LINE_LANES];
        let mut oz = [0.0; LINE_LANES];
        for (((a, d), &g), &rc4) in self.start.iter().zip(&self.dir).zip(&self.gamma).zip(&self.core4) {
            for t in 0..LINE_LANES {
                let r = [px[t] - a[0], py[t] - a[1], pz[t] - a[2]];
                let e = [
                    d[1] * r[2] - d[2] * r[1],
                    d[2] * r[0] - d[0] * r[2],
                    d[0] * r[1] - d[1] * r[0],
                ];
                let e2 = e[0] * e[0] + e[1] * e[1] + e[2] * e[2];
                let den = if rc4 > 0.0 { (e2 * e2 + rc4).sqrt() } else { e2 };
                let nr = (r[0] * r[0] + r[1] * r[1] + r[2] * r[2]).sqrt();
                let skip = den <= DEN_FLOOR || nr == 0.0;
                let k = INV_4PI * g * (1.0 + (d[0] * r[0] + d[1] * r[1] + d[2] * r[2]) / nr) / den;
                ox[t] += if skip { 0.0 } else { k * e[0] };
                oy[t] += if skip { 0.0 } else { k * e[1] };
                oz[t] += if skip { 0.0 } else { k * e[2] };
            }
        }
        std::array::from_fn(|t| [ox[t], oy[t], oz[t]])
    }
}

/// A set of straight segments whose induced velocity can be summed at a point: the
/// double-precision [`SegmentSet`] and its single-precision copy [`SingleSegmentSet`].
pub trait SegmentSum: Sync {
    /// Velocity induced at `p` by every segment of the set.
    fn velocity_at(&self, p: [f64; 3]) -> [f64; 3];
}

impl SegmentSum for SegmentSet {
    fn velocity_at(&self, p: [f64; 3]) -> [f64; 3] {
        SegmentSet::velocity_at(self, p)
    }
}

impl SegmentSum for SingleSegmentSet {
    fn velocity_at(&self, p: [f64; 3]) -> [f64; 3] {
        SingleSegmentSet::velocity_at(self, p)
    }
}

/// Velocities induced at every target by `segments` and `lines`, in parallel over targets
/// (rayon; each target is an independent sum, so the result does not depend on the thread count).
pub fn induced_velocities<S: SegmentSum>(targets: &[[f64; 3]], segments: &S, lines: &SemiInfiniteSet) -> Vec<[f64; 3]> {
    // Below this many targets the rayon split costs more than it saves.
    const PAR_MIN: usize = 64;
    let eval = |p: &[f64; 3]| segments.velocity_at(*p);
    let mut v: Vec<[f64; 3]> = if targets.len() < PAR_MIN {
        targets.iter().map(eval).collect()
    } else {
        targets.par_iter().with_min_len(16).map(eval).collect()
    };
    if !lines.is_empty() {
        // segments first, then lines, as the per-target sum always added them
        for (s, l) in v.iter_mut().zip(lines.velocities_at(targets)) {
            for c in 0..3 {
                s[c] += l[c];
            }
        }
    }
    v
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The four-target line sum (AVX2 where the processor has it, and the portable lane copy)
    /// equals the scalar one target by target, bit for bit, including the skipped cases: a target
    /// at a line's start ($|\vec r| = 0$) and one on a line's axis without a core
    /// ($|\hat d\times\vec r| = 0$), both in the first chunk of four. 23 targets, so the last
    /// chunk runs the scalar tail.
    #[test]
    fn four_target_line_sum_is_bitwise_the_scalar_sum() {
        let mut x: u64 = 0x2545_f491_4f6c_dd1d;
        let mut next = || {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            (x >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        };
        for core in [0.0, 0.05] {
            let mut lines = SemiInfiniteSet::new(core);
            let mut starts = Vec::new();
            for _ in 0..37 {
                let a = [next(), next(), next()];
                let d = [next(), next(), next()];
                let n = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
                lines.push(a, [d[0] / n, d[1] / n, d[2] / n], next());
                starts.push((a, [d[0] / n, d[1] / n, d[2] / n]));
            }
            // the two skipped cases first, inside a full chunk of four (the tail runs the scalar sum)
            let (a, d) = starts[3];
            let mut targets = vec![a, [a[0] + 0.5 * d[0], a[1] + 0.5 * d[1], a[2] + 0.5 * d[2]]];
            targets.extend((0..21).map(|_| [next(), next(), next()]));
            let four = lines.velocities_at(&targets);
            for (t, v) in targets.iter().zip(&four) {
                assert_eq!(
                    v.map(f64::to_bits),
                    lines.velocity_at(*t).map(f64::to_bits),
                    "core {core}"
                );
            }
            for chunk in targets.chunks_exact(LINE_LANES) {
                let c: &[[f64; 3]; LINE_LANES] = chunk.try_into().unwrap();
                for (t, v) in c.iter().zip(lines.lanes_baseline(c)) {
                    assert_eq!(v.map(f64::to_bits), lines.velocity_at(*t).map(f64::to_bits));
                }
            }
        }
    }

    /// The run-time dispatched sum (the AVX2 copy where the processor has it) equals the
    /// baseline copy bit for bit: same operations, same order, only wider registers. Any
    /// difference at all (an FMA contraction, a reordered lane) fails.
    #[test]
    fn dispatched_sum_is_bitwise_the_baseline_sum() {
        // a deterministic scatter of 203 segments (not a multiple of LANES: the tail runs too)
        let mut x: u64 = 0x9e37_79b9_7f4a_7c15;
        let mut next = || {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            (x >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        };
        for core in [0.0, 0.05] {
            let mut set = SegmentSet::new(core);
            for _ in 0..203 {
                let a = [next(), next(), next()];
                let b = [a[0] + next(), a[1] + next(), a[2] + next()];
                set.push(a, b, next());
            }
            for _ in 0..50 {
                let p = [next(), next(), next()];
                let fast = set.velocity_at(p);
                let base = set.velocity_at_baseline(p);
                for d in 0..3 {
                    assert_eq!(fast[d].to_bits(), base[d].to_bits(), "component {d} at {p:?}");
                }
            }
        }
    }

    /// The deterministic scatter of the bitwise test: `n` segments and a core radius.
    fn scatter(n: usize, core: f64, seed: u64) -> (SegmentSet, impl FnMut() -> f64) {
        let mut x: u64 = seed;
        let mut next = move || {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            (x >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        };
        let mut set = SegmentSet::new(core);
        for _ in 0..n {
            // every input already an f32 value, so that the f64 reference sees the same inputs
            let r = |v: f64| v as f32 as f64;
            let a = [r(next()), r(next()), r(next())];
            let b = [r(a[0] + next()), r(a[1] + next()), r(a[2] + next())];
            set.push(a, b, r(next()));
        }
        (set, next)
    }

    #[test]
    fn dispatched_single_sum_is_bitwise_the_baseline_single_sum() {
        for core in [0.0, 0.05] {
            let (set, mut next) = scatter(203, core, 0x2545_f491_4f6c_dd1d);
            let mut single = SingleSegmentSet::default();
            single.fill_from(&set);
            for _ in 0..50 {
                let p = [next(), next(), next()];
                let fast = single.velocity_at(p);
                let base = single.velocity_at_baseline([p[0] as f32, p[1] as f32, p[2] as f32]);
                for d in 0..3 {
                    assert_eq!(fast[d].to_bits(), base[d].to_bits(), "component {d} at {p:?}");
                }
            }
        }
    }

    /// A value and a first-order bound on its `f32` round-off error (running error analysis,
    /// N. J. Higham, *Accuracy and Stability of Numerical Algorithms*, 2nd ed., 2002, §3.3): each
    /// operation adds the propagated input errors and its own rounding $u|x|$, $u = 2^{-24}$.
    #[derive(Clone, Copy)]
    struct Tracked {
        v: f64,
        e: f64,
    }
    const U32: f64 = 1.0 / (1u64 << 24) as f64;
    fn exact(v: f64) -> Tracked {
        Tracked { v, e: 0.0 }
    }
    fn t_add(a: Tracked, b: Tracked) -> Tracked {
        let v = a.v + b.v;
        Tracked {
            v,
            e: a.e + b.e + U32 * v.abs(),
        }
    }
    fn t_sub(a: Tracked, b: Tracked) -> Tracked {
        let v = a.v - b.v;
        Tracked {
            v,
            e: a.e + b.e + U32 * v.abs(),
        }
    }
    fn t_mul(a: Tracked, b: Tracked) -> Tracked {
        let v = a.v * b.v;
        Tracked {
            v,
            e: a.v.abs() * b.e + b.v.abs() * a.e + U32 * v.abs(),
        }
    }
    fn t_sqrt(a: Tracked) -> Tracked {
        let v = a.v.sqrt();
        Tracked {
            v,
            e: a.e / (2.0 * v) + U32 * v,
        }
    }
    fn t_div(a: Tracked, b: Tracked) -> Tracked {
        let v = a.v / b.v;
        Tracked {
            v,
            e: (a.e + v.abs() * b.e) / b.v.abs() + U32 * v.abs(),
        }
    }

    /// One segment's contribution $k\,\vec c$ (without $1/4\pi$) in `f64` along the operations
    /// of [`one_single`], with its round-off bound.
    fn tracked_one(p: [f64; 3], a: [f64; 3], d: [f64; 3], ct: f64, g: f64) -> [Tracked; 3] {
        let r1: Vec<Tracked> = (0..3).map(|i| t_sub(exact(p[i]), exact(a[i]))).collect();
        let r2: Vec<Tracked> = (0..3).map(|i| t_sub(r1[i], exact(d[i]))).collect();
        let cr = |i: usize, j: usize| t_sub(t_mul(r1[i], r2[j]), t_mul(r1[j], r2[i]));
        let c = [cr(1, 2), cr(2, 0), cr(0, 1)];
        let sq = |x: &[Tracked]| t_add(t_add(t_mul(x[0], x[0]), t_mul(x[1], x[1])), t_mul(x[2], x[2]));
        let n1 = t_sqrt(sq(&r1));
        let n2 = t_sqrt(sq(&r2));
        let c2 = sq(&c);
        let den = t_sqrt(t_add(t_mul(c2, c2), exact(ct)));
        let dt = |r: &[Tracked]| {
            t_add(
                t_add(t_mul(exact(d[0]), r[0]), t_mul(exact(d[1]), r[1])),
                t_mul(exact(d[2]), r[2]),
            )
        };
        let (dot1, dot2) = (dt(&r1), dt(&r2));
        let q = t_mul(t_mul(n1, n2), den);
        let k = t_div(t_mul(exact(g), t_sub(t_mul(dot1, n2), t_mul(dot2, n1))), q);
        c.map(|ci| t_mul(k, ci))
    }

    /// The single-precision sum lies within its derived round-off bound of the `f64` sum on the
    /// same (f32-representable) inputs: per segment the running bound of [`tracked_one`], plus
    /// the recursive summation of each lane, $\gamma_m\sum|v_i|$ with $m$ the additions in the
    /// longest lane (Higham, Eq. 4.4), plus the reference's own $f64$ round-off. A wrong or
    /// missing operation in the single-precision kernel is an order-one error and fails.
    #[test]
    fn single_sum_is_within_its_running_error_bound() {
        for core in [0.0, 0.05] {
            let (set, mut next) = scatter(203, core, 0x9e37_79b9_7f4a_7c15);
            let mut single = SingleSegmentSet::default();
            single.fill_from(&set);
            let n = set.len();
            let m = (n / SINGLE_LANES + n % SINGLE_LANES) as f64;
            let gamma_m = m * U32 / (1.0 - m * U32);
            let mut worst = 0.0f64;
            for _ in 0..50 {
                let p = [next(), next(), next()].map(|v| v as f32 as f64);
                let got = single.velocity_at(p);
                let (mut v, mut e, mut abs) = ([0.0; 3], [0.0; 3], [0.0; 3]);
                for i in 0..n {
                    let a = [set.ax[i], set.ay[i], set.az[i]];
                    let d = [set.dx[i], set.dy[i], set.dz[i]];
                    // the core term as the single set holds it
                    let ct = set.core_term[i] as f32 as f64;
                    for (c, t) in tracked_one(p, a, d, ct, set.gamma[i]).iter().enumerate() {
                        v[c] += t.v;
                        e[c] += t.e;
                        abs[c] += t.v.abs();
                    }
                }
                for c in 0..3 {
                    let bound = INV_4PI * (e[c] + gamma_m * abs[c] + 1e-14 * abs[c]);
                    let err = (got[c] - INV_4PI * v[c]).abs();
                    assert!(err <= bound, "component {c} at {p:?}: error {err:e} > bound {bound:e}");
                    worst = worst.max(err / bound);
                }
            }
            assert!(
                worst > 0.0,
                "the single sum should differ from the double one somewhere"
            );
        }
    }
}
