//! Reading a user's input file (robot JSON or URDF, a Jacobian matrix) with a size limit,
//! checked before the file is read.

use crate::error::{Error, Result};

/// The text of `path` if it has at most `limit` bytes; `kind` ("robot", "URDF", "matrix") names
/// the file in the size error.
pub fn read_limited(path: &str, kind: &str, limit: usize) -> Result<String> {
    let io = |e: std::io::Error| Error::Io {
        path: path.to_owned(),
        why: e.to_string(),
    };
    let len = std::fs::metadata(path).map_err(io)?.len();
    if len > limit as u64 {
        return Err(Error::invalid(
            path,
            format!(
                "file is {len} bytes; {kind} files are limited to {} MiB",
                limit >> 20
            ),
        ));
    }
    std::fs::read_to_string(path).map_err(io)
}
