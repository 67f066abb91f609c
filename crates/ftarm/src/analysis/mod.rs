//! The paper's analyses (§III–IV of Ben-Gharbia, Maciejewski and Roberts, ICRA 2015):
//!
//! - [`compare`]: arms side by side — K's distribution, worst joints, structural zeros
//!   ([`compare_job`]: the same as a resumable job);
//! - [`optimize`]: multi-start maximisation of K (eq. 3) and of ρK + I (eq. 8) over θ;
//! - [`design_search`]: §III — the σave table (eq. 6) over a and d7, and the best K per d7;
//! - [`workspace`]: §IV.A and Table IV — Monte Carlo reachable and fault-tolerant volumes;
//!   [`slice`](mod@slice) and [`volume`]: the orientation shares on a plane grid and a 3-D
//!   grid (Figs. 5, 6, 8); [`workspace_cloud`] puts any workspace result (samples, slice,
//!   3-D grid) in one 3-D form, and [`crate::study::result_file`] stores a result with its robot for the
//!   app to load;
//! - [`trajectory`]: §IV.B–C — max K along lines through the design point (Figs. 4 and 7).
//!
//! The building blocks are [`sampling`] (uniform joint configurations, uniform positions in a
//! ball, Haar-uniform rotations), [`ik`] (damped Newton to a 6D pose or a 3D position) and
//! [`manifold`] (ascent of K on a self-motion manifold, with a max-min bundle at the kinks
//! where the worst failure switches, and tracing of the one-dimensional self-motion loops of
//! a 7-joint arm).
//!
//! Every analysis takes a seed, sample counts and a [`Control`] (progress callback and cancel
//! flag). Sample i draws its random numbers from its own generator seeded by (seed, i)
//! ([`rng_for`]) and results are reduced in index order, so a run is deterministic for a given
//! seed whatever the number of threads. Each config's `check` names the offending field and
//! the analyses and their jobs call it first, so the CLI and the app refuse the same inputs.

pub mod compare;
pub mod compare_job;
pub mod design_search;
pub mod ftw;
pub mod ftw_optimize;
pub mod ik;
pub mod job;
pub mod manifold;
pub mod manifold_job;
pub mod optimize;
pub(crate) mod pose_grid;
pub mod sampling;
pub mod self_motion_manifold;
pub mod slice;
pub mod trajectory;
pub mod volume;
pub mod workspace;
pub mod workspace_cloud;

use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};

use rand::SeedableRng;
use rand::rngs::SmallRng;

use crate::kernel::FaultKernel;
use crate::model::robot::Robot;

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

/// The most worker threads a study may ask for (`threads`; every front end checks it with
/// [`check_threads`]).
pub const MAX_THREADS: usize = 1024;

/// The most orientation samples per position (workspace, slice, volume).
pub const MAX_ORIENTATIONS: usize = 1024;

/// The most IK starts per pose (workspace, slice, volume, trajectory, compare).
pub const MAX_IK_STARTS: usize = 1024;

/// The most sampled positions of a workspace study.
pub const MAX_POSITIONS: usize = 10_000_000;

/// The most ascents per position (workspace `position_starts`, `confirmations`) and starts of
/// a multi-start search (optimize `starts`).
pub const MAX_STARTS: usize = 65_536;

/// Refuses a thread count of 0 or above [`MAX_THREADS`], naming `threads`.
pub fn check_threads(threads: usize) -> Result<(), crate::error::Error> {
    in_range("threads", threads, 1, MAX_THREADS)
}

/// Refuses a count `value` of field `what` outside `min..=max` ("must be between 1 and 1024,
/// got 4294967296"), for the configs' `check`.
pub(crate) fn in_range(
    what: &str,
    value: usize,
    min: usize,
    max: usize,
) -> Result<(), crate::error::Error> {
    if !(min..=max).contains(&value) {
        return Err(crate::error::Error::invalid(
            what,
            format!("must be between {min} and {max}, got {value}"),
        ));
    }
    Ok(())
}

/// Refuses a count `value` of field `what` below `min` ("must be at least 1, got 0"), for the
/// configs' `check`.
pub(crate) fn at_least(what: &str, value: usize, min: usize) -> Result<(), crate::error::Error> {
    if value < min {
        return Err(crate::error::Error::invalid(
            what,
            format!("must be at least {min}, got {value}"),
        ));
    }
    Ok(())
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

/// A robot with its fast kernel ([`crate::kernel`]).
#[derive(Debug, Clone)]
pub struct Arm {
    /// The robot.
    pub robot: Robot,
    /// Its fast K kernel.
    pub kernel: FaultKernel,
}

impl Arm {
    /// Prepares `robot`.
    pub fn new(robot: Robot) -> Self {
        let kernel = FaultKernel::new(&robot);
        Self { robot, kernel }
    }

    /// Number of joints.
    pub fn dof(&self) -> usize {
        self.robot.dof()
    }

    /// K at `theta` (fast kernel).
    pub fn k(&self, theta: &[f64]) -> f64 {
        self.kernel.k(theta)
    }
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

/// Mean and standard error of the mean of `xs` (0 for fewer than two values).
pub(crate) fn mean_se(xs: &[f64]) -> (f64, f64) {
    let n = xs.len();
    if n == 0 {
        return (0.0, 0.0);
    }
    let mean = xs.iter().sum::<f64>() / n as f64;
    if n < 2 {
        return (mean, 0.0);
    }
    let var = xs.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1) as f64;
    (mean, (var / n as f64).sqrt())
}

/// Numbers joined for one CSV cell (`;`-separated, so the cell stays one CSV field), 4
/// decimals.
pub fn cell_list(xs: &[f64]) -> String {
    xs.iter()
        .map(|x| format!("{x:.4}"))
        .collect::<Vec<_>>()
        .join(";")
}
