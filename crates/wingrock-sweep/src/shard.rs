//! Sharded sweeps (docs/cluster.md): every point and every series' onset search is an
//! independent task, so a sweep splits into `N` deterministic shares that separate processes
//! (a Slurm job array, a pool of machines) compute, and [`merge`] joins their results into the
//! [`SweepResult`] that [`run`](crate::run()) gives on one machine.
//!
//! Tasks are numbered as the single run orders them: points `0..P` (configuration-major, then
//! flight, then α in input order), then series onsets `P..P+S`. Shard `k` of `N` (1-based)
//! owns the tasks `t` with `t mod N = k - 1`: round robin, so that a share holds every N-th α
//! and the expensive high-α points spread over the shards. Each task is the same sequential
//! computation on the same read-only model as in the single run, and the cycle details (which
//! need only the converged points and the spec) are computed at the merge exactly as the single
//! run computes them, so the merged result is equal to the single run's, bit for bit.

use crate::error::SweepError;
use crate::progress::Progress;
use crate::results::{AlphaPoint, SweepResult};
use crate::run::{aggregate, assemble, build_models, onset_task, point_task};
use crate::spec::SweepSpec;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use wingrock_solver::OnsetReport;

/// Largest number of shards accepted: far more than any job array needs, small enough that an
/// index never overflows.
pub const MAX_SHARDS: usize = 1 << 20;

/// Shard `index` of `count` (1-based, as a job array's task IDs `1..=N`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct Shard {
    index: usize,
    count: usize,
}

impl Shard {
    /// Validate `1 <= index <= count <= MAX_SHARDS`.
    pub fn new(index: usize, count: usize) -> Result<Self, SweepError> {
        if count == 0 || count > MAX_SHARDS {
            return Err(SweepError::InvalidInput {
                field: "shard count N",
                value: count as f64,
                expected: "a whole number from 1 to 1048576",
            });
        }
        if index == 0 || index > count {
            return Err(SweepError::InvalidInput {
                field: "shard index K",
                value: index as f64,
                expected: "a whole number from 1 to N (K/N)",
            });
        }
        Ok(Self { index, count })
    }

    /// The 1-based index `K`.
    pub fn index(&self) -> usize {
        self.index
    }

    /// The number of shards `N`.
    pub fn count(&self) -> usize {
        self.count
    }

    /// Whether task `t` (points first, then series onsets) belongs to this shard.
    pub fn owns(&self, task: usize) -> bool {
        task % self.count == self.index - 1
    }
}

/// One computed point, with its task number.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ShardPoint {
    /// Index into the single run's points.
    pub index: usize,
    /// The point.
    pub point: AlphaPoint,
}

/// One series' onset search, with its series number.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ShardOnset {
    /// Index into the single run's series.
    pub index: usize,
    /// The onset report, if the search ran.
    pub onset: Option<OnsetReport>,
    /// Why it is missing, or what limited it.
    pub note: Option<String>,
}

/// What one shard computed.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ShardResult {
    /// Which shard.
    pub shard: Shard,
    /// Points of the whole sweep (so that a merge can check it has the same sweep).
    pub n_points: usize,
    /// Series of the whole sweep.
    pub n_series: usize,
    /// Reference span and area of each configuration's model.
    pub references: Vec<(f64, f64)>,
    /// This shard's points, in task order.
    pub points: Vec<ShardPoint>,
    /// This shard's onset searches, in task order.
    pub onsets: Vec<ShardOnset>,
}

fn sizes(spec: &SweepSpec) -> (usize, usize) {
    let (nc, nf, na) = (spec.configurations.len(), spec.flights.len(), spec.alphas.len());
    (nc * nf * na, nc * nf)
}

/// Compute `shard`'s share of `spec`.
pub fn run_shard(spec: &SweepSpec, shard: Shard, progress: &dyn Progress) -> Result<ShardResult, SweepError> {
    let result = (|| {
        spec.validate()?;
        let (n_points, n_series) = sizes(spec);
        let tasks: Vec<usize> = (0..n_points + n_series).filter(|&t| shard.owns(t)).collect();
        progress.set_total(tasks.len() as u64);
        let models = build_models(spec)?;
        let points = tasks
            .par_iter()
            .filter(|&&t| t < n_points)
            .map(|&k| {
                let point = point_task(&models, spec, k);
                progress.advance(1);
                ShardPoint { index: k, point }
            })
            .collect();
        let onsets = tasks
            .par_iter()
            .filter(|&&t| t >= n_points)
            .map(|&t| {
                let (onset, note) = onset_task(&models, spec, t - n_points);
                progress.advance(1);
                ShardOnset {
                    index: t - n_points,
                    onset,
                    note,
                }
            })
            .collect();
        Ok(ShardResult {
            shard,
            n_points,
            n_series,
            references: models
                .iter()
                .map(|m| (m.reference_span(), m.reference_area()))
                .collect(),
            points,
            onsets,
        })
    })();
    progress.finish();
    result
}

fn merge_error(reason: String) -> SweepError {
    SweepError::Merge { reason }
}

/// Join the shares of `spec` into the single run's result: every shard of the same `N`
/// exactly once, each task once.
pub fn merge(spec: &SweepSpec, shards: Vec<ShardResult>, progress: &dyn Progress) -> Result<SweepResult, SweepError> {
    let result = (|| {
        spec.validate()?;
        let (n_points, n_series) = sizes(spec);
        let Some(first) = shards.first() else {
            return Err(merge_error("no shard results given".into()));
        };
        let count = first.shard.count();
        let references = first.references.clone();
        let mut seen = vec![false; count];
        for s in &shards {
            if s.shard.count() != count {
                return Err(merge_error(format!(
                    "shard {}/{} does not belong to a split into {count}",
                    s.shard.index(),
                    s.shard.count()
                )));
            }
            if (s.n_points, s.n_series) != (n_points, n_series) {
                return Err(merge_error(format!(
                    "shard {}/{count} has {} points and {} series: expected {n_points} and {n_series} (another sweep?)",
                    s.shard.index(),
                    s.n_points,
                    s.n_series
                )));
            }
            if s.references != references {
                return Err(merge_error(format!(
                    "shard {}/{count} built models with other reference values than shard {}/{count}",
                    s.shard.index(),
                    first.shard.index()
                )));
            }
            if std::mem::replace(&mut seen[s.shard.index() - 1], true) {
                return Err(merge_error(format!("shard {}/{count} given twice", s.shard.index())));
            }
        }
        if let Some(k) = seen.iter().position(|&v| !v) {
            return Err(merge_error(format!("shard {}/{count} is missing", k + 1)));
        }
        let mut points: Vec<Option<AlphaPoint>> = vec![None; n_points];
        let mut onsets: Vec<Option<(Option<OnsetReport>, Option<String>)>> = vec![None; n_series];
        for s in shards {
            let k = s.shard.index();
            for p in s.points {
                if p.index >= n_points || !s.shard.owns(p.index) || points[p.index].is_some() {
                    return Err(merge_error(format!(
                        "shard {k}/{count} holds point {} that is not its own",
                        p.index
                    )));
                }
                points[p.index] = Some(p.point);
            }
            for o in s.onsets {
                if o.index >= n_series || !s.shard.owns(n_points + o.index) || onsets[o.index].is_some() {
                    return Err(merge_error(format!(
                        "shard {k}/{count} holds series {} that is not its own",
                        o.index
                    )));
                }
                onsets[o.index] = Some((o.onset, o.note));
            }
        }
        let points: Vec<AlphaPoint> = points
            .into_iter()
            .enumerate()
            .map(|(k, p)| {
                p.ok_or_else(|| merge_error(format!("point {k} is missing from shard {}/{count}", k % count + 1)))
            })
            .collect::<Result<_, _>>()?;
        let na = spec.alphas.len();
        let nf = spec.flights.len();
        let series = onsets
            .into_iter()
            .enumerate()
            .map(|(k, o)| {
                let (onset, note) = o.ok_or_else(|| {
                    merge_error(format!(
                        "series {k} is missing from shard {}/{count}",
                        (n_points + k) % count + 1
                    ))
                })?;
                Ok(aggregate(k / nf, k % nf, &points[k * na..(k + 1) * na], onset, note))
            })
            .collect::<Result<Vec<_>, SweepError>>()?;
        assemble(spec, &references, points, series, progress)
    })();
    progress.finish();
    result
}
