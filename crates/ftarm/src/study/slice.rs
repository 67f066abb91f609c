//! A workspace slice (the orientation shares on a plane grid, Figs. 5, 6 and 8)
//! as a [`Study`]: one unit per pose (a cell and one of its orientations).

use std::ops::Range;

use super::Study;
use super::partial::StudyId;
use crate::analysis::slice::{SliceConfig, SliceResult, slice_outcomes, slice_result, slice_units};
use crate::analysis::workspace::PoseOutcome;
use crate::analysis::{AnalysisError, Control};
use crate::error::{Error, Result};
use crate::model::robot::Robot;

/// A slice run: `robot` from `design` (rad) under `config`.
#[derive(Debug, Clone)]
pub struct SliceStudy {
    /// The robot.
    pub robot: Robot,
    /// The design configuration, rad.
    pub design: Vec<f64>,
    /// The configuration.
    pub config: SliceConfig,
}

impl Study for SliceStudy {
    const NAME: &'static str = "slice";
    type Config = SliceConfig;
    type Unit = PoseOutcome;
    type Output = SliceResult;

    fn robot(&self) -> Option<&Robot> {
        Some(&self.robot)
    }

    fn design(&self) -> Option<&[f64]> {
        Some(&self.design)
    }

    fn config(&self) -> &SliceConfig {
        &self.config
    }

    fn from_id(id: &StudyId) -> Result<Self> {
        Ok(Self {
            robot: id.robot()?,
            design: id.design()?,
            config: id.config()?,
        })
    }

    fn units(&self) -> Result<usize> {
        slice_units(&self.robot, &self.design, &self.config)
            .map_err(|e| Error::invalid(Self::NAME, e.to_string()))
    }

    fn run_units(
        &self,
        range: Range<usize>,
        control: Control<'_>,
    ) -> std::result::Result<Vec<PoseOutcome>, AnalysisError> {
        slice_outcomes(&self.robot, &self.design, &self.config, range, control)
    }

    /// The cells of missing units stay incomplete.
    fn result(&self, units: Vec<Option<PoseOutcome>>) -> Result<SliceResult> {
        slice_result(&self.robot, &self.design, &self.config, &units)
            .map_err(|e| Error::invalid("the parts' slice", e.to_string()))
    }
}
