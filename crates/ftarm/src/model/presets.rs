//! Robots shipped with ftarm (`assets/robots/`), addressable by name wherever a robot file is:
//! the paper's three arms, the planar 3R of the failure-tolerant workspace papers and ten commercial 7-joint arms from their published kinematics (each
//! file's `description` names its source and convention).

use crate::model::robot::Robot;

/// Where a preset comes from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PresetGroup {
    /// The arms of Ben-Gharbia, Maciejewski and Roberts (Tables I–III) and the planar 3R of
    /// the same group's failure-tolerant workspace papers.
    Paper,
    /// Commercial 7-joint arms, from the makers' published tables or their URDFs.
    Commercial,
}

impl PresetGroup {
    /// The group's display name.
    pub fn name(self) -> &'static str {
        match self {
            Self::Paper => "Paper",
            Self::Commercial => "Commercial",
        }
    }
}

/// A built-in robot: its short name, group and JSON text.
#[derive(Debug, Clone, Copy)]
pub struct Preset {
    /// Name used on the command line and in permalinks.
    pub key: &'static str,
    /// Paper or commercial.
    pub group: PresetGroup,
    /// Robot JSON.
    pub json: &'static str,
}

macro_rules! presets {
    ($($key:literal => $group:ident),* $(,)?) => {
        [$(Preset {
            key: $key,
            group: PresetGroup::$group,
            json: include_str!(concat!("../../../../assets/robots/", $key, ".json")),
        }),*]
    };
}

/// All presets: PA-10 (Table I), the modified arm (Table II, a2 = a4 = 2, d7 = 1), the
/// optimized arm (Table III, d7 = 1.1, home = eq. 18), the planar 3R of the failure-tolerant
/// workspace papers (equal 1 m links), then the commercial arms.
pub const PRESETS: [Preset; 14] = presets![
    "pa10" => Paper,
    "modified" => Paper,
    "optimized" => Paper,
    "planar3r" => Paper,
    "panda" => Commercial,
    "fr3" => Commercial,
    "iiwa7" => Commercial,
    "iiwa14" => Commercial,
    "gen3" => Commercial,
    "jaco2_7dof" => Commercial,
    "sawyer" => Commercial,
    "baxter_left" => Commercial,
    "xarm7" => Commercial,
    "wam7" => Commercial,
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
