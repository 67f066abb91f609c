//! What tests and benchmarks read: the status JSON, the in-app benchmarks and the smoke-test
//! exit, recorded in [`record::Diagnostics`] beside the app's own state.

pub mod kernel_bench;
pub mod record;
pub mod smoke;
pub mod volume_bench;
pub mod web_status;
