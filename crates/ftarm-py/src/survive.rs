//! `ftarm.survive`: would a task survive one locked-joint failure (`ftarm survive`; the core's
//! [`ftarm::analysis::survival`])? For each plan, the survival map of joint × failure time,
//! the per-joint shares and P(completion | one locked failure), as numpy arrays.

use nalgebra::{Matrix3, Vector3};
use numpy::IntoPyArray;
use numpy::ndarray::{Array1, Array2};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};

use ftarm::analysis::survival::{Plan, Survival, SurvivalConfig, SurvivalResult, SurvivalTask};
use ftarm::solvers::task_path::TaskPath;
use ftarm::spatial::frame::Frame;
use ftarm::task_space::TaskSpace;

use crate::counts;
use crate::errors::{invalid, to_py};
use crate::robot::PyRobot;
use crate::study::run_study;

/// The task path of the keywords: exactly one of `path` (with `t`), `joint_path` (with `t`),
/// `line` or `arc`. Returns the path, the start and the recorded motion.
#[expect(clippy::too_many_arguments, reason = "the task's keywords")]
fn task_path(
    robot: &ftarm::Robot,
    space: TaskSpace,
    theta: Vec<f64>,
    t: Option<Vec<f64>>,
    path: Option<Vec<Vec<Vec<f64>>>>,
    joint_path: Option<Vec<Vec<f64>>>,
    line: Option<[f64; 3]>,
    (arc, arc_axis, duration, samples): (Option<[f64; 4]>, [f64; 3], f64, usize),
) -> PyResult<SurvivalTask> {
    let given = [
        path.is_some(),
        joint_path.is_some(),
        line.is_some(),
        arc.is_some(),
    ];
    if given.iter().filter(|g| **g).count() != 1 {
        return Err(invalid(
            "survive",
            "give one task: path= (with t=), joint_path= (with t=), line= or arc=",
        ));
    }
    let needs_t = |what: &str| invalid(what, "needs t= (the sample times, s)");
    if let Some(poses) = path {
        let frames = poses
            .iter()
            .enumerate()
            .map(|(k, m)| {
                frame(m).ok_or_else(|| {
                    invalid("path", format!("[{k}] is not a 4×4 pose or a 3-vector"))
                })
            })
            .collect::<PyResult<Vec<_>>>()?;
        let path =
            TaskPath::new(space, t.ok_or_else(|| needs_t("path"))?, &frames).map_err(to_py)?;
        return Ok((path, theta, None));
    }
    if let Some(q) = joint_path {
        let t = t.ok_or_else(|| needs_t("joint_path"))?;
        let rec = q
            .first()
            .cloned()
            .ok_or_else(|| invalid("joint_path", "is empty"))?;
        let path = TaskPath::of_joint_path(robot, space, &t, &q).map_err(to_py)?;
        return Ok((path, rec, Some(q)));
    }
    let path = if let Some([dx, dy, dz]) = line {
        TaskPath::line(
            robot,
            space,
            &theta,
            Vector3::new(dx, dy, dz),
            duration,
            samples,
        )
    } else {
        let [cx, cy, cz, angle] = arc.unwrap_or_default();
        TaskPath::arc(
            robot,
            space,
            &theta,
            (Vector3::new(cx, cy, cz), Vector3::from(arc_axis)),
            angle.to_radians(),
            duration,
            samples,
        )
    };
    Ok((path.map_err(to_py)?, theta, None))
}

/// A sample of `path=`: a 4 × 4 homogeneous pose, or a tool point [x, y, z] (rows of one).
fn frame(m: &[Vec<f64>]) -> Option<Frame> {
    match m {
        [p] if p.len() == 3 => Some(Frame {
            rotation: Matrix3::identity(),
            translation: Vector3::new(p[0], p[1], p[2]),
        }),
        rows if rows.len() == 4 && rows.iter().all(|r| r.len() == 4) => Some(Frame {
            rotation: Matrix3::from_fn(|i, j| rows[i][j]),
            translation: Vector3::new(rows[0][3], rows[1][3], rows[2][3]),
        }),
        _ => None,
    }
}

/// One plan's outcome as a dict.
fn plan_dict<'py>(
    py: Python<'py>,
    res: &SurvivalResult,
    p: usize,
    n: usize,
) -> PyResult<Bound<'py, PyDict>> {
    let plan = &res.plans[p];
    let d = PyDict::new(py);
    d.set_item("plan", plan.plan.name())?;
    d.set_item("error", plan.error.clone())?;
    d.set_item("p_completion", plan.p_completion)?;
    d.set_item("per_joint", plan.per_joint.clone().into_pyarray(py))?;
    let k = res.failure_times.len();
    let rows = if plan.map.is_empty() { 0 } else { n };
    let at = |f: usize, i: usize| &plan.map[f][i];
    d.set_item(
        "completed",
        Array2::from_shape_fn((rows, k), |(f, i)| at(f, i).completed).into_pyarray(py),
    )?;
    d.set_item(
        "failed_at",
        Array2::from_shape_fn((rows, k), |(f, i)| at(f, i).failed_at.unwrap_or(f64::NAN))
            .into_pyarray(py),
    )?;
    let reasons = PyList::empty(py);
    for row in &plan.map {
        let r: Vec<Option<String>> = row.iter().map(|e| e.reason.clone()).collect();
        reasons.append(r)?;
    }
    d.set_item("reason", reasons)?;
    let s = plan.theta.len();
    d.set_item(
        "theta",
        Array2::from_shape_fn((s, if s == 0 { 0 } else { n }), |(i, j)| plan.theta[i][j])
            .into_pyarray(py),
    )?;
    d.set_item("k", Array1::from(plan.k.clone()).into_pyarray(py))?;
    Ok(d)
}

/// Would the task survive one locked-joint failure (`ftarm survive`)? The task is one of
/// `path` ((N, 4, 4) poses or (N, 1, 3) tool points, with `t` (N,) seconds), `joint_path`
/// ((N, n) radians with `t`: the path FK(θ(t)), and the plan "recorded"), `line` (dx, dy,
/// dz) m or `arc` (cx, cy, cz, angle_deg; about `arc_axis`, default z) from `theta` (default:
/// the home). Returns
/// {"task", "t", "failure_times", "failure_weights", "plans": [{"plan", "error",
/// "p_completion", "per_joint" (n,), "completed" (n, K) bool, "failed_at" (n, K) s, NaN where
/// completed, "reason" [[str | None]], "theta" (N, n), "k" (N,)}]}.
#[pyfunction]
#[pyo3(signature = (robot, *, path=None, t=None, joint_path=None, line=None, arc=None, arc_axis=None, duration=1.0, samples=101, theta=None, task=None, plan="all", failure_prob=None, times=None, speed_limits_deg=None, rho=1.0, gradient_step_deg=1.0, manifold_points=64, max_plan_step_deg=10.0, seed=1, threads=None, progress=None))]
#[expect(
    clippy::too_many_arguments,
    reason = "the CLI's parameters as keywords"
)]
pub fn survive<'py>(
    py: Python<'py>,
    robot: &PyRobot,
    path: Option<Vec<Vec<Vec<f64>>>>,
    t: Option<Vec<f64>>,
    joint_path: Option<Vec<Vec<f64>>>,
    line: Option<[f64; 3]>,
    arc: Option<[f64; 4]>,
    arc_axis: Option<[f64; 3]>,
    duration: f64,
    #[pyo3(from_py_with = samples)] samples: usize,
    theta: Option<Vec<f64>>,
    task: Option<&str>,
    plan: &str,
    failure_prob: Option<Vec<f64>>,
    #[pyo3(from_py_with = times)] times: Option<usize>,
    speed_limits_deg: Option<Vec<f64>>,
    rho: f64,
    gradient_step_deg: f64,
    #[pyo3(from_py_with = manifold_points)] manifold_points: usize,
    max_plan_step_deg: f64,
    #[pyo3(from_py_with = counts::seed)] seed: u64,
    #[pyo3(from_py_with = counts::threads)] threads: Option<usize>,
    progress: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyDict>> {
    let r = &robot.arm.robot;
    let space = match task {
        Some(t) => TaskSpace::parse(t).map_err(to_py)?,
        None if TaskSpace::Planar.check(r).is_ok() => TaskSpace::Planar,
        None => TaskSpace::Pose,
    };
    let start = theta.unwrap_or_else(|| r.home().to_vec());
    if start.len() != r.dof() {
        return Err(invalid(
            "theta",
            format!("expected {} joint angles, got {}", r.dof(), start.len()),
        ));
    }
    let (path, start, recorded) = task_path(
        r,
        space,
        start,
        t,
        path,
        joint_path,
        line,
        (arc, arc_axis.unwrap_or([0.0, 0.0, 1.0]), duration, samples),
    )?;
    let plans = Plan::parse_list(plan, recorded.is_some()).map_err(to_py)?;
    let config = SurvivalConfig {
        plans,
        failure_prob,
        times,
        speed_limits_deg,
        rho,
        gradient_step_deg,
        manifold_points,
        max_plan_step_deg,
        seed,
        ..SurvivalConfig::new(path, start, recorded)
    };
    config.check(r).map_err(to_py)?;
    let robot = r.clone();
    let (run, res) = run_study(py, threads, progress, move |c| {
        let run = Survival::prepare(robot, config, c)?;
        let res = run.whole(c)?;
        Ok((run, res))
    })?;
    let d = PyDict::new(py);
    d.set_item("task", space.name())?;
    d.set_item("t", run.config.path.times().to_vec().into_pyarray(py))?;
    d.set_item("failure_times", res.failure_times.clone().into_pyarray(py))?;
    d.set_item("failure_weights", res.weights.clone().into_pyarray(py))?;
    let plans = PyList::empty(py);
    for p in 0..res.plans.len() {
        plans.append(plan_dict(py, &res, p, r.dof())?)?;
    }
    d.set_item("plans", plans)?;
    Ok(d)
}

fn samples(obj: &Bound<'_, PyAny>) -> PyResult<usize> {
    counts::count(obj, "samples")
}

fn manifold_points(obj: &Bound<'_, PyAny>) -> PyResult<usize> {
    counts::count(obj, "manifold_points")
}

fn times(obj: &Bound<'_, PyAny>) -> PyResult<Option<usize>> {
    if obj.is_none() {
        return Ok(None);
    }
    counts::count(obj, "times").map(Some)
}
