//! Batches on the fast kernel with the GIL released: J (eq. 1) and the end-effector pose of
//! every configuration from the kernel's closed-form chain ([`ftarm::kernel::Chain`]), and
//! the fast measures (fσm, K, F, σ₁…σ₆, I, σave: [`mod@ftarm::kernel::fast_measures`]) of every
//! configuration or of every Jacobian a caller brings. Rows are spread over the pool of
//! `threads=` in chunks; each chunk reuses one evaluation buffer.

use numpy::ndarray::{Array2, Array3};
use numpy::{IntoPyArray, PyArray1};
use pyo3::IntoPyObjectExt;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use rayon::prelude::*;

use ftarm::kernel::{Chain, ChainEval, Column, FastMeasures, fast_measures_lanes, k_of_columns};
use ftarm::model::robot::MAX_JOINTS;

use crate::pools::Workers;

/// Configurations (or Jacobians) per rayon task: a multiple of the eight SIMD lanes.
const CHUNK: usize = 256;

/// Jacobians whose measures share one eigenvalue sweep.
const LANES: usize = 8;

/// A placeholder for a row not yet computed.
const EMPTY: FastMeasures = FastMeasures {
    failures: ftarm::FailureValues {
        n: 0,
        sigma_fail: [0.0; MAX_JOINTS],
        k: 0.0,
        worst: 0,
        fallbacks: 0,
    },
    sigma: [0.0; 6],
    isotropy: 0.0,
    sigma_ave: 0.0,
};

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
    let mut out = Columns::zeros(count, n);
    py.detach(|| {
        if workers.single() {
            out.rows().fill(source, input);
        } else {
            workers.install(|| {
                let o = &mut out;
                o.k.par_chunks_mut(CHUNK)
                    .zip(o.worst.par_chunks_mut(CHUNK))
                    .zip(o.isotropy.par_chunks_mut(CHUNK))
                    .zip(o.sigma_ave.par_chunks_mut(CHUNK))
                    .zip(o.sigma.par_chunks_mut(CHUNK * 6))
                    .zip(o.fsigma.par_chunks_mut(CHUNK * n))
                    .zip(input.par_chunks(CHUNK * inner))
                    .for_each(
                        |((((((k, worst), isotropy), sigma_ave), sigma), fsigma), i)| {
                            let part = Rows {
                                n,
                                k,
                                worst,
                                isotropy,
                                sigma_ave,
                                sigma,
                                fsigma,
                            };
                            part.fill(source, i);
                        },
                    );
            });
        }
    });
    let d = PyDict::new(py);
    if single {
        d.set_item("k", out.k[0])?;
        d.set_item("worst", out.worst[0])?;
        d.set_item("isotropy", out.isotropy[0])?;
        d.set_item("sigma_ave", out.sigma_ave[0])?;
        d.set_item("sigma", PyArray1::from_slice(py, &out.sigma))?;
        d.set_item("fsigma", PyArray1::from_slice(py, &out.fsigma))?;
        return Ok(d);
    }
    let shape =
        |e: numpy::ndarray::ShapeError| pyo3::exceptions::PyRuntimeError::new_err(e.to_string());
    d.set_item("k", out.k.into_pyarray(py))?;
    d.set_item("worst", out.worst.into_pyarray(py))?;
    d.set_item("isotropy", out.isotropy.into_pyarray(py))?;
    d.set_item("sigma_ave", out.sigma_ave.into_pyarray(py))?;
    let sigma = Array2::from_shape_vec((count, 6), out.sigma).map_err(shape)?;
    d.set_item("sigma", sigma.into_pyarray(py))?;
    let fsigma = Array2::from_shape_vec((count, n), out.fsigma).map_err(shape)?;
    d.set_item("fsigma", fsigma.into_pyarray(py))?;
    Ok(d)
}

/// The measures of rows as the columns Python gets (no per-row records in between).
struct Columns {
    n: usize,
    k: Vec<f64>,
    worst: Vec<i64>,
    isotropy: Vec<f64>,
    sigma_ave: Vec<f64>,
    /// 6 a row.
    sigma: Vec<f64>,
    /// n a row.
    fsigma: Vec<f64>,
}

impl Columns {
    fn zeros(count: usize, n: usize) -> Self {
        Self {
            n,
            k: vec![0.0; count],
            worst: vec![0; count],
            isotropy: vec![0.0; count],
            sigma_ave: vec![0.0; count],
            sigma: vec![0.0; count * 6],
            fsigma: vec![0.0; count * n],
        }
    }

    fn rows(&mut self) -> Rows<'_> {
        Rows {
            n: self.n,
            k: &mut self.k,
            worst: &mut self.worst,
            isotropy: &mut self.isotropy,
            sigma_ave: &mut self.sigma_ave,
            sigma: &mut self.sigma,
            fsigma: &mut self.fsigma,
        }
    }
}

/// A run of rows of [`Columns`] (a chunk of them, or all).
struct Rows<'a> {
    n: usize,
    k: &'a mut [f64],
    worst: &'a mut [i64],
    isotropy: &'a mut [f64],
    sigma_ave: &'a mut [f64],
    sigma: &'a mut [f64],
    fsigma: &'a mut [f64],
}

impl Rows<'_> {
    /// Fills every row from `input`: eight Jacobians at a time share the eigenvalue sweep
    /// (one per SIMD lane).
    fn fill(self, source: Source<'_>, input: &[f64]) {
        let (n, inner) = (self.n, source.inner());
        let mut eval = ChainEval::default();
        let mut cols = [[[0.0; 6]; MAX_JOINTS]; LANES];
        let mut m = [EMPTY; LANES];
        for (g, xs) in input.chunks(LANES * inner).enumerate() {
            let rows = xs.len() / inner;
            for (x, c) in xs.chunks_exact(inner).zip(cols.iter_mut()) {
                source.with_columns(x, &mut eval, |js| c[..n].copy_from_slice(js));
            }
            let lanes: [&[Column]; LANES] = std::array::from_fn(|l| &cols[l][..n]);
            fast_measures_lanes(&lanes[..rows], &mut m);
            for (l, r) in m[..rows].iter().enumerate() {
                let c = g * LANES + l;
                self.k[c] = r.failures.k;
                self.worst[c] = r.failures.worst as i64;
                self.isotropy[c] = r.isotropy;
                self.sigma_ave[c] = r.sigma_ave;
                self.sigma[6 * c..6 * c + 6].copy_from_slice(&r.sigma);
                self.fsigma[n * c..n * c + n].copy_from_slice(r.failures.sigma_fail());
            }
        }
    }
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
