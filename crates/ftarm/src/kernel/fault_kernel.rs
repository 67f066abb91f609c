//! [`FaultKernel`]: a robot prepared for fast, allocation-free evaluation of K (eq. 3), the
//! threshold test K > γ and the measures with ∇K and ∇I (eqs. 11–17).

use std::cell::RefCell;

use super::chain::{Chain, ChainEval};
use super::failure::{FailureValues, failure_values, k_only};
use super::gradients::{FastAnalysis, analyze_with_gradients};
use super::threshold::k_exceeds;
use crate::model::robot::Robot;

thread_local! {
    /// One evaluation buffer per thread for the per-configuration methods: a fresh
    /// [`ChainEval`] (3 KiB, sized for 32 joints) would be zeroed on every call, which costs
    /// about as much as the FK itself.
    static SCRATCH: RefCell<ChainEval> = RefCell::new(ChainEval::default());
}

/// The fast path for one robot. Cheap to clone; `Sync`, so one kernel serves every thread.
#[derive(Debug, Clone, PartialEq)]
pub struct FaultKernel {
    chain: Chain,
}

impl FaultKernel {
    /// Prepares `robot`.
    pub fn new(robot: &Robot) -> Self {
        Self {
            chain: Chain::new(robot),
        }
    }

    /// Number of joints n.
    pub fn dof(&self) -> usize {
        self.chain.dof()
    }

    /// The prepared DH chain.
    pub fn chain(&self) -> &Chain {
        &self.chain
    }

    /// FK and the Jacobian at `theta` (rad, length n).
    pub fn evaluate(&self, theta: &[f64]) -> ChainEval {
        self.chain.evaluate(theta)
    }

    /// `f` of the evaluation at `theta`, in this thread's buffer (entries past n may hold an
    /// earlier robot's values; everything here reads only the first n).
    #[inline]
    fn with_eval<R>(&self, theta: &[f64], f: impl FnOnce(&ChainEval) -> R) -> R {
        SCRATCH.with(|cell| {
            if let Ok(mut eval) = cell.try_borrow_mut() {
                self.chain.evaluate_into(theta, &mut eval);
                f(&eval)
            } else {
                // Re-entered from inside `f` (not done here, but harmless): a fresh buffer.
                f(&self.chain.evaluate(theta))
            }
        })
    }

    /// fσm for every f, K and F at `theta`.
    #[inline]
    pub fn failure_values(&self, theta: &[f64]) -> FailureValues {
        self.with_eval(theta, |eval| failure_values(&eval.columns[..eval.n]))
    }

    /// K = min_f fσm (eq. 3) at `theta`.
    #[inline]
    pub fn k(&self, theta: &[f64]) -> f64 {
        self.with_eval(theta, |eval| k_only(&eval.columns[..eval.n]))
    }

    /// Whether K > γ at `theta` (see `super::threshold`).
    #[inline]
    pub fn k_exceeds(&self, theta: &[f64], gamma: f64) -> bool {
        self.with_eval(theta, |eval| k_exceeds(&eval.columns[..eval.n], gamma))
    }

    /// fσm, K, F, σ₁, σ₆, I, ∇K and ∇I at `theta`.
    #[inline]
    pub fn analyze(&self, theta: &[f64]) -> FastAnalysis {
        self.with_eval(theta, analyze_with_gradients)
    }
}
