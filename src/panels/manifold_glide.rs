//! An animated move along a traced self-motion manifold: after a click on the Manifold plot
//! (or *Go to the best K*) the arm glides from the traced point it is at to the one chosen,
//! through every traced point between them — the shorter way round a closed loop — so the
//! pose stays held (each shown configuration is a traced point, within the trace's 1e-10 of
//! the pose) and the fσm chart follows. The glide takes [`MIN_SECONDS`] to [`MAX_SECONDS`]
//! of wall-clock time, at [`SPEED`] in between.

use ftarm::analysis::self_motion_manifold::ManifoldComponent;
use ftarm::solvers::sampling::config_distance as distance;

/// Joint-space arc length per second (rad/s) of a glide between its shortest and longest time.
pub const SPEED: f64 = 4.0;
/// Shortest glide, seconds.
pub const MIN_SECONDS: f64 = 0.25;
/// Longest glide, seconds (a far point goes faster).
pub const MAX_SECONDS: f64 = 1.0;

/// A glide in progress.
#[derive(Debug, Clone, PartialEq)]
pub struct Glide {
    /// The configurations passed through, in order, with their arc length from the start.
    path: Vec<(f64, Vec<f64>)>,
    /// Where it ends (a traced point, or the component's refined best).
    end: Vec<f64>,
    /// Arc length per second.
    speed: f64,
    /// Arc length travelled.
    travelled: f64,
    /// The configuration last handed out (a different θ in the model cancels the glide).
    last: Option<Vec<f64>>,
}

impl Glide {
    /// A glide on component `c` from its point `from` to its point `to` (indices), ending at
    /// `end` (the point `to`'s θ, or a refined configuration next to it).
    pub fn new(c: &ManifoldComponent, from: usize, to: usize, end: Vec<f64>) -> Self {
        let n = c.points.len();
        let (from, to) = (from.min(n.saturating_sub(1)), to.min(n.saturating_sub(1)));
        let indices = route(c, from, to);
        let mut path = Vec::with_capacity(indices.len());
        let mut s = 0.0;
        for (k, &i) in indices.iter().enumerate() {
            if k > 0 {
                s += distance(&c.points[indices[k - 1]].theta, &c.points[i].theta);
            }
            path.push((s, c.points[i].theta.clone()));
        }
        let seconds = (s / SPEED).clamp(MIN_SECONDS, MAX_SECONDS);
        Self {
            path,
            end,
            speed: s.max(1e-12) / seconds,
            travelled: 0.0,
            last: None,
        }
    }

    /// Whether `theta` is where the glide last put the arm, up to the model's wrapping of the
    /// angles (false once the user moved it).
    pub fn holds(&self, theta: &[f64]) -> bool {
        self.last
            .as_deref()
            .is_none_or(|l| distance(l, theta) <= 1e-9)
    }

    /// Advances by `dt` seconds; returns the configuration to show and whether the glide is
    /// over (the end configuration was handed out).
    pub fn advance(&mut self, dt: f64) -> (Vec<f64>, bool) {
        self.travelled += self.speed * dt.max(0.0);
        let total = self.path.last().map_or(0.0, |p| p.0);
        let (theta, done) = if self.travelled >= total {
            (self.end.clone(), true)
        } else {
            let k = self.path.partition_point(|p| p.0 <= self.travelled);
            (self.path[k.saturating_sub(1)].1.clone(), false)
        };
        self.last = Some(theta.clone());
        (theta, done)
    }

    /// The joint-space arc length of the whole glide, rad.
    pub fn length(&self) -> f64 {
        self.path.last().map_or(0.0, |p| p.0)
    }
}

/// The point indices from `from` to `to` along `c`: the shorter way round a closed loop (whose
/// last point repeats the first), straight along an open arc.
fn route(c: &ManifoldComponent, from: usize, to: usize) -> Vec<usize> {
    let forward: Vec<usize> = if from <= to {
        (from..=to).collect()
    } else {
        (to..=from).rev().collect()
    };
    if !c.closed || c.points.len() < 3 {
        return forward;
    }
    // On a loop, points 0 and n − 1 are the same configuration: go round through them when
    // that is shorter.
    let last = c.points.len() - 1;
    let s = |i: usize| c.points[i].s;
    let direct = (s(to) - s(from)).abs();
    if direct <= c.length() - direct {
        return forward;
    }
    if from < to {
        (0..=from).rev().chain((to..last).rev()).collect()
    } else {
        (from..last).chain(0..=to).collect()
    }
}
