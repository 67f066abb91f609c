//! The pre-failure plans that follow a path: the recorded motion, the pseudo-inverse
//! (θ̇ = J⁺ẋ, the minimum joint speed) and the paper's gradient plan, θ̇ = J⁺ẋ +
//! (I − J⁺J)(ρ∇K + ∇I) (eq. 8 on the task's rows, K and I of [`crate::task_space`]); and the
//! check that every point of the path is within reach before any plan is followed.

use nalgebra::DMatrix;
use serde::{Deserialize, Serialize};

use super::Survival;
use crate::error::{Error, Result};
use crate::job::rng_for;
use crate::kernel::ChainEval;
use crate::solvers::FreeJoints;
use crate::solvers::path_follow::within;
use crate::solvers::reach_after_lock::reach_ik;
use crate::solvers::sampling::uniform_config;
use crate::task_space::{TaskSpace, fast_measures};

/// A pre-failure plan.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Plan {
    /// The recorded motion the path came from.
    Recorded,
    /// The pseudo-inverse: the minimum joint speed along the path.
    Pinv,
    /// The pseudo-inverse plus the self-motion along (I − J⁺J)(ρ∇K + ∇I) (eq. 8).
    Gradient,
    /// The plan that maximises P over the self-motion ([`super::optimal`]).
    Optimal,
}

impl Plan {
    /// Every plan, in the CLI's order.
    pub const ALL: [Self; 4] = [Self::Recorded, Self::Pinv, Self::Gradient, Self::Optimal];

    /// The plan's name.
    pub fn name(self) -> &'static str {
        match self {
            Self::Recorded => "recorded",
            Self::Pinv => "pinv",
            Self::Gradient => "gradient",
            Self::Optimal => "optimal",
        }
    }

    /// The plans of a list "pinv,gradient,…", or "all": every plan that applies (the
    /// recorded one only with a recorded motion). Refused naming `plan`.
    pub fn parse_list(s: &str, recorded: bool) -> Result<Vec<Self>> {
        if s.trim().eq_ignore_ascii_case("all") {
            return Ok(Self::ALL
                .into_iter()
                .filter(|p| recorded || *p != Self::Recorded)
                .collect());
        }
        s.split(',').map(Self::parse).collect()
    }

    /// The plan named `s`, refused naming `plan`.
    pub fn parse(s: &str) -> Result<Self> {
        Self::ALL
            .into_iter()
            .find(|p| p.name().eq_ignore_ascii_case(s.trim()))
            .ok_or_else(|| {
                Error::field(
                    "plan",
                    format!(
                        "unknown plan '{}': expected recorded, pinv, gradient, optimal or all",
                        s.chars().take(40).collect::<String>().escape_debug()
                    ),
                )
            })
    }
}

/// IK starts per sample when checking that the path is within reach.
const REACH_STARTS: u64 = 32;

/// Refuses a path with a sample no configuration inside the joint limits reaches (certified
/// IK from the previous sample's solution, then from seeded random starts), naming the sample.
pub(super) fn check_reachable(run: &Survival) -> Result<()> {
    let mut last = run.config.start.clone();
    for k in 0..run.config.path.len() {
        last = reach_sample(run, k, &last)?;
    }
    Ok(())
}

/// A certified configuration inside the limits at sample `k` (from `last`, the previous
/// sample's, then from seeded random starts), or the error naming the sample.
pub(super) fn reach_sample(run: &Survival, k: usize, last: &[f64]) -> Result<Vec<f64>> {
    let robot = &run.arm.robot;
    let chain = run.arm.kernel.chain();
    let path = &run.config.path;
    let free = FreeJoints::all(robot.dof());
    let mut eval = ChainEval::default();
    let task = path.task(k);
    let mut found = reach_ik(robot, chain, &task, &free, run.limits(), last, &mut eval);
    let mut rng = rng_for(run.config.seed, 0x0072_6561_6368, k as u64);
    for _ in 0..REACH_STARTS {
        if found.is_some() {
            break;
        }
        let start = uniform_config(robot, &mut rng);
        found = reach_ik(robot, chain, &task, &free, run.limits(), &start, &mut eval);
    }
    found.ok_or_else(|| {
        let p = path.frame(k).translation;
        Error::field(
            "path",
            format!(
                "sample {} (t = {} s, tool point ({:.4}, {:.4}, {:.4}) m) is out of reach of robot '{}' inside its joint limits",
                k + 1,
                path.times()[k],
                p.x,
                p.y,
                p.z,
                robot.name()
            ),
        )
    })
}

/// The recorded, pseudo-inverse or gradient plan's θ at every sample, or why it cannot follow
/// the path.
pub(super) fn follow_plan(
    run: &Survival,
    plan: Plan,
) -> std::result::Result<Vec<Vec<f64>>, String> {
    let follower = run.follower();
    let followed = match plan {
        Plan::Recorded => return recorded(run),
        Plan::Pinv => follower.follow(0, &run.config.start, None, None, true),
        Plan::Gradient => {
            let step = |theta: &[f64], eval: &mut ChainEval| gradient_step(run, theta, eval);
            follower.follow(0, &run.config.start, None, Some(&step), true)
        }
        Plan::Optimal => return Err("the optimal plan is not followed".into()),
    };
    match followed.stop {
        None => Ok(followed.theta),
        Some((t, stop)) => Err(format!(
            "the {} plan stops at t = {t:.4} s before any failure: {}",
            plan.name(),
            stop.describe(None)
        )),
    }
}

/// The recorded motion, checked inside the limits and on the path.
fn recorded(run: &Survival) -> std::result::Result<Vec<Vec<f64>>, String> {
    let rec = run.config.recorded.clone().ok_or("no recorded motion")?;
    for (k, q) in rec.iter().enumerate() {
        if let Some(i) = q
            .iter()
            .zip(run.limits())
            .position(|(&t, &l)| !within(t, l))
        {
            return Err(format!(
                "the recorded motion puts joint {} outside its limits at sample {}",
                i + 1,
                k + 1
            ));
        }
    }
    Ok(rec)
}

/// ρK + I of the task at `theta`.
fn objective(run: &Survival, theta: &[f64], eval: &mut ChainEval) -> f64 {
    let m = fast_measures(&run.arm.kernel, theta, run.config.path.space, eval);
    run.config.rho * m.k + m.isotropy
}

/// ∇(ρK + I) of the task at `theta`: the kernel's analytic gradients (eqs. 11–17) for a pose,
/// central differences of the closed-form task measures for planar and position tasks.
fn objective_gradient(run: &Survival, theta: &[f64], eval: &mut ChainEval) -> Vec<f64> {
    let n = theta.len();
    if run.config.path.space == TaskSpace::Pose {
        let a = run.arm.kernel.analyze(theta);
        return (0..n)
            .map(|i| run.config.rho * a.grad_k[i] + a.grad_i[i])
            .collect();
    }
    let h = 1e-6;
    let mut q = theta.to_vec();
    (0..n)
        .map(|i| {
            q[i] = theta[i] + h;
            let up = objective(run, &q, eval);
            q[i] = theta[i] - h;
            let down = objective(run, &q, eval);
            q[i] = theta[i];
            (up - down) / (2.0 * h)
        })
        .collect()
}

/// The gradient plan's self-motion at `theta`: (I − J⁺J)∇(ρK + I) scaled to at most
/// `gradient_step_deg`, halved (up to three times) until ρK + I rises at first order along it.
fn gradient_step(run: &Survival, theta: &[f64], eval: &mut ChainEval) -> Option<Vec<f64>> {
    let g = objective_gradient(run, theta, eval);
    let j = run.config.path.space.jacobian(&run.arm.robot, theta);
    let pinv = j.clone().pseudo_inverse(1e-12).ok()?;
    let g = DMatrix::from_column_slice(g.len(), 1, &g);
    let pg = &g - &pinv * (&j * &g);
    let biggest = pg.amax();
    if !(biggest.is_finite() && biggest > 0.0) {
        return None;
    }
    let mut scale = (run.config.gradient_step_deg.to_radians() / biggest).min(1.0);
    let before = objective(run, theta, eval);
    for _ in 0..4 {
        let delta: Vec<f64> = pg.iter().map(|x| x * scale).collect();
        let q: Vec<f64> = theta.iter().zip(&delta).map(|(t, d)| t + d).collect();
        if objective(run, &q, eval) > before {
            return Some(delta);
        }
        scale *= 0.5;
    }
    None
}
