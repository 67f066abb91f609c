//! The report of one configuration, on the reference path (full SVDs): J (eq. 1), σ₁…σ₆,
//! every ᶠσm (eq. 2), K (eq. 3) and its worst joint F, I (eq. 7), σave (eq. 6), the bound of
//! eq. 4, ∇K (eq. 11), ∇I (eq. 17) and the end-effector pose — what the CLI's `measure
//! --json` prints and the Python package's `Measures` holds, assembled once here.

use serde::Serialize;

use crate::model::robot::Robot;
use crate::reference::gradients::gradients;
use crate::reference::kinematics::{Jacobian, Kinematics};
use crate::reference::measures::{FaultAnalysis, analyze};

/// What [`ConfigReport::bound`] uses for σ in eq. 4.
pub const BOUND_SIGMA: &str = "sigma_1 (the 2-norm of J)";

/// End-effector pose.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct PoseReport {
    /// Tool point in the base frame, m.
    pub position: [f64; 3],
    /// Orientation as a 3×3 matrix, by rows.
    pub rotation: [[f64; 3]; 3],
}

impl PoseReport {
    /// The homogeneous 4×4 transform, by rows.
    pub fn matrix(&self) -> [[f64; 4]; 4] {
        let mut t = [[0.0, 0.0, 0.0, 1.0]; 4];
        for (r, row) in t.iter_mut().take(3).enumerate() {
            row[..3].copy_from_slice(&self.rotation[r]);
            row[3] = self.position[r];
        }
        t
    }
}

/// Every measure of one configuration (or of a raw Jacobian, without the robot's fields).
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct ConfigReport {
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
    /// ᶠσm for f = 1..n (eq. 2).
    pub sigma_fail: Vec<f64>,
    /// K = min_f ᶠσm (eq. 3).
    pub k: f64,
    /// F, 1-based: the joint whose failure gives K.
    pub worst_joint: usize,
    /// I = σ₆/σ₁ (eq. 7).
    pub isotropy: f64,
    /// σave (eq. 6).
    pub sigma_ave: f64,
    /// σ·√((n−m)/n) of eq. 4 with σ = σ₁.
    pub bound: f64,
    /// Which σ `bound` uses.
    pub bound_sigma: &'static str,
    /// ∇K per radian (eq. 11; absent for a raw Jacobian).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub grad_k: Option<Vec<f64>>,
    /// ∇I per radian (eq. 17; absent for a raw Jacobian).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub grad_i: Option<Vec<f64>>,
    /// End-effector pose (absent for a raw Jacobian).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub pose: Option<PoseReport>,
}

fn rows(j: &Jacobian) -> Vec<Vec<f64>> {
    (0..6).map(|r| j.row(r).iter().copied().collect()).collect()
}

impl ConfigReport {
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

    /// Report of `robot` at `theta` (rad; checked by the caller, [`Robot::check_theta`]).
    pub fn of_robot(robot: &Robot, theta: &[f64]) -> Self {
        Self::of_kinematics(robot, theta, &Kinematics::new(robot, theta))
    }

    /// Report of `robot` at `theta` from its kinematics there, `kin` (for a caller that
    /// keeps the frames too: the app draws them).
    pub fn of_kinematics(robot: &Robot, theta: &[f64], kin: &Kinematics) -> Self {
        let j = kin.jacobian();
        let a = analyze(&j);
        let g = gradients(kin, &a);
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

    /// F, 0-based.
    pub fn worst(&self) -> usize {
        self.worst_joint - 1
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::presets::preset;

    #[test]
    fn the_table_iii_arm_at_eq_18_reports_the_papers_k_and_joint_2() {
        let robot = preset("optimized").expect("a shipped preset");
        let r = ConfigReport::of_robot(&robot, robot.home());
        // The paper prints K = 0.3672 at eq. 18 (0.366752 to six places), F = 2.
        assert!((r.k - 0.366_752).abs() < 1e-6, "{}", r.k);
        assert_eq!((r.worst_joint, r.worst()), (2, 1));
        // K is the least ᶠσm and F its joint (eq. 3), σ descending, I = σ₆/σ₁ (eq. 7).
        let least = r.sigma_fail.iter().copied().fold(f64::INFINITY, f64::min);
        assert_eq!(least, r.k);
        assert_eq!(r.sigma_fail[r.worst()], r.k);
        assert!(r.singular_values.windows(2).all(|w| w[0] >= w[1]));
        assert!((r.isotropy - r.singular_values[5] / r.singular_values[0]).abs() < 1e-15);
        assert_eq!((r.n, r.jacobian.len(), r.jacobian[0].len()), (7, 6, 7));
        assert_eq!(r.grad_k.as_ref().map(Vec::len), Some(7));
        // The pose is the forward kinematics' end frame, a rigid transform.
        let ee = Kinematics::new(&robot, robot.home()).end_effector;
        let t = r
            .pose
            .as_ref()
            .expect("a robot's report has a pose")
            .matrix();
        assert_eq!(t[3], [0.0, 0.0, 0.0, 1.0]);
        for i in 0..3 {
            assert_eq!(t[i][3], ee.translation[i]);
            for j in 0..3 {
                assert_eq!(t[i][j], ee.rotation[(i, j)]);
                let dot: f64 = (0..3).map(|k| t[i][k] * t[j][k]).sum();
                assert!((dot - f64::from(u8::from(i == j))).abs() < 1e-12);
            }
        }
    }

    #[test]
    fn a_raw_jacobian_reports_the_measures_without_the_robots_fields() {
        let robot = preset("optimized").expect("a shipped preset");
        let j = Kinematics::new(&robot, robot.home()).jacobian();
        let raw = ConfigReport::of_jacobian(&j);
        let full = ConfigReport::of_robot(&robot, robot.home());
        assert_eq!((raw.k, raw.worst_joint), (full.k, full.worst_joint));
        assert_eq!(raw.jacobian, full.jacobian);
        assert!(raw.robot.is_none() && raw.grad_k.is_none() && raw.pose.is_none());
        let json = serde_json::to_value(&raw).expect("serialises");
        assert!(json.get("pose").is_none() && json.get("theta_deg").is_none());
    }
}
