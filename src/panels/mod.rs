//! The panels and windows: joints, self-motion, the fσm chart and readouts, the robot panel and its editors, the Analyses, Manifold and Compare windows.

pub mod analysis_panel;
pub mod analysis_views;
pub mod chain_picker;
pub mod compare_panel;
pub mod dh_editor;
pub mod failure_chart;
pub mod joint_panel;
pub mod length_scale_control;
pub mod manifold_glide;
pub mod manifold_panel;
pub mod readouts;
pub mod robot_file;
pub mod robot_panel;
pub mod selfmotion_panel;
pub mod volume_panel;
