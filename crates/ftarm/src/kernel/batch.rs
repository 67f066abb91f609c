//! K over many configurations at once, sequentially or across every core with rayon.
//! Configurations are stored row-major: configuration c is `thetas[c·n .. (c+1)·n]`.

use super::fault_kernel::FaultKernel;

/// Configurations per rayon task: large enough to amortise scheduling (≈ 0.2 ms each).
#[cfg(not(target_arch = "wasm32"))]
const CHUNK: usize = 256;

/// K of every configuration in `thetas` into `out` (`out.len()` = number of configurations).
pub fn k_batch(kernel: &FaultKernel, thetas: &[f64], out: &mut [f64]) {
    let n = kernel.dof();
    debug_assert_eq!(thetas.len(), n * out.len(), "thetas and out disagree");
    for (k, theta) in out.iter_mut().zip(thetas.chunks_exact(n)) {
        *k = kernel.k(theta);
    }
}

/// [`k_batch`] on rayon's global pool (or the pool it is installed in).
#[cfg(not(target_arch = "wasm32"))]
pub fn k_batch_parallel(kernel: &FaultKernel, thetas: &[f64], out: &mut [f64]) {
    use rayon::prelude::*;
    let n = kernel.dof();
    debug_assert_eq!(thetas.len(), n * out.len(), "thetas and out disagree");
    out.par_chunks_mut(CHUNK)
        .zip(thetas.par_chunks(CHUNK * n))
        .for_each(|(o, t)| k_batch(kernel, t, o));
}

/// Whether K > γ for every configuration in `thetas`, into `out` (`out.len()` = number of
/// configurations).
pub fn k_exceeds_batch(kernel: &FaultKernel, thetas: &[f64], gamma: f64, out: &mut [bool]) {
    let n = kernel.dof();
    debug_assert_eq!(thetas.len(), n * out.len(), "thetas and out disagree");
    for (above, theta) in out.iter_mut().zip(thetas.chunks_exact(n)) {
        *above = kernel.k_exceeds(theta, gamma);
    }
}

/// [`k_exceeds_batch`] on rayon's global pool (or the pool it is installed in).
#[cfg(not(target_arch = "wasm32"))]
pub fn k_exceeds_batch_parallel(
    kernel: &FaultKernel,
    thetas: &[f64],
    gamma: f64,
    out: &mut [bool],
) {
    use rayon::prelude::*;
    let n = kernel.dof();
    debug_assert_eq!(thetas.len(), n * out.len(), "thetas and out disagree");
    out.par_chunks_mut(CHUNK)
        .zip(thetas.par_chunks(CHUNK * n))
        .for_each(|(o, t)| k_exceeds_batch(kernel, t, gamma, o));
}

/// How many configurations pass K > γ, across every core.
#[cfg(not(target_arch = "wasm32"))]
pub fn count_exceeding_parallel(kernel: &FaultKernel, thetas: &[f64], gamma: f64) -> usize {
    use rayon::prelude::*;
    let n = kernel.dof();
    thetas
        .par_chunks(CHUNK * n)
        .map(|t| {
            t.chunks_exact(n)
                .filter(|th| kernel.k_exceeds(th, gamma))
                .count()
        })
        .sum()
}
