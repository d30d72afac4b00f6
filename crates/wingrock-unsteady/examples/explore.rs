//! Exploration tool for the unsteady lattice (steady limit, separated impulsive starts, free roll,
//! forced-roll stiffness and damping, first-step circulations), driven by environment variables:
//! `ALPHA=20 DT=0.03125 cargo run --release -p wingrock-unsteady --example explore -- forced`
//! gives the forced-roll damping of docs/unsteady.md at the finest time step (about 7 minutes).
use std::time::Instant;
use wingrock_aero::{
    AeroModel, Geometry, LatticeSpec, MomentReference, ReferenceOverrides, SolverOptions, Spacing, Wing,
};
use wingrock_unsteady::*;

/// A flat delta of leading-edge sweep `sweep_rad`, root chord 1, moment reference 0.6 c_r.
fn delta_wing(sweep_rad: f64) -> Result<Geometry, Box<dyn std::error::Error>> {
    Ok(Geometry::new(
        Wing::delta(sweep_rad, 1.0)?,
        None,
        MomentReference::new(0.6, 0.0, 0.0)?,
        ReferenceOverrides::default(),
    )?)
}

/// The apex rule from `APEX` (1, the default: attached; 0: shed).
fn apex() -> Apex {
    if env("APEX", 1.0) > 0.5 {
        Apex::Attached
    } else {
        Apex::Shed
    }
}

/// The fixtures' representative free-to-roll rig for `ul`'s wing: I_xx = 2.7e-4 slug ft² scaled
/// by the span cubed (from the 80° delta's 0.35265 ft), 50 ft/s, sea level, c_r = 1 ft.
fn fixtures_rig(ul: &UnsteadyLattice) -> Result<RollInertia, Box<dyn std::error::Error>> {
    let (s_ref, b_ref, _) = ul.lattice().reference();
    let ixx = 2.7e-4 * (b_ref / 0.35265f64).powi(3);
    Ok(RollInertia::from_dimensional(
        0.002377, 50.0, ixx, 0.0, s_ref, b_ref, 1.0,
    )?)
}

/// The lattice of the unsteady sweep fixtures (`N` × `N` uniform, `SWEEP` deg delta, `ALPHA`
/// deg, default 12.5; `DT` 0.0625, `WL` 3, `CF` 0.5, `APEX`, `F64`, `WINF`) on [`fixtures_rig`].
fn sweep_lattice_on_rig() -> Result<(UnsteadyLattice, RollInertia), Box<dyn std::error::Error>> {
    let n = env("N", 8.0) as usize;
    let g = delta_wing(env("SWEEP", 80.0).to_radians())?;
    let spec = LatticeSpec::new(n, n, Spacing::Uniform);
    let opts = UnsteadyOptions {
        time_step: env("DT", 0.0625),
        wake_length: env("WL", 3.0),
        core_fraction: env("CF", 0.5),
        apex: apex(),
        wake_convection: precision(),
        wake_influence: influence(),
        wake_penetration: penetration(),
        sheet_core: sheet_core(),
        ..Default::default()
    };
    let ul = UnsteadyLattice::new(&g, &spec, env("ALPHA", 12.5).to_radians(), opts)?;
    let inertia = fixtures_rig(&ul)?;
    Ok((ul, inertia))
}

/// The wake-convection precision from `F64` (0, the default: single; 1: double).
fn precision() -> Precision {
    if env("F64", 0.0) > 0.5 {
        Precision::Double
    } else {
        Precision::Single
    }
}

/// `WINF=1`: the wake's influence at the control points and midpoints in `f32` too.
fn influence() -> Precision {
    if env("WINF", 0.0) > 0.5 {
        Precision::Single
    } else {
        Precision::Double
    }
}

/// `PEN=1`: wake nodes that a step would carry through the wing are reflected back.
fn penetration() -> WakePenetration {
    if env("PEN", 0.0) > 0.5 {
        WakePenetration::Reflected
    } else {
        WakePenetration::Allowed
    }
}

/// `SHEET_CORE=r`: an absolute core radius (root chords) at the wake nodes.
fn sheet_core() -> Option<f64> {
    std::env::var("SHEET_CORE").ok().and_then(|v| v.parse().ok())
}

/// A number from the environment variable `k`, or `d`.
fn env(k: &str, d: f64) -> f64 {
    std::env::var(k).ok().and_then(|v| v.parse().ok()).unwrap_or(d)
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().collect();
    let which = args.get(1).map(|s| s.as_str()).unwrap_or("steady");
    let delta = delta_wing(80f64.to_radians())?;
    let rect = Geometry::new(
        Wing::trapezoid_from_aspect_ratio(4.0, 1.0, 1.0, 0.0)?,
        None,
        MomentReference::new(0.25, 0.0, 0.0)?,
        ReferenceOverrides::default(),
    )?;
    match which {
        "steady" => {
            for (name, g) in [("delta80", &delta), ("rect4", &rect)] {
                let spec = LatticeSpec::new(8, 8, Spacing::Uniform);
                let rl = RingLattice::new(g, &spec)?;
                let a = 5f64.to_radians();
                let s = steady_solve(&rl, a, 0.0, [1.0, 0.0, 0.0])?;
                let m = AeroModel::new(g.clone(), &spec, &SolverOptions::default())?;
                let d = m.derivatives(a, 0.0)?;
                println!(
                    "{name}: ring steady CL {:.6} Cl_alpha*a {:.6}",
                    s.coefficients.CL,
                    d.body.lift_alpha * a
                );
                let fw = std::env::var("FREE").map(|v| v != "0").unwrap_or(true);
                let cf: f64 = std::env::var("CF").ok().and_then(|v| v.parse().ok()).unwrap_or(0.25);
                let kutta = match std::env::var("KUTTA").ok().as_deref() {
                    Some("1") => Kutta::Implicit,
                    Some("2") => Kutta::ImplicitTrailingEdge,
                    _ => Kutta::Explicit,
                };
                let opts = UnsteadyOptions {
                    leading_edge_separation: false,
                    time_step: 0.125,
                    wake_length: 8.0,
                    free_wake: fw,
                    core_fraction: cf,
                    kutta,
                    ..Default::default()
                };
                let ul = UnsteadyLattice::new(g, &spec, a, opts)?;
                let t0 = Instant::now();
                let out = ul.run(&Motion::Impulsive { beta: 0.0 }, 30.0, None)?;
                let c = out.history.coefficients.last().unwrap();
                let sv = steady_solve(&rl, a, 0.0, [a.cos(), 0.0, a.sin()])?;
                println!(
                    "  unsteady CL(30) {:.6}  steady(wake along V) {:.6} ratio {:.5}  {:?} steps {}",
                    c.CL,
                    sv.coefficients.CL,
                    c.CL / sv.coefficients.CL,
                    t0.elapsed(),
                    out.stats.steps
                );
                for k in [1usize, 2, 4, 8, 16, 40, 80, 160, 240] {
                    if k < out.history.time.len() {
                        print!(
                            " t={:.2}:{:.4}",
                            out.history.time[k],
                            out.history.coefficients[k].CL / sv.coefficients.CL
                        );
                    }
                }
                println!();
            }
        }
        "sep" => {
            let n = env("N", 8.0) as usize;
            let spec = LatticeSpec::new(n, n, Spacing::Uniform);
            let delta = delta_wing(env("SWEEP", 4.0f64.atan().to_degrees()).to_radians())?;
            for adeg in [env("A1", 10.09), env("A2", 20.53)] {
                let a = adeg.to_radians();
                let opts = UnsteadyOptions {
                    time_step: env("DT", 0.0625),
                    wake_length: env("WL", 3.0),
                    kutta: match env("KUTTA", 0.0) as i32 {
                        1 => Kutta::Implicit,
                        2 => Kutta::ImplicitTrailingEdge,
                        _ => Kutta::Explicit,
                    },
                    apex: apex(),
                    ..Default::default()
                };
                let ul = UnsteadyLattice::new(&delta, &spec, a, opts)?;
                let t0 = Instant::now();
                let out = ul.run(&Motion::Impulsive { beta: 0.0 }, env("DUR", 8.0), None);
                match out {
                    Ok(out) => {
                        let h = &out.history;
                        for i in (0..h.time.len()).step_by(env("EVERY", 8.0) as usize) {
                            let g = h.coefficients[i].CL;
                            print!("{:.1}:{:.3} ", h.time[i], g);
                        }
                        println!();
                        let gb = &out.wake.bound_gamma;
                        println!("mean bound gamma {:.4}", gb.iter().sum::<f64>() / gb.len() as f64);
                        let c = out.history.coefficients.last().unwrap();
                        println!(
                            "alpha {adeg}: CL {:.4} CN {:.4} Cl {:.2e} rings {} through the wing {} {:?}",
                            c.CL,
                            c.CN,
                            c.Cl,
                            out.stats.wake_rings,
                            out.stats.wake_crossings,
                            t0.elapsed()
                        );
                    }
                    Err(e) => println!("alpha {adeg}: {e}"),
                }
            }
        }
        "dump" => {
            let n: usize = std::env::var("N").ok().and_then(|v| v.parse().ok()).unwrap_or(8);
            let spec = LatticeSpec::new(n, n, Spacing::Uniform);
            let a = 20f64.to_radians();
            let dt: f64 = std::env::var("DT").ok().and_then(|v| v.parse().ok()).unwrap_or(0.0625);
            let cf: f64 = std::env::var("CF").ok().and_then(|v| v.parse().ok()).unwrap_or(0.25);
            let opts = UnsteadyOptions {
                time_step: dt,
                wake_length: 3.0,
                core_fraction: cf,
                ..Default::default()
            };
            let ul = UnsteadyLattice::new(&delta, &spec, a, opts)?;
            let out = ul.run(&Motion::Impulsive { beta: 0.0 }, 6.0, None)?;
            let c = out.history.coefficients.last().unwrap();
            eprintln!("CL {:.4} CN {:.4}", c.CL, c.CN);
            println!("{}", serde_json::to_string(&out.wake).unwrap());
        }
        "free" => {
            let n = env("N", 8.0) as usize;
            let sweep = env("SWEEP", 80.0);
            let g = delta_wing(sweep.to_radians())?;
            let spec = LatticeSpec::new(n, n, Spacing::Uniform);
            let a = env("ALPHA", 30.0).to_radians();
            let opts = UnsteadyOptions {
                time_step: env("DT", 0.125),
                wake_length: env("WL", 2.0),
                core_fraction: env("CF", 0.5),
                leading_edge_separation: env("LE", 1.0) > 0.5,
                apex: apex(),
                max_node_speed: env("MAXSPEED", 5.0),
                wake_convection: precision(),
                wake_influence: influence(),
                wake_penetration: penetration(),
                sheet_core: sheet_core(),
                ..Default::default()
            };
            let ul = UnsteadyLattice::new(&g, &spec, a, opts)?;
            let inertia = fixtures_rig(&ul)?;
            let mut fr = FreeRoll::new(env("PHI0", 5.0).to_radians(), inertia);
            fr.max_time = env("TMAX", 1500.0);
            let t0 = Instant::now();
            // the roll-angle peaks as they happen, so a run that stops still shows its amplitudes
            // each peak with the wake-node moves through the wing so far, in brackets
            let last = std::cell::RefCell::new((0.0f64, 0.0f64, 0.0f64, 0usize));
            let obs = |p: Progress| {
                let mut l = last.borrow_mut();
                let (phi_1, phi_2, _, _) = *l;
                if phi_1.abs() > phi_2.abs() && phi_1.abs() >= p.phi.abs() && phi_1 * phi_2 > 0.0 {
                    eprint!("{:.0}:{:+.3}[{}] ", p.time, phi_1.to_degrees(), p.wake_crossings);
                }
                *l = (p.phi, phi_1, p.time, p.wake_crossings);
            };
            let out = ul.run(&Motion::FreeRoll(fr), 0.0, Some(&obs));
            let (_, _, t_last, crossings) = *last.borrow();
            eprintln!("\nwake-node moves through the wing by t = {t_last:.2}: {crossings}");
            let out = out?;
            let h = &out.history;
            let k = h.time.len();
            for i in (0..k).step_by((k / 60).max(1)) {
                print!("{:.0}:{:.1} ", h.time[i], h.phi[i].to_degrees());
            }
            println!();
            println!(
                "C1 {:.4} status {:?} cycle {:?} steps {} {:?} subit max {} mean {:.2}",
                inertia.c1,
                out.status,
                out.cycle
                    .map(|c| (c.amplitude.to_degrees(), c.period, c.cycles, c.amplitude_change)),
                out.stats.steps,
                t0.elapsed(),
                out.stats.max_sub_iterations,
                out.stats.mean_sub_iterations
            );
        }
        "forced" => {
            let n = env("N", 8.0) as usize;
            let sweep = env("SWEEP", 80.0);
            let g = delta_wing(sweep.to_radians())?;
            let chord = if env("COSINE", 0.0) > 0.5 {
                Spacing::Cosine
            } else {
                Spacing::Uniform
            };
            let spec = LatticeSpec::new(n, n, Spacing::Uniform).with_spacing(Spacing::Uniform, chord);
            let a = env("ALPHA", 20.0).to_radians();
            let opts = UnsteadyOptions {
                time_step: env("DT", 0.125),
                wake_length: env("WL", 2.0),
                core_fraction: env("CF", 0.5),
                leading_edge_separation: env("LE", 1.0) > 0.5,
                apex: apex(),
                kutta: match env("KUTTA", 0.0) as i32 {
                    1 => Kutta::Implicit,
                    2 => Kutta::ImplicitTrailingEdge,
                    _ => Kutta::Explicit,
                },
                wake_convection: precision(),
                wake_influence: influence(),
                wake_penetration: penetration(),
                sheet_core: sheet_core(),
                ..Default::default()
            };
            let ul = UnsteadyLattice::new(&g, &spec, a, opts)?;
            let (_, b_ref, _) = ul.lattice().reference();
            let k = env("K", 0.025);
            let amp = env("AMP", 5.0).to_radians();
            let omega = 2.0 * k / b_ref;
            let period = 2.0 * std::f64::consts::PI / omega;
            let hold = 5.0;
            let t0 = Instant::now();
            let out = ul.run(
                &Motion::ForcedRoll(ForcedRoll {
                    phi0: 0.0,
                    amplitude: amp,
                    reduced_frequency: k,
                    hold,
                }),
                hold + 3.0 * period,
                None,
            )?;
            let h = &out.history;
            for cyc in 0..3 {
                let (mut ss, mut cs, mut nn) = (0.0, 0.0, 0usize);
                for i in 0..h.time.len() {
                    let tau = h.time[i] - hold - cyc as f64 * period;
                    if (0.0..period).contains(&tau) {
                        let th = omega * tau;
                        ss += h.coefficients[i].Cl * th.sin();
                        cs += h.coefficients[i].Cl * th.cos();
                        nn += 1;
                    }
                }
                let (cin, cq) = (2.0 * ss / nn as f64, 2.0 * cs / nn as f64);
                let pbar = amp * omega * b_ref / 2.0;
                println!(
                    "cycle {cyc}: Cl_phi {:.4} (Clbeta_eff {:.4})  Clp_eq {:.6}",
                    cin / amp,
                    cin / amp / a.sin(),
                    cq / pbar
                );
            }
            println!(
                "period {:.1} steps {} wake-node moves through the wing {} {:?}",
                period,
                out.stats.steps,
                out.stats.wake_crossings,
                t0.elapsed()
            );
        }
        "envelope" => {
            // the free-roll cycle bracketed by the envelopes of a few releases (docs/unsteady.md):
            // RELEASES (deg, comma separated), TMAX c_r/V each, SKIP peaks left out
            let (ul, inertia) = sweep_lattice_on_rig()?;
            let releases: Vec<f64> = std::env::var("RELEASES")
                .unwrap_or_else(|_| "10.5,11.3,12".into())
                .split(',')
                .map(|x| x.trim().parse::<f64>().map(f64::to_radians))
                .collect::<Result<_, _>>()?;
            let t0 = Instant::now();
            let pts = ul.free_roll_envelope(&releases, inertia, env("TMAX", 500.0), env("SKIP", 2.0) as usize)?;
            for p in &pts {
                println!(
                    "release {:.3} deg: mean amplitude {:.4} deg, growth {:+.5} %/cycle, period {:.3} c_r/V = {:.4} s, {} peaks",
                    p.release.to_degrees(),
                    p.amplitude.to_degrees(),
                    100.0 * p.growth_per_cycle,
                    p.period,
                    p.period / 50.0,
                    p.peaks
                );
            }
            match envelope_cycle(&pts) {
                Some(c) => println!(
                    "cycle: A = {:.3} deg (bracket {:.3} to {:.3}), period {:.3} c_r/V = {:.4} s  {:?}",
                    c.amplitude.to_degrees(),
                    c.bracket.0.to_degrees(),
                    c.bracket.1.to_degrees(),
                    c.period,
                    c.period / 50.0,
                    t0.elapsed()
                ),
                None => println!("no pair of releases brackets a cycle  {:?}", t0.elapsed()),
            }
        }
        "iterate" => {
            // the outer iteration at the average dynamic conditions (docs/unsteady.md): from
            // START_AMP (deg) and START_K, the rig of the fixtures (C1 from Ixx 2.7e-4 slug ft²
            // scaled by span cubed, 50 ft/s, sea level)
            let (ul, inertia) = sweep_lattice_on_rig()?;
            let it = IterateOptions {
                spread: env("SPREAD", 0.2),
                tolerance: env("TOL", 0.01),
                max_iterations: env("MAXIT", 8.0) as usize,
                ..Default::default()
            };
            let t0 = Instant::now();
            let out = ul.iterate_average_conditions(
                inertia.c1,
                (env("START_AMP", 9.0).to_radians(), env("START_K", 0.0166)),
                &it,
            )?;
            for (i, s) in out.iterates.iter().enumerate() {
                let d = &s.derivatives;
                println!(
                    "iterate {i}: A {:.3} deg k {:.5} | Clb {:.4} Clp0 {:+.5} Clpb {:+.4} Clpp {:+.4} resid {:.1e} | Clp_eq {:?} | next {:?}",
                    s.amplitude.to_degrees(),
                    s.reduced_frequency,
                    d.cl_beta,
                    d.cl_p0,
                    d.cl_pbeta,
                    d.cl_pp,
                    d.damping_residual,
                    d.design
                        .iter()
                        .map(|r| (r.amplitude.to_degrees(), r.reduced_frequency, r.cl_p_equivalent))
                        .collect::<Vec<_>>(),
                    s.next.map(|c| (c.amplitude.map(f64::to_degrees), c.reduced_frequency)),
                );
            }
            let period_s = out.cycle.map(|c| 2.0 * std::f64::consts::PI / c.omega / 50.0);
            println!(
                "end {:?} cycle {:?} period {:?} s  {:?}",
                out.end,
                out.cycle
                    .map(|c| (c.amplitude.map(f64::to_degrees), c.reduced_frequency, c.stable)),
                period_s,
                t0.elapsed()
            );
        }
        "debug" => {
            let spec = LatticeSpec::new(8, 8, Spacing::Uniform);
            let a = 20f64.to_radians();
            let opts = UnsteadyOptions {
                time_step: 0.125,
                wake_length: 2.0,
                max_node_speed: 1e9,
                ..Default::default()
            };
            let ul = UnsteadyLattice::new(&delta, &spec, a, opts)?;
            for steps in [1usize, 2, 3] {
                let out = ul.run(&Motion::Impulsive { beta: 0.0 }, steps as f64 * 0.125, None)?;
                let g = &out.wake.bound_gamma;
                let (nr, nc) = out.wake.bound_shape;
                println!("steps {steps}: CN {:.4}", out.history.coefficients.last().unwrap().CN);
                for i in [0, 1, nr - 1] {
                    println!(
                        "  row {i}: {:?}",
                        (0..nc).map(|j| format!("{:.4}", g[i * nc + j])).collect::<Vec<_>>()
                    );
                }
                for sh in &out.wake.sheets {
                    println!(
                        "  {:?} row0 {:?}",
                        sh.kind,
                        sh.rows[0]
                            .iter()
                            .take(3)
                            .map(|p| format!("{:.3},{:.3},{:.3}", p[0], p[1], p[2]))
                            .collect::<Vec<_>>()
                    );
                }
            }
        }
        "identify" => {
            let sweep = env("SWEEP", 80.0);
            let g = delta_wing(sweep.to_radians())?;
            let spec = LatticeSpec::new(env("N", 8.0) as usize, env("N", 8.0) as usize, Spacing::Uniform);
            let a = env("ALPHA", 25.0).to_radians();
            let opts = UnsteadyOptions {
                time_step: env("DT", 0.125),
                leading_edge_separation: env("LE", 1.0) > 0.5,
                apex: apex(),
                ..Default::default()
            };
            let ul = UnsteadyLattice::new(&g, &spec, a, opts)?;
            let (s_ref, b_ref, _) = ul.lattice().reference();
            let ixx = 2.7e-4 * (b_ref / 0.35265f64).powi(3);
            let c1 = RollInertia::from_dimensional(0.002377, 50.0, ixx, 0.0, s_ref, b_ref, 1.0)?.c1;
            let k0 = env("K", 0.025);
            let d = |x: f64| x.to_radians();
            let design = [(d(5.0), k0), (d(15.0), k0), (d(15.0), 0.5 * k0), (d(25.0), k0)];
            let t0 = Instant::now();
            let id = ul.identify(&design, 3)?;
            println!("{}", serde_json::to_string(&id).unwrap());
            println!(
                "first-order cycle: {:?}  ({:?})",
                id.first_order_cycle(c1, a, b_ref),
                t0.elapsed()
            );
        }
        "gmap" => {
            let spec = LatticeSpec::new(8, 8, Spacing::Uniform);
            let delta = delta_wing((4.0f64).atan())?;
            let a = env("ALPHA", 10.0).to_radians();
            let opts = UnsteadyOptions {
                time_step: env("DT", 0.0625),
                wake_length: env("WL", 3.0),
                apex: apex(),
                ..Default::default()
            };
            let ul = UnsteadyLattice::new(&delta, &spec, a, opts)?;
            for dur in [0.0625, 0.125, 0.5, 2.0, 8.0] {
                let out = ul.run(&Motion::Impulsive { beta: 0.0 }, dur, None)?;
                let g = &out.wake.bound_gamma;
                let (nr, nc) = out.wake.bound_shape;
                println!("t {dur}: CL {:.4}", out.history.coefficients.last().unwrap().CL);
                for i in 0..nr {
                    println!(
                        "  row {i}: {}",
                        (0..nc)
                            .map(|j| format!("{:8.4}", g[i * nc + j]))
                            .collect::<Vec<_>>()
                            .join(" ")
                    );
                }
                for sh in &out.wake.sheets {
                    let n = sh.gamma.len();
                    for k in [0, 1, n / 2, n - 1] {
                        if k < n {
                            println!(
                                "  {:?} age {k}: {}",
                                sh.kind,
                                sh.gamma[k]
                                    .iter()
                                    .map(|x| format!("{:8.4}", x))
                                    .collect::<Vec<_>>()
                                    .join(" ")
                            );
                        }
                    }
                }
            }
        }
        "stepcost" => {
            let opts = UnsteadyOptions {
                time_step: 0.0625,
                wake_length: 3.0,
                ..Default::default()
            };
            let ul = UnsteadyLattice::new(
                &delta,
                &LatticeSpec::new(8, 8, Spacing::Uniform),
                20f64.to_radians(),
                opts,
            )?;
            let m = Motion::Impulsive { beta: 0.0 };
            let mut march = ul.begin(&m)?;
            for _ in 0..48 {
                ul.step(&mut march, &m)?;
            }
            let t0 = Instant::now();
            for _ in 0..50 {
                ul.step(&mut march, &m)?;
            }
            println!("per step {:?} with {} rings", t0.elapsed() / 50, march.wake_rings());
        }
        _ => {}
    }
    Ok(())
}
