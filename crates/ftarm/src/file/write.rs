//! Atomic writes: the bytes go to a temporary file in the target's folder, are flushed to disk
//! and renamed over the target, so a killed run, a full disk or a failed write leaves what was
//! at the path as it was. Only a regular file (or nothing) is replaced; a symlink is followed
//! (the file it points to is replaced, the link stays); a device, FIFO or folder is refused.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};

use super::kind_of;
use crate::error::{Error, Result};

/// Writes `bytes` to `path` atomically; `what` (a field or an option: "csv", "partial", …)
/// and the path name the output in errors.
pub fn write_atomic(what: &str, path: &str, bytes: &[u8]) -> Result<()> {
    let fail = |why: String| Error::invalid(what, format!("cannot write '{path}': {why}"));
    let target = target_of(path).map_err(fail)?;
    let dir = match target.parent() {
        Some(d) if !d.as_os_str().is_empty() => d.to_path_buf(),
        _ => PathBuf::from("."),
    };
    let name = target
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .ok_or_else(|| fail("the path names no file".into()))?;
    static COUNTER: AtomicU64 = AtomicU64::new(0);
    let tmp = dir.join(format!(
        ".{name}.ftarm-{}-{}.tmp",
        std::process::id(),
        COUNTER.fetch_add(1, Ordering::Relaxed)
    ));
    let written = (|| -> std::io::Result<()> {
        let mut file = std::fs::OpenOptions::new()
            .write(true)
            .create_new(true)
            .open(&tmp)?;
        file.write_all(bytes)?;
        file.sync_all()?;
        if let Ok(old) = std::fs::metadata(&target) {
            std::fs::set_permissions(&tmp, old.permissions())?;
        }
        std::fs::rename(&tmp, &target)
    })();
    if let Err(e) = written {
        let _ = std::fs::remove_file(&tmp);
        return Err(fail(e.to_string()));
    }
    Ok(())
}

/// The file a write to `path` replaces: `path` itself, or where its symlinks lead; refused
/// when that is not a regular file or the link leads nowhere.
fn target_of(path: &str) -> std::result::Result<PathBuf, String> {
    if path.is_empty() {
        return Err("the path is empty".into());
    }
    let p = Path::new(path);
    match std::fs::symlink_metadata(p) {
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => Ok(p.to_path_buf()),
        Err(e) => Err(e.to_string()),
        Ok(meta) => {
            let target = if meta.file_type().is_symlink() {
                std::fs::canonicalize(p)
                    .map_err(|e| format!("a symlink to a file that cannot be reached ({e})"))?
            } else {
                p.to_path_buf()
            };
            let meta = std::fs::metadata(&target).map_err(|e| e.to_string())?;
            if meta.is_file() {
                Ok(target)
            } else {
                Err(format!(
                    "it is {}; ftarm writes only regular files",
                    kind_of(&meta)
                ))
            }
        }
    }
}

/// Whether `a` and `b` name the same existing file (through links and `..` alike).
pub fn same_file(a: &str, b: &str) -> bool {
    let (Ok(ma), Ok(mb)) = (std::fs::metadata(a), std::fs::metadata(b)) else {
        return false;
    };
    #[cfg(unix)]
    {
        use std::os::unix::fs::MetadataExt;
        ma.dev() == mb.dev() && ma.ino() == mb.ino()
    }
    #[cfg(not(unix))]
    {
        let _ = (ma, mb);
        std::fs::canonicalize(a).ok() == std::fs::canonicalize(b).ok()
    }
}

/// Refuses an output (`(what, path)`) that is one of the `inputs` or another output.
pub fn refuse_overwriting_inputs(outputs: &[(&str, &str)], inputs: &[&str]) -> Result<()> {
    for (i, (what, path)) in outputs.iter().enumerate() {
        if let Some(input) = inputs.iter().find(|input| same_file(path, input)) {
            return Err(Error::invalid(
                *what,
                format!("'{path}' is the input '{input}'; write the output to another file"),
            ));
        }
        let twice = outputs[..i]
            .iter()
            .find(|(_, other)| other == path || same_file(path, other));
        if let Some((other, _)) = twice {
            return Err(Error::invalid(
                *what,
                format!("'{path}' is also the output of {other}"),
            ));
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    #[cfg(unix)]
    use std::os::unix::fs::FileTypeExt;

    fn dir(name: &str) -> PathBuf {
        let d = std::env::temp_dir().join(format!("ftarm-write-{}-{name}", std::process::id()));
        let _ = std::fs::remove_dir_all(&d);
        std::fs::create_dir_all(&d).expect("temp dir");
        d
    }

    fn s(p: &Path) -> String {
        p.to_string_lossy().into_owned()
    }

    #[test]
    fn replaces_a_regular_file_and_leaves_no_temporary() {
        let d = dir("regular");
        let p = d.join("out.csv");
        write_atomic("csv", &s(&p), b"one").expect("new");
        write_atomic("csv", &s(&p), b"two").expect("replace");
        assert_eq!(std::fs::read(&p).expect("read"), b"two");
        assert_eq!(std::fs::read_dir(&d).expect("ls").count(), 1);
    }

    #[test]
    fn a_folder_is_refused_and_a_missing_folder_named() {
        let d = dir("folder");
        let e = write_atomic("csv", &s(&d), b"x").expect_err("a folder");
        assert!(
            e.to_string()
                .contains("it is a folder; ftarm writes only regular files"),
            "{e}"
        );
        let e = write_atomic("csv", &s(&d.join("no/such.csv")), b"x").expect_err("no folder");
        assert!(e.to_string().starts_with("csv: cannot write '"), "{e}");
    }

    #[cfg(unix)]
    #[test]
    fn a_symlink_is_followed_and_kept() {
        let d = dir("link");
        let target = d.join("target.json");
        std::fs::write(&target, b"old").expect("target");
        let link = d.join("link.json");
        std::os::unix::fs::symlink(&target, &link).expect("link");
        write_atomic("partial", &s(&link), b"new").expect("through the link");
        assert!(
            std::fs::symlink_metadata(&link)
                .expect("meta")
                .file_type()
                .is_symlink()
        );
        assert_eq!(std::fs::read(&target).expect("read"), b"new");
        let dangling = d.join("dangling.json");
        std::os::unix::fs::symlink(d.join("nowhere/x"), &dangling).expect("link");
        let e = write_atomic("partial", &s(&dangling), b"x").expect_err("dangling");
        assert!(
            e.to_string()
                .contains("a symlink to a file that cannot be reached"),
            "{e}"
        );
        let fifo = d.join("fifo");
        let made = std::process::Command::new("mkfifo").arg(&fifo).status();
        assert!(made.is_ok_and(|s| s.success()), "mkfifo");
        let to_fifo = d.join("to-fifo");
        std::os::unix::fs::symlink(&fifo, &to_fifo).expect("link");
        let e = write_atomic("partial", &s(&to_fifo), b"x").expect_err("a FIFO");
        assert!(e.to_string().contains("it is a FIFO"), "{e}");
        assert!(
            std::fs::symlink_metadata(&fifo)
                .expect("meta")
                .file_type()
                .is_fifo()
        );
    }

    #[test]
    fn an_input_as_output_is_refused() {
        let d = dir("same");
        let a = d.join("a.json");
        std::fs::write(&a, b"{}").expect("a");
        let other = d.join("sub/../a.json");
        std::fs::create_dir_all(d.join("sub")).expect("sub");
        let e =
            refuse_overwriting_inputs(&[("result", &s(&other))], &[&s(&a)]).expect_err("the input");
        assert!(e.to_string().contains("is the input"), "{e}");
        let e = refuse_overwriting_inputs(&[("csv", "x.csv"), ("plot", "x.csv")], &[])
            .expect_err("twice");
        assert!(e.to_string().contains("is also the output of csv"), "{e}");
        refuse_overwriting_inputs(&[("csv", &s(&d.join("new.csv")))], &[&s(&a)]).expect("fine");
    }
}
