//! The measures of one configuration on the reference path (full SVDs), as `ftarm measure`
//! computes them: J (eq. 1), σ₁…σ₆, every fσm (eq. 2), K (eq. 3), F, I (eq. 7), σave (eq. 6),
//! the bound of eq. 4, ∇K (eq. 11) and ∇I (eq. 17), and the end-effector pose.

use numpy::ndarray::Array2;
use numpy::{IntoPyArray, PyArray1, PyArray2};
use pyo3::prelude::*;
use pyo3::types::PyDict;

use ftarm::reference::kinematics::{Jacobian, Kinematics};
use ftarm::{Robot, analyze, gradients};

/// Everything `ftarm measure --json` reports for one configuration.
#[derive(Debug, Clone)]
pub struct Report {
    pub jacobian: Jacobian,
    pub singular_values: [f64; 6],
    pub sigma_fail: Vec<f64>,
    pub k: f64,
    /// F, 0-based.
    pub worst: usize,
    pub isotropy: f64,
    pub sigma_ave: f64,
    pub bound: f64,
    pub grad_k: Vec<f64>,
    pub grad_i: Vec<f64>,
    pub position: [f64; 3],
    /// By rows.
    pub rotation: [[f64; 3]; 3],
}

impl Report {
    /// The measures of `robot` at `theta` (rad, checked by the caller).
    pub fn of(robot: &Robot, theta: &[f64]) -> Self {
        let kin = Kinematics::new(robot, theta);
        let jacobian = kin.jacobian();
        let a = analyze(&jacobian);
        let g = gradients(&kin, &a);
        let ee = &kin.end_effector;
        let m = a.measures;
        Self {
            jacobian,
            singular_values: m.singular_values,
            sigma_fail: m.sigma_fail,
            k: m.k,
            worst: m.worst,
            isotropy: m.isotropy,
            sigma_ave: m.sigma_ave,
            bound: m.bound,
            grad_k: g.grad_k,
            grad_i: g.grad_i,
            position: [ee.translation.x, ee.translation.y, ee.translation.z],
            rotation: [0, 1, 2].map(|r| [0, 1, 2].map(|c| ee.rotation[(r, c)])),
        }
    }

    /// The 4×4 homogeneous end-effector pose.
    pub fn pose(&self) -> Array2<f64> {
        let mut t = Array2::eye(4);
        for r in 0..3 {
            for c in 0..3 {
                t[[r, c]] = self.rotation[r][c];
            }
            t[[r, 3]] = self.position[r];
        }
        t
    }
}

/// J as a 6×n array (linear rows on top).
pub fn jacobian_array(j: &Jacobian) -> Array2<f64> {
    Array2::from_shape_fn((6, j.ncols()), |(r, c)| j[(r, c)])
}

/// The measures of one configuration (`Robot.measure`): K (eq. 3), its worst joint F, the
/// isotropy I (eq. 7), σave (eq. 6), the bound of eq. 4, every fσm (eq. 2), σ₁…σ₆, J (eq. 1),
/// ∇K (eq. 11), ∇I (eq. 17) and the end-effector pose, from full SVDs (the reference path of
/// `ftarm measure`).
#[pyclass(module = "ftarm", name = "Measures", frozen)]
pub struct Measures {
    report: Report,
}

impl Measures {
    pub fn new(report: Report) -> Self {
        Self { report }
    }
}

#[pymethods]
impl Measures {
    /// K = min_f fσm (eq. 3): the smallest singular value left after the worst single joint
    /// failure.
    #[getter]
    fn k(&self) -> f64 {
        self.report.k
    }

    /// F, the joint whose failure is worst (1-based joint number, as in the paper and in
    /// `ftarm measure --json`).
    #[getter]
    fn worst_joint(&self) -> usize {
        self.report.worst + 1
    }

    /// F as a 0-based index into q and `sigma_fail`.
    #[getter]
    fn worst(&self) -> usize {
        self.report.worst
    }

    /// I = σ₆/σ₁ (eq. 7).
    #[getter]
    fn isotropy(&self) -> f64 {
        self.report.isotropy
    }

    /// σave = (σ₁ + … + σ₆)/6 (eq. 6).
    #[getter]
    fn sigma_ave(&self) -> f64 {
        self.report.sigma_ave
    }

    /// Eq. 4's bound σ₁·√((n−m)/n) on K (0 when n ≤ 6).
    #[getter]
    fn bound(&self) -> f64 {
        self.report.bound
    }

    /// fσm for f = 1..n (eq. 2), an (n,) array.
    #[getter]
    fn sigma_fail<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_slice(py, &self.report.sigma_fail)
    }

    /// σ₁ ≥ … ≥ σ₆ of J, a (6,) array.
    #[getter]
    fn singular_values<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_slice(py, &self.report.singular_values)
    }

    /// J (eq. 1), a (6, n) array: linear rows on top, base frame.
    #[getter]
    fn jacobian<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        jacobian_array(&self.report.jacobian).into_pyarray(py)
    }

    /// ∇K per radian (eq. 11), an (n,) array.
    #[getter]
    fn grad_k<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_slice(py, &self.report.grad_k)
    }

    /// ∇I per radian (eq. 17), an (n,) array.
    #[getter]
    fn grad_i<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_slice(py, &self.report.grad_i)
    }

    /// The end-effector pose as a 4×4 homogeneous matrix (metres).
    #[getter]
    fn pose<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        self.report.pose().into_pyarray(py)
    }

    /// The tool point in the base frame, a (3,) array (m).
    #[getter]
    fn position<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_slice(py, &self.report.position)
    }

    /// The end-effector orientation, a (3, 3) rotation matrix.
    #[getter]
    fn rotation<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        Array2::from_shape_fn((3, 3), |(r, c)| self.report.rotation[r][c]).into_pyarray(py)
    }

    /// Every measure in a dict (the keys of the properties).
    fn to_dict<'py>(slf: &Bound<'py, Self>) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(slf.py());
        for key in [
            "k",
            "worst_joint",
            "isotropy",
            "sigma_ave",
            "bound",
            "sigma_fail",
            "singular_values",
            "jacobian",
            "grad_k",
            "grad_i",
            "pose",
        ] {
            d.set_item(key, slf.getattr(key)?)?;
        }
        Ok(d)
    }

    fn __repr__(&self) -> String {
        let r = &self.report;
        format!(
            "Measures(k={:.6}, worst_joint={}, isotropy={:.6}, sigma_ave={:.6}, bound={:.6})",
            r.k,
            r.worst + 1,
            r.isotropy,
            r.sigma_ave,
            r.bound
        )
    }
}
