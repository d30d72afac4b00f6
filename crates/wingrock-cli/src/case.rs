//! Reading a case file: the CLI's only part of the case contract. The schema, the checks and
//! the unit conversion are `wingrock_case`'s; this module reads the bytes, caps their size and
//! puts the file name in front of the one-line error.

use std::path::Path;

pub use crate::text_file::read_case_text;

/// The file stem, the default case name.
pub fn stem(path: &Path) -> String {
    path.file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_default()
}

/// Read and parse a case with `parse`, prefixing any error with the file name; the notes on
/// unused sections go to stderr.
pub fn load<T>(
    path: &Path,
    parse: impl FnOnce(&str, &str) -> Result<T, wingrock_case::CaseError>,
    notes: impl Fn(&T) -> &[String],
) -> Result<T, String> {
    let text = read_case_text(path)?;
    let case = with_case_dir(path, || parse(&text, &stem(path))).map_err(|e| format!("{}: {e}", path.display()))?;
    for n in notes(&case) {
        eprintln!("{n}");
    }
    Ok(case)
}

/// Run `f` (a case parse) with `geometry.avl` read relative to `case`'s directory.
pub fn with_case_dir<T>(case: &Path, f: impl FnOnce() -> T) -> T {
    let dir = case.parent().map(Path::to_path_buf).unwrap_or_default();
    wingrock_case::with_avl_loader(
        std::rc::Rc::new(move |file: &str| crate::avl_case::case_geometry(&dir, file)),
        f,
    )
}
