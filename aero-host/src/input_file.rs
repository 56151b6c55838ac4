//! Reading input files with a size bound: a path to `/dev/zero`, a FIFO or
//! a multi-gigabyte file must give an error, not exhaust the memory.

use std::io::Read;
use std::path::Path;

/// Largest text input (plan, case, point, geometry TOML, trajectory CSV):
/// the largest real one is a few kB.
pub const MAX_TEXT_INPUT_BYTES: u64 = 16 << 20;
/// Largest binary input (user STL or MSH surface, table).
pub const MAX_BINARY_INPUT_BYTES: u64 = 1 << 30;

/// The bytes of a regular file of at most `limit` bytes.
pub fn read_bounded(path: &Path, limit: u64) -> std::io::Result<Vec<u8>> {
    let invalid = |message: String| std::io::Error::new(std::io::ErrorKind::InvalidInput, message);
    let file = std::fs::File::open(path)?;
    if !file.metadata()?.is_file() {
        return Err(invalid("not a regular file".into()));
    }
    let mut bytes = Vec::new();
    // One byte past the limit tells a file at the limit from a longer one
    // (the length in the metadata can change while it is read).
    file.take(limit + 1).read_to_end(&mut bytes)?;
    if bytes.len() as u64 > limit {
        return Err(invalid(format!("larger than {limit} bytes")));
    }
    Ok(bytes)
}

/// A UTF-8 text file of at most [`MAX_TEXT_INPUT_BYTES`].
pub fn read_text(path: &Path) -> std::io::Result<String> {
    let bytes = read_bounded(path, MAX_TEXT_INPUT_BYTES)?;
    String::from_utf8(bytes).map_err(|_| {
        std::io::Error::new(
            std::io::ErrorKind::InvalidData,
            "stream did not contain valid UTF-8",
        )
    })
}
