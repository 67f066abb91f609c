//! Workspace slices (Figs. 5, 6 and 8): on a square grid of positions in a plane through the
//! workspace, the percentage of the orientation volume that is reachable and fault tolerant
//! (K > γ, global or local mode as in [`super::workspace`]), estimated from M Haar-uniform
//! orientations per position.
//!
//! Each (position, orientation) pose is one unit of a resumable [`Job`]; positions are visited
//! in coarse-to-fine grid order (`coarse_to_fine_grid`), so a partial slice is a coarser
//! slice of the same plane, which [`SliceResult::filled`] draws by giving each cell not yet
//! computed the value of its nearest computed coarse-grid ancestor.

use std::fmt::Write as _;

use nalgebra::Vector3;
use std::ops::Range;

use serde::{Deserialize, Serialize};

use super::trajectory::FollowOptions;
use super::workspace::{PoseOutcome, WorkspaceConfig, pose_outcome};
use super::{AnalysisError, Arm, Control, MAX_IK_STARTS, MAX_ORIENTATIONS, in_range, rng_for};
use crate::error::Error;
use crate::job::pose_grid::{PoseGridJob, from_outcomes, outcomes_of, run_all};
use crate::job::{Job, coarse_to_fine_grid, grid_ancestor};
use crate::model::robot::Robot;
use crate::solvers::ik::{Task, end_frame};
use crate::solvers::sampling::{haar_rotation, reach_bound};
use crate::spatial::frame::Frame;

/// The plane of a slice, named by the two axes it spans.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Plane {
    /// The x–y plane at z = offset (Fig. 5's view from above).
    Xy,
    /// The x–z plane at y = offset (Fig. 6's vertical slice).
    Xz,
    /// The y–z plane at x = offset.
    Yz,
}

impl Plane {
    /// Every plane.
    pub const ALL: [Self; 3] = [Self::Xy, Self::Xz, Self::Yz];

    /// The indices of the two in-plane axes and of the normal axis.
    pub fn axes(self) -> (usize, usize, usize) {
        match self {
            Self::Xy => (0, 1, 2),
            Self::Xz => (0, 2, 1),
            Self::Yz => (1, 2, 0),
        }
    }

    /// "x–y", "x–z" or "y–z".
    pub fn label(self) -> &'static str {
        match self {
            Self::Xy => "x–y",
            Self::Xz => "x–z",
            Self::Yz => "y–z",
        }
    }

    /// Name of axis `i` (0, 1, 2 → x, y, z).
    pub fn axis_name(i: usize) -> char {
        ['x', 'y', 'z'][i.min(2)]
    }
}

/// Parameters of a slice.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SliceConfig {
    /// The plane.
    pub plane: Plane,
    /// Its distance from the origin of DH frame 0 (the world origin unless the robot has a base
    /// frame) along the normal axis, m.
    pub offset: f64,
    /// Cells per side of the square grid covering [−R_max, R_max]².
    pub resolution: usize,
    /// Orientations M per position, Haar-uniform.
    pub orientations: usize,
    /// Random IK starts per pose.
    pub ik_starts: usize,
    /// γ: fault tolerant when K > γ.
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

impl Default for SliceConfig {
    fn default() -> Self {
        let w = WorkspaceConfig::default();
        Self {
            plane: Plane::Xz,
            offset: 0.0,
            resolution: 24,
            orientations: w.orientations,
            ik_starts: w.ik_starts,
            threshold: w.threshold,
            radius: None,
            global: true,
            local: true,
            seed: 1,
            follow: w.follow,
        }
    }
}

impl SliceConfig {
    /// Checks the sizes: 2 ≤ resolution ≤ 256, 1 ≤ orientations ≤ [`MAX_ORIENTATIONS`], 1 to
    /// [`MAX_IK_STARTS`] IK starts, a finite offset and threshold, a positive finite radius.
    pub fn check(&self) -> Result<(), Error> {
        if !(2..=256).contains(&self.resolution) {
            return Err(Error::invalid("resolution", "must be between 2 and 256"));
        }
        in_range("orientations", self.orientations, 1, MAX_ORIENTATIONS)?;
        in_range("ik_starts", self.ik_starts, 1, MAX_IK_STARTS)?;
        if !self.offset.is_finite() {
            return Err(Error::invalid("offset", "must be a finite number"));
        }
        if !self.threshold.is_finite() {
            return Err(Error::invalid("threshold", "must be a finite number"));
        }
        if let Some(r) = self.radius
            && !(r.is_finite() && r > 0.0)
        {
            return Err(Error::invalid("radius", "must be a positive number"));
        }
        Ok(())
    }

    fn workspace(&self) -> WorkspaceConfig {
        WorkspaceConfig {
            orientations: self.orientations,
            ik_starts: self.ik_starts,
            threshold: self.threshold,
            radius: self.radius,
            global: self.global,
            local: self.local,
            seed: self.seed,
            follow: self.follow,
            ..WorkspaceConfig::default()
        }
    }
}

/// One cell of a slice.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SliceCell {
    /// In-plane coordinates of the cell centre (first and second axis of the plane), m.
    pub u: f64,
    /// See `u`.
    pub v: f64,
    /// The position, m.
    pub position: [f64; 3],
    /// Inside the ball of radius R_max (cells outside are not computed).
    pub inside: bool,
    /// Orientations evaluated so far.
    pub evaluated: usize,
    /// Of those, reachable.
    pub reachable: usize,
    /// Of those, fault tolerant in the global mode.
    pub ft_global: usize,
    /// Of those, fault tolerant in the local mode.
    pub ft_local: usize,
}

/// The quantity a slice shows.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SliceQuantity {
    /// Reachable orientation volume, % of π².
    Reachable,
    /// Fault-tolerant orientation volume, global mode, %.
    FaultTolerantGlobal,
    /// Fault-tolerant orientation volume, local mode, %.
    FaultTolerantLocal,
}

impl SliceQuantity {
    /// Every quantity.
    pub const ALL: [Self; 3] = [
        Self::Reachable,
        Self::FaultTolerantGlobal,
        Self::FaultTolerantLocal,
    ];

    /// A short label.
    pub fn label(self) -> &'static str {
        match self {
            Self::Reachable => "reachable",
            Self::FaultTolerantGlobal => "fault tolerant, global",
            Self::FaultTolerantLocal => "fault tolerant, local",
        }
    }
}

impl SliceCell {
    /// `quantity` in percent of the orientations evaluated; `None` before the first.
    pub fn percent(&self, quantity: SliceQuantity) -> Option<f64> {
        if self.evaluated == 0 {
            return None;
        }
        let count = match quantity {
            SliceQuantity::Reachable => self.reachable,
            SliceQuantity::FaultTolerantGlobal => self.ft_global,
            SliceQuantity::FaultTolerantLocal => self.ft_local,
        };
        Some(100.0 * count as f64 / self.evaluated as f64)
    }
}

/// A slice, complete or partial.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SliceResult {
    /// The plane.
    pub plane: Plane,
    /// Offset along the normal axis, m.
    pub offset: f64,
    /// Cells per side.
    pub resolution: usize,
    /// R_max, m.
    pub radius: f64,
    /// Orientations per position.
    pub orientations: usize,
    /// γ.
    pub threshold: f64,
    /// Global mode run.
    pub global: bool,
    /// Local mode run.
    pub local: bool,
    /// Cells, row-major: row r has v = v_r (increasing), column c has u = u_c (increasing).
    pub cells: Vec<SliceCell>,
}

impl SliceResult {
    /// Side length of a cell, m.
    pub fn cell_size(&self) -> f64 {
        2.0 * self.radius / self.resolution as f64
    }

    /// `quantity` for every cell, cells not yet computed taking the value of their nearest
    /// computed coarse-grid ancestor (`grid_ancestor` at spacing 2^k for the smallest such
    /// k); `None` outside the ball or when nothing is
    /// computed yet. The second value says whether the cell's own orientations are all done.
    pub fn filled(&self, quantity: SliceQuantity) -> Vec<Option<(f64, bool)>> {
        let n = self.resolution;
        let m = self.orientations.max(1);
        let top = n.next_power_of_two();
        (0..n * n)
            .map(|i| {
                let cell = &self.cells[i];
                if !cell.inside {
                    return None;
                }
                if cell.evaluated >= m {
                    return cell.percent(quantity).map(|p| (p, true));
                }
                let (r, c) = (i / n, i % n);
                let mut s = 1;
                while s <= top {
                    let a = &self.cells[grid_ancestor(n, n, r, c, s)];
                    if a.inside
                        && a.evaluated >= m
                        && let Some(p) = a.percent(quantity)
                    {
                        return Some((p, false));
                    }
                    s *= 2;
                }
                None
            })
            .collect()
    }

    /// Mean of `quantity` over the completed cells inside the ball, % (the slice's share of
    /// the orientation volume), and the number of those cells.
    pub fn mean(&self, quantity: SliceQuantity) -> (f64, usize) {
        let m = self.orientations.max(1);
        let vals: Vec<f64> = self
            .cells
            .iter()
            .filter(|c| c.inside && c.evaluated >= m)
            .filter_map(|c| c.percent(quantity))
            .collect();
        let n = vals.len();
        (vals.iter().sum::<f64>() / n.max(1) as f64, n)
    }

    /// Every cell as CSV: u, v, x, y, z, inside, orientations evaluated, and the reachable,
    /// global and local fault-tolerant percentages (empty where not computed).
    pub fn to_csv(&self) -> String {
        let (a, b, _) = self.plane.axes();
        let mut s = format!(
            "u_{},v_{},x,y,z,inside,orientations,reach_pct,ft_global_pct,ft_local_pct\n",
            Plane::axis_name(a),
            Plane::axis_name(b)
        );
        let pct = |c: &SliceCell, q| c.percent(q).map_or_else(String::new, |p| format!("{p:.3}"));
        for c in &self.cells {
            let _ = writeln!(
                s,
                "{:.5},{:.5},{:.5},{:.5},{:.5},{},{},{},{},{}",
                c.u,
                c.v,
                c.position[0],
                c.position[1],
                c.position[2],
                u8::from(c.inside),
                c.evaluated,
                pct(c, SliceQuantity::Reachable),
                if self.global {
                    pct(c, SliceQuantity::FaultTolerantGlobal)
                } else {
                    String::new()
                },
                if self.local {
                    pct(c, SliceQuantity::FaultTolerantLocal)
                } else {
                    String::new()
                },
            );
        }
        s
    }
}

/// A slice as a resumable [`Job`]: one pose per unit.
#[derive(Debug)]
pub struct SliceJob {
    arm: Arm,
    design: Vec<f64>,
    home: Frame,
    config: SliceConfig,
    workspace: WorkspaceConfig,
    result: SliceResult,
    /// Cells inside the ball, in coarse-to-fine order.
    order: Vec<usize>,
    done: usize,
}

impl SliceJob {
    /// Prepares the slice of `robot` with design configuration `design` (rad).
    pub fn new(robot: &Robot, design: &[f64], config: &SliceConfig) -> Result<Self, AnalysisError> {
        config.check()?;
        robot.check_theta(design, "design configuration")?;
        let radius = config.radius.unwrap_or_else(|| reach_bound(robot));
        let n = config.resolution;
        let h = 2.0 * radius / n as f64;
        let (a, b, normal) = config.plane.axes();
        // Plane coordinates are about the origin of DH frame 0 (the world origin unless the
        // robot has a base frame); `position` is in the world.
        let centre = robot.base().translation;
        let cells: Vec<SliceCell> = (0..n * n)
            .map(|i| {
                let (r, c) = (i / n, i % n);
                let u = -radius + (c as f64 + 0.5) * h;
                let v = -radius + (r as f64 + 0.5) * h;
                let mut p = [0.0; 3];
                p[a] = u;
                p[b] = v;
                p[normal] = config.offset;
                SliceCell {
                    u,
                    v,
                    position: (centre + Vector3::from(p)).into(),
                    inside: Vector3::from(p).norm() <= radius,
                    evaluated: 0,
                    reachable: 0,
                    ft_global: 0,
                    ft_local: 0,
                }
            })
            .collect();
        let order = coarse_to_fine_grid(n, n)
            .into_iter()
            .filter(|&i| cells[i].inside)
            .collect();
        Ok(Self {
            arm: Arm::new(robot.clone()),
            design: design.to_vec(),
            home: end_frame(robot, design),
            workspace: config.workspace(),
            result: SliceResult {
                plane: config.plane,
                offset: config.offset,
                resolution: n,
                radius,
                orientations: config.orientations,
                threshold: config.threshold,
                global: config.global,
                local: config.local,
                cells,
            },
            config: config.clone(),
            order,
            done: 0,
        })
    }

    /// Unit `k`: the cell and the orientation index it evaluates.
    fn unit(&self, k: usize) -> (usize, usize) {
        let m = self.config.orientations;
        (self.order[k / m], k % m)
    }

    /// Evaluates unit `k`.
    fn evaluate(&self, k: usize) -> PoseOutcome {
        let (cell, j) = self.unit(k);
        let index = (cell * self.config.orientations + j) as u64;
        let mut rng_pose = rng_for(self.config.seed, 0x5A, index);
        let mut rng = rng_for(self.config.seed, 0x5B, index);
        let task = Task::Pose(Frame {
            rotation: haar_rotation(&mut rng_pose),
            translation: Vector3::from(self.result.cells[cell].position),
        });
        pose_outcome(
            &self.arm,
            &self.design,
            &self.home,
            &task,
            &[],
            &self.workspace,
            &mut rng,
        )
    }

    fn record(&mut self, k: usize, o: PoseOutcome) {
        let (cell, _) = self.unit(k);
        let c = &mut self.result.cells[cell];
        c.evaluated += 1;
        c.reachable += usize::from(o.reachable);
        c.ft_global += usize::from(o.ft_global);
        c.ft_local += usize::from(o.ft_local);
    }

    /// The slice so far.
    pub fn result(&self) -> &SliceResult {
        &self.result
    }
}

impl Job for SliceJob {
    fn total(&self) -> usize {
        self.order.len() * self.config.orientations
    }

    fn done(&self) -> usize {
        self.done
    }

    fn step(&mut self) -> bool {
        if self.done < self.total() {
            let o = self.evaluate(self.done);
            self.record(self.done, o);
            self.done += 1;
        }
        !self.finished()
    }
}

impl PoseGridJob for SliceJob {
    type Output = SliceResult;
    type Outcome = PoseOutcome;

    fn evaluate(&self, k: usize) -> PoseOutcome {
        self.evaluate(k)
    }

    fn record(&mut self, k: usize, o: PoseOutcome) {
        self.record(k, o);
    }

    fn into_output(mut self) -> SliceResult {
        self.done = self.total();
        self.result
    }
}

/// The whole slice, its poses evaluated in parallel (`par_map`); the same result as stepping
/// a [`SliceJob`] to the end.
pub fn slice(
    robot: &Robot,
    design: &[f64],
    config: &SliceConfig,
    control: Control<'_>,
) -> Result<SliceResult, AnalysisError> {
    run_all(SliceJob::new(robot, design, config)?, control)
}

/// The poses `range` of the slice (its units in [`SliceJob`] order: the units of a shard,
/// [`crate::study::shard`]); the single run's outcomes, each pose seeded by its cell and orientation.
pub fn slice_outcomes(
    robot: &Robot,
    design: &[f64],
    config: &SliceConfig,
    range: Range<usize>,
    control: Control<'_>,
) -> Result<Vec<PoseOutcome>, AnalysisError> {
    outcomes_of(&SliceJob::new(robot, design, config)?, range, control)
}

/// The units of the slice: its poses inside the ball.
pub fn slice_units(
    robot: &Robot,
    design: &[f64],
    config: &SliceConfig,
) -> Result<usize, AnalysisError> {
    Ok(SliceJob::new(robot, design, config)?.total())
}

/// The slice of the pose outcomes `outcomes` (one per unit, `None` for a pose not computed:
/// its cell stays incomplete).
pub fn slice_result(
    robot: &Robot,
    design: &[f64],
    config: &SliceConfig,
    outcomes: &[Option<PoseOutcome>],
) -> Result<SliceResult, AnalysisError> {
    from_outcomes(SliceJob::new(robot, design, config)?, outcomes)
}

/// The empty slice (no pose evaluated) of `robot` under `config`: its cells and their
/// positions, for reading a slice back from its CSV.
pub(crate) fn empty_slice(
    robot: &Robot,
    design: &[f64],
    config: &SliceConfig,
) -> Result<SliceResult, AnalysisError> {
    Ok(SliceJob::new(robot, design, config)?.result)
}
