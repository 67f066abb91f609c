//! Rigid-body math: homogeneous frames ([`frame`]) and the pose error that holds the end
//! effector still during self-motion ([`pose_error`], footnote 1 of the paper).

pub mod frame;
pub mod pose_error;
