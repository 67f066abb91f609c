//! The shipped presets as the app names them: display names, and which preset a robot is
//! (a permalink names a preset by its key instead of spelling out the robot).

use std::sync::OnceLock;

use ftarm::model::presets::{PRESETS, Preset};
use ftarm::model::robot::Robot;
use ftarm::model::spec::RobotSpec;

/// Display names of the presets, by key.
pub fn preset_label(key: &str) -> &'static str {
    match key {
        "pa10" => "PA-10 (Table I)",
        "modified" => "Modified (Table II)",
        "optimized" => "Optimized (Table III)",
        "panda" => "Panda",
        "fr3" => "FR3",
        "iiwa7" => "iiwa 7 R800",
        "iiwa14" => "iiwa 14 R820",
        "gen3" => "Gen3",
        "jaco2_7dof" => "Jaco2 7-DOF",
        "sawyer" => "Sawyer",
        "baxter_left" => "Baxter (left arm)",
        "xarm7" => "xArm 7",
        "wam7" => "WAM",
        "planar3r" => "Planar 3R",
        _ => "preset",
    }
}

/// Every preset with its parsed spec (parsed once).
pub fn preset_specs() -> &'static [(&'static Preset, RobotSpec)] {
    static SPECS: OnceLock<Vec<(&'static Preset, RobotSpec)>> = OnceLock::new();
    SPECS.get_or_init(|| {
        PRESETS
            .iter()
            .filter_map(|p| ftarm::model::presets::preset(p.key).map(|r| (p, r.spec().clone())))
            .collect()
    })
}

/// The key of the preset whose spec equals `robot`'s, if any.
pub fn preset_key_of(robot: &Robot) -> Option<&'static str> {
    preset_specs()
        .iter()
        .find(|(_, s)| s == robot.spec())
        .map(|(p, _)| p.key)
}
