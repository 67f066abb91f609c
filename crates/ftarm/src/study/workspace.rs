//! The Monte Carlo workspace (§IV.A, Table IV) as a [`Study`]: one unit per sampled position.

use std::ops::Range;

use super::Study;
use super::partial::StudyId;
use crate::analysis::workspace::{
    PositionSample, WorkspaceConfig, WorkspaceResult, workspace_result, workspace_samples,
};
use crate::analysis::{AnalysisError, Control};
use crate::error::Result;
use crate::model::robot::Robot;

/// A workspace run: `robot` from `design` (rad) under `config`.
#[derive(Debug, Clone)]
pub struct WorkspaceStudy {
    /// The robot.
    pub robot: Robot,
    /// The design configuration, rad.
    pub design: Vec<f64>,
    /// The configuration.
    pub config: WorkspaceConfig,
}

impl Study for WorkspaceStudy {
    const NAME: &'static str = "workspace";
    type Config = WorkspaceConfig;
    type Unit = PositionSample;
    type Output = WorkspaceResult;

    fn robot(&self) -> Option<&Robot> {
        Some(&self.robot)
    }

    fn design(&self) -> Option<&[f64]> {
        Some(&self.design)
    }

    fn config(&self) -> &WorkspaceConfig {
        &self.config
    }

    fn from_id(id: &StudyId) -> Result<Self> {
        let robot = id.robot()?;
        let config: WorkspaceConfig = id.config()?;
        config.check().map_err(|e| e.within("the parts' config"))?;
        Ok(Self {
            robot,
            design: id.design()?,
            config,
        })
    }

    fn units(&self) -> Result<usize> {
        Ok(self.config.positions)
    }

    fn run_units(
        &self,
        range: Range<usize>,
        control: Control<'_>,
    ) -> std::result::Result<Vec<PositionSample>, AnalysisError> {
        workspace_samples(&self.robot, &self.design, &self.config, range, control)
    }

    /// The estimates of the positions present.
    fn result(&self, units: Vec<Option<PositionSample>>) -> Result<WorkspaceResult> {
        let samples = units.into_iter().flatten().collect();
        Ok(workspace_result(&self.robot, &self.config, samples))
    }
}
