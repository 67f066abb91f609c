//! Random samples for the Monte Carlo analyses: uniform joint configurations (§III), positions
//! uniform in the ball of radius R_max and Haar-uniform orientations on SO(3) (§IV.A, whose
//! total measure the paper normalises to π²).

use nalgebra::{Matrix3, Quaternion, UnitQuaternion, Vector3};
use rand::Rng;

use crate::model::robot::Robot;

/// A configuration uniform in the joint limits, or in [−π, π) for joints without limits.
pub fn uniform_config(robot: &Robot, rng: &mut impl Rng) -> Vec<f64> {
    robot
        .joints()
        .iter()
        .map(|j| match j.limits {
            Some([lo, hi]) => rng.random_range(lo..hi),
            None => rng.random_range(-std::f64::consts::PI..std::f64::consts::PI),
        })
        .collect()
}

/// A point uniform in the ball of radius `radius` about the origin (rejection from the cube).
pub fn uniform_ball(radius: f64, rng: &mut impl Rng) -> Vector3<f64> {
    loop {
        let p = Vector3::new(
            rng.random_range(-1.0..1.0),
            rng.random_range(-1.0..1.0),
            rng.random_range(-1.0..1.0),
        );
        if p.norm_squared() <= 1.0 {
            return p * radius;
        }
    }
}

/// A rotation uniform in the Haar measure: Shoemake's uniform unit quaternion.
pub fn haar_rotation(rng: &mut impl Rng) -> Matrix3<f64> {
    let tau = std::f64::consts::TAU;
    let (u1, u2, u3): (f64, f64, f64) = (rng.random(), rng.random(), rng.random());
    let (a, b) = ((1.0 - u1).sqrt(), u1.sqrt());
    let q = Quaternion::new(
        b * (tau * u3).cos(),
        a * (tau * u2).sin(),
        a * (tau * u2).cos(),
        b * (tau * u3).sin(),
    );
    UnitQuaternion::from_quaternion(q)
        .to_rotation_matrix()
        .into_inner()
}

/// `x` wrapped to (−π, π].
pub fn wrap_angle(x: f64) -> f64 {
    let tau = std::f64::consts::TAU;
    let y = x.rem_euclid(tau);
    if y > std::f64::consts::PI { y - tau } else { y }
}

/// Joint-space distance with every joint difference wrapped to (−π, π] (revolute joints).
pub fn config_distance(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| wrap_angle(x - y).powi(2))
        .sum::<f64>()
        .sqrt()
}

/// An upper bound on the reach of `robot` from its base origin: Σ √(a² + d²) + |tool|.
/// For Table III it is 2 + 2 + 1.1 = 5.1 m, the paper's R_max.
pub fn reach_bound(robot: &Robot) -> f64 {
    robot.joints().iter().map(|j| j.a.hypot(j.d)).sum::<f64>() + robot.tool().norm()
}
