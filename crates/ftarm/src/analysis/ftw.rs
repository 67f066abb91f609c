//! The failure-tolerant workspace (Hoover, Roberts, Maciejewski, Naik, Ben-Gharbia, T-ASE 2015;
//! Bader and Maciejewski, MMT 2020): with artificial limits Aᵢ = [aᵢ, bᵢ] ⊆ [lᵢ, uᵢ] respected
//! before a failure, **FTW(A) = W(A) ∩ ⋂_f ⋂_{φ ∈ A_f} W_f(φ)**, where W(A) = {x(θ) : θ ∈ A}
//! and W_f(φ) = {x(θ) : θ_f = φ, θⱼ ∈ [lⱼ, uⱼ] for j ≠ f} (the task point after joint f locks
//! at φ, the others free in their physical range).
//!
//! The task space is cut into cells (planar: N² cells over [−R, R]² about the base origin;
//! position: N³ over [−R, R]³; pose: the N³ cells × M Haar-uniform orientations, as in
//! Table IV), R the reach bound Σ√(a² + d²) + |tool|. Each cell centre x (each pose) is tested:
//!
//! 1. x ∈ W(A)? For a planar arm of three joints: joint s swept over A_s (the lock samples
//!    below), the other two solved in closed form inside A ([`Reduced2R`]), for each s.
//!    Elsewhere: certified IK from `ik_starts` starts drawn in A ([`reach_ik`]).
//! 2. For each joint f, x ∈ W_f(φ) for every φ ∈ A_f? φ is sampled at `lock_samples` equally
//!    spaced angles from a_f to b_f (both ends included). For the planar 3R, where the closed
//!    form gives a reach margin that moves with φ at most R_f per radian (R_f the reach of the
//!    links after joint f), every sample bracket
//!    is bisected until that Lipschitz bound proves the margin non-negative all over it, or a
//!    midpoint does not reach x (the critical angle found), to brackets of 10⁻⁹ rad
//!    (`refine`). Elsewhere the samples are IK-tested in order, each from the last sample's
//!    solution and then from `ik_starts` seeded starts in the physical limits.
//!
//! A cell's values depend only on the cell (its poses and IK starts are seeded by its flat
//! index), so the study is deterministic for any thread count and shardable.

use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

use super::{AnalysisError, Control, MAX_IK_STARTS, MAX_ORIENTATIONS, in_range, par_map, rng_for};
use crate::error::{Error, Result, shown};
use crate::kernel::{Chain, ChainEval};
use crate::model::robot::Robot;
use crate::solvers::FreeJoints;
use crate::solvers::Task;
use crate::solvers::reach_after_lock::{Interval, Reduced2R, physical_limits, reach_ik};
use crate::solvers::sampling::{haar_rotation, reach_bound};
use crate::spatial::frame::Frame;
use crate::task_space::TaskSpace;

/// The most cells per side of a planar grid.
pub const MAX_PLANAR_RESOLUTION: usize = 2048;
/// The most cells per side of a position or pose grid.
pub const MAX_SPATIAL_RESOLUTION: usize = 128;
/// The most lock angles sampled per joint.
pub const MAX_LOCK_SAMPLES: usize = 4096;
/// Slack when comparing artificial with physical limits, degrees.
const LIMIT_SLACK_DEG: f64 = 1e-9;
/// Golden-section steps of the search for a reaching angle of W(A) (the bracket shrinks by
/// 0.618 each).
const GOLDEN_STEPS: usize = 40;
/// The narrowest bracket the critical-angle bisection splits, rad (the margin is then known
/// to within R_f·10⁻⁹ m).
const MIN_BRACKET: f64 = 1e-9;
/// The most bisections per cell and joint; a cell not proven within them is not kept.
const MAX_BISECTIONS: usize = 20_000;

/// The parameters of an FTW study.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FtwConfig {
    /// The task x(θ).
    pub task: TaskSpace,
    /// The artificial limits [aᵢ, bᵢ] per joint, degrees.
    pub limits_deg: Vec<[f64; 2]>,
    /// Cells per side N.
    pub resolution: usize,
    /// Lock angles φ sampled per joint (both ends of A_f included).
    pub lock_samples: usize,
    /// Orientations per cell (pose task only).
    pub orientations: usize,
    /// Seeded IK starts per test where no closed form applies.
    pub ik_starts: usize,
    /// Search each close sample bracket for the critical lock angle (planar 3R).
    pub refine: bool,
    /// Seed of the orientations and IK starts.
    pub seed: u64,
}

impl FtwConfig {
    /// The defaults for `task` with limits `limits_deg`.
    pub fn new(task: TaskSpace, limits_deg: Vec<[f64; 2]>) -> Self {
        Self {
            task,
            limits_deg,
            resolution: if task == TaskSpace::Planar { 128 } else { 16 },
            lock_samples: 32,
            orientations: 8,
            ik_starts: 8,
            refine: true,
            seed: 1,
        }
    }

    /// Refuses what no run can use, naming the field: the task on this arm, a limit count
    /// other than n, a limit that is not finite, aᵢ > bᵢ, an A outside the physical limits (a
    /// continuous joint: a width above 360°), counts out of their bounds.
    pub fn check(&self, robot: &Robot) -> Result<()> {
        self.task.check(robot)?;
        let n = robot.dof();
        if self.limits_deg.len() != n {
            return Err(Error::invalid(
                "limits_deg",
                format!(
                    "expected {n} intervals (one per joint of '{}'), got {}",
                    robot.name(),
                    self.limits_deg.len()
                ),
            ));
        }
        for (i, (&[a, b], joint)) in self.limits_deg.iter().zip(robot.joints()).enumerate() {
            let what = format!("limits_deg[{}]", i + 1);
            if !a.is_finite() || !b.is_finite() {
                return Err(Error::invalid(
                    what,
                    format!(
                        "joint {}: limits must be finite, got {}:{}",
                        i + 1,
                        shown(a),
                        shown(b)
                    ),
                ));
            }
            if a > b {
                return Err(Error::invalid(
                    what,
                    format!(
                        "joint {}: a = {}° is above b = {}°",
                        i + 1,
                        shown(a),
                        shown(b)
                    ),
                ));
            }
            match joint.limits {
                Some([lo, hi]) => {
                    let (lo, hi) = (lo.to_degrees(), hi.to_degrees());
                    if a < lo - LIMIT_SLACK_DEG || b > hi + LIMIT_SLACK_DEG {
                        return Err(Error::invalid(
                            what,
                            format!(
                                "joint {}: [{}°, {}°] is outside the physical limits [{lo:.6}°, {hi:.6}°]",
                                i + 1,
                                shown(a),
                                shown(b)
                            ),
                        ));
                    }
                }
                None => {
                    if b - a > 360.0 + LIMIT_SLACK_DEG || a.abs() > 720.0 || b.abs() > 720.0 {
                        return Err(Error::invalid(
                            what,
                            format!(
                                "joint {} is continuous: [{}°, {}°] must span at most 360° within ±720°",
                                i + 1,
                                shown(a),
                                shown(b)
                            ),
                        ));
                    }
                }
            }
        }
        let max = if self.task == TaskSpace::Planar {
            MAX_PLANAR_RESOLUTION
        } else {
            MAX_SPATIAL_RESOLUTION
        };
        in_range("resolution", self.resolution, 2, max)?;
        in_range("lock_samples", self.lock_samples, 2, MAX_LOCK_SAMPLES)?;
        in_range("orientations", self.orientations, 1, MAX_ORIENTATIONS)?;
        in_range("ik_starts", self.ik_starts, 1, MAX_IK_STARTS)?;
        Ok(())
    }

    /// The artificial limits in radians.
    pub fn limits(&self) -> Vec<Interval> {
        self.limits_deg
            .iter()
            .map(|&[a, b]| [a.to_radians(), b.to_radians()])
            .collect()
    }

    /// Cells of the grid: N² (planar) or N³.
    pub fn cells(&self) -> usize {
        match self.task {
            TaskSpace::Planar => self.resolution.pow(2),
            _ => self.resolution.pow(3),
        }
    }

    /// Poses tested per cell: the orientations for a pose task, else 1.
    pub fn poses_per_cell(&self) -> usize {
        if self.task == TaskSpace::Pose {
            self.orientations
        } else {
            1
        }
    }
}

/// The outcome of one cell: of its poses (1, or the orientations of a pose task), how many
/// are in W(A), how many in FTW(A), and per joint how many of W(A)'s are lost to its failure.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FtwCell {
    /// Poses in W(A).
    pub reach: u32,
    /// Poses in FTW(A).
    pub ftw: u32,
    /// Per joint f: poses of W(A) outside ⋂_{φ ∈ A_f} W_f(φ).
    pub lost: Vec<u32>,
}

/// The grid: its centre, half-width R (m) and cells per side.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct FtwGrid {
    /// The base origin, the grid's centre (m).
    pub centre: [f64; 3],
    /// Half the side, R (m).
    pub half_width: f64,
    /// Cells per side.
    pub resolution: usize,
    /// 2 (planar) or 3.
    pub dims: usize,
}

impl FtwGrid {
    /// The grid of `robot` under `config`.
    pub fn new(robot: &Robot, config: &FtwConfig) -> Self {
        let c = robot.base().translation;
        Self {
            centre: [c.x, c.y, c.z],
            half_width: reach_bound(robot).max(1e-9),
            resolution: config.resolution,
            dims: if config.task == TaskSpace::Planar {
                2
            } else {
                3
            },
        }
    }

    /// A cell's side (m).
    pub fn cell_size(&self) -> f64 {
        2.0 * self.half_width / self.resolution as f64
    }

    /// A cell's area (m², planar) or volume (m³).
    pub fn cell_measure(&self) -> f64 {
        self.cell_size().powi(self.dims as i32)
    }

    /// The centre of the cell of flat index `i` (x fastest); z is the base's for a planar grid.
    pub fn cell_centre(&self, i: usize) -> [f64; 3] {
        let n = self.resolution;
        let h = self.cell_size();
        let at = |k: usize, c: f64| c - self.half_width + (k as f64 + 0.5) * h;
        let x = at(i % n, self.centre[0]);
        let y = at((i / n) % n, self.centre[1]);
        let z = if self.dims == 2 {
            self.centre[2]
        } else {
            at(i / (n * n), self.centre[2])
        };
        [x, y, z]
    }
}

/// The measures of an FTW run.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FtwResult {
    /// The task.
    pub task: TaskSpace,
    /// The grid.
    pub grid: FtwGrid,
    /// The artificial limits, degrees.
    pub limits_deg: Vec<[f64; 2]>,
    /// Per cell (flat index, x fastest): its outcome, `None` where not computed.
    pub cells: Vec<Option<FtwCell>>,
    /// W(A): m² (planar), m³ (position), the share of the sampled poses (pose).
    pub prefailure_measure: f64,
    /// FTW(A), in the same unit.
    pub ftw_measure: f64,
    /// FTW(A) / W(A) (0 when W(A) is empty).
    pub ftw_share: f64,
    /// Per joint: the part of W(A) lost to its failure, in the same unit.
    pub per_joint_lost: Vec<f64>,
    /// Cells computed.
    pub cells_computed: usize,
}

impl FtwResult {
    /// The result of `cells` (one per cell, `None` where not computed) on `robot`.
    pub fn new(robot: &Robot, config: &FtwConfig, cells: Vec<Option<FtwCell>>) -> Self {
        let grid = FtwGrid::new(robot, config);
        let unit = if config.task == TaskSpace::Pose {
            1.0 / (cells.len() * config.orientations).max(1) as f64
        } else {
            grid.cell_measure()
        };
        let n = robot.dof();
        let (mut reach, mut ftw, mut lost) = (0u64, 0u64, vec![0u64; n]);
        for c in cells.iter().flatten() {
            reach += u64::from(c.reach);
            ftw += u64::from(c.ftw);
            for (l, &x) in lost.iter_mut().zip(&c.lost) {
                *l += u64::from(x);
            }
        }
        Self {
            task: config.task,
            grid,
            limits_deg: config.limits_deg.clone(),
            cells_computed: cells.iter().flatten().count(),
            cells,
            prefailure_measure: reach as f64 * unit,
            ftw_measure: ftw as f64 * unit,
            ftw_share: if reach > 0 {
                ftw as f64 / reach as f64
            } else {
                0.0
            },
            per_joint_lost: lost.iter().map(|&l| l as f64 * unit).collect(),
        }
    }

    /// Whether FTW(A) is empty on this grid.
    pub fn is_empty(&self) -> bool {
        self.ftw_measure == 0.0
    }

    /// The unit of the measures: "m²", "m³" or "share of poses".
    pub fn unit(&self) -> &'static str {
        match self.task {
            TaskSpace::Planar => "m²",
            TaskSpace::Position => "m³",
            TaskSpace::Pose => "share of poses",
        }
    }
}

/// `count` angles equally spaced from `a` to `b` (both included; `a` alone when a = b).
pub fn lock_angles([a, b]: Interval, count: usize) -> Vec<f64> {
    if b <= a || count < 2 {
        return vec![a];
    }
    (0..count)
        .map(|i| a + (b - a) * i as f64 / (count - 1) as f64)
        .collect()
}

/// The closed forms of a planar arm of three joints.
struct Planar3 {
    /// Per swept joint s: the 2R of the other two inside A, at each sample of A_s.
    sweeps: Vec<Vec<Reduced2R>>,
    /// Per locked joint f: the 2R of the other two in their physical limits, at each φ.
    locks: Vec<Vec<Reduced2R>>,
}

/// Everything a cell's test needs, prepared once per run.
pub struct FtwEvaluator<'a> {
    robot: &'a Robot,
    config: &'a FtwConfig,
    chain: Chain,
    grid: FtwGrid,
    artificial: Vec<Interval>,
    physical: Vec<Interval>,
    angles: Vec<Vec<f64>>,
    planar3: Option<Planar3>,
}

/// The two joints other than `f` of three.
fn others(f: usize) -> [usize; 2] {
    match f {
        0 => [1, 2],
        1 => [0, 2],
        _ => [0, 1],
    }
}

/// The minimum of `g` on `[lo, hi]` by golden section: (argmin, min).
fn golden_min(lo: f64, hi: f64, mut g: impl FnMut(f64) -> f64) -> (f64, f64) {
    let r = (5f64.sqrt() - 1.0) / 2.0;
    let (mut a, mut b) = (lo, hi);
    let (mut c, mut d) = (b - r * (b - a), a + r * (b - a));
    let (mut gc, mut gd) = (g(c), g(d));
    for _ in 0..GOLDEN_STEPS {
        if gc < gd {
            b = d;
            d = c;
            gd = gc;
            c = b - r * (b - a);
            gc = g(c);
        } else {
            a = c;
            c = d;
            gc = gd;
            d = a + r * (b - a);
            gd = g(d);
        }
    }
    if gc < gd { (c, gc) } else { (d, gd) }
}

impl<'a> FtwEvaluator<'a> {
    /// Prepares a run of `config` (checked) on `robot`.
    pub fn new(robot: &'a Robot, config: &'a FtwConfig) -> Result<Self> {
        config.check(robot)?;
        let chain = Chain::new(robot);
        let artificial = config.limits();
        let physical = physical_limits(robot);
        let angles: Vec<Vec<f64>> = artificial
            .iter()
            .map(|&a| lock_angles(a, config.lock_samples))
            .collect();
        let planar3 = (config.task == TaskSpace::Planar && robot.dof() == 3).then(|| {
            let mut eval = ChainEval::default();
            let mut reduced = |f: usize, phi: f64, limits: &[Interval]| {
                let mut theta = [0.0; 3];
                theta[f] = phi;
                let [j, k] = others(f);
                Reduced2R::new(&chain, &theta, [j, k], [limits[j], limits[k]], &mut eval)
            };
            let mut sweeps = Vec::new();
            let mut locks = Vec::new();
            for (f, phis) in angles.iter().enumerate() {
                let mut sweep = Vec::new();
                let mut lock = Vec::new();
                for &p in phis {
                    sweep.push(reduced(f, p, &artificial));
                    lock.push(reduced(f, p, &physical));
                }
                sweeps.push(sweep);
                locks.push(lock);
            }
            Planar3 { sweeps, locks }
        });
        Ok(Self {
            grid: FtwGrid::new(robot, config),
            robot,
            config,
            chain,
            artificial,
            physical,
            angles,
            planar3,
        })
    }

    /// The grid.
    pub fn grid(&self) -> &FtwGrid {
        &self.grid
    }

    /// The 2R left when joint `f` is fixed at `phi`, the others limited to `limits`.
    fn reduced(&self, f: usize, phi: f64, limits: &[Interval], eval: &mut ChainEval) -> Reduced2R {
        let mut theta = [0.0; 3];
        theta[f] = phi;
        let [j, k] = others(f);
        Reduced2R::new(&self.chain, &theta, [j, k], [limits[j], limits[k]], eval)
    }

    /// The sample spacing of joint f's lock angles (rad).
    fn spacing(&self, f: usize) -> f64 {
        let [a, b] = self.artificial[f];
        (b - a) / (self.angles[f].len().max(2) - 1) as f64
    }

    /// The margin below which a sweep's best sample is searched nearby: what the margin can
    /// move over one sample spacing.
    fn bracket_bound(&self, f: usize) -> f64 {
        self.lipschitz(f) * self.spacing(f)
    }

    /// Planar 3R: is `x` in W(A)?
    fn planar3_in_w(&self, p3: &Planar3, x: [f64; 2], eval: &mut ChainEval) -> bool {
        for s in 0..3 {
            if p3.sweeps[s].iter().any(|r| r.reaches(x)) {
                return true;
            }
        }
        if !self.config.refine {
            return false;
        }
        // The best sample of each sweep, searched for a reaching angle nearby.
        for s in 0..3 {
            let m: Vec<f64> = p3.sweeps[s].iter().map(|r| r.margin(x)).collect();
            let (i, best) =
                m.iter()
                    .copied()
                    .enumerate()
                    .fold(
                        (0, f64::NEG_INFINITY),
                        |b, (i, v)| if v > b.1 { (i, v) } else { b },
                    );
            if m.len() < 2 || best < -self.bracket_bound(s) {
                continue;
            }
            let a = &self.angles[s];
            let (lo, hi) = (a[i.saturating_sub(1)], a[(i + 1).min(a.len() - 1)]);
            let (phi, _) = golden_min(lo, hi, |p| {
                -self.reduced(s, p, &self.artificial, eval).margin(x)
            });
            if self
                .reduced(s, phi, &self.artificial, eval)
                .solve(x)
                .is_some()
            {
                return true;
            }
        }
        false
    }

    /// Planar 3R: does `x` stay reachable after joint `f` locks anywhere in A_f? Every
    /// sample must reach it; then, with `refine`, each bracket between samples is bisected
    /// until the Lipschitz bound (the margin moves at most [`Self::lipschitz`] per radian) proves
    /// its minimum non-negative, or a midpoint is found that does not reach x (the critical
    /// angle), down to brackets of [`MIN_BRACKET`] rad.
    fn planar3_survives(&self, p3: &Planar3, f: usize, x: [f64; 2], eval: &mut ChainEval) -> bool {
        let locks = &p3.locks[f];
        if locks.iter().any(|r| !r.reaches(x)) {
            return false;
        }
        if !self.config.refine || locks.len() < 2 {
            return true;
        }
        let l = self.lipschitz(f);
        let a = &self.angles[f];
        let m: Vec<f64> = locks.iter().map(|r| r.margin(x)).collect();
        let mut stack: Vec<(f64, f64, f64, f64)> = (0..m.len() - 1)
            .map(|i| (a[i], a[i + 1], m[i], m[i + 1]))
            .collect();
        let mut evaluations = 0;
        while let Some((lo, hi, mlo, mhi)) = stack.pop() {
            if (mlo + mhi) / 2.0 - l * (hi - lo) / 2.0 >= 0.0 || hi - lo < MIN_BRACKET {
                continue;
            }
            evaluations += 1;
            if evaluations > MAX_BISECTIONS {
                // Not proven within the budget: not counted as failure tolerant.
                return false;
            }
            let mid = 0.5 * (lo + hi);
            let r = self.reduced(f, mid, &self.physical, eval);
            if !r.reaches(x) {
                return false;
            }
            let mm = r.margin(x);
            stack.push((lo, mid, mlo, mm));
            stack.push((mid, hi, mm, mhi));
        }
        true
    }

    /// How fast joint f's reach margin (m) can move with its lock angle (per radian): turning
    /// joint f moves only the points after it, each at most at its distance from f's axis,
    /// ≤ R_f = Σ_{i ≥ f} √(aᵢ² + dᵢ²) + |tool|; and of the 2R's r = |x − o|, |c₁| and |c₂| only
    /// one moves with it (o and the whole 2R turn rigidly when f is before both free joints;
    /// |c₁| changes when f lies between them; |c₂| when f is after both), so the annulus
    /// margin moves at most R_f per radian. Where the remaining joints have physical limits the
    /// limit part of the margin is not bounded by it and the search is a heuristic there.
    fn lipschitz(&self, f: usize) -> f64 {
        self.robot.joints()[f..]
            .iter()
            .map(|j| j.a.hypot(j.d))
            .sum::<f64>()
            + self.robot.tool().norm()
    }

    /// The task of a pose of the cell at `centre` (its orientation drawn for pose `o` of cell
    /// `cell`).
    fn task_at(&self, cell: usize, o: usize, centre: [f64; 3]) -> Task {
        let p = Vector3::from(centre);
        match self.config.task {
            TaskSpace::Pose => {
                let k = (cell * self.config.orientations + o) as u64;
                let rotation = haar_rotation(&mut rng_for(self.config.seed, 0xF7A, k));
                Task::Pose(Frame {
                    rotation,
                    translation: p,
                })
            }
            _ => Task::Position(p),
        }
    }

    /// IK reach of `task` with `free` joints in `limits` from `warm` (if any) and then
    /// `ik_starts` seeded starts in `limits` (`locked` joints keep their value).
    fn ik(
        &self,
        task: &Task,
        locked: Option<(usize, f64)>,
        limits: &[Interval],
        warm: Option<&[f64]>,
        seed_index: u64,
        eval: &mut ChainEval,
    ) -> Option<Vec<f64>> {
        let n = self.robot.dof();
        let free = match locked {
            Some((f, _)) => FreeJoints::without(n, &[f]),
            None => FreeJoints::all(n),
        };
        let set = |mut t: Vec<f64>| {
            if let Some((f, phi)) = locked {
                t[f] = phi;
            }
            t
        };
        if let Some(w) = warm
            && let Some(s) = reach_ik(
                self.robot,
                &self.chain,
                task,
                &free,
                limits,
                &set(w.to_vec()),
                eval,
            )
        {
            return Some(s);
        }
        let mut rng = rng_for(self.config.seed, 0xF7B, seed_index);
        for _ in 0..self.config.ik_starts {
            let start: Vec<f64> = limits
                .iter()
                .map(|&[lo, hi]| {
                    if hi > lo {
                        rand::Rng::random_range(&mut rng, lo..hi)
                    } else {
                        lo
                    }
                })
                .collect();
            if let Some(s) = reach_ik(
                self.robot,
                &self.chain,
                task,
                &free,
                limits,
                &set(start),
                eval,
            ) {
                return Some(s);
            }
        }
        None
    }

    /// The outcome of cell `i`.
    pub fn cell(&self, i: usize) -> FtwCell {
        let n = self.robot.dof();
        let mut out = FtwCell {
            reach: 0,
            ftw: 0,
            lost: vec![0; n],
        };
        let centre = self.grid.cell_centre(i);
        let offset = [
            centre[0] - self.grid.centre[0],
            centre[1] - self.grid.centre[1],
            centre[2] - self.grid.centre[2],
        ];
        let dist = if self.grid.dims == 2 {
            offset[0].hypot(offset[1])
        } else {
            (offset[0].powi(2) + offset[1].powi(2) + offset[2].powi(2)).sqrt()
        };
        if dist > self.grid.half_width {
            return out;
        }
        let mut eval = ChainEval::default();
        if let Some(p3) = &self.planar3 {
            let x = [centre[0], centre[1]];
            if !self.planar3_in_w(p3, x, &mut eval) {
                return out;
            }
            out.reach = 1;
            let mut all = true;
            for f in 0..n {
                if !self.planar3_survives(p3, f, x, &mut eval) {
                    out.lost[f] = 1;
                    all = false;
                }
            }
            out.ftw = u32::from(all);
            return out;
        }
        let mut centre = centre;
        if self.config.task == TaskSpace::Planar {
            // Every configuration of a planar arm puts the tool point at the same height.
            centre[2] = crate::reference::kinematics::end_frame(self.robot, self.robot.home())
                .translation
                .z;
        }
        let poses = self.config.poses_per_cell();
        for o in 0..poses {
            let task = self.task_at(i, o, centre);
            let key = ((i * poses + o) * (n + 1)) as u64;
            let Some(before) = self.ik(&task, None, &self.artificial, None, key, &mut eval) else {
                continue;
            };
            out.reach += 1;
            let mut all = true;
            for f in 0..n {
                let mut warm = before.clone();
                let mut kept = true;
                for (s, &phi) in self.angles[f].iter().enumerate() {
                    let seed = key + 1 + f as u64 + ((s as u64) << 40);
                    match self.ik(
                        &task,
                        Some((f, phi)),
                        &self.physical,
                        Some(&warm),
                        seed,
                        &mut eval,
                    ) {
                        Some(t) => warm = t,
                        None => {
                            kept = false;
                            break;
                        }
                    }
                }
                if !kept {
                    out.lost[f] += 1;
                    all = false;
                }
            }
            out.ftw += u32::from(all);
        }
        out
    }
}

/// The outcomes of the cells `range` of `config` on `robot`, in parallel, in order.
pub fn ftw_cells(
    robot: &Robot,
    config: &FtwConfig,
    range: std::ops::Range<usize>,
    control: Control<'_>,
) -> std::result::Result<Vec<FtwCell>, AnalysisError> {
    let e = FtwEvaluator::new(robot, config)?;
    let start = range.start;
    par_map(range.len(), control, |k| e.cell(start + k))
}

/// The whole FTW study of `config` on `robot`.
pub fn ftw(
    robot: &Robot,
    config: &FtwConfig,
    control: Control<'_>,
) -> std::result::Result<FtwResult, AnalysisError> {
    config.check(robot)?;
    let cells = ftw_cells(robot, config, 0..config.cells(), control)?;
    Ok(FtwResult::new(
        robot,
        config,
        cells.into_iter().map(Some).collect(),
    ))
}

/// The physical limits of `robot` in degrees ([−180°, 180°] for a continuous joint): the
/// widest A.
pub fn physical_limits_deg(robot: &Robot) -> Vec<[f64; 2]> {
    physical_limits(robot)
        .iter()
        .map(|&[a, b]| [a.to_degrees(), b.to_degrees()])
        .collect()
}
