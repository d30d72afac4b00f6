//! Running a sweep: build one model per configuration, then every point in parallel.
//!
//! * The models are built in parallel over configurations, each with its own sequential faer
//!   (`SolverOptions::threads = 1`): the parallelism is across configurations and points, never
//!   nested inside one LU factorisation. A single configuration is built with the pool's
//!   thread count, which only runs the two half-problem factorisations of a symmetric lattice
//!   side by side (faer stays sequential); the numbers are the same either way.
//! * Every point (configuration, flight, α) is an independent outer iteration on the shared,
//!   read-only model; rayon's indexed `collect` keeps the input order, and each point's
//!   arithmetic is sequential, so the result is identical whatever the thread count.
//! * A point that fails (an aerodynamic table asked outside its range, an overflowing
//!   linearization) is kept as a row with [`AlphaPoint::error`]; the other points are computed
//!   regardless. Errors that end the sweep (a model build, a cycle detail) are reported for the
//!   first failing item in input order (not the first to fail in time), for the same reason.

use crate::detail::{CycleDetail, cycle_detail};
use crate::error::SweepError;
use crate::progress::Progress;
use crate::results::{AlphaPoint, ConfigurationInfo, Counts, MaxAmplitude, Series, SweepResult, Timing};
use crate::spec::{ALPHA_MATCH, Configuration, DetailSelection, FlightPoint, SweepOptions, SweepSpec};
use rayon::prelude::*;
use std::time::Instant;
use wingrock_dynamics::{BarredDerivatives, Case, Derivatives, Eq5Roll, ReferenceGeometry};
use wingrock_model::{AerodynamicModel, LinearDerivatives, linear_derivatives};
use wingrock_solver::{
    Dof, LinearStability, OnsetOptions, OnsetReport, OuterOutcome, SolverError, linear_stability_3dof,
    linear_stability_roll, onset_alpha, outer_iteration,
};

/// Run `spec`, reporting progress to `progress`.
pub fn run(spec: &SweepSpec, progress: &dyn Progress) -> Result<SweepResult, SweepError> {
    let result = run_inner(spec, progress);
    progress.finish();
    result
}

fn first_error<T>(items: Vec<Result<T, SweepError>>) -> Result<Vec<T>, SweepError> {
    items.into_iter().collect()
}

fn run_inner(spec: &SweepSpec, progress: &dyn Progress) -> Result<SweepResult, SweepError> {
    spec.validate()?;
    let (nc, nf, na) = (spec.configurations.len(), spec.flights.len(), spec.alphas.len());
    let n_points = nc * nf * na;
    let n_series = nc * nf;
    progress.set_total((n_points + n_series) as u64);

    let t0 = Instant::now();
    let models = build_models(spec)?;
    let build = t0.elapsed().as_secs_f64();

    let t1 = Instant::now();
    // A failing point is a row with its reason, never the end of the sweep (issue 13).
    let points: Vec<AlphaPoint> = (0..n_points)
        .into_par_iter()
        .map(|k| {
            let p = point_task(&models, spec, k);
            progress.advance(1);
            p
        })
        .collect();
    let points_time = t1.elapsed().as_secs_f64();

    let t2 = Instant::now();
    let series: Vec<Series> = (0..n_series)
        .into_par_iter()
        .map(|k| {
            let (onset, note) = onset_task(&models, spec, k);
            let s = aggregate(k / nf, k % nf, &points[k * na..(k + 1) * na], onset, note);
            progress.advance(1);
            s
        })
        .collect();
    let onset_time = t2.elapsed().as_secs_f64();

    let t3 = Instant::now();
    let references: Vec<(f64, f64)> = models
        .iter()
        .map(|m| (m.reference_span(), m.reference_area()))
        .collect();
    let mut result = assemble(spec, &references, points, series, progress)?;
    result.timing = Timing {
        build,
        points: points_time,
        onset: onset_time,
        details: t3.elapsed().as_secs_f64(),
    };
    Ok(result)
}

/// The models of every configuration, in input order.
pub(crate) fn build_models(spec: &SweepSpec) -> Result<Vec<crate::oracle::SharedModel>, SweepError> {
    let nc = spec.configurations.len();
    // One configuration: its lattice may use the pool's threads (not nested in anything);
    // several: one sequential build per worker.
    let threads = if nc == 1 { rayon::current_num_threads() } else { 1 };
    first_error(
        spec.configurations
            .par_iter()
            .map(|c| c.aero.build_named(&c.name, threads))
            .collect(),
    )
}

/// Point `k` (configuration-major, then flight, then α): a failing point is a row with its
/// reason, never the end of the sweep (issue 13).
pub(crate) fn point_task(models: &[crate::oracle::SharedModel], spec: &SweepSpec, k: usize) -> AlphaPoint {
    let (nf, na) = (spec.flights.len(), spec.alphas.len());
    let (ci, fi, ai) = (k / (nf * na), (k / na) % nf, k % na);
    let base = AlphaPoint {
        configuration: ci,
        flight: fi,
        alpha: spec.alphas[ai],
        iteration: None,
        linear: None,
        origin: None,
        error: None,
    };
    match point(
        models[ci].as_ref(),
        &spec.configurations[ci],
        &spec.flights[fi],
        spec.alphas[ai],
        &spec.options,
    ) {
        Ok((iteration, linear, origin)) => AlphaPoint {
            iteration: Some(iteration),
            linear: Some(linear),
            origin,
            ..base
        },
        Err(e) => AlphaPoint {
            error: Some(match e {
                // The row already names configuration, flight and α.
                SweepError::Point { source, .. } => source.to_string(),
                other => other.to_string(),
            }),
            ..base
        },
    }
}

/// The onset search of series `k` (configuration-major, then flight), with its note.
pub(crate) fn onset_task(
    models: &[crate::oracle::SharedModel],
    spec: &SweepSpec,
    k: usize,
) -> (Option<OnsetReport>, Option<String>) {
    let nf = spec.flights.len();
    let (ci, fi) = (k / nf, k % nf);
    onset(models[ci].as_ref(), &spec.configurations[ci], &spec.flights[fi], spec)
}

/// The result from every point and series: the series' tallies, the cycle details (which need
/// the spec, not the models) and the configuration table. `references` are the models'
/// (span, area).
pub(crate) fn assemble(
    spec: &SweepSpec,
    references: &[(f64, f64)],
    points: Vec<AlphaPoint>,
    series: Vec<Series>,
    progress: &dyn Progress,
) -> Result<SweepResult, SweepError> {
    let na = spec.alphas.len();
    let n_points = points.len();
    let chosen = detail_points(&points, &series, &spec.options.details, na);
    progress.set_total((n_points + series.len() + chosen.len()) as u64);
    let details = first_error(
        chosen
            .par_iter()
            .map(|&k| {
                let d = detail(&points[k], &spec.configurations[points[k].configuration], &spec.options);
                progress.advance(1);
                d
            })
            .collect(),
    )?;
    Ok(SweepResult {
        configurations: spec
            .configurations
            .iter()
            .zip(references)
            .map(|(c, &(span, area))| ConfigurationInfo {
                name: c.name.clone(),
                aero: c.aero.label(),
                reference_span: span,
                reference_area: area,
            })
            .collect(),
        flights: spec.flights.clone(),
        points,
        series,
        details,
        timing: Timing::default(),
    })
}

fn point_error(c: &Configuration, f: &FlightPoint, alpha: f64, source: SolverError) -> SweepError {
    SweepError::Point {
        configuration: c.name.clone(),
        flight: f.name.clone(),
        alpha_deg: crate::error::degrees(alpha),
        source,
    }
}

type PointParts = (
    wingrock_solver::OuterIteration,
    LinearDerivatives,
    Option<LinearStability>,
);

fn point(
    model: &(dyn AerodynamicModel + Send + Sync),
    c: &Configuration,
    f: &FlightPoint,
    alpha: f64,
    o: &SweepOptions,
) -> Result<PointParts, SweepError> {
    let fail = |e: SolverError| point_error(c, f, alpha, e);
    let flight = f.at(alpha);
    let iteration = outer_iteration(model, &flight, &c.mass, &o.outer).map_err(fail)?;
    let three = o.outer.dof == Dof::Three;
    let linear = linear_derivatives(model, alpha, o.outer.limit_step, three).map_err(|e| fail(e.into()))?;
    let case = Case {
        flight,
        mass: c.mass,
        reference: ReferenceGeometry {
            area: model.reference_area(),
            span: model.reference_span(),
        },
        derivatives: linear_case(&linear),
    };
    let origin = match o.outer.dof {
        Dof::One => {
            let m = Eq5Roll::from_case(&case, o.outer.kinematics);
            let guess = -m.l0 / (m.sin_alpha * m.l_beta);
            linear_stability_roll(&m, if guess.is_finite() { guess } else { 0.0 })
                .ok()
                .map(|(_, s)| s)
        }
        // An overflowing linearization leaves the trim's stability unknown, as for 1-DOF.
        Dof::Three => linear_stability_3dof(&BarredDerivatives::from_case(&case)).ok(),
    };
    Ok((iteration, linear, origin))
}

/// The zero-amplitude derivative set (nonlinear slopes zero).
fn linear_case(l: &LinearDerivatives) -> Derivatives {
    let (cl_r, cn_r, cy_r) = l.yaw_rate.map_or((0.0, 0.0, 0.0), |r| (r.cl_r, r.cn_r, r.cy_r));
    Derivatives {
        cl0: l.cl0,
        cl_beta: l.cl_beta,
        cl_p0: l.cl_p,
        cn0: l.cn0,
        cn_beta: l.cn_beta,
        cn_p0: l.cn_p,
        cy0: l.cy0,
        cy_beta: l.cy_beta,
        cy_p: l.cy_p,
        cl_r,
        cn_r,
        cy_r,
        ..Default::default()
    }
}

fn onset(
    model: &(dyn AerodynamicModel + Send + Sync),
    c: &Configuration,
    f: &FlightPoint,
    spec: &SweepSpec,
) -> (Option<OnsetReport>, Option<String>) {
    let mut grid = spec.alphas.clone();
    grid.sort_by(f64::total_cmp);
    grid.dedup();
    let (onset, onset_note) = if grid.len() < 2 {
        (
            None,
            Some("the onset search needs at least 2 angles of attack".to_string()),
        )
    } else {
        let options = OnsetOptions {
            dof: spec.options.outer.dof,
            ..spec.options.onset
        };
        match onset_alpha(model, &f.at(grid[0]), &c.mass, &grid, &options) {
            Ok(r) => (Some(r), None),
            Err(e) => (None, Some(format!("onset search failed: {e}"))),
        }
    };
    (onset, onset_note)
}

/// The tallies of one series from its points (in α input order) and its onset search.
pub(crate) fn aggregate(
    ci: usize,
    fi: usize,
    points: &[AlphaPoint],
    onset: Option<OnsetReport>,
    onset_note: Option<String>,
) -> Series {
    let mut counts = Counts::default();
    let mut max_amplitude: Option<MaxAmplitude> = None;
    let mut range: Option<(f64, f64)> = None;
    for p in points {
        match p.iteration.as_ref().map(|i| &i.outcome) {
            Some(OuterOutcome::Converged { .. }) => counts.limit_cycle += 1,
            Some(OuterOutcome::NoLimitCycle { .. }) => counts.no_limit_cycle += 1,
            Some(OuterOutcome::NotConverged { .. }) => counts.not_converged += 1,
            None => counts.failed += 1,
        }
        if let Some(cy) = p.wing_rock() {
            // Strictly greater: the first α of equal amplitude wins, whatever the order of work.
            if max_amplitude.is_none_or(|m| cy.amplitude > m.amplitude) {
                max_amplitude = Some(MaxAmplitude {
                    alpha: p.alpha,
                    amplitude: cy.amplitude,
                    period: cy.period,
                });
            }
            range = Some(match range {
                None => (p.alpha, p.alpha),
                Some((lo, hi)) => (lo.min(p.alpha), hi.max(p.alpha)),
            });
        }
    }
    Series {
        configuration: ci,
        flight: fi,
        onset,
        onset_note,
        max_amplitude,
        wing_rock_range: range,
        counts,
    }
}

/// Indices (into the points) of the requested details, in point order.
fn detail_points(points: &[AlphaPoint], series: &[Series], sel: &DetailSelection, na: usize) -> Vec<usize> {
    let mut out = Vec::new();
    for (k, s) in series.iter().enumerate() {
        let range = k * na..(k + 1) * na;
        match sel {
            DetailSelection::None => {}
            DetailSelection::AtMaxAmplitude => {
                if let Some(m) = s.max_amplitude
                    && let Some(i) = range.clone().find(|&i| points[i].alpha == m.alpha)
                {
                    out.push(i);
                }
            }
            DetailSelection::Alphas(list) => {
                for i in range.clone() {
                    let p = &points[i];
                    if p.cycle().is_some() && list.iter().any(|&a| (a - p.alpha).abs() <= ALPHA_MATCH) {
                        out.push(i);
                    }
                }
            }
        }
    }
    out.sort_unstable();
    out.dedup();
    out
}

fn detail(p: &AlphaPoint, c: &Configuration, o: &SweepOptions) -> Result<CycleDetail, SweepError> {
    let Some(OuterOutcome::Converged { cycle, case, .. }) = p.iteration.as_ref().map(|i| &i.outcome) else {
        return Err(SweepError::detail(&c.name, p.alpha, "no converged limit cycle"));
    };
    let parts = cycle_detail(case, cycle, o.outer.dof, o.outer.kinematics, &o.detail)
        .map_err(|e| SweepError::detail(&c.name, p.alpha, e))?;
    Ok(CycleDetail {
        configuration: p.configuration,
        flight: p.flight,
        alpha: p.alpha,
        dof: o.outer.dof,
        cycle: cycle.clone(),
        derivatives: case.derivatives,
        theory_loop: parts.theory_loop,
        simulated_loop: parts.simulated_loop,
        simulation: parts.simulation,
        history: parts.history,
        last_cycles: parts.last_cycles,
        ellipse: parts.ellipse,
    })
}
