//! Seeded uniform random configurations, the inputs of every benchmark.

use rand::rngs::SmallRng;
use rand::{Rng, SeedableRng};

/// `count` configurations of `n` joints uniform in [−π, π)ⁿ, drawn from `SmallRng` seeded
/// with `seed`, flattened (configuration i is `[i * n..(i + 1) * n]`).
pub fn random_configurations(n: usize, count: usize, seed: u64) -> Vec<f64> {
    let mut rng = SmallRng::seed_from_u64(seed);
    (0..n * count)
        .map(|_| rng.random_range(-std::f64::consts::PI..std::f64::consts::PI))
        .collect()
}
