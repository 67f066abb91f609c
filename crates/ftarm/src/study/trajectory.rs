//! Max K along a line through the design point (§IV.B–C, Figs. 4 and 7) as a [`Study`]:
//! global mode only, one unit per point of the line.

use std::ops::Range;

use super::Study;
use super::partial::StudyId;
use crate::analysis::trajectory::{PointMaxima, TrajectoryConfig, TrajectoryResult};
use crate::analysis::trajectory::{trajectory_maxima, trajectory_result, trajectory_units};
use crate::analysis::{AnalysisError, Control};
use crate::error::{Error, Result};
use crate::model::robot::Robot;

/// A trajectory run: `robot` from `design` (rad) under `config`.
#[derive(Debug, Clone)]
pub struct TrajectoryStudy {
    /// The robot.
    pub robot: Robot,
    /// The design configuration, rad.
    pub design: Vec<f64>,
    /// The configuration.
    pub config: TrajectoryConfig,
}

impl Study for TrajectoryStudy {
    const NAME: &'static str = "trajectory";
    type Config = TrajectoryConfig;
    type Unit = PointMaxima;
    type Output = TrajectoryResult;

    fn robot(&self) -> Option<&Robot> {
        Some(&self.robot)
    }

    fn design(&self) -> Option<&[f64]> {
        Some(&self.design)
    }

    fn config(&self) -> &TrajectoryConfig {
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
        trajectory_units(&self.config)
    }

    fn run_units(
        &self,
        range: Range<usize>,
        control: Control<'_>,
    ) -> std::result::Result<Vec<PointMaxima>, AnalysisError> {
        trajectory_maxima(&self.robot, &self.design, &self.config, range, control)
    }

    /// The points present (missing points left out).
    fn result(&self, units: Vec<Option<PointMaxima>>) -> Result<TrajectoryResult> {
        trajectory_result(&self.robot, &self.design, &self.config, units)
            .map_err(|e| Error::invalid("the parts' trajectory", e.to_string()))
    }
}
