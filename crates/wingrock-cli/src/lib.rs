//! The library behind the `wingrock` binary: every subcommand as a function from a case
//! ([`CaseSource`]: its text, where it came from) and the command's options to its stdout text
//! ([`Report`]) or a one-line [`Failure`]. The binary (`main.rs`) parses the arguments, reads
//! the case file, calls one of these and prints; the Python package (crate `wingrock-py`) calls
//! the same functions with `json = true`, so that its results are the `--json` output itself,
//! not a second rendering of it.
//!
//! Only this crate does file IO and formatting (docs/ARCHITECTURE.md). The functions here write
//! files only where an option asks for them (`out`, `vtk`: `None` writes nothing) and draw a
//! progress bar only when asked and stderr is a terminal.

mod aero_cmd;
mod avl_case;
mod case;
mod commands;
mod continue_cmd;
mod derivatives;
mod failure;
mod identify_cmd;
mod output;
mod plots;
mod shard_cmd;
mod sweep_cmd;
mod text_file;
mod unsteady_cmd;
mod validate;
mod vtk;

pub use aero_cmd::aero;
pub use case::CaseSource;
pub use commands::{SimulateLimits, predict, simulate};
pub use continue_cmd::continue_cmd;
pub use derivatives::{DerivativesInput, Format, derivatives};
pub use failure::Failure;
pub use identify_cmd::{AtIterate, identify};
pub use output::Report;
pub use shard_cmd::{merge_dirs, sweep_shard};
pub use unsteady_cmd::unsteady;
pub use validate::validate;
pub use wingrock_sweep::{Progress, Silent as SilentProgress};

/// `wingrock sweep`: a case with `[model] aero = "unsteady"` goes to the per-α identification
/// and the sweep of the identified table (which draws its own bar and takes no `observer`),
/// any other to the paper's outer iteration at every point. `observer` receives the progress;
/// `None`: a bar on stderr when it is a terminal. (Here, at the root, so that `sweep_cmd` and
/// `identify_cmd`, which uses `sweep_cmd`, import no cycle.)
pub fn sweep(
    source: &CaseSource,
    out: Option<&std::path::Path>,
    json: bool,
    csv_out: bool,
    observer: Option<&dyn Progress>,
) -> Result<Report, Failure> {
    if let Some(us) =
        wingrock_case::UnsteadySweep::detect(&source.text).map_err(|e| Failure::case(&source.label, &e))?
    {
        // The label as a path: the file for a file source; for text, a name whose parent is
        // the current directory, against which text resolves its relative paths.
        let path = std::path::PathBuf::from(&source.label);
        return Ok(identify_cmd::unsteady_sweep(
            &path,
            &source.text,
            &us,
            out,
            json,
            csv_out,
            observer,
        )?);
    }
    sweep_cmd::sweep(source, out, json, csv_out, observer)
}
