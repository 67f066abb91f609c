//! `ftarm.Robot`: a validated robot (the core's [`ftarm::Robot`] with its fast kernel) and
//! every per-configuration and batch method on it. Angles are radians throughout.

use numpy::{IntoPyArray, PyArray1, PyArray2};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyString};

use ftarm::model::presets::{PRESETS, preset_names};
use ftarm::reference::kinematics::Kinematics;
use ftarm::{Arm, Convention, JointSpec, RobotSpec, ToolSpec};

use crate::arrays::{configuration, configurations, numbers};
use crate::errors::{invalid, to_py};
use crate::measures::{Measures, Report, jacobian_array};
use crate::pools::Workers;
use crate::{batch, batch_measures, counts, selfmotion};

/// (∇K, ∇I) as two numpy arrays.
type GradientArrays<'py> = (Bound<'py, PyArray1<f64>>, Bound<'py, PyArray1<f64>>);

/// A serial arm of 2–32 revolute joints described by DH rows (lengths in metres; every angle
/// the Python API takes or returns is in radians).
///
/// Build one with `Robot.preset`, `Robot.from_urdf`, `Robot.from_json`, `Robot.from_dh`,
/// `Robot.from_rtb` or `Robot.from_pinocchio`; `to_json` and `to_urdf` write it back, and it pickles (as its JSON).
/// Batches of configurations (N, n) run on the fast kernel with the GIL released: `k`,
/// `k_above`, `measures`, `jacobian`, `fkine`; `measure` and `measure_batch` are the
/// reference SVD path with gradients.
///
/// Configurations (`q`) are ndarrays of an integer or floating dtype or lists of ints and
/// floats: another dtype (bool, complex, str, object, datetime64, …), a bool in a list or a
/// masked array with masked entries is a TypeError naming the argument and the dtype.
/// `threads` is None or 1–1024: a negative count is a ValueError, a bool a TypeError.
#[pyclass(module = "ftarm", name = "Robot", frozen)]
pub struct PyRobot {
    pub arm: Arm,
}

impl PyRobot {
    fn new(robot: ftarm::Robot) -> Self {
        Self {
            arm: Arm::new(robot),
        }
    }

    /// The robot's home configuration when `q` is None, else `q` checked as one configuration.
    fn theta_or_home(&self, q: Option<&Bound<'_, PyAny>>, what: &str) -> PyResult<Vec<f64>> {
        match q {
            Some(q) => configuration(q, self.arm.dof(), what),
            None => Ok(self.arm.robot.home().to_vec()),
        }
    }
}

/// A frame as a 4×4 homogeneous matrix.
fn homogeneous(f: &ftarm::Frame) -> numpy::ndarray::Array2<f64> {
    numpy::ndarray::Array2::from_shape_fn((4, 4), |(r, c)| match (r, c) {
        (3, 3) => 1.0,
        (3, _) => 0.0,
        (_, 3) => f.translation[r],
        _ => f.rotation[(r, c)],
    })
}

/// A path-like (str or os.PathLike) as a string.
fn path_text(obj: &Bound<'_, PyAny>) -> PyResult<String> {
    if obj.is_instance_of::<PyString>() {
        return obj.extract();
    }
    let fspath = obj.py().import("os")?.getattr("fspath")?;
    fspath.call1((obj,))?.extract()
}

/// Refuses a `str` that is neither the text of a `kind` document (which starts with `start`)
/// nor the path of something that exists, with a `ValueError` that says both (a
/// `FileNotFoundError` alone would hide that the text was not recognised). An os.PathLike
/// is a path for sure: a missing one stays a `FileNotFoundError`.
fn text_or_existing_path(
    obj: &Bound<'_, PyAny>,
    text: &str,
    kind: &str,
    start: char,
) -> PyResult<()> {
    if !obj.is_instance_of::<PyString>() || std::path::Path::new(text).exists() {
        return Ok(());
    }
    let shown: String = text.chars().take(60).collect();
    let shown = if shown.len() < text.len() {
        format!("{shown:?}…")
    } else {
        format!("{shown:?}")
    };
    Err(invalid(
        "path_or_text",
        format!(
            "{shown} is neither {kind} text (which starts with '{start}') nor the path of a \
             file that exists"
        ),
    ))
}

/// DH rows from radians (the core stores the degrees of a robot file).
fn joint_specs(
    alpha: &[f64],
    a: &[f64],
    d: &[f64],
    offset: Option<&[f64]>,
    limits: Option<&[Option<[f64; 2]>]>,
) -> PyResult<Vec<JointSpec>> {
    let n = alpha.len();
    for (what, len) in [("a", a.len()), ("d", d.len())]
        .into_iter()
        .chain(offset.map(|o| ("offset", o.len())))
        .chain(limits.map(|l| ("limits", l.len())))
    {
        if len != n {
            return Err(invalid(
                what,
                format!("has {len} entries but alpha has {n} (one per joint)"),
            ));
        }
    }
    Ok((0..n)
        .map(|i| JointSpec {
            name: None,
            alpha_deg: alpha[i].to_degrees(),
            a: a[i],
            d: d[i],
            theta_offset_deg: offset.map_or(0.0, |o| o[i].to_degrees()),
            limits_deg: limits
                .and_then(|l| l[i])
                .map(|[lo, hi]| [lo.to_degrees(), hi.to_degrees()]),
        })
        .collect())
}

/// `limits` as one optional (min, max) pair per joint (rad).
fn limit_pairs(limits: &Bound<'_, PyAny>) -> PyResult<Vec<Option<[f64; 2]>>> {
    let mut out = Vec::new();
    for (i, row) in limits.try_iter()?.enumerate() {
        let row = row?;
        if row.is_none() {
            out.push(None);
            continue;
        }
        let pair = numbers(&row, &format!("limits[{i}]"))?;
        let [lo, hi] = pair[..] else {
            return Err(invalid(
                &format!("limits[{i}]"),
                format!(
                    "must be a (min, max) pair or None, got {} numbers",
                    pair.len()
                ),
            ));
        };
        out.push(Some([lo, hi]));
    }
    Ok(out)
}

#[pymethods]
impl PyRobot {
    /// A shipped robot (`ftarm.PRESETS`): the paper's "pa10" (Table I), "modified" (Table II,
    /// a2 = a4 = 2 m, d7 = 1 m) and "optimized" (Table III, d7 = 1.1 m, home = the design
    /// configuration of eq. 18), "planar3r" (a planar 3R of 1 m links, the failure-tolerant
    /// workspace papers' arm), and the 7-joint arms "panda" (Franka Emika Panda), "fr3"
    /// (Franka Research 3), "iiwa7" and "iiwa14" (KUKA LBR iiwa 7 R800, 14 R820), "gen3"
    /// (Kinova Gen3), "jaco2_7dof" (Kinova Jaco2 j2s7s300), "sawyer" (Rethink Sawyer),
    /// "baxter_left" (one Baxter arm), "xarm7" (UFACTORY xArm 7) and "wam7" (Barrett WAM).
    /// An unknown name is a ValueError listing them.
    #[staticmethod]
    fn preset(name: &str) -> PyResult<Self> {
        ftarm::preset(name).map(Self::new).ok_or_else(|| {
            invalid(
                &format!("preset '{name}'"),
                format!("unknown; the presets are {}", preset_names()),
            )
        })
    }

    /// A robot from robot JSON (the `ftarm` file format: degrees and metres): `path_or_text`
    /// is the JSON text itself when it starts with "{", else a path (str or os.PathLike).
    /// A str that is neither (no "{" and no such file) is a ValueError saying so; a missing
    /// os.PathLike a FileNotFoundError; a file that is not robot JSON a ValueError naming it.
    #[staticmethod]
    fn from_json(path_or_text: &Bound<'_, PyAny>) -> PyResult<Self> {
        let text = path_text(path_or_text)?;
        if text.trim_start().starts_with('{') {
            return ftarm::Robot::from_json(&text, "robot JSON")
                .map(Self::new)
                .map_err(to_py);
        }
        text_or_existing_path(path_or_text, &text, "robot JSON", '{')?;
        let body = ftarm::file::read_limited(&text, "robot", ftarm::model::spec::MAX_FILE_BYTES)
            .map_err(to_py)?;
        ftarm::Robot::from_json(&body, &text)
            .map(Self::new)
            .map_err(to_py)
    }

    /// A robot from a URDF file (a path, or the URDF text itself when it starts with "<"):
    /// the chain of revolute joints from `base` (default: the root link) to `tip` (default: the
    /// end of the longest chain; a ValueError lists the candidates when that is not unique),
    /// written exactly as standard DH rows with base and tool frames. θ = 0 is the file's zero
    /// pose; limits, joint names and axis senses come from the file. A str that is neither
    /// URDF text nor the path of a file that exists is a ValueError saying so.
    #[staticmethod]
    #[pyo3(signature = (path_or_text, base=None, tip=None))]
    fn from_urdf(
        path_or_text: &Bound<'_, PyAny>,
        base: Option<String>,
        tip: Option<String>,
    ) -> PyResult<Self> {
        let text = path_text(path_or_text)?;
        let choice = ftarm::model::urdf::ChainChoice { base, tip };
        if text.trim_start().starts_with('<') {
            return ftarm::model::urdf::robot_from_urdf(&text, "URDF text", &choice)
                .map(Self::new)
                .map_err(to_py);
        }
        text_or_existing_path(path_or_text, &text, "URDF", '<')?;
        let body =
            ftarm::file::read_limited(&text, "URDF", ftarm::model::urdf::document::MAX_URDF_BYTES)
                .map_err(to_py)?;
        ftarm::model::urdf::robot_from_urdf(&body, &text, &choice)
            .map(Self::new)
            .map_err(to_py)
    }

    /// A robot from DH columns, angles in radians (as numpy users write them): link twists
    /// `alpha`, lengths `a` and offsets `d` (m), optional joint offsets `offset` (rad), the
    /// `convention` "standard" (distal, the paper's tables) or "modified" (Craig: row i holds
    /// α_{i−1}, a_{i−1}, d_i), optional `limits` (one (min, max) pair in rad or None per
    /// joint), a `tool` point (m, in the last frame) and a `home` configuration (rad).
    #[staticmethod]
    #[pyo3(signature = (alpha, a, d, offset=None, convention="standard", limits=None, tool=None, home=None, name="DH robot"))]
    #[expect(
        clippy::too_many_arguments,
        reason = "the Python signature of the issue"
    )]
    fn from_dh(
        alpha: &Bound<'_, PyAny>,
        a: &Bound<'_, PyAny>,
        d: &Bound<'_, PyAny>,
        offset: Option<&Bound<'_, PyAny>>,
        convention: &str,
        limits: Option<&Bound<'_, PyAny>>,
        tool: Option<&Bound<'_, PyAny>>,
        home: Option<&Bound<'_, PyAny>>,
        name: &str,
    ) -> PyResult<Self> {
        let convention = match convention {
            "standard" => Convention::Standard,
            "modified" => Convention::Modified,
            other => {
                return Err(invalid(
                    "convention",
                    format!("must be 'standard' or 'modified', got '{other}'"),
                ));
            }
        };
        let offset = offset.map(|o| numbers(o, "offset")).transpose()?;
        let limits = limits.map(limit_pairs).transpose()?;
        let joints = joint_specs(
            &numbers(alpha, "alpha")?,
            &numbers(a, "a")?,
            &numbers(d, "d")?,
            offset.as_deref(),
            limits.as_deref(),
        )?;
        let tool = match tool {
            Some(t) => {
                let p = numbers(t, "tool")?;
                let [x, y, z] = p[..] else {
                    return Err(invalid(
                        "tool",
                        format!("must have 3 coordinates, got {}", p.len()),
                    ));
                };
                Some(ToolSpec::at([x, y, z]))
            }
            None => None,
        };
        let home_deg = home
            .map(|h| numbers(h, "home"))
            .transpose()?
            .map(|h| h.iter().map(|t| t.to_degrees()).collect());
        let spec = RobotSpec {
            name: name.to_owned(),
            description: None,
            convention,
            joints,
            base: None,
            tool,
            home_deg,
            length_scale: None,
        };
        ftarm::Robot::new(spec).map(Self::new).map_err(to_py)
    }

    /// A robot from a Robotics Toolbox for Python robot, read by duck typing (`roboticstoolbox`
    /// is not imported). A `DHRobot` (anything with `links` carrying `a`, `d`, `alpha`,
    /// `offset` (rad), `qlim` and a boolean `mdh`) gives its DH columns, limits, convention and
    /// tool point; the base transform and the tool rotation are ignored (K and I do not depend
    /// on them). An ETS-based `Robot` (`rtb.models.Panda()`, the URDF models; also a DHRobot
    /// with flipped joints) is read from `dhrobot.ets(start, end)` with its base and tool,
    /// written as a URDF chain for the URDF importer (exact standard DH rows with base and tool
    /// frames), and checked against `dhrobot.fkine`. Joints whose zero lies outside their
    /// limits start at the middle of their range. Prismatic joints, joints out of chain order,
    /// a branched robot without `end`, and objects that are neither are a ValueError that says
    /// what to do instead (`Robot.from_urdf(path)`).
    #[staticmethod]
    #[pyo3(signature = (dhrobot, start=None, end=None))]
    fn from_rtb<'py>(
        dhrobot: &Bound<'py, PyAny>,
        start: Option<&Bound<'py, PyAny>>,
        end: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, Self>> {
        let py = dhrobot.py();
        let adapter = py.import("ftarm._rtb")?;
        let (kind, kwargs): (String, Bound<'py, PyDict>) = adapter
            .getattr("arguments")?
            .call1((dhrobot, start, end))?
            .extract()?;
        let get = |key: &str| -> PyResult<Option<Bound<'py, PyAny>>> {
            Ok(kwargs.get_item(key)?.filter(|v| !v.is_none()))
        };
        let name: String = get("name")?.map_or(Ok("RTB robot".to_owned()), |c| c.extract())?;
        if kind == "urdf" {
            let text = |key: &str| -> PyResult<String> {
                get(key)?
                    .ok_or_else(|| invalid("dhrobot", format!("the RTB adapter gave no {key}")))?
                    .extract()
            };
            let choice = ftarm::model::urdf::ChainChoice {
                base: Some(text("base")?),
                tip: Some(text("tip")?),
            };
            let source = format!("RTB robot '{name}' (its ETS as a URDF chain)");
            let mut spec = ftarm::model::urdf::spec_from_urdf(&text("urdf")?, &source, &choice)
                .map_err(to_py)?;
            spec.description = Some(format!(
                "read from the Robotics Toolbox robot '{name}' (its ETS); standard DH by the \
                 common-normal construction"
            ));
            spec.name = name;
            spec.home_deg = get("home")?
                .map(|h| numbers(&h, "home"))
                .transpose()?
                .map(|h| h.iter().map(|t| t.to_degrees()).collect());
            let built = Bound::new(py, Self::new(ftarm::Robot::new(spec).map_err(to_py)?))?;
            adapter
                .getattr("check_against_fkine")?
                .call1((dhrobot, &built, start, end))?;
            return Ok(built);
        }
        let (alpha, a, d) = (get("alpha")?, get("a")?, get("d")?);
        let (Some(alpha), Some(a), Some(d)) = (alpha, a, d) else {
            return Err(invalid("dhrobot", "the RTB adapter returned no DH columns"));
        };
        let convention: String =
            get("convention")?.map_or(Ok("standard".to_owned()), |c| c.extract())?;
        let robot = Self::from_dh(
            &alpha,
            &a,
            &d,
            get("offset")?.as_ref(),
            &convention,
            get("limits")?.as_ref(),
            get("tool")?.as_ref(),
            get("home")?.as_ref(),
            &name,
        )?;
        Bound::new(py, robot)
    }

    /// The serial chain of a `pinocchio.Model` from `base_frame` (a frame name; default: the
    /// world) to `tip_frame` (a frame name: the tool point is its origin): its revolute joints
    /// (about x, y, z, an unaligned axis, or unbounded) with their placements and position
    /// limits, and the base and tip frames' placements, written exactly as standard DH rows
    /// with base and tool frames (through the URDF importer) and checked against pinocchio's
    /// own forward kinematics; θ is the chain's joint angles, base first (pinocchio's (cos,
    /// sin) pair of an unbounded joint is one angle here). Prismatic, spherical, planar and
    /// free-flyer joints on the chain, unknown frames and a base frame off the tip's path to
    /// the world are a ValueError saying so.
    #[staticmethod]
    #[pyo3(signature = (model, tip_frame, base_frame=None))]
    fn from_pinocchio<'py>(
        model: &Bound<'py, PyAny>,
        tip_frame: &Bound<'py, PyAny>,
        base_frame: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let py = model.py();
        py.import("ftarm._pinocchio")?.getattr("build")?.call1((
            py.get_type::<Self>(),
            model,
            tip_frame,
            base_frame,
        ))
    }

    /// The robot as `ftarm` robot JSON (degrees and metres), readable by `Robot.from_json`,
    /// the CLI and the app.
    fn to_json(&self) -> String {
        self.arm.robot.spec().to_json()
    }

    /// The robot as URDF text (links `link0` … `linkN` and `tool`, joints named as in the
    /// robot; `ftarm to-urdf`), which `Robot.from_urdf` reads back to the same kinematics.
    /// With `path` (str or os.PathLike) the text is also written there, atomically (an existing
    /// file is replaced whole or not at all; a folder, device or FIFO is refused).
    #[pyo3(signature = (path=None))]
    fn to_urdf(&self, path: Option<&Bound<'_, PyAny>>) -> PyResult<String> {
        let text = ftarm::model::urdf::export::to_urdf(&self.arm.robot);
        if let Some(path) = path {
            let path = path_text(path)?;
            ftarm::file::write_atomic("path", &path, text.as_bytes()).map_err(to_py)?;
        }
        Ok(text)
    }

    /// This robot with length scale `length_scale` (the CLI's `--length-scale`): a number of
    /// metres, or "auto" (the arm's reach, Σ√(aᵢ² + dᵢ²) + |tool|). The linear rows of J, and
    /// so K, fσm, σ, I and their gradients, are in units of L; poses stay in metres. Studies
    /// and comparisons run on the robot you pass, so pass the scaled one.
    fn with_length_scale(&self, length_scale: &Bound<'_, PyAny>) -> PyResult<Self> {
        let what = "length_scale";
        let scale = if let Ok(text) = length_scale.extract::<String>() {
            ftarm::model::length_scale::LengthScale::parse(&text, what).map_err(to_py)?
        } else {
            if counts::is_bool(length_scale) {
                return Err(pyo3::exceptions::PyTypeError::new_err(format!(
                    "{what}: expected a number of metres or 'auto', got {}",
                    counts::described(length_scale)
                )));
            }
            let l: f64 = length_scale.extract().map_err(|_| {
                pyo3::exceptions::PyTypeError::new_err(format!(
                    "{what}: expected a number of metres or 'auto', got {}",
                    counts::described(length_scale)
                ))
            })?;
            ftarm::model::length_scale::LengthScale::Metres(
                ftarm::model::length_scale::check_length_scale(what, l).map_err(to_py)?,
            )
        };
        scale
            .apply(&self.arm.robot, what)
            .map(Self::new)
            .map_err(to_py)
    }

    /// L, metres (1 unless set): K, fσm, σ and I are in units of L.
    #[getter]
    fn length_scale(&self) -> f64 {
        self.arm.robot.length_scale()
    }

    /// The joints' names, one str per joint: the file's (URDF, robot JSON), else "joint i".
    #[getter]
    fn joint_names(&self) -> Vec<String> {
        (0..self.arm.dof())
            .map(|i| self.arm.robot.joint_name(i))
            .collect()
    }

    /// DH frame 0 in the world as a 4×4 homogeneous matrix (metres): the robot's base frame.
    #[getter]
    fn base<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        homogeneous(self.arm.robot.base()).into_pyarray(py)
    }

    /// The tool frame in the last DH frame as a 4×4 homogeneous matrix (metres): its origin is
    /// the tool point whose velocity J's linear rows give.
    #[getter]
    fn tool<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        homogeneous(self.arm.robot.tool_frame()).into_pyarray(py)
    }

    /// Pickling (joblib, multiprocessing): the robot travels as its robot JSON, which
    /// rebuilds it exactly (`Robot.from_json`), so the copy is equal and gives the same bits.
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<(Bound<'py, PyAny>, (String,))> {
        let ctor = slf.get_type().getattr("from_json")?;
        Ok((ctor, (slf.get().arm.robot.spec().to_json(),)))
    }

    /// Two robots are equal when their descriptions (what `to_json` writes) are.
    fn __eq__(&self, other: &Bound<'_, PyAny>) -> bool {
        other
            .cast::<Self>()
            .is_ok_and(|o| o.get().arm.robot.spec() == self.arm.robot.spec())
    }

    fn __hash__(&self) -> u64 {
        use std::hash::{Hash, Hasher};
        let mut h = std::collections::hash_map::DefaultHasher::new();
        self.arm.robot.spec().to_json().hash(&mut h);
        h.finish()
    }

    /// Display name.
    #[getter]
    fn name(&self) -> &str {
        self.arm.robot.name()
    }

    /// Number of joints n.
    #[getter]
    fn dof(&self) -> usize {
        self.arm.dof()
    }

    /// "standard" or "modified" DH.
    #[getter]
    fn convention(&self) -> &'static str {
        self.arm.robot.convention().name()
    }

    /// The home configuration (rad), an (n,) array.
    #[getter]
    fn home<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_slice(py, self.arm.robot.home())
    }

    /// Joint limits (rad) as an (n, 2) array; −inf/inf for a joint without limits.
    #[getter]
    fn limits<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        let joints = self.arm.robot.joints();
        numpy::ndarray::Array2::from_shape_fn((joints.len(), 2), |(i, s)| {
            joints[i].limits.map_or(
                if s == 0 {
                    f64::NEG_INFINITY
                } else {
                    f64::INFINITY
                },
                |l| l[s],
            )
        })
        .into_pyarray(py)
    }

    /// The measures at `q` (rad; the home configuration when omitted) on the reference path,
    /// bit-equal to `ftarm measure --json`: K (eq. 3), F, I (eq. 7), σave (eq. 6), the bound of
    /// eq. 4, fσm (eq. 2), σ₁…σ₆, J (eq. 1), ∇K (eq. 11), ∇I (eq. 17) and the pose.
    #[pyo3(signature = (q=None))]
    fn measure(&self, q: Option<&Bound<'_, PyAny>>) -> PyResult<Measures> {
        let theta = self.theta_or_home(q, "q")?;
        Ok(Measures::new(Report::of_robot(&self.arm.robot, &theta)))
    }

    /// (∇K, ∇I) at `q` per radian (eqs. 11 and 17), two (n,) arrays. Where two failures tie,
    /// ∇K is the gradient of the lowest-index worst failure (a one-sided derivative).
    #[pyo3(signature = (q=None))]
    fn gradients<'py>(
        &self,
        py: Python<'py>,
        q: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<GradientArrays<'py>> {
        let theta = self.theta_or_home(q, "q")?;
        let kin = Kinematics::new(&self.arm.robot, &theta);
        let g = ftarm::gradients(&kin, &ftarm::analyze(&kin.jacobian()));
        Ok((g.grad_k.into_pyarray(py), g.grad_i.into_pyarray(py)))
    }

    /// The 6×n geometric Jacobian (eq. 1; linear rows on top, base frame, linear rows divided
    /// by the length scale L). For one configuration `q` of shape (n,) (the home configuration
    /// when omitted): a (6, n) array from the reference kinematics, bit-equal to `measure(q).
    /// jacobian`. For an (N, n) array: an (N, 6, n) array from the fast kernel's closed-form
    /// chain, the very J that `k(Q)` uses (`k_of_jacobian(jacobian(Q))` equals `k(Q)` bit for
    /// bit), equal to the reference to about 1e-15; GIL released, `threads` as for `k`.
    #[pyo3(signature = (q=None, threads=None))]
    fn jacobian<'py>(
        &self,
        py: Python<'py>,
        q: Option<&Bound<'py, PyAny>>,
        #[pyo3(from_py_with = counts::threads)] threads: Option<usize>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let workers = Workers::new(threads)?;
        let n = self.arm.dof();
        if let Some(q) = q {
            let q = configurations(q, n, "q", true)?;
            if !q.single {
                let j = batch_measures::jacobians(py, self.arm.kernel.chain(), &q.data, &workers);
                return batch_measures::blocks(py, j, (6, n), false);
            }
        }
        let theta = self.theta_or_home(q, "q")?;
        let j = Kinematics::new(&self.arm.robot, &theta).jacobian();
        Ok(jacobian_array(&j).into_pyarray(py).into_any())
    }

    /// The end-effector pose (the tool frame in the world) as a 4×4 homogeneous matrix
    /// (metres). For one configuration `q` of shape (n,) (home when omitted): a (4, 4) array,
    /// bit-equal to `measure(q).pose`. For an (N, n) array: an (N, 4, 4) array from the fast
    /// kernel's chain, equal to the reference to about 1e-15; GIL released.
    #[pyo3(signature = (q=None, threads=None))]
    fn fkine<'py>(
        &self,
        py: Python<'py>,
        q: Option<&Bound<'py, PyAny>>,
        #[pyo3(from_py_with = counts::threads)] threads: Option<usize>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let workers = Workers::new(threads)?;
        if let Some(q) = q {
            let q = configurations(q, self.arm.dof(), "q", true)?;
            if !q.single {
                let t = batch_measures::poses(py, self.arm.kernel.chain(), &q.data, &workers);
                return batch_measures::blocks(py, t, (4, 4), false);
            }
        }
        let theta = self.theta_or_home(q, "q")?;
        let kin = Kinematics::new(&self.arm.robot, &theta);
        Ok(homogeneous(&kin.end_effector).into_pyarray(py).into_any())
    }

    /// The fast kernel's measures of an (N, n) array of configurations (rad), as a dict of
    /// arrays: "k" (N,) K = min_f fσm (eq. 3), "worst" (N,) F as a 0-based joint index (int64),
    /// "isotropy" (N,) I = σ₆/σ₁ (eq. 7), "sigma_ave" (N,) σave (eq. 6), "sigma" (N, 6)
    /// σ₁ ≥ … ≥ σ₆ of J, "fsigma" (N, n) every fσm (eq. 2). One configuration of shape (n,)
    /// gives floats, an int and (6,) and (n,) arrays. Equal to `measure_batch` (the reference
    /// SVDs) to 1e-10 relative / 1e-12 absolute for fσm, K, σ₆ and I, to ≈ ε·tr(JJᵀ)/σ_i for
    /// σ₁…σ₅; `k` agrees with `k(Q)` to the same tolerance (another kernel routine). No
    /// gradients (see `measure_batch`). GIL released, `threads` as for `k`.
    #[pyo3(signature = (q, threads=None))]
    fn measures<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        #[pyo3(from_py_with = counts::threads)] threads: Option<usize>,
    ) -> PyResult<Bound<'py, PyDict>> {
        let workers = Workers::new(threads)?;
        let q = configurations(q, self.arm.dof(), "q", true)?;
        let source = batch_measures::Source::Chain(self.arm.kernel.chain());
        batch_measures::measures(py, source, &q.data, q.single, &workers)
    }

    /// K = min_f fσm (eq. 3) by the fast kernel for an (N, n) array of configurations (rad):
    /// an (N,) float64 array; a float for one configuration of shape (n,). The GIL is
    /// released and the rows are spread over `threads` workers (None: every core). Agrees with
    /// `measure(q).k` to about 1e-12 (the kernel falls back to the SVD where it must).
    #[pyo3(signature = (q, threads=None))]
    fn k<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        #[pyo3(from_py_with = counts::threads)] threads: Option<usize>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let workers = Workers::new(threads)?;
        let q = configurations(q, self.arm.dof(), "q", true)?;
        batch::k(py, &self.arm, &q, &workers)
    }

    /// Whether K > `gamma` (eq. 3's threshold test, one LDLᵀ and n solves, without K itself)
    /// for an (N, n) array: a bool (N,) array; a bool for one configuration. GIL released.
    #[pyo3(signature = (q, gamma, threads=None))]
    fn k_above<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        gamma: f64,
        #[pyo3(from_py_with = counts::threads)] threads: Option<usize>,
    ) -> PyResult<Bound<'py, PyAny>> {
        if !gamma.is_finite() {
            return Err(invalid(
                "gamma",
                format!("must be a finite number, got {gamma}"),
            ));
        }
        let workers = Workers::new(threads)?;
        let q = configurations(q, self.arm.dof(), "q", true)?;
        batch::k_above(py, &self.arm, &q, gamma, &workers)
    }

    /// The reference measures of every row of an (N, n) array, each exactly `measure(q[i])`:
    /// a dict of arrays "k", "worst_joint" (1-based), "isotropy", "sigma_ave", "bound" (N,),
    /// "sigma_fail", "grad_k", "grad_i" (N, n), "singular_values" (N, 6), "position" (N, 3),
    /// "rotation" (N, 3, 3) and, with `jacobian=True`, "jacobian" (N, 6, n). GIL released.
    #[pyo3(signature = (q, threads=None, jacobian=false))]
    fn measure_batch<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        #[pyo3(from_py_with = counts::threads)] threads: Option<usize>,
        jacobian: bool,
    ) -> PyResult<Bound<'py, PyDict>> {
        let workers = Workers::new(threads)?;
        let q = configurations(q, self.arm.dof(), "q", false)?;
        batch::measure_batch(py, &self.arm, &q, jacobian, &workers)
    }

    /// Self-motion (eq. 8) from `q`: the stepper moves along the self-motion manifold to raise
    /// ρK + I while the end-effector pose holds still, until it converges or `max_steps`.
    /// `locked` lists joints (0-based indices into q) that must not move. Returns a dict:
    /// "q" (final configuration), "k" and "isotropy" (their history, start first, one entry
    /// per accepted step), "steps", "converged", "finish" (the reason) and "max_pose_error"
    /// ((m, rad), the largest drift of the held pose). Ctrl-C stops it with KeyboardInterrupt.
    /// Angles past ±2π are reduced by whole turns, an angle outside its joint's limits is moved
    /// by a turn into them when one does, else refused (ValueError naming the joint) unless
    /// `allow_outside_limits=True`; ρ must lie in [0, 1e6].
    #[pyo3(signature = (q=None, rho=1.0, max_steps=100_000, locked=Vec::new(), allow_outside_limits=false))]
    #[pyo3(
        text_signature = "(self, /, q=None, rho=1.0, max_steps=100000, locked=(), allow_outside_limits=False)"
    )]
    #[expect(
        clippy::needless_pass_by_value,
        reason = "PyO3 hands the extracted `locked` over by value"
    )]
    fn selfmotion<'py>(
        &self,
        py: Python<'py>,
        q: Option<&Bound<'py, PyAny>>,
        rho: f64,
        #[pyo3(from_py_with = counts::max_steps)] max_steps: usize,
        #[pyo3(from_py_with = counts::locked)] locked: Vec<usize>,
        allow_outside_limits: bool,
    ) -> PyResult<Bound<'py, PyDict>> {
        let theta = self.theta_or_home(q, "q")?;
        let outside = if allow_outside_limits {
            ftarm::model::joint_angles::OutsideLimits::Allow
        } else {
            ftarm::model::joint_angles::OutsideLimits::Refuse
        };
        let theta = self
            .arm
            .robot
            .admit_theta(&theta, "q", outside)
            .map_err(to_py)?;
        selfmotion::run(py, &self.arm.robot, theta, rho, max_steps, &locked)
    }

    /// The self-motion manifold through `q` (`ftarm manifold`; home when omitted): every
    /// configuration with the same end-effector pose (`task="pose"`) or tool position
    /// (`"position"`), traced as curves of steps of at most `step` rad (joint-space arc length),
    /// at most `max_points` points per component; with `starts` > 0, IK from that many random
    /// starts (seeded by `seed`) looks for the other components (at most `max_components`).
    /// `locked` (0-based joint indices) never move. Returns {"nullity" (n_free − m: 1 for a
    /// curve), "note", "length_scale", "components": a list of dicts with the points as
    /// columns "s" (P,), "q" (P, n), "k", "isotropy", "objective" (ρK + I), "fsigma" (P, n),
    /// "worst" (0-based), and "closed", "sampled", "start", "ends", "length", "k_max",
    /// "k_min", "k_mean", "best" (the largest K on it, refined by the max-min ascent)}.
    /// `progress(done, total)` is called as it goes; Ctrl-C stops it (KeyboardInterrupt).
    #[pyo3(signature = (q=None, *, task="pose", rho=1.0, step=0.05, starts=0, max_points=20_000, max_components=8, locked=Vec::new(), seed=1, threads=None, progress=None))]
    #[pyo3(
        text_signature = "(self, /, q=None, *, task='pose', rho=1.0, step=0.05, starts=0, max_points=20000, max_components=8, locked=(), seed=1, threads=None, progress=None)"
    )]
    #[expect(
        clippy::too_many_arguments,
        reason = "the CLI's parameters as keywords"
    )]
    fn manifold<'py>(
        &self,
        py: Python<'py>,
        q: Option<&Bound<'py, PyAny>>,
        task: &str,
        rho: f64,
        step: f64,
        #[pyo3(from_py_with = counts::starts)] starts: usize,
        #[pyo3(from_py_with = counts::max_points)] max_points: usize,
        #[pyo3(from_py_with = counts::max_components)] max_components: usize,
        #[pyo3(from_py_with = counts::locked)] locked: Vec<usize>,
        #[pyo3(from_py_with = counts::seed)] seed: u64,
        #[pyo3(from_py_with = counts::threads)] threads: Option<usize>,
        progress: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyDict>> {
        let theta = self.theta_or_home(q, "q")?;
        let theta = self
            .arm
            .robot
            .admit_theta(
                &theta,
                "q",
                ftarm::model::joint_angles::OutsideLimits::Refuse,
            )
            .map_err(to_py)?;
        crate::manifold::trace(
            py,
            &self.arm.robot,
            &theta,
            task,
            rho,
            step,
            starts,
            max_points,
            max_components,
            locked,
            seed,
            threads,
            progress,
        )
    }

    fn __repr__(&self) -> String {
        format!(
            "Robot('{}', dof={}, convention='{}')",
            self.arm.robot.name(),
            self.arm.dof(),
            self.arm.robot.convention().name()
        )
    }
}

/// The names of the shipped presets.
pub fn preset_keys() -> Vec<&'static str> {
    PRESETS.iter().map(|p| p.key).collect()
}
