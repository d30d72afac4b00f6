//! `wingrock`: predict wing rock from a case file.
//!
//! This binary and its library (`src/lib.rs`) are the only part of wingrock that does file IO
//! and formatting (docs/ARCHITECTURE.md). Here: the arguments are parsed, the case file read,
//! one function of the library called and its text printed. Errors go to stderr as one line
//! with a non-zero exit status.

use clap::{Parser, Subcommand};
use std::io::Write;
use std::path::PathBuf;
use std::process::ExitCode;
use wingrock_cli::{CaseSource, Failure, Report};

/// Largest worker count accepted from `RAYON_NUM_THREADS`, as a multiple of the machine's
/// available parallelism: beyond a few threads per core a CPU-bound sweep only gets slower,
/// and 10⁵ threads take minutes to spawn (issue 13).
const MAX_THREADS_PER_CORE: usize = 4;

/// Wing rock (roll limit cycles of slender wings) by the method of Hsu & Lan (1985).
#[derive(Debug, Parser)]
#[command(name = "wingrock", version, about, long_about = None)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Limit-cycle amplitude, frequency, period and stability from first-order averaging
    /// (1-DOF Eqs. 7-9; 3-DOF Eqs. 19-22 or the consistent harmonic balance).
    Predict {
        /// The case file (TOML).
        case: PathBuf,
        /// Print a JSON array (one object per angle of attack) instead of a table.
        #[arg(long)]
        json: bool,
        /// Exit non-zero if any angle of attack ended in an error (default: exit 0 when at
        /// least one was computed; failed points are rows with their reason).
        #[arg(long)]
        strict: bool,
    },
    /// Integrate the case's equations of motion to a steady state and measure the motion.
    Simulate {
        /// The case file (TOML).
        case: PathBuf,
        /// Angle of attack, deg (default: every alpha_deg of the case).
        #[arg(long = "alpha-deg", allow_hyphen_values = true)]
        alpha_deg: Option<f64>,
        /// Initial bank angle, deg (default 5).
        #[arg(long = "phi0-deg", default_value_t = 5.0, allow_hyphen_values = true)]
        phi0_deg: f64,
        /// Cap on the number of roll cycles (default: run until amplitude and period settle).
        #[arg(long)]
        cycles: Option<usize>,
        /// Work budget per angle of attack: integrator steps (default 10000000, docs/budgets.md).
        #[arg(long = "max-steps")]
        max_steps: Option<usize>,
        /// Wall-clock budget per angle of attack, s (default: none; the step budget bounds work).
        #[arg(long = "max-seconds", allow_hyphen_values = true)]
        max_seconds: Option<f64>,
        /// Work budget of the whole run, integrator steps over every angle of attack (default
        /// 1000000000); points after it is spent are error rows.
        #[arg(long = "max-total-steps")]
        max_total_steps: Option<u64>,
        /// Print a JSON array (one object per angle of attack) instead of a table.
        #[arg(long)]
        json: bool,
        /// Exit non-zero if any angle of attack ended in an error.
        #[arg(long)]
        strict: bool,
    },
    /// Stability derivatives of a planform from the vortex-lattice model, body and stability axes.
    Derivatives {
        // `help =` rather than a doc comment: rustdoc reads `[geometry]` as a link.
        #[arg(
            help = "The case file (TOML) with [geometry] and [lattice] tables",
            required_unless_present = "avl",
            conflicts_with = "avl"
        )]
        case: Option<PathBuf>,
        /// An AVL geometry file instead of a case file: its surfaces, reference values, Mach and
        /// lattice (docs/avl.md); needs --alpha-deg.
        #[arg(long)]
        avl: Option<PathBuf>,
        /// Angle of attack, deg; repeat for several (default: the case's flight.alpha_deg).
        #[arg(long = "alpha-deg", allow_hyphen_values = true)]
        alpha_deg: Vec<f64>,
        /// Sideslip, deg.
        #[arg(long = "beta-deg", default_value_t = 0.0, allow_hyphen_values = true)]
        beta_deg: f64,
        /// Potential flow only (no vortex lift).
        #[arg(long)]
        potential: bool,
        /// Print a JSON array (one object per angle of attack) instead of a table.
        #[arg(long, conflicts_with = "format")]
        json: bool,
        /// Output layout: `avl-st` prints AVL's ST block (stability and body axes) per angle of
        /// attack, to diff against AVL.
        #[arg(long, value_parser = ["table", "json", "avl-st"])]
        format: Option<String>,
        /// Write the lattice panels with circulation and load at each angle of attack as
        /// ParaView files (.vtp, .pvd) into this directory (docs/paraview.md).
        #[arg(long, value_name = "DIR")]
        vtk: Option<PathBuf>,
    },
    // `about =` rather than a doc comment: rustdoc reads `[sweep]` as a link.
    #[command(
        about = "Wing rock across angle of attack (and the case's [sweep] speeds and configurations): the paper's outer aero-dynamics iteration at every point, the onset alpha, the largest amplitude, and plots"
    )]
    Sweep {
        #[arg(help = "The case file (TOML) with [geometry] or [derivatives]")]
        case: PathBuf,
        /// Write results.csv, results.json and SVG plots into this directory (created if needed).
        #[arg(long)]
        out: Option<PathBuf>,
        /// Print a JSON array (the `predict` objects plus `iterations`) instead of tables.
        #[arg(long, conflicts_with = "csv")]
        json: bool,
        /// Print the per-alpha results as CSV instead of tables.
        #[arg(long)]
        csv: bool,
        /// Exit non-zero if any point ended in an error.
        #[arg(long)]
        strict: bool,
        /// Compute only share K of N (1 <= K <= N: every N-th point and onset search) and write
        /// it to DIR/shard-K-of-N.msgpack for `wingrock merge` (docs/cluster.md).
        #[arg(long, value_name = "K/N", requires = "out", conflicts_with_all = ["json", "csv", "strict"])]
        shard: Option<String>,
    },
    /// Join the shares of a sharded sweep (the --out directories of `sweep --shard K/N`) into
    /// the results.csv, results.json and plots of the single run (docs/cluster.md).
    Merge {
        /// Directories holding shard-K-of-N.msgpack files.
        #[arg(required = true)]
        dirs: Vec<PathBuf>,
        /// Write results.csv, results.json and SVG plots into this directory (created if needed).
        #[arg(long)]
        out: Option<PathBuf>,
        /// Print a JSON array (the `predict` objects plus `iterations`) instead of tables.
        #[arg(long, conflicts_with = "csv")]
        json: bool,
        /// Print the per-alpha results as CSV instead of tables.
        #[arg(long)]
        csv: bool,
        /// Exit non-zero if any point ended in an error.
        #[arg(long)]
        strict: bool,
    },
    /// Body-axis coefficients at one state (alpha, beta, pbar, rbar) from the vortex-lattice model.
    Aero {
        // `help =` rather than a doc comment: rustdoc reads `[geometry]` as a link.
        #[arg(help = "The case file (TOML) with [geometry] and [lattice] tables")]
        case: PathBuf,
        /// Angle of attack, deg.
        #[arg(long = "alpha-deg", allow_hyphen_values = true)]
        alpha_deg: f64,
        /// Sideslip, deg.
        #[arg(long = "beta-deg", default_value_t = 0.0, allow_hyphen_values = true)]
        beta_deg: f64,
        /// Body-axis roll rate p b/2V.
        #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
        pbar: f64,
        /// Body-axis yaw rate r b/2V.
        #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
        rbar: f64,
        /// Potential flow only (no vortex lift).
        #[arg(long)]
        potential: bool,
        /// Print one JSON object instead of a table.
        #[arg(long)]
        json: bool,
        /// Write the lattice panels with circulation and load as ParaView files (.vtp, .pvd)
        /// into this directory (docs/paraview.md).
        #[arg(long, value_name = "DIR")]
        vtk: Option<PathBuf>,
    },
    /// Run the unsteady vortex lattice with leading-edge separation: an impulsive start, a
    /// forced roll, or the wing free to roll on its sting (keys in docs/unsteady.md).
    Unsteady {
        // `help =` rather than a doc comment: rustdoc reads `[geometry]` as a link.
        #[arg(help = "The case file (TOML): [geometry], [lattice], [flight], [mass], [unsteady]")]
        case: PathBuf,
        /// The motion; overrides `unsteady.motion`.
        #[arg(long, value_parser = ["impulsive", "forced-roll", "free-roll"])]
        motion: Option<String>,
        /// Angle of attack in degrees; overrides `flight.alpha_deg`.
        #[arg(long = "alpha-deg", allow_hyphen_values = true)]
        alpha_deg: Option<f64>,
        /// Write history.csv, result.json, wake.json and SVG plots into this directory.
        #[arg(long)]
        out: Option<PathBuf>,
        /// Print one JSON object (time histories, status, amplitude and period).
        #[arg(long)]
        json: bool,
        /// Write the bound lattice and the wake sheets as ParaView files (.vtp, .pvd) into this
        /// directory (docs/paraview.md).
        #[arg(long, value_name = "DIR")]
        vtk: Option<PathBuf>,
        /// Steps between the wake snapshots of the --vtk time series (default: about 100
        /// snapshots over the run; the last step is always written).
        #[arg(long, value_name = "N", requires = "vtk")]
        vtk_every: Option<usize>,
    },
    /// Identify the rolling-moment derivatives of Eqs. 2-3 from forced-roll cycles of the unsteady
    /// lattice at each alpha, with the first-order limit cycle they predict, and write them as a
    /// derivative-table case for `sweep` (docs/unsteady.md, identification).
    Identify {
        /// The unsteady case file (TOML): [geometry], [lattice], [flight], [mass], [unsteady].
        case: PathBuf,
        /// Angle of attack in degrees (repeat for several); overrides `flight.alpha_deg`.
        #[arg(long = "alpha-deg", allow_hyphen_values = true)]
        alpha_deg: Vec<f64>,
        /// Reference reduced frequency k0 = Omega b / 2V of the forced-roll design (default 0.025).
        #[arg(long = "reduced-frequency")]
        reduced_frequency: Option<f64>,
        /// Write identified.toml (a derivative-table case) and identified.json here; a rerun with
        /// the same case, alphas and design reads them back instead of recomputing.
        #[arg(long)]
        out: Option<PathBuf>,
        /// Print one JSON array (one object per alpha) instead of a table.
        #[arg(long)]
        json: bool,
        /// Also run the paper's outer iteration with the derivatives re-identified at each
        /// iterate's own amplitude and frequency (the average dynamic conditions), from the
        /// fixed design's cycle (capped at 60 deg) or from --at-iterate=START_DEG; minutes per
        /// alpha, cached in --out.
        #[arg(long = "at-iterate", value_name = "START_DEG", num_args = 0..=1, require_equals = true)]
        at_iterate: Option<Option<f64>>,
        /// Relative spread h of the iteration's local design, A(1 +- h) and k(1 + h), in (0, 0.5)
        /// (default 0.2); a smaller one keeps the forced rolls of a large cycle below 90 deg.
        #[arg(long, requires = "at_iterate", allow_hyphen_values = true)]
        spread: Option<f64>,
    },
    /// Bifurcation diagram: continue the exact limit cycle in one parameter from the Hopf point and
    /// from the case's cycles, with stability, folds and the first-order branches.
    Continue {
        /// The case file (TOML) with a derivative set.
        case: PathBuf,
        /// alpha_deg, speed, density, mass, Ixx, Izz, Ixz, or a derivative key (Cl_p0, Cn_r, ...).
        #[arg(long)]
        parameter: String,
        /// Lower end of the parameter range (deg for alpha_deg; default in docs/continuation.md).
        #[arg(long, allow_hyphen_values = true)]
        from: Option<f64>,
        /// Upper end of the parameter range.
        #[arg(long, allow_hyphen_values = true)]
        to: Option<f64>,
        /// Write branches.csv, branches.json and bifurcation.svg into this directory.
        #[arg(long)]
        out: Option<PathBuf>,
        /// Print one JSON object (branches, special points, first-order branches).
        #[arg(long)]
        json: bool,
    },
    /// Run every fixture comparison and print the table of docs/validation.md (or write or check it).
    Validate {
        /// Regenerate this file (docs/validation.md): the table, then docs/validation/*.md verbatim.
        #[arg(long, conflicts_with = "check")]
        write: Option<PathBuf>,
        /// Fail if this file differs from what --write would produce.
        #[arg(long)]
        check: Option<PathBuf>,
    },
}

/// Print one line on stderr; a closed stderr is not worth a panic.
fn error_line(msg: &str) {
    let _ = writeln!(std::io::stderr(), "error: {}", msg.replace('\n', " "));
}

/// Clamp `RAYON_NUM_THREADS` to [`MAX_THREADS_PER_CORE`] × the available parallelism, with a
/// one-line warning; other values are left to rayon.
fn clamp_rayon_threads() {
    let Some(n) = std::env::var("RAYON_NUM_THREADS")
        .ok()
        .and_then(|v| v.trim().parse::<usize>().ok())
    else {
        return;
    };
    let cores = std::thread::available_parallelism().map_or(1, usize::from);
    let max = MAX_THREADS_PER_CORE * cores;
    if n > max {
        let _ = writeln!(
            std::io::stderr(),
            "warning: RAYON_NUM_THREADS = {n} exceeds {MAX_THREADS_PER_CORE} x {cores} available cores; using {max} threads"
        );
        // An explicit count takes precedence over the environment variable.
        let _ = rayon::ThreadPoolBuilder::new().num_threads(max).build_global();
    }
}

/// Write the whole stdout. A closed pipe (`| head`) ends quietly with success, as other Unix
/// tools do; any other failure (`> /dev/full`) is one line on stderr and a failure exit.
fn write_stdout(text: &str) -> ExitCode {
    let mut out = std::io::stdout().lock();
    match out.write_all(text.as_bytes()).and_then(|()| out.flush()) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => ExitCode::SUCCESS,
        Err(e) => {
            error_line(&format!("cannot write to stdout: {e}"));
            ExitCode::FAILURE
        }
    }
}

fn main() -> ExitCode {
    clamp_rayon_threads();
    let cli = match Cli::try_parse() {
        Ok(c) => c,
        Err(e) => {
            use clap::error::ErrorKind;
            if matches!(
                e.kind(),
                ErrorKind::DisplayHelp
                    | ErrorKind::DisplayVersion
                    | ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand
            ) {
                // Help on a closed or full stdout: nothing useful is left to say.
                let _ = write_stdout(&e.render().to_string());
                return if e.kind() == ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand {
                    ExitCode::from(2)
                } else {
                    ExitCode::SUCCESS
                };
            }
            // clap's messages carry usage lines; keep the first, which names the problem.
            let text = e.to_string();
            // a line ending in ':' introduces what follows ("required arguments were not
            // provided:" then "<CASE>"): join it with the next lines up to the usage
            let mut lines = text.lines().map(str::trim).filter(|l| !l.is_empty());
            let mut first = lines.next().unwrap_or("invalid arguments").to_string();
            while first.ends_with(':') {
                match lines.next() {
                    Some(next) if !next.starts_with("Usage:") => {
                        first.push(' ');
                        first.push_str(next);
                    }
                    _ => break,
                }
            }
            let _ = writeln!(std::io::stderr(), "{first}");
            return ExitCode::from(2);
        }
    };
    let mut strict = false;
    let read = |path: &std::path::Path| CaseSource::read(path).map_err(Failure::from);
    let result: Result<Report, Failure> = match cli.command {
        Command::Predict { case, json, strict: s } => {
            strict = s;
            read(&case).and_then(|c| wingrock_cli::predict(&c, json))
        }
        Command::Simulate {
            case,
            alpha_deg,
            phi0_deg,
            cycles,
            max_steps,
            max_seconds,
            max_total_steps,
            json,
            strict: s,
        } => {
            strict = s;
            let limits = wingrock_cli::SimulateLimits {
                cycles,
                max_steps,
                max_seconds,
                max_total_steps,
            };
            read(&case).and_then(|c| wingrock_cli::simulate(&c, alpha_deg, phi0_deg, limits, json))
        }
        Command::Derivatives {
            case,
            avl,
            alpha_deg,
            beta_deg,
            potential,
            json,
            format,
            vtk,
        } => {
            use wingrock_cli::{DerivativesInput, Format};
            let format = match (json, format.as_deref()) {
                (true, _) | (_, Some("json")) => Format::Json,
                (_, Some("avl-st")) => Format::AvlSt,
                _ => Format::Table,
            };
            let vtk = vtk.as_deref();
            match avl {
                Some(a) => {
                    wingrock_cli::derivatives(DerivativesInput::Avl(&a), &alpha_deg, beta_deg, potential, format, vtk)
                }
                None => read(&case.unwrap_or_default()).and_then(|c| {
                    wingrock_cli::derivatives(DerivativesInput::Case(&c), &alpha_deg, beta_deg, potential, format, vtk)
                }),
            }
            .map(Report::text)
        }
        Command::Sweep {
            case,
            out,
            json,
            csv,
            strict: s,
            shard,
        } => {
            strict = s;
            match (shard, out.as_deref()) {
                (Some(k), Some(dir)) => wingrock_cli::sweep_shard(&case, &k, dir).map_err(Failure::from),
                _ => read(&case).and_then(|c| wingrock_cli::sweep(&c, out.as_deref(), json, csv, None)),
            }
        }
        Command::Merge {
            dirs,
            out,
            json,
            csv,
            strict: s,
        } => {
            strict = s;
            wingrock_cli::merge_dirs(&dirs, out.as_deref(), json, csv).map_err(Failure::from)
        }
        Command::Aero {
            case,
            alpha_deg,
            beta_deg,
            pbar,
            rbar,
            potential,
            json,
            vtk,
        } => read(&case)
            .and_then(|c| wingrock_cli::aero(&c, alpha_deg, beta_deg, pbar, rbar, potential, json, vtk.as_deref()))
            .map(Report::text),
        Command::Continue {
            case,
            parameter,
            from,
            to,
            out,
            json,
        } => wingrock_cli::continue_cmd(&case, &parameter, from, to, out.as_deref(), json)
            .map(Report::text)
            .map_err(Failure::from),
        Command::Validate { write, check } => wingrock_cli::validate(write.as_deref(), check.as_deref())
            .map(Report::text)
            .map_err(Failure::from),
        Command::Identify {
            case,
            alpha_deg,
            reduced_frequency,
            out,
            json,
            at_iterate,
            spread,
        } => wingrock_cli::identify(
            &case,
            &alpha_deg,
            reduced_frequency,
            out.as_deref(),
            json,
            at_iterate.map(|start_deg| wingrock_cli::AtIterate { start_deg, spread }),
            &wingrock_cli::SilentProgress,
        )
        .map(Report::text)
        .map_err(Failure::from),
        Command::Unsteady {
            case,
            motion,
            alpha_deg,
            out,
            json,
            vtk,
            vtk_every,
        } => read(&case)
            .and_then(|c| {
                wingrock_cli::unsteady(
                    &c,
                    motion.as_deref(),
                    alpha_deg,
                    out.as_deref(),
                    json,
                    vtk.as_deref().map(|d| (d, vtk_every)),
                    true,
                    None,
                )
            })
            .map(Report::text),
    };
    finish(result, strict)
}

/// Print a command's report, or its failure, and give the exit status.
fn finish(result: Result<Report, Failure>, strict: bool) -> ExitCode {
    match result {
        Ok(r) => {
            // Not one point computed: the run has no result, only its first error.
            if let Some(e) = r.none_computed() {
                error_line(&e.message);
                return ExitCode::FAILURE;
            }
            let code = write_stdout(&r.text);
            if code != ExitCode::SUCCESS {
                return code;
            }
            if let Some(e) = r.strict_failure().filter(|_| strict) {
                error_line(&e.message);
                return ExitCode::FAILURE;
            }
            ExitCode::SUCCESS
        }
        Err(e) => {
            error_line(&e.message);
            ExitCode::FAILURE
        }
    }
}
