//! The failure-tolerant workspace ([`crate::analysis::ftw`]) as a [`Study`]: one unit per
//! cell of the grid (its poses and IK starts seeded by the cell's flat index).

use std::ops::Range;

use super::Study;
use super::partial::StudyId;
use crate::analysis::ftw::{FtwCell, FtwConfig, FtwResult, ftw_cells};
use crate::analysis::{AnalysisError, Control};
use crate::error::Result;
use crate::model::robot::Robot;

/// An FTW run: `robot` under `config`.
#[derive(Debug, Clone)]
pub struct FtwStudy {
    /// The robot.
    pub robot: Robot,
    /// The configuration (checked against the robot).
    pub config: FtwConfig,
}

impl FtwStudy {
    /// The run of `config` on `robot`, refused naming the field where `config` does not fit.
    pub fn new(robot: Robot, config: FtwConfig) -> Result<Self> {
        config.check(&robot)?;
        Ok(Self { robot, config })
    }
}

impl Study for FtwStudy {
    const NAME: &'static str = "ftw";
    type Config = FtwConfig;
    type Unit = FtwCell;
    type Output = FtwResult;

    fn robot(&self) -> Option<&Robot> {
        Some(&self.robot)
    }

    fn design(&self) -> Option<&[f64]> {
        None
    }

    fn config(&self) -> &FtwConfig {
        &self.config
    }

    fn from_id(id: &StudyId) -> Result<Self> {
        let robot = id.robot()?;
        let config: FtwConfig = id.config()?;
        config
            .check(&robot)
            .map_err(|e| e.within("the parts' config"))?;
        Ok(Self { robot, config })
    }

    fn units(&self) -> Result<usize> {
        Ok(self.config.cells())
    }

    fn run_units(
        &self,
        range: Range<usize>,
        control: Control<'_>,
    ) -> std::result::Result<Vec<FtwCell>, AnalysisError> {
        ftw_cells(&self.robot, &self.config, range, control)
    }

    fn result(&self, units: Vec<Option<FtwCell>>) -> Result<FtwResult> {
        Ok(FtwResult::new(&self.robot, &self.config, units))
    }
}

/// A cell's counts are consistent: FTW(A) ⊆ W(A), and a joint loses only poses outside FTW(A).
impl super::unit_check::UnitCheck for FtwCell {
    fn check(&self) -> std::result::Result<(), String> {
        if self.ftw > self.reach {
            return Err(format!("ftw = {} exceeds reach = {}", self.ftw, self.reach));
        }
        if let Some((f, l)) = self.lost.iter().enumerate().find(|(_, l)| **l > self.reach) {
            return Err(format!("lost[{f}] = {l} exceeds reach = {}", self.reach));
        }
        if self.lost.iter().any(|&l| l > self.reach - self.ftw) && self.reach > 0 {
            return Err("a joint loses a pose counted in FTW".into());
        }
        Ok(())
    }
}
