//! [`super::compare()`] as a resumable [`Job`], for the app's Compare window: the same
//! rows, computed in units short enough for a browser frame.
//!
//! Per arm, in order, the units are
//! 1. the N samples of K (eq. 3) in blocks of [`BLOCK`], in index order;
//! 2. the `starts` starts of the short [`crate::analysis::optimize`] run, one per unit (a start is up to
//!    3000 steps of the eq. 8 stepper);
//! 3. the max-min refinements of its best min(4, starts) starts by K, one per unit;
//! 4. the max-min ascent from the sample of largest K and the summary (σave, eq. 6; the
//!    structural zero and its reason).
//!
//! Natively (release, a quiet run of `unit_times` in `tests/compare.rs`, N = 500, 16 starts)
//! the longest units are a refinement (3.0 ms on the Panda, 4.4 ms on the Table III arm) and
//! the summary unit (2.7 ms, 3.8 ms); a start is at most 0.3 ms.
//!
//! Every unit runs the code [`super::compare()`] runs, in the same order per arm, so the
//! finished job's [`CompareJob::results`] equal `compare`'s rows exactly.

use super::{
    ArmComparison, CompareConfig, Sample, ascend_from_best_sample, best_sample, better,
    optimize_config, sample, sample_config, summarise,
};
use crate::analysis::optimize::{
    Candidate, OptimizeConfig, OptimizeUnit, StartOutcome, best_by_k, optimize_result,
    refine_start, run_start,
};
use crate::analysis::{AnalysisError, Arm, Control};
use crate::error::Error;
use crate::job::Job;
use crate::model::robot::Robot;

/// Samples per unit: 32 reference-SVD evaluations of J (0.73–0.75 ms per block on the Panda
/// and the Table III arm, native release build; `unit_times` in `tests/compare.rs`).
pub const BLOCK: usize = 32;

/// The arm in progress.
#[derive(Debug)]
struct Current {
    arm: Arm,
    samples: Vec<Sample>,
    starts: Vec<StartOutcome>,
    /// Positions in `starts` of the best by K, once every start is done.
    best: Vec<usize>,
    refined: Vec<Candidate>,
}

/// A comparison of arms as a resumable job; see the module docs.
#[derive(Debug)]
pub struct CompareJob {
    robots: Vec<Robot>,
    config: CompareConfig,
    optimize: OptimizeConfig,
    finished: Vec<ArmComparison>,
    current: Option<Current>,
    done: usize,
}

impl CompareJob {
    /// The comparison of `robots` (in the order given) with `config`, refused as
    /// [`super::compare()`] refuses it: `config.check()`, at least one robot.
    pub fn new(robots: Vec<Robot>, config: &CompareConfig) -> Result<Self, AnalysisError> {
        config.check()?;
        if robots.is_empty() {
            return Err(Error::invalid("robot", "give at least one robot").into());
        }
        let mut job = Self {
            robots,
            config: config.clone(),
            optimize: optimize_config(config),
            finished: Vec::new(),
            current: None,
            done: 0,
        };
        job.begin_arm();
        Ok(job)
    }

    /// The configuration compared with.
    pub fn config(&self) -> &CompareConfig {
        &self.config
    }

    /// The robots, in order.
    pub fn robots(&self) -> &[Robot] {
        &self.robots
    }

    /// Units per arm: the sample blocks, the starts, the refinements and the summary.
    pub fn units_per_arm(&self) -> usize {
        self.config.configs.div_ceil(BLOCK) + self.optimize.starts + self.optimize.refine + 1
    }

    /// The rows of the arms finished so far, in order (exactly [`super::compare()`]'s).
    pub fn results(&self) -> &[ArmComparison] {
        &self.finished
    }

    /// A provisional row for the arm in progress, from its samples so far (its `configs` is
    /// how many), with `best_k` the largest sampled K (no optimize run or ascent yet); `None`
    /// before its first sample and once every arm is finished. Not a row of `compare`.
    pub fn provisional(&self) -> Option<ArmComparison> {
        let c = self.current.as_ref()?;
        let robot = &c.arm.robot;
        let best = best_sample(&c.samples)?;
        let at = Candidate::at(robot, &sample_config(robot, self.config.seed, best), 1.0);
        Some(summarise(robot, &self.config, &c.samples, &at))
    }

    fn begin_arm(&mut self) {
        self.current = self.robots.get(self.finished.len()).map(|r| Current {
            arm: Arm::new(r.clone()),
            samples: Vec::with_capacity(self.config.configs),
            starts: Vec::with_capacity(self.optimize.starts),
            best: Vec::new(),
            refined: Vec::new(),
        });
    }
}

impl Job for CompareJob {
    fn total(&self) -> usize {
        self.units_per_arm() * self.robots.len()
    }

    fn done(&self) -> usize {
        self.done
    }

    fn step(&mut self) -> bool {
        let (config, optimize) = (&self.config, &self.optimize);
        let Some(c) = self.current.as_mut() else {
            return false;
        };
        let robot = &c.arm.robot;
        if c.samples.len() < config.configs {
            let from = c.samples.len();
            let to = (from + BLOCK).min(config.configs);
            c.samples
                .extend((from..to).map(|i| sample(robot, config.seed, i)));
        } else if c.starts.len() < optimize.starts {
            let i = c.starts.len();
            c.starts
                .push(run_start(robot, optimize, i, Control::silent()));
            if c.starts.len() == optimize.starts {
                c.best = best_by_k(&c.starts, optimize.refine);
            }
        } else if c.refined.len() < c.best.len() {
            let start = &c.starts[c.best[c.refined.len()]];
            c.refined.push(refine_start(&c.arm, optimize, start));
        } else {
            let mut units: Vec<OptimizeUnit> = c
                .starts
                .iter()
                .map(|s| OptimizeUnit {
                    start: s.clone(),
                    refined: None,
                })
                .collect();
            for (&r, cand) in c.best.iter().zip(&c.refined) {
                units[r].refined = Some(cand.clone());
            }
            // Every best start is refined above, so the merge cannot fail; were it to, the
            // stepper's best start (the first of `best`) stands in rather than a panic.
            let opt_best = optimize_result(robot, optimize, &units).map_or_else(
                |_| {
                    c.best.first().map_or_else(
                        || Candidate::at(robot, robot.home(), 1.0),
                        |&b| c.starts[b].end.clone(),
                    )
                },
                |r| r.refined_best_k,
            );
            let best = better(
                opt_best,
                ascend_from_best_sample(robot, config.seed, &c.samples),
            );
            let row = summarise(robot, config, &c.samples, &best);
            self.finished.push(row);
            self.begin_arm();
        }
        self.done += 1;
        !self.finished()
    }
}
