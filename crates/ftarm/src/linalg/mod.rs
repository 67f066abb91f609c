//! Dense linear algebra for the core, one decomposition a file; it depends on nothing else in
//! the crate.
//!
//! - [`svd`]: the one-sided Jacobi SVD of a 6×n matrix (the reference measures, the kernel's
//!   fallback and the stepper's rank-revealing projection);
//! - [`damped_pinv`]: damped and normal-equation least squares through the SVD;
//! - `sym6`: packed symmetric 6×6 matrices, the Gram matrix G = JJᵀ and its rank-1
//!   downdates G − j_f j_fᵀ (eq. 2 squared);
//! - `ldlt`: LDLᵀ of a symmetric 6×6 matrix with its inertia (the positivity tests);
//! - `tridiagonal`: Householder tridiagonalisation, one matrix per SIMD lane;
//! - `extreme_eigen`: the smallest and largest eigenvalues of a tridiagonal matrix by
//!   Laguerre's iteration on Sturm sequences, and inverse iteration;
//! - `lanes` and `sincos`: the eight-lane f64 vectors and their `sin_cos`.

pub mod damped_pinv;
pub(crate) mod extreme_eigen;
pub(crate) mod lanes;
pub(crate) mod ldlt;
pub(crate) mod sincos;
pub mod svd;
pub(crate) mod sym6;
pub(crate) mod tridiagonal;

/// A 6-vector: a column of a 6×n matrix such as the Jacobian (linear rows on top).
pub type Column = [f64; 6];
