//! What a slice ([`crate::analysis::slice`]) and a 3-D grid ([`crate::analysis::volume`]) share: a job whose units
//! are independent poses (a cell and one of its M orientations, each seeded by its own
//! indices), so that the whole run can be evaluated in parallel, a shard can evaluate any
//! range of the units, and a merge can put recorded outcomes back — all with exactly the
//! stepped job's result.

use std::ops::Range;

use super::Job;
use super::control::{AnalysisError, Control, par_map};
use crate::error::Error;

/// A [`Job`] of independent poses.
pub(crate) trait PoseGridJob: Job + Sync {
    /// The study's result.
    type Output;
    /// The outcome of one pose.
    type Outcome: Copy + Send;

    /// Evaluates unit `k` (whatever else has been evaluated).
    fn evaluate(&self, k: usize) -> Self::Outcome;
    /// Records the outcome of unit `k`.
    fn record(&mut self, k: usize, o: Self::Outcome);
    /// Marks every unit done and gives the result.
    fn into_output(self) -> Self::Output;
}

/// Every unit of `job` evaluated in parallel (`par_map`), recorded in unit order.
pub(crate) fn run_all<J: PoseGridJob>(
    mut job: J,
    control: Control<'_>,
) -> Result<J::Output, AnalysisError> {
    let outcomes = par_map(job.total(), control, |k| job.evaluate(k))?;
    for (k, o) in outcomes.into_iter().enumerate() {
        job.record(k, o);
    }
    Ok(job.into_output())
}

/// The outcomes of the units `range` of `job` (a shard's), in parallel.
pub(crate) fn outcomes_of<J: PoseGridJob>(
    job: &J,
    range: Range<usize>,
    control: Control<'_>,
) -> Result<Vec<J::Outcome>, AnalysisError> {
    if range.end > job.total() {
        return Err(
            Error::invalid("range", format!("beyond the grid's {} poses", job.total())).into(),
        );
    }
    let start = range.start;
    par_map(range.len(), control, |k| job.evaluate(start + k))
}

/// `job` with `outcomes` recorded (one per unit; `None` for a pose not computed, whose cell
/// stays incomplete).
pub(crate) fn from_outcomes<J: PoseGridJob>(
    mut job: J,
    outcomes: &[Option<J::Outcome>],
) -> Result<J::Output, AnalysisError> {
    if outcomes.len() != job.total() {
        return Err(Error::invalid(
            "outcomes",
            format!("{} for a grid of {} poses", outcomes.len(), job.total()),
        )
        .into());
    }
    for (k, o) in outcomes.iter().enumerate() {
        if let Some(o) = o {
            job.record(k, *o);
        }
    }
    Ok(job.into_output())
}
