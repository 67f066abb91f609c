//! The robot model: a serial arm by its DH table ([`dh`]), validated into a [`robot::Robot`]
//! from its serialised form ([`spec`]) or from a URDF file ([`urdf`]), and the presets: the
//! paper's three arms and ten commercial ones ([`presets`]).

pub mod dh;
pub mod joint_angles;
pub mod length_scale;
pub mod presets;
pub mod robot;
pub mod spec;
pub mod urdf;
