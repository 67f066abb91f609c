//! `ftarm.read_bag`: the `sensor_msgs/msg/JointState` messages of a ROS 2 bag (MCAP) as numpy
//! arrays, through the core's reader ([`ftarm::io::ros2_bag`]: zero-order hold across messages,
//! header stamps or log times, every bound and check of `ftarm recording`).

use numpy::IntoPyArray;
use numpy::ndarray::Array2;
use pyo3::prelude::*;
use pyo3::types::PyDict;

use ftarm::io::joint_trajectory::JointNames;
use ftarm::io::ros2_bag::read_joint_states_at;
use ftarm::model::joint_angles::OutsideLimits;

use crate::errors::to_py;
use crate::robot::PyRobot;

/// Reads the joint states on `topic` of the ROS 2 bag at `path` (its folder or its .mcap file).
///
/// Without `robot`: a dict with `t` (N,) seconds from the first message, `names` (every joint
/// name on the topic, in the order first seen), `position` (N, J) with NaN where a joint was
/// not yet recorded, `start_ns` and `log_times`. With `robot`: `t` (N,) and `theta` (N, n)
/// radians in the robot's joint order, from the first sample at which all its joints are
/// recorded; `joint_names` gives the recorded name of each joint (default: the robot's own
/// joint names, or theta1 … thetaN); angles outside the joint limits are refused unless
/// `allow_outside_limits`.
#[pyfunction]
#[pyo3(signature = (path, topic, robot=None, *, joint_names=None, allow_outside_limits=false))]
#[pyo3(
    text_signature = "(path, topic, robot=None, *, joint_names=None, allow_outside_limits=False)"
)]
pub fn read_bag<'py>(
    py: Python<'py>,
    path: &str,
    topic: &str,
    robot: Option<&PyRobot>,
    joint_names: Option<Vec<String>>,
    allow_outside_limits: bool,
) -> PyResult<Bound<'py, PyDict>> {
    let rec = py
        .detach(|| read_joint_states_at(path, topic))
        .map_err(to_py)?;
    let d = PyDict::new(py);
    let matrix = |rows: &[Vec<f64>], width: usize| {
        Array2::from_shape_fn((rows.len(), width), |(k, i)| rows[k][i])
    };
    match robot {
        None => {
            d.set_item("t", rec.t.clone().into_pyarray(py))?;
            d.set_item("names", rec.names.clone())?;
            d.set_item(
                "position",
                matrix(&rec.position, rec.names.len()).into_pyarray(py),
            )?;
            d.set_item("start_ns", rec.start_ns)?;
            d.set_item("log_times", rec.log_times)?;
        }
        Some(r) => {
            let names = joint_names.map_or(JointNames::Robot, JointNames::Given);
            let outside = if allow_outside_limits {
                OutsideLimits::Allow
            } else {
                OutsideLimits::Refuse
            };
            let traj = rec
                .trajectory(&r.arm.robot, &names, path, outside)
                .map_err(to_py)?;
            d.set_item("t", traj.t().to_vec().into_pyarray(py))?;
            d.set_item(
                "theta",
                matrix(traj.theta(), r.arm.robot.dof()).into_pyarray(py),
            )?;
        }
    }
    Ok(d)
}
