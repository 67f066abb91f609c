//! The arm and what is saved: the model (robot, θ, locks, measures), the self-motion and its pacing, the saved state, permalinks and file dialogs.

pub mod camera;
pub mod file_io;
pub mod model;
pub mod pacing;
pub mod permalink;
pub mod persistence;
pub mod presets;
pub mod saved;
pub mod selfmotion;

pub use saved::{State, ViewSettings};
