//! The vortex-lift findings: Polhamus' constants and C_L(α) against TN D-3767 Fig. 12,
//! the nonlinear lateral derivatives of the 80° and 76° deltas with each effect on and off, the
//! candidate mechanisms of negative roll damping, and the lattice sensitivity.
//!
//! `cargo run --release -p wingrock-aero --example vortex_lift > docs/validation/vortex-lift.tables.md`
//! prints the Markdown tables (about 30 s on two cores) and writes CSV and SVG files to
//! `docs/figures/` (a small self-written SVG polyline writer: no plotting dependency).

use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use wingrock_aero::average_conditions::{Reading, RecipeOptions, average_derivatives, linear_derivatives};
use wingrock_aero::{
    AeroError, AerodynamicModel, FlightState, Geometry, LatticeSpec, MomentReference, NonlinearOptions,
    ReferenceOverrides, SolverOptions, Spacing, VortexLatticeOracle, VortexLiftGeometry, Wing, polhamus_lift,
};

/// The default lattice of the vortex-lift model (chosen from the sensitivity table below).
const DEFAULT: (usize, usize) = (40, 24);

fn spec(ns: usize, nc: usize) -> LatticeSpec {
    LatticeSpec::new(ns, nc, Spacing::Uniform).with_spacing(Spacing::Uniform, Spacing::Cosine)
}

fn delta_ar(ar: f64, x_ref: f64) -> Result<Geometry, AeroError> {
    Geometry::new(
        Wing::delta_from_aspect_ratio(ar, 1.0)?,
        None,
        MomentReference::new(x_ref, 0.0, 0.0)?,
        ReferenceOverrides::default(),
    )
}

fn delta_sweep(sweep_deg: f64, x_ref: f64) -> Result<Geometry, AeroError> {
    Geometry::new(
        Wing::delta(sweep_deg.to_radians(), 1.0)?,
        None,
        MomentReference::new(x_ref, 0.0, 0.0)?,
        ReferenceOverrides::default(),
    )
}

fn oracle(g: Geometry, ns: usize, nc: usize) -> Result<VortexLatticeOracle, AeroError> {
    let solver = SolverOptions {
        threads: 2,
        ..SolverOptions::default()
    };
    VortexLatticeOracle::from_geometry(g, &spec(ns, nc), &solver, NonlinearOptions::default())
}

fn workspace() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// Read `aspect_ratio,alpha_deg,CL,source` rows.
fn measured() -> Vec<(f64, f64, f64)> {
    let text = std::fs::read_to_string(workspace().join("fixtures/polhamus_tnd3767_fig12_cl_vs_alpha.csv"))
        .expect("fixture present");
    text.lines()
        .filter(|l| !l.starts_with('#') && !l.starts_with("aspect_ratio"))
        .filter_map(|l| {
            let f: Vec<&str> = l.split(',').collect();
            Some((
                f.first()?.parse().ok()?,
                f.get(1)?.parse().ok()?,
                f.get(2)?.parse().ok()?,
            ))
        })
        .collect()
}

fn polhamus_constants() -> Vec<(f64, f64, f64)> {
    let text =
        std::fs::read_to_string(workspace().join("fixtures/polhamus_tnd3767_kp_kv.csv")).expect("fixture present");
    text.lines()
        .filter(|l| !l.starts_with('#') && !l.starts_with("AR"))
        .filter_map(|l| {
            let f: Vec<f64> = l.split(',').filter_map(|x| x.trim().parse().ok()).collect();
            (f.len() == 3).then(|| (f[0], f[1], f[2]))
        })
        .collect()
}

struct Series {
    name: String,
    points: Vec<(f64, f64)>,
    markers: bool,
}

/// A minimal SVG line/marker plot.
fn svg(path: &Path, title: &str, xlabel: &str, ylabel: &str, series: &[Series]) -> std::io::Result<()> {
    let (w, h, ml, mr, mt, mb) = (640.0, 420.0, 70.0, 200.0, 40.0, 50.0);
    let all: Vec<(f64, f64)> = series.iter().flat_map(|s| s.points.iter().copied()).collect();
    let (mut x0, mut x1, mut y0, mut y1) = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
    for &(x, y) in &all {
        x0 = x0.min(x);
        x1 = x1.max(x);
        y0 = y0.min(y);
        y1 = y1.max(y);
    }
    let pad = 0.05 * (y1 - y0).max(1e-9);
    let (y0, y1) = (y0 - pad, y1 + pad);
    let sx = |x: f64| ml + (x - x0) / (x1 - x0).max(1e-12) * (w - ml - mr);
    let sy = |y: f64| h - mb - (y - y0) / (y1 - y0) * (h - mt - mb);
    let colours = [
        "#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b", "#e377c2", "#17becf",
    ];
    let mut s = String::new();
    let _ = write!(
        s,
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{w}\" height=\"{h}\" font-family=\"sans-serif\" font-size=\"12\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n<text x=\"{}\" y=\"22\" text-anchor=\"middle\" font-size=\"14\">{title}</text>\n",
        0.5 * (ml + w - mr)
    );
    let _ = writeln!(
        s,
        "<rect x=\"{ml}\" y=\"{mt}\" width=\"{}\" height=\"{}\" fill=\"none\" stroke=\"black\"/>",
        w - ml - mr,
        h - mt - mb
    );
    for k in 0..=5 {
        let x = x0 + (x1 - x0) * k as f64 / 5.0;
        let y = y0 + (y1 - y0) * k as f64 / 5.0;
        let _ = writeln!(
            s,
            "<text x=\"{:.1}\" y=\"{:.1}\" text-anchor=\"middle\">{x:.3}</text><text x=\"{:.1}\" y=\"{:.1}\" text-anchor=\"end\">{y:.3}</text>",
            sx(x),
            h - mb + 16.0,
            ml - 4.0,
            sy(y) + 4.0
        );
    }
    if y0 < 0.0 && y1 > 0.0 {
        let _ = writeln!(
            s,
            "<line x1=\"{ml}\" x2=\"{}\" y1=\"{:.1}\" y2=\"{:.1}\" stroke=\"#999\" stroke-dasharray=\"4 3\"/>",
            w - mr,
            sy(0.0),
            sy(0.0)
        );
    }
    let _ = writeln!(
        s,
        "<text x=\"{}\" y=\"{}\" text-anchor=\"middle\">{xlabel}</text><text x=\"16\" y=\"{}\" text-anchor=\"middle\" transform=\"rotate(-90 16 {})\">{ylabel}</text>",
        0.5 * (ml + w - mr),
        h - 12.0,
        0.5 * (mt + h - mb),
        0.5 * (mt + h - mb)
    );
    for (k, se) in series.iter().enumerate() {
        let c = colours[k % colours.len()];
        if se.markers {
            for &(x, y) in &se.points {
                let _ = writeln!(
                    s,
                    "<circle cx=\"{:.1}\" cy=\"{:.1}\" r=\"3.5\" fill=\"none\" stroke=\"{c}\"/>",
                    sx(x),
                    sy(y)
                );
            }
        } else {
            let pts: Vec<String> = se
                .points
                .iter()
                .map(|&(x, y)| format!("{:.1},{:.1}", sx(x), sy(y)))
                .collect();
            let _ = writeln!(
                s,
                "<polyline fill=\"none\" stroke=\"{c}\" stroke-width=\"1.8\" points=\"{}\"/>",
                pts.join(" ")
            );
        }
        let ly = mt + 14.0 + 18.0 * k as f64;
        let _ = writeln!(
            s,
            "<rect x=\"{}\" y=\"{}\" width=\"14\" height=\"3\" fill=\"{c}\"/><text x=\"{}\" y=\"{}\">{}</text>",
            w - mr + 10.0,
            ly - 4.0,
            w - mr + 28.0,
            ly,
            se.name
        );
    }
    s.push_str("</svg>\n");
    std::fs::write(path, s)
}

fn csv(path: &Path, header: &str, rows: &[Vec<f64>]) -> std::io::Result<()> {
    let mut s = String::from(header);
    s.push('\n');
    for r in rows {
        let cells: Vec<String> = r.iter().map(|v| format!("{v:.6}")).collect();
        s.push_str(&cells.join(","));
        s.push('\n');
    }
    std::fs::write(path, s)
}

/// Average-condition derivatives (R3, consistent) at β_ave, p̄_ave: C_lβ, C_lp0, C_lpβ, C_lpp.
fn lateral(o: &dyn AerodynamicModel, alpha: f64, beta_ave: f64, pbar_ave: f64) -> Result<[f64; 4], AeroError> {
    let opts = RecipeOptions {
        reading: Reading::Consistent,
        yaw_rate: false,
        ..RecipeOptions::default()
    };
    let d = average_derivatives(o, alpha, beta_ave, pbar_ave, &opts)?;
    Ok([d.cl_beta, d.cl_p0, d.cl_pbeta, d.cl_pp])
}

fn main() -> Result<(), AeroError> {
    let figures = workspace().join("docs/figures");
    std::fs::create_dir_all(&figures).expect("docs/figures");
    let (ns, nc) = DEFAULT;
    println!("<!-- generated by `cargo run --release -p wingrock-aero --example vortex_lift` -->\n");

    // 1. Kp, Kv against Polhamus
    println!("### Polhamus' constants: lattice against TN D-3767\n");
    println!("Lattice {ns} x {nc} per semispan (uniform spanwise, cosine chordwise).\n");
    println!("| A | K_p ours | K_p Polhamus | ratio | K_v ours | K_v Polhamus (±0.15) | difference |");
    println!("|---|---|---|---|---|---|---|");
    for (ar, kp_p, kv_p) in polhamus_constants() {
        let o = oracle(delta_ar(ar, 0.6)?, ns, nc)?;
        let (kp, kv) = o.polhamus_constants()?;
        println!(
            "| {ar} | {kp:.3} | {kp_p:.3} | {:.3} | {kv:.2} | {kv_p:.2} | {:+.2} |",
            kp / kp_p,
            kv - kv_p
        );
    }

    // 2. C_L(α) against the measured points
    let data = measured();
    for ar in [1.0, 1.5] {
        let o = oracle(delta_ar(ar, 0.6)?, ns, nc)?;
        let (kp, kv) = o.polhamus_constants()?;
        let (kp_p, kv_p) = polhamus_constants()
            .iter()
            .find(|r| (r.0 - ar).abs() < 1e-9)
            .map(|r| (r.1, r.2))
            .unwrap_or((kp, kv));
        println!(
            "\n### C_L(α), A = {ar}: lattice with vortex lift against TN D-3767 Fig. 12\n\nOurs: default options (vortex lift, breakdown); `no bd`: breakdown off; potential: attached flow; Polhamus: his K_p = {kp_p}, K_v = {kv_p}.\n"
        );
        println!("| α deg | measured | ours | error | ours, no bd | potential | Polhamus | Polhamus error |");
        println!("|---|---|---|---|---|---|---|---|");
        let no_bd = o.with_options(NonlinearOptions {
            breakdown: false,
            ..NonlinearOptions::default()
        })?;
        let mut max_err = 0.0f64;
        let mut rows = Vec::new();
        for &(a_r, a_deg, cl) in data.iter().filter(|r| (r.0 - ar).abs() < 1e-9) {
            let _ = a_r;
            let s = FlightState::steady(a_deg.to_radians(), 0.0)?;
            let l = o.evaluate(&s);
            let ours = l.loads.stability.lift;
            let nob = no_bd.evaluate(&s).loads.stability.lift;
            let pol = polhamus_lift(kp_p, kv_p, a_deg.to_radians());
            if a_deg <= 20.0 {
                max_err = max_err.max((ours - cl).abs());
            }
            println!(
                "| {a_deg} | {cl:.4} | {ours:.4} | {:+.4} | {nob:.4} | {:.4} | {pol:.4} | {:+.4} |",
                ours - cl,
                l.potential.stability.lift,
                pol - cl
            );
            rows.push(vec![a_deg, cl, ours, nob, l.potential.stability.lift, pol]);
        }
        println!("\nLargest |error| of ours up to α = 20°: {max_err:.4}.");
        let tag = format!("{}", (ar * 10.0).round() as i64);
        csv(
            &figures.join(format!("vortex_lift_cl_ar{tag}.csv")),
            "alpha_deg,CL_measured,CL_ours,CL_ours_no_breakdown,CL_potential,CL_polhamus",
            &rows,
        )
        .expect("write csv");
        let curve = |f: &dyn Fn(f64) -> f64| -> Vec<(f64, f64)> {
            (0..=50).map(|k| (0.5 * k as f64, f(0.5 * k as f64))).collect()
        };
        let ev = |m: &VortexLatticeOracle, a: f64| {
            m.evaluate(&FlightState::steady(a.to_radians(), 0.0).expect("state"))
                .loads
                .stability
                .lift
        };
        let series = vec![
            Series {
                name: "measured (Fig. 12)".into(),
                points: rows.iter().map(|r| (r[0], r[1])).collect(),
                markers: true,
            },
            Series {
                name: "lattice + vortex lift".into(),
                points: curve(&|a| ev(&o, a)),
                markers: false,
            },
            Series {
                name: "lattice, potential".into(),
                points: curve(&|a| {
                    o.model()
                        .loads(&FlightState::steady(a.to_radians(), 0.0).expect("state"))
                        .stability
                        .lift
                }),
                markers: false,
            },
            Series {
                name: "Polhamus Kp, Kv".into(),
                points: curve(&|a| polhamus_lift(kp_p, kv_p, a.to_radians())),
                markers: false,
            },
        ];
        svg(
            &figures.join(format!("vortex_lift_cl_ar{tag}.svg")),
            &format!("Flat delta, A = {ar}: C_L against alpha"),
            "alpha, deg",
            "C_L",
            &series,
        )
        .expect("write svg");
    }

    // 3. the 80° and 76° deltas: derivatives against α, effects on and off
    let (beta_ave, pbar_ave) = (5f64.to_radians(), 0.01);
    let alphas: Vec<f64> = (0..=7).map(|k| 10.0 + 5.0 * k as f64).collect();
    for (name, sweep, x_ref) in [("80", 80.0, 0.6), ("76", 76.0, 2.0 / 3.0)] {
        let base = oracle(delta_sweep(sweep, x_ref)?, ns, nc)?;
        println!(
            "\n### The {name}° delta: average-condition derivatives, each effect added in turn\n\nR3 (consistent) reading at β_ave = 5°, p̄_ave = 0.01; per rad; body axes.\n"
        );
        let ladder = NonlinearOptions::ladder(None);
        let mut clp_series: Vec<Series> = Vec::new();
        let mut rows = Vec::new();
        for (label, opts) in &ladder {
            let o = base.with_options(opts.clone())?;
            println!("\n**{label}**\n\n| α deg | C_lβ | C_lp0 | C_lpβ | C_lpp |\n|---|---|---|---|---|");
            let mut pts = Vec::new();
            for &a in &alphas {
                let d = lateral(&o, a.to_radians(), beta_ave, pbar_ave)?;
                println!("| {a} | {:.4} | {:.4} | {:.4} | {:.4} |", d[0], d[1], d[2], d[3]);
                pts.push((a, d[1]));
                rows.push(vec![
                    ladder.iter().position(|x| x.0 == *label).unwrap_or(0) as f64,
                    a,
                    d[0],
                    d[1],
                    d[2],
                    d[3],
                ]);
            }
            clp_series.push(Series {
                name: (*label).to_string(),
                points: pts,
                markers: false,
            });
        }
        csv(
            &figures.join(format!("vortex_lift_delta{name}_derivatives.csv")),
            "ladder_level,alpha_deg,Cl_beta,Cl_p0,Cl_pbeta,Cl_pp",
            &rows,
        )
        .expect("csv");
        svg(
            &figures.join(format!("vortex_lift_delta{name}_clp0.svg")),
            &format!("{name}-deg delta: C_lp0 (R3) against alpha"),
            "alpha, deg",
            "C_lp0 per rad (> 0: unstable)",
            &clp_series,
        )
        .expect("svg");

        // the candidate mechanisms, on the linear (zero-amplitude) damping C_lp
        println!(
            "\n### The {name}° delta: candidate mechanisms of negative roll damping\n\nZero-amplitude body-axis C_lp (per rad, > 0 is unstable) with the default model and one change each.\n"
        );
        println!(
            "| α deg | default | no breakdown | core drift ζ=0.2 | ζ=0.4 | arm η=0.6 | η=0.6, ζ=0.4 | no sideslip asym. | wind-axis roll | sin α C_lr part |"
        );
        println!("|---|---|---|---|---|---|---|---|---|---|");
        let with = |f: &dyn Fn(&mut NonlinearOptions)| {
            let mut o = NonlinearOptions::default();
            f(&mut o);
            base.with_options(o)
        };
        let variants = [
            with(&|_| {})?,
            with(&|o| o.breakdown = false)?,
            with(&|o| o.geometry.core_height_ratio = Some(0.2))?,
            with(&|o| o.geometry.core_height_ratio = Some(0.4))?,
            with(&|o| o.geometry.span_fraction = 0.6)?,
            with(&|o| {
                o.geometry = VortexLiftGeometry {
                    span_fraction: 0.6,
                    core_height_ratio: Some(0.4),
                    side_edge: true,
                }
            })?,
            with(&|o| o.sideslip_asymmetry = false)?,
        ];
        let mut mech_rows = Vec::new();
        for &a in &alphas {
            let ar = a.to_radians();
            let mut row = vec![a];
            let mut line = format!("| {a} |");
            for v in &variants {
                let l = linear_derivatives(v, ar, 1e-4, true)?;
                row.push(l.cl_p);
                let _ = write!(line, " {:.4} |", l.cl_p);
            }
            let l = linear_derivatives(&variants[0], ar, 1e-4, true)?;
            let clr = l.yaw_rate.map_or(0.0, |y| y.cl_r);
            let wind = ar.cos() * l.cl_p + ar.sin() * clr;
            let _ = write!(line, " {wind:.4} | {:.4} |", ar.sin() * clr);
            row.push(wind);
            println!("{line}");
            mech_rows.push(row);
        }
        csv(
            &figures.join(format!("vortex_lift_delta{name}_mechanisms.csv")),
            "alpha_deg,default,no_breakdown,core_zeta02,core_zeta04,arm_eta06,arm06_zeta04,no_sideslip_asym,wind_axis",
            &mech_rows,
        )
        .expect("csv");
        let labels = [
            "default",
            "no breakdown",
            "core drift 0.2",
            "core drift 0.4",
            "arm 0.6",
            "arm 0.6 + drift 0.4",
        ];
        let series: Vec<Series> = labels
            .iter()
            .enumerate()
            .map(|(k, l)| Series {
                name: (*l).into(),
                points: mech_rows.iter().map(|r| (r[0], r[k + 1])).collect(),
                markers: false,
            })
            .collect();
        svg(
            &figures.join(format!("vortex_lift_delta{name}_mechanisms.svg")),
            &format!("{name}-deg delta: zero-amplitude C_lp"),
            "alpha, deg",
            "C_lp per rad (> 0: unstable)",
            &series,
        )
        .expect("svg");
    }

    // 4. lattice sensitivity, 80° delta at α = 25° and 35°
    println!(
        "\n### Lattice sensitivity: the 80° delta\n\nR3 at β_ave = 5°, p̄_ave = 0.01; uniform spanwise, cosine chordwise.\n"
    );
    println!("| lattice | vortices | α deg | C_L | C_lβ | C_lp0 | C_lpβ | C_lpp | build s |");
    println!("|---|---|---|---|---|---|---|---|---|");
    for (n1, n2) in [(10usize, 6usize), (20, 12), (30, 18), (40, 24), (60, 36)] {
        let t = std::time::Instant::now();
        let o = oracle(delta_sweep(80.0, 0.6)?, n1, n2)?;
        let build = t.elapsed().as_secs_f64();
        for a in [25.0f64, 35.0, 45.0] {
            let d = lateral(&o, a.to_radians(), beta_ave, pbar_ave)?;
            let cl = o
                .evaluate(&FlightState::steady(a.to_radians(), 0.0)?)
                .loads
                .stability
                .lift;
            println!(
                "| {n1} x {n2} | {} | {a} | {cl:.4} | {:.4} | {:.4} | {:.4} | {:.4} | {build:.2} |",
                o.model().lattice().len(),
                d[0],
                d[1],
                d[2],
                d[3]
            );
        }
    }
    Ok(())
}
