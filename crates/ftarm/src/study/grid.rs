//! The studies of independent poses on a grid ([`super::slice`], [`super::volume`]) as one
//! [`Study`]: one unit per pose (a cell and one of its orientations, seeded by both).

use std::ops::Range;

use serde::Serialize;
use serde::de::DeserializeOwned;

use super::Study;
use super::partial::StudyId;
use crate::analysis::workspace::PoseOutcome;
use crate::analysis::{AnalysisError, Control};
use crate::error::{Error, Result};
use crate::model::robot::Robot;

/// The configuration of a grid of poses and what the study makes of it.
pub trait GridConfig: Serialize + DeserializeOwned + Sync {
    /// The study's name ([`Study::NAME`]).
    const NAME: &'static str;
    /// The study's result.
    type Output;

    /// The poses of the grid of `robot` from `design`.
    fn units(&self, robot: &Robot, design: &[f64]) -> std::result::Result<usize, AnalysisError>;
    /// The outcomes of the poses `range`.
    fn outcomes(
        &self,
        robot: &Robot,
        design: &[f64],
        range: Range<usize>,
        control: Control<'_>,
    ) -> std::result::Result<Vec<PoseOutcome>, AnalysisError>;
    /// The result of `outcomes` (one per pose; the cells of missing ones stay incomplete).
    fn result(
        &self,
        robot: &Robot,
        design: &[f64],
        outcomes: &[Option<PoseOutcome>],
    ) -> std::result::Result<Self::Output, AnalysisError>;
}

/// A grid run: `robot` from `design` (rad) under `config`.
#[derive(Debug, Clone)]
pub struct GridStudy<C> {
    /// The robot.
    pub robot: Robot,
    /// The design configuration, rad.
    pub design: Vec<f64>,
    /// The configuration.
    pub config: C,
}

impl<C: GridConfig> Study for GridStudy<C> {
    const NAME: &'static str = C::NAME;
    type Config = C;
    type Unit = PoseOutcome;
    type Output = C::Output;

    fn robot(&self) -> Option<&Robot> {
        Some(&self.robot)
    }

    fn design(&self) -> Option<&[f64]> {
        Some(&self.design)
    }

    fn config(&self) -> &C {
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
        self.config
            .units(&self.robot, &self.design)
            .map_err(|e| Error::invalid(C::NAME, e.to_string()))
    }

    fn run_units(
        &self,
        range: Range<usize>,
        control: Control<'_>,
    ) -> std::result::Result<Vec<PoseOutcome>, AnalysisError> {
        self.config
            .outcomes(&self.robot, &self.design, range, control)
    }

    fn result(&self, units: Vec<Option<PoseOutcome>>) -> Result<C::Output> {
        self.config
            .result(&self.robot, &self.design, &units)
            .map_err(|e| Error::invalid(format!("the parts' {}", C::NAME), e.to_string()))
    }
}
