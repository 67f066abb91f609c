//! The solvers that every motion on a self-motion manifold shares, one of each, and the
//! blocks the studies ([`crate::analysis`]) are built of: the eq. 8 stepper
//! ([`crate::stepper`]), the IK ([`ik`]) and the max-min ascent of K ([`manifold`]) all use them.
//!
//! - [`arm`]: a robot with its fast kernel;
//! - [`sampling`]: uniform joint configurations, uniform positions in a ball, Haar-uniform
//!   rotations;
//! - [`ik`]: damped Newton to a 6-D pose or a 3-D position, from many starts;
//! - [`manifold`]: ascent of K on a self-motion manifold, with a max-min bundle at the kinks
//!   where the worst failure switches, and tracing of the one-dimensional self-motion loops
//!   of a 7-joint arm;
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

pub mod arm;
pub mod free_joints;
pub mod ik;
pub mod manifold;
pub mod min_norm_hull;
pub mod newton;
pub mod path_follow;
pub mod projector;
pub mod reach_after_lock;
pub mod sampling;
pub mod task;
pub mod task_path;

pub use arm::Arm;
pub use free_joints::FreeJoints;
pub use min_norm_hull::min_norm_hull;
pub use newton::{Damping, NewtonOptions, correct};
pub use projector::{GramSolver, NullspaceProjector, project_svd};
pub use task::Task;
