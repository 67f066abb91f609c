//! Recorded ROS 2 runs: `sensor_msgs/msg/JointState` messages on one topic of an MCAP bag
//! (ROS 2's default bag format since Iron), read with Foxglove's `mcap` crate (zstd and lz4
//! chunks natively; uncompressed bags everywhere) and decoded with the `cdr-encoding` crate.
//!
//! What ftarm makes of the messages:
//! - the time of a message is its header stamp; when any message on the topic has a zero
//!   stamp (a publisher that never sets it), every message's log time is used instead; times
//!   are seconds from the first message's;
//! - a message may carry only some joints (a robot publishing its arm and its gripper
//!   separately, or at different rates): each joint keeps its last recorded position (zero
//!   order hold) and a sample is taken at every message; a joint not yet recorded is NaN in
//!   the [`Recording`], and [`Recording::trajectory`] starts at the first sample where every
//!   joint of the robot has been recorded;
//! - messages with the same time are one sample (the later message's positions win); a time
//!   earlier than the previous message's is refused;
//! - a message with no positions (velocities or efforts only) adds no sample; one whose
//!   `position` and `name` lengths differ is refused.
//!
//! Everything read is bounded: the file ([`MAX_BAG_BYTES`]), each record and decompressed
//! chunk ([`MAX_RECORD_BYTES`]), the joint names ([`MAX_RECORDED_JOINTS`]) and the samples
//! ([`MAX_TRAJECTORY_SAMPLES`]). A truncated or corrupt bag is an error naming the file.

use std::collections::HashMap;

use mcap::records::Record;
use mcap::sans_io::{LinearReadEvent, LinearReader, LinearReaderOptions};
use serde::Deserialize;

use super::joint_trajectory::{JointNames, JointTrajectory, MAX_TRAJECTORY_SAMPLES, listed};
use crate::error::{Error, Result};
use crate::model::joint_angles::OutsideLimits;
use crate::model::robot::Robot;

/// The largest bag file read (bytes).
pub const MAX_BAG_BYTES: usize = 1 << 30;
/// The largest record, or decompressed chunk, inside a bag (bytes).
pub const MAX_RECORD_BYTES: usize = 256 << 20;
/// The most distinct joint names a topic may carry.
pub const MAX_RECORDED_JOINTS: usize = 1024;
/// The schema this reader decodes.
pub const JOINT_STATE: &str = "sensor_msgs/msg/JointState";

/// The joint states of one topic, sampled at every message (see the module docs).
#[derive(Debug, Clone, PartialEq)]
pub struct Recording {
    /// Every joint name seen on the topic, in the order first seen.
    pub names: Vec<String>,
    /// Seconds from the first sample.
    pub t: Vec<f64>,
    /// Positions (rad, or m for a prismatic joint) per sample, one per name; NaN until the
    /// joint is first recorded.
    pub position: Vec<Vec<f64>>,
    /// The first sample's time (ns since the epoch, as the bag has it).
    pub start_ns: u64,
    /// Whether times are the messages' log times (a publisher left the header stamps zero).
    pub log_times: bool,
}

impl Recording {
    /// The robot's joints taken from this recording (named as `names` says), from the first
    /// sample at which all of them have been recorded, as a [`JointTrajectory`] whose times
    /// count from that sample. `source` names the bag.
    pub fn trajectory(
        &self,
        robot: &Robot,
        names: &JointNames,
        source: &str,
        outside: OutsideLimits,
    ) -> Result<JointTrajectory> {
        let columns = names.columns(robot, &self.names, source)?;
        let first = self
            .position
            .iter()
            .position(|p| columns.iter().all(|&c| !p[c].is_nan()))
            .unwrap_or(self.t.len());
        let t0 = self.t.get(first).copied().unwrap_or(0.0);
        let t = self.t[first..].iter().map(|&t| t - t0).collect();
        let theta: Vec<Vec<f64>> = self.position[first..]
            .iter()
            .map(|p| columns.iter().map(|&c| p[c]).collect())
            .collect();
        JointTrajectory::new(robot, t, &theta, source, outside)
    }
}

/// `builtin_interfaces/msg/Time`.
#[derive(Deserialize)]
struct Time {
    sec: i32,
    nanosec: u32,
}

/// `std_msgs/msg/Header`.
#[derive(Deserialize)]
struct Header {
    stamp: Time,
    #[allow(dead_code, reason = "read to reach the fields after it")]
    frame_id: String,
}

/// `sensor_msgs/msg/JointState`.
#[derive(Deserialize)]
struct JointState {
    header: Header,
    name: Vec<String>,
    position: Vec<f64>,
}

/// One decoded message: its time (ns) and its named positions.
struct Sample {
    stamp_ns: Option<u64>,
    log_ns: u64,
    name: Vec<String>,
    position: Vec<f64>,
}

/// Reads the `sensor_msgs/msg/JointState` messages on `topic` of the MCAP bag `bytes`.
/// `source` names the bag in errors.
pub fn read_joint_states(bytes: &[u8], source: &str, topic: &str) -> Result<Recording> {
    // A corrupt bag must be an error, whatever the reader does with it.
    let read = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
        messages_on(bytes, source, topic)
    }));
    let samples = read.unwrap_or_else(|_| {
        Err(Error::invalid(
            source,
            "is not a readable MCAP bag: the MCAP reader failed on it",
        ))
    })?;
    recording_of(samples, source, topic)
}

/// Reads a bag from a path: the `.mcap` file, or a bag folder (`ros2 bag record`'s output:
/// `metadata.yaml` beside exactly one `.mcap` file).
#[cfg(not(target_arch = "wasm32"))]
pub fn read_joint_states_at(path: &str, topic: &str) -> Result<Recording> {
    let file = mcap_file_in(path)?;
    let bytes = crate::file::read_limited_bytes(&file, "bag", MAX_BAG_BYTES)?;
    read_joint_states(&bytes, &file, topic)
}

/// The `.mcap` file a path names: itself, or the only one in a folder.
#[cfg(not(target_arch = "wasm32"))]
fn mcap_file_in(path: &str) -> Result<String> {
    let p = std::path::Path::new(path);
    if !p.is_dir() {
        return Ok(path.to_owned());
    }
    let io = |e: std::io::Error| Error::Io {
        path: path.to_owned(),
        why: e.to_string(),
    };
    let mut found = Vec::new();
    for entry in std::fs::read_dir(p).map_err(io)?.take(4096) {
        let entry = entry.map_err(io)?;
        if entry.path().extension().is_some_and(|e| e == "mcap") {
            found.push(entry.path().to_string_lossy().into_owned());
        }
    }
    found.sort();
    match found.len() {
        1 => Ok(found.remove(0)),
        0 => Err(Error::invalid(
            path,
            "is a folder with no .mcap file (a ROS 2 bag folder holds one)",
        )),
        _ => Err(Error::invalid(
            path,
            format!(
                "holds {} .mcap files ({}); name one",
                found.len(),
                listed(&found)
            ),
        )),
    }
}

/// The messages on `topic`, decoded, in the bag's order.
fn messages_on(bytes: &[u8], source: &str, topic: &str) -> Result<Vec<Sample>> {
    let corrupt =
        |why: String| Error::invalid(source, format!("is not a readable MCAP bag: {why}"));
    let options = LinearReaderOptions::default()
        .with_record_length_limit(MAX_RECORD_BYTES)
        .with_prevalidate_chunk_crcs(true)
        .with_validate_data_section_crc(true)
        .with_validate_summary_section_crc(true);
    let mut reader = LinearReader::new_with_options(options);
    let mut rest = bytes;
    // Schema id → name, channel id → (topic, encoding, schema name).
    let mut schemas: HashMap<u16, String> = HashMap::new();
    let mut channels: HashMap<u16, (String, String, String)> = HashMap::new();
    let mut samples = Vec::new();
    let mut saw_footer = false;
    while let Some(event) = reader.next_event() {
        match event.map_err(|e| corrupt(e.to_string()))? {
            LinearReadEvent::ReadRequest(need) => {
                let n = need.min(rest.len());
                reader.insert(n).copy_from_slice(&rest[..n]);
                reader.notify_read(n);
                rest = &rest[n..];
            }
            LinearReadEvent::Record { data, opcode } => {
                match mcap::parse_record(opcode, data).map_err(|e| corrupt(e.to_string()))? {
                    Record::Schema { header, .. } => {
                        schemas.insert(header.id, header.name);
                    }
                    Record::Channel(c) => {
                        let schema = schemas.get(&c.schema_id).cloned().unwrap_or_default();
                        channels.insert(c.id, (c.topic, c.message_encoding, schema));
                    }
                    Record::Message { header, data } => {
                        let Some((t, encoding, schema)) = channels.get(&header.channel_id) else {
                            return Err(corrupt(format!(
                                "message {} is on channel {}, which no record declares",
                                header.sequence, header.channel_id
                            )));
                        };
                        if t != topic {
                            continue;
                        }
                        if schema != JOINT_STATE || encoding != "cdr" {
                            return Err(Error::invalid(
                                format!("{source}: topic {topic}"),
                                format!(
                                    "carries {} in '{encoding}', not {JOINT_STATE} in CDR",
                                    if schema.is_empty() {
                                        "messages of no schema"
                                    } else {
                                        schema
                                    }
                                ),
                            ));
                        }
                        if samples.len() == MAX_TRAJECTORY_SAMPLES {
                            return Err(Error::invalid(
                                format!("{source}: topic {topic}"),
                                format!("holds more than {MAX_TRAJECTORY_SAMPLES} messages"),
                            ));
                        }
                        let what = || format!("{source}: topic {topic}, message {}", samples.len());
                        let msg = decode(&data).map_err(|why| Error::invalid(what(), why))?;
                        let stamp = i64::from(msg.header.stamp.sec) * 1_000_000_000
                            + i64::from(msg.header.stamp.nanosec);
                        samples.push(Sample {
                            stamp_ns: u64::try_from(stamp).ok().filter(|&s| s > 0),
                            log_ns: header.log_time,
                            name: msg.name,
                            position: msg.position,
                        });
                    }
                    Record::Footer(_) => saw_footer = true,
                    _ => {}
                }
            }
        }
    }
    if !saw_footer {
        return Err(corrupt("it ends before its footer (truncated?)".to_owned()));
    }
    if samples.is_empty() {
        let mut topics: Vec<String> = channels.values().map(|c| c.0.clone()).collect();
        topics.sort();
        topics.dedup();
        return Err(Error::invalid(
            source,
            format!(
                "has no message on topic '{topic}' (its topics: {})",
                listed(&topics)
            ),
        ));
    }
    Ok(samples)
}

/// Decodes one CDR `JointState` (its 4-byte encapsulation header says the byte order).
fn decode(data: &[u8]) -> std::result::Result<JointState, String> {
    use cdr_encoding::from_bytes;
    let (head, body) = data
        .split_at_checked(4)
        .ok_or_else(|| format!("is {} bytes, shorter than a CDR header", data.len()))?;
    let decoded = match head[..2] {
        [0, 1] => from_bytes::<JointState, byteorder::LittleEndian>(body),
        [0, 0] => from_bytes::<JointState, byteorder::BigEndian>(body),
        _ => {
            return Err(format!(
                "has CDR representation {:02x}{:02x}, not plain CDR",
                head[0], head[1]
            ));
        }
    };
    let (msg, _) = decoded.map_err(|e| format!("is not a {JOINT_STATE}: {e}"))?;
    if !msg.position.is_empty() && msg.position.len() != msg.name.len() {
        return Err(format!(
            "names {} joints but holds {} positions",
            msg.name.len(),
            msg.position.len()
        ));
    }
    Ok(msg)
}

/// Samples the messages (zero-order hold, see the module docs).
fn recording_of(samples: Vec<Sample>, source: &str, topic: &str) -> Result<Recording> {
    let log_times = samples.iter().any(|s| s.stamp_ns.is_none());
    let time = |s: &Sample| {
        if log_times {
            s.log_ns
        } else {
            s.stamp_ns.unwrap_or(0)
        }
    };
    let start_ns = samples
        .iter()
        .find(|s| !s.position.is_empty())
        .map_or(0, time);
    let mut names: Vec<String> = Vec::new();
    let mut index: HashMap<String, usize> = HashMap::new();
    let mut held: Vec<f64> = Vec::new();
    let mut rec = Recording {
        names: Vec::new(),
        t: Vec::new(),
        position: Vec::new(),
        start_ns,
        log_times,
    };
    let mut last_ns = None;
    for (k, s) in samples.into_iter().enumerate() {
        if s.position.is_empty() {
            continue;
        }
        let ns = time(&s);
        if let Some(prev) = last_ns
            && ns < prev
        {
            return Err(Error::invalid(
                format!("{source}: topic {topic}, message {k}"),
                format!(
                    "its {} ({ns} ns) is earlier than the previous message's ({prev} ns)",
                    if log_times {
                        "log time"
                    } else {
                        "header stamp"
                    }
                ),
            ));
        }
        for (name, &p) in s.name.iter().zip(&s.position) {
            let i = match index.get(name) {
                Some(&i) => i,
                None => {
                    if names.len() == MAX_RECORDED_JOINTS {
                        return Err(Error::invalid(
                            format!("{source}: topic {topic}"),
                            format!("names more than {MAX_RECORDED_JOINTS} joints"),
                        ));
                    }
                    index.insert(name.clone(), names.len());
                    names.push(name.clone());
                    held.push(f64::NAN);
                    names.len() - 1
                }
            };
            held[i] = p;
        }
        if last_ns == Some(ns) {
            *rec.position
                .last_mut()
                .expect("a sample at the previous time") = held.clone();
        } else {
            rec.t.push((ns - start_ns) as f64 * 1e-9);
            rec.position.push(held.clone());
        }
        last_ns = Some(ns);
    }
    // Earlier samples are as wide as the names were then: pad with NaN (not yet recorded).
    for p in &mut rec.position {
        p.resize(names.len(), f64::NAN);
    }
    rec.names = names;
    Ok(rec)
}
