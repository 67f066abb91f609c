//! In-app throughput of the fast kernel ([`crate::kernel`]): how many K evaluations (eq. 3)
//! and K > 0.2 threshold tests per second this build runs, on seeded uniform random
//! configurations of the current robot. The web build runs it once when the page URL has
//! `?kernelbench` and publishes the figures in the status element, so that the browser test
//! can report wasm throughput next to native `ftarm bench`.

use rand::rngs::SmallRng;
use rand::{Rng, SeedableRng};
use serde::Serialize;
use web_time::Instant;

use crate::kernel::FaultKernel;
use crate::robot::Robot;

/// Evaluations per measurement.
const CONFIGURATIONS: usize = 20_000;

/// Measured kernel throughput, operations per second.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct KernelBench {
    /// K evaluations per second (one thread).
    pub k_per_s: f64,
    /// K > 0.2 tests per second (one thread).
    pub threshold_per_s: f64,
    /// Configurations timed.
    pub configurations: usize,
}

/// Times the kernel on `robot` (takes a few tens of milliseconds).
pub fn run(robot: &Robot) -> KernelBench {
    let kernel = FaultKernel::new(robot);
    let n = robot.dof();
    let mut rng = SmallRng::seed_from_u64(1);
    let thetas: Vec<f64> = (0..CONFIGURATIONS * n)
        .map(|_| rng.random_range(-std::f64::consts::PI..std::f64::consts::PI))
        .collect();
    let per_second = |f: &dyn Fn(&[f64]) -> bool| {
        let t0 = Instant::now();
        std::hint::black_box(thetas.chunks_exact(n).filter(|t| f(t)).count());
        CONFIGURATIONS as f64 / t0.elapsed().as_secs_f64().max(1e-9)
    };
    KernelBench {
        k_per_s: per_second(&|t| kernel.k(t) > 0.0),
        threshold_per_s: per_second(&|t| kernel.k_exceeds(t, 0.2)),
        configurations: CONFIGURATIONS,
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
