//! The study layer ([`ftarm::study`]): a study defined here, in one impl and nothing else,
//! gets shards, partial files and an exact merge from the library.

use std::ops::Range;

use rand::Rng;
use serde::{Deserialize, Serialize};

use ftarm::analysis::{AnalysisError, Control};
use ftarm::error::{Error, Result};
use ftarm::job::rng_for;
use ftarm::model::presets::preset;
use ftarm::model::robot::Robot;
use ftarm::study::merge::merge;
use ftarm::study::partial::{Partial, StudyId};
use ftarm::study::shard::Shard;
use ftarm::study::unit_check::UnitCheck;
use ftarm::study::{Study, merged, partial_of};

/// The configuration of the test study: `draws` random configurations, seeded.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
struct MeanKConfig {
    seed: u64,
    draws: usize,
}

/// One unit: the first joint angle of draw i, in [-π, π).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
struct Draw(f64);

impl UnitCheck for Draw {
    fn check(&self) -> std::result::Result<(), String> {
        if (-std::f64::consts::PI..std::f64::consts::PI).contains(&self.0) {
            Ok(())
        } else {
            Err(format!("draw = {} is not an angle", self.0))
        }
    }
}

/// The mean of the draws present and how many.
#[derive(Debug, Clone, PartialEq)]
struct Mean {
    mean: f64,
    count: usize,
}

/// The test study: on `robot`, the mean of `draws` seeded angles.
struct MeanK {
    robot: Robot,
    config: MeanKConfig,
}

impl Study for MeanK {
    const NAME: &'static str = "mean-k-test";
    type Config = MeanKConfig;
    type Unit = Draw;
    type Output = Mean;

    fn robot(&self) -> Option<&Robot> {
        Some(&self.robot)
    }

    fn design(&self) -> Option<&[f64]> {
        None
    }

    fn config(&self) -> &MeanKConfig {
        &self.config
    }

    fn from_id(id: &StudyId) -> Result<Self> {
        Ok(Self {
            robot: id.robot()?,
            config: id.config()?,
        })
    }

    fn units(&self) -> Result<usize> {
        if self.config.draws == 0 {
            return Err(Error::invalid("draws", "must be at least 1"));
        }
        Ok(self.config.draws)
    }

    fn run_units(
        &self,
        range: Range<usize>,
        control: Control<'_>,
    ) -> std::result::Result<Vec<Draw>, AnalysisError> {
        if control.cancelled() {
            return Err(AnalysisError::Cancelled);
        }
        let pi = std::f64::consts::PI;
        Ok(range
            .map(|i| Draw(rng_for(self.config.seed, 7, i as u64).random_range(-pi..pi)))
            .collect())
    }

    fn result(&self, units: Vec<Option<Draw>>) -> Result<Mean> {
        let present: Vec<f64> = units.into_iter().flatten().map(|d| d.0).collect();
        let count = present.len();
        Ok(Mean {
            mean: present.iter().sum::<f64>() / count.max(1) as f64,
            count,
        })
    }
}

fn study() -> MeanK {
    MeanK {
        robot: preset("optimized").expect("preset"),
        config: MeanKConfig { seed: 5, draws: 23 },
    }
}

/// The partial files of the `count` shards of `s`, written and read back as text.
fn parts(s: &MeanK, count: usize) -> Vec<(String, Partial)> {
    let units = s.units().expect("units");
    (0..count)
        .map(|i| {
            let shard = Shard::new(i, count).expect("shard");
            let done = s
                .run_units(shard.range(units), Control::silent())
                .expect("run");
            let part = partial_of(s, (shard, units), &done, 0.0, 1).expect("partial");
            let name = format!("part{i}.json");
            let back = Partial::from_json(&part.to_json(), &name).expect("read back");
            (name, back)
        })
        .collect()
}

#[test]
fn a_study_defined_here_shards_and_merges_to_the_single_run() {
    let s = study();
    let units = s.units().expect("units");
    let whole = s.run_units(0..units, Control::silent()).expect("whole run");
    let single = s
        .result(whole.into_iter().map(Some).collect())
        .expect("result");
    assert_eq!(single.count, 23);
    for count in [1, 3, 7] {
        let m = merge(parts(&s, count), false).expect("merge");
        assert_eq!(m.id.study, MeanK::NAME);
        let (back, res) = merged::<MeanK>(&m).expect("merged");
        assert_eq!(res, single, "{count} shards");
        assert_eq!(back.config, s.config);
    }
}

#[test]
fn a_partial_merge_counts_the_units_present_and_a_bad_unit_is_refused() {
    let s = study();
    let mut p = parts(&s, 3);
    p.remove(1);
    let m = merge(p.clone(), true).expect("partial merge");
    let (_, res) = merged::<MeanK>(&m).expect("merged");
    assert_eq!(
        res.count,
        23 - Shard::new(1, 3).expect("shard").range(23).len()
    );
    // A unit no run can write is refused by its check, naming the file and the unit.
    let mut m = merge(p, true).expect("partial merge");
    m.units[0] = Some(serde_json::json!(9.0));
    let e = merged::<MeanK>(&m).err().expect("refused").to_string();
    assert!(
        e.contains("part0.json: unit 0") && e.contains("not an angle"),
        "{e}"
    );
}

#[test]
fn parts_of_another_study_are_refused() {
    let s = study();
    let mut m = merge(parts(&s, 1), false).expect("merge");
    m.id.study = "workspace".into();
    let e = merged::<MeanK>(&m).err().expect("refused").to_string();
    assert!(e.contains("not of 'mean-k-test'"), "{e}");
}
