//! The study layer: what every shardable study of [`crate::analysis`] shares, behind one
//! trait ([`Study`]): its name, its run (robot, design, configuration), its units and their
//! outcomes, and the result built from them. Shards ([`shard`]), partial files ([`partial`]),
//! merging ([`merge`]) and unit checks ([`unit_check`]) are written once over it; result files
//! ([`result_file`]) hold the workspace studies' results for the app.
//!
//! A study is one file here implementing [`Study`] (and one entry in a front end's registry);
//! [`partial_of`] writes a shard's units and [`merged`] gives back exactly the single run's
//! result from the partial files.

pub mod design_search;
pub mod ftw;
pub mod grid;
pub mod merge;
pub mod optimize;
pub mod partial;
pub mod result_file;
pub mod shard;
pub mod slice;
pub mod survival;
pub mod trajectory;
pub mod unit_check;
pub mod volume;
pub mod workspace;

use std::ops::Range;

use serde::Serialize;
use serde::de::DeserializeOwned;

use crate::analysis::{AnalysisError, Control};
use crate::error::{Error, Result};
use crate::model::robot::Robot;
use merge::Merged;
use partial::{Partial, StudyId};
use shard::Shard;
use unit_check::UnitCheck;

/// A study whose work splits into independent units, each seeded by its own index, so that
/// any range of them (a shard's) computes the single run's values.
pub trait Study: Sized + Sync {
    /// The study's name in partial and result files (the CLI command).
    const NAME: &'static str;
    /// Its configuration, seed included.
    type Config: Serialize + DeserializeOwned;
    /// The outcome of one unit, as a partial file stores it.
    type Unit: Serialize + DeserializeOwned + UnitCheck + Send;
    /// The study's result.
    type Output;

    /// The robot the run is on; `None` for a study that builds its own arms.
    fn robot(&self) -> Option<&Robot>;
    /// The design configuration (rad); `None` where the study has none.
    fn design(&self) -> Option<&[f64]>;
    /// The configuration.
    fn config(&self) -> &Self::Config;
    /// The run recorded in `id` (of this study), its robot, design and configuration checked.
    fn from_id(id: &StudyId) -> Result<Self>;
    /// How many units the study has.
    fn units(&self) -> Result<usize>;
    /// The outcomes of the units `range`, in order.
    fn run_units(
        &self,
        range: Range<usize>,
        control: Control<'_>,
    ) -> std::result::Result<Vec<Self::Unit>, AnalysisError>;
    /// The result of the outcomes `units` (one per unit, `None` where not computed).
    fn result(&self, units: Vec<Option<Self::Unit>>) -> Result<Self::Output>;

    /// The seconds of each part of a study in parts, for a shard of `units` that took
    /// `seconds`; empty for a study of one part.
    fn part_seconds(_units: &[Self::Unit], _seconds: f64) -> Vec<f64> {
        Vec::new()
    }

    /// What identifies this run in partial and result files.
    fn id(&self) -> Result<StudyId> {
        StudyId::new(
            Self::NAME,
            self.robot().map(Robot::spec),
            self.design(),
            self.config(),
        )
    }
}

/// The partial file of `shard` of `study` (of `total` units, [`Study::units`]): its units'
/// outcomes `units`, which took `seconds` on `threads` threads.
pub fn partial_of<S: Study>(
    study: &S,
    (shard, total): (Shard, usize),
    units: &[S::Unit],
    seconds: f64,
    threads: usize,
) -> Result<Partial> {
    let mut part = Partial::new(study.id()?, shard, total, units, seconds, threads)?;
    part.part_seconds = S::part_seconds(units, seconds);
    Ok(part)
}

/// The run and the result of the merged partial files `m` of study `S`: each unit decoded and
/// range-checked, then the study's own reduction, the same as the single run's.
pub fn merged<S: Study>(m: &Merged) -> Result<(S, S::Output)> {
    if m.id.study != S::NAME {
        return Err(Error::invalid(
            "merge",
            format!("the parts are of '{}', not of '{}'", m.id.study, S::NAME),
        ));
    }
    let study = S::from_id(&m.id)?;
    let units = m.decode::<S::Unit>()?;
    let output = study.result(units)?;
    Ok((study, output))
}
