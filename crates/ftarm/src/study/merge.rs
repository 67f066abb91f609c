//! Merging the partial files of a sharded study ([`super::partial`]): the parts must be of one
//! study run (same study, ftarm version, robot model, design and configuration, seed
//! included) and of one shard count; each shard at most once; every shard present unless a
//! partial merge is asked for. The units come back in unit order, so the study's own
//! reduction (the same code as the single run's) gives exactly the single run's result.

use serde::de::DeserializeOwned;

use super::partial::{Partial, StudyId};
use super::unit_check::UnitCheck;
use crate::error::{Error, Result, Words};
use crate::model::robot::Robot;

/// The parts of one study run, put back in unit order.
#[derive(Debug, Clone, PartialEq)]
pub struct Merged {
    /// The study run.
    pub id: StudyId,
    /// Shard count N.
    pub count: usize,
    /// Shards present, ascending.
    pub present: Vec<usize>,
    /// Shards missing, ascending (empty for a complete merge).
    pub missing: Vec<usize>,
    /// Per unit, its result; `None` where its shard is missing.
    pub units: Vec<Option<serde_json::Value>>,
    /// Per shard present: (index, seconds, threads).
    pub timings: Vec<(usize, f64, usize)>,
    /// Per shard present: (its first unit, its file), ascending: which file a unit came from.
    pub sources: Vec<(usize, String)>,
    /// The sums over the shards of their seconds per part of the study (see
    /// [`Partial::part_seconds`]).
    pub part_seconds: Vec<f64>,
}

/// `xs` as "0, 3, 5" (at most 20, then "… (k more)").
pub fn list(xs: &[usize]) -> String {
    let mut s: Vec<String> = xs.iter().take(20).map(ToString::to_string).collect();
    if xs.len() > 20 {
        s.push(format!("… ({} more)", xs.len() - 20));
    }
    s.join(", ")
}

/// Merges `parts` (each with the name of its file). Refuses parts of different study runs,
/// shard counts or unit counts, a shard given twice and, unless `allow_partial`, missing
/// shards (named).
pub fn merge(parts: Vec<(String, Partial)>, allow_partial: bool) -> Result<Merged> {
    let Some((name0, first)) = parts.first() else {
        return Err(Error::invalid("merge", "no partial files given"));
    };
    let (name0, id, count, total) = (
        name0.clone(),
        first.id.clone(),
        first.shard.count,
        first.units,
    );
    let mut owner: Vec<Option<String>> = vec![None; count];
    let mut units: Vec<Option<serde_json::Value>> = vec![None; total];
    let mut timings = Vec::new();
    let mut sources = Vec::new();
    let mut part_seconds: Vec<f64> = Vec::new();
    for (name, p) in parts {
        if let Some(d) = p.id.difference(&id) {
            return Err(Error::invalid(
                &name,
                format!("not the same study run as {name0}: {d}"),
            ));
        }
        if p.shard.count != count || p.units != total {
            return Err(Error::invalid(
                &name,
                format!(
                    "shard {} of {} units, but {name0} is of {count} shards and {total} units",
                    p.shard, p.units
                ),
            ));
        }
        if let Some(other) = &owner[p.shard.index] {
            return Err(Error::invalid(
                &name,
                format!("duplicate shard {}: {other} is that shard too", p.shard),
            ));
        }
        owner[p.shard.index] = Some(name.clone());
        timings.push((p.shard.index, p.seconds, p.threads));
        if part_seconds.len() < p.part_seconds.len() {
            part_seconds.resize(p.part_seconds.len(), 0.0);
        }
        for (t, s) in part_seconds.iter_mut().zip(&p.part_seconds) {
            *t += s;
        }
        for (k, v) in p.data.into_iter().enumerate() {
            units[p.first + k] = Some(v);
        }
        sources.push((p.first, name));
    }
    let missing: Vec<usize> = (0..count).filter(|&i| owner[i].is_none()).collect();
    if !missing.is_empty() && !allow_partial {
        return Err(Error::field_words(
            Words::text("merge"),
            Words::text(format!(
                "{} of {count} shards missing: {} (rerun them, or merge with ",
                missing.len(),
                list(&missing)
            ))
            .then_field("allow_partial")
            .then(")"),
        ));
    }
    timings.sort_by_key(|t| t.0);
    sources.sort();
    Ok(Merged {
        sources,
        present: timings.iter().map(|t| t.0).collect(),
        id,
        count,
        missing,
        units,
        timings,
        part_seconds,
    })
}

/// Reads every partial file of `paths`, naming the first that is unreadable, truncated or
/// corrupt.
pub fn read_parts(paths: &[String]) -> Result<Vec<(String, Partial)>> {
    paths
        .iter()
        .map(|p| {
            if p.is_empty() {
                return Err(Error::invalid("PART", "a partial file name is empty"));
            }
            Partial::read(p).map(|part| (p.clone(), part))
        })
        .collect()
}

/// The `*.json` files of directory `dir`, sorted by name.
pub fn parts_in(dir: &str) -> Result<Vec<String>> {
    let io = |e: std::io::Error| Error::Io {
        path: dir.to_owned(),
        why: e.to_string(),
    };
    let mut out: Vec<String> = std::fs::read_dir(dir)
        .map_err(io)?
        .filter_map(std::result::Result::ok)
        .map(|e| e.path())
        .filter(|p| p.is_file() && p.extension().is_some_and(|x| x == "json"))
        .map(|p| p.to_string_lossy().into_owned())
        .collect();
    out.sort();
    Ok(out)
}

impl Merged {
    /// Every unit's result decoded as `T` and range-checked ([`UnitCheck`]), `None` where its
    /// shard is missing; an error names the file, the unit and the field.
    pub fn decode<T: DeserializeOwned + UnitCheck>(&self) -> Result<Vec<Option<T>>> {
        self.units
            .iter()
            .enumerate()
            .map(|(k, v)| {
                v.as_ref()
                    .map(|v| {
                        let file = self.source_of(k);
                        let t: T = Partial::decode(v, &format!("{file}: unit {k}"))?;
                        t.check().map_err(|why| {
                            Error::invalid(format!("{file}: unit {k}"), format!("corrupt: {why}"))
                        })?;
                        Ok(t)
                    })
                    .transpose()
            })
            .collect()
    }

    /// The file unit `k` came from.
    fn source_of(&self, k: usize) -> &str {
        let i = self.sources.partition_point(|(first, _)| *first <= k);
        self.sources
            .get(i.wrapping_sub(1))
            .map_or("merge", |(_, name)| name.as_str())
    }

    /// The study's configuration decoded as `C`.
    pub fn config<C: DeserializeOwned>(&self) -> Result<C> {
        self.id.config()
    }

    /// The robot model of the run, validated again.
    pub fn robot(&self) -> Result<Robot> {
        self.id.robot()
    }

    /// The design configuration of the run, rad.
    pub fn design(&self) -> Result<Vec<f64>> {
        self.id.design()
    }

    /// Sum of the shards' times, s.
    pub fn seconds(&self) -> f64 {
        self.timings.iter().map(|t| t.1).sum()
    }

    /// Whether every shard is present.
    pub fn complete(&self) -> bool {
        self.missing.is_empty()
    }
}
