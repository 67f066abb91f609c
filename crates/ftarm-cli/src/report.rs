//! Machine-readable reports of the measures (the CLI's `--json`, the web app's status).

use serde::Serialize;

use ftarm::model::robot::Robot;
use ftarm::reference::gradients::gradients;
use ftarm::reference::kinematics::{Jacobian, Kinematics};
use ftarm::reference::measures::{FaultAnalysis, analyze};

/// What [`MeasureReport::bound`] uses for σ in eq. 4.
pub const BOUND_SIGMA: &str = "sigma_1 (the 2-norm of J)";

/// End-effector pose.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub(crate) struct PoseReport {
    /// Tool point in the base frame, m.
    pub position: [f64; 3],
    /// Orientation as a 3×3 matrix, by rows.
    pub rotation: [[f64; 3]; 3],
}

/// All measures of one configuration (`ftarm measure --json`).
#[derive(Debug, Clone, Serialize, PartialEq)]
pub(crate) struct MeasureReport {
    /// Robot name (absent for a raw Jacobian).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub robot: Option<String>,
    /// Length scale L, m: J's linear rows are divided by it (absent for a raw Jacobian).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub length_scale: Option<f64>,
    /// Number of joints (columns of J).
    pub n: usize,
    /// Configuration, degrees (absent for a raw Jacobian).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub theta_deg: Option<Vec<f64>>,
    /// J by rows: 6 arrays of n (linear rows first).
    pub jacobian: Vec<Vec<f64>>,
    /// σ₁ … σ₆ of J, descending.
    pub singular_values: Vec<f64>,
    /// fσm for f = 1..n.
    pub sigma_fail: Vec<f64>,
    /// K = min_f fσm (eq. 3).
    pub k: f64,
    /// F, 1-based.
    pub worst_joint: usize,
    /// I = σ₆/σ₁ (eq. 7).
    pub isotropy: f64,
    /// σ_ave (eq. 6).
    pub sigma_ave: f64,
    /// σ·√((n−m)/n) of eq. 4 with σ = σ₁.
    pub bound: f64,
    /// Which σ `bound` uses.
    pub bound_sigma: &'static str,
    /// ∇K per radian (absent for a raw Jacobian).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub grad_k: Option<Vec<f64>>,
    /// ∇I per radian (absent for a raw Jacobian).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub grad_i: Option<Vec<f64>>,
    /// End-effector pose (absent for a raw Jacobian).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub pose: Option<PoseReport>,
}

fn rows(j: &Jacobian) -> Vec<Vec<f64>> {
    (0..6).map(|r| j.row(r).iter().copied().collect()).collect()
}

impl MeasureReport {
    /// Report of a raw 6×n Jacobian (eq. 5).
    pub fn of_jacobian(j: &Jacobian) -> Self {
        Self::from_analysis(j, &analyze(j))
    }

    fn from_analysis(j: &Jacobian, a: &FaultAnalysis) -> Self {
        let m = &a.measures;
        Self {
            robot: None,
            length_scale: None,
            n: j.ncols(),
            theta_deg: None,
            jacobian: rows(j),
            singular_values: m.singular_values.to_vec(),
            sigma_fail: m.sigma_fail.clone(),
            k: m.k,
            worst_joint: m.worst + 1,
            isotropy: m.isotropy,
            sigma_ave: m.sigma_ave,
            bound: m.bound,
            bound_sigma: BOUND_SIGMA,
            grad_k: None,
            grad_i: None,
            pose: None,
        }
    }

    /// Report of `robot` at `theta` (rad; checked by the caller).
    pub fn of_robot(robot: &Robot, theta: &[f64]) -> Self {
        let kin = Kinematics::new(robot, theta);
        let j = kin.jacobian();
        let a = analyze(&j);
        let g = gradients(&kin, &a);
        let ee = &kin.end_effector;
        let mut rep = Self::from_analysis(&j, &a);
        rep.robot = Some(robot.name().to_owned());
        rep.length_scale = Some(robot.length_scale());
        rep.theta_deg = Some(theta.iter().map(|t| t.to_degrees()).collect());
        rep.grad_k = Some(g.grad_k);
        rep.grad_i = Some(g.grad_i);
        rep.pose = Some(PoseReport {
            position: [ee.translation.x, ee.translation.y, ee.translation.z],
            rotation: [0, 1, 2].map(|r| [0, 1, 2].map(|c| ee.rotation[(r, c)])),
        });
        rep
    }
}
