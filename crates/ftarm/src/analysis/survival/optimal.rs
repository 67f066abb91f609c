//! The plan that maximises P(completion | one locked failure) over the self-motion.
//!
//! The map entry (f, tₖ) depends only on θ(tₖ) and the rest of the path, so P of a plan is a
//! sum over the failure times of a value of its configuration there,
//! v(θ, k) = Σ_f wᶠ·[f locked at tₖ from θ completes] (divided by their count). The optimal
//! plan is a dynamic programme over **nodes**, configurations on the path at each sample:
//!
//! - the other plans' configurations (so that the optimum is never below any of them: two
//!   consecutive configurations of one plan are always joined);
//! - `manifold_points` points of the self-motion manifolds of the sample. With one degree of
//!   redundancy (n − m = 1) the manifolds are curves: each is traced from the other plans'
//!   configurations and from seeded inverse-kinematics starts by predictor steps along the null
//!   vector of the task rows (its entries the signed maximal minors) and Newton corrections,
//!   inside the joint limits, and the points are spaced equally along the curves found. With
//!   more redundancy (the documented sampled version) they are certified inverse-kinematics
//!   solutions from `manifold_points` seeded random starts inside the limits.
//!
//! Two nodes of consecutive samples are joined when no joint changes by more than
//! `max_plan_step_deg` (wrapped for a joint that turns fully) nor faster than its speed limit.
//! The programme maximises Σₖ v, ties going to the least joint motion, and may start
//! anywhere on the first sample's manifolds (the arm self-moves there before the task).

use std::f64::consts::PI;

use nalgebra::DMatrix;

use super::{AnalysisError, Control, Survival, par_map};
use crate::job::rng_for;
use crate::kernel::ChainEval;
use crate::solvers::FreeJoints;
use crate::solvers::newton::{NewtonOptions, correct};
use crate::solvers::path_follow::within;
use crate::solvers::reach_after_lock::reach_ik;
use crate::solvers::sampling::uniform_config;

/// Predictor step of the self-motion trace, rad.
const TRACE_STEP: f64 = 0.02;
/// The most predictor steps of one trace in each direction.
const MAX_TRACE_STEPS: usize = 5000;
/// Seeded inverse-kinematics starts per sample for other self-motion curves (n − m = 1).
const CURVE_SEEDS: u64 = 8;
/// Random stream of the optimal plan's starts.
const STREAM: u64 = 0x006f_7074_696d_616c;

/// A configuration at one sample, and the plan it comes from.
#[derive(Debug, Clone)]
pub(super) struct Node {
    theta: Vec<f64>,
    plan: Option<usize>,
}

/// Plans followed so far: θ at every sample, or why not.
pub(super) type Followed = [Result<Vec<Vec<f64>>, String>];

/// The optimal plan's θ at every sample, or why there is none. `done` holds the plans
/// already followed.
pub(super) fn optimal_plan(
    run: &Survival,
    done: &Followed,
    control: Control<'_>,
) -> Result<Result<Vec<Vec<f64>>, String>, AnalysisError> {
    let nodes = par_map(run.config.path.len(), control, |k| nodes_at(run, done, k))?;
    let flat = valued(run, &nodes);
    let values = par_map(flat.len(), control, |u| node_value(run, &nodes, flat[u]))?;
    Ok(best_plan(run, &nodes, &flat, &values))
}

/// The nodes of sample `k`: the configurations of the plans in `done`, then the self-motion
/// points.
pub(super) fn nodes_at(run: &Survival, done: &Followed, k: usize) -> Vec<Node> {
    let mut nodes: Vec<Node> = done
        .iter()
        .enumerate()
        .filter_map(|(p, d)| d.as_ref().ok().map(|th| (p, th[k].clone())))
        .map(|(p, theta)| Node {
            theta,
            plan: Some(p),
        })
        .collect();
    let seeds: Vec<Vec<f64>> = nodes.iter().map(|n| n.theta.clone()).collect();
    nodes.extend(
        self_motion_points(run, k, &seeds)
            .into_iter()
            .map(|theta| Node { theta, plan: None }),
    );
    nodes
}

/// The (sample, node) pairs that need a value: every node at a failure time.
pub(super) fn valued(run: &Survival, nodes: &[Vec<Node>]) -> Vec<(usize, usize)> {
    run.config
        .failure_samples()
        .into_iter()
        .flat_map(|k| (0..nodes[k].len()).map(move |i| (k, i)))
        .collect()
}

/// v(θ, k) of node `i` of sample `k`: Σ_f wᶠ over the joints whose lock there is survived.
pub(super) fn node_value(run: &Survival, nodes: &[Vec<Node>], (k, i): (usize, usize)) -> f64 {
    let weights = run.config.weights(run.arm.dof());
    let follower = run.follower();
    let theta = &nodes[k][i].theta;
    (0..run.arm.dof())
        .filter(|&f| {
            follower
                .follow(k, theta, Some(f), None, false)
                .stop
                .is_none()
        })
        .map(|f| weights[f])
        .sum()
}

/// The programme's plan from the values `values` of the nodes `flat`.
pub(super) fn best_plan(
    run: &Survival,
    nodes: &[Vec<Node>],
    flat: &[(usize, usize)],
    values: &[f64],
) -> Result<Vec<Vec<f64>>, String> {
    let mut value: Vec<Vec<f64>> = nodes.iter().map(|n| vec![0.0; n.len()]).collect();
    for (&(k, i), &v) in flat.iter().zip(values) {
        value[k][i] = v;
    }
    programme(run, nodes, &value)
}

/// The dynamic programme over the nodes with values `value`.
fn programme(
    run: &Survival,
    nodes: &[Vec<Node>],
    value: &[Vec<f64>],
) -> Result<Vec<Vec<f64>>, String> {
    let s = nodes.len();
    // best[k][i] = (Σ v from k on, −motion from k on), next[k][i] the node taken at k + 1.
    let mut best: Vec<Vec<Option<(f64, f64)>>> = vec![Vec::new(); s];
    let mut next: Vec<Vec<usize>> = vec![Vec::new(); s];
    best[s - 1] = value[s - 1].iter().map(|&v| Some((v, 0.0))).collect();
    next[s - 1] = vec![0; nodes[s - 1].len()];
    let t = run.config.path.times();
    for k in (0..s - 1).rev() {
        let dt = t[k + 1] - t[k];
        let (b, n): (Vec<_>, Vec<_>) = nodes[k]
            .iter()
            .enumerate()
            .map(|(i, a)| {
                let mut top: Option<((f64, f64), usize)> = None;
                for (j, c) in nodes[k + 1].iter().enumerate() {
                    let Some((v, m)) = best[k + 1][j] else {
                        continue;
                    };
                    let Some(step) = joined(run, a, c, dt) else {
                        continue;
                    };
                    let cand = (value[k][i] + v, m - step);
                    if top.is_none_or(|(t, _)| better(cand, t)) {
                        top = Some((cand, j));
                    }
                }
                top.map_or((None, 0), |(c, j)| (Some(c), j))
            })
            .unzip();
        best[k] = b;
        next[k] = n;
    }
    let mut top: Option<((f64, f64), usize)> = None;
    for (i, b) in best[0].iter().enumerate() {
        if let Some(c) = *b
            && top.is_none_or(|(t, _)| better(c, t))
        {
            top = Some((c, i));
        }
    }
    let Some((_, mut i)) = top else {
        return Err(format!(
            "no continuous plan joins the self-motion points of every sample; raise max_plan_step_deg ({}) or manifold_points ({})",
            run.config.max_plan_step_deg, run.config.manifold_points
        ));
    };
    let mut plan = Vec::with_capacity(s);
    for k in 0..s {
        plan.push(nodes[k][i].theta.clone());
        i = next[k][i];
    }
    Ok(plan)
}

/// `a` beats `b`: more value (beyond rounding), or as much with less motion.
fn better(a: (f64, f64), b: (f64, f64)) -> bool {
    a.0 > b.0 + 1e-12 || (a.0 >= b.0 - 1e-12 && a.1 > b.1 + 1e-12)
}

/// The largest joint change from `a` to `b` when the two may be consecutive (`dt` s apart),
/// else `None`.
fn joined(run: &Survival, a: &Node, b: &Node, dt: f64) -> Option<f64> {
    let same_plan = a.plan.is_some() && a.plan == b.plan;
    let mut largest = 0.0_f64;
    for (i, (x, y)) in a.theta.iter().zip(&b.theta).enumerate() {
        let [lo, hi] = run.limits()[i];
        let mut d = (y - x).abs();
        if hi - lo >= 2.0 * PI {
            d = d.rem_euclid(2.0 * PI);
            d = d.min(2.0 * PI - d);
        }
        let too_fast = run
            .speed_limits()
            .is_some_and(|v| d > v[i] * dt * (1.0 + 1e-9));
        if !same_plan && (d > run.config.max_plan_step_deg.to_radians() || too_fast) {
            return None;
        }
        largest = largest.max(d);
    }
    Some(largest)
}

/// `manifold_points` configurations on the self-motion manifolds of sample `k`, inside the
/// limits: traced curves for n − m = 1, seeded IK solutions for more redundancy, none for
/// none.
fn self_motion_points(run: &Survival, k: usize, seeds: &[Vec<f64>]) -> Vec<Vec<f64>> {
    let n = run.arm.dof();
    let m = run.config.path.space.rows();
    let robot = &run.arm.robot;
    let chain = run.arm.kernel.chain();
    let task = run.config.path.task(k);
    let free = FreeJoints::all(n);
    let mut eval = ChainEval::default();
    let mut rng = rng_for(run.config.seed, STREAM, k as u64);
    if n <= m {
        return Vec::new();
    }
    if n - m > 1 {
        return (0..run.config.manifold_points)
            .filter_map(|_| {
                let start = uniform_config(robot, &mut rng);
                reach_ik(robot, chain, &task, &free, run.limits(), &start, &mut eval)
            })
            .collect();
    }
    let mut starts = seeds.to_vec();
    for _ in 0..CURVE_SEEDS {
        let start = uniform_config(robot, &mut rng);
        if let Some(q) = reach_ik(robot, chain, &task, &free, run.limits(), &start, &mut eval) {
            starts.push(q);
        }
    }
    let mut curves: Vec<Vec<Vec<f64>>> = Vec::new();
    for start in starts {
        let seen = curves
            .iter()
            .flatten()
            .any(|p| distance(run, p, &start) < 2.0 * TRACE_STEP);
        if !seen {
            curves.push(trace(run, k, &start, &mut eval));
        }
    }
    spaced(&curves, run.config.manifold_points)
}

/// The largest joint difference, wrapped for joints that turn fully.
fn distance(run: &Survival, a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .zip(run.limits())
        .map(|((x, y), [lo, hi])| {
            let d = (y - x).abs();
            if hi - lo >= 2.0 * PI {
                let d = d.rem_euclid(2.0 * PI);
                d.min(2.0 * PI - d)
            } else {
                d
            }
        })
        .fold(0.0, f64::max)
}

/// The null vector of the m × (m + 1) task rows at `eval`: vᵢ = (−1)ⁱ det(J without column i),
/// normalised; `None` at a singularity.
fn null_vector(eval: &ChainEval, m: usize) -> Option<Vec<f64>> {
    let n = m + 1;
    let j = DMatrix::from_fn(m, n, |r, c| eval.columns[c][r]);
    let v: Vec<f64> = (0..n)
        .map(|i| {
            let sign = if i % 2 == 0 { 1.0 } else { -1.0 };
            sign * j.clone().remove_column(i).determinant()
        })
        .collect();
    let norm = v.iter().map(|x| x * x).sum::<f64>().sqrt();
    (norm.is_finite() && norm > 1e-12).then(|| v.iter().map(|x| x / norm).collect())
}

/// The self-motion curve of sample `k` through `start`, inside the limits, in order: the
/// whole loop when it closes, else the arc between the limits (or the trace's end).
fn trace(run: &Survival, k: usize, start: &[f64], eval: &mut ChainEval) -> Vec<Vec<f64>> {
    let chain = run.arm.kernel.chain();
    let task = run.config.path.task(k);
    let m = run.config.path.space.rows();
    let free = FreeJoints::all(start.len());
    let opts = NewtonOptions {
        max_joint_step: 2.0 * TRACE_STEP,
        ..NewtonOptions::CORRECT
    };
    let mut halves: Vec<Vec<Vec<f64>>> = Vec::new();
    for dir in [1.0, -1.0] {
        let mut theta = start.to_vec();
        let mut prev: Option<Vec<f64>> = None;
        let mut half = Vec::new();
        for step in 0..MAX_TRACE_STEPS {
            chain.evaluate_into(&theta, eval);
            let Some(mut v) = null_vector(eval, m) else {
                break;
            };
            let flip = match &prev {
                None => dir < 0.0,
                Some(p) => p.iter().zip(&v).map(|(a, b)| a * b).sum::<f64>() < 0.0,
            };
            if flip {
                v.iter_mut().for_each(|x| *x = -*x);
            }
            let mut trial: Vec<f64> = theta
                .iter()
                .zip(&v)
                .map(|(t, d)| t + TRACE_STEP * d)
                .collect();
            let ok = correct(chain, &task, &free, &mut trial, eval, &opts)
                .is_some_and(|(ep, eo)| ep <= opts.tolerance && eo <= opts.tolerance);
            let inside = trial.iter().zip(run.limits()).all(|(&t, &l)| within(t, l));
            if !ok || !inside || distance(run, &trial, &theta) > 2.0 * TRACE_STEP {
                break;
            }
            if step > 4 && distance(run, &trial, start) < 1.5 * TRACE_STEP {
                return std::iter::once(start.to_vec()).chain(half).collect();
            }
            half.push(trial.clone());
            theta = trial;
            prev = Some(v);
        }
        halves.push(half);
    }
    let back = halves.pop().unwrap_or_default();
    let fwd = halves.pop().unwrap_or_default();
    back.into_iter()
        .rev()
        .chain(std::iter::once(start.to_vec()))
        .chain(fwd)
        .collect()
}

/// `count` points spaced equally along the curves (each point one trace step from the next).
fn spaced(curves: &[Vec<Vec<f64>>], count: usize) -> Vec<Vec<f64>> {
    let total: usize = curves.iter().map(Vec::len).sum();
    if total <= count {
        return curves.iter().flatten().cloned().collect();
    }
    let all: Vec<&Vec<f64>> = curves.iter().flatten().collect();
    (0..count)
        .map(|j| all[((j as f64 + 0.5) * total as f64 / count as f64) as usize].clone())
        .collect()
}
