//! The workspace as points in 3-D, each with its shares of the orientation volume (% of π²,
//! Figs. 5, 6 and 8): one form for every source — the Monte Carlo positions of
//! [`super::workspace`] (Table IV), the cells of a [`super::slice`] and the cells of a 3-D
//! grid — so that a view or an export handles them alike.

use serde::Serialize;

use super::slice::{SliceQuantity, SliceResult};
use super::volume::VolumeResult;
use super::workspace::WorkspaceResult;

/// Where the points of a [`WorkspaceCloud`] come from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum CloudSource {
    /// Monte Carlo positions uniform in the ball (`ftarm workspace`).
    Samples,
    /// The completed cells of a plane slice (`ftarm slice`).
    Slice,
    /// The completed cells of a 3-D grid.
    Volume,
}

/// One position and what was found there.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct CloudPoint {
    /// Position in the world, m.
    pub position: [f64; 3],
    /// Reachable orientation volume, % of π².
    pub reach_pct: f64,
    /// Fault-tolerant orientation volume, global mode, % (`None`: mode not run).
    pub ft_global_pct: Option<f64>,
    /// Fault-tolerant orientation volume, local mode, % (`None`: mode not run).
    pub ft_local_pct: Option<f64>,
    /// Not computed yet: the shares are those of the nearest completed coarser cell (a grid
    /// in progress, [`WorkspaceCloud::from_volume_filled`]).
    pub estimated: bool,
}

impl CloudPoint {
    /// `quantity` at this point, %; `None` where its mode was not run.
    pub fn percent(&self, quantity: SliceQuantity) -> Option<f64> {
        match quantity {
            SliceQuantity::Reachable => Some(self.reach_pct),
            SliceQuantity::FaultTolerantGlobal => self.ft_global_pct,
            SliceQuantity::FaultTolerantLocal => self.ft_local_pct,
        }
    }
}

/// Points of the workspace with their orientation shares.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct WorkspaceCloud {
    /// The source.
    pub source: CloudSource,
    /// Edge of the cube each point stands for, m: the grid spacing of a slice or a grid, and
    /// for Monte Carlo samples the edge of a cube of the ball's volume over their number.
    pub cell_size: f64,
    /// R_max, m.
    pub radius: f64,
    /// Centre of the ball in the world (the origin of DH frame 0), m.
    pub centre: [f64; 3],
    /// Orientations per position.
    pub orientations: usize,
    /// γ.
    pub threshold: f64,
    /// The points, in the source's order.
    pub points: Vec<CloudPoint>,
}

impl WorkspaceCloud {
    /// The positions of a Monte Carlo workspace run; `centre` is the ball's centre (the
    /// robot's base translation), `global` and `local` the modes that ran.
    pub fn from_samples(
        result: &WorkspaceResult,
        centre: [f64; 3],
        global: bool,
        local: bool,
    ) -> Self {
        let n = result.samples.len().max(1) as f64;
        let ball = 4.0 / 3.0 * std::f64::consts::PI * result.radius.powi(3);
        let points = result
            .samples
            .iter()
            .map(|s| CloudPoint {
                position: s.position,
                reach_pct: 100.0 * s.orient_reach,
                ft_global_pct: global.then_some(100.0 * s.orient_ft_global),
                ft_local_pct: local.then_some(100.0 * s.orient_ft_local),
                estimated: false,
            })
            .collect();
        Self {
            source: CloudSource::Samples,
            cell_size: (ball / n).cbrt(),
            radius: result.radius,
            centre,
            orientations: result.orientations,
            threshold: result.threshold,
            points,
        }
    }

    /// The completed cells inside the ball of a slice; `centre` as in
    /// [`Self::from_samples`].
    pub fn from_slice(result: &SliceResult, centre: [f64; 3]) -> Self {
        let m = result.orientations.max(1);
        let done = result.cells.iter().filter(|c| c.inside && c.evaluated >= m);
        let modes = (result.global, result.local);
        Self {
            source: CloudSource::Slice,
            cell_size: result.cell_size(),
            radius: result.radius,
            centre,
            orientations: result.orientations,
            threshold: result.threshold,
            points: cell_points(done.map(|c| (c.position, |q| c.percent(q))), modes),
        }
    }

    /// The completed cells of a 3-D grid ([`super::volume`]), in flat-index order; the centre
    /// is the volume's own.
    pub fn from_volume(result: &VolumeResult) -> Self {
        let done = result.cells.iter().filter(|c| result.complete(c));
        let modes = (result.global, result.local);
        Self {
            source: CloudSource::Volume,
            cell_size: result.cell_size(),
            radius: result.radius,
            centre: result.centre,
            orientations: result.orientations,
            threshold: result.threshold,
            points: cell_points(done.map(|c| (c.position, |q| c.percent(q))), modes),
        }
    }

    /// Every cell of a 3-D grid in progress: the completed ones, and the others with the
    /// shares of their nearest completed coarser cell ([`VolumeResult::filled`], marked
    /// `estimated`), so that a partial grid is a coarser picture of the whole.
    pub fn from_volume_filled(result: &VolumeResult) -> Self {
        let of = |q| result.has(q).then(|| result.filled(q));
        let (reach, global, local) = (
            result.filled(SliceQuantity::Reachable),
            of(SliceQuantity::FaultTolerantGlobal),
            of(SliceQuantity::FaultTolerantLocal),
        );
        let share = |v: &Option<Vec<Option<(f64, bool)>>>, i: usize| {
            v.as_ref().and_then(|v| v[i]).map(|(p, _)| p)
        };
        let points = result
            .cells
            .iter()
            .enumerate()
            .filter_map(|(i, c)| {
                let (reach_pct, complete) = reach[i]?;
                Some(CloudPoint {
                    position: c.position,
                    reach_pct,
                    ft_global_pct: share(&global, i),
                    ft_local_pct: share(&local, i),
                    estimated: !complete,
                })
            })
            .collect();
        Self {
            source: CloudSource::Volume,
            cell_size: result.cell_size(),
            radius: result.radius,
            centre: result.centre,
            orientations: result.orientations,
            threshold: result.threshold,
            points,
        }
    }

    /// Whether the points carry `quantity` (its mode ran).
    pub fn has(&self, quantity: SliceQuantity) -> bool {
        self.points
            .first()
            .is_some_and(|p| p.percent(quantity).is_some())
    }
}

/// The points of grid cells given as (position, their share of a quantity, %), with the
/// (global, local) modes that ran.
fn cell_points<F: Fn(SliceQuantity) -> Option<f64>>(
    cells: impl Iterator<Item = ([f64; 3], F)>,
    (global, local): (bool, bool),
) -> Vec<CloudPoint> {
    cells
        .filter_map(|(position, percent)| {
            Some(CloudPoint {
                position,
                reach_pct: percent(SliceQuantity::Reachable)?,
                ft_global_pct: global
                    .then(|| percent(SliceQuantity::FaultTolerantGlobal))
                    .flatten(),
                ft_local_pct: local
                    .then(|| percent(SliceQuantity::FaultTolerantLocal))
                    .flatten(),
                estimated: false,
            })
        })
        .collect()
}
