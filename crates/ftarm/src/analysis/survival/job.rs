//! Task survival as a resumable job ([`Job`]): one small unit per [`Job::step`], so that the
//! app can run it on a background thread or time-sliced between the frames of a browser tab,
//! cancel between units and show the map as it fills. The units, in order:
//!
//! 1. one per path sample: the sample is within reach (certified IK; an unreachable path
//!    stops the job with the error that [`Survival::prepare`] gives);
//! 2. one per plan: the recorded, pseudo-inverse and gradient plans are followed in one unit
//!    each; the optimal plan takes one unit per sample (its nodes) and one per node at a
//!    failure time (its value), then the programme;
//! 3. one per failure time, coarse to fine: every plan's map entries there.
//!
//! The result is exactly [`super::survival`]'s: the same functions in the same order, only
//! not in parallel.

use super::optimal::{Node, best_plan, node_value, nodes_at, valued};
use super::plans::{follow_plan, reach_sample};
use super::{Plan, Survival, SurvivalConfig, SurvivalResult, SurvivalRow};
use crate::error::{Error, Result};
use crate::job::{Job, coarse_to_fine};
use crate::model::robot::Robot;

/// Where the job is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Phase {
    /// Checking sample k is within reach.
    Reach(usize),
    /// Following plan p (for the optimal plan: its programme, once its nodes are valued).
    Plan(usize),
    /// The optimal plan's nodes of sample k.
    Nodes(usize),
    /// The optimal plan's value of node u (of its valued nodes).
    Values(usize),
    /// The map entries of the i-th failure time in coarse-to-fine order.
    Rows(usize),
    /// Finished (or stopped by an error).
    Done,
}

/// A survival run done one unit at a time.
#[derive(Debug)]
pub struct SurvivalJob {
    run: Survival,
    phase: Phase,
    /// The last sample's certified configuration (the reach check's next start).
    last: Vec<f64>,
    nodes: Vec<Vec<Node>>,
    flat: Vec<(usize, usize)>,
    values: Vec<f64>,
    order: Vec<usize>,
    rows: Vec<Option<SurvivalRow>>,
    done: usize,
    error: Option<Error>,
}

impl SurvivalJob {
    /// The job of `config` on `robot`, refused as [`SurvivalConfig::check`] refuses.
    pub fn new(robot: Robot, config: SurvivalConfig) -> Result<Self> {
        let run = Survival::unprepared(robot, config)?;
        let last = run.config.start.clone();
        let times = run.units();
        Ok(Self {
            run,
            phase: Phase::Reach(0),
            last,
            nodes: Vec::new(),
            flat: Vec::new(),
            values: Vec::new(),
            order: coarse_to_fine(times),
            rows: vec![None; times],
            done: 0,
            error: None,
        })
    }

    /// The run (its plans as far as they are followed).
    pub fn run(&self) -> &Survival {
        &self.run
    }

    /// Why the job stopped early (an unreachable path), if it did.
    pub fn error(&self) -> Option<&Error> {
        self.error.as_ref()
    }

    /// The map entries computed so far, one per failure time (`None` where not yet).
    pub fn rows(&self) -> &[Option<SurvivalRow>] {
        &self.rows
    }

    /// The result, once every unit is done.
    pub fn result(&self) -> Option<Result<SurvivalResult>> {
        if let Some(e) = &self.error {
            return Some(Err(e.clone()));
        }
        (self.phase == Phase::Done).then(|| self.run.result(self.rows.clone()))
    }

    fn samples(&self) -> usize {
        self.run.config.path.len()
    }

    /// Units of the plans: one each, and for the optimal plan one per sample and one per
    /// valued node (estimated until its nodes are known) and one for the programme.
    fn plan_units(&self) -> usize {
        let s = self.samples();
        let plans = &self.run.config.plans;
        let valued = if self.nodes.len() == s {
            self.flat.len()
        } else {
            self.run.config.failure_samples().len()
                * (self.run.config.manifold_points + plans.len())
        };
        plans.len()
            + if plans.contains(&Plan::Optimal) {
                s + valued
            } else {
                0
            }
    }

    fn next_plan(&mut self, p: usize) {
        self.phase = if p + 1 < self.run.config.plans.len() {
            Phase::Plan(p + 1)
        } else {
            Phase::Rows(0)
        };
    }
}

impl Job for SurvivalJob {
    fn total(&self) -> usize {
        if self.error.is_some() {
            return self.done;
        }
        self.samples() + self.plan_units() + self.rows.len()
    }

    fn done(&self) -> usize {
        self.done
    }

    fn step(&mut self) -> bool {
        let s = self.samples();
        match self.phase {
            Phase::Reach(k) => match reach_sample(&self.run, k, &self.last) {
                Ok(theta) => {
                    self.last = theta;
                    self.phase = if k + 1 < s {
                        Phase::Reach(k + 1)
                    } else {
                        Phase::Plan(0)
                    };
                }
                Err(e) => {
                    self.error = Some(e);
                    self.phase = Phase::Done;
                }
            },
            Phase::Plan(p) => {
                let plan = self.run.config.plans[p];
                if plan == Plan::Optimal && self.nodes.len() < s {
                    self.phase = Phase::Nodes(0);
                    return self.step();
                }
                let followed = if plan == Plan::Optimal {
                    best_plan(&self.run, &self.nodes, &self.flat, &self.values)
                } else {
                    follow_plan(&self.run, plan)
                };
                self.run.plans.push(followed);
                self.next_plan(p);
            }
            Phase::Nodes(k) => {
                let nodes = nodes_at(&self.run, &self.run.plans, k);
                self.nodes.push(nodes);
                if k + 1 < s {
                    self.phase = Phase::Nodes(k + 1);
                } else {
                    self.flat = valued(&self.run, &self.nodes);
                    self.phase = if self.flat.is_empty() {
                        Phase::Plan(self.run.plans.len())
                    } else {
                        Phase::Values(0)
                    };
                }
            }
            Phase::Values(u) => {
                let at = self.flat[u];
                self.values.push(node_value(&self.run, &self.nodes, at));
                self.phase = if u + 1 < self.flat.len() {
                    Phase::Values(u + 1)
                } else {
                    // The optimal plan's programme: the next plan to push.
                    Phase::Plan(self.run.plans.len())
                };
            }
            Phase::Rows(i) => {
                let t = self.order[i];
                self.rows[t] = Some(self.run.row(t));
                self.phase = if i + 1 < self.order.len() {
                    Phase::Rows(i + 1)
                } else {
                    Phase::Done
                };
            }
            Phase::Done => return false,
        }
        self.done += 1;
        self.phase != Phase::Done
    }
}
