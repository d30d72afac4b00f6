//! Lattice-convergence study and known-answer comparisons behind `docs/validation.md`.
//!
//! `cargo run --release -p wingrock-aero --example convergence` prints Markdown tables: the
//! 80° delta at N × N' = 5×3 … 80×48 per semispan with observed order and Richardson
//! extrapolation, the slender-wing limits, and Polhamus' K_p. Takes about a minute.

use std::f64::consts::PI;
use wingrock_aero::{
    AeroError, AeroModel, Geometry, LatticeSpec, MomentReference, ReferenceOverrides, SolverOptions, Spacing, Wing,
};

fn delta(ar: f64, x_ref: f64) -> Result<Geometry, AeroError> {
    Geometry::new(
        Wing::delta_from_aspect_ratio(ar, 1.0)?,
        None,
        MomentReference::new(x_ref, 0.0, 0.0)?,
        ReferenceOverrides::default(),
    )
}

/// Observed order and Richardson extrapolation from the last three of a refinement sequence
/// (each level doubles N): $p = \log_2(\Delta_1/\Delta_2)$, $f^* = f_3 + \Delta_2/(2^p - 1)$.
/// Only meaningful when the changes keep their sign and shrink at an order of at least 1/2;
/// otherwise NaN is returned (no extrapolation is claimed).
fn richardson(f: &[f64]) -> (f64, f64) {
    let n = f.len();
    let (d1, d2) = (f[n - 2] - f[n - 3], f[n - 1] - f[n - 2]);
    if d1 * d2 <= 0.0 || d2.abs() >= d1.abs() {
        return (f64::NAN, f64::NAN);
    }
    let p = (d1 / d2).log2();
    if p < 0.5 {
        return (f64::NAN, f64::NAN);
    }
    (p, f[n - 1] + d2 / (2f64.powf(p) - 1.0))
}

fn main() -> Result<(), AeroError> {
    let opts = SolverOptions {
        threads: 2,
        ..SolverOptions::default()
    };
    let levels = [(5usize, 3usize), (10, 6), (20, 12), (40, 24), (80, 48)];
    let a80 = 4.0 / 80f64.to_radians().tan();
    for (span, chord, label) in [
        (
            Spacing::Uniform,
            Spacing::Cosine,
            "uniform spanwise, cosine chordwise (the fixtures)",
        ),
        (Spacing::Uniform, Spacing::Uniform, "uniform in both directions"),
        (
            Spacing::Cosine,
            Spacing::Cosine,
            "cosine in both directions (the documented example)",
        ),
    ] {
        println!("\n80-deg delta, {label}, moment reference 0.6 c_r\n");
        println!("| lattice | vortices | alpha | C_La (body=stab) | C_lb body | C_lb stab | C_lp body | C_lp stab |");
        println!("|---|---|---|---|---|---|---|---|");
        let mut series: Vec<Vec<f64>> = vec![Vec::new(); 15];
        for &(ns, nc) in &levels {
            let spec = LatticeSpec::new(ns, nc, span).with_spacing(span, chord);
            let m = AeroModel::new(delta(a80, 0.6)?, &spec, &opts)?;
            for (k, alpha) in [0.0f64, 10.0, 20.0].iter().enumerate() {
                let d = m.derivatives(alpha.to_radians(), 0.0)?;
                let v = [
                    d.body.lift_alpha,
                    d.body.cl_beta,
                    d.stability.cl_beta,
                    d.body.cl_p,
                    d.stability.cl_p,
                ];
                for (j, x) in v.iter().enumerate() {
                    series[5 * k + j].push(*x);
                }
                println!(
                    "| {ns}x{nc} | {} | {alpha} | {:.5} | {:.5} | {:.5} | {:.5} | {:.5} |",
                    m.lattice().len(),
                    v[0],
                    v[1],
                    v[2],
                    v[3],
                    v[4]
                );
            }
        }
        for (k, alpha) in [0.0, 10.0, 20.0].iter().enumerate() {
            let r: Vec<(f64, f64)> = (0..5).map(|j| richardson(&series[5 * k + j])).collect();
            println!(
                "| Richardson (order) | | {alpha} | {:.5} ({:.2}) | {:.5} ({:.2}) | {:.5} ({:.2}) | {:.5} ({:.2}) | {:.5} ({:.2}) |",
                r[0].1, r[0].0, r[1].1, r[1].0, r[2].1, r[2].0, r[3].1, r[3].0, r[4].1, r[4].0
            );
        }
    }

    println!("\nSlender-wing limits (uniform lattice, Richardson over 10x6, 20x12, 40x24)\n");
    println!("| A | C_La / (pi A/2) | C_lp / (-pi A/32) | C_lb(1 deg) / (-pi alpha/3) |");
    println!("|---|---|---|---|");
    for ar in [0.05, 0.1, 0.2, 0.4, 0.705] {
        let mut s = [Vec::new(), Vec::new(), Vec::new()];
        for (ns, nc) in [(10, 6), (20, 12), (40, 24)] {
            let m = AeroModel::new(
                delta(ar, 2.0 / 3.0)?,
                &LatticeSpec::new(ns, nc, Spacing::Uniform),
                &opts,
            )?;
            let d0 = m.derivatives(0.0, 0.0)?;
            let a1 = 1f64.to_radians();
            let d1 = m.derivatives(a1, 0.0)?;
            s[0].push(d0.body.lift_alpha / (PI * ar / 2.0));
            s[1].push(d0.body.cl_p / (-PI * ar / 32.0));
            s[2].push(d1.body.cl_beta / (-PI * a1 / 3.0));
        }
        let r: Vec<f64> = s.iter().map(|v| richardson(v).1).collect();
        println!("| {ar} | {:.4} | {:.4} | {:.4} |", r[0], r[1], r[2]);
    }

    println!(
        "\nOn-surface trailing-leg forces switched off (A = 0.05, 40x24 uniform): C_lb(1 deg)/(-pi alpha/3) and C_lp/(-pi A/32)\n"
    );
    for legs in [true, false] {
        let o = SolverOptions {
            surface_trailing_legs: legs,
            ..opts
        };
        let m = AeroModel::new(delta(0.05, 2.0 / 3.0)?, &LatticeSpec::new(40, 24, Spacing::Uniform), &o)?;
        let a1 = 1f64.to_radians();
        let d1 = m.derivatives(a1, 0.0)?;
        println!(
            "| legs {legs} | {:.4} | {:.4} |",
            d1.body.cl_beta / (-PI * a1 / 3.0),
            d1.body.cl_p / (-PI * 0.05 / 32.0)
        );
    }

    println!("\nPolhamus K_p (TN D-3767 Fig. 12, fixtures/polhamus_tnd3767_kp_kv.csv) vs C_La at alpha = 0\n");
    println!("| A | K_p | VLM 20x12 | VLM 40x24 | Richardson | VLM / K_p - 1 |");
    println!("|---|---|---|---|---|---|");
    for (ar, kp) in [(0.5, 0.731), (0.7, 1.007), (1.0, 1.343), (1.5, 1.808), (2.0, 2.185)] {
        let mut s = Vec::new();
        for (ns, nc) in [(10, 6), (20, 12), (40, 24)] {
            let m = AeroModel::new(
                delta(ar, 2.0 / 3.0)?,
                &LatticeSpec::new(ns, nc, Spacing::Uniform),
                &opts,
            )?;
            s.push(m.derivatives(0.0, 0.0)?.body.lift_alpha);
        }
        let (_, r) = richardson(&s);
        println!(
            "| {ar} | {kp} | {:.4} | {:.4} | {:.4} | {:+.1} % |",
            s[1],
            s[2],
            r,
            100.0 * (r / kp - 1.0)
        );
    }

    println!("\nBertin & Smith 45-deg swept wing, A = 5, taper 1 (uniform lattices)\n");
    println!("| lattice | C_La per rad | per deg |");
    println!("|---|---|---|");
    let wing = Wing::trapezoid(5.0, 1.0, 1.0, 45f64.to_radians())?;
    let g = Geometry::new(
        wing,
        None,
        MomentReference::new(0.25, 0.0, 0.0)?,
        ReferenceOverrides::default(),
    )?;
    let mut s = Vec::new();
    for (ns, nc) in [(4, 1), (8, 2), (16, 4), (32, 8), (64, 16)] {
        let m = AeroModel::new(g.clone(), &LatticeSpec::new(ns, nc, Spacing::Uniform), &opts)?;
        let c = m.derivatives(0.0, 0.0)?.body.lift_alpha;
        s.push(c);
        println!("| {ns}x{nc} | {c:.4} | {:.5} |", c.to_radians());
    }
    let (p, r) = richardson(&s);
    println!("| Richardson (order {p:.2}) | {r:.4} | {:.5} |", r.to_radians());
    Ok(())
}
