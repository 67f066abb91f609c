//! Long work's control: progress reports and the cancel flag ([`Control`]), why a run returned
//! nothing ([`AnalysisError`]), the parallel map of independent units in index order
//! (`par_map`) and each unit's own random generator ([`rng_for`]), so that a run is
//! deterministic for a seed whatever the number of threads.

use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};

use rand::SeedableRng;
use rand::rngs::SmallRng;

/// Progress reporting and cancellation for a long analysis.
#[derive(Clone, Copy)]
pub struct Control<'a> {
    /// Called with (done, total) work units, from any worker thread.
    pub progress: &'a (dyn Fn(usize, usize) + Sync),
    /// When set, the analysis stops as soon as it can and reports that it was cancelled.
    pub cancel: &'a AtomicBool,
}

static NEVER: AtomicBool = AtomicBool::new(false);

fn no_progress(_: usize, _: usize) {}

impl Control<'static> {
    /// No progress reports, never cancelled.
    pub fn silent() -> Self {
        Self {
            progress: &no_progress,
            cancel: &NEVER,
        }
    }
}

impl std::fmt::Debug for Control<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Control")
            .field("cancelled", &self.cancelled())
            .finish_non_exhaustive()
    }
}

impl Control<'_> {
    /// Whether cancellation was requested.
    pub fn cancelled(&self) -> bool {
        self.cancel.load(Ordering::Relaxed)
    }
}

/// Why an analysis returned no result: cancelled, or an invalid input.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum AnalysisError {
    /// The cancel flag was raised.
    Cancelled,
    /// An input was invalid (for example a design-search length).
    Invalid(crate::error::Error),
}

impl std::fmt::Display for AnalysisError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::Cancelled => f.write_str("the analysis was cancelled"),
            Self::Invalid(e) => write!(f, "{e}"),
        }
    }
}

impl std::error::Error for AnalysisError {}

impl From<crate::error::Error> for AnalysisError {
    fn from(e: crate::error::Error) -> Self {
        Self::Invalid(e)
    }
}

/// SplitMix64: decorrelates (seed, index) pairs.
fn splitmix64(mut x: u64) -> u64 {
    x = x.wrapping_add(0x9E37_79B9_7F4A_7C15);
    x = (x ^ (x >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    x = (x ^ (x >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    x ^ (x >> 31)
}

/// The random generator of sample `index` of a run seeded with `seed` (and a `stream` that
/// separates independent uses of one seed).
pub fn rng_for(seed: u64, stream: u64, index: u64) -> SmallRng {
    SmallRng::seed_from_u64(splitmix64(
        splitmix64(seed ^ splitmix64(stream)).wrapping_add(index),
    ))
}

/// `f(0) … f(count−1)` in parallel (rayon, native) or sequentially (wasm), in index order,
/// reporting progress; `Err(AnalysisError::Cancelled)` if the cancel flag was raised.
pub(crate) fn par_map<T: Send>(
    count: usize,
    control: Control<'_>,
    f: impl Fn(usize) -> T + Sync + Send,
) -> Result<Vec<T>, AnalysisError> {
    let done = AtomicUsize::new(0);
    let one = |i: usize| {
        if control.cancelled() {
            return None;
        }
        let r = f(i);
        let d = done.fetch_add(1, Ordering::Relaxed) + 1;
        (control.progress)(d, count);
        Some(r)
    };
    #[cfg(not(target_arch = "wasm32"))]
    let out: Option<Vec<T>> = {
        use rayon::prelude::*;
        (0..count).into_par_iter().map(one).collect()
    };
    #[cfg(target_arch = "wasm32")]
    let out: Option<Vec<T>> = (0..count).map(one).collect();
    out.ok_or(AnalysisError::Cancelled)
}
