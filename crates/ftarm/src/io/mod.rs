//! Reading inputs: robots by preset or path ([`robot_file`], native only, read through
//! `crate::file`'s bounded reads); raw Jacobian matrices ([`matrix_file`], for eq. 5 and other
//! printed matrices); recorded joint trajectories θ(t) ([`joint_trajectory`]) from CSV or JSON
//! ([`joint_trajectory_text`]) or ROS 2 bags ([`ros2_bag`]).

pub mod joint_trajectory;
pub mod joint_trajectory_text;
pub mod matrix_file;
#[cfg(not(target_arch = "wasm32"))]
pub mod robot_file;
pub mod ros2_bag;
