//! # ftarm for Python
//!
//! The extension module `ftarm._ftarm` behind the Python package `ftarm`
//! (`python/ftarm/__init__.py` re-exports it): the core crate's robots, measures (K = min_f
//! fσm, eq. 3; I = σ₆/σ₁, eq. 7; their gradients, eqs. 11–17), the fast batch kernel, the
//! eq. 8 stepper and the paper's studies, numpy arrays in and out. It links the core crate
//! only and adds no numerics of its own: every number comes from `ftarm`.
//!
//! - [`robot`]: `ftarm.Robot` (constructors, per-configuration and batch methods);
//! - [`measures`]: `ftarm.Measures`, the reference measures of one configuration;
//! - [`batch`]: K, K > γ and the measures over (N, n) arrays, GIL released, on [`pools`];
//! - [`batch_measures`], [`own_jacobians`]: J, the pose and the fast measures over (N, n)
//!   arrays, and K and the measures of a caller's own (N, 6, n) Jacobians;
//! - [`study_layer`] (`volume` and the generic run of a core `Study`), [`compare`],
//!   [`manifold`]: the CLI's other studies;
//! - [`selfmotion`]: the stepper with KeyboardInterrupt between slices of steps;
//! - [`studies`] and [`study`]: the studies with progress callbacks and cancellation;
//! - [`arrays`], [`counts`], [`errors`], [`to_python`]: inputs (arrays, integer keywords),
//!   exceptions and results.
//!
//! A Rust panic reaches Python as `ftarm.PanicException` (a `BaseException`), never as an
//! abort: the release profile unwinds.

pub mod arrays;
pub mod bag;
pub mod batch;
pub mod batch_measures;
pub mod compare;
pub mod counts;
pub mod errors;
pub mod ftw;
pub mod manifold;
pub mod measures;
pub mod own_jacobians;
pub mod pools;
pub mod robot;
pub mod selfmotion;
pub mod studies;
pub mod study;
pub mod study_layer;
pub mod survive;
pub mod to_python;

use pyo3::prelude::*;

/// Panics on purpose, with the GIL held or inside a rayon worker with the GIL released, so
/// that the tests can check that a Rust panic becomes `ftarm.PanicException`.
#[pyfunction]
#[pyo3(signature = (where_="gil"))]
fn _panic_for_tests(py: Python<'_>, where_: &str) -> PyResult<()> {
    match where_ {
        "gil" => panic!("ftarm: a deliberate panic with the GIL held"),
        _ => py.detach(|| -> PyResult<()> {
            rayon::join(
                || (),
                || panic!("ftarm: a deliberate panic in a rayon worker"),
            );
            Ok(())
        }),
    }
}

/// The extension module.
#[pymodule]
#[pyo3(name = "_ftarm")]
fn ftarm_py(m: &Bound<'_, PyModule>) -> PyResult<()> {
    // Built for x86-64-v3 (.cargo/config.toml): an older CPU gets an ImportError, not SIGILL.
    if let Some(message) = ftarm::cpu::unsupported() {
        return Err(pyo3::exceptions::PyImportError::new_err(message));
    }
    m.add_class::<robot::PyRobot>()?;
    m.add_class::<measures::Measures>()?;
    m.add_function(wrap_pyfunction!(studies::optimize, m)?)?;
    m.add_function(wrap_pyfunction!(studies::workspace, m)?)?;
    m.add_function(wrap_pyfunction!(studies::design_search, m)?)?;
    m.add_function(wrap_pyfunction!(studies::trajectory, m)?)?;
    m.add_function(wrap_pyfunction!(studies::workspace_slice, m)?)?;
    m.add_function(wrap_pyfunction!(own_jacobians::k_of_jacobian, m)?)?;
    m.add_function(wrap_pyfunction!(own_jacobians::measures_of_jacobian, m)?)?;
    m.add_function(wrap_pyfunction!(study_layer::volume, m)?)?;
    m.add_function(wrap_pyfunction!(compare::compare, m)?)?;
    m.add_function(wrap_pyfunction!(ftw::ftw, m)?)?;
    m.add_function(wrap_pyfunction!(bag::read_bag, m)?)?;
    m.add_function(wrap_pyfunction!(survive::survive, m)?)?;
    m.add_function(wrap_pyfunction!(_panic_for_tests, m)?)?;
    m.add("PRESETS", robot::preset_keys())?;
    m.add(
        "PanicException",
        m.py().get_type::<pyo3::panic::PanicException>(),
    )?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    Ok(())
}
