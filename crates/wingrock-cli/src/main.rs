//! `wingrock`: predict wing rock from a case file.
//!
//! This binary is the only part of wingrock that does file IO and formatting (docs/ARCHITECTURE.md).
//! Errors go to stderr as one line with a non-zero exit status.

mod aero_cmd;
mod case;
mod commands;
mod derivatives;
mod geometry_case;
mod output;
mod plots;
mod sweep_case;
mod sweep_cmd;
mod unsteady_cmd;
mod validate;

use clap::{Parser, Subcommand};
use std::path::PathBuf;
use std::process::ExitCode;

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
        /// Print a JSON array (one object per angle of attack) instead of a table.
        #[arg(long)]
        json: bool,
    },
    /// Stability derivatives of a planform from the vortex-lattice model, body and stability axes.
    Derivatives {
        // `help =` rather than a doc comment: rustdoc reads `[geometry]` as a link.
        #[arg(help = "The case file (TOML) with [geometry] and [lattice] tables")]
        case: PathBuf,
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
        #[arg(long)]
        json: bool,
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
    },
    /// Run every fixture comparison and print the table of docs/validation.md.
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
    },
    /// Run the unsteady vortex lattice with leading-edge separation: an impulsive start, a
    /// forced roll, or the wing free to roll on its sting (keys in docs/unsteady.md).
    Unsteady {
        /// The case file (TOML): [geometry], [lattice], [flight], [mass], [unsteady].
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
    },
    Validate {
        /// Regenerate this file (docs/validation.md): the table, then docs/validation/*.md verbatim.
        #[arg(long, conflicts_with = "check")]
        write: Option<PathBuf>,
        /// Fail if this file differs from what --write would produce.
        #[arg(long)]
        check: Option<PathBuf>,
    },
}

fn main() -> ExitCode {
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
                let _ = e.print();
                return if e.kind() == ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand {
                    ExitCode::from(2)
                } else {
                    ExitCode::SUCCESS
                };
            }
            // clap's messages carry usage lines; keep the first, which names the problem.
            let text = e.to_string();
            let first = text
                .lines()
                .find(|l| !l.trim().is_empty())
                .unwrap_or("invalid arguments");
            eprintln!("{}", first.trim());
            return ExitCode::from(2);
        }
    };
    let result = match cli.command {
        Command::Predict { case, json } => commands::predict(&case, json),
        Command::Simulate {
            case,
            alpha_deg,
            phi0_deg,
            cycles,
            json,
        } => commands::simulate(&case, alpha_deg, phi0_deg, cycles, json),
        Command::Derivatives {
            case,
            alpha_deg,
            beta_deg,
            potential,
            json,
        } => derivatives::derivatives(&case, &alpha_deg, beta_deg, potential, json),
        Command::Sweep { case, out, json, csv } => sweep_cmd::sweep(&case, out.as_deref(), json, csv),
        Command::Aero {
            case,
            alpha_deg,
            beta_deg,
            pbar,
            rbar,
            potential,
            json,
        } => aero_cmd::aero(&case, alpha_deg, beta_deg, pbar, rbar, potential, json),
        Command::Validate { write, check } => validate::validate(write.as_deref(), check.as_deref()),
        Command::Unsteady {
            case,
            motion,
            alpha_deg,
            out,
            json,
        } => unsteady_cmd::unsteady(&case, motion.as_deref(), alpha_deg, out.as_deref(), json),
    };
    match result {
        Ok(text) => {
            print!("{text}");
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("error: {}", e.replace('\n', " "));
            ExitCode::FAILURE
        }
    }
}
