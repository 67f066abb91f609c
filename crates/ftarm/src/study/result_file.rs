//! Result files (`--result FILE.json`, and the studies' `--csv` files): a workspace study's
//! result (the Monte Carlo positions of §IV.A / Table IV, a slice of Figs. 5, 6 and 8, or a
//! 3-D grid of [`crate::analysis::volume`]) with what identifies its run ([`StudyId`]: the study, the
//! ftarm version, the robot spec with its length scale, the design configuration and the
//! configuration with its seed), so that the app can load it, refuse it for another robot
//! ([`ResultFile::check_robot`]) and draw it ([`ResultFile::cloud`]).
//!
//! The JSON is `{"format": "ftarm-result", "version": 1, "id": …, "body": {"<study>": …}}`.
//! A CSV starts with `# key: value` comment lines (`# ftarm-result <study> v1`, `# robot:`,
//! `# length scale L = … m`, `# ftarm version:`, `# spec:`, `# design:`, `# config:`), then
//! the study's columns; reading it back rebuilds the result from the run's grid (positions
//! exactly, counts from the percentages).

use serde::{Deserialize, Serialize};

use super::Study;
use super::partial::StudyId;
use super::slice::SliceStudy;
use super::volume::VolumeStudy;
use super::workspace::WorkspaceStudy;
use crate::analysis::slice::{SliceConfig, SliceResult, empty_slice};
use crate::analysis::volume::{VolumeConfig, VolumeResult, empty_volume};
use crate::analysis::workspace::{
    PositionSample, WorkspaceConfig, WorkspaceResult, sample_position, workspace_result,
};
use crate::analysis::workspace_cloud::WorkspaceCloud;
use crate::error::{Error, Result, Words};
use crate::model::robot::Robot;
use crate::model::spec::RobotSpec;

/// The `format` tag of a result file.
pub const FORMAT: &str = "ftarm-result";

/// Most positions of a workspace CSV read back (each row's position is looked up among the
/// run's samples, in order).
const MAX_CSV_POSITIONS: usize = 1 << 27;

/// The version of the format this ftarm writes and reads.
pub const VERSION: u32 = 1;

/// Largest result file read, bytes.
pub const MAX_RESULT_BYTES: usize = 1 << 30;

/// The result of a study.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum ResultBody {
    /// `ftarm workspace`: the Monte Carlo positions and the Table IV summary.
    Workspace(WorkspaceResult),
    /// `ftarm slice`: a plane grid.
    Slice(SliceResult),
    /// `ftarm volume`: a 3-D grid.
    Volume(VolumeResult),
}

impl ResultBody {
    /// The study's name (the CLI command).
    pub fn study(&self) -> &'static str {
        match self {
            Self::Workspace(_) => WorkspaceStudy::NAME,
            Self::Slice(_) => SliceStudy::NAME,
            Self::Volume(_) => VolumeStudy::NAME,
        }
    }

    /// The study's CSV columns and rows, without the `#` header.
    pub fn csv(&self) -> String {
        match self {
            Self::Workspace(r) => r.to_csv(),
            Self::Slice(r) => r.to_csv(),
            Self::Volume(r) => r.to_csv(),
        }
    }
}

/// A study's result and what identifies its run.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ResultFile {
    /// [`FORMAT`].
    pub format: String,
    /// [`VERSION`].
    pub version: u32,
    /// The study run: its robot spec, design and configuration.
    pub id: StudyId,
    /// The result.
    pub body: ResultBody,
}

impl ResultFile {
    /// The result `body` of a run on `robot` from `design` (rad) with `config`.
    pub fn new(
        robot: &Robot,
        design: &[f64],
        config: &impl Serialize,
        body: ResultBody,
    ) -> Result<Self> {
        Ok(Self {
            format: FORMAT.to_owned(),
            version: VERSION,
            id: StudyId::new(body.study(), Some(robot.spec()), Some(design), config)?,
            body,
        })
    }

    /// The file's JSON (compact, one line).
    pub fn to_json(&self) -> String {
        // Plain data with finite numbers: encoding cannot fail.
        serde_json::to_string(self).unwrap_or_default() + "\n"
    }

    /// The `# key: value` lines that open the study's CSV.
    pub fn csv_header(&self) -> String {
        let spec = self.id.robot.as_ref();
        let mut s = format!("# {FORMAT} {} v{VERSION}\n", self.id.study);
        if let Some(spec) = spec {
            s += &format!("# robot: {}\n", one_line(&spec.name));
            s += &format!(
                "# length scale L = {} m\n",
                spec.length_scale.unwrap_or(1.0)
            );
        }
        s += &format!("# ftarm version: {}\n", self.id.ftarm_version);
        if let Some(spec) = spec {
            s += &format!("# spec: {}\n", compact(spec));
        }
        if let Some(design) = &self.id.design {
            s += &format!("# design: {}\n", compact(design));
        }
        s += &format!("# config: {}\n", compact(&self.id.config));
        s
    }

    /// The study's CSV: [`Self::csv_header`], then its columns and rows.
    pub fn to_csv(&self) -> String {
        self.csv_header() + &self.body.csv()
    }

    /// Parses a result file's text, its JSON or the study's CSV; `file_name` names it in
    /// every error (a truncated, corrupt or unknown file is refused, never a panic).
    pub fn parse(file_name: &str, text: &str) -> Result<Self> {
        let start = text.trim_start();
        let file = if start.starts_with('{') {
            Self::parse_json(file_name, start)?
        } else if start.starts_with(&format!("# {FORMAT} ")) {
            csv::parse(file_name, start)?
        } else {
            return Err(Error::field_words(
                Words::text(file_name),
                Words::text("not an ftarm result: neither its JSON (")
                    .then_field("result")
                    .then(format!(
                        ") nor a CSV opening with '# {FORMAT} <study> v{VERSION}' ("
                    ))
                    .then_field("csv")
                    .then(")"),
            ));
        };
        file.validate().map_err(|e| e.within(file_name))?;
        Ok(file)
    }

    /// Reads and parses the result file at `path`.
    pub fn read(path: &str) -> Result<Self> {
        let text = crate::file::read_limited(path, "result", MAX_RESULT_BYTES)?;
        Self::parse(path, &text)
    }

    fn parse_json(file_name: &str, text: &str) -> Result<Self> {
        let f: Self = serde_json::from_str(text).map_err(|e| {
            let why = if e.is_eof() {
                format!("truncated: {e}")
            } else {
                format!("corrupt, not an ftarm result: {e}")
            };
            Error::invalid(file_name, why)
        })?;
        if f.format != FORMAT || f.version != VERSION {
            return Err(Error::invalid(
                file_name,
                format!(
                    "format '{}' version {}, this ftarm reads '{FORMAT}' version {VERSION}",
                    f.format, f.version
                ),
            ));
        }
        Ok(f)
    }

    /// Checks what the app relies on: the body is of the study named, the robot spec is
    /// valid, the counts and grid indices are in range.
    fn validate(&self) -> Result<()> {
        if self.body.study() != self.id.study {
            return Err(Error::invalid(
                "body",
                format!(
                    "a {} result, but the study is '{}'",
                    self.body.study(),
                    self.id.study
                ),
            ));
        }
        let spec = self
            .id
            .robot
            .clone()
            .ok_or_else(|| Error::invalid("id.robot", "missing"))?;
        Robot::new(spec).map_err(|e| e.within("id.robot"))?;
        let counts = |what: &str, m: usize, e: usize, r: usize, g: usize, l: usize| {
            if e > m || r > e || g > e || l > e {
                return Err(Error::invalid(
                    what,
                    format!("corrupt counts ({e} evaluated of {m}, {r}/{g}/{l})"),
                ));
            }
            Ok(())
        };
        match &self.body {
            ResultBody::Workspace(_) => Ok(()),
            ResultBody::Slice(r) => {
                let n = r.resolution;
                if n == 0 || n > 256 || r.cells.len() != n * n {
                    return Err(Error::invalid(
                        "body.slice",
                        format!("{} cells for resolution {n}", r.cells.len()),
                    ));
                }
                r.cells.iter().try_for_each(|c| {
                    let m = r.orientations;
                    counts(
                        "body.slice.cells",
                        m,
                        c.evaluated,
                        c.reachable,
                        c.ft_global,
                        c.ft_local,
                    )
                })
            }
            ResultBody::Volume(r) => {
                let n = r.resolution;
                if n == 0 || n > 64 {
                    return Err(Error::invalid("body.volume", format!("resolution {n}")));
                }
                let mut last = None;
                r.cells.iter().try_for_each(|c| {
                    if c.index.iter().any(|&i| i >= n) || last >= Some(c.flat_index(n)) {
                        return Err(Error::invalid(
                            "body.volume.cells",
                            format!("cell index {:?} out of range or order", c.index),
                        ));
                    }
                    last = Some(c.flat_index(n));
                    let m = r.orientations;
                    counts(
                        "body.volume.cells",
                        m,
                        c.evaluated,
                        c.reachable,
                        c.ft_global,
                        c.ft_local,
                    )
                })
            }
        }
    }

    /// The robot spec of the run.
    pub fn spec(&self) -> Option<&RobotSpec> {
        self.id.robot.as_ref()
    }

    /// Refuses a result computed for another robot than `robot`: another name ("this result
    /// is for 'A', the current robot is 'B'"), another length scale (both values named) or
    /// the first differing DH field, base or tool.
    pub fn check_robot(&self, robot: &Robot) -> Result<()> {
        let refuse = |why: String| Err(Error::invalid("result", why));
        let Some(spec) = self.spec() else {
            return refuse("the result records no robot".into());
        };
        let current = robot.spec();
        if spec.name != current.name {
            return refuse(format!(
                "this result is for '{}', the current robot is '{}'",
                spec.name, current.name
            ));
        }
        let l = spec.length_scale.unwrap_or(1.0);
        if l != robot.length_scale() {
            return refuse(format!(
                "this result is for length scale {l} m, the current robot's is {} m",
                robot.length_scale()
            ));
        }
        if let Some(d) = spec_difference(spec, current) {
            return refuse(format!("this result is for another '{}': {d}", spec.name));
        }
        Ok(())
    }

    /// The result's points in 3-D with their orientation shares, for the volume view.
    pub fn cloud(&self) -> WorkspaceCloud {
        let centre = self
            .spec()
            .and_then(|s| s.base.as_ref())
            .map_or([0.0; 3], |b| b.position);
        match &self.body {
            ResultBody::Workspace(r) => {
                let mode = |k: &str| self.id.config.get(k).and_then(serde_json::Value::as_bool);
                WorkspaceCloud::from_samples(
                    r,
                    centre,
                    mode("global").unwrap_or(true),
                    mode("local").unwrap_or(true),
                )
            }
            ResultBody::Slice(r) => WorkspaceCloud::from_slice(r, centre),
            ResultBody::Volume(r) => WorkspaceCloud::from_volume(r),
        }
    }
}

/// The first difference between two robot specs in what the results depend on (convention,
/// DH rows, base, tool), as "field: file value vs current value".
fn spec_difference(file: &RobotSpec, current: &RobotSpec) -> Option<String> {
    if file.convention != current.convention {
        return Some(format!(
            "DH convention {:?} vs the current {:?}",
            file.convention, current.convention
        ));
    }
    if file.joints.len() != current.joints.len() {
        return Some(format!(
            "{} joints vs the current {}",
            file.joints.len(),
            current.joints.len()
        ));
    }
    for (i, (a, b)) in file.joints.iter().zip(&current.joints).enumerate() {
        let fields = [
            ("alpha_deg", a.alpha_deg, b.alpha_deg),
            ("a", a.a, b.a),
            ("d", a.d, b.d),
            ("theta_offset_deg", a.theta_offset_deg, b.theta_offset_deg),
        ];
        for (name, x, y) in fields {
            if x != y {
                return Some(format!("joint {} {name} {x} vs the current {y}", i + 1));
            }
        }
        if a.limits_deg != b.limits_deg {
            return Some(format!(
                "joint {} limits_deg {:?} vs the current {:?}",
                i + 1,
                a.limits_deg,
                b.limits_deg
            ));
        }
    }
    if file.base != current.base {
        return Some(format!(
            "base {:?} vs the current {:?}",
            file.base, current.base
        ));
    }
    if file.tool != current.tool {
        return Some(format!(
            "tool {:?} vs the current {:?}",
            file.tool, current.tool
        ));
    }
    None
}

/// `s` on one line (a name in a `#` header line).
fn one_line(s: &str) -> String {
    s.replace(['\n', '\r'], " ")
}

/// Compact JSON of a header value (plain data: encoding cannot fail).
fn compact(v: &impl Serialize) -> String {
    serde_json::to_string(v).unwrap_or_default()
}

/// Reading a study's CSV back.
mod csv {
    use super::*;

    /// The `#` header of a result CSV.
    struct Header {
        study: String,
        name: String,
        length_scale: f64,
        version: String,
        spec: RobotSpec,
        design: Vec<f64>,
        config: serde_json::Value,
    }

    /// The header lines (1-based line numbers) and the data lines after them.
    fn header(file: &str, lines: &[&str]) -> Result<(Header, usize)> {
        let bad = |line: usize, why: String| Error::invalid(file, format!("line {line}: {why}"));
        let first = lines[0].trim_end();
        let study = first
            .strip_prefix(&format!("# {FORMAT} "))
            .and_then(|r| r.strip_suffix(&format!(" v{VERSION}")))
            .ok_or_else(|| {
                bad(
                    1,
                    format!("'{first}' is not '# {FORMAT} <study> v{VERSION}'"),
                )
            })?
            .to_owned();
        let mut kv: Vec<(usize, &str, &str)> = Vec::new();
        let mut at = 1;
        while at < lines.len() && lines[at].starts_with('#') {
            let l = lines[at].trim_end();
            if let Some(v) = l
                .strip_prefix("# length scale L = ")
                .and_then(|v| v.strip_suffix(" m"))
            {
                kv.push((at + 1, "length scale", v));
            } else if let Some((k, v)) = l[1..].trim_start().split_once(": ") {
                kv.push((at + 1, k, v));
            } else {
                return Err(bad(at + 1, format!("'{l}' is not '# key: value'")));
            }
            at += 1;
        }
        let get = |key: &str| {
            kv.iter()
                .find(|e| e.1 == key)
                .map(|e| (e.0, e.2))
                .ok_or_else(|| {
                    Error::invalid(
                        file,
                        format!("the header has no '# {key}' line (truncated?)"),
                    )
                })
        };
        let json = |key: &str| -> Result<serde_json::Value> {
            let (line, v) = get(key)?;
            serde_json::from_str(v).map_err(|e| bad(line, format!("corrupt {key}: {e}")))
        };
        let (sl, spec_text) = get("spec")?;
        let spec = RobotSpec::from_json(spec_text, "spec").map_err(|e| bad(sl, e.to_string()))?;
        let (ll, l) = get("length scale")?;
        let length_scale: f64 = l
            .parse()
            .map_err(|_| bad(ll, format!("length scale '{l}'")))?;
        let design: Vec<f64> = serde_json::from_value(json("design")?)
            .map_err(|e| Error::invalid(file, format!("corrupt design: {e}")))?;
        let h = Header {
            study,
            name: get("robot")?.1.to_owned(),
            length_scale,
            version: get("ftarm version")?.1.to_owned(),
            spec,
            design,
            config: json("config")?,
        };
        Ok((h, at))
    }

    /// Parses the CSV `text` of a result.
    pub(super) fn parse(file: &str, text: &str) -> Result<ResultFile> {
        let lines: Vec<&str> = text.lines().collect();
        let (h, at) = header(file, &lines)?;
        if h.name != one_line(&h.spec.name) || h.length_scale != h.spec.length_scale.unwrap_or(1.0)
        {
            return Err(Error::invalid(
                file,
                "corrupt header: the robot name or length scale disagrees with the spec",
            ));
        }
        let robot = Robot::new(h.spec.clone()).map_err(|e| e.within(file))?;
        robot
            .check_theta(&h.design, "design")
            .map_err(|e| e.within(file))?;
        let rows = Rows {
            file,
            first: at + 1,
            lines: &lines[at..],
        };
        let config = |what: &str| Error::invalid(file, format!("corrupt config of a {what}"));
        let study = h.study.as_str();
        let body = if study == WorkspaceStudy::NAME {
            let c: WorkspaceConfig =
                serde_json::from_value(h.config.clone()).map_err(|_| config(study))?;
            c.check().map_err(|e| e.within(file))?;
            if c.positions > MAX_CSV_POSITIONS {
                return Err(Error::invalid(
                    file,
                    format!("corrupt config: {} positions", c.positions),
                ));
            }
            ResultBody::Workspace(workspace(&rows, &robot, &c)?)
        } else if study == SliceStudy::NAME {
            let c: SliceConfig =
                serde_json::from_value(h.config.clone()).map_err(|_| config(study))?;
            let empty = empty_slice(&robot, &h.design, &c)
                .map_err(|e| Error::invalid(file, e.to_string()))?;
            ResultBody::Slice(slice(&rows, empty)?)
        } else if study == VolumeStudy::NAME {
            let c: VolumeConfig =
                serde_json::from_value(h.config.clone()).map_err(|_| config(study))?;
            let empty = empty_volume(&robot, &h.design, &c)
                .map_err(|e| Error::invalid(file, e.to_string()))?;
            ResultBody::Volume(volume(&rows, empty)?)
        } else {
            let known = [WorkspaceStudy::NAME, SliceStudy::NAME, VolumeStudy::NAME];
            return Err(Error::invalid(
                file,
                format!(
                    "line 1: unknown study '{study}' ({}, {} or {})",
                    known[0], known[1], known[2]
                ),
            ));
        };
        Ok(ResultFile {
            format: FORMAT.to_owned(),
            version: VERSION,
            id: StudyId {
                study: h.study,
                ftarm_version: h.version,
                robot: Some(h.spec),
                design: Some(h.design),
                config: h.config,
            },
            body,
        })
    }

    /// The data lines of a CSV: the column line, then the rows.
    struct Rows<'a> {
        file: &'a str,
        /// Line number of `lines[0]`.
        first: usize,
        lines: &'a [&'a str],
    }

    impl Rows<'_> {
        fn bad(&self, i: usize, why: impl std::fmt::Display) -> Error {
            Error::invalid(self.file, format!("line {}: {why}", self.first + i))
        }

        /// The rows' fields after checking the column line against `columns`.
        fn fields(&self, columns: &str) -> Result<Vec<Vec<&str>>> {
            let Some(head) = self.lines.first() else {
                return Err(Error::invalid(self.file, "truncated: no column line"));
            };
            if head.trim_end() != columns.trim_end() {
                return Err(self.bad(
                    0,
                    format!("columns '{head}', expected '{}'", columns.trim_end()),
                ));
            }
            let n = columns.split(',').count();
            self.lines[1..]
                .iter()
                .enumerate()
                .filter(|(_, l)| !l.trim().is_empty())
                .map(|(i, l)| {
                    let f: Vec<&str> = l.trim_end().split(',').collect();
                    if f.len() == n {
                        Ok(f)
                    } else {
                        Err(self.bad(
                            i + 1,
                            format!("{} fields, expected {n} (truncated or broken row)", f.len()),
                        ))
                    }
                })
                .collect()
        }

        fn num<T: std::str::FromStr>(&self, row: usize, field: &str, what: &str) -> Result<T> {
            field
                .parse()
                .map_err(|_| self.bad(row + 1, format!("{what} '{field}' is not a number")))
        }

        /// The count behind a percentage of `evaluated` orientations; empty is 0 where the
        /// mode is off or nothing is evaluated.
        fn count(
            &self,
            row: usize,
            field: &str,
            evaluated: usize,
            on: bool,
            what: &str,
        ) -> Result<usize> {
            if field.is_empty() {
                if on && evaluated > 0 {
                    return Err(self.bad(row + 1, format!("{what} is missing")));
                }
                return Ok(0);
            }
            if evaluated == 0 {
                return Err(self.bad(row + 1, format!("{what} given for a cell not evaluated")));
            }
            let pct: f64 = self.num(row, field, what)?;
            let count = (pct * evaluated as f64 / 100.0).round();
            let back = 100.0 * count / evaluated as f64;
            if !on || !(0.0..=evaluated as f64).contains(&count) || (back - pct).abs() > 6e-4 {
                return Err(self.bad(
                    row + 1,
                    format!("{what} {field} % is not a share of {evaluated} orientations"),
                ));
            }
            Ok(count as usize)
        }

        fn position(&self, row: usize, f: &[&str], want: [f64; 3]) -> Result<()> {
            for (a, w) in f.iter().zip(want) {
                let v: f64 = self.num(row, a, "position")?;
                if (v - w).abs() > 1e-4 {
                    return Err(self.bad(row + 1, format!("position {v} is not this run's {w:.5}")));
                }
            }
            Ok(())
        }
    }

    fn workspace(rows: &Rows<'_>, robot: &Robot, c: &WorkspaceConfig) -> Result<WorkspaceResult> {
        let cols = "x,y,z,reach3,k3_global,k3_local,orient_reach_pct,orient_ft_global_pct,orient_ft_local_pct";
        let radius = c
            .radius
            .unwrap_or_else(|| crate::solvers::sampling::reach_bound(robot));
        let m = c.orientations;
        let mut next = 0;
        let mut samples = Vec::new();
        for (r, f) in rows.fields(cols)?.iter().enumerate() {
            // Rows are the samples present, in order (a merge with missing shards skips some).
            let xyz: Vec<f64> = f[..3]
                .iter()
                .map(|x| rows.num(r, x, "position"))
                .collect::<Result<_>>()?;
            let i = (next..c.positions)
                .find(|&i| {
                    let p = sample_position(robot, c.seed, radius, i);
                    p.iter().zip(&xyz).all(|(a, b)| (a - b).abs() <= 1e-4)
                })
                .ok_or_else(|| rows.bad(r + 1, "the position is not a sample of this run"))?;
            next = i + 1;
            let reach3 = match f[3] {
                "0" => false,
                "1" => true,
                other => return Err(rows.bad(r + 1, format!("reach3 '{other}' is not 0 or 1"))),
            };
            let frac = |k: usize, on: bool, what: &str| -> Result<f64> {
                Ok(rows.count(r, f[k], m, on, what)? as f64 / m as f64)
            };
            samples.push(PositionSample {
                position: sample_position(robot, c.seed, radius, i),
                reach3,
                k3_global: rows.num(r, f[4], "k3_global")?,
                k3_local: rows.num(r, f[5], "k3_local")?,
                orient_reach: frac(6, true, "orient_reach_pct")?,
                orient_ft_global: frac(7, true, "orient_ft_global_pct")?,
                orient_ft_local: frac(8, true, "orient_ft_local_pct")?,
            });
        }
        Ok(workspace_result(robot, c, samples))
    }

    fn slice(rows: &Rows<'_>, mut res: SliceResult) -> Result<SliceResult> {
        let (a, b, _) = res.plane.axes();
        let name = crate::analysis::slice::Plane::axis_name;
        let cols = format!(
            "u_{},v_{},x,y,z,inside,orientations,reach_pct,ft_global_pct,ft_local_pct",
            name(a),
            name(b)
        );
        let fields = rows.fields(&cols)?;
        if fields.len() != res.cells.len() {
            return Err(Error::invalid(
                rows.file,
                format!(
                    "truncated: {} of the slice's {} cells",
                    fields.len(),
                    res.cells.len()
                ),
            ));
        }
        let (g, l) = (res.global, res.local);
        for (r, (f, c)) in fields.iter().zip(res.cells.iter_mut()).enumerate() {
            rows.position(r, &f[2..5], c.position)?;
            if f[5] != if c.inside { "1" } else { "0" } {
                return Err(rows.bad(r + 1, format!("inside '{}' disagrees with the grid", f[5])));
            }
            let e: usize = rows.num(r, f[6], "orientations")?;
            if e > res.orientations || (e > 0 && !c.inside) {
                return Err(rows.bad(r + 1, format!("{e} orientations evaluated")));
            }
            c.evaluated = e;
            c.reachable = rows.count(r, f[7], e, true, "reach_pct")?;
            c.ft_global = rows.count(r, f[8], e, g, "ft_global_pct")?;
            c.ft_local = rows.count(r, f[9], e, l, "ft_local_pct")?;
        }
        Ok(res)
    }

    fn volume(rows: &Rows<'_>, mut res: VolumeResult) -> Result<VolumeResult> {
        let cols = "i,j,k,x,y,z,orientations,reach_pct,ft_global_pct,ft_local_pct";
        let fields = rows.fields(cols)?;
        if fields.len() != res.cells.len() {
            return Err(Error::invalid(
                rows.file,
                format!(
                    "truncated: {} of the volume's {} cells",
                    fields.len(),
                    res.cells.len()
                ),
            ));
        }
        let (g, l, m) = (res.global, res.local, res.orientations);
        for (r, (f, c)) in fields.iter().zip(res.cells.iter_mut()).enumerate() {
            let index: Vec<usize> = f[..3]
                .iter()
                .map(|x| rows.num(r, x, "index"))
                .collect::<Result<_>>()?;
            if index != c.index {
                return Err(rows.bad(r + 1, format!("cell {index:?}, expected {:?}", c.index)));
            }
            rows.position(r, &f[3..6], c.position)?;
            let e: usize = rows.num(r, f[6], "orientations")?;
            if e > m {
                return Err(rows.bad(r + 1, format!("{e} orientations evaluated of {m}")));
            }
            c.evaluated = e;
            c.reachable = rows.count(r, f[7], e, true, "reach_pct")?;
            c.ft_global = rows.count(r, f[8], e, g, "ft_global_pct")?;
            c.ft_local = rows.count(r, f[9], e, l, "ft_local_pct")?;
        }
        Ok(res)
    }
}
