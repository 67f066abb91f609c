//! Files a user points ftarm at, read and written safely (on wasm32, where there is no file
//! system, every operation is an error): every read is bounded
//! ([`read`]: a regular file only, at most its limit read), every write replaces a regular file
//! atomically ([`mod@write`]: a temporary file in the target's folder, renamed over it) and an
//! output that is one of the inputs is refused ([`write::refuse_overwriting_inputs`]).
//!
//! Symlinks are followed, as a shell's `>` and `<` follow them: a read reads the file a link
//! points to, a write replaces that file and leaves the link in place (a link to nothing is
//! refused). A device, FIFO, socket or folder is refused by name, before it is opened.

pub mod read;
pub mod write;

pub use read::{read_limited, read_limited_bytes};
pub use write::{refuse_overwriting_inputs, same_file, write_atomic};

/// What is at a path that is not a regular file, in words ("a folder", "a FIFO", …).
fn kind_of(meta: &std::fs::Metadata) -> &'static str {
    let t = meta.file_type();
    if t.is_dir() {
        return "a folder";
    }
    #[cfg(unix)]
    {
        use std::os::unix::fs::FileTypeExt;
        if t.is_fifo() {
            return "a FIFO";
        }
        if t.is_char_device() {
            return "a character device";
        }
        if t.is_block_device() {
            return "a block device";
        }
        if t.is_socket() {
            return "a socket";
        }
    }
    "not a regular file"
}
