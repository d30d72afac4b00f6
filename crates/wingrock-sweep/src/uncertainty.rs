//! Derivative uncertainty carried into the limit cycle: seeded Monte Carlo with quantiles, and
//! the first-order (delta-method) band from the closed-form sensitivities of Eq. 9
//! (docs/theory.md §5.7). docs/uncertainty.md records the choices.
//!
//! **Sampling.** Each uncertain derivative $x_i$ with nominal $\bar x_i$ and standard deviation
//! $\sigma_i$ (absolute, or `relative` to $|\bar x_i|$) is $x_i = \bar x_i + \sigma_i z_i$ (normal) or
//! $x_i = \bar x_i + \sigma_i\sqrt3\,(2u_i - 1)$ (uniform with the same σ). Correlation is a
//! Gaussian copula: $z = Ln$ with $LL^{\mathsf T} = R$ the correlation matrix, and for uniform
//! marginals $u_i = \Phi(z_i)$.
//!
//! **Determinism.** Sample $k$ draws from its own SplitMix64 stream seeded by $(seed, k)$, so its
//! values do not depend on which thread computes it; rayon's indexed collect keeps the order, and
//! the statistics are computed sequentially from the ordered samples. The output is therefore
//! bit-identical at any thread count.
//!
//! **Statistics.** A sample has *wing rock* when the model predicts a stable limit cycle; its
//! amplitude and period are those of the smallest stable cycle (the principal cycle of
//! `predict`). The quantiles are of the samples with wing rock, by linear interpolation
//! between order statistics (Hyndman–Fan type 7).

use crate::error::SweepError;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use wingrock_asymptotic::closed_form;
use wingrock_dynamics::{Case, Derivatives};
use wingrock_solver::{PredictOptions, predict};

/// Default number of Monte Carlo samples.
pub const DEFAULT_SAMPLES: usize = 2000;
/// Largest number of samples accepted (a work budget, docs/budgets.md).
pub const MAX_SAMPLES: usize = 10_000_000;

fn default_samples() -> usize {
    DEFAULT_SAMPLES
}

/// The marginal distribution of one derivative.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Distribution {
    /// Normal with the given σ (the default).
    #[default]
    Normal,
    /// Uniform on $\bar x \pm \sqrt3\sigma$ (the same σ).
    Uniform,
}

/// The uncertainty of one derivative: `Cl_pp = { sd = 0.2, relative = true }`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DerivativeUncertainty {
    /// Standard deviation: per rad (absolute) or a fraction of $|\bar x|$ (`relative`).
    pub sd: f64,
    /// `sd` is a fraction of the nominal value's magnitude.
    #[serde(default)]
    pub relative: bool,
    /// Marginal distribution.
    #[serde(default)]
    pub distribution: Distribution,
}

/// A correlation between two derivatives: `{ between = ["Cl_pbeta", "Cl_pp"], rho = 0.5 }`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Correlation {
    /// The two derivative keys.
    pub between: [String; 2],
    /// Correlation coefficient in (−1, 1) of their underlying normals.
    pub rho: f64,
}

/// The `[uncertainty]` table of a case: per-derivative uncertainties keyed by the derivative's
/// case-file key, with `samples`, `seed` and `correlation`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct UncertaintySpec {
    /// Monte Carlo samples per point.
    #[serde(default = "default_samples")]
    pub samples: usize,
    /// Seed of the sample streams.
    #[serde(default)]
    pub seed: u64,
    /// Correlations (default: independent).
    #[serde(default)]
    pub correlation: Vec<Correlation>,
    /// The uncertain derivatives, by case-file key.
    #[serde(flatten)]
    pub derivatives: BTreeMap<String, DerivativeUncertainty>,
}

fn invalid(field: String, value: f64, expected: &'static str) -> SweepError {
    SweepError::Uncertainty { field, value, expected }
}

/// A validated spec against one nominal derivative set: the keys, absolute σ, marginals and
/// the Cholesky factor of the correlation matrix.
#[derive(Debug, Clone, PartialEq)]
struct Prepared {
    keys: Vec<String>,
    sd: Vec<f64>,
    dist: Vec<Distribution>,
    chol: Vec<Vec<f64>>,
}

fn prepare(spec: &UncertaintySpec, nominal: &Derivatives) -> Result<Prepared, SweepError> {
    if spec.samples < 2 || spec.samples > MAX_SAMPLES {
        return Err(invalid(
            "uncertainty.samples".into(),
            spec.samples as f64,
            "an integer in [2, 10000000]",
        ));
    }
    if spec.derivatives.is_empty() {
        return Err(invalid(
            "uncertainty".into(),
            0.0,
            "at least one derivative, e.g. Cl_pp = { sd = 0.2, relative = true }",
        ));
    }
    let mut nom = *nominal;
    let mut keys = Vec::new();
    let mut sd = Vec::new();
    let mut dist = Vec::new();
    for (k, u) in &spec.derivatives {
        let Some(x) = nom.by_key_mut(k) else {
            return Err(invalid(
                format!("uncertainty.{k}"),
                f64::NAN,
                "a derivative key (Cl_0, Cl_beta, Cl_p0, Cl_pbeta, Cl_pp, Cl_r, Cn_*, CY_*)",
            ));
        };
        if !u.sd.is_finite() || u.sd < 0.0 {
            return Err(invalid(format!("uncertainty.{k}.sd"), u.sd, "a finite number >= 0"));
        }
        keys.push(k.clone());
        sd.push(if u.relative { u.sd * x.abs() } else { u.sd });
        dist.push(u.distribution);
    }
    let n = keys.len();
    let mut r = vec![vec![0.0; n]; n];
    for (i, row) in r.iter_mut().enumerate() {
        row[i] = 1.0;
    }
    for c in &spec.correlation {
        let idx = |name: &str| keys.iter().position(|k| k == name);
        let (Some(i), Some(j)) = (idx(&c.between[0]), idx(&c.between[1])) else {
            return Err(invalid(
                format!("uncertainty.correlation {}-{}", c.between[0], c.between[1]),
                c.rho,
                "two distinct uncertain derivatives of this table",
            ));
        };
        if i == j || !c.rho.is_finite() || c.rho.abs() >= 1.0 {
            return Err(invalid(
                format!("uncertainty.correlation {}-{}.rho", c.between[0], c.between[1]),
                c.rho,
                "a number in (-1, 1) between two distinct derivatives",
            ));
        }
        r[i][j] = c.rho;
        r[j][i] = c.rho;
    }
    // Cholesky; a matrix that is not positive definite is a user error.
    let mut l = vec![vec![0.0; n]; n];
    for i in 0..n {
        for j in 0..=i {
            let s: f64 = (0..j).map(|k| l[i][k] * l[j][k]).sum();
            if i == j {
                let d = r[i][i] - s;
                if d.is_nan() || d <= 1e-12 {
                    return Err(invalid(
                        "uncertainty.correlation".into(),
                        d,
                        "a positive-definite correlation matrix",
                    ));
                }
                l[i][j] = d.sqrt();
            } else {
                l[i][j] = (r[i][j] - s) / l[j][j];
            }
        }
    }
    Ok(Prepared {
        keys,
        sd,
        dist,
        chol: l,
    })
}

/// Check a spec's keys, σ, sample count and correlations without a nominal derivative set (a
/// relative σ is checked when the nominal is known), so that a case reader can reject a bad
/// table before any point runs.
pub fn validate(spec: &UncertaintySpec) -> Result<(), SweepError> {
    prepare(spec, &Derivatives::default()).map(|_| ())
}

/// SplitMix64 (Steele, Lea & Flood 2014): a 64-bit counter through a bijective mixer.
struct SplitMix64(u64);

impl SplitMix64 {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    /// Uniform in (0, 1): 53 random bits, offset by half an ulp so that 0 never occurs.
    fn uniform(&mut self) -> f64 {
        ((self.next() >> 11) as f64 + 0.5) * (1.0 / (1u64 << 53) as f64)
    }
    /// The stream of sample `k`: the seed and the index mixed, so streams do not overlap in
    /// practice (each draws a few numbers from a 2⁶⁴ period).
    fn for_sample(seed: u64, k: u64) -> Self {
        let mut m = Self(seed);
        let a = m.next();
        let mut s = Self(a ^ k.wrapping_mul(0xD1B5_4A32_D192_ED03));
        s.next();
        s
    }
}

/// Standard normal CDF through the Chebyshev-fitted erfc of Numerical Recipes (|ε| < 1.2e-7):
/// the copula needs Φ only to map a correlated normal to a uniform, where 1e-7 is far below the
/// Monte Carlo error of any sample size this crate accepts.
fn normal_cdf(z: f64) -> f64 {
    let x = -z / std::f64::consts::SQRT_2;
    let t = 1.0 / (1.0 + 0.5 * x.abs());
    let y = t
        * (-x * x - 1.265_512_23
            + t * (1.000_023_68
                + t * (0.374_091_96
                    + t * (0.096_784_18
                        + t * (-0.186_288_06
                            + t * (0.278_868_07
                                + t * (-1.135_203_98
                                    + t * (1.488_515_87 + t * (-0.822_152_23 + t * 0.170_872_77)))))))))
            .exp();
    let erfc = if x >= 0.0 { y } else { 2.0 - y };
    0.5 * erfc
}

impl Prepared {
    /// The derivative set of sample `k`.
    fn sample(&self, nominal: &Derivatives, seed: u64, k: u64) -> Derivatives {
        let n = self.keys.len();
        let mut rng = SplitMix64::for_sample(seed, k);
        // Box–Muller, both values used.
        let mut normals = Vec::with_capacity(n + 1);
        while normals.len() < n {
            let (u1, u2) = (rng.uniform(), rng.uniform());
            let r = (-2.0 * u1.ln()).sqrt();
            let (s, c) = (std::f64::consts::TAU * u2).sin_cos();
            normals.push(r * c);
            normals.push(r * s);
        }
        let mut d = *nominal;
        for i in 0..n {
            let z: f64 = (0..=i).map(|j| self.chol[i][j] * normals[j]).sum();
            let dev = match self.dist[i] {
                Distribution::Normal => z,
                Distribution::Uniform => 3f64.sqrt() * (2.0 * normal_cdf(z) - 1.0),
            };
            if let Some(x) = d.by_key_mut(&self.keys[i]) {
                *x += self.sd[i] * dev;
            }
        }
        d
    }
}

/// The Monte Carlo band at one point.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct UncertaintyBand {
    /// Samples drawn.
    pub samples: usize,
    /// Fraction of the samples with a stable limit cycle.
    pub probability_wing_rock: f64,
    /// 5, 50 and 95 % quantiles of the amplitude among the samples with wing rock, rad.
    pub amplitude_quantiles: Option<[f64; 3]>,
    /// 5, 50 and 95 % quantiles of the period among the samples with wing rock, s.
    pub period_quantiles: Option<[f64; 3]>,
    /// Sample mean of the amplitude among the samples with wing rock, rad.
    pub amplitude_mean: Option<f64>,
    /// The delta-method band where Eq. 9 applies ([`delta_band`]).
    pub delta: Option<DeltaBand>,
}

/// The first-order (delta-method) band: $\sigma_A^2 = g^{\mathsf T}\Sigma g$ with
/// $g = \partial A/\partial x$ from docs/theory.md §5.7, and the normal quantiles
/// $A \pm 1.6449\sigma_A$; likewise the period through $\partial P/\partial C_{l_\beta} =
/// -P/(2C_{l_\beta})$ (Eq. 8 with Eq. 7).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct DeltaBand {
    /// Nominal amplitude (Eq. 9), rad.
    pub amplitude: f64,
    /// $\sigma_A$, rad.
    pub amplitude_sd: f64,
    /// Nominal period (Eq. 8), s.
    pub period: f64,
    /// $\sigma_P$, s.
    pub period_sd: f64,
    /// The 5 % and 95 % amplitude quantiles $A \mp 1.6449\sigma_A$, rad.
    pub amplitude_q05_q95: [f64; 2],
    /// The 5 % and 95 % period quantiles, s.
    pub period_q05_q95: [f64; 2],
}

/// The standard normal 95 % quantile.
pub const Z95: f64 = 1.644_853_626_951_472_2;

fn quantile(sorted: &[f64], p: f64) -> f64 {
    let h = (sorted.len() - 1) as f64 * p;
    let lo = h.floor() as usize;
    let hi = (lo + 1).min(sorted.len() - 1);
    sorted[lo] + (h - lo as f64) * (sorted[hi] - sorted[lo])
}

/// The delta-method band of a 1-DOF Eq. 9 case ($C_{l_0} = 0$, paper kinematics, a cycle);
/// `None` where Eq. 9 does not apply or a derivative outside it is uncertain (then only the
/// Monte Carlo band exists).
pub fn delta_band(case: &Case, spec: &UncertaintySpec) -> Result<Option<DeltaBand>, SweepError> {
    let p = prepare(spec, &case.derivatives)?;
    Ok(delta_prepared(case, &p))
}

fn delta_prepared(case: &Case, p: &Prepared) -> Option<DeltaBand> {
    if case.derivatives.cl0 != 0.0 {
        return None;
    }
    let s = closed_form::amplitude_sensitivities(case).ok()?;
    let c = closed_form::limit_cycle_from_case(case).ok()?;
    let mut ga = Vec::new();
    let mut gp = Vec::new();
    for k in &p.keys {
        let (a, t) = match k.as_str() {
            "Cl_p0" => (s.d_cl_p0, 0.0),
            "Cl_pbeta" => (s.d_cl_pbeta, 0.0),
            "Cl_pp" => (s.d_cl_pp, 0.0),
            "Cl_beta" => (s.d_cl_beta, -c.period / (2.0 * case.derivatives.cl_beta)),
            // The 1-DOF Eq. 9 depends on no other derivative (3-DOF keys, C_lr): zero gradient.
            "Cl_0" => return None,
            _ => (0.0, 0.0),
        };
        ga.push(a);
        gp.push(t);
    }
    // Σ = D R D with R = L Lᵀ: gᵀΣg = |Lᵀ D g|².
    let var = |g: &[f64]| -> f64 {
        let n = g.len();
        (0..n)
            .map(|j| (j..n).map(|i| p.chol[i][j] * p.sd[i] * g[i]).sum::<f64>().powi(2))
            .sum()
    };
    let (sa, sp) = (var(&ga).sqrt(), var(&gp).sqrt());
    Some(DeltaBand {
        amplitude: c.amplitude,
        amplitude_sd: sa,
        period: c.period,
        period_sd: sp,
        amplitude_q05_q95: [c.amplitude - Z95 * sa, c.amplitude + Z95 * sa],
        period_q05_q95: [c.period - Z95 * sp, c.period + Z95 * sp],
    })
}

/// The principal stable cycle of one sample: (amplitude rad, period s), or `None`.
fn stable_cycle(case: &Case, opts: &PredictOptions) -> Option<(f64, f64)> {
    let p = predict(case, opts).ok()?;
    p.outcome
        .cycles()
        .iter()
        .filter(|c| c.stable)
        .min_by(|a, b| a.amplitude.total_cmp(&b.amplitude))
        .map(|c| (c.amplitude, c.period))
}

/// The Monte Carlo band of `case` under `spec`, predicted with `opts` for every sample
/// (rayon-parallel, bit-identical at any thread count), with the delta-method band beside it.
/// A sample whose prediction fails or has no stable cycle counts as no wing rock.
pub fn monte_carlo(case: &Case, spec: &UncertaintySpec, opts: &PredictOptions) -> Result<UncertaintyBand, SweepError> {
    let p = prepare(spec, &case.derivatives)?;
    let results: Vec<Option<(f64, f64)>> = (0..spec.samples as u64)
        .into_par_iter()
        .map(|k| {
            let mut c = *case;
            c.derivatives = p.sample(&case.derivatives, spec.seed, k);
            stable_cycle(&c, opts)
        })
        .collect();
    let mut amps: Vec<f64> = results.iter().flatten().map(|r| r.0).collect();
    let mut pers: Vec<f64> = results.iter().flatten().map(|r| r.1).collect();
    let n_wr = amps.len();
    let mean = (n_wr > 0).then(|| amps.iter().sum::<f64>() / n_wr as f64);
    amps.sort_by(f64::total_cmp);
    pers.sort_by(f64::total_cmp);
    let q = |v: &[f64]| (!v.is_empty()).then(|| [quantile(v, 0.05), quantile(v, 0.5), quantile(v, 0.95)]);
    Ok(UncertaintyBand {
        samples: spec.samples,
        probability_wing_rock: n_wr as f64 / spec.samples as f64,
        amplitude_quantiles: q(&amps),
        period_quantiles: q(&pers),
        amplitude_mean: mean,
        delta: delta_prepared(case, &p),
    })
}
