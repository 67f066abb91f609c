//! Cartesian task paths written as text: the tool's pose at each sample time.
//!
//! **CSV**: a header row `t,x,y,z` (seconds, metres) or `t,x,y,z,qw,qx,qy,qz` (the tool's
//! orientation as a unit quaternion, scalar first), then one row per sample. Blank lines and
//! lines starting with `#` are skipped; fields are trimmed.
//!
//! **JSON**: `{"t": [t0, …], "position": [[x, y, z], …], "quaternion": [[w, x, y, z], …]}`;
//! `quaternion` is optional.
//!
//! A pose task needs the orientation; without one, planar and position tasks take the tool
//! frame as the identity rotation (it is not used). Quaternions are normalised; one whose norm
//! is not within 10⁻³ of 1 is refused (a column mix-up, not a rounding).

use nalgebra::{Quaternion, UnitQuaternion, Vector3};
use serde::Deserialize;

use crate::error::{Error, Result, shown};
use crate::solvers::task_path::{MAX_PATH_SAMPLES, TaskPath};
use crate::spatial::frame::Frame;
use crate::task_space::TaskSpace;

/// A sample's pose from its position and optional quaternion `[w, x, y, z]`.
fn frame(p: [f64; 3], q: Option<[f64; 4]>, at: &dyn Fn() -> String) -> Result<Frame> {
    let rotation = match q {
        None => nalgebra::Matrix3::identity(),
        Some([w, x, y, z]) => {
            let q = Quaternion::new(w, x, y, z);
            let norm = q.norm();
            if (norm - 1.0).abs().is_nan() || (norm - 1.0).abs() > 1e-3 {
                return Err(Error::invalid(
                    at(),
                    format!("the quaternion's norm is {}, not 1", shown(norm)),
                ));
            }
            UnitQuaternion::from_quaternion(q)
                .to_rotation_matrix()
                .into_inner()
        }
    };
    Ok(Frame {
        rotation,
        translation: Vector3::from(p),
    })
}

fn finish(
    space: TaskSpace,
    t: Vec<f64>,
    frames: &[Frame],
    oriented: bool,
    source: &str,
) -> Result<TaskPath> {
    if space == TaskSpace::Pose && !oriented {
        return Err(Error::invalid(
            source,
            "a pose task needs the tool's orientation: add qw,qx,qy,qz columns (or \"quaternion\")",
        ));
    }
    TaskPath::new(space, t, frames).map_err(|e| e.within(source))
}

/// Reads a CSV task path (see the module docs). `source` names the file.
pub fn path_from_csv(text: &str, source: &str, space: TaskSpace) -> Result<TaskPath> {
    let mut rows = super::csv_lines(text);
    let Some((header_line, header)) = rows.next() else {
        return Err(Error::invalid(
            source,
            "is empty (expected a header row: t,x,y,z)",
        ));
    };
    let header: Vec<&str> = header.split(',').map(str::trim).collect();
    let oriented = match header.as_slice() {
        ["t", "x", "y", "z"] => false,
        ["t", "x", "y", "z", "qw", "qx", "qy", "qz"] => true,
        _ => {
            return Err(Error::invalid(
                format!("{source}: line {header_line}"),
                "the header must be t,x,y,z or t,x,y,z,qw,qx,qy,qz",
            ));
        }
    };
    let (mut t, mut frames) = (Vec::new(), Vec::new());
    for (line, row) in rows {
        if t.len() == MAX_PATH_SAMPLES {
            return Err(Error::invalid(
                source,
                format!("holds more than {MAX_PATH_SAMPLES} samples"),
            ));
        }
        let at = || format!("{source}: line {line}");
        let fields: Vec<&str> = row.split(',').map(str::trim).collect();
        if fields.len() != header.len() {
            return Err(Error::invalid(
                at(),
                format!(
                    "{} values, but the header has {} columns",
                    fields.len(),
                    header.len()
                ),
            ));
        }
        let v = fields
            .iter()
            .zip(&header)
            .map(|(f, h)| {
                f.parse::<f64>().map_err(|_| {
                    Error::invalid(at(), format!("column '{h}': '{f}' is not a number"))
                })
            })
            .collect::<Result<Vec<f64>>>()?;
        t.push(v[0]);
        let q = oriented.then(|| [v[4], v[5], v[6], v[7]]);
        frames.push(frame([v[1], v[2], v[3]], q, &at)?);
    }
    finish(space, t, &frames, oriented, source)
}

/// The JSON form (see the module docs).
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct PathJson {
    t: Vec<f64>,
    position: Vec<[f64; 3]>,
    #[serde(default)]
    quaternion: Option<Vec<[f64; 4]>>,
}

/// Reads a JSON task path (see the module docs). `source` names the file.
pub fn path_from_json(text: &str, source: &str, space: TaskSpace) -> Result<TaskPath> {
    let doc: PathJson = super::json_document(text, source)?;
    if doc.t.len() > MAX_PATH_SAMPLES {
        return Err(Error::invalid(
            format!("{source}: t"),
            format!("holds more than {MAX_PATH_SAMPLES} samples"),
        ));
    }
    if doc.position.len() != doc.t.len()
        || doc
            .quaternion
            .as_ref()
            .is_some_and(|q| q.len() != doc.t.len())
    {
        return Err(Error::invalid(
            source,
            "t, position and quaternion must hold one entry per sample",
        ));
    }
    let frames = doc
        .position
        .iter()
        .enumerate()
        .map(|(k, &p)| {
            let q = doc.quaternion.as_ref().map(|q| q[k]);
            frame(p, q, &|| format!("{source}: sample {}", k + 1))
        })
        .collect::<Result<Vec<_>>>()?;
    finish(space, doc.t, &frames, doc.quaternion.is_some(), source)
}
