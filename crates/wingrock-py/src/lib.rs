//! `wingrock._wingrock`: the native module of the Python package `wingrock` (docs/python.md).
//!
//! Every function takes a case (a TOML path, TOML text or a dict of the same schema), runs the
//! command of the `wingrock` CLI with `--json` through its library (`wingrock_cli`), with the
//! GIL released, and turns that JSON text into Python objects: the keys and their order are
//! the CLI's, numbers arrays become numpy `float64` arrays. Nothing here renders a result or
//! checks a case: the CLI library does both, so the two front ends cannot drift apart.

use numpy::PyArray1;
use pyo3::exceptions::PyTypeError;
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyFloat, PyInt, PyList, PyString, PyTuple};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex};
use std::time::Instant;
use wingrock_cli::{CaseSource, DerivativesInput, Failure, Format, Report, SimulateLimits};

/// Command-line flags as the Python keyword arguments that stand for them, for messages.
const FLAGS: [(&str, &str); 13] = [
    ("--max-total-steps", "max_total_steps"),
    ("--max-seconds", "max_seconds"),
    ("--max-steps", "max_steps"),
    ("--alpha-deg", "alpha_deg"),
    ("--beta-deg", "beta_deg"),
    ("--phi0-deg", "phi0_deg"),
    ("--potential", "potential"),
    ("--cycles", "cycles"),
    ("--motion", "motion"),
    ("--strict", "strict"),
    ("--pbar", "pbar"),
    ("--rbar", "rbar"),
    ("--avl", "avl"),
];

/// A flag in a message or key, as its keyword argument.
fn keyword(text: &str) -> String {
    FLAGS.iter().fold(text.to_string(), |t, (flag, kw)| t.replace(flag, kw))
}

/// The Python exception of a failure: `wingrock.CaseError` (also a `ValueError`) when the input
/// is wrong, `wingrock.WingrockError` otherwise; `str(e)` is the message, `e.key` the case key
/// or keyword argument it names (None when it names none).
fn raise(py: Python<'_>, f: Failure) -> PyErr {
    let class = if f.input { "CaseError" } else { "WingrockError" };
    let key = f.key.as_deref().map(keyword);
    let made = py
        .import("wingrock")
        .and_then(|m| m.getattr(class))
        .and_then(|c| c.call1((keyword(&f.message), key)));
    match made {
        Ok(e) => PyErr::from_value(e),
        Err(e) => e,
    }
}

/// A case-input problem found here (a dict value Python cannot write as TOML).
fn case_error(py: Python<'_>, key: Option<String>, message: String) -> PyErr {
    raise(
        py,
        Failure {
            message,
            key,
            input: true,
        },
    )
}

/// The case argument as a [`CaseSource`]: an `os.PathLike` is a path; a `str` is TOML text when
/// it has a newline, else a path when it names a file, else TOML text when it has an `=`, else
/// a path (so that a mistyped file name reads "cannot read case file"); a dict is converted to
/// TOML key by key. Text and dicts resolve relative paths (`geometry.avl`) against the current
/// directory and are named `case` when they set no `name`.
fn case_source(py: Python<'_>, case: &Bound<'_, PyAny>) -> PyResult<CaseSource> {
    let here = || std::env::current_dir().unwrap_or_default();
    let text = |text: String, label: &str| CaseSource::from_text(text, "case".into(), here(), label.into());
    if let Ok(d) = case.cast::<PyDict>() {
        let table = dict_table(py, d, "")?;
        let toml = toml::to_string(&toml::Value::Table(table))
            .map_err(|e| case_error(py, None, format!("<dict>: cannot write the dict as TOML: {e}")))?;
        return Ok(text(toml, "<dict>"));
    }
    let path: PathBuf = if let Ok(s) = case.cast::<PyString>() {
        let s = s.to_cow()?;
        let s: &str = &s;
        if s.contains('\n') || (!Path::new(s).is_file() && s.contains('=')) {
            return Ok(text(s.to_string(), "<string>"));
        }
        PathBuf::from(s)
    } else {
        let fspath = py.import("os")?.call_method1("fspath", (case,)).map_err(|_| {
            PyTypeError::new_err(format!(
                "case: expected a TOML file path (str or os.PathLike), TOML text (str) or a dict, got {}",
                case.get_type().name().map_or_else(|_| "?".into(), |n| n.to_string())
            ))
        })?;
        PathBuf::from(fspath.extract::<String>().map_err(|_| {
            PyTypeError::new_err("case: expected a str path from os.fspath (bytes paths are not supported)")
        })?)
    };
    let source = CaseSource::read(&path).map_err(|message| case_error(py, None, message))?;
    // The notes are kept and become Python warnings, never lines on stderr.
    Ok(CaseSource::from_text(
        source.text,
        source.name,
        source.dir,
        source.label,
    ))
}

/// A dict of the case schema as a TOML table; `at` is the dotted key of the dict.
fn dict_table(py: Python<'_>, d: &Bound<'_, PyDict>, at: &str) -> PyResult<toml::Table> {
    let mut table = toml::Table::new();
    for (k, v) in d.iter() {
        let Ok(k) = k.cast::<PyString>() else {
            return Err(case_error(
                py,
                (!at.is_empty()).then(|| at.to_string()),
                format!(
                    "<dict>: key {} in {}: expected a str key",
                    k.repr().map_or_else(|_| "?".into(), |r| r.to_string()),
                    if at.is_empty() { "the case" } else { at }
                ),
            ));
        };
        let k = k.to_cow()?.into_owned();
        let key = if at.is_empty() { k.clone() } else { format!("{at}.{k}") };
        table.insert(k, toml_value(py, &v, &key)?);
    }
    Ok(table)
}

/// One dict value as TOML: bool, int, float, str, dict, and list or tuple (numpy arrays through
/// `tolist()`). `None` and other types are errors naming the key.
fn toml_value(py: Python<'_>, v: &Bound<'_, PyAny>, key: &str) -> PyResult<toml::Value> {
    if v.is_instance_of::<PyBool>() {
        return Ok(toml::Value::Boolean(v.extract::<bool>()?));
    }
    if v.is_instance_of::<PyInt>() {
        return v.extract::<i64>().map(toml::Value::Integer).map_err(|_| {
            case_error(
                py,
                Some(key.into()),
                format!("<dict>: invalid {key} = {v}: expected an integer within 64 bits"),
            )
        });
    }
    if v.is_instance_of::<PyFloat>() {
        return Ok(toml::Value::Float(v.extract::<f64>()?));
    }
    if let Ok(s) = v.cast::<PyString>() {
        return Ok(toml::Value::String(s.to_cow()?.into_owned()));
    }
    if let Ok(d) = v.cast::<PyDict>() {
        return dict_table(py, d, key).map(toml::Value::Table);
    }
    let items: Vec<Bound<'_, PyAny>> = if let Ok(l) = v.cast::<PyList>() {
        l.iter().collect()
    } else if let Ok(t) = v.cast::<PyTuple>() {
        t.iter().collect()
    } else if !v.is_none() && v.hasattr("tolist")? {
        // numpy arrays and scalars
        let listed = v.call_method0("tolist")?;
        if listed.is_instance_of::<PyList>() {
            listed.cast::<PyList>()?.iter().collect()
        } else {
            return toml_value(py, &listed, key);
        }
    } else {
        let what = if v.is_none() {
            "None (omit the key instead)".to_string()
        } else {
            format!(
                "a {}",
                v.get_type().name().map_or_else(|_| "?".into(), |n| n.to_string())
            )
        };
        return Err(case_error(
            py,
            Some(key.into()),
            format!("<dict>: invalid {key}: got {what}: expected a bool, int, float, str, list or dict"),
        ));
    };
    items
        .iter()
        .enumerate()
        .map(|(i, x)| toml_value(py, x, &format!("{key}[{i}]")))
        .collect::<PyResult<Vec<_>>>()
        .map(toml::Value::Array)
}

/// The notes on unused sections as `wingrock.CaseNote` warnings.
fn warn_notes(py: Python<'_>, source: &CaseSource) -> PyResult<()> {
    let notes = source.take_notes();
    if notes.is_empty() {
        return Ok(());
    }
    let category = py.import("wingrock")?.getattr("CaseNote")?;
    let warnings = py.import("warnings")?;
    for n in notes {
        warnings.call_method1("warn", (n, &category, 2))?;
    }
    Ok(())
}

/// A per-point command's report as Python objects: the failure when no point was computed
/// (or, with `strict`, when any failed), else the JSON.
fn points_result(py: Python<'_>, report: Report, strict: bool) -> PyResult<Py<PyAny>> {
    if let Some(f) = report.none_computed() {
        return Err(raise(py, f));
    }
    if strict && let Some(f) = report.strict_failure() {
        return Err(raise(py, f));
    }
    json_to_py(py, &report.text)
}

/// Run `f` on the case with the GIL released, then warn the notes and raise a failure.
fn run<T: Send>(
    py: Python<'_>,
    source: CaseSource,
    f: impl FnOnce(&CaseSource) -> Result<T, Failure> + Send,
) -> PyResult<T> {
    let (result, source) = py.detach(move || (f(&source), source));
    warn_notes(py, &source)?;
    result.map_err(|e| raise(py, e))
}

/// Wing rock at every angle of attack of a case (`wingrock predict --json`).
///
/// `case` is a TOML file path (str or os.PathLike), TOML text, or a dict of the same schema.
/// Returns a list with one dict per angle of attack, with exactly the keys of
/// `wingrock predict --json` (`alpha_deg`, `dof`, `method`, `status`, `amplitude_deg`, ...,
/// `roots`). A point that fails is a dict with status "error" and its `reason`; when no point
/// was computed (or, with `strict=True`, when any failed) `WingrockError` is raised. Bad input
/// raises `CaseError` with `key`, the case key it names.
#[pyfunction]
#[pyo3(signature = (case, *, strict = false))]
fn predict(py: Python<'_>, case: &Bound<'_, PyAny>, strict: bool) -> PyResult<Py<PyAny>> {
    let source = case_source(py, case)?;
    let report = run(py, source, |s| wingrock_cli::predict(s, true))?;
    points_result(py, report, strict)
}

/// `predict` with the time spent in the Rust library call (parse, compute, JSON text), in
/// seconds: `(result, seconds)`. For the overhead benchmark (benches/python_overhead.py).
#[pyfunction]
#[pyo3(signature = (case, *, strict = false))]
fn _predict_timed(py: Python<'_>, case: &Bound<'_, PyAny>, strict: bool) -> PyResult<(Py<PyAny>, f64)> {
    let source = case_source(py, case)?;
    let (report, seconds) = run(py, source, |s| {
        let t = Instant::now();
        let r = wingrock_cli::predict(s, true);
        let seconds = t.elapsed().as_secs_f64();
        r.map(|r| (r, seconds))
    })?;
    Ok((points_result(py, report, strict)?, seconds))
}

/// Integrate the case's equations of motion to a settled state (`wingrock simulate --json`).
///
/// Keyword arguments are the CLI's options: `alpha_deg` (one angle instead of the case's),
/// `phi0_deg` (initial bank angle, default 5), `cycles`, `max_steps`, `max_seconds`,
/// `max_total_steps`, `strict`. Returns a list of dicts with the keys of `simulate --json`.
#[pyfunction]
#[pyo3(signature = (case, *, alpha_deg = None, phi0_deg = 5.0, cycles = None, max_steps = None, max_seconds = None, max_total_steps = None, strict = false))]
#[allow(clippy::too_many_arguments)]
fn simulate(
    py: Python<'_>,
    case: &Bound<'_, PyAny>,
    alpha_deg: Option<f64>,
    phi0_deg: f64,
    cycles: Option<usize>,
    max_steps: Option<usize>,
    max_seconds: Option<f64>,
    max_total_steps: Option<u64>,
    strict: bool,
) -> PyResult<Py<PyAny>> {
    let source = case_source(py, case)?;
    let limits = SimulateLimits {
        cycles,
        max_steps,
        max_seconds,
        max_total_steps,
    };
    let report = run(py, source, |s| {
        wingrock_cli::simulate(s, alpha_deg, phi0_deg, limits, true)
    })?;
    points_result(py, report, strict)
}

/// A float or a sequence of floats (`alpha_deg=`) as a list.
fn floats(v: Option<&Bound<'_, PyAny>>) -> PyResult<Vec<f64>> {
    match v {
        None => Ok(Vec::new()),
        Some(v) if v.is_none() => Ok(Vec::new()),
        Some(v) => match v.extract::<f64>() {
            Ok(x) => Ok(vec![x]),
            Err(_) => v
                .extract::<Vec<f64>>()
                .map_err(|_| PyTypeError::new_err("alpha_deg: expected a float or a sequence of floats")),
        },
    }
}

/// Stability derivatives of a planform from the vortex lattice (`wingrock derivatives --json`).
///
/// Give either `case` (with `[geometry]`) or `avl=` (an AVL geometry file path, which needs
/// `alpha_deg`). `alpha_deg` is a float or a list (default: the case's `flight.alpha_deg`),
/// `beta_deg` the sideslip, `potential=True` leaves out the vortex lift. Returns a list of
/// dicts, one per angle of attack, with the keys of `derivatives --json`.
#[pyfunction]
#[pyo3(signature = (case = None, *, avl = None, alpha_deg = None, beta_deg = 0.0, potential = false))]
fn derivatives(
    py: Python<'_>,
    case: Option<&Bound<'_, PyAny>>,
    avl: Option<&Bound<'_, PyAny>>,
    alpha_deg: Option<&Bound<'_, PyAny>>,
    beta_deg: f64,
    potential: bool,
) -> PyResult<Py<PyAny>> {
    let alphas = floats(alpha_deg)?;
    let text = match (case, avl) {
        (Some(case), None) => {
            let source = case_source(py, case)?;
            run(py, source, |s| {
                wingrock_cli::derivatives(
                    DerivativesInput::Case(s),
                    &alphas,
                    beta_deg,
                    potential,
                    Format::Json,
                    None,
                )
            })?
        }
        (None, Some(avl)) => {
            let path = PathBuf::from(
                py.import("os")?
                    .call_method1("fspath", (avl,))
                    .and_then(|p| p.extract::<String>())
                    .map_err(|_| PyTypeError::new_err("avl: expected an AVL file path (str or os.PathLike)"))?,
            );
            py.detach(|| {
                wingrock_cli::derivatives(
                    DerivativesInput::Avl(&path),
                    &alphas,
                    beta_deg,
                    potential,
                    Format::Json,
                    None,
                )
            })
            .map_err(|e| raise(py, e))?
        }
        _ => {
            return Err(PyTypeError::new_err(
                "derivatives: expected exactly one of case and avl= (an AVL geometry file)",
            ));
        }
    };
    json_to_py(py, &text)
}

/// Body-axis coefficients at one state from the vortex lattice (`wingrock aero --json`).
///
/// `alpha_deg` is required; `beta_deg`, `pbar` (p b/2V), `rbar` (r b/2V) default to 0;
/// `potential=True` leaves out the vortex lift. Returns one dict with `CL`, `CD`, `CY`, `Cl`,
/// `Cm`, `Cn`, `alpha_deg`, `beta_deg`, `pbar`, `rbar`.
#[pyfunction]
#[pyo3(signature = (case, *, alpha_deg, beta_deg = 0.0, pbar = 0.0, rbar = 0.0, potential = false))]
fn aero(
    py: Python<'_>,
    case: &Bound<'_, PyAny>,
    alpha_deg: f64,
    beta_deg: f64,
    pbar: f64,
    rbar: f64,
    potential: bool,
) -> PyResult<Py<PyAny>> {
    let source = case_source(py, case)?;
    let text = run(py, source, |s| {
        wingrock_cli::aero(s, alpha_deg, beta_deg, pbar, rbar, potential, true, None)
    })?;
    json_to_py(py, &text)
}

/// The progress of a sweep, handed to a Python callable `(done, total)`: the GIL is taken
/// only for the call, and the lock makes the calls in order (done never decreases). The first
/// exception the callback raises stops the calls and is raised when the sweep ends.
/// The sweep's observer: the optional Python progress callable, and the cancel flag that Ctrl-C
/// (or an exception raised by the callable) sets.
struct Callback {
    callback: Option<Py<PyAny>>,
    state: Mutex<(u64, u64, Option<PyErr>)>,
    cancel: Arc<AtomicBool>,
}

impl Callback {
    fn new(callback: Option<Py<PyAny>>) -> Self {
        Self {
            callback,
            state: Mutex::new((0, 0, None)),
            cancel: Arc::new(AtomicBool::new(false)),
        }
    }

    fn report(&self, update: impl FnOnce(&mut (u64, u64, Option<PyErr>))) {
        let Ok(mut state) = self.state.lock() else {
            return;
        };
        update(&mut state);
        let Some(callback) = &self.callback else { return };
        if state.2.is_some() {
            return;
        }
        let (done, total) = (state.0, state.1);
        if let Err(e) = Python::attach(|py| callback.call1(py, (done, total)).map(drop)) {
            state.2 = Some(e);
            self.cancel.store(true, Ordering::Relaxed);
        }
    }
}

impl wingrock_cli::Progress for Callback {
    fn set_total(&self, total: u64) {
        self.report(|s| s.1 = total);
    }
    fn advance(&self, n: u64) {
        self.report(|s| s.0 += n);
    }
    fn cancelled(&self) -> bool {
        self.cancel.load(Ordering::Relaxed)
    }
    fn cancel_flag(&self) -> Option<Arc<AtomicBool>> {
        Some(self.cancel.clone())
    }
}

/// [`run`] on a worker thread while this thread, between short sleeps without the GIL, checks
/// for signals ([`interruptible`]); the case's notes are warned about afterwards.
fn run_interruptible<T: Send>(
    py: Python<'_>,
    source: CaseSource,
    cancel: &AtomicBool,
    f: impl FnOnce(&CaseSource) -> Result<T, Failure> + Send,
) -> PyResult<T> {
    let (result, source) = interruptible(py, cancel, || (f(&source), source))?;
    warn_notes(py, &source)?;
    result.map_err(|e| raise(py, e))
}

/// `f` on a worker thread while this thread, between short sleeps without the GIL, checks for
/// signals: Ctrl-C sets `cancel`, the work stops (a sweep before its next point, a lattice run
/// before its next step), and the `KeyboardInterrupt` is raised once the worker has returned.
/// Python runs signal handlers on the main thread only, so the workers cannot see it themselves.
fn interruptible<T: Send>(py: Python<'_>, cancel: &AtomicBool, f: impl FnOnce() -> T + Send) -> PyResult<T> {
    let poll = std::time::Duration::from_millis(20);
    // the worker wakes this thread when it is done, so a short call returns at once
    let done = AtomicBool::new(false);
    let caller = std::thread::current();
    std::thread::scope(|scope| -> PyResult<_> {
        let worker = scope.spawn(|| {
            let r = f();
            done.store(true, Ordering::Release);
            caller.unpark();
            r
        });
        // `done`, or a worker that ended without setting it (a panic, reported by `join`)
        let finished = || done.load(Ordering::Acquire) || worker.is_finished();
        while !finished() {
            py.detach(|| std::thread::park_timeout(poll));
            if let Err(e) = py.check_signals() {
                cancel.store(true, Ordering::Relaxed);
                py.detach(|| {
                    while !finished() {
                        std::thread::park_timeout(poll);
                    }
                });
                return Err(e);
            }
        }
        worker
            .join()
            .map_err(|_| pyo3::exceptions::PyRuntimeError::new_err("internal: the worker thread panicked"))
    })
}

/// Wing rock across the case's angles of attack, configurations and speeds
/// (`wingrock sweep --json`), the points in parallel.
///
/// Returns a list of dicts with exactly the keys of `sweep --json` (the `predict` keys plus
/// `iterations`, `configuration`, `flight`, `speed`, `derivatives`, `linear`);
/// `wingrock.columns(result)` turns it into numpy columns. `progress`, a callable, is called
/// as `progress(done, total)` while the sweep runs (from worker threads, holding the GIL only
/// for the call); for an unsteady case a unit is one identified angle or one free roll. Ctrl-C
/// (or an exception raised by `progress`) stops the sweep before its next point and raises it.
/// `strict=True` raises if any point failed.
#[pyfunction]
#[pyo3(signature = (case, *, progress = None, strict = false))]
fn sweep(py: Python<'_>, case: &Bound<'_, PyAny>, progress: Option<Py<PyAny>>, strict: bool) -> PyResult<Py<PyAny>> {
    let source = case_source(py, case)?;
    let observer = Callback::new(progress.filter(|p| !p.is_none(py)));
    let report = run_interruptible(py, source, &observer.cancel, |s| {
        wingrock_cli::sweep(s, None, true, false, Some(&observer))
    })?;
    if let Some(e) = observer.state.into_inner().ok().and_then(|s| s.2) {
        return Err(e);
    }
    points_result(py, report, strict)
}

/// The unsteady vortex lattice with leading-edge separation (`wingrock unsteady --json`).
///
/// `motion` ("impulsive", "forced-roll", "free-roll") and `alpha_deg` override the case's.
/// Returns one dict with the keys of `unsteady --json`; the time histories (`time`, `phi_deg`,
/// `p`, `CL`, `CN`, `Cl`, `Cm`, `Cn`) are numpy arrays. Ctrl-C stops the run within one time
/// step and raises `KeyboardInterrupt`.
#[pyfunction]
#[pyo3(signature = (case, *, motion = None, alpha_deg = None))]
fn unsteady(
    py: Python<'_>,
    case: &Bound<'_, PyAny>,
    motion: Option<String>,
    alpha_deg: Option<f64>,
) -> PyResult<Py<PyAny>> {
    let source = case_source(py, case)?;
    let cancel = Arc::new(AtomicBool::new(false));
    let text = run_interruptible(py, source, &cancel, |s| {
        wingrock_cli::unsteady(
            s,
            motion.as_deref(),
            alpha_deg,
            None,
            true,
            None,
            false,
            Some(cancel.clone()),
        )
    })?;
    json_to_py(py, &text)
}

/// Whether a command's plain-text error is about its input: the CLI's input messages name the
/// key with these words ("invalid alpha_deg = ...", "cannot read case file", "missing table",
/// "unknown key"); the others (no angle identified) are no-result failures.
fn looks_like_input(message: &str) -> bool {
    ["invalid ", "cannot read", "missing ", "unknown "]
        .iter()
        .any(|w| message.contains(w))
}

/// The Eq. 2–3 derivatives, the polynomial and the lag candidates identified from forced-roll
/// cycles of the unsteady lattice (`wingrock identify --json`): one dict per angle of attack.
///
/// `case` is a case file path (str or os.PathLike): the cache key and the case's relative paths
/// are the file's. `alpha_deg` is a float or a list (default: the case's), `reduced_frequency`
/// the design's k0 (default 0.025), `out` a directory for `identified.json` (the cache, read back
/// on a rerun) and `identified.toml` (the derivative table for `sweep`). `at_iterate` runs the
/// paper's outer iteration with the derivatives re-identified at each iterate (`identify
/// --at-iterate`): `True` from the fixed design's cycle, a float from that start amplitude in
/// degrees; each dict then has `average_conditions`. `spread` (with `at_iterate`) is the
/// relative spread h of the iteration's local design, A(1 ± h) and k(1 + h), default 0.2. Ctrl-C stops the forced roll that is
/// running within one time step and raises `KeyboardInterrupt`; the cancelled angle is not cached.
#[pyfunction]
#[pyo3(signature = (case, *, alpha_deg = None, reduced_frequency = None, out = None, at_iterate = None, spread = None))]
fn identify(
    py: Python<'_>,
    case: &Bound<'_, PyAny>,
    alpha_deg: Option<&Bound<'_, PyAny>>,
    reduced_frequency: Option<f64>,
    out: Option<PathBuf>,
    at_iterate: Option<&Bound<'_, PyAny>>,
    spread: Option<f64>,
) -> PyResult<Py<PyAny>> {
    // None or False: no iteration; True: from the fixed design; a number: from that start
    let start: Option<Option<f64>> = match at_iterate {
        None => None,
        Some(v) if v.is_instance_of::<pyo3::types::PyBool>() => v.extract::<bool>()?.then_some(None),
        Some(v) => Some(Some(v.extract::<f64>().map_err(|_| {
            PyTypeError::new_err("at_iterate: expected True, False or a start amplitude in deg (a float)")
        })?)),
    };
    if start.is_none() && spread.is_some() {
        return Err(PyTypeError::new_err(
            "spread: the local design's spread of the average-conditions iteration needs at_iterate",
        ));
    }
    let at_iterate = start.map(|start_deg| wingrock_cli::AtIterate { start_deg, spread });
    let path: PathBuf = match case.cast::<PyString>() {
        Ok(s) if Path::new(&*s.to_cow()?).is_file() => PathBuf::from(&*s.to_cow()?),
        Ok(_) => {
            return Err(case_error(
                py,
                None,
                "case: expected the path of a case file for identify (its cache key and relative paths are the file's)"
                    .into(),
            ));
        }
        Err(_) => {
            let fspath = py.import("os")?.call_method1("fspath", (case,)).map_err(|_| {
                PyTypeError::new_err("case: expected a case file path (str or os.PathLike) for identify")
            })?;
            PathBuf::from(fspath.extract::<String>()?)
        }
    };
    let alphas = floats(alpha_deg)?;
    let observer = Callback::new(None);
    let result = interruptible(py, &observer.cancel, || {
        wingrock_cli::identify(
            &path,
            &alphas,
            reduced_frequency,
            out.as_deref(),
            true,
            at_iterate,
            &observer,
        )
    })?;
    let text = result.map_err(|message| {
        raise(
            py,
            Failure {
                input: looks_like_input(&message),
                message,
                key: None,
            },
        )
    })?;
    json_to_py(py, &text)
}

/// JSON text as Python objects in the text's key order: objects are dicts, arrays of numbers
/// with at least one non-integer (a Rust `f64` always prints with a `.` or exponent) are numpy
/// `float64` arrays (`null` as NaN), other arrays lists.
fn json_to_py(py: Python<'_>, text: &str) -> PyResult<Py<PyAny>> {
    use serde::de::DeserializeSeed;
    let error = std::cell::RefCell::new(None);
    let mut de = serde_json::Deserializer::from_str(text);
    match (Seed { py, error: &error }).deserialize(&mut de) {
        Ok(node) => Ok(node.into_object(py)?.unbind()),
        Err(e) => Err(error
            .take()
            .unwrap_or_else(|| pyo3::exceptions::PyRuntimeError::new_err(format!("internal: JSON: {e}")))),
    }
}

/// One parsed JSON value: numbers are kept apart until their array is known.
enum Node<'py> {
    Float(f64),
    Null,
    Object(Bound<'py, PyAny>),
}

impl<'py> Node<'py> {
    fn into_object(self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        Ok(match self {
            Node::Float(x) => PyFloat::new(py, x).into_any(),
            Node::Null => py.None().into_bound(py),
            Node::Object(o) => o,
        })
    }
}

#[derive(Clone, Copy)]
struct Seed<'a, 'py> {
    py: Python<'py>,
    error: &'a std::cell::RefCell<Option<PyErr>>,
}

impl<'a, 'py> Seed<'a, 'py> {
    fn fail<E: serde::de::Error>(&self, e: PyErr) -> E {
        *self.error.borrow_mut() = Some(e);
        E::custom("python error")
    }

    fn object<E: serde::de::Error>(&self, r: PyResult<Bound<'py, PyAny>>) -> Result<Node<'py>, E> {
        r.map(Node::Object).map_err(|e| self.fail(e))
    }
}

impl<'de, 'a, 'py> serde::de::DeserializeSeed<'de> for Seed<'a, 'py> {
    type Value = Node<'py>;
    fn deserialize<D: serde::Deserializer<'de>>(self, d: D) -> Result<Self::Value, D::Error> {
        d.deserialize_any(self)
    }
}

impl<'de, 'a, 'py> serde::de::Visitor<'de> for Seed<'a, 'py> {
    type Value = Node<'py>;

    fn expecting(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("a JSON value")
    }
    fn visit_bool<E: serde::de::Error>(self, v: bool) -> Result<Self::Value, E> {
        Ok(Node::Object(PyBool::new(self.py, v).to_owned().into_any()))
    }
    fn visit_i64<E: serde::de::Error>(self, v: i64) -> Result<Self::Value, E> {
        self.object(v.into_pyobject(self.py).map(Bound::into_any).map_err(Into::into))
    }
    fn visit_u64<E: serde::de::Error>(self, v: u64) -> Result<Self::Value, E> {
        self.object(v.into_pyobject(self.py).map(Bound::into_any).map_err(Into::into))
    }
    fn visit_f64<E: serde::de::Error>(self, v: f64) -> Result<Self::Value, E> {
        Ok(Node::Float(v))
    }
    fn visit_str<E: serde::de::Error>(self, v: &str) -> Result<Self::Value, E> {
        Ok(Node::Object(PyString::new(self.py, v).into_any()))
    }
    fn visit_unit<E: serde::de::Error>(self) -> Result<Self::Value, E> {
        Ok(Node::Null)
    }
    fn visit_none<E: serde::de::Error>(self) -> Result<Self::Value, E> {
        Ok(Node::Null)
    }
    fn visit_seq<A: serde::de::SeqAccess<'de>>(self, mut seq: A) -> Result<Self::Value, A::Error> {
        let mut items = Vec::new();
        while let Some(node) = seq.next_element_seed(self)? {
            items.push(node);
        }
        let numeric = items.iter().any(|n| matches!(n, Node::Float(_)))
            && items.iter().all(|n| matches!(n, Node::Float(_) | Node::Null));
        if numeric {
            let values: Vec<f64> = items
                .iter()
                .map(|n| match n {
                    Node::Float(x) => *x,
                    _ => f64::NAN,
                })
                .collect();
            return Ok(Node::Object(PyArray1::from_vec(self.py, values).into_any()));
        }
        let objects = items
            .into_iter()
            .map(|n| n.into_object(self.py))
            .collect::<PyResult<Vec<_>>>()
            .map_err(|e| self.fail::<A::Error>(e))?;
        self.object(PyList::new(self.py, objects).map(Bound::into_any))
    }
    fn visit_map<A: serde::de::MapAccess<'de>>(self, mut map: A) -> Result<Self::Value, A::Error> {
        let dict = PyDict::new(self.py);
        while let Some(key) = map.next_key::<String>()? {
            let value = map
                .next_value_seed(self)?
                .into_object(self.py)
                .map_err(|e| self.fail::<A::Error>(e))?;
            dict.set_item(key, value).map_err(|e| self.fail::<A::Error>(e))?;
        }
        Ok(Node::Object(dict.into_any()))
    }
}

/// The native module; the package `wingrock` (python/wingrock/__init__.py) re-exports it with
/// the exception classes and `columns`.
#[pymodule]
fn _wingrock(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(predict, m)?)?;
    m.add_function(wrap_pyfunction!(_predict_timed, m)?)?;
    m.add_function(wrap_pyfunction!(simulate, m)?)?;
    m.add_function(wrap_pyfunction!(derivatives, m)?)?;
    m.add_function(wrap_pyfunction!(aero, m)?)?;
    m.add_function(wrap_pyfunction!(sweep, m)?)?;
    m.add_function(wrap_pyfunction!(unsteady, m)?)?;
    m.add_function(wrap_pyfunction!(identify, m)?)?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    Ok(())
}
