//! Robot files: a preset by name, a robot JSON file or a URDF file by path (`--robot` in the
//! CLI, with `--base`/`--tip` choosing a URDF chain).

use super::text_file::read_limited;
use crate::error::{Error, Result};
use crate::model::presets::{preset, preset_names};
use crate::model::robot::Robot;
use crate::model::spec::MAX_FILE_BYTES;
use crate::model::urdf::document::MAX_URDF_BYTES;
use crate::model::urdf::{ChainChoice, is_urdf_path, robot_from_urdf};

/// Loads a robot by preset name or, failing that, from a JSON or URDF file (the root link and
/// the default tip for a URDF).
pub fn load_robot(name_or_path: &str) -> Result<Robot> {
    load_robot_with(name_or_path, &ChainChoice::default())
}

/// Loads a robot by preset name or from a JSON or URDF file; `choice` picks a URDF's chain and
/// is refused for anything else.
pub fn load_robot_with(name_or_path: &str, choice: &ChainChoice) -> Result<Robot> {
    let urdf = is_urdf_path(name_or_path);
    let preset = (!urdf).then(|| preset(name_or_path)).flatten();
    if preset.is_none() && !std::path::Path::new(name_or_path).exists() {
        return Err(Error::invalid(
            format!("--robot '{name_or_path}'"),
            format!("not a preset ({}) and no such file", preset_names()),
        ));
    }
    if !urdf && *choice != ChainChoice::default() {
        return Err(Error::invalid(
            "--base/--tip",
            format!("apply to URDF files (.urdf) only, not to '{name_or_path}'"),
        ));
    }
    if let Some(r) = preset {
        return Ok(r);
    }
    if urdf {
        let text = read_limited(name_or_path, "URDF", MAX_URDF_BYTES)?;
        robot_from_urdf(&text, name_or_path, choice)
    } else {
        let text = read_limited(name_or_path, "robot", MAX_FILE_BYTES)?;
        Robot::from_json(&text, name_or_path)
    }
}
