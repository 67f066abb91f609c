//! The solvers that every motion on a self-motion manifold shares, one of each: the eq. 8
//! stepper ([`crate::stepper`]), the IK of the studies ([`crate::analysis::ik`]) and the
//! max-min ascent of K ([`crate::analysis::manifold`]) all use them.
//!
//! - [`task`]: what the end effector must hold — a 6-D pose or a 3-D position — and its
//!   residual (footnote 1 of the paper);
//! - [`free_joints`]: the joints a solver may move (the others are locked);
//! - [`projector`]: the nullspace projection `(I − J⁺J) g` of eq. 8 and the minimum-norm solve
//!   `J⁺e`: one LDLᵀ of the Gram matrix JJᵀ, with the rank-revealing SVD as the fallback;
//! - [`newton`]: the Newton pose corrector `Δθ = J⁺e` that brings a configuration back to the
//!   task, damped Levenberg-style for IK from far away or only near singularities for the
//!   stepper's small corrections;
//! - [`mod@min_norm_hull`]: the minimum-norm point of the convex hull of a few projected gradients,
//!   the max-min ascent direction at a kink of K = min_f ᶠσm (eq. 3).

pub mod free_joints;
pub mod min_norm_hull;
pub mod newton;
pub mod projector;
pub mod reach_after_lock;
pub mod task;

pub use free_joints::FreeJoints;
pub use min_norm_hull::min_norm_hull;
pub use newton::{Damping, NewtonOptions, correct};
pub use projector::{GramSolver, NullspaceProjector, project_svd};
pub use task::Task;
