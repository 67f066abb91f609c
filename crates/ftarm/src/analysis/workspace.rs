//! §IV.A and Table IV: Monte Carlo estimates of the reachable and fault-tolerant workspace.
//!
//! Positions p_i are uniform in the ball of radius R_max (paper: 5.1 m) and, at each, M
//! orientations Q_ij are Haar-uniform on SO(3) (total measure π²). For each sample:
//!
//! - **3D reachable**: position IK from random starts succeeds;
//! - **6D reachable**: pose IK for (p_i, Q_ij) succeeds (or the local path reaches it);
//! - **global** (point-to-point tasks, Table IV's "global measure"): a position is fault
//!   tolerant when the largest K over every configuration placing the tool at p_i exceeds γ —
//!   K is ascended on the 4-dimensional position manifold from every IK solution with the
//!   max-min bundle of [`crate::solvers::manifold`] (a multi-start search, so a lower bound that rises
//!   with `position_starts`), and a position with a fault-tolerant sampled orientation counts
//!   too. Where no K > γ turns up, most ascents climb to the same few maxima: the search
//!   stops once the best K found has been reached by `confirmations` ascents (8 by default;
//!   on Table IV's run this ascends 46 % fewer starts and changes one position of 3000); a pose is fault tolerant when the largest K over all of its self-motion loops
//!   exceeds γ ([`crate::solvers::manifold::global_max_k`]);
//! - **local** (trajectory tasks, Table IV's "null motion ∇K"): the arm starts at the design
//!   configuration and is moved along the straight path to the pose (or position) following
//!   ∇K on its current manifold, then ascends to the local maximum
//!   (`super::trajectory::follow_path`); fault tolerant when that K exceeds γ.
//!
//! The 3D volumes are the mean of the per-position indicators (fraction of the ball); the 6D
//! volumes are the mean over positions of the per-position orientation fractions (fraction of
//! (4/3)πR_max³·π²). Positions are independent, so the standard errors are the sample standard
//! deviations of the per-position values over √N; as N grows the estimates change only within
//! them. Every local solution is also a candidate for the global search, so global ≥ local
//! holds sample by sample. "Any sampled orientation" 3D variants are also reported: they are
//! lower bounds that grow with M.

use std::ops::Range;

use serde::{Deserialize, Serialize};

use super::trajectory::{FollowOptions, follow_path};
use super::{
    AnalysisError, Arm, Control, MAX_IK_STARTS, MAX_ORIENTATIONS, MAX_POSITIONS, MAX_STARTS,
    in_range, mean_se, par_map, rng_for,
};
use crate::error::Error;
use crate::model::robot::Robot;
use crate::solvers::ik::{Task, end_frame, solve_from_starts, solve_until};
use crate::solvers::manifold::{AscentOptions, TraceOptions, ascend_k, global_max_k};
use crate::solvers::sampling::{haar_rotation, reach_bound, uniform_ball};
use crate::spatial::frame::Frame;

/// Parameters of [`workspace`].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WorkspaceConfig {
    /// Number of positions N.
    pub positions: usize,
    /// Orientations per position M.
    pub orientations: usize,
    /// Random IK starts per position, each followed by a K ascent on the position manifold
    /// (global 3D).
    pub position_starts: usize,
    /// Stop a position's search once the best K found (not above γ) has been reached again,
    /// within [`CONFIRM_TOLERANCE`], by this many ascents in all; 0 ascends every start. The
    /// multi-start search is a lower bound either way; see the module docs.
    #[serde(default = "default_confirmations")]
    pub confirmations: usize,
    /// Random IK starts per pose (6D).
    pub ik_starts: usize,
    /// γ: fault tolerant when K > γ (paper: 0.2).
    pub threshold: f64,
    /// R_max; `None` for [`reach_bound`].
    pub radius: Option<f64>,
    /// Run the global mode.
    pub global: bool,
    /// Run the local mode.
    pub local: bool,
    /// Seed.
    pub seed: u64,
    /// Path following of the local mode.
    pub follow: FollowOptions,
}

/// Ascents ending within this of the best K found reach the same maximum, as far as the
/// search's stopping rule is concerned ([`WorkspaceConfig::confirmations`]).
pub const CONFIRM_TOLERANCE: f64 = 1e-4;

fn default_confirmations() -> usize {
    8
}

impl Default for WorkspaceConfig {
    fn default() -> Self {
        Self {
            positions: 200,
            orientations: 8,
            position_starts: 32,
            confirmations: default_confirmations(),
            ik_starts: 6,
            threshold: 0.2,
            radius: None,
            global: true,
            local: true,
            seed: 1,
            follow: FollowOptions {
                substep_m: 0.1,
                substep_rad: 0.1,
                ascent_per_substep: 2,
            },
        }
    }
}

impl WorkspaceConfig {
    /// Checks the sizes: 1 to [`MAX_POSITIONS`] positions, 1 to [`MAX_ORIENTATIONS`]
    /// orientations, 1 to [`MAX_IK_STARTS`] IK starts, 1 to [`MAX_STARTS`] position starts and at
    /// most as many confirmations, a finite γ ≥ 0 and 0 < R_max ≤ 1000 m.
    pub fn check(&self) -> Result<(), Error> {
        in_range("positions", self.positions, 1, MAX_POSITIONS)?;
        in_range("orientations", self.orientations, 1, MAX_ORIENTATIONS)?;
        in_range("ik_starts", self.ik_starts, 1, MAX_IK_STARTS)?;
        in_range("position_starts", self.position_starts, 1, MAX_STARTS)?;
        in_range("confirmations", self.confirmations, 0, MAX_STARTS)?;
        if !self.threshold.is_finite() {
            return Err(Error::invalid("threshold", "must be a finite number"));
        }
        if self.threshold < 0.0 {
            return Err(Error::invalid("threshold", "must be ≥ 0"));
        }
        if let Some(r) = self.radius
            && !(r > 0.0 && r <= 1e3)
        {
            return Err(Error::invalid("radius", "must lie in (0, 1000] m"));
        }
        Ok(())
    }
}

/// What was found at one position.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PositionSample {
    /// Position, m.
    pub position: [f64; 3],
    /// The position is reachable.
    pub reach3: bool,
    /// Largest K found over configurations at the position (global mode; 0 if not run).
    pub k3_global: f64,
    /// K of the local mode at the position (position-only path; 0 if lost or not run).
    pub k3_local: f64,
    /// Fraction of the M orientations reachable.
    pub orient_reach: f64,
    /// Fraction of the M orientations fault tolerant, global mode.
    pub orient_ft_global: f64,
    /// Fraction of the M orientations fault tolerant, local mode.
    pub orient_ft_local: f64,
}

/// An estimate with its standard error, in percent.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Estimate {
    /// Estimate, %.
    pub percent: f64,
    /// Standard error, %.
    pub se: f64,
}

impl Estimate {
    fn of(xs: &[f64]) -> Self {
        let (m, s) = mean_se(xs);
        Self {
            percent: 100.0 * m,
            se: 100.0 * s,
        }
    }
}

/// The Table IV quantities from a set of samples.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct WorkspaceSummary {
    /// Positions used.
    pub positions: usize,
    /// Reachable 3D volume / ball (paper: 100 %).
    pub reach3: Estimate,
    /// Reachable 6D volume / (ball·π²) (paper: 49 %).
    pub reach6: Estimate,
    /// Fault-tolerant 3D volume, global (paper: 78 %): the position-manifold search or any
    /// fault-tolerant sampled orientation.
    pub ft3_global: Option<Estimate>,
    /// Fault-tolerant 6D volume, global (paper: 10 %).
    pub ft6_global: Option<Estimate>,
    /// Fault-tolerant 3D volume, local, position-only path (paper: 63 %).
    pub ft3_local: Option<Estimate>,
    /// Fault-tolerant 6D volume, local (paper: 1.3 %).
    pub ft6_local: Option<Estimate>,
    /// 3D volume with at least one of the M sampled orientations fault tolerant, global.
    pub ft3_global_sampled: Option<Estimate>,
    /// The same for the local mode.
    pub ft3_local_sampled: Option<Estimate>,
}

/// Result of [`workspace`].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct WorkspaceResult {
    /// R_max used, m.
    pub radius: f64,
    /// γ.
    pub threshold: f64,
    /// Orientations per position.
    pub orientations: usize,
    /// Estimates from all samples.
    pub summary: WorkspaceSummary,
    /// Estimates from the first N/8, N/4, N/2 and N positions (convergence).
    pub convergence: Vec<WorkspaceSummary>,
    /// Every position, in sample order.
    pub samples: Vec<PositionSample>,
}

impl WorkspaceResult {
    /// Every position as CSV (`ftarm workspace --csv`), the orientation fractions in percent.
    pub fn to_csv(&self) -> String {
        use std::fmt::Write as _;
        let mut s = String::from(
            "x,y,z,reach3,k3_global,k3_local,orient_reach_pct,orient_ft_global_pct,orient_ft_local_pct\n",
        );
        for p in &self.samples {
            let _ = writeln!(
                s,
                "{:.5},{:.5},{:.5},{},{:.6},{:.6},{:.3},{:.3},{:.3}",
                p.position[0],
                p.position[1],
                p.position[2],
                u8::from(p.reach3),
                p.k3_global,
                p.k3_local,
                100.0 * p.orient_reach,
                100.0 * p.orient_ft_global,
                100.0 * p.orient_ft_local
            );
        }
        s
    }
}

/// The position of sample `i` of a run seeded with `seed` in the ball of `radius` about the
/// origin of DH frame 0 (the first draws of its pose generator, as [`workspace`] draws them).
pub(crate) fn sample_position(robot: &Robot, seed: u64, radius: f64, i: usize) -> [f64; 3] {
    let mut rng_pose = rng_for(seed, 0x3D, i as u64);
    (robot.base().translation + uniform_ball(radius, &mut rng_pose)).into()
}

/// The summary of `samples` under `config`.
pub(crate) fn summarize(samples: &[PositionSample], config: &WorkspaceConfig) -> WorkspaceSummary {
    let g = config.threshold;
    let col = |f: &dyn Fn(&PositionSample) -> f64| samples.iter().map(f).collect::<Vec<_>>();
    let ind = |b: bool| if b { 1.0 } else { 0.0 };
    let opt = |on: bool, f: &dyn Fn(&PositionSample) -> f64| on.then(|| Estimate::of(&col(f)));
    WorkspaceSummary {
        positions: samples.len(),
        reach3: Estimate::of(&col(&|s| ind(s.reach3))),
        reach6: Estimate::of(&col(&|s| s.orient_reach)),
        ft3_global: opt(config.global, &|s| {
            ind(s.k3_global > g || s.orient_ft_global > 0.0)
        }),
        ft6_global: opt(config.global, &|s| s.orient_ft_global),
        ft3_local: opt(config.local, &|s| ind(s.k3_local > g)),
        ft6_local: opt(config.local, &|s| s.orient_ft_local),
        ft3_global_sampled: opt(config.global, &|s| ind(s.orient_ft_global > 0.0)),
        ft3_local_sampled: opt(config.local, &|s| ind(s.orient_ft_local > 0.0)),
    }
}

/// What was found for one pose.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(from = "u8", into = "u8")]
pub struct PoseOutcome {
    /// Pose IK succeeded (or the local path reached it).
    pub reachable: bool,
    /// Fault tolerant in the global mode: the largest K over its self-motion loops > γ.
    pub ft_global: bool,
    /// Fault tolerant in the local mode: K after following the path from the design > γ.
    pub ft_local: bool,
}

/// One byte in partial files: bit 0 reachable, bit 1 global, bit 2 local.
impl From<PoseOutcome> for u8 {
    fn from(o: PoseOutcome) -> Self {
        u8::from(o.reachable) | u8::from(o.ft_global) << 1 | u8::from(o.ft_local) << 2
    }
}

impl From<u8> for PoseOutcome {
    fn from(b: u8) -> Self {
        Self {
            reachable: b & 1 != 0,
            ft_global: b & 2 != 0,
            ft_local: b & 4 != 0,
        }
    }
}

/// Evaluates the pose `task` (6D): IK from `seeds` and `config.ik_starts` random starts drawn
/// from `rng`; the local mode follows the straight path from the design configuration (end
/// pose `home`); the global mode traces every self-motion loop found.
pub(crate) fn pose_outcome(
    arm: &Arm,
    design: &[f64],
    home: &Frame,
    task: &Task,
    seeds: &[Vec<f64>],
    config: &WorkspaceConfig,
    rng: &mut impl rand::Rng,
) -> PoseOutcome {
    let g = config.threshold;
    let mut out = PoseOutcome {
        reachable: false,
        ft_global: false,
        ft_local: false,
    };
    let mut sols = solve_from_starts(arm, task, seeds, config.ik_starts, rng, 1e-3);
    if config.local
        && let Some((th, k)) = follow_path(arm, design, &Task::Pose(*home), task, config.follow)
    {
        out.ft_local = k > g;
        sols.insert(0, th);
    }
    if sols.is_empty() {
        return out;
    }
    out.reachable = true;
    out.ft_global = config.global
        && global_max_k(arm, task, &sols, TraceOptions::default(), Some(g))
            .is_some_and(|(k, _)| k > g);
    out
}

/// The best K of a multi-start search and how many ascents have reached it (within
/// [`CONFIRM_TOLERANCE`]).
#[derive(Debug, Default)]
struct Confirmed {
    k: f64,
    hits: usize,
}

impl Confirmed {
    /// Counts an ascent that ended at `k`.
    fn add(&mut self, k: f64) {
        if self.hits == 0 || k > self.k + CONFIRM_TOLERANCE {
            *self = Self { k, hits: 1 };
        } else if k >= self.k - CONFIRM_TOLERANCE {
            self.k = self.k.max(k);
            self.hits += 1;
        }
    }
}

/// Evaluates position `i`.
fn sample(
    arm: &Arm,
    design: &[f64],
    config: &WorkspaceConfig,
    radius: f64,
    i: usize,
) -> PositionSample {
    let g = config.threshold;
    // Poses and IK starts use separate generators, so the sampled poses do not depend on
    // the number of starts.
    let mut rng_pose = rng_for(config.seed, 0x3D, i as u64);
    let mut rng = rng_for(config.seed, 0x1C, i as u64);
    // The ball is about the origin of DH frame 0 (the world origin unless the robot has a
    // base frame), where `reach_bound` holds.
    let p = arm.robot.base().translation + uniform_ball(radius, &mut rng_pose);
    let home = end_frame(&arm.robot, design);
    let pos_task = Task::Position(p);
    // The local mode's solution first, then the IK solutions in start order, each ascended as
    // soon as it is found; the search stops once a K above γ is found and the two solutions
    // that seed the pose IK are known: the single full search's k3_global, reach3 and seeds
    // exactly (its ascents stop at the same solution), without the IK of the later starts.
    let mut sols3: Vec<Vec<f64>> = Vec::new();
    let mut k3_local = 0.0;
    if config.local
        && let Some((th, k)) = follow_path(
            arm,
            design,
            &Task::Position(home.translation),
            &pos_task,
            config.follow,
        )
    {
        k3_local = k;
        sols3.push(th);
    }
    let mut k3_global = 0.0_f64;
    let mut ascended = 0;
    let mut best = Confirmed::default();
    let mut ascend_new = |sols: &[Vec<f64>]| {
        while config.global && ascended < sols.len() && k3_global <= g {
            let a = ascend_k(
                arm,
                Some(&pos_task),
                sols[ascended].clone(),
                AscentOptions::default(),
                Some(g),
            );
            k3_global = k3_global.max(a.k);
            best.add(a.k);
            ascended += 1;
        }
        let settled = k3_global > g
            || !config.global
            || (config.confirmations > 0 && best.hits >= config.confirmations);
        !(settled && sols.len() >= 2)
    };
    if ascend_new(&sols3) {
        let rng = &mut rng;
        solve_until(
            arm,
            &pos_task,
            &[],
            config.position_starts,
            rng,
            1e-3,
            &mut sols3,
            ascend_new,
        );
    }
    let reach3 = !sols3.is_empty();
    let m = config.orientations.max(1);
    let (mut reach, mut ftg, mut ftl) = (0_usize, 0_usize, 0_usize);
    let seeds: Vec<Vec<f64>> = sols3.iter().take(2).cloned().collect();
    for _ in 0..m {
        let q = haar_rotation(&mut rng_pose);
        let task = Task::Pose(Frame {
            rotation: q,
            translation: p,
        });
        let o = pose_outcome(arm, design, &home, &task, &seeds, config, &mut rng);
        reach += usize::from(o.reachable);
        ftg += usize::from(o.ft_global);
        ftl += usize::from(o.ft_local);
    }
    let frac = |c: usize| c as f64 / m as f64;
    PositionSample {
        position: [p.x, p.y, p.z],
        reach3,
        k3_global,
        k3_local,
        orient_reach: frac(reach),
        orient_ft_global: frac(ftg),
        orient_ft_local: frac(ftl),
    }
}

/// The positions `range` of the study (the units of a shard, [`crate::study::shard`]): position i
/// draws from its own generators whatever the range, so they are the single run's samples.
pub fn workspace_samples(
    robot: &Robot,
    design: &[f64],
    config: &WorkspaceConfig,
    range: Range<usize>,
    control: Control<'_>,
) -> Result<Vec<PositionSample>, AnalysisError> {
    config.check()?;
    robot.check_theta(design, "design configuration")?;
    let arm = Arm::new(robot.clone());
    let radius = config.radius.unwrap_or_else(|| reach_bound(robot));
    let start = range.start;
    par_map(range.len(), control, |i| {
        sample(&arm, design, config, radius, start + i)
    })
}

/// The result of `samples` (in sample order): the summary, the convergence rows and the
/// samples themselves.
pub fn workspace_result(
    robot: &Robot,
    config: &WorkspaceConfig,
    samples: Vec<PositionSample>,
) -> WorkspaceResult {
    let radius = config.radius.unwrap_or_else(|| reach_bound(robot));
    let n = samples.len();
    let mut convergence = Vec::new();
    for d in [8, 4, 2, 1] {
        let k = n / d;
        if k >= 2 {
            convergence.push(summarize(&samples[..k], config));
        }
    }
    WorkspaceResult {
        radius,
        threshold: config.threshold,
        orientations: config.orientations,
        summary: summarize(&samples, config),
        convergence,
        samples,
    }
}

/// Runs the Monte Carlo estimate for `robot` with design configuration `design` (rad).
pub fn workspace(
    robot: &Robot,
    design: &[f64],
    config: &WorkspaceConfig,
    control: Control<'_>,
) -> Result<WorkspaceResult, AnalysisError> {
    let samples = workspace_samples(robot, design, config, 0..config.positions, control)?;
    Ok(workspace_result(robot, config, samples))
}
