//! The design search of §III as a [`Study`]: the chunks of the σave table (eq. 6), then one
//! unit per d7 row of the best K.

use std::ops::Range;

use super::Study;
use super::partial::StudyId;
use crate::analysis::design_search::{D7Row, DesignSearchConfig, DesignUnit, SigmaAveTable};
use crate::analysis::{AnalysisError, Control};
use crate::error::Result;
use crate::model::robot::Robot;

/// A design search run (it builds its own arms).
#[derive(Debug, Clone)]
pub struct DesignSearchStudy {
    /// The configuration of both steps.
    pub config: DesignSearchConfig,
}

impl Study for DesignSearchStudy {
    const NAME: &'static str = "design-search";
    type Config = DesignSearchConfig;
    type Unit = DesignUnit;
    /// The σave table and the d7 rows, of the steps run.
    type Output = (Option<SigmaAveTable>, Option<Vec<D7Row>>);

    fn robot(&self) -> Option<&Robot> {
        None
    }

    fn design(&self) -> Option<&[f64]> {
        None
    }

    fn config(&self) -> &DesignSearchConfig {
        &self.config
    }

    fn from_id(id: &StudyId) -> Result<Self> {
        let config: DesignSearchConfig = id.config()?;
        config.check().map_err(|e| e.within("the parts' config"))?;
        Ok(Self { config })
    }

    fn units(&self) -> Result<usize> {
        Ok(self.config.units())
    }

    fn run_units(
        &self,
        range: Range<usize>,
        control: Control<'_>,
    ) -> std::result::Result<Vec<DesignUnit>, AnalysisError> {
        self.config.run_units(range, control)
    }

    fn result(&self, units: Vec<Option<DesignUnit>>) -> Result<Self::Output> {
        self.config.result(&units)
    }

    /// The σave chunks come first; a shard's time is that of the one step it ran most of
    /// (their shares are not measured apart).
    fn part_seconds(units: &[DesignUnit], seconds: f64) -> Vec<f64> {
        let sigma = units
            .iter()
            .filter(|u| matches!(u, DesignUnit::SigmaChunk(_)))
            .count();
        if sigma == units.len() {
            vec![seconds, 0.0]
        } else {
            vec![0.0, seconds]
        }
    }
}
