//! The robot model: a serial arm by its DH table ([`dh`]), validated into a [`robot::Robot`]
//! from its serialised form ([`spec`]), and the paper's three arms ([`presets`]).

pub mod dh;
pub mod presets;
pub mod robot;
pub mod spec;
