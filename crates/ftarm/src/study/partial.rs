//! The partial file of one shard (`--partial FILE.json`): what identifies the study run (the
//! study, the ftarm version, the robot model itself, the design configuration and the full
//! configuration with its seed), the shard I/N and its unit range, the per-unit results that
//! make the merge exact (per-position samples, per-pose outcomes, per-chunk sums, …, f64
//! written in shortest round-trip form and read back bit for bit) and the shard's time.

use serde::{Deserialize, Serialize};

use super::shard::Shard;
use crate::error::{Error, Result};
use crate::model::robot::Robot;
use crate::model::spec::RobotSpec;

/// The `format` tag of a partial file.
pub const FORMAT: &str = "ftarm-partial/2";

/// Largest partial file read, bytes.
pub const MAX_PARTIAL_BYTES: usize = if usize::BITS > 32 {
    1 << 32 // 4 GiB
} else {
    usize::MAX
};

/// What identifies a study run: parts merge only when every field agrees exactly.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StudyId {
    /// The study: its [`super::Study::NAME`].
    pub study: String,
    /// The ftarm version that computed it.
    pub ftarm_version: String,
    /// The robot model (its JSON spec); absent for studies that build their own arms.
    pub robot: Option<RobotSpec>,
    /// The design configuration, rad; absent where the study has none.
    pub design: Option<Vec<f64>>,
    /// The study's full configuration, seed included.
    pub config: serde_json::Value,
}

impl StudyId {
    /// The run of `study` by this ftarm, on `robot` from `design`, with `config`.
    pub fn new(
        study: &str,
        robot: Option<&RobotSpec>,
        design: Option<&[f64]>,
        config: &impl Serialize,
    ) -> Result<Self> {
        Ok(Self {
            study: study.to_owned(),
            ftarm_version: env!("CARGO_PKG_VERSION").to_owned(),
            robot: robot.cloned(),
            design: design.map(<[f64]>::to_vec),
            config: serde_json::to_value(config)
                .map_err(|e| Error::invalid("config", format!("cannot encode: {e}")))?,
        })
    }

    /// The configuration decoded as `C`.
    pub fn config<C: serde::de::DeserializeOwned>(&self) -> Result<C> {
        Partial::decode(&self.config, "config")
    }

    /// The robot model of the run, validated again.
    pub fn robot(&self) -> Result<Robot> {
        let spec = self
            .robot
            .clone()
            .ok_or_else(|| Error::invalid("merge", "the parts record no robot"))?;
        Robot::new(spec).map_err(|e| e.within("the parts' robot"))
    }

    /// The design configuration of the run, rad.
    pub fn design(&self) -> Result<Vec<f64>> {
        self.design
            .clone()
            .ok_or_else(|| Error::invalid("merge", "the parts record no design configuration"))
    }

    /// The first difference from `other`, as "what: this vs other" naming the field
    /// (`robot.joints[2].a: 0.45 vs 0.5`), `None` when equal.
    pub fn difference(&self, other: &Self) -> Option<String> {
        if self.study != other.study {
            return Some(format!("study: {} vs {}", self.study, other.study));
        }
        if self.ftarm_version != other.ftarm_version {
            return Some(format!(
                "ftarm version: {} vs {}",
                self.ftarm_version, other.ftarm_version
            ));
        }
        if self.robot != other.robot {
            let json = |r: &Option<RobotSpec>| serde_json::to_value(r).unwrap_or_default();
            let (a, b) = (json(&self.robot), json(&other.robot));
            // The name first: two different arms differ everywhere.
            let d = value_difference("robot.name", &a["name"], &b["name"])
                .or_else(|| value_difference("robot", &a, &b))
                .unwrap_or_else(|| "the specs differ".into());
            return Some(format!("robot model: {d}"));
        }
        if self.design != other.design {
            let deg = |d: &Option<Vec<f64>>| {
                d.as_ref().map_or("none".into(), |t| {
                    let v: Vec<String> =
                        t.iter().map(|x| format!("{:.6}", x.to_degrees())).collect();
                    format!("[{}]°", v.join(", "))
                })
            };
            return Some(format!(
                "design configuration: {} vs {}",
                deg(&self.design),
                deg(&other.design)
            ));
        }
        value_difference("config", &self.config, &other.config)
    }
}

/// The first path at which two JSON values differ, as "path: a vs b".
fn value_difference(path: &str, a: &serde_json::Value, b: &serde_json::Value) -> Option<String> {
    use serde_json::Value;
    match (a, b) {
        (Value::Object(x), Value::Object(y)) => {
            for (k, v) in x {
                let p = format!("{path}.{k}");
                match y.get(k) {
                    Some(w) => {
                        if let Some(d) = value_difference(&p, v, w) {
                            return Some(d);
                        }
                    }
                    None => return Some(format!("{p}: {v} vs absent")),
                }
            }
            y.keys()
                .find(|k| !x.contains_key(*k))
                .map(|k| format!("{path}.{k}: absent vs {}", y[k]))
        }
        (Value::Array(x), Value::Array(y)) if x.len() == y.len() => x
            .iter()
            .zip(y)
            .enumerate()
            .find_map(|(i, (v, w))| value_difference(&format!("{path}[{i}]"), v, w)),
        _ if a == b => None,
        _ => Some(format!("{path}: {a} vs {b}")),
    }
}

/// One shard's results.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Partial {
    /// [`FORMAT`].
    pub format: String,
    /// The study run.
    pub id: StudyId,
    /// Which shard.
    pub shard: Shard,
    /// Units of the whole study.
    pub units: usize,
    /// The first unit of this shard ([`Shard::range`]).
    pub first: usize,
    /// Wall time of the shard's work, s.
    pub seconds: f64,
    /// Worker threads it ran on.
    pub threads: usize,
    /// For a study in several parts (the design search's two steps), the seconds of each.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub part_seconds: Vec<f64>,
    /// SHA-256 (hex) of `data` as compact JSON: a merge refuses a file whose units were
    /// edited or damaged after the shard wrote them.
    pub units_sha256: String,
    /// Per-unit results of units `first ..`, in order.
    pub data: Vec<serde_json::Value>,
}

/// SHA-256 of `data` written as compact JSON (serde_json writes a value it read back the way
/// it was written: shortest round-trip floats, sorted keys), in lower-case hex.
fn units_hash(data: &[serde_json::Value]) -> String {
    use sha2::Digest;
    let mut h = sha2::Sha256::new();
    // Values only: encoding cannot fail.
    h.update(serde_json::to_vec(data).unwrap_or_default());
    h.finalize()
        .iter()
        .fold(String::with_capacity(64), |mut s, b| {
            use std::fmt::Write as _;
            let _ = write!(s, "{b:02x}");
            s
        })
}

impl Partial {
    /// The partial of `shard` of a study of `units` units, with the results `data` of its
    /// units.
    pub fn new<T: Serialize>(
        id: StudyId,
        shard: Shard,
        units: usize,
        data: &[T],
        seconds: f64,
        threads: usize,
    ) -> Result<Self> {
        let range = shard.range(units);
        if data.len() != range.len() {
            return Err(Error::field(
                "partial",
                format!(
                    "shard {shard} has {} units but {} results",
                    range.len(),
                    data.len()
                ),
            ));
        }
        let data = data
            .iter()
            .map(serde_json::to_value)
            .collect::<std::result::Result<Vec<_>, _>>()
            .map_err(|e| Error::field("partial", format!("cannot encode a result: {e}")))?;
        Ok(Self {
            format: FORMAT.to_owned(),
            id,
            shard,
            units,
            first: range.start,
            seconds,
            threads,
            part_seconds: Vec::new(),
            units_sha256: units_hash(&data),
            data,
        })
    }

    /// The file's text: one JSON document.
    pub fn to_json(&self) -> String {
        // Values, strings and numbers only: encoding cannot fail.
        serde_json::to_string(self).unwrap_or_default() + "\n"
    }

    /// Parses and checks a partial file's text; `source` names it in errors.
    pub fn from_json(text: &str, source: &str) -> Result<Self> {
        let p: Self = serde_json::from_str(text).map_err(|e| {
            let why = if e.is_eof() {
                format!("truncated: {e}")
            } else {
                format!("corrupt, not a partial file: {e}")
            };
            Error::invalid(source, why)
        })?;
        if p.format != FORMAT {
            return Err(Error::invalid(
                source,
                format!("format '{}', expected '{FORMAT}'", p.format),
            ));
        }
        let shard = Shard::new(p.shard.index, p.shard.count)
            .map_err(|e| Error::invalid(source, format!("corrupt shard: {e}")))?;
        let range = shard.range(p.units);
        if p.first != range.start || p.data.len() != range.len() {
            return Err(Error::invalid(
                source,
                format!(
                    "corrupt: shard {shard} of {} units covers {}..{}, the file has {} results from {}",
                    p.units,
                    range.start,
                    range.end,
                    p.data.len(),
                    p.first
                ),
            ));
        }
        if !(p.seconds.is_finite() && p.seconds >= 0.0) {
            return Err(Error::invalid(source, "corrupt: seconds"));
        }
        if units_hash(&p.data) != p.units_sha256 {
            return Err(Error::invalid(
                source,
                "corrupt: its units do not match their units_sha256 (edited or damaged after \
                 the shard wrote them; rerun that shard)",
            ));
        }
        Ok(p)
    }

    /// Reads and checks the partial file at `path`.
    pub fn read(path: &str) -> Result<Self> {
        let text = crate::file::read_limited(path, "partial", MAX_PARTIAL_BYTES)?;
        Self::from_json(&text, path)
    }

    /// The results of this shard's units as `T`; a result that does not decode is corrupt.
    pub fn decode<T: serde::de::DeserializeOwned>(
        value: &serde_json::Value,
        source: &str,
    ) -> Result<T> {
        T::deserialize(value).map_err(|e| Error::invalid(source, format!("corrupt result: {e}")))
    }
}
