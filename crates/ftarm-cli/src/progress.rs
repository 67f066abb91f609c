//! Shared plumbing of the analysis commands: the rayon pool of `--threads`, the progress bar
//! on stderr and CSV output.

use std::sync::atomic::AtomicBool;

use indicatif::{ProgressBar, ProgressStyle};

use ftarm::analysis::{AnalysisError, Control};
use ftarm::error::{Error, Result};

/// Runs `f` with a progress bar labelled `label` on a rayon pool of `threads` threads
/// (all cores when `None`).
pub fn with_progress<T: Send>(
    label: &str,
    threads: Option<usize>,
    f: impl FnOnce(Control<'_>) -> std::result::Result<T, AnalysisError> + Send,
) -> Result<T> {
    check_threads(threads)?;
    let mut builder = rayon::ThreadPoolBuilder::new();
    if let Some(t) = threads {
        builder = builder.num_threads(t);
    }
    let pool = builder
        .build()
        .map_err(|e| Error::invalid("--threads", format!("cannot start the thread pool: {e}")))?;
    let bar = ProgressBar::new(1);
    bar.set_style(
        ProgressStyle::with_template(
            "{msg} [{elapsed_precise}] {wide_bar} {pos}/{len} (eta {eta})",
        )
        .unwrap_or_else(|_| ProgressStyle::default_bar()),
    );
    bar.set_message(label.to_owned());
    let cancel = AtomicBool::new(false);
    let progress = |done: usize, total: usize| {
        bar.set_length(total as u64);
        bar.set_position(done as u64);
    };
    let out = pool.install(|| {
        f(Control {
            progress: &progress,
            cancel: &cancel,
        })
    });
    bar.finish_and_clear();
    out.map_err(|e| match e {
        AnalysisError::Invalid(e) => e,
        AnalysisError::Cancelled => Error::invalid(label, "cancelled"),
    })
}

/// Refuses `--threads` of 0 or above [`ftarm::analysis::MAX_THREADS`].
pub fn check_threads(threads: Option<usize>) -> Result<()> {
    threads.map_or(Ok(()), |t| {
        ftarm::analysis::check_threads(t).map_err(crate::args::flag_named)
    })
}

/// Writes `text` to `path`, the value of option `option` (`--csv` …), atomically and only
/// over a regular file (`ftarm::file::write_atomic`); a failure names both.
pub fn write_file(option: &str, path: &str, text: &str) -> Result<()> {
    ftarm::file::write_atomic(option, path, text.as_bytes())
}
