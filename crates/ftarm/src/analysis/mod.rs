//! The paper's analyses (§III–IV of Ben-Gharbia, Maciejewski and Roberts, ICRA 2015), the
//! studies only:
//!
//! - [`compare`]: arms side by side — K's distribution, worst joints, structural zeros
//!   ([`compare::CompareJob`]: the same as a resumable job);
//! - [`optimize`]: multi-start maximisation of K (eq. 3) and of ρK + I (eq. 8) over θ;
//! - [`design_search`]: §III — the σave table (eq. 6) over a and d7, and the best K per d7;
//! - [`workspace`]: §IV.A and Table IV — Monte Carlo reachable and fault-tolerant volumes;
//!   [`slice`](mod@slice) and [`volume`]: the orientation shares on a plane grid and a 3-D
//!   grid (Figs. 5, 6, 8); [`workspace_cloud`] puts any workspace result (samples, slice,
//!   3-D grid) in one 3-D form (the study layer's result files store one with its robot);
//! - [`trajectory`]: §IV.B–C — max K along lines through the design point (Figs. 4 and 7);
//! - [`survival`]: would a task have survived one locked-joint failure — the survival map of
//!   failure time × joint, the probability of completing the task, and plans that raise it;
//! - [`self_motion_manifold`]: the whole self-motion manifold through one configuration
//!   ([`self_motion_manifold::ManifoldJob`]: as a resumable job).
//!
//! They are built of the solvers' blocks ([`crate::solvers`]: sampling, IK, the ascent of K
//! and loop tracing) and run as resumable jobs ([`crate::job`]). Every analysis takes a seed,
//! sample counts and a [`Control`] (progress callback and cancel flag). Sample i draws its
//! random numbers from its own generator seeded by (seed, i) ([`crate::job::rng_for`]) and
//! results are reduced in index order, so a run is deterministic for a given seed whatever
//! the number of threads. Each config's `check` names the offending field and the analyses
//! and their jobs call it first, so the CLI and the app refuse the same inputs.

pub mod compare;
pub mod design_search;
pub mod ftw;
pub mod ftw_optimize;
pub mod optimize;
pub mod self_motion_manifold;
pub mod slice;
pub mod survival;
pub mod trajectory;
pub mod volume;
pub mod workspace;
pub mod workspace_cloud;

/// What a caller of a study needs beside its config: the control and the error of a run, and
/// the arm it runs on.
pub use crate::job::{AnalysisError, Control};
pub(crate) use crate::job::{par_map, rng_for};
pub use crate::solvers::Arm;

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
