//! The measures of one configuration on the reference path (full SVDs), as `ftarm measure`
//! computes them: J (eq. 1), σ₁…σ₆, every fσm (eq. 2), K (eq. 3), F, I (eq. 7), σave (eq. 6),
//! the bound of eq. 4, ∇K (eq. 11) and ∇I (eq. 17), and the end-effector pose.

use numpy::ndarray::Array2;
use numpy::{IntoPyArray, PyArray1, PyArray2};
use pyo3::prelude::*;
use pyo3::types::PyDict;

use ftarm::reference::kinematics::Jacobian;
use ftarm::report::{ConfigReport, PoseReport};

/// The report of one configuration: the core's, assembled there once.
pub type Report = ConfigReport;

/// The end-effector pose of `r` as a 4×4 homogeneous transform.
pub fn pose_array(r: &Report) -> Array2<f64> {
    let t = r.pose.as_ref().map(PoseReport::matrix).unwrap_or_default();
    Array2::from_shape_fn((4, 4), |(i, j)| t[i][j])
}

/// J of `r` (6×n).
pub fn report_jacobian(r: &Report) -> Array2<f64> {
    Array2::from_shape_fn((6, r.n), |(i, j)| r.jacobian[i][j])
}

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
        self.report.worst_joint
    }

    /// F as a 0-based index into q and `sigma_fail`.
    #[getter]
    fn worst(&self) -> usize {
        self.report.worst()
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
        report_jacobian(&self.report).into_pyarray(py)
    }

    /// ∇K per radian (eq. 11), an (n,) array.
    #[getter]
    fn grad_k<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_slice(py, self.report.grad_k.as_deref().unwrap_or_default())
    }

    /// ∇I per radian (eq. 17), an (n,) array.
    #[getter]
    fn grad_i<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_slice(py, self.report.grad_i.as_deref().unwrap_or_default())
    }

    /// The end-effector pose as a 4×4 homogeneous matrix (metres).
    #[getter]
    fn pose<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        pose_array(&self.report).into_pyarray(py)
    }

    /// The tool point in the base frame, a (3,) array (m).
    #[getter]
    fn position<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_slice(
            py,
            &self
                .report
                .pose
                .as_ref()
                .map(|p| p.position)
                .unwrap_or_default(),
        )
    }

    /// The end-effector orientation, a (3, 3) rotation matrix.
    #[getter]
    fn rotation<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        let rot = self
            .report
            .pose
            .as_ref()
            .map(|p| p.rotation)
            .unwrap_or_default();
        Array2::from_shape_fn((3, 3), |(r, c)| rot[r][c]).into_pyarray(py)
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
            r.k, r.worst_joint, r.isotropy, r.sigma_ave, r.bound
        )
    }
}
