//! Regenerates docs/validation/unsteady.md and its figures (docs/figures/unsteady_*.svg):
//! `cargo run --release -p wingrock-unsteady --example validate_unsteady > docs/validation/unsteady.md`
//! (figures are written relative to the working directory, which must be the repository root).
//! Takes about 15 minutes on two cores.

use std::fmt::Write as _;
use std::time::Instant;
use wingrock_aero::{
    AeroModel, Geometry, LatticeSpec, MomentReference, ReferenceOverrides, SolverOptions, Spacing, Wing,
};
use wingrock_unsteady::*;

type R<T> = Result<T, Box<dyn std::error::Error>>;

fn delta(sweep_deg: f64) -> R<Geometry> {
    Ok(Geometry::new(
        Wing::delta(sweep_deg.to_radians(), 1.0)?,
        None,
        MomentReference::new(0.6, 0.0, 0.0)?,
        ReferenceOverrides::default(),
    )?)
}

fn rect(ar: f64) -> R<Geometry> {
    Ok(Geometry::new(
        Wing::trapezoid_from_aspect_ratio(ar, 1.0, 1.0, 0.0)?,
        None,
        MomentReference::new(0.25, 0.0, 0.0)?,
        ReferenceOverrides::default(),
    )?)
}

/// A minimal SVG line chart (the CLI owns the real plots; this keeps the example free of them).
fn svg(title: &str, xl: &str, yl: &str, series: &[(&str, Vec<(f64, f64)>, bool)]) -> String {
    let (w, h, m) = (720.0, 480.0, 60.0);
    let pts: Vec<(f64, f64)> = series
        .iter()
        .flat_map(|s| s.1.iter().copied())
        .filter(|p| p.0.is_finite() && p.1.is_finite())
        .collect();
    let (mut x0, mut x1, mut y0, mut y1) = (f64::INFINITY, f64::NEG_INFINITY, f64::INFINITY, f64::NEG_INFINITY);
    for &(x, y) in &pts {
        x0 = x0.min(x);
        x1 = x1.max(x);
        y0 = y0.min(y);
        y1 = y1.max(y);
    }
    if x1.partial_cmp(&x0) != Some(std::cmp::Ordering::Greater) {
        x1 = x0 + 1.0;
    }
    if y1.partial_cmp(&y0) != Some(std::cmp::Ordering::Greater) {
        y1 = y0 + 1.0;
    }
    let pad = 0.05 * (y1 - y0);
    y0 -= pad;
    y1 += pad;
    let sx = |x: f64| m + (x - x0) / (x1 - x0) * (w - 2.0 * m);
    let sy = |y: f64| h - m - (y - y0) / (y1 - y0) * (h - 2.0 * m);
    let colors = [
        "#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b", "#e377c2", "#7f7f7f",
    ];
    let mut s = format!(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{w}\" height=\"{h}\" font-family=\"sans-serif\" font-size=\"12\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
    );
    let _ = writeln!(
        s,
        "<text x=\"{}\" y=\"24\" text-anchor=\"middle\" font-size=\"15\">{title}</text>",
        w / 2.0
    );
    let _ = writeln!(
        s,
        "<rect x=\"{m}\" y=\"{m}\" width=\"{}\" height=\"{}\" fill=\"none\" stroke=\"black\"/>",
        w - 2.0 * m,
        h - 2.0 * m
    );
    for k in 0..=4 {
        let fx = x0 + (x1 - x0) * k as f64 / 4.0;
        let fy = y0 + (y1 - y0) * k as f64 / 4.0;
        let _ = writeln!(
            s,
            "<text x=\"{:.1}\" y=\"{:.1}\" text-anchor=\"middle\">{:.3}</text>",
            sx(fx),
            h - m + 16.0,
            fx
        );
        let _ = writeln!(
            s,
            "<text x=\"{:.1}\" y=\"{:.1}\" text-anchor=\"end\">{:.3}</text>",
            m - 4.0,
            sy(fy) + 4.0,
            fy
        );
    }
    let _ = writeln!(
        s,
        "<text x=\"{}\" y=\"{}\" text-anchor=\"middle\">{xl}</text>",
        w / 2.0,
        h - 14.0
    );
    let _ = writeln!(
        s,
        "<text x=\"16\" y=\"{}\" text-anchor=\"middle\" transform=\"rotate(-90 16 {})\">{yl}</text>",
        h / 2.0,
        h / 2.0
    );
    for (i, (label, p, markers)) in series.iter().enumerate() {
        let c = colors[i % colors.len()];
        if *markers {
            for &(x, y) in p.iter().filter(|p| p.0.is_finite() && p.1.is_finite()) {
                let _ = writeln!(
                    s,
                    "<circle cx=\"{:.1}\" cy=\"{:.1}\" r=\"2\" fill=\"{c}\"/>",
                    sx(x),
                    sy(y)
                );
            }
        } else {
            let d: Vec<String> = p
                .iter()
                .filter(|p| p.0.is_finite() && p.1.is_finite())
                .map(|&(x, y)| format!("{:.1},{:.1}", sx(x), sy(y)))
                .collect();
            let _ = writeln!(
                s,
                "<polyline fill=\"none\" stroke=\"{c}\" stroke-width=\"1.5\" points=\"{}\"/>",
                d.join(" ")
            );
        }
        let _ = writeln!(
            s,
            "<text x=\"{}\" y=\"{}\" fill=\"{c}\">{label}</text>",
            m + 10.0,
            m + 16.0 + 14.0 * i as f64
        );
    }
    s + "</svg>\n"
}

fn write_fig(name: &str, body: &str) -> R<()> {
    std::fs::create_dir_all("docs/figures")?;
    std::fs::write(format!("docs/figures/{name}"), body)?;
    Ok(())
}

/// Equivalent roll stiffness C_l,phi and damping C_lp (per p-bar) from the first harmonic of the
/// last full cycle of a forced roll.
fn forced(lattice: &UnsteadyLattice, k: f64, amp_deg: f64, cycles: usize) -> R<(f64, f64)> {
    let (_, b, _) = lattice.lattice().reference();
    let amp = amp_deg.to_radians();
    let omega = 2.0 * k / b;
    let period = 2.0 * std::f64::consts::PI / omega;
    let hold = 5.0;
    let out = lattice.run(
        &Motion::ForcedRoll(ForcedRoll {
            phi0: 0.0,
            amplitude: amp,
            reduced_frequency: k,
            hold,
        }),
        hold + cycles as f64 * period,
        None,
    )?;
    let samples: Vec<(f64, f64)> = out
        .history
        .time
        .iter()
        .zip(&out.history.coefficients)
        .map(|(&t, c)| (t, c.Cl))
        .collect();
    // φ = A sin Ωτ over the last cycle: the sine coefficient is in phase with φ, the cosine one
    // with p
    let (cq, cin) = wingrock_unsteady::identify::first_harmonic(&samples, hold + (cycles - 1) as f64 * period, omega);
    Ok((cin / amp, cq / (amp * omega * b / 2.0)))
}

fn main() -> R<()> {
    let t_start = Instant::now();
    let mut md = String::new();
    let d = UnsteadyOptions::default();
    // SECTIONS=5,6 runs only those sections (their fragments concatenate in order into the same
    // document), so the long ones can run side by side on two cores
    let sections: Vec<u32> = std::env::var("SECTIONS")
        .ok()
        .map(|v| v.split(',').filter_map(|x| x.trim().parse().ok()).collect())
        .unwrap_or_else(|| (1..=7).collect());
    let want = |n: u32| sections.contains(&n);
    let g80 = delta(80.0)?;
    let spec = LatticeSpec::new(8, 8, Spacing::Uniform);
    if want(1) {
        let _ = writeln!(md, "## Unsteady vortex lattice with leading-edge separation\n");
        let _ = writeln!(
            md,
            "Generated by `cargo run --release -p wingrock-unsteady --example validate_unsteady > docs/validation/unsteady.md` (figures in `docs/figures/unsteady_*.svg`). Default settings unless a row says otherwise: time step {} c_r/V, wake length {} c_r, core fraction {}, far wake {:?}, Kutta {:?}, apex {:?}, lattice 8 x 8 per semispan (uniform), leading-edge separation on for the deltas. Model and method: docs/unsteady.md. `SECTIONS=5,6` generates only those sections, whose fragments concatenate in order.\n",
            d.time_step, d.wake_length, d.core_fraction, d.far_wake, d.kutta, d.apex
        );
    }
    if want(1) {
        // 1. attached steady limit
        let _ = writeln!(md, "### 1. Attached flow: the steady limit\n");
        let _ = writeln!(
            md,
            "Impulsive start at α = 5°, leading-edge separation off, 8 x 8 lattice, Δt = 0.125 c_r/V, wake 8 c_r, run to t = 30 c_r/V, against the steady ring solve with a flat wake along the freestream on the same lattice (`steady_solve`). The issue's bound is 0.5 %.\n"
        );
        let _ = writeln!(
            md,
            "| wing | C_L unsteady, t = 30 | C_L steady ring solve | gap |\n|---|---|---|---|"
        );
        for (name, g) in [("80° delta", delta(80.0)?), ("rectangle, A = 4", rect(4.0)?)] {
            let spec = LatticeSpec::new(8, 8, Spacing::Uniform);
            let a = 5f64.to_radians();
            let opts = UnsteadyOptions {
                leading_edge_separation: false,
                time_step: 0.125,
                wake_length: 8.0,
                ..d
            };
            let out = UnsteadyLattice::new(&g, &spec, a, opts)?.run(&Motion::Impulsive { beta: 0.0 }, 30.0, None)?;
            let cl = out.history.coefficients.last().map_or(f64::NAN, |c| c.CL);
            let st = steady_solve(&RingLattice::new(&g, &spec)?, a, 0.0, [a.cos(), 0.0, a.sin()])?
                .coefficients
                .CL;
            let _ = writeln!(md, "| {name} | {cl:.5} | {st:.5} | {:+.2} % |", 100.0 * (cl / st - 1.0));
        }
    }
    if want(2) {
        // 2. sudden start against Wagner
        let _ = writeln!(md, "\n### 2. Sudden start against the Wagner function\n");
        let _ = writeln!(
            md,
            "Rectangles at α = 5°, leading-edge separation off, 4 chordwise x (2 A) spanwise panels per semispan, Δt = 0.125 c/V, wake 20 c. C_L(t)/C_L(t = 60) against s = 2Vt/c. The Wagner function (2-D) in R. T. Jones' approximation Φ(s) = 1 − 0.165 e^(−0.0455 s) − 0.335 e^(−0.3 s) (NACA Report 681, 1940) is the large-aspect-ratio limit; finite wings rise faster toward a lower steady value (Katz & Plotkin, *Low-Speed Aerodynamics*, 2nd ed., Figs. 13.34–13.35, show the same ordering for A = 4 to 20; their plotted values were not available here to compare point by point).\n"
        );
        let _ = writeln!(
            md,
            "| s = 2Vt/c | Wagner Φ(s) | A = 4 | A = 8 | A = 20 |\n|---|---|---|---|---|"
        );
        let wagner = |s: f64| 1.0 - 0.165 * (-0.0455 * s).exp() - 0.335 * (-0.3 * s).exp();
        let mut curves: Vec<(String, Vec<(f64, f64)>)> = Vec::new();
        let mut cols: Vec<Vec<(f64, f64)>> = Vec::new();
        for ar in [4.0, 8.0, 20.0] {
            let g = rect(ar)?;
            let spec = LatticeSpec::new((2.0 * ar) as usize, 4, Spacing::Uniform);
            let opts = UnsteadyOptions {
                leading_edge_separation: false,
                time_step: 0.125,
                wake_length: 20.0,
                ..d
            };
            let out = UnsteadyLattice::new(&g, &spec, 5f64.to_radians(), opts)?.run(
                &Motion::Impulsive { beta: 0.0 },
                30.0,
                None,
            )?;
            let last = out.history.coefficients.last().map_or(f64::NAN, |c| c.CL);
            let pts: Vec<(f64, f64)> = out
                .history
                .time
                .iter()
                .zip(&out.history.coefficients)
                .skip(1)
                .map(|(&t, c)| (2.0 * t, c.CL / last))
                .collect();
            curves.push((format!("A = {ar}"), pts.clone()));
            cols.push(pts);
        }
        for s in [1.0, 2.0, 5.0, 10.0, 20.0, 40.0] {
            let at = |p: &Vec<(f64, f64)>| {
                p.iter()
                    .min_by(|a, b| (a.0 - s).abs().total_cmp(&(b.0 - s).abs()))
                    .map_or(f64::NAN, |q| q.1)
            };
            let _ = writeln!(
                md,
                "| {s} | {:.3} | {:.3} | {:.3} | {:.3} |",
                wagner(s),
                at(&cols[0]),
                at(&cols[1]),
                at(&cols[2])
            );
        }
        let mut ser: Vec<(&str, Vec<(f64, f64)>, bool)> = vec![(
            "Wagner (Jones)",
            (1..=120)
                .map(|k| {
                    let s = k as f64 * 0.5;
                    (s, wagner(s))
                })
                .collect(),
            false,
        )];
        for (l, p) in &curves {
            ser.push((l.as_str(), p.clone(), false));
        }
        write_fig(
            "unsteady_wagner.svg",
            &svg("Sudden start: C_L(t)/C_L(end)", "s = 2Vt/c", "C_L / C_L(end)", &ser),
        )?;
        let _ = writeln!(md, "\n![sudden start](../figures/unsteady_wagner.svg)\n");
    }
    if want(3) {
        // 3. C_L(alpha) with separation against TN D-3767
        let _ = writeln!(
            md,
            "### 3. Lift with leading-edge separation against TN D-3767 Fig. 12\n"
        );
        let _ = writeln!(
            md,
            "Impulsive start, run to t = 8 c_r/V, default settings; the last column is the change of the separated C_L from t = 6 to t = 8 (how steady the flow is); measured points from `fixtures/polhamus_tnd3767_fig12_cl_vs_alpha.csv` (Polhamus, NASA TN D-3767, 1966, Fig. 12). The goal is 0.05.\n"
        );
        let _ = writeln!(
            md,
            "| A | α deg | C_L measured | C_L UVLM separated | C_L UVLM attached | error (separated) | change t 6 → 8 |\n|---|---|---|---|---|---|---|"
        );
        let csv = std::fs::read_to_string("fixtures/polhamus_tnd3767_fig12_cl_vs_alpha.csv")?;
        let mut worst = [0.0f64; 2];
        let mut cl_fig: Vec<(String, Vec<(f64, f64)>, bool)> = Vec::new();
        for (ai, ar) in [1.0f64, 1.5].iter().enumerate() {
            let sweep = (4.0 / ar).atan().to_degrees();
            let g = delta(sweep)?;
            let spec = LatticeSpec::new(8, 8, Spacing::Uniform);
            let mut meas = Vec::new();
            let mut calc = Vec::new();
            for line in csv.lines().skip(1) {
                let f: Vec<&str> = line.split(',').collect();
                let (a_r, alpha, cl): (f64, f64, f64) = (f[0].parse()?, f[1].parse()?, f[2].parse()?);
                if (a_r - ar).abs() > 1e-9 || !(4.0..=25.0).contains(&alpha) {
                    continue;
                }
                let a = alpha.to_radians();
                let run = |sep: bool| -> R<(f64, f64)> {
                    let o = UnsteadyOptions {
                        leading_edge_separation: sep,
                        ..d
                    };
                    let out =
                        UnsteadyLattice::new(&g, &spec, a, o)?.run(&Motion::Impulsive { beta: 0.0 }, 8.0, None)?;
                    let h = &out.history;
                    let at6 = h
                        .time
                        .iter()
                        .position(|&t| t >= 6.0 - 1e-9)
                        .map_or(f64::NAN, |i| h.coefficients[i].CL);
                    let c8 = h.coefficients.last().map_or(f64::NAN, |c| c.CL);
                    Ok((c8, (c8 - at6) / c8))
                };
                let att = run(false)?.0;
                meas.push((alpha, cl));
                match run(true) {
                    Ok((sep, change)) => {
                        worst[ai] = worst[ai].max((sep - cl).abs());
                        let _ = writeln!(
                            md,
                            "| {ar} | {alpha:.2} | {cl:.3} | {sep:.3} | {att:.3} | {:+.3} | {:+.1e} |",
                            sep - cl,
                            change
                        );
                        calc.push((alpha, sep));
                    }
                    Err(e) => {
                        let _ = writeln!(md, "| {ar} | {alpha:.2} | {cl:.3} | stopped: {e} | {att:.3} | — | — |");
                    }
                }
            }
            cl_fig.push((format!("A = {ar} measured"), meas, true));
            cl_fig.push((format!("A = {ar} UVLM separated"), calc, false));
        }
        let _ = writeln!(
            md,
            "\nLargest error: A = 1: {:.3}; A = 1.5: {:.3}.\n",
            worst[0], worst[1]
        );
        let refs: Vec<(&str, Vec<(f64, f64)>, bool)> =
            cl_fig.iter().map(|(l, p, m)| (l.as_str(), p.clone(), *m)).collect();
        write_fig(
            "unsteady_cl_alpha.svg",
            &svg(
                "C_L of flat deltas: UVLM with separation vs TN D-3767",
                "alpha (deg)",
                "C_L",
                &refs,
            ),
        )?;
        let _ = writeln!(md, "![C_L(alpha)](../figures/unsteady_cl_alpha.svg)\n");
    }
    if want(4) {
        // 4. rear view of the sheet
        let out = UnsteadyLattice::new(&g80, &spec, 20f64.to_radians(), d)?.run(
            &Motion::Impulsive { beta: 0.0 },
            8.0,
            None,
        )?;
        let mut rear: Vec<(&str, Vec<(f64, f64)>, bool)> = Vec::new();
        let mut top: Vec<(&str, Vec<(f64, f64)>, bool)> = Vec::new();
        for sh in &out.wake.sheets {
            let l = if sh.kind == SheetKind::LeadingEdge {
                "leading-edge sheet"
            } else {
                "trailing-edge sheet"
            };
            rear.push((
                l,
                sh.rows
                    .iter()
                    .flatten()
                    .filter(|p| p[0] < 1.05)
                    .map(|p| (p[1], p[2]))
                    .collect(),
                true,
            ));
            top.push((l, sh.rows.iter().flatten().map(|p| (p[1], p[0])).collect(), true));
        }
        rear.push((
            "wing",
            out.wake.bound_nodes.iter().map(|p| (p[1], p[2])).collect(),
            true,
        ));
        write_fig(
            "unsteady_rear_view.svg",
            &svg(
                "80-deg delta, alpha 20 deg, t = 8: sheet nodes ahead of x = 1.05 c_r (rear view)",
                "y / c_r",
                "z / c_r",
                &rear,
            ),
        )?;
        write_fig(
            "unsteady_top_view.svg",
            &svg(
                "80-deg delta, alpha 20 deg, t = 8: top view",
                "y / c_r",
                "x / c_r (aft)",
                &top,
            ),
        )?;
        let _ = writeln!(
            md,
            "### 4. The shed sheet\n\n80° delta at α = 20°, t = 8 c_r/V after an impulsive start, default settings. Each half of the leading edge sheds its own sheet (the two segments at the apex stay attached); the sheet leaves the edge close to the wing, lifts off inboard and rolls up over each half of the wing.\n\n![rear view](../figures/unsteady_rear_view.svg)\n![top view](../figures/unsteady_top_view.svg)\n"
        );
    }
    if want(5) {
        // 5. forced roll
        let _ = writeln!(
            md,
            "### 5. Forced roll of the 80° and 76° deltas: stiffness and damping from the loop\n"
        );
        let _ = writeln!(
            md,
            "φ = 5° sin Ωt after a 5 c_r/V hold, k = Ωb/2V = 0.025 (the representative free-to-roll model's natural frequency), three cycles; first harmonic of the last. C_lφ is the in-phase part per rad of roll, C_lp,eq the quadrature part per unit p̄ = pb/2V (negative = damped). Quasi-steady reference: the potential-flow body C_lp of wingrock-aero on the same panels.\n"
        );
        let _ = writeln!(
            md,
            "| wing | α deg | C_lφ | C_lp,eq (unsteady, separated) | C_lp,eq separated, A = 15° | C_lp,eq separated, A = 25° | C_lp,eq (unsteady, attached) | C_lp quasi-steady potential |\n|---|---|---|---|---|---|---|---|"
        );
        for sweep in [80.0, 76.0] {
            let g80 = delta(sweep)?;
            let model = AeroModel::new(g80.clone(), &spec, &SolverOptions::default())?;
            for alpha in [20.0f64, 25.0, 30.0] {
                let a = alpha.to_radians();
                let sep = forced(&UnsteadyLattice::new(&g80, &spec, a, d)?, 0.025, 5.0, 3);
                let att = forced(
                    &UnsteadyLattice::new(
                        &g80,
                        &spec,
                        a,
                        UnsteadyOptions {
                            leading_edge_separation: false,
                            ..d
                        },
                    )?,
                    0.025,
                    5.0,
                    3,
                )?;
                let qs = model.derivatives(a, 0.0)?.body.cl_p;
                let big = |amp: f64| -> R<String> {
                    Ok(match forced(&UnsteadyLattice::new(&g80, &spec, a, d)?, 0.025, amp, 3) {
                        Ok((_, c)) => format!("{c:+.3}"),
                        Err(e) => format!("stopped: {e}"),
                    })
                };
                let (c15, c25) = (big(15.0)?, big(25.0)?);
                match sep {
                    Ok((k, c)) => {
                        let _ = writeln!(
                            md,
                            "| {sweep}° | {alpha} | {k:.4} | {c:+.3} | {c15} | {c25} | {:+.4} | {qs:+.4} |",
                            att.1
                        );
                    }
                    Err(e) => {
                        let _ = writeln!(
                            md,
                            "| {sweep}° | {alpha} | — | stopped: {e} | {c15} | {c25} | {:+.4} | {qs:+.4} |",
                            att.1
                        );
                    }
                }
            }
        }
    }
    if want(6) {
        // 6. sensitivity of the forced-roll damping
        let _ = writeln!(
            md,
            "\n### 6. Sensitivity of the separated forced-roll damping (α = 20°, k = 0.025, 5°)\n"
        );
        let _ = writeln!(md, "| setting | C_lφ | C_lp,eq |\n|---|---|---|");
        let a20 = 20f64.to_radians();
        let cases: Vec<(String, LatticeSpec, UnsteadyOptions)> = vec![
            ("defaults (8 x 8, Δt 0.0625, wake 3, core 0.5)".into(), spec, d),
            ("Δt = 0.125".into(), spec, UnsteadyOptions { time_step: 0.125, ..d }),
            (
                "Δt = 0.03125".into(),
                spec,
                UnsteadyOptions {
                    time_step: 0.03125,
                    ..d
                },
            ),
            ("lattice 4 x 4".into(), LatticeSpec::new(4, 4, Spacing::Uniform), d),
            ("lattice 6 x 6".into(), LatticeSpec::new(6, 6, Spacing::Uniform), d),
            ("lattice 12 x 12".into(), LatticeSpec::new(12, 12, Spacing::Uniform), d),
            (
                "core fraction 0.25".into(),
                spec,
                UnsteadyOptions {
                    core_fraction: 0.25,
                    ..d
                },
            ),
            (
                "core fraction 1.0".into(),
                spec,
                UnsteadyOptions {
                    core_fraction: 1.0,
                    ..d
                },
            ),
            (
                "wake length 1.5".into(),
                spec,
                UnsteadyOptions { wake_length: 1.5, ..d },
            ),
            ("wake length 6".into(), spec, UnsteadyOptions { wake_length: 6.0, ..d }),
            (
                "far wake truncated".into(),
                spec,
                UnsteadyOptions {
                    far_wake: FarWake::Truncate,
                    ..d
                },
            ),
            (
                "Kutta implicit at the trailing edge".into(),
                spec,
                UnsteadyOptions {
                    kutta: Kutta::ImplicitTrailingEdge,
                    ..d
                },
            ),
            (
                "apex shed (one sheet through the apex)".into(),
                spec,
                UnsteadyOptions { apex: Apex::Shed, ..d },
            ),
        ];
        for (label, s, o) in cases {
            match UnsteadyLattice::new(&g80, &s, a20, o)
                .map_err(|e| e.into())
                .and_then(|l| forced(&l, 0.025, 5.0, 3))
            {
                Ok((k, c)) => {
                    let _ = writeln!(md, "| {label} | {k:.4} | {c:+.3} |");
                }
                Err(e) => {
                    let _ = writeln!(md, "| {label} | — | stopped: {e} |");
                }
            }
        }
    }
    if want(7) {
        // 7. free to roll
        let _ = writeln!(md, "\n### 7. Free to roll: the 80° and 76° deltas\n");
        let _ = writeln!(
            md,
            "The representative free-to-roll model (fixtures): c_r = 1 ft, I_xx = 2.7e-4 slug ft² for the 80° delta and 2.7e-4 (b76/b80)³ = 7.6e-4 for the 76°, V = 50 ft/s, ρ = 0.002377 slug/ft³, moment reference 0.6 c_r, no bearing friction; released from φ0 = 5° after a 5 c_r/V hold, budget 600 c_r/V (12 s at 50 ft/s, as in the unsteady sweep fixtures). Nondimensional inertia: φ'' = C1 C_l − C2 φ' with time in c_r/V, C1 = ρSbc_r²/2I_xx.\n"
        );
        let _ = writeln!(
            md,
            "| wing | α deg | C1 | status | last cycle amplitude deg | period c_r/V | period s | cycles | amplitude growth per cycle |\n|---|---|---|---|---|---|---|---|---|"
        );
        // WINGS=80 and ALPHAS=15,25 narrow the table (the free-roll runs are the long ones)
        let list = |k: &str, d: &[f64]| -> Vec<f64> {
            std::env::var(k)
                .ok()
                .map(|v| v.split(',').filter_map(|x| x.trim().parse().ok()).collect())
                .unwrap_or_else(|| d.to_vec())
        };
        let wings = list("WINGS", &[80.0, 76.0]);
        let alphas = list("ALPHAS", &[10.0, 15.0, 20.0, 25.0, 30.0, 35.0, 40.0]);
        for (sweep, ixx) in [(80.0, 2.7e-4), (76.0, 7.6e-4)] {
            if !wings.contains(&sweep) {
                continue;
            }
            let g = delta(sweep)?;
            for &alpha in &alphas {
                let l = UnsteadyLattice::new(&g, &spec, alpha.to_radians(), d)?;
                let (s, b, _) = l.lattice().reference();
                let inertia = RollInertia::from_dimensional(0.002377, 50.0, ixx, 0.0, s, b, 1.0)?;
                let mut fr = FreeRoll::new(5f64.to_radians(), inertia);
                fr.max_time = 600.0;
                match l.run(&Motion::FreeRoll(fr), 0.0, None) {
                    Ok(out) => {
                        let c = out.cycle;
                        let _ = writeln!(
                            md,
                            "| {sweep}° | {alpha} | {:.4} | {:?} | {} | {} | {} | {} | {} |",
                            inertia.c1,
                            out.status,
                            c.map_or("—".into(), |c| format!("{:.2}", c.amplitude.to_degrees())),
                            c.map_or("—".into(), |c| format!("{:.2}", c.period)),
                            c.map_or("—".into(), |c| format!("{:.3}", c.period / 50.0)),
                            c.map_or("—".into(), |c| c.cycles.to_string()),
                            c.map_or("—".into(), |c| format!("{:+.4}", c.amplitude_change))
                        );
                    }
                    Err(e) => {
                        let _ = writeln!(
                            md,
                            "| {sweep}° | {alpha} | {:.4} | stopped: {e} | | | | | |",
                            inertia.c1
                        );
                    }
                }
            }
        }
    }
    if sections.len() == 7 {
        let _ = writeln!(md, "\n(Generated in {:.0} s.)", t_start.elapsed().as_secs_f64());
    }
    print!("{md}");
    Ok(())
}
