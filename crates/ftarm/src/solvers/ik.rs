//! Inverse kinematics to a 6D pose or a 3D position (§IV.A decides reachability by IK): the
//! crate's one Newton corrector ([`crate::solvers::newton`]) with Levenberg damping from
//! random starts, and the same corrector keeping a configuration on a self-motion manifold.

use rand::Rng;

use super::Arm;
use super::sampling::{config_distance, uniform_config};
use crate::kernel::ChainEval;
use crate::solvers::{FreeJoints, correct};

pub use crate::reference::kinematics::end_frame;
pub use crate::solvers::{NewtonOptions, Task};

/// Newton from `theta` towards `task` on every joint; `Some(θ)` within the tolerance and the
/// joint limits.
pub fn newton(
    arm: &Arm,
    task: &Task,
    mut theta: Vec<f64>,
    opts: NewtonOptions,
) -> Option<Vec<f64>> {
    let mut eval = ChainEval::default();
    let free = FreeJoints::all(arm.dof());
    let (ep, eo) = correct(
        arm.kernel.chain(),
        task,
        &free,
        &mut theta,
        &mut eval,
        &opts,
    )?;
    (ep <= opts.tolerance && eo <= opts.tolerance && arm.robot.within_limits(&theta))
        .then_some(theta)
}

/// IK from `starts` uniform random configurations drawn from `rng` (plus `extra` starts
/// first): every distinct solution found (solutions closer than `distinct` rad in wrapped joint
/// distance count as one).
pub fn solve_from_starts(
    arm: &Arm,
    task: &Task,
    extra: &[Vec<f64>],
    starts: usize,
    rng: &mut impl Rng,
    distinct: f64,
) -> Vec<Vec<f64>> {
    let mut found: Vec<Vec<f64>> = Vec::new();
    solve_until(arm, task, extra, starts, rng, distinct, &mut found, |_| {
        true
    });
    found
}

/// [`solve_from_starts`] appending to `found` (which may hold solutions already), calling
/// `more(found)` after each new solution and stopping as soon as it returns false. Every
/// random start is drawn from `rng` whether or not it is used, so `rng` ends in the same state
/// and `found` is a prefix of what the full search finds.
#[expect(
    clippy::too_many_arguments,
    reason = "solve_from_starts' arguments and the stop rule"
)]
pub fn solve_until(
    arm: &Arm,
    task: &Task,
    extra: &[Vec<f64>],
    starts: usize,
    rng: &mut impl Rng,
    distinct: f64,
    found: &mut Vec<Vec<f64>>,
    mut more: impl FnMut(&[Vec<f64>]) -> bool,
) {
    let randoms: Vec<Vec<f64>> = (0..starts)
        .map(|_| uniform_config(&arm.robot, rng))
        .collect();
    let first = found.len();
    for start in extra.iter().chain(&randoms) {
        if let Some(sol) = newton(arm, task, start.clone(), NewtonOptions::SOLVE)
            && found[first..]
                .iter()
                .all(|f| config_distance(f, &sol) > distinct)
        {
            found.push(sol);
            if !more(found) {
                return;
            }
        }
    }
}
