//! Permalinks: the URL hash `#robot=<preset or JSON>&theta=<deg,…>&lock=<joints>` reopens
//! the same robot, configuration and locks. A robot equal to a preset is written by name;
//! any other robot (a URDF import included: its joint names, base and tool frames are part
//! of the robot JSON) as percent-encoded JSON.

use ftarm::model::presets::preset;
use ftarm::model::robot::Robot;
use ftarm::model::spec::RobotSpec;

use crate::state::model::ArmModel;
use crate::state::pacing::Pace;

/// What a permalink describes.
#[derive(Debug, Clone)]
pub struct Link {
    /// The robot.
    pub robot: Robot,
    /// Joint angles, rad (the robot's home when absent).
    pub theta: Option<Vec<f64>>,
    /// Locked joints, 0-based.
    pub locked: Vec<usize>,
    /// Self-motion steps per frame (`speed=`, optional; not written by [`encode`]).
    pub speed: Option<usize>,
    /// How fast the shown self-motion runs (`pace=<rad/s>` or `pace=fast`, optional; not
    /// written by [`encode`]). Without it, `speed=` means [`Pace::Fast`] at that many steps
    /// per frame (the benchmark mode).
    pub pace: Option<Pace>,
    /// Start the self-motion right away (`play=1`, optional; for demos and benchmarks).
    pub play: bool,
    /// Restart the self-motion whenever it converges (`repeat=1`; for benchmarks).
    pub repeat: bool,
}

fn is_unreserved(b: u8) -> bool {
    b.is_ascii_alphanumeric() || matches!(b, b'-' | b'_' | b'.' | b'~')
}

/// Percent-encodes everything but RFC 3986's unreserved characters.
pub fn percent_encode(s: &str) -> String {
    let mut out = String::with_capacity(s.len() * 3);
    for &b in s.as_bytes() {
        if is_unreserved(b) {
            out.push(char::from(b));
        } else {
            out.push_str(&format!("%{b:02X}"));
        }
    }
    out
}

/// Decodes `%XX` escapes (and `+` as a space).
pub fn percent_decode(s: &str) -> Result<String, String> {
    let bytes = s.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        match bytes[i] {
            b'%' => {
                let hex = s
                    .get(i + 1..i + 3)
                    .and_then(|h| u8::from_str_radix(h, 16).ok())
                    .ok_or_else(|| format!("bad escape at byte {i}"))?;
                out.push(hex);
                i += 3;
            }
            b'+' => {
                out.push(b' ');
                i += 1;
            }
            b => {
                out.push(b);
                i += 1;
            }
        }
    }
    String::from_utf8(out).map_err(|_| "not UTF-8".to_owned())
}

fn fmt_deg(x: f64) -> String {
    let r = (x * 1e4).round() / 1e4;
    let s = format!("{r}");
    if s == "-0" { "0".to_owned() } else { s }
}

/// The hash (without `#`) for the model's robot, θ and locks.
pub fn encode(model: &ArmModel) -> String {
    let spec = model.robot().spec();
    let robot = crate::state::presets::preset_key_of(model.robot()).map_or_else(
        || format!("json:{}", percent_encode(&compact_json(spec))),
        str::to_owned,
    );
    let theta: Vec<String> = model.theta_deg().into_iter().map(fmt_deg).collect();
    let mut out = format!("robot={robot}&theta={}", theta.join(","));
    let locked = model.locked_indices();
    if !locked.is_empty() {
        let l: Vec<String> = locked.iter().map(|i| (i + 1).to_string()).collect();
        out.push_str(&format!("&lock={}", l.join(",")));
    }
    out
}

fn compact_json(spec: &RobotSpec) -> String {
    serde_json::to_string(spec).unwrap_or_default()
}

/// Parses a hash (with or without the leading `#`). An empty hash gives `Ok(None)`.
pub fn decode(hash: &str) -> Result<Option<Link>, String> {
    let hash = hash.trim().trim_start_matches('#');
    if hash.is_empty() {
        return Ok(None);
    }
    let mut robot = None;
    let mut theta_deg = None;
    let mut locked = Vec::new();
    let mut speed = None;
    let mut pace = None;
    let mut play = false;
    let mut repeat = false;
    for part in hash.split('&').filter(|p| !p.is_empty()) {
        let (key, value) = part.split_once('=').unwrap_or((part, ""));
        match key {
            "robot" => {
                robot = Some(if let Some(json) = value.strip_prefix("json:") {
                    let text = percent_decode(json)?;
                    Robot::from_json(&text, "link robot").map_err(|e| e.to_string())?
                } else {
                    let key = percent_decode(value)?;
                    preset(&key).ok_or_else(|| format!("link: no preset called '{key}'"))?
                });
            }
            "theta" => {
                let v: Result<Vec<f64>, _> =
                    value.split(',').map(|x| x.trim().parse::<f64>()).collect();
                let v = v.map_err(|_| format!("link: bad theta '{value}'"))?;
                if v.iter().any(|x| !x.is_finite()) {
                    return Err("link: theta must be finite".to_owned());
                }
                theta_deg = Some(v);
            }
            "lock" => {
                for x in value.split(',').filter(|x| !x.is_empty()) {
                    let j: usize = x
                        .trim()
                        .parse()
                        .map_err(|_| format!("link: bad lock '{x}'"))?;
                    if j == 0 {
                        return Err("link: joints are numbered from 1".to_owned());
                    }
                    locked.push(j - 1);
                }
            }
            "speed" => {
                let v: usize = value
                    .parse()
                    .map_err(|_| format!("link: bad speed '{value}'"))?;
                speed = Some(v.clamp(1, crate::state::selfmotion::MAX_STEPS_PER_FRAME));
            }
            "pace" => {
                pace = Some(if value == "fast" {
                    Pace::Fast
                } else {
                    let v: f64 = value
                        .parse()
                        .map_err(|_| format!("link: bad pace '{value}' (rad/s or 'fast')"))?;
                    if !(v.is_finite() && v > 0.0) {
                        return Err(format!("link: pace must be > 0 rad/s, got '{value}'"));
                    }
                    Pace::JointSpeed(v).sanitized()
                });
            }
            "play" => play = value == "1" || value == "true",
            "repeat" => repeat = value == "1" || value == "true",
            _ => {}
        }
    }
    let robot = match robot {
        Some(r) => r,
        None if theta_deg.is_some() => preset("optimized").ok_or("no default robot")?,
        None => return Ok(None),
    };
    let theta = theta_deg.map(|t| t.iter().map(|d| d.to_radians()).collect::<Vec<_>>());
    if let Some(t) = &theta {
        robot
            .check_theta(t, "link theta")
            .map_err(|e| e.to_string())?;
    }
    if let Some(&bad) = locked.iter().find(|&&j| j >= robot.dof()) {
        return Err(format!("link: joint {} does not exist", bad + 1));
    }
    Ok(Some(Link {
        robot,
        theta,
        locked,
        speed,
        pace,
        play,
        repeat,
    }))
}

/// Applies a link: the model it describes.
pub fn to_model(link: Link) -> ArmModel {
    let mut model = match link.theta {
        Some(t) => ArmModel::with_theta(link.robot.clone(), &t)
            .unwrap_or_else(|_| ArmModel::new(link.robot)),
        None => ArmModel::new(link.robot),
    };
    for j in link.locked {
        model.set_locked(j, true);
    }
    model
}

/// The page's current hash (web only; `None` natively).
pub fn current_hash() -> Option<String> {
    #[cfg(target_arch = "wasm32")]
    {
        web_sys::window().and_then(|w| w.location().hash().ok())
    }
    #[cfg(not(target_arch = "wasm32"))]
    {
        None
    }
}

/// Puts `hash` into the address bar (web) and returns the full link to copy.
pub fn publish(hash: &str) -> String {
    #[cfg(target_arch = "wasm32")]
    {
        if let Some(w) = web_sys::window() {
            let loc = w.location();
            let base = format!(
                "{}{}",
                loc.origin().unwrap_or_default(),
                loc.pathname().unwrap_or_default()
            );
            let url = format!("{base}#{hash}");
            if let Ok(h) = w.history() {
                let _ = h.replace_state_with_url(&wasm_bindgen::JsValue::NULL, "", Some(&url));
            }
            return url;
        }
        format!("#{hash}")
    }
    #[cfg(not(target_arch = "wasm32"))]
    {
        format!("#{hash}")
    }
}
