//! Standard output that never panics: `outln!`/`out!` write through [`write`], which ends the
//! process quietly with status 141 (128 + SIGPIPE, what a shell reports for a killed writer)
//! when the reader has gone (`ftarm measure --json | head -1`) and returns an error naming
//! stdout for any other failure (a full device: `> /dev/full`), as careful Unix tools do.

use std::io::Write;

use ftarm::error::{Error, Result};

/// The exit status of a process whose stdout reader has gone.
pub const BROKEN_PIPE_STATUS: i32 = 141;

/// Writes `args` to stdout and flushes it (so a full device is seen here, not at exit).
pub fn write(args: std::fmt::Arguments<'_>) -> Result<()> {
    let mut stdout = std::io::stdout().lock();
    match stdout.write_fmt(args).and_then(|()| stdout.flush()) {
        Ok(()) => Ok(()),
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => {
            std::process::exit(BROKEN_PIPE_STATUS)
        }
        Err(e) => Err(Error::invalid("stdout", format!("cannot write: {e}"))),
    }
}

/// `println!` that returns the write's error from the enclosing function.
macro_rules! outln {
    () => {
        $crate::out::write(format_args!("\n"))?
    };
    ($($arg:tt)*) => {
        $crate::out::write(format_args!("{}\n", format_args!($($arg)*)))?
    };
}

/// `print!` that returns the write's error from the enclosing function.
macro_rules! out {
    ($($arg:tt)*) => {
        $crate::out::write(format_args!($($arg)*))?
    };
}

pub(crate) use {out, outln};
