//! Maximising K (eq. 3) on a self-motion manifold: the ∇K-following of §IV.C and, for the
//! global measure of §IV.A–B, a trace of the whole one-dimensional self-motion loop of a
//! 7-joint arm at a 6D pose.
//!
//! K = min_f fσm is only piecewise smooth: at a kink two failures tie and the gradient of the
//! worst one (eq. 11) points into the other's descent. [`ascend_k`] therefore uses a max-min
//! bundle step: with the active set A = {f : fσm − K ≤ δ}, the direction is the minimum-norm
//! element of the convex hull of the active failures' projected gradients `P ∇(fσm)`
//! (P = I − J⁺J for the task rows, or I in free joint space). It raises every active fσm at
//! first order, so the ascent moves along a kink instead of stalling at it, and it vanishes
//! exactly at a Clarke-stationary point of K on the manifold ([`fn@min_norm_hull`]). Steps are
//! projected by the crate's one nullspace projector ([`NullspaceProjector`]), corrected back
//! onto the manifold by its one Newton corrector ([`super::ik::newton`]) and accepted only if
//! K rises.

use nalgebra::{Matrix6, Vector6};

use super::Arm;
use super::ik::{NewtonOptions, Task, newton};
use super::sampling::config_distance;
use crate::kernel::ChainEval;
use crate::solvers::NullspaceProjector;

pub use crate::solvers::min_norm_hull;

/// Options of [`ascend_k`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AscentOptions {
    /// Most accepted or rejected trial steps.
    pub max_iterations: usize,
    /// First step length, rad.
    pub initial_step: f64,
    /// Largest step length, rad.
    pub max_step: f64,
    /// Stop when no step this long raises K.
    pub min_step: f64,
}

impl Default for AscentOptions {
    fn default() -> Self {
        Self {
            max_iterations: 400,
            initial_step: 0.02,
            max_step: 0.1,
            min_step: 1e-7,
        }
    }
}

/// Result of [`ascend_k`].
#[derive(Debug, Clone, PartialEq)]
pub struct Ascent {
    /// Final configuration (rad).
    pub theta: Vec<f64>,
    /// K there.
    pub k: f64,
    /// Accepted steps.
    pub steps: usize,
}

/// Raises K from `theta` on the manifold of `task` (None: free joint space) by max-min bundle
/// steps (see the module docs) until no step of `min_step` raises it, or K exceeds
/// `stop_above`. K never decreases.
pub fn ascend_k(
    arm: &Arm,
    task: Option<&Task>,
    theta: Vec<f64>,
    opts: AscentOptions,
    stop_above: Option<f64>,
) -> Ascent {
    let n = arm.dof();
    let m = task.map_or(0, Task::dim);
    let nullity = n.saturating_sub(m);
    let mut theta = theta;
    let mut eval = ChainEval::default();
    let mut h = opts.initial_step;
    let mut steps = 0;
    let (mut fa, mut vectors) = arm.kernel.analyze_with_vectors(&theta);
    let mut k = fa.failures.k;
    let mut direction: Option<Vec<f64>> = None;
    for _ in 0..opts.max_iterations {
        if stop_above.is_some_and(|g| k > g) || nullity == 0 || n <= 6 {
            break;
        }
        if direction.is_none() {
            arm.kernel.chain().evaluate_into(&theta, &mut eval);
            let gk = &fa.failures;
            let slope = fa.grad_k[..n].iter().map(|x| x * x).sum::<f64>().sqrt();
            let delta = (2.0 * h * slope).max(1e-10);
            let mut active: Vec<usize> =
                (0..n).filter(|&f| gk.sigma_fail[f] - k <= delta).collect();
            active.sort_by(|&a, &b| gk.sigma_fail[a].total_cmp(&gk.sigma_fail[b]));
            active.truncate(5);
            let raw: Vec<Vec<f64>> = match &vectors {
                Some(v) if nullity > 1 && active.len() > 1 => active
                    .iter()
                    .map(|&f| v.gradient(&eval, f)[..n].to_vec())
                    .collect(),
                _ => vec![fa.grad_k[..n].to_vec()],
            };
            let projector = (m > 0).then(|| NullspaceProjector::certified(&eval.columns[..n], m));
            let projected: Vec<Vec<f64>> = raw
                .iter()
                .map(|g| match &projector {
                    Some(p) => {
                        let mut out = vec![0.0; n];
                        p.project(g, &mut out);
                        out
                    }
                    None => g.clone(),
                })
                .collect();
            let d = min_norm_hull(&projected);
            let norm = d.iter().map(|x| x * x).sum::<f64>().sqrt();
            if norm.is_nan() || norm <= 1e-12 {
                break;
            }
            direction = Some(d.iter().map(|x| x / norm).collect());
        }
        let Some(d) = direction.as_ref() else { break };
        let trial: Vec<f64> = theta.iter().zip(d).map(|(t, di)| t + h * di).collect();
        let next = match task {
            Some(t) => newton(arm, t, trial, NewtonOptions::CORRECT),
            None => arm.robot.within_limits(&trial).then_some(trial),
        };
        // The threshold test K > k (a fraction of the analysis' cost) rejects most trials;
        // the analysis of an accepted one has the final word.
        let accepted = next
            .filter(|th| arm.kernel.k_exceeds(th, k))
            .and_then(|th| {
                let (fa2, v2) = arm.kernel.analyze_with_vectors(&th);
                (fa2.failures.k > k).then_some((th, fa2, v2))
            });
        match accepted {
            Some((th, fa2, v2)) => {
                theta = th;
                fa = fa2;
                vectors = v2;
                k = fa.failures.k;
                steps += 1;
                h = (h * 1.5).min(opts.max_step);
                direction = None;
            }
            None => {
                h *= 0.5;
                // A shorter step may see a different active set.
                direction = None;
                if h < opts.min_step {
                    break;
                }
            }
        }
    }
    Ascent { theta, k, steps }
}

/// The unit null vector of a 6×7 Jacobian by the generalised cross product
/// `n_i = (−1)^i det(J without column i)`: smooth along the self-motion loop, so its sign
/// orients the loop consistently. `None` at a singularity.
///
/// With A = the first six columns and b = the seventh, Cramer's rule gives
/// det(J without column i) = (−1)^{5−i}·x_i·det A for i < 6, where A x = b, so
/// n = det A·(−x, 1): one LU of A instead of seven determinants. Where A is ill-conditioned
/// (|n₆| < 10⁻³‖n‖, so x is large and inaccurate) the seven minors are taken instead.
pub(crate) fn null_vector_7(eval: &ChainEval) -> Option<[f64; 7]> {
    if eval.n != 7 {
        return None;
    }
    let a = Matrix6::from_fn(|r, c| eval.columns[c][r]);
    let b = Vector6::from_fn(|r, _| eval.columns[6][r]);
    let lu = a.lu();
    let det = lu.determinant();
    let cramer = lu.solve(&b).and_then(|x| {
        let norm2 = 1.0 + x.norm_squared();
        (det.is_finite() && det != 0.0 && norm2.is_finite() && norm2 < 1e6).then(|| {
            let mut v = [0.0; 7];
            for (vi, xi) in v.iter_mut().zip(x.iter()) {
                *vi = -det * xi;
            }
            v[6] = det;
            v
        })
    });
    unit(cramer.unwrap_or_else(|| null_vector_of_minors(eval)))
}

/// `n_i = (−1)^i det(J without column i)` from the seven 6×6 minors.
fn null_vector_of_minors(eval: &ChainEval) -> [f64; 7] {
    let mut v = [0.0; 7];
    for (i, vi) in v.iter_mut().enumerate() {
        let m = Matrix6::from_fn(|r, c| {
            let col = if c < i { c } else { c + 1 };
            eval.columns[col][r]
        });
        let det = m.determinant();
        *vi = if i % 2 == 0 { det } else { -det };
    }
    v
}

/// `v/‖v‖`; `None` when ‖v‖ is not finite or ≤ 10⁻¹².
fn unit(mut v: [f64; 7]) -> Option<[f64; 7]> {
    let norm = v.iter().map(|x| x * x).sum::<f64>().sqrt();
    if norm.is_nan() || norm <= 1e-12 {
        return None;
    }
    for x in &mut v {
        *x /= norm;
    }
    Some(v)
}

/// Options of [`trace_loop`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TraceOptions {
    /// Step along the loop, rad.
    pub step: f64,
    /// Most steps in each direction.
    pub max_steps: usize,
}

impl Default for TraceOptions {
    fn default() -> Self {
        Self {
            step: 0.05,
            max_steps: 1500,
        }
    }
}

/// A traced self-motion loop.
#[derive(Debug, Clone, PartialEq)]
pub struct Trace {
    /// The configurations visited (the start first).
    pub points: Vec<Vec<f64>>,
    /// K at each point.
    pub k: Vec<f64>,
    /// Whether the loop closed on itself (otherwise it ended at a singularity, a limit or the
    /// step budget, in both directions).
    pub closed: bool,
    /// Whether it stopped early because K exceeded the requested threshold.
    pub exceeded: bool,
}

impl Trace {
    /// Index of the largest K.
    pub fn argmax(&self) -> usize {
        self.k
            .iter()
            .enumerate()
            .max_by(|a, b| a.1.total_cmp(b.1))
            .map_or(0, |(i, _)| i)
    }
}

/// Traces the one-dimensional self-motion manifold of a 7-joint arm at the pose of `theta0`
/// by predictor (null vector) and corrector (Newton) steps, recording K; stops early when K
/// exceeds `stop_above`. For other joint counts the trace is the start point alone.
pub fn trace_loop(
    arm: &Arm,
    task: &Task,
    theta0: &[f64],
    opts: TraceOptions,
    stop_above: Option<f64>,
) -> Trace {
    let k0 = arm.k(theta0);
    let mut trace = Trace {
        points: vec![theta0.to_vec()],
        k: vec![k0],
        closed: false,
        exceeded: stop_above.is_some_and(|g| k0 > g),
    };
    if trace.exceeded || arm.dof() != 7 || task.dim() != 6 {
        return trace;
    }
    let mut eval = ChainEval::default();
    for dir in [1.0, -1.0] {
        let mut theta = theta0.to_vec();
        let mut h = opts.step;
        let mut travelled = 0.0;
        let mut steps = 0;
        while steps < opts.max_steps {
            arm.kernel.chain().evaluate_into(&theta, &mut eval);
            let Some(nv) = null_vector_7(&eval) else {
                break;
            };
            let trial: Vec<f64> = theta
                .iter()
                .zip(&nv)
                .map(|(t, v)| t + dir * h * v)
                .collect();
            let next = newton(arm, task, trial, NewtonOptions::CORRECT)
                .filter(|th| config_distance(th, &theta) < 2.0 * h);
            let Some(next) = next else {
                h *= 0.5;
                if h < opts.step * 1e-3 {
                    break;
                }
                continue;
            };
            steps += 1;
            travelled += h;
            theta = next;
            let k = arm.k(&theta);
            trace.points.push(theta.clone());
            trace.k.push(k);
            if stop_above.is_some_and(|g| k > g) {
                trace.exceeded = true;
                return trace;
            }
            if travelled > 4.0 * opts.step && config_distance(&theta, theta0) < 1.5 * opts.step {
                trace.closed = true;
                return trace;
            }
            h = (h * 1.5).min(opts.step);
        }
    }
    trace
}

/// The largest K on each self-motion loop through the configurations `solutions` (all at the
/// pose `task`): each loop not yet visited is traced and its best point refined by
/// [`ascend_k`]; one (K, θ) per loop, in the order found. Stops as soon as K > `stop_above`.
pub(crate) fn loop_maxima(
    arm: &Arm,
    task: &Task,
    solutions: &[Vec<f64>],
    trace: TraceOptions,
    stop_above: Option<f64>,
) -> Vec<(f64, Vec<f64>)> {
    let mut visited: Vec<Vec<f64>> = Vec::new();
    let mut out: Vec<(f64, Vec<f64>)> = Vec::new();
    for sol in solutions {
        if visited
            .iter()
            .any(|p| config_distance(p, sol) < 3.0 * trace.step)
        {
            continue;
        }
        let t = trace_loop(arm, task, sol, trace, stop_above);
        let i = t.argmax();
        if t.exceeded {
            out.push((t.k[i], t.points[i].clone()));
            return out;
        }
        let refined = ascend_k(
            arm,
            Some(task),
            t.points[i].clone(),
            AscentOptions::default(),
            stop_above,
        );
        let done = stop_above.is_some_and(|g| refined.k > g);
        if refined.k >= t.k[i] {
            out.push((refined.k, refined.theta));
        } else {
            out.push((t.k[i], t.points[i].clone()));
        }
        if done {
            return out;
        }
        visited.extend(t.points);
    }
    out
}

/// The largest K over `loop_maxima`, with its configuration.
pub fn global_max_k(
    arm: &Arm,
    task: &Task,
    solutions: &[Vec<f64>],
    trace: TraceOptions,
    stop_above: Option<f64>,
) -> Option<(f64, Vec<f64>)> {
    loop_maxima(arm, task, solutions, trace, stop_above)
        .into_iter()
        .max_by(|a, b| a.0.total_cmp(&b.0))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::presets::preset;
    use crate::solvers::sampling::uniform_config;
    use rand::SeedableRng;

    /// The Cramer path equals the seven minors (normalised) to round-off on random
    /// configurations of three arms, and the minors' path is taken where A is singular.
    #[test]
    fn null_vector_by_cramer_matches_the_minors() {
        let mut rng = rand::rngs::SmallRng::seed_from_u64(7);
        let mut worst = 0.0_f64;
        for name in ["optimized", "pa10", "panda"] {
            let robot = preset(name).expect("preset");
            let arm = Arm::new(robot.clone());
            for _ in 0..2000 {
                let theta = uniform_config(&robot, &mut rng);
                let eval = arm.kernel.chain().evaluate(&theta);
                let (Some(fast), Some(slow)) =
                    (null_vector_7(&eval), unit(null_vector_of_minors(&eval)))
                else {
                    continue;
                };
                let d = fast
                    .iter()
                    .zip(&slow)
                    .map(|(a, b)| (a - b).abs())
                    .fold(0.0, f64::max);
                worst = worst.max(d);
            }
        }
        assert!(worst < 1e-9, "largest difference {worst:e}");
        // PA-10 at θ = 0 is singular: no null vector of either kind.
        let robot = preset("pa10").expect("preset");
        let eval = Arm::new(robot).kernel.chain().evaluate(&[0.0; 7]);
        assert!(null_vector_7(&eval).is_none());
    }
}
