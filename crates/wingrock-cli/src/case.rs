//! Reading a case file: the CLI's only part of the case contract. The schema, the checks and
//! the unit conversion are `wingrock_case`'s; this module reads the bytes, caps their size and
//! puts the file name in front of the one-line error.

use std::path::Path;

/// Largest case file read, bytes: 1 MiB, 200 times the largest fixture (5 kB) and more than any
/// hand-written case; a bound on the memory a wrong path (`/dev/urandom`, a binary) can take.
pub const MAX_CASE_FILE_BYTES: u64 = 1 << 20;

/// Read a case file as UTF-8 text, at most [`MAX_CASE_FILE_BYTES`] (read only that far: a
/// device that never ends fails at once).
pub fn read_case_text(path: &Path) -> Result<String, String> {
    use std::io::Read;
    let cannot = |e: &dyn std::fmt::Display| format!("cannot read case file {}: {e}", path.display());
    let file = std::fs::File::open(path).map_err(|e| cannot(&e))?;
    let mut bytes = Vec::new();
    file.take(MAX_CASE_FILE_BYTES + 1)
        .read_to_end(&mut bytes)
        .map_err(|e| cannot(&e))?;
    if bytes.len() as u64 > MAX_CASE_FILE_BYTES {
        return Err(format!(
            "cannot read case file {}: larger than {} MiB: expected a TOML case file",
            path.display(),
            MAX_CASE_FILE_BYTES >> 20
        ));
    }
    String::from_utf8(bytes).map_err(|e| {
        format!(
            "cannot read case file {}: not UTF-8 text (invalid byte at offset {}): expected a TOML case file",
            path.display(),
            e.utf8_error().valid_up_to()
        )
    })
}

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
    let case = parse(&text, &stem(path)).map_err(|e| format!("{}: {e}", path.display()))?;
    for n in notes(&case) {
        eprintln!("{n}");
    }
    Ok(case)
}
