//! A workspace slice (the orientation shares on a plane grid, Figs. 5, 6 and 8)
//! as a [`Study`](super::Study): a [`GridStudy`] of its poses.

use std::ops::Range;

use super::grid::{GridConfig, GridStudy};
use crate::analysis::slice::{SliceConfig, SliceResult, slice_outcomes, slice_result, slice_units};
use crate::analysis::workspace::PoseOutcome;
use crate::analysis::{AnalysisError, Control};
use crate::model::robot::Robot;

/// A slice run.
pub type SliceStudy = GridStudy<SliceConfig>;

impl GridConfig for SliceConfig {
    const NAME: &'static str = "slice";
    type Output = SliceResult;

    fn units(&self, robot: &Robot, design: &[f64]) -> Result<usize, AnalysisError> {
        slice_units(robot, design, self)
    }

    fn outcomes(
        &self,
        robot: &Robot,
        design: &[f64],
        range: Range<usize>,
        control: Control<'_>,
    ) -> Result<Vec<PoseOutcome>, AnalysisError> {
        slice_outcomes(robot, design, self, range, control)
    }

    fn result(
        &self,
        robot: &Robot,
        design: &[f64],
        outcomes: &[Option<PoseOutcome>],
    ) -> Result<SliceResult, AnalysisError> {
        slice_result(robot, design, self, outcomes)
    }
}
