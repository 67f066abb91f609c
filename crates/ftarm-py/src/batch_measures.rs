//! Batches on the fast kernel with the GIL released: J (eq. 1) and the end-effector pose of
//! every configuration from the kernel's closed-form chain ([`ftarm::kernel::Chain`]), and
//! the fast measures (fσm, K, F, σ₁…σ₆, I, σave: [`ftarm::kernel::fast_measures`]) of every
//! configuration or of every Jacobian a caller brings. Rows are spread over the pool of
//! `threads=` in chunks; each chunk reuses one evaluation buffer.

use numpy::ndarray::{Array1, Array2, Array3};
use numpy::{IntoPyArray, PyArray1};
use pyo3::IntoPyObjectExt;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use rayon::prelude::*;

use ftarm::kernel::{Chain, ChainEval, Column, FastMeasures, fast_measures, k_of_columns};
use ftarm::model::robot::MAX_JOINTS;

use crate::pools::Workers;

/// Configurations (or Jacobians) per rayon task.
const CHUNK: usize = 256;

/// Runs `row(input_c, out_c, buffer)` for every row c: `input` has `inner` numbers a row,
/// `out` has `width`; sequentially on the caller for one thread, else in chunks on the pool.
fn rows<T: Send + Copy + Default>(
    workers: &Workers,
    input: &[f64],
    inner: usize,
    width: usize,
    out: &mut [T],
    row: impl Fn(&[f64], &mut [T], &mut ChainEval) + Sync,
) {
    let chunk = |i: &[f64], o: &mut [T]| {
        let mut eval = ChainEval::default();
        for (x, y) in i.chunks_exact(inner).zip(o.chunks_exact_mut(width)) {
            row(x, y, &mut eval);
        }
    };
    if workers.single() {
        chunk(input, out);
    } else {
        workers.install(|| {
            out.par_chunks_mut(CHUNK * width)
                .zip(input.par_chunks(CHUNK * inner))
                .for_each(|(o, i)| chunk(i, o));
        });
    }
}

/// J of every configuration (`thetas`: row-major, n a row) as row-major 6×n blocks: the
/// kernel's columns (linear rows on top, divided by the robot's length scale L).
pub fn jacobians(py: Python<'_>, chain: &Chain, thetas: &[f64], workers: &Workers) -> Vec<f64> {
    let n = chain.dof();
    let mut out = vec![0.0; thetas.len() / n.max(1) * 6 * n];
    py.detach(|| {
        rows(workers, thetas, n, 6 * n, &mut out, |theta, o, eval| {
            chain.evaluate_into(theta, eval);
            for (c, col) in eval.columns[..n].iter().enumerate() {
                for (r, x) in col.iter().enumerate() {
                    o[r * n + c] = *x;
                }
            }
        });
    });
    out
}

/// The 4×4 homogeneous end-effector pose of every configuration, row-major (metres).
pub fn poses(py: Python<'_>, chain: &Chain, thetas: &[f64], workers: &Workers) -> Vec<f64> {
    let n = chain.dof();
    let mut out = vec![0.0; thetas.len() / n.max(1) * 16];
    py.detach(|| {
        rows(workers, thetas, n, 16, &mut out, |theta, o, eval| {
            chain.evaluate_into(theta, eval);
            for r in 0..3 {
                for c in 0..3 {
                    o[4 * r + c] = eval.rotation[c][r];
                }
                o[4 * r + 3] = eval.end[r];
            }
            o[15] = 1.0;
        });
    });
    out
}

/// The columns of the row-major 6×n block `j`.
fn columns_of(j: &[f64], n: usize) -> [Column; MAX_JOINTS] {
    let mut cols = [[0.0; 6]; MAX_JOINTS];
    for (c, col) in cols.iter_mut().enumerate().take(n) {
        for (r, x) in col.iter_mut().enumerate() {
            *x = j[r * n + c];
        }
    }
    cols
}

/// Where the fast measures come from: configurations of a chain, or 6×n Jacobians.
#[derive(Clone, Copy)]
pub enum Source<'a> {
    /// Row-major configurations of this chain.
    Chain(&'a Chain),
    /// Row-major 6×n Jacobians of n columns.
    Jacobians(usize),
}

impl Source<'_> {
    fn n(self) -> usize {
        match self {
            Source::Chain(c) => c.dof(),
            Source::Jacobians(n) => n,
        }
    }

    /// Numbers of the input per row.
    fn inner(self) -> usize {
        match self {
            Source::Chain(c) => c.dof(),
            Source::Jacobians(n) => 6 * n,
        }
    }

    /// `f` of the Jacobian columns of one input row.
    #[inline]
    fn with_columns<R>(self, x: &[f64], eval: &mut ChainEval, f: impl FnOnce(&[Column]) -> R) -> R {
        match self {
            Source::Chain(c) => {
                c.evaluate_into(x, eval);
                f(&eval.columns[..c.dof()])
            }
            Source::Jacobians(n) => f(&columns_of(x, n)[..n]),
        }
    }
}

/// K (eq. 3) of every row by the kernel's `k` routine: an (N,) array, or a float when
/// `single`.
pub fn k<'py>(
    py: Python<'py>,
    source: Source<'_>,
    input: &[f64],
    single: bool,
    workers: &Workers,
) -> PyResult<Bound<'py, PyAny>> {
    let inner = source.inner();
    let mut out = vec![0.0; input.len() / inner.max(1)];
    py.detach(|| {
        rows(workers, input, inner, 1, &mut out, |x, o, eval| {
            o[0] = source.with_columns(x, eval, k_of_columns);
        });
    });
    if single {
        return out[0].into_bound_py_any(py);
    }
    Ok(out.into_pyarray(py).into_any())
}

/// The fast measures of every row as a dict of arrays: "k", "worst" (0-based), "isotropy",
/// "sigma_ave" (N,), "sigma" (N, 6), "fsigma" (N, n); of one row (`single`) as floats, an
/// int and (6,) and (n,) arrays.
pub fn measures<'py>(
    py: Python<'py>,
    source: Source<'_>,
    input: &[f64],
    single: bool,
    workers: &Workers,
) -> PyResult<Bound<'py, PyDict>> {
    let (n, inner) = (source.n(), source.inner());
    let count = input.len() / inner.max(1);
    let mut out = vec![None::<FastMeasures>; count];
    py.detach(|| {
        rows(workers, input, inner, 1, &mut out, |x, o, eval| {
            o[0] = Some(source.with_columns(x, eval, fast_measures));
        });
    });
    let m: Vec<FastMeasures> = out.into_iter().flatten().collect();
    let d = PyDict::new(py);
    if single {
        let r = &m[0];
        d.set_item("k", r.failures.k)?;
        d.set_item("worst", r.failures.worst)?;
        d.set_item("isotropy", r.isotropy)?;
        d.set_item("sigma_ave", r.sigma_ave)?;
        d.set_item("sigma", PyArray1::from_slice(py, &r.sigma))?;
        d.set_item("fsigma", PyArray1::from_slice(py, r.failures.sigma_fail()))?;
        return Ok(d);
    }
    let scalar = |f: fn(&FastMeasures) -> f64| Array1::from_iter(m.iter().map(f)).into_pyarray(py);
    d.set_item("k", scalar(|r| r.failures.k))?;
    let worst: Vec<i64> = m.iter().map(|r| r.failures.worst as i64).collect();
    d.set_item("worst", PyArray1::from_vec(py, worst))?;
    d.set_item("isotropy", scalar(|r| r.isotropy))?;
    d.set_item("sigma_ave", scalar(|r| r.sigma_ave))?;
    let sigma = Array2::from_shape_fn((count, 6), |(c, i)| m[c].sigma[i]);
    d.set_item("sigma", sigma.into_pyarray(py))?;
    let fsigma = Array2::from_shape_fn((count, n), |(c, i)| m[c].failures.sigma_fail[i]);
    d.set_item("fsigma", fsigma.into_pyarray(py))?;
    Ok(d)
}

/// Row-major blocks as an (N, a, b) array, or (a, b) when `single`.
pub fn blocks<'py>(
    py: Python<'py>,
    data: Vec<f64>,
    shape: (usize, usize),
    single: bool,
) -> PyResult<Bound<'py, PyAny>> {
    let (a, b) = shape;
    if single {
        let arr = Array2::from_shape_vec((a, b), data)
            .map_err(|e| pyo3::exceptions::PyRuntimeError::new_err(e.to_string()))?;
        return Ok(arr.into_pyarray(py).into_any());
    }
    let rows = data.len() / (a * b).max(1);
    let arr = Array3::from_shape_vec((rows, a, b), data)
        .map_err(|e| pyo3::exceptions::PyRuntimeError::new_err(e.to_string()))?;
    Ok(arr.into_pyarray(py).into_any())
}
