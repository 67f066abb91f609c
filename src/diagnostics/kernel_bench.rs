//! In-app throughput of the fast kernel ([`ftarm::kernel`]) and the stepper: how many K
//! evaluations (eq. 3), K > 0.2 threshold tests and eq. 8 stepper steps per second this build
//! runs, and how long one trace of the self-motion manifold through the robot's home
//! configuration takes (as `ftarm bench`'s `manifold_trace_ms`), on the seeded uniform random
//! configurations of `ftarm bench`
//! ([`ftarm::workload`], seed 1) of the current robot. The web build runs it once when the
//! page URL has `?kernelbench` and publishes the figures in the status element, so that the
//! browser test can report wasm throughput next to native `ftarm bench --configurations 20000`.

use std::hint::black_box;

use serde::Serialize;
use web_time::Instant;

use ftarm::analysis::Control;
use ftarm::analysis::self_motion_manifold::{ManifoldConfig, trace_manifold};
use ftarm::kernel::FaultKernel;
use ftarm::kernel::batch::k_batch;
use ftarm::model::robot::Robot;
use ftarm::workload;

/// Configurations per K and K > 0.2 pass (the stepper uses the first [`workload::STARTS`]).
const CONFIGURATIONS: usize = 20_000;
/// Seed of the configurations (`ftarm bench`'s default).
const SEED: u64 = 1;
/// Untimed warm-up per figure, seconds: the browser first runs baseline (Liftoff) code and
/// swaps in optimised code while it runs; on a fresh page the first passes of K take up to 3×
/// longer, for about 0.3 s.
const WARM_UP_S: f64 = 0.5;
/// Least time spent timing each figure after the warm-up, seconds.
const MIN_TIME_S: f64 = 0.25;

/// Measured throughput, operations per second.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct KernelBench {
    /// K evaluations per second (one thread).
    pub k_per_s: f64,
    /// K > 0.2 tests per second (one thread).
    pub threshold_per_s: f64,
    /// Stepper steps per second on [`workload::stepper_steps`] (one thread).
    pub stepper_step_per_s: f64,
    /// Configurations timed.
    pub configurations: usize,
    /// One trace of the self-motion manifold through the home configuration (default
    /// resolution, no IK starts), milliseconds.
    pub manifold_trace_ms: f64,
    /// Points of that trace's component.
    pub manifold_points: usize,
}

/// `(operations, seconds)` of `work`.
fn timed(work: impl FnOnce() -> usize) -> (usize, f64) {
    let t0 = Instant::now();
    let ops = work();
    (ops, t0.elapsed().as_secs_f64())
}

/// Operations per second of `pass` (which returns its operations and the seconds it timed):
/// passes for [`WARM_UP_S`] untimed, then until [`MIN_TIME_S`] has been timed.
fn rate(mut pass: impl FnMut() -> (usize, f64)) -> f64 {
    let warm_up = Instant::now();
    while warm_up.elapsed().as_secs_f64() < WARM_UP_S {
        pass();
    }
    let (mut ops, mut secs) = (0, 0.0);
    while ops == 0 || secs < MIN_TIME_S {
        let (o, s) = pass();
        if o == 0 {
            return 0.0;
        }
        ops += o;
        secs += s;
    }
    ops as f64 / secs.max(1e-9)
}

/// Times the kernel, the stepper and the manifold trace on `robot` (blocks for about 3.5 s).
pub fn run(robot: &Robot) -> KernelBench {
    let kernel = FaultKernel::new(robot);
    let n = robot.dof();
    let thetas = workload::random_configurations(n, CONFIGURATIONS, SEED);
    let mut ks = vec![0.0; CONFIGURATIONS];
    let k_per_s = rate(|| {
        timed(|| {
            k_batch(&kernel, black_box(&thetas), &mut ks);
            CONFIGURATIONS
        })
    });
    let threshold_per_s = rate(|| {
        timed(|| {
            black_box(
                thetas
                    .chunks_exact(n)
                    .filter(|t| kernel.k_exceeds(black_box(t), 0.2))
                    .count(),
            );
            CONFIGURATIONS
        })
    });
    let stepper_step_per_s = rate(|| {
        let mut steppers = workload::steppers(robot, &thetas);
        timed(|| workload::run_steps(&mut steppers))
    });
    let config = ManifoldConfig::default();
    let trace = || trace_manifold(robot, robot.home(), &config, Control::silent());
    let manifold_points = trace().map_or(0, |m| m.components[0].points.len());
    let traces_per_s = rate(|| timed(|| usize::from(black_box(trace().is_ok()))));
    black_box(&ks);
    KernelBench {
        k_per_s,
        threshold_per_s,
        stepper_step_per_s,
        configurations: CONFIGURATIONS,
        manifold_trace_ms: if traces_per_s > 0.0 {
            1e3 / traces_per_s
        } else {
            0.0
        },
        manifold_points,
    }
}

/// Whether the page asked for the benchmark (`?kernelbench` in the URL's query); never natively.
pub fn requested() -> bool {
    #[cfg(target_arch = "wasm32")]
    {
        web_sys::window()
            .and_then(|w| w.location().search().ok())
            .is_some_and(|q| q.contains("kernelbench"))
    }
    #[cfg(not(target_arch = "wasm32"))]
    {
        false
    }
}
