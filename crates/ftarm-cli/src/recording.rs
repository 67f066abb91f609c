//! `ftarm recording`: K, the worst joint and I along a recorded joint trajectory (a CSV or
//! JSON θ(t) file, or a ROS 2 bag's `sensor_msgs/msg/JointState` topic), from the fast kernel.

use clap::Args;
use serde::Serialize;

use ftarm::error::{Error, Result, shown};
use ftarm::io::joint_trajectory::{JointNames, JointTrajectory};
use ftarm::io::joint_trajectory_text::{from_csv, from_json};
use ftarm::io::ros2_bag::read_joint_states_at;
use ftarm::kernel::FaultKernel;
use ftarm::model::joint_angles::OutsideLimits;
use ftarm::model::robot::Robot;

use crate::args::{ChainArgs, print_json};
use crate::out::outln;
use crate::progress::write_file;

/// The largest CSV or JSON trajectory file read (bytes).
const MAX_TEXT_BYTES: usize = 256 << 20;

/// Where a recorded run comes from: a joint trajectory file or a ROS 2 bag's topic (shared by
/// `ftarm recording` and `ftarm survive`).
#[derive(Debug, Args)]
pub struct RecordedRun {
    /// A joint trajectory: CSV (header `t,NAME1,…`, seconds and degrees) or JSON
    /// (`{"t": […], "theta_deg": [[…], …]}`); see docs/recordings.md.
    #[arg(long, conflicts_with = "bag")]
    pub joint_trajectory: Option<String>,
    /// A ROS 2 bag (MCAP): the bag's folder or its .mcap file.
    #[arg(long)]
    pub bag: Option<String>,
    /// The bag's topic of sensor_msgs/msg/JointState messages.
    #[arg(long, default_value = "/joint_states")]
    pub topic: String,
    /// The recorded name of each of the robot's joints, in its order, "a,b,…" (default: the
    /// robot file's joint names, or theta1 … thetaN).
    #[arg(long)]
    pub joint_names: Option<String>,
}

impl RecordedRun {
    /// The file given (`--joint-trajectory` or `--bag`), if any.
    pub fn source(&self) -> Option<&str> {
        self.joint_trajectory.as_deref().or(self.bag.as_deref())
    }

    /// The trajectory named by `--joint-trajectory` or `--bag`/`--topic`.
    pub fn read(&self, robot: &Robot, outside: OutsideLimits) -> Result<JointTrajectory> {
        let names = match &self.joint_names {
            Some(text) => JointNames::Given(text.split(',').map(|s| s.trim().to_owned()).collect()),
            None => JointNames::Robot,
        };
        // Before the bag is read: the names alone can be wrong.
        names.check(robot)?;
        for (flag, given) in [
            ("--joint-trajectory", &self.joint_trajectory),
            ("--bag", &self.bag),
        ] {
            if given.as_deref().is_some_and(|p| p.trim().is_empty()) {
                return Err(Error::invalid(flag, "names no file (the path is empty)"));
            }
        }
        if let Some(path) = &self.joint_trajectory {
            let text = ftarm::file::read_limited(path, "joint trajectory", MAX_TEXT_BYTES)?;
            let json = text.trim_start().starts_with('{');
            let parse = if json { from_json } else { from_csv };
            return parse(&text, path, robot, &names, outside);
        }
        let Some(bag) = &self.bag else {
            return Err(Error::invalid(
                "--joint-trajectory",
                "give --joint-trajectory FILE or --bag PATH",
            ));
        };
        read_joint_states_at(bag, &self.topic)?.trajectory(robot, &names, bag, outside)
    }
}

/// Arguments of `ftarm recording`.
#[derive(Debug, Args)]
pub struct RecordingArgs {
    /// A preset (pa10, panda, iiwa7, …), a robot JSON file or a URDF file.
    #[arg(long)]
    pub robot: String,
    /// The chain of a URDF robot.
    #[command(flatten)]
    pub chain: ChainArgs,
    /// The recorded run.
    #[command(flatten)]
    pub recorded: RecordedRun,
    /// Accept recorded angles outside the robot's joint limits (refused by default).
    #[arg(long)]
    pub allow_outside_limits: bool,
    /// Print one JSON object instead of text.
    #[arg(long)]
    pub json: bool,
    /// Write t, K, the worst joint, I and θ (degrees) per sample to this CSV file.
    #[arg(long)]
    pub csv: Option<String>,
}

/// K, the worst joint (1-based) and I at every sample.
#[derive(Debug, Serialize)]
struct Along {
    robot: String,
    source: String,
    samples: usize,
    duration_s: f64,
    t: Vec<f64>,
    k: Vec<f64>,
    worst_joint: Vec<usize>,
    isotropy: Vec<f64>,
    k_min: f64,
    k_min_t: f64,
    k_mean: f64,
}

/// The checks before any work: the output is not an input, the robot, the recording.
pub fn prepare(a: &RecordingArgs) -> Result<(Robot, JointTrajectory)> {
    if let Some(out) = &a.csv {
        let inputs: Vec<&str> = a.recorded.source().into_iter().collect();
        ftarm::file::refuse_overwriting_inputs(&[("--csv", out.as_str())], &inputs)?;
    }
    let robot = a.chain.load(&a.robot)?;
    let outside = if a.allow_outside_limits {
        OutsideLimits::Allow
    } else {
        OutsideLimits::Refuse
    };
    let traj = a.recorded.read(&robot, outside)?;
    Ok((robot, traj))
}

/// Runs `ftarm recording`.
pub fn run(a: &RecordingArgs) -> Result<()> {
    let (robot, traj) = prepare(a)?;
    let along = measures_along(&robot, &traj, a.recorded.source().unwrap_or_default());
    if let Some(path) = &a.csv {
        write_file("--csv", path, &csv(&along, &traj))?;
    }
    if a.json {
        return print_json(&along);
    }
    outln!(
        "{}: {} samples over {} s of robot '{}'",
        along.source,
        along.samples,
        shown(along.duration_s),
        along.robot
    );
    let i = along.k.iter().position(|&k| k == along.k_min).unwrap_or(0);
    outln!(
        "K: min {:.6} at t = {} s (worst joint {}), mean {:.6}",
        along.k_min,
        shown(along.k_min_t),
        along.worst_joint[i],
        along.k_mean
    );
    let i_min = along.isotropy.iter().copied().fold(f64::INFINITY, f64::min);
    outln!("I: min {i_min:.6}");
    Ok(())
}

/// K, F and I at every sample, by the fast kernel.
fn measures_along(robot: &Robot, traj: &JointTrajectory, source: &str) -> Along {
    let kernel = FaultKernel::new(robot);
    let mut along = Along {
        robot: robot.name().to_owned(),
        source: source.to_owned(),
        samples: traj.len(),
        duration_s: traj.duration(),
        t: traj.t().to_vec(),
        k: Vec::with_capacity(traj.len()),
        worst_joint: Vec::with_capacity(traj.len()),
        isotropy: Vec::with_capacity(traj.len()),
        k_min: f64::INFINITY,
        k_min_t: 0.0,
        k_mean: 0.0,
    };
    for (q, &t) in traj.theta().iter().zip(traj.t()) {
        let m = kernel.analyze(q);
        if m.failures.k < along.k_min {
            along.k_min = m.failures.k;
            along.k_min_t = t;
        }
        along.k.push(m.failures.k);
        along.worst_joint.push(m.failures.worst + 1);
        along.isotropy.push(m.isotropy);
    }
    along.k_mean = along.k.iter().sum::<f64>() / along.k.len() as f64;
    along
}

/// One row per sample: t, K, the worst joint, I, θ in degrees.
fn csv(along: &Along, traj: &JointTrajectory) -> String {
    let n = traj.theta()[0].len();
    let mut s = String::from("t,k,worst_joint,isotropy");
    for i in 1..=n {
        s.push_str(&format!(",theta{i}_deg"));
    }
    s.push('\n');
    for (k, q) in traj.theta().iter().enumerate() {
        s.push_str(&format!(
            "{},{},{},{}",
            along.t[k], along.k[k], along.worst_joint[k], along.isotropy[k]
        ));
        for x in q {
            s.push_str(&format!(",{}", x.to_degrees()));
        }
        s.push('\n');
    }
    s
}
