//! The joints a solver may move: all of them, or all but the locked ones.

use crate::kernel::{ChainEval, Column};
use crate::model::robot::MAX_JOINTS;

/// A joint vector on the stack (entries past the arm's joint count are zero).
pub type JointVec = [f64; MAX_JOINTS];

/// The free joints of an n-joint arm: 0-based indices, increasing.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct FreeJoints {
    index: Vec<usize>,
    /// Whether every joint is free (no copy of the columns needed).
    all: bool,
}

impl FreeJoints {
    /// Every joint of an `n`-joint arm.
    pub fn all(n: usize) -> Self {
        Self {
            index: (0..n).collect(),
            all: true,
        }
    }

    /// The joints of an `n`-joint arm that are not in `locked` (0-based).
    pub fn without(n: usize, locked: &[usize]) -> Self {
        let index: Vec<usize> = (0..n).filter(|i| !locked.contains(i)).collect();
        Self {
            all: index.len() == n,
            index,
        }
    }

    /// Number of free joints.
    pub fn len(&self) -> usize {
        self.index.len()
    }

    /// Whether no joint is free.
    pub fn is_empty(&self) -> bool {
        self.index.is_empty()
    }

    /// Whether every joint is free.
    pub fn is_all(&self) -> bool {
        self.all
    }

    /// The free joints' 0-based indices, increasing.
    pub fn index(&self) -> &[usize] {
        &self.index
    }

    /// Calls `f` with the free joints' Jacobian columns at `eval`.
    #[inline]
    pub fn with_columns<R>(&self, eval: &ChainEval, f: impl FnOnce(&[Column]) -> R) -> R {
        if self.all {
            f(&eval.columns[..eval.n])
        } else {
            let mut buf = [[0.0; 6]; MAX_JOINTS];
            for (b, &i) in buf.iter_mut().zip(&self.index) {
                *b = eval.columns[i];
            }
            f(&buf[..self.index.len()])
        }
    }

    /// `ρ·g_k[i] + g_i[i]` for each free joint i (the gradient of ρK + I, eq. 8, restricted).
    pub fn restrict(&self, rho: f64, g_k: &[f64], g_i: &[f64]) -> JointVec {
        let mut out = [0.0; MAX_JOINTS];
        for (o, &i) in out.iter_mut().zip(&self.index) {
            *o = rho * g_k[i] + g_i[i];
        }
        out
    }
}
