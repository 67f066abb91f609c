//! # ftarm — kinematic fault tolerance of redundant robot arms
//!
//! A headless core for the measures of Ben-Gharbia, Maciejewski and Roberts, "Modifying the
//! Kinematic Structure of an Anthropomorphic Arm to Improve Fault Tolerance", ICRA 2015:
//! DH kinematics and the geometric Jacobian, the failure singular values fσm and
//! K = min_f fσm (eq. 3), the isotropy I (eq. 7), their analytic gradients (eqs. 11–17) and the
//! self-motion stepper of eq. 8. The core never depends on egui.

pub mod analysis;
pub mod cpu;
pub mod dh;
pub mod error;
pub mod frame;
pub mod gradients;
pub mod jacobian_derivative;
pub mod kernel;
pub mod kinematics;
pub mod linalg;
pub mod matrix_file;
pub mod measures;
pub mod pose_error;
pub mod presets;
pub mod report;
pub mod robot;
pub mod robot_spec;
pub mod stepper;
#[cfg(not(target_arch = "wasm32"))]
pub mod text_file;
pub mod theta_list;
pub mod workload;

#[cfg(feature = "app")]
pub mod app;
