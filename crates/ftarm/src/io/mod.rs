//! Reading inputs: size-limited text files ([`text_file`]) and robots by preset or path
//! ([`robot_file`]), both native only; raw Jacobian matrices ([`matrix_file`], for eq. 5 and
//! other printed matrices).

pub mod matrix_file;
#[cfg(not(target_arch = "wasm32"))]
pub mod robot_file;
#[cfg(not(target_arch = "wasm32"))]
pub mod text_file;
