//! Reading a user's input file (robot JSON, a Jacobian matrix) with the 1 MiB size limit,
//! checked before the file is read.

use crate::error::{Error, Result};
use crate::model::spec::MAX_FILE_BYTES;

/// The text of `path`; `kind` ("robot", "matrix") names the file in the size error.
pub fn read_limited(path: &str, kind: &str) -> Result<String> {
    let io = |e: std::io::Error| Error::Io {
        path: path.to_owned(),
        why: e.to_string(),
    };
    let len = std::fs::metadata(path).map_err(io)?.len();
    if len > MAX_FILE_BYTES as u64 {
        return Err(Error::invalid(
            path,
            format!("file is {len} bytes; {kind} files are limited to 1 MiB"),
        ));
    }
    std::fs::read_to_string(path).map_err(io)
}
