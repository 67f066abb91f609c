//! Reading inputs: size-limited text files ([`text_file`], native only) and raw Jacobian
//! matrices ([`matrix_file`], for eq. 5 and other printed matrices).

pub mod matrix_file;
#[cfg(not(target_arch = "wasm32"))]
pub mod text_file;
