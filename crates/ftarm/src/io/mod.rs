//! Reading inputs: robots by preset or path ([`robot_file`], native only, read through
//! `crate::file`'s bounded reads); raw Jacobian matrices ([`matrix_file`], for eq. 5 and other
//! printed matrices).

pub mod matrix_file;
#[cfg(not(target_arch = "wasm32"))]
pub mod robot_file;
