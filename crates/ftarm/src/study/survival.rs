//! Task survival ([`crate::analysis::survival`]) as a [`Study`]: one unit per failure time
//! (every plan's map entries there, for every joint). Every shard prepares the plans itself
//! (they are deterministic), so the optimal plan's programme runs in each.

use std::ops::Range;

use super::Study;
use super::partial::StudyId;
use super::unit_check::UnitCheck;
use crate::analysis::survival::{Survival, SurvivalConfig, SurvivalResult, SurvivalRow};
use crate::analysis::{AnalysisError, Control};
use crate::error::Result;
use crate::model::robot::Robot;

impl Study for Survival {
    const NAME: &'static str = "survive";
    type Config = SurvivalConfig;
    type Unit = SurvivalRow;
    type Output = SurvivalResult;

    fn robot(&self) -> Option<&Robot> {
        Some(&self.arm.robot)
    }

    fn design(&self) -> Option<&[f64]> {
        None
    }

    fn config(&self) -> &SurvivalConfig {
        &self.config
    }

    fn from_id(id: &StudyId) -> Result<Self> {
        let robot = id.robot()?;
        let config: SurvivalConfig = id.config()?;
        Self::prepare(robot, config, Control::silent()).map_err(|e| match e {
            AnalysisError::Invalid(e) => e.within("the parts' config"),
            AnalysisError::Cancelled => crate::error::Error::invalid("survive", "cancelled"),
        })
    }

    fn units(&self) -> Result<usize> {
        Ok(Survival::units(self))
    }

    fn run_units(
        &self,
        range: Range<usize>,
        control: Control<'_>,
    ) -> std::result::Result<Vec<SurvivalRow>, AnalysisError> {
        self.rows(range, control)
    }

    fn result(&self, units: Vec<Option<SurvivalRow>>) -> Result<SurvivalResult> {
        Survival::result(self, units)
    }
}

/// A row holds, for each plan, no entries (a plan that cannot follow the path) or one per
/// joint of the same count, each completed or with a finite failure time and a reason.
impl UnitCheck for SurvivalRow {
    fn check(&self) -> std::result::Result<(), String> {
        let n = self.entries.iter().map(Vec::len).max().unwrap_or(0);
        for (p, e) in self.entries.iter().enumerate() {
            if !e.is_empty() && e.len() != n {
                return Err(format!("plan {} has {} entries, not {n}", p + 1, e.len()));
            }
            for x in e {
                let ok = if x.completed {
                    x.failed_at.is_none() && x.reason.is_none()
                } else {
                    x.failed_at.is_some_and(f64::is_finite) && x.reason.is_some()
                };
                if !ok {
                    return Err(format!(
                        "plan {}: an entry is neither completed nor failed",
                        p + 1
                    ));
                }
            }
        }
        Ok(())
    }
}
