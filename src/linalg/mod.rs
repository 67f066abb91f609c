//! Small dense linear algebra used by the core, one decomposition a file.

pub mod damped_pinv;
pub mod nullspace;
pub mod svd;
