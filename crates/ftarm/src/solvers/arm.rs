//! A robot with its fast kernel, what every solver and study works on.

use crate::kernel::FaultKernel;
use crate::model::robot::Robot;

/// A robot with its fast kernel ([`crate::kernel`]).
#[derive(Debug, Clone)]
pub struct Arm {
    /// The robot.
    pub robot: Robot,
    /// Its fast K kernel.
    pub kernel: FaultKernel,
}

impl Arm {
    /// Prepares `robot`.
    pub fn new(robot: Robot) -> Self {
        let kernel = FaultKernel::new(&robot);
        Self { robot, kernel }
    }

    /// Number of joints.
    pub fn dof(&self) -> usize {
        self.robot.dof()
    }

    /// K at `theta` (fast kernel).
    pub fn k(&self, theta: &[f64]) -> f64 {
        self.kernel.k(theta)
    }
}
