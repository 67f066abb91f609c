//! Reach after a lock: can the arm, with joint f frozen at φ, bring its task point to x with
//! every other joint inside its limits?
//!
//! - Where the remaining arm is a planar 2R (a planar arm of three joints, one locked),
//!   [`Reduced2R`] answers in closed form: with the two free joints j < k, the tool point is
//!   p = o + R(s_j θ_j)(c₁ + R(s_k θ_k) c₂) (o the point on axis j, c₁ from axis j to axis k,
//!   c₂ from axis k to the tool point, all at θ_j = θ_k = 0; s = ±1 the axis' sense), so
//!   |p − o|² = |c₁|² + |c₂|² + 2|c₁||c₂| cos(s_k θ_k + β) gives θ_k's two branches and then θ_j.
//!   Both branches are tried against the limits; the answer is exact.
//! - Elsewhere [`reach_ik`]: Newton ([`super::correct`]) on the free joints from seeded starts,
//!   folded into the limits after every few iterations (a projected Newton). A solution is
//!   returned only when **certified**: the reference forward kinematics put the task point
//!   within [`CERTIFY_TOLERANCE`] of x (and the orientation within it, rad, for a pose) and every
//!   joint lies inside its limits. "Unreachable" therefore means *no certified solution from
//!   the starts tried*: if a share p of the joint box leads Newton to a solution, the chance of
//!   calling a reachable x unreachable is (1 − p)^starts. It errs only towards "unreachable".

use std::f64::consts::{PI, TAU};

use super::free_joints::FreeJoints;
use super::newton::{NewtonOptions, correct};
use super::task::Task;
use crate::kernel::{Chain, ChainEval};
use crate::model::robot::Robot;
use crate::reference::kinematics::end_frame;
use crate::spatial::pose_error::{error_norms, pose_error};

/// A certified solution holds the task to this (m; rad for the orientation of a pose).
pub const CERTIFY_TOLERANCE: f64 = 1e-9;

/// Slack on a joint limit, rad (rounding of a limit given in degrees).
const LIMIT_SLACK: f64 = 1e-12;

/// A joint's interval `[lo, hi]` (rad); an angle is inside when some t + 2πk is.
pub type Interval = [f64; 2];

/// Every joint's physical limits (rad); a joint without limits gets [−π, π] (any angle).
pub fn physical_limits(robot: &Robot) -> Vec<Interval> {
    robot
        .joints()
        .iter()
        .map(|j| j.limits.unwrap_or([-PI, PI]))
        .collect()
}

/// `t` shifted by a multiple of 2π into `[lo, hi]`, if some shift lands there.
pub fn fit(t: f64, [lo, hi]: Interval) -> Option<f64> {
    if !t.is_finite() {
        return None;
    }
    let s = lo + (t - lo).rem_euclid(TAU);
    if s <= hi + LIMIT_SLACK {
        Some(s.min(hi))
    } else if s - TAU >= lo - LIMIT_SLACK {
        Some((s - TAU).max(lo))
    } else if (s - lo - TAU).abs() <= LIMIT_SLACK {
        Some(lo)
    } else {
        None
    }
}

/// How far inside `[lo, hi]` the angle `t` lies (rad, by its nearest representative): positive
/// inside, negative outside; π for an interval of a full turn.
pub fn inside_margin(t: f64, [lo, hi]: Interval) -> f64 {
    if hi - lo >= TAU {
        return PI;
    }
    let s = lo + (t - lo).rem_euclid(TAU);
    if s <= hi {
        (s - lo).min(hi - s)
    } else {
        -(s - hi).min(lo + TAU - s)
    }
}

fn angle(v: [f64; 2]) -> f64 {
    v[1].atan2(v[0])
}

fn rotate(t: f64, v: [f64; 2]) -> [f64; 2] {
    let (s, c) = t.sin_cos();
    [c * v[0] - s * v[1], s * v[0] + c * v[1]]
}

/// The planar 2R that remains of a planar arm when every joint but `j < k` is fixed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Reduced2R {
    /// The free joints, j < k (0-based).
    pub joints: [usize; 2],
    origin: [f64; 2],
    c1: [f64; 2],
    c2: [f64; 2],
    signs: [f64; 2],
    limits: [Interval; 2],
    /// |c₁|, |c₂| and β = ∠c₂ − ∠c₁, fixed for the 2R.
    lengths: [f64; 2],
    beta: f64,
    /// Both free joints turn fully: the limits never bind.
    free: bool,
}

impl Reduced2R {
    /// The 2R of a planar `chain` at `theta` (the fixed joints' values; those of `j < k` are
    /// ignored), its free joints limited to `limits`. `eval` is scratch space.
    pub fn new(
        chain: &Chain,
        theta: &[f64],
        [j, k]: [usize; 2],
        limits: [Interval; 2],
        eval: &mut ChainEval,
    ) -> Self {
        debug_assert!(j < k && k < theta.len());
        let mut t = [0.0; crate::model::robot::MAX_JOINTS];
        t[..theta.len()].copy_from_slice(theta);
        t[j] = 0.0;
        t[k] = 0.0;
        chain.evaluate_into(&t[..theta.len()], eval);
        let l = 1.0 / eval.inv_length;
        let lever = |i: usize| [eval.levers[i][0] * l, eval.levers[i][1] * l];
        let (pj, pk) = (lever(j), lever(k));
        let (c1, c2) = ([pj[0] - pk[0], pj[1] - pk[1]], pk);
        Self {
            joints: [j, k],
            origin: [eval.end[0] - pj[0], eval.end[1] - pj[1]],
            c1,
            c2,
            signs: [eval.axes[j][2].signum(), eval.axes[k][2].signum()],
            limits,
            lengths: [c1[0].hypot(c1[1]), c2[0].hypot(c2[1])],
            beta: angle(c2) - angle(c1),
            free: limits.iter().all(|[lo, hi]| hi - lo >= TAU),
        }
    }

    /// q = x − o, |q| and the annulus margin min(|q| − ||c₁| − |c₂||, |c₁| + |c₂| − |q|) (m;
    /// negative outside).
    fn annulus(&self, x: [f64; 2]) -> ([f64; 2], f64, f64) {
        let q = [x[0] - self.origin[0], x[1] - self.origin[1]];
        let r = q[0].hypot(q[1]);
        let [a, b] = self.lengths;
        (q, r, (r - (a - b).abs()).min(a + b - r))
    }

    /// The two solutions (θ_j, θ_k) for q = x − o at |q| = r, ignoring limits (NaN when a
    /// link of the 2R has length 0).
    fn branches(&self, q: [f64; 2], r: f64) -> [[f64; 2]; 2] {
        let [a, b] = self.lengths;
        if a * b == 0.0 {
            return [[f64::NAN; 2]; 2];
        }
        let c = ((r * r - a * a - b * b) / (2.0 * a * b)).clamp(-1.0, 1.0);
        let mut out = [[f64::NAN; 2]; 2];
        for (o, sign) in out.iter_mut().zip([1.0, -1.0]) {
            let u = sign * c.acos() - self.beta;
            let w = rotate(u, self.c2);
            let w = [self.c1[0] + w[0], self.c1[1] + w[1]];
            // v = ∠q − ∠w, by one atan2 of the cross and dot products.
            let v = (w[0] * q[1] - w[1] * q[0]).atan2(w[0] * q[0] + w[1] * q[1]);
            *o = [self.signs[0] * v, self.signs[1] * u];
        }
        out
    }

    /// The point the 2R reaches at (θ_j, θ_k).
    pub fn point(&self, [tj, tk]: [f64; 2]) -> [f64; 2] {
        let w = rotate(self.signs[1] * tk, self.c2);
        let p = rotate(self.signs[0] * tj, [self.c1[0] + w[0], self.c1[1] + w[1]]);
        [self.origin[0] + p[0], self.origin[1] + p[1]]
    }

    /// (θ_j, θ_k) inside the limits that put the tool point on `x` (to
    /// [`CERTIFY_TOLERANCE`]), if any.
    pub fn solve(&self, x: [f64; 2]) -> Option<[f64; 2]> {
        let (q, r, margin) = self.annulus(x);
        if margin < -CERTIFY_TOLERANCE {
            return None;
        }
        self.branches(q, r).into_iter().find_map(|[tj, tk]| {
            let s = [fit(tj, self.limits[0])?, fit(tk, self.limits[1])?];
            let p = self.point(s);
            ((p[0] - x[0]).hypot(p[1] - x[1]) <= CERTIFY_TOLERANCE).then_some(s)
        })
    }

    /// Whether `x` is reached inside the limits: for two joints that turn fully, exactly
    /// when it lies in the annulus (to [`CERTIFY_TOLERANCE`]); else [`Self::solve`].
    pub fn reaches(&self, x: [f64; 2]) -> bool {
        if self.free {
            self.annulus(x).2 >= -CERTIFY_TOLERANCE
        } else {
            self.solve(x).is_some()
        }
    }

    /// How well `x` is reached (m): the annulus margin, capped by the best branch's limit
    /// margin (rad × |c₁| + |c₂|); negative when it is not. Guides the search for the worst
    /// lock angle; [`Self::solve`] decides.
    pub fn margin(&self, x: [f64; 2]) -> f64 {
        let (q, r, margin) = self.annulus(x);
        if margin < 0.0 || self.free {
            return margin;
        }
        let reach = self.lengths[0] + self.lengths[1];
        let limit = self
            .branches(q, r)
            .iter()
            .map(|&[tj, tk]| {
                inside_margin(tj, self.limits[0]).min(inside_margin(tk, self.limits[1]))
            })
            .fold(f64::NEG_INFINITY, f64::max);
        margin.min(limit * reach)
    }
}

/// Newton rounds of the projected solve in [`reach_ik`] (each up to 12 iterations).
const ROUNDS: usize = 8;

/// Newton from `start` towards `task` on the `free` joints, folded into `limits` after each
/// round; the certified solution, or `None`.
pub fn reach_ik(
    robot: &Robot,
    chain: &Chain,
    task: &Task,
    free: &FreeJoints,
    limits: &[Interval],
    start: &[f64],
    eval: &mut ChainEval,
) -> Option<Vec<f64>> {
    let mut theta = start.to_vec();
    let opts = NewtonOptions {
        max_iterations: 12,
        ..NewtonOptions::SOLVE
    };
    for _ in 0..ROUNDS {
        let (ep, eo) = correct(chain, task, free, &mut theta, eval, &opts)?;
        let mut clamped = false;
        for &i in free.index() {
            match fit(theta[i], limits[i]) {
                Some(t) => theta[i] = t,
                None => {
                    let s = limits[i][0] + (theta[i] - limits[i][0]).rem_euclid(TAU);
                    let to_hi = s - limits[i][1];
                    let to_lo = limits[i][0] + TAU - s;
                    theta[i] = if to_hi <= to_lo {
                        limits[i][1]
                    } else {
                        limits[i][0]
                    };
                    clamped = true;
                }
            }
        }
        if !clamped && ep <= opts.tolerance && eo <= opts.tolerance {
            return certified(robot, task, limits, theta);
        }
    }
    None
}

/// `theta` if the reference FK holds `task` to [`CERTIFY_TOLERANCE`] and every joint is
/// inside `limits`.
pub fn certified(
    robot: &Robot,
    task: &Task,
    limits: &[Interval],
    theta: Vec<f64>,
) -> Option<Vec<f64>> {
    if theta
        .iter()
        .zip(limits)
        .any(|(&t, &l)| fit(t, l).is_none_or(|f| (f - t).abs() > LIMIT_SLACK))
    {
        return None;
    }
    let end = end_frame(robot, &theta);
    let (ep, eo) = match task {
        Task::Pose(target) => error_norms(&pose_error(target, &end)),
        Task::Position(p) => ((p - end.translation).norm(), 0.0),
    };
    (ep <= CERTIFY_TOLERANCE && eo <= CERTIFY_TOLERANCE).then_some(theta)
}
