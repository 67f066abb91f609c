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

/// Refuses `--threads 0`.
pub fn check_threads(threads: Option<usize>) -> Result<()> {
    if threads == Some(0) {
        return Err(Error::invalid("--threads", "must be at least 1"));
    }
    Ok(())
}

/// Writes `text` to `path`, the value of option `option` (`--csv` …); a failure names both.
pub fn write_file(option: &str, path: &str, text: &str) -> Result<()> {
    std::fs::write(path, text)
        .map_err(|e| Error::invalid(option, format!("cannot write '{path}': {e}")))
}
