//! The arm being shown: a validated robot, its joint angles, the lock flags, and the
//! kinematics and the core's report of the configuration (eqs. 2–7, 11, 17) at those angles,
//! recomputed whenever θ changes.

use ftarm::model::robot::Robot;
use ftarm::reference::kinematics::Kinematics;
use ftarm::report::ConfigReport;

/// Slider range (degrees) for joints without limits.
pub const FREE_RANGE_DEG: f64 = 360.0;

/// Robot, configuration and everything derived from it.
#[derive(Debug, Clone)]
pub struct ArmModel {
    robot: Robot,
    theta: Vec<f64>,
    locked: Vec<bool>,
    kin: Kinematics,
    report: ConfigReport,
}

impl ArmModel {
    /// The robot at its home configuration, no joint locked.
    pub fn new(robot: Robot) -> Self {
        let theta = robot.home().to_vec();
        let n = robot.dof();
        Self::build(robot, &theta, vec![false; n])
    }

    fn build(robot: Robot, theta: &[f64], locked: Vec<bool>) -> Self {
        let theta = normalise(&robot, theta);
        let kin = Kinematics::new(&robot, &theta);
        let report = ConfigReport::of_kinematics(&robot, &theta, &kin);
        Self {
            robot,
            theta,
            locked,
            kin,
            report,
        }
    }

    /// The robot at `theta` (rad) if it is valid for it (length, finite, inside the limits).
    pub fn with_theta(robot: Robot, theta: &[f64]) -> ftarm::error::Result<Self> {
        robot.check_theta(theta, "theta")?;
        let n = robot.dof();
        Ok(Self::build(robot, theta, vec![false; n]))
    }

    /// The robot.
    pub fn robot(&self) -> &Robot {
        &self.robot
    }

    /// Joint angles, rad.
    pub fn theta(&self) -> &[f64] {
        &self.theta
    }

    /// Joint angles, degrees.
    pub fn theta_deg(&self) -> Vec<f64> {
        self.theta.iter().map(|t| t.to_degrees()).collect()
    }

    /// Lock flag per joint.
    pub fn locked(&self) -> &[bool] {
        &self.locked
    }

    /// 0-based indices of the locked joints.
    pub fn locked_indices(&self) -> Vec<usize> {
        self.locked
            .iter()
            .enumerate()
            .filter_map(|(i, &l)| l.then_some(i))
            .collect()
    }

    /// Forward kinematics at θ.
    pub fn kinematics(&self) -> &Kinematics {
        &self.kin
    }

    /// The report of the configuration ([`ConfigReport`], the core's one report): J, σ, every
    /// fσm, K and F (eqs. 2–3), I (eq. 7), σave (eq. 6), the bound (eq. 4), ∇K, ∇I, the pose.
    pub fn report(&self) -> &ConfigReport {
        &self.report
    }

    /// Slider range of joint `i` in degrees: its limits, or ±[`FREE_RANGE_DEG`].
    pub fn range_deg(&self, i: usize) -> [f64; 2] {
        match self.robot.joints().get(i).and_then(|j| j.limits) {
            Some([lo, hi]) => [lo.to_degrees(), hi.to_degrees()],
            None => [-FREE_RANGE_DEG, FREE_RANGE_DEG],
        }
    }

    /// Sets all joint angles (rad): limited joints are clamped to their limits, free joints are
    /// wrapped into ±360° (the same pose); non-finite values are ignored.
    pub fn set_theta(&mut self, theta: &[f64]) {
        if theta.len() != self.theta.len() || theta.iter().any(|t| !t.is_finite()) {
            return;
        }
        let clamped = normalise(&self.robot, theta);
        if clamped != self.theta {
            self.theta = clamped;
            self.refresh();
        }
    }

    /// Sets joint `i` to `deg` degrees (clamped to its range).
    pub fn set_joint_deg(&mut self, i: usize, deg: f64) {
        let mut theta = self.theta.clone();
        if let Some(t) = theta.get_mut(i) {
            *t = deg.to_radians();
            self.set_theta(&theta);
        }
    }

    /// Locks or unlocks joint `i`.
    pub fn set_locked(&mut self, i: usize, locked: bool) {
        if let Some(l) = self.locked.get_mut(i) {
            *l = locked;
        }
    }

    /// Replaces the lock flags (ignored unless there is one per joint).
    pub fn set_locks(&mut self, locked: &[bool]) {
        if locked.len() == self.locked.len() {
            self.locked = locked.to_vec();
        }
    }

    /// Switches to another robot, keeping θ and the locks when they still fit it.
    pub fn replace_robot(&mut self, robot: Robot) {
        let same_dof = robot.dof() == self.robot.dof();
        let theta = if same_dof && robot.check_theta(&self.theta, "theta").is_ok() {
            self.theta.clone()
        } else {
            robot.home().to_vec()
        };
        let locked = if same_dof {
            self.locked.clone()
        } else {
            vec![false; robot.dof()]
        };
        *self = Self::build(robot, &theta, locked);
    }

    fn refresh(&mut self) {
        self.kin = Kinematics::new(&self.robot, &self.theta);
        self.report = ConfigReport::of_kinematics(&self.robot, &self.theta, &self.kin);
    }
}

/// θ with limited joints clamped to their limits and free joints wrapped into ±360°.
fn normalise(robot: &Robot, theta: &[f64]) -> Vec<f64> {
    let full = FREE_RANGE_DEG.to_radians();
    theta
        .iter()
        .zip(robot.joints())
        .map(|(&t, j)| match j.limits {
            Some([lo, hi]) => t.clamp(lo, hi),
            None if t.abs() > full => t % full,
            None => t,
        })
        .collect()
}

/// Formats a measure for display; a non-finite value shows as "—", never as NaN.
pub fn fmt_measure(x: f64) -> String {
    if x.is_finite() {
        format!("{x:.4}")
    } else {
        "—".to_owned()
    }
}
