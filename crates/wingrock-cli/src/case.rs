//! Reading a case: the CLI's only part of the case contract. The schema, the checks and the
//! unit conversion are `wingrock_case`'s; this module holds the case text with where it came
//! from ([`CaseSource`]: read from a file with its size cap, or given as text by a caller of
//! the library such as the Python package), and puts the source's label in front of the
//! one-line error.

use crate::failure::Failure;
use std::cell::RefCell;
use std::path::{Path, PathBuf};

pub use crate::text_file::read_case_text;

/// The file stem, the default case name.
pub fn stem(path: &Path) -> String {
    path.file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_default()
}

/// One case to run: its TOML text, the name it has when it sets none, the directory that
/// `[geometry] avl` is relative to, the label in front of its error messages, and where its
/// notes on unused sections go.
#[derive(Debug)]
pub struct CaseSource {
    /// The TOML text.
    pub text: String,
    /// The default case name (the file stem).
    pub name: String,
    /// The directory relative paths in the case (`geometry.avl`) are read from.
    pub dir: PathBuf,
    /// What error messages start with: the file name, or e.g. `<string>`.
    pub label: String,
    /// `None`: notes go to stderr as they come (the CLI); otherwise they are kept here.
    notes: Option<RefCell<Vec<String>>>,
}

impl CaseSource {
    /// Read a case file (size-capped, UTF-8); its notes go to stderr.
    pub fn read(path: &Path) -> Result<Self, String> {
        let text = read_case_text(path)?;
        Ok(Self {
            text,
            name: stem(path),
            dir: path.parent().map(Path::to_path_buf).unwrap_or_default(),
            label: path.display().to_string(),
            notes: None,
        })
    }

    /// A case given as text (or read by the caller), relative paths resolved against `dir`;
    /// its notes are kept for [`CaseSource::take_notes`].
    pub fn from_text(text: String, name: String, dir: PathBuf, label: String) -> Self {
        Self {
            text,
            name,
            dir,
            label,
            notes: Some(RefCell::new(Vec::new())),
        }
    }

    /// One note on the case (a section the command does not use).
    pub fn note(&self, note: &str) {
        match &self.notes {
            None => eprintln!("{note}"),
            Some(kept) => kept.borrow_mut().push(note.to_string()),
        }
    }

    /// The notes kept so far (always empty for a source that prints them).
    pub fn take_notes(&self) -> Vec<String> {
        self.notes.as_ref().map(|n| n.take()).unwrap_or_default()
    }

    /// Run `f` (a case parse) with `geometry.avl` read relative to [`CaseSource::dir`].
    pub fn with_dir<T>(&self, f: impl FnOnce() -> T) -> T {
        with_dir(&self.dir, f)
    }
}

/// Parse a case with `parse` (text, default name), prefixing any error with the source's label
/// and keeping the key it names; the notes on unused sections go to the source.
pub fn load<T>(
    source: &CaseSource,
    parse: impl FnOnce(&str, &str) -> Result<T, wingrock_case::CaseError>,
    notes: impl Fn(&T) -> &[String],
) -> Result<T, Failure> {
    let case = source
        .with_dir(|| parse(&source.text, &source.name))
        .map_err(|e| Failure::case(&source.label, &e))?;
    for n in notes(&case) {
        source.note(n);
    }
    Ok(case)
}

/// Read a case file and parse it with `parse` (the commands that take only a file).
pub fn load_file<T>(
    path: &Path,
    parse: impl FnOnce(&str, &str) -> Result<T, wingrock_case::CaseError>,
    notes: impl Fn(&T) -> &[String],
) -> Result<T, Failure> {
    load(&CaseSource::read(path)?, parse, notes)
}

/// Run `f` (a case parse) with `geometry.avl` read relative to `case`'s directory.
pub fn with_case_dir<T>(case: &Path, f: impl FnOnce() -> T) -> T {
    with_dir(&case.parent().map(Path::to_path_buf).unwrap_or_default(), f)
}

fn with_dir<T>(dir: &Path, f: impl FnOnce() -> T) -> T {
    let dir = dir.to_path_buf();
    wingrock_case::with_avl_loader(
        std::rc::Rc::new(move |file: &str| crate::avl_case::case_geometry(&dir, file)),
        f,
    )
}
