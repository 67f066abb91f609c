//! The fast path: K (eq. 3), the threshold test K > γ and the measures with ∇K and ∇I
//! (eqs. 11–17) without allocation and without n + 1 SVDs per configuration.
//!
//! [`crate::reference::measures::analyze`] is the reference: it builds J (eq. 1) and runs a full f64 SVD
//! of J and of every failure Jacobian ᶠJ (eq. 2). This module computes the same numbers as:
//!
//! 1. **FK and J** in closed form on fixed-size arrays (`chain`), the n `sin_cos` eight at a
//!    time (`linalg::sincos`).
//! 2. **One Gram matrix** G = JJᵀ (`linalg::sym6`); every ᶠJᶠJᵀ is the rank-1 downdate
//!    G − j_f j_fᵀ, so fσm² is the smallest eigenvalue of a 6×6 symmetric matrix.
//! 3. **λ₆ without an eigendecomposition** (`linalg::tridiagonal`, `linalg::extreme_eigen`): Householder
//!    tridiagonalisation, then Laguerre's iteration on the Sturm sequence from below, which
//!    converges monotonically and cubically. All n failures (and J) go through it together,
//!    one per SIMD lane (`linalg::lanes`) for `failure::failure_values` and the gradients.
//! 4. **K alone** (`failure::k_only`) is a branch and bound on one LDLᵀ of G: failures are
//!    visited from the smallest det(ᶠJᶠJᵀ) = det G·(1 − j_fᵀG⁻¹j_f) (determinant lemma) and
//!    skipped when `G − j_f j_fᵀ − τI ≻ 0` for τ just above the best λ₆ so far (Haynsworth:
//!    one LDLᵀ of G − τI and a triangular solve per failure). The survivors (1.2 per random
//!    configuration) get inverse iteration through Sherman–Morrison on G's factors, certified
//!    by Temple's bound with λ₅ ≥ λ₆(G) ≥ 1/tr G⁻¹; the tridiagonal path is its fallback.
//! 5. **Threshold** (`threshold`): K > γ ⇔ every G − j_f j_fᵀ − γ²I ≻ 0 ⇔ G − γ²I ≻ 0 and
//!    j_fᵀ(G − γ²I)⁻¹j_f < 1 for all f: one LDLᵀ and n triangular solves.
//! 6. **Gradients** (`gradients`): u from inverse iteration, v = ᶠJᵀu/‖ᶠJᵀu‖, σ₁ of J from a
//!    scalar tridiagonal of −G, and the O(n) contraction of eq. 13.
//! 7. **One stepper step's analysis** (`ascent`): K, F, the runner-up failure, I and their
//!    gradients without every fσm — the two smallest failures by the branch and bound of 4,
//!    each solved by a secular iteration `x = (G − ρI)⁻¹j_f` certified by Temple's and the
//!    Davis–Kahan bounds.
//!
//! # What the fast path trades, and where it falls back
//!
//! Squaring J loses precision: λ₆ of a Gram matrix is only known to O(ε·tr G) absolutely, so
//! √λ₆ alone is accurate to ≈ ε·tr G / (2σ²) relatively and to only ≈ √ε·‖J‖ near a
//! singularity. The kernel therefore
//!
//! - returns √λ₆ directly only when λ₆ ≥ `smallest_singular::DIRECT_RATIO`·tr G
//!   (relative error ≲ 1e-13);
//! - otherwise recomputes σ = ‖ᶠJᵀu‖ from the unsquared columns with the eigenvector u, an
//!   error second order in u's angle error, so small and zero fσm come out to ≈ ε‖J‖
//!   absolute (the PA-10's structurally zero K stays ~1e-16);
//! - falls back to the exact SVD of ᶠJ (`fallback`, the reference's own routine) when a
//!   Sturm count shows λ₅ − λ₆ < `smallest_singular::GAP_RATIO`·tr G (u is then not
//!   determined well enough to certify σ), or when anything is non-finite;
//! - for the gradients, takes the singular vectors from the exact SVD when σ² <
//!   `gradients::VECTOR_RATIO`·tr G, where v = ᶠJᵀu/σ would lose digits.
//!
//! In `failure::k_only` a value from inverse iteration is the Rayleigh quotient ‖ᶠJᵀx‖²
//! itself, accepted only when Temple's bound puts it within 2e-12 (relative) or 1e-13 (on σ,
//! absolute) of λ₆. [`FailureValues::fallbacks`] counts the SVD fallbacks. The threshold
//! test has no fallback: it may disagree with K > γ only where |K² − γ²| ≲ ε·tr G. Ties
//! between failures (and between σ₅ and σ₆) are resolved by round-off, as in the reference;
//! ∇K there is a one-sided derivative (see [`crate::reference::gradients`]).
//!
//! The fast path covers fσm, K, F, σ₁, σ₆, I and their gradients, and σ_ave (eq. 6, `sigma_ave`:
//! every eigenvalue of G by implicit QL on the same tridiagonal, for the design search);
//! σ₂…σ₅ and the bound of eq. 4 remain with [`crate::reference::measures::analyze`].

pub(crate) mod ascent;
pub mod batch;
pub(crate) mod chain;
pub(crate) mod failure;
pub(crate) mod fallback;
pub mod fast_measures;
pub(crate) mod fault_kernel;
pub(crate) mod gradients;
pub(crate) mod sigma_ave;
pub(crate) mod smallest_singular;
pub(crate) mod threshold;

pub use ascent::{AscentAnalysis, analyze_ascent, analyze_ascent_within};
pub use chain::{Chain, ChainEval, Column, Vec3};
pub use failure::FailureValues;
pub use fast_measures::{FastMeasures, fast_measures, fast_measures_lanes, k_of_columns};
pub use fault_kernel::FaultKernel;
pub use gradients::{
    FailureVectors, FastAnalysis, Probes, RunnerUp, analyze_with_failure_vectors,
    analyze_with_runner_up,
};
pub use sigma_ave::{SigmaAveLanes, sigma_ave_of};
