//! The multi-start maximisation of K (eq. 3) and ρK + I (eq. 8) as a [`Study`]: one unit per
//! start (with its refinement when among a shard's best).

use std::ops::Range;

use super::Study;
use super::partial::StudyId;
use crate::analysis::optimize::{OptimizeConfig, OptimizeResult, OptimizeUnit};
use crate::analysis::optimize::{optimize_result, optimize_units};
use crate::analysis::{AnalysisError, Control};
use crate::error::Result;
use crate::model::robot::Robot;

/// An optimize run: `robot` under `config`.
#[derive(Debug, Clone)]
pub struct OptimizeStudy {
    /// The robot.
    pub robot: Robot,
    /// The configuration.
    pub config: OptimizeConfig,
}

impl Study for OptimizeStudy {
    const NAME: &'static str = "optimize";
    type Config = OptimizeConfig;
    type Unit = OptimizeUnit;
    type Output = OptimizeResult;

    fn robot(&self) -> Option<&Robot> {
        Some(&self.robot)
    }

    fn design(&self) -> Option<&[f64]> {
        None
    }

    fn config(&self) -> &OptimizeConfig {
        &self.config
    }

    fn from_id(id: &StudyId) -> Result<Self> {
        let robot = id.robot()?;
        let config: OptimizeConfig = id.config()?;
        config.check().map_err(|e| e.within("the parts' config"))?;
        Ok(Self { robot, config })
    }

    fn units(&self) -> Result<usize> {
        Ok(self.config.starts)
    }

    fn run_units(
        &self,
        range: Range<usize>,
        control: Control<'_>,
    ) -> std::result::Result<Vec<OptimizeUnit>, AnalysisError> {
        optimize_units(&self.robot, &self.config, range, control)
    }

    /// The best of the starts present.
    fn result(&self, units: Vec<Option<OptimizeUnit>>) -> Result<OptimizeResult> {
        let units: Vec<OptimizeUnit> = units.into_iter().flatten().collect();
        optimize_result(&self.robot, &self.config, &units)
    }
}
