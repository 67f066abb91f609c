//! Joint trajectories written as text.
//!
//! **CSV**: a header row `t,NAME1,NAME2,…` (`t` in seconds, then one column per joint in
//! degrees, named as [`JointNames`] says: the robot's joint names or `theta1` … `thetaN`, in
//! any order), then one row per sample. Blank lines and lines starting with `#` are skipped;
//! fields are trimmed. A column that names no joint of the robot is refused (a typo would
//! otherwise drop a joint silently).
//!
//! **JSON**: `{"t": [t0, t1, …], "theta_deg": [[θ1, …, θn], …], "joints": [NAME1, …]}`;
//! `joints` is optional (without it the columns are in the robot's joint order).

use serde::Deserialize;

use super::joint_trajectory::{JointNames, JointTrajectory, MAX_TRAJECTORY_SAMPLES, listed};
use crate::error::{Error, Result};
use crate::model::joint_angles::OutsideLimits;
use crate::model::robot::Robot;

/// Reads a CSV joint trajectory (see the module docs). `source` names the file.
pub fn from_csv(
    text: &str,
    source: &str,
    robot: &Robot,
    names: &JointNames,
    outside: OutsideLimits,
) -> Result<JointTrajectory> {
    let mut rows = super::csv_lines(text);
    let Some((header_line, header)) = rows.next() else {
        return Err(Error::invalid(
            source,
            "is empty (expected a header row: t,theta1,…)",
        ));
    };
    let header: Vec<String> = header.split(',').map(|h| h.trim().to_owned()).collect();
    let at = |line: usize| format!("{source}: line {line}");
    if header[0] != "t" {
        return Err(Error::invalid(
            at(header_line),
            format!(
                "the first column must be 't' (seconds), found '{}'",
                header[0]
            ),
        ));
    }
    let joints = &header[1..];
    if let Some((i, dup)) = joints
        .iter()
        .enumerate()
        .find(|(i, h)| joints[..*i].contains(h))
    {
        return Err(Error::invalid(
            at(header_line),
            format!("column {} repeats the name '{dup}'", i + 2),
        ));
    }
    let columns = names.columns(robot, joints, &at(header_line))?;
    if let Some(extra) = joints
        .iter()
        .enumerate()
        .find(|(c, _)| !columns.contains(c))
    {
        return Err(Error::invalid(
            at(header_line),
            format!(
                "column '{}' names no joint of robot '{}' (its joints here: {})",
                extra.1,
                robot.name(),
                listed(
                    &columns
                        .iter()
                        .map(|&c| joints[c].clone())
                        .collect::<Vec<_>>()
                )
            ),
        ));
    }
    let mut t = Vec::new();
    let mut theta_deg = Vec::new();
    for (line, row) in rows {
        if t.len() == MAX_TRAJECTORY_SAMPLES {
            return Err(Error::invalid(
                source,
                format!("holds more than {MAX_TRAJECTORY_SAMPLES} samples"),
            ));
        }
        let fields: Vec<&str> = row.split(',').map(str::trim).collect();
        if fields.len() != header.len() {
            return Err(Error::invalid(
                at(line),
                format!(
                    "{} values, but the header has {} columns",
                    fields.len(),
                    header.len()
                ),
            ));
        }
        let mut values = Vec::with_capacity(fields.len());
        for (c, f) in fields.iter().enumerate() {
            let v: f64 = f.parse().map_err(|_| {
                Error::invalid(
                    at(line),
                    format!("column '{}': '{f}' is not a number", header[c]),
                )
            })?;
            values.push(v);
        }
        t.push(values[0]);
        theta_deg.push(columns.iter().map(|&c| values[c + 1]).collect::<Vec<f64>>());
    }
    finish(robot, t, theta_deg, source, outside)
}

/// The JSON form (see the module docs).
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct TrajectoryJson {
    t: Vec<f64>,
    theta_deg: Vec<Vec<f64>>,
    #[serde(default)]
    joints: Option<Vec<String>>,
}

/// Reads a JSON joint trajectory (see the module docs). `source` names the file.
pub fn from_json(
    text: &str,
    source: &str,
    robot: &Robot,
    names: &JointNames,
    outside: OutsideLimits,
) -> Result<JointTrajectory> {
    let doc: TrajectoryJson = super::json_document(text, source)?;
    if doc.t.len() > MAX_TRAJECTORY_SAMPLES {
        return Err(Error::invalid(
            format!("{source}: t"),
            format!("holds more than {MAX_TRAJECTORY_SAMPLES} samples"),
        ));
    }
    let columns = match &doc.joints {
        Some(joints) => names.columns(robot, joints, &format!("{source}: joints"))?,
        None => (0..robot.dof()).collect(),
    };
    let width = doc.joints.as_ref().map_or(robot.dof(), Vec::len);
    let mut theta_deg = Vec::with_capacity(doc.theta_deg.len());
    for (k, row) in doc.theta_deg.iter().enumerate() {
        if row.len() != width {
            return Err(Error::invalid(
                format!("{source}: theta_deg[{k}]"),
                format!("holds {} angles, expected {width}", row.len()),
            ));
        }
        theta_deg.push(columns.iter().map(|&c| row[c]).collect());
    }
    finish(robot, doc.t, theta_deg, source, outside)
}

/// Degrees to radians, then [`JointTrajectory::new`].
fn finish(
    robot: &Robot,
    t: Vec<f64>,
    theta_deg: Vec<Vec<f64>>,
    source: &str,
    outside: OutsideLimits,
) -> Result<JointTrajectory> {
    let theta: Vec<Vec<f64>> = theta_deg
        .into_iter()
        .map(|q| q.into_iter().map(f64::to_radians).collect())
        .collect();
    JointTrajectory::new(robot, t, &theta, source, outside)
}
