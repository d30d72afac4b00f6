//! Reading a text input file with a size cap and a UTF-8 check: case files, and the AVL files
//! they name. A leaf of the CLI's modules (`case` and `avl_case` both read through it).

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
