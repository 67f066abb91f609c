//! A 3-D grid of the orientation shares (the volume form of Figs. 5, 6 and 8)
//! as a [`Study`]: one unit per pose (a cell and one of its orientations).

use std::ops::Range;

use super::Study;
use super::partial::StudyId;
use crate::analysis::volume::{
    VolumeConfig, VolumeResult, volume_outcomes, volume_result, volume_units,
};
use crate::analysis::workspace::PoseOutcome;
use crate::analysis::{AnalysisError, Control};
use crate::error::{Error, Result};
use crate::model::robot::Robot;

/// A volume run: `robot` from `design` (rad) under `config`.
#[derive(Debug, Clone)]
pub struct VolumeStudy {
    /// The robot.
    pub robot: Robot,
    /// The design configuration, rad.
    pub design: Vec<f64>,
    /// The configuration.
    pub config: VolumeConfig,
}

impl Study for VolumeStudy {
    const NAME: &'static str = "volume";
    type Config = VolumeConfig;
    type Unit = PoseOutcome;
    type Output = VolumeResult;

    fn robot(&self) -> Option<&Robot> {
        Some(&self.robot)
    }

    fn design(&self) -> Option<&[f64]> {
        Some(&self.design)
    }

    fn config(&self) -> &VolumeConfig {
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
        volume_units(&self.robot, &self.design, &self.config)
            .map_err(|e| Error::invalid(Self::NAME, e.to_string()))
    }

    fn run_units(
        &self,
        range: Range<usize>,
        control: Control<'_>,
    ) -> std::result::Result<Vec<PoseOutcome>, AnalysisError> {
        volume_outcomes(&self.robot, &self.design, &self.config, range, control)
    }

    /// The cells of missing units stay incomplete.
    fn result(&self, units: Vec<Option<PoseOutcome>>) -> Result<VolumeResult> {
        volume_result(&self.robot, &self.design, &self.config, &units)
            .map_err(|e| Error::invalid("the parts' volume", e.to_string()))
    }
}
