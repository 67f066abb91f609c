//! Robots shipped with ftarm (`assets/robots/`), addressable by name wherever a robot file is.

use crate::model::robot::Robot;

/// A built-in robot: its short name and JSON text.
#[derive(Debug, Clone, Copy)]
pub struct Preset {
    /// Name used on the command line and in permalinks.
    pub key: &'static str,
    /// Robot JSON.
    pub json: &'static str,
}

/// All presets: PA-10 (Table I), the modified arm (Table II, a2 = a4 = 2, d7 = 1) and the
/// optimized arm (Table III, d7 = 1.1, home = eq. 18).
pub const PRESETS: [Preset; 3] = [
    Preset {
        key: "pa10",
        json: include_str!("../../../../assets/robots/pa10.json"),
    },
    Preset {
        key: "modified",
        json: include_str!("../../../../assets/robots/modified.json"),
    },
    Preset {
        key: "optimized",
        json: include_str!("../../../../assets/robots/optimized.json"),
    },
];

/// Comma-separated preset names, for messages.
pub fn preset_names() -> String {
    PRESETS.map(|p| p.key).join(", ")
}

/// The preset called `key` (case-insensitive), if any.
pub fn preset(key: &str) -> Option<Robot> {
    PRESETS
        .iter()
        .find(|p| p.key.eq_ignore_ascii_case(key))
        .and_then(|p| Robot::from_json(p.json, p.key).ok())
}
