//! A 3-D grid of the orientation shares (the volume form of Figs. 5, 6 and 8)
//! as a [`Study`](super::Study): a [`GridStudy`] of its poses.

use std::ops::Range;

use super::grid::{GridConfig, GridStudy};
use crate::analysis::volume::{
    VolumeConfig, VolumeResult, volume_outcomes, volume_result, volume_units,
};
use crate::analysis::workspace::PoseOutcome;
use crate::analysis::{AnalysisError, Control};
use crate::model::robot::Robot;

/// A volume run.
pub type VolumeStudy = GridStudy<VolumeConfig>;

impl GridConfig for VolumeConfig {
    const NAME: &'static str = "volume";
    type Output = VolumeResult;

    fn units(&self, robot: &Robot, design: &[f64]) -> Result<usize, AnalysisError> {
        volume_units(robot, design, self)
    }

    fn outcomes(
        &self,
        robot: &Robot,
        design: &[f64],
        range: Range<usize>,
        control: Control<'_>,
    ) -> Result<Vec<PoseOutcome>, AnalysisError> {
        volume_outcomes(robot, design, self, range, control)
    }

    fn result(
        &self,
        robot: &Robot,
        design: &[f64],
        outcomes: &[Option<PoseOutcome>],
    ) -> Result<VolumeResult, AnalysisError> {
        volume_result(robot, design, self, outcomes)
    }
}
