//! Bounded reads: a regular file only (a device, FIFO or folder is refused before it is
//! opened), and at most `limit + 1` bytes read whatever size the file reports, so `/dev/zero`
//! behind a symlink or a file that grows while it is read cannot exhaust memory.

use std::io::Read;

use super::kind_of;
use crate::error::{Error, Result};

/// The bytes of the regular file at `path` if it has at most `limit` bytes; `kind` ("robot",
/// "URDF", "partial", …) names the file in the size error.
pub fn read_limited_bytes(path: &str, kind: &str, limit: usize) -> Result<Vec<u8>> {
    let limit = limit as u64;
    let io = |e: std::io::Error| Error::Io {
        path: path.to_owned(),
        why: e.to_string(),
    };
    let meta = std::fs::metadata(path).map_err(io)?;
    if !meta.is_file() {
        return Err(Error::invalid(
            path,
            format!(
                "is {}; a {kind} file must be a regular file",
                kind_of(&meta)
            ),
        ));
    }
    let too_big = || {
        Error::invalid(
            path,
            format!(
                "is too large: {kind} files are limited to {}",
                show_bytes(limit)
            ),
        )
    };
    if meta.len() > limit {
        return Err(too_big());
    }
    let file = std::fs::File::open(path).map_err(io)?;
    let mut bytes = Vec::with_capacity(usize::try_from(meta.len()).unwrap_or(0));
    file.take(limit.saturating_add(1))
        .read_to_end(&mut bytes)
        .map_err(io)?;
    if bytes.len() as u64 > limit {
        return Err(too_big());
    }
    Ok(bytes)
}

/// The UTF-8 text of the regular file at `path` (a leading byte-order mark dropped) if it has
/// at most `limit` bytes; see [`read_limited_bytes`].
pub fn read_limited(path: &str, kind: &str, limit: usize) -> Result<String> {
    let bytes = read_limited_bytes(path, kind, limit)?;
    let mut text = String::from_utf8(bytes).map_err(|e| {
        Error::invalid(
            path,
            format!(
                "is not UTF-8 text (invalid byte at offset {})",
                e.utf8_error().valid_up_to()
            ),
        )
    })?;
    if text.starts_with('\u{feff}') {
        text.drain(..'\u{feff}'.len_utf8());
    }
    Ok(text)
}

/// `limit` bytes in words: "1 MiB", "8 MiB", "4 GiB", else bytes.
fn show_bytes(limit: u64) -> String {
    match limit {
        l if l >= 1 << 30 && l % (1 << 30) == 0 => format!("{} GiB", l >> 30),
        l if l >= 1 << 20 && l % (1 << 20) == 0 => format!("{} MiB", l >> 20),
        l => format!("{l} bytes"),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn temp(name: &str, bytes: &[u8]) -> String {
        let dir = std::env::temp_dir().join(format!("ftarm-read-{}", std::process::id()));
        std::fs::create_dir_all(&dir).expect("temp dir");
        let p = dir.join(name);
        std::fs::write(&p, bytes).expect("write");
        p.to_string_lossy().into_owned()
    }

    #[test]
    fn a_file_at_the_limit_reads_one_past_it_is_refused() {
        let p = temp("ten", b"0123456789");
        assert_eq!(
            read_limited(&p, "robot", 10).expect("at the limit"),
            "0123456789"
        );
        let e = read_limited(&p, "robot", 9).expect_err("past the limit");
        assert!(
            e.to_string()
                .contains("is too large: robot files are limited to 9 bytes"),
            "{e}"
        );
    }

    #[test]
    fn a_bom_is_dropped_and_invalid_utf8_named() {
        let p = temp("bom", "\u{feff}{}".as_bytes());
        assert_eq!(read_limited(&p, "robot", 100).expect("bom"), "{}");
        let p = temp("latin1", b"ab\xe9c");
        let e = read_limited(&p, "robot", 100).expect_err("not utf-8");
        assert!(
            e.to_string()
                .contains("not UTF-8 text (invalid byte at offset 2)"),
            "{e}"
        );
    }

    #[cfg(unix)]
    #[test]
    fn fifos_and_folders_are_refused_before_reading() {
        let dir = std::env::temp_dir();
        let e = read_limited(&dir.to_string_lossy(), "URDF", 1 << 20).expect_err("a folder");
        assert!(
            e.to_string()
                .contains("is a folder; a URDF file must be a regular file"),
            "{e}"
        );
        // A FIFO (opening it would block forever), directly and through a symlink.
        let fifo = std::path::PathBuf::from(temp("x", b"")).with_file_name("fifo");
        let _ = std::fs::remove_file(&fifo);
        let made = std::process::Command::new("mkfifo").arg(&fifo).status();
        assert!(made.is_ok_and(|s| s.success()), "mkfifo");
        let e = read_limited(&fifo.to_string_lossy(), "robot", 1 << 20).expect_err("a FIFO");
        assert!(e.to_string().contains("is a FIFO"), "{e}");
        let link = fifo.with_file_name("fifo-link");
        let _ = std::fs::remove_file(&link);
        std::os::unix::fs::symlink(&fifo, &link).expect("symlink");
        let e = read_limited(&link.to_string_lossy(), "robot", 1 << 20).expect_err("link");
        assert!(e.to_string().contains("is a FIFO"), "{e}");
    }
}
