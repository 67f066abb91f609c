//! The fault-tolerant workspace on a 3-D grid (§IV.A; Figs. 5, 6 and 8 in 3-D): on the cube
//! [−R_max, R_max]³ about the origin of DH frame 0, cut into N³ cells, the percentage of the
//! orientation volume (π²) that is reachable and fault tolerant (K > γ, global or local mode
//! as in [`super::workspace`]) at each cell centre inside the ball of radius R_max, estimated
//! from M Haar-uniform orientations per cell — the slices of [`super::slice`] stacked into a
//! volume.
//!
//! Each (cell, orientation) pose is one unit of a resumable [`Job`], cells visited in
//! coarse-to-fine 3-D grid order (`coarse_to_fine_grid_3d`), so a partial volume is a coarser
//! grid of the same cube. Pose j of the cell of flat index f (its index in the full N³ grid)
//! draws from `rng_for(seed, 0x7A, f·M + j)` (the orientation) and `rng_for(seed, 0x7B, …)`
//! (the IK starts), so a cell's values depend neither on the order nor on the shard.

use std::fmt::Write as _;
use std::ops::Range;

use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

use super::slice::SliceQuantity;
use super::trajectory::FollowOptions;
use super::workspace::{PoseOutcome, WorkspaceConfig, pose_outcome};
use super::{AnalysisError, Arm, Control, MAX_IK_STARTS, MAX_ORIENTATIONS, in_range, rng_for};
use crate::error::Error;
use crate::job::pose_grid::{PoseGridJob, from_outcomes, outcomes_of, run_all};
use crate::job::{Job, coarse_to_fine_grid_3d, grid_ancestor_3d};
use crate::model::robot::Robot;
use crate::solvers::ik::{Task, end_frame};
use crate::solvers::sampling::{haar_rotation, reach_bound};
use crate::spatial::frame::Frame;

/// Parameters of a 3-D grid of the workspace.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct VolumeConfig {
    /// Cells per side N of the cube [−R_max, R_max]³ about the origin of DH frame 0.
    pub resolution: usize,
    /// Orientations M per cell, Haar-uniform.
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

impl Default for VolumeConfig {
    fn default() -> Self {
        let w = WorkspaceConfig::default();
        Self {
            resolution: 12,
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

impl VolumeConfig {
    /// Checks the sizes: 2 ≤ resolution ≤ 64, 1 ≤ orientations ≤ [`MAX_ORIENTATIONS`], 1 to
    /// [`MAX_IK_STARTS`] IK starts, a finite threshold, a positive finite radius.
    pub fn check(&self) -> Result<(), Error> {
        if !(2..=64).contains(&self.resolution) {
            return Err(Error::invalid("resolution", "must be between 2 and 64"));
        }
        in_range("orientations", self.orientations, 1, MAX_ORIENTATIONS)?;
        in_range("ik_starts", self.ik_starts, 1, MAX_IK_STARTS)?;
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

/// One cell of a volume (only cells whose centre is inside the ball are stored).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct VolumeCell {
    /// (i_x, i_y, i_z): the cell's column along x, y and z, 0 ≤ i < N.
    pub index: [usize; 3],
    /// The cell centre in the world, m.
    pub position: [f64; 3],
    /// Orientations evaluated so far.
    pub evaluated: usize,
    /// Of those, reachable.
    pub reachable: usize,
    /// Of those, fault tolerant in the global mode.
    pub ft_global: usize,
    /// Of those, fault tolerant in the local mode.
    pub ft_local: usize,
}

impl VolumeCell {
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

    /// The cell's index in the full N³ grid: (i_z·N + i_y)·N + i_x.
    pub fn flat_index(&self, resolution: usize) -> usize {
        let [i, j, k] = self.index;
        (k * resolution + j) * resolution + i
    }
}

/// A volume, complete or partial.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct VolumeResult {
    /// Cells per side N.
    pub resolution: usize,
    /// R_max, m.
    pub radius: f64,
    /// Centre of the cube and the ball in the world (the origin of DH frame 0), m.
    pub centre: [f64; 3],
    /// Orientations per cell.
    pub orientations: usize,
    /// γ.
    pub threshold: f64,
    /// Global mode run.
    pub global: bool,
    /// Local mode run.
    pub local: bool,
    /// The cells inside the ball, by flat index ([`VolumeCell::flat_index`]) ascending.
    pub cells: Vec<VolumeCell>,
}

impl VolumeResult {
    /// Side length of a cell, m.
    pub fn cell_size(&self) -> f64 {
        2.0 * self.radius / self.resolution as f64
    }

    /// The height of layer `k` above the centre, m.
    pub fn layer_z(&self, k: usize) -> f64 {
        -self.radius + (k as f64 + 0.5) * self.cell_size()
    }

    /// Whether the cell's orientations are all done.
    pub fn complete(&self, cell: &VolumeCell) -> bool {
        cell.evaluated >= self.orientations.max(1)
    }

    /// Whether `quantity`'s mode ran.
    pub fn has(&self, quantity: SliceQuantity) -> bool {
        match quantity {
            SliceQuantity::Reachable => true,
            SliceQuantity::FaultTolerantGlobal => self.global,
            SliceQuantity::FaultTolerantLocal => self.local,
        }
    }

    /// Mean of `quantity` over the completed cells, % (the grid's share of the orientation
    /// volume over the ball), and the number of those cells.
    pub fn mean(&self, quantity: SliceQuantity) -> (f64, usize) {
        let vals: Vec<f64> = self
            .cells
            .iter()
            .filter(|c| self.complete(c))
            .filter_map(|c| c.percent(quantity))
            .collect();
        let n = vals.len();
        (vals.iter().sum::<f64>() / n.max(1) as f64, n)
    }

    /// `quantity` for every stored cell, a cell not yet complete taking the value of its
    /// nearest complete coarse-grid ancestor (`grid_ancestor_3d` at spacing 2^k for the
    /// smallest such k); `None` when there is none. The second value says whether the
    /// cell's own orientations are all done.
    pub fn filled(&self, quantity: SliceQuantity) -> Vec<Option<(f64, bool)>> {
        let n = self.resolution;
        let mut at = vec![usize::MAX; n * n * n];
        for (i, c) in self.cells.iter().enumerate() {
            at[c.flat_index(n)] = i;
        }
        let top = n.next_power_of_two();
        self.cells
            .iter()
            .map(|cell| {
                if self.complete(cell) {
                    return cell.percent(quantity).map(|p| (p, true));
                }
                let mut s = 1;
                while s <= top {
                    let a = at[grid_ancestor_3d([n; 3], cell.index, s)];
                    if let Some(a) = self.cells.get(a)
                        && self.complete(a)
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

    /// Every stored cell as CSV: i, j, k (the cell's index along x, y, z), x, y, z (world,
    /// m), orientations evaluated, and the reachable, global and local fault-tolerant
    /// percentages (empty where not computed or the mode did not run).
    pub fn to_csv(&self) -> String {
        let mut s = String::from("i,j,k,x,y,z,orientations,reach_pct,ft_global_pct,ft_local_pct\n");
        let pct = |c: &VolumeCell, q: SliceQuantity| {
            if self.has(q) {
                c.percent(q).map_or_else(String::new, |p| format!("{p:.3}"))
            } else {
                String::new()
            }
        };
        for c in &self.cells {
            let _ = writeln!(
                s,
                "{},{},{},{:.5},{:.5},{:.5},{},{},{},{}",
                c.index[0],
                c.index[1],
                c.index[2],
                c.position[0],
                c.position[1],
                c.position[2],
                c.evaluated,
                pct(c, SliceQuantity::Reachable),
                pct(c, SliceQuantity::FaultTolerantGlobal),
                pct(c, SliceQuantity::FaultTolerantLocal),
            );
        }
        s
    }
}

/// A volume as a resumable [`Job`]: one pose per unit.
#[derive(Debug)]
pub struct VolumeJob {
    arm: Arm,
    design: Vec<f64>,
    home: Frame,
    config: VolumeConfig,
    workspace: WorkspaceConfig,
    result: VolumeResult,
    /// Indices into `result.cells`, in coarse-to-fine order.
    order: Vec<usize>,
    done: usize,
}

impl VolumeJob {
    /// Prepares the volume of `robot` with design configuration `design` (rad).
    pub fn new(
        robot: &Robot,
        design: &[f64],
        config: &VolumeConfig,
    ) -> Result<Self, AnalysisError> {
        config.check()?;
        robot.check_theta(design, "design configuration")?;
        let radius = config.radius.unwrap_or_else(|| reach_bound(robot));
        let n = config.resolution;
        let h = 2.0 * radius / n as f64;
        let centre = robot.base().translation;
        let coord = |i: usize| -radius + (i as f64 + 0.5) * h;
        let mut at = vec![usize::MAX; n * n * n];
        let mut cells = Vec::new();
        for (f, slot) in at.iter_mut().enumerate() {
            let index = [f % n, (f / n) % n, f / (n * n)];
            let p = Vector3::new(coord(index[0]), coord(index[1]), coord(index[2]));
            if p.norm() <= radius {
                *slot = cells.len();
                cells.push(VolumeCell {
                    index,
                    position: (centre + p).into(),
                    evaluated: 0,
                    reachable: 0,
                    ft_global: 0,
                    ft_local: 0,
                });
            }
        }
        let order = coarse_to_fine_grid_3d([n; 3])
            .into_iter()
            .filter_map(|f| (at[f] != usize::MAX).then_some(at[f]))
            .collect();
        Ok(Self {
            arm: Arm::new(robot.clone()),
            design: design.to_vec(),
            home: end_frame(robot, design),
            workspace: config.workspace(),
            result: VolumeResult {
                resolution: n,
                radius,
                centre: centre.into(),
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

    /// Unit `k`: the cell (index into the stored cells) and the orientation index.
    fn unit(&self, k: usize) -> (usize, usize) {
        let m = self.config.orientations;
        (self.order[k / m], k % m)
    }

    /// Evaluates unit `k`.
    fn evaluate(&self, k: usize) -> PoseOutcome {
        let (cell, j) = self.unit(k);
        let c = &self.result.cells[cell];
        let flat = c.flat_index(self.config.resolution);
        let index = (flat * self.config.orientations + j) as u64;
        let mut rng_pose = rng_for(self.config.seed, 0x7A, index);
        let mut rng = rng_for(self.config.seed, 0x7B, index);
        let task = Task::Pose(Frame {
            rotation: haar_rotation(&mut rng_pose),
            translation: Vector3::from(c.position),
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

    /// The volume so far.
    pub fn result(&self) -> &VolumeResult {
        &self.result
    }

    /// `quantity` per stored cell, incomplete cells filled from their coarse-grid ancestors
    /// ([`VolumeResult::filled`]).
    pub fn filled(&self, quantity: SliceQuantity) -> Vec<Option<(f64, bool)>> {
        self.result.filled(quantity)
    }
}

impl Job for VolumeJob {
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

impl PoseGridJob for VolumeJob {
    type Output = VolumeResult;
    type Outcome = PoseOutcome;

    fn evaluate(&self, k: usize) -> PoseOutcome {
        self.evaluate(k)
    }

    fn record(&mut self, k: usize, o: PoseOutcome) {
        self.record(k, o);
    }

    fn into_output(mut self) -> VolumeResult {
        self.done = self.total();
        self.result
    }
}

/// The whole volume, its poses evaluated in parallel (`par_map`); the same result as stepping
/// a [`VolumeJob`] to the end.
pub fn volume(
    robot: &Robot,
    design: &[f64],
    config: &VolumeConfig,
    control: Control<'_>,
) -> Result<VolumeResult, AnalysisError> {
    run_all(VolumeJob::new(robot, design, config)?, control)
}

/// The poses `range` of the volume (its units in [`VolumeJob`] order: the units of a shard,
/// [`crate::study::shard`]); the single run's outcomes, each pose seeded by its cell and orientation.
pub fn volume_outcomes(
    robot: &Robot,
    design: &[f64],
    config: &VolumeConfig,
    range: Range<usize>,
    control: Control<'_>,
) -> Result<Vec<PoseOutcome>, AnalysisError> {
    outcomes_of(&VolumeJob::new(robot, design, config)?, range, control)
}

/// The units of the volume: its poses inside the ball.
pub fn volume_units(
    robot: &Robot,
    design: &[f64],
    config: &VolumeConfig,
) -> Result<usize, AnalysisError> {
    Ok(VolumeJob::new(robot, design, config)?.total())
}

/// The volume of the pose outcomes `outcomes` (one per unit, `None` for a pose not computed:
/// its cell stays incomplete).
pub fn volume_result(
    robot: &Robot,
    design: &[f64],
    config: &VolumeConfig,
    outcomes: &[Option<PoseOutcome>],
) -> Result<VolumeResult, AnalysisError> {
    from_outcomes(VolumeJob::new(robot, design, config)?, outcomes)
}

/// The empty volume (no pose evaluated) of `robot` under `config`: the cells and their
/// positions, for reading a volume back from its CSV.
pub(crate) fn empty_volume(
    robot: &Robot,
    design: &[f64],
    config: &VolumeConfig,
) -> Result<VolumeResult, AnalysisError> {
    Ok(VolumeJob::new(robot, design, config)?.result)
}
