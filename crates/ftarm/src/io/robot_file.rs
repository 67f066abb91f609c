//! Robot files: a preset by name, a robot JSON file or a URDF file by path (`--robot` in the
//! CLI, with `--base`/`--tip` choosing a URDF chain).

use crate::error::{Error, Result, Words};
use crate::file::read_limited;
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
/// A file is read as URDF when its name says so (`.urdf`, `.xacro`, `.urdf.xml`) or its text
/// opens with `<` (a URDF saved as `.xml`, say), else as robot JSON.
pub fn load_robot_with(name_or_path: &str, choice: &ChainChoice) -> Result<Robot> {
    let named_urdf = is_urdf_path(name_or_path);
    let preset = (!named_urdf).then(|| preset(name_or_path)).flatten();
    if let Some(r) = preset {
        if *choice != ChainChoice::default() {
            return Err(chain_of_json(name_or_path));
        }
        return Ok(r);
    }
    if !std::path::Path::new(name_or_path).exists() {
        return Err(Error::field_words(
            Words::field("robot").then(format!(" '{name_or_path}'")),
            Words::text(format!(
                "not a preset ({}) and no such file",
                preset_names()
            )),
        ));
    }
    // A URDF may be larger; robot JSON's own limit applies once it is known to be JSON.
    let kind = if named_urdf { "URDF" } else { "robot" };
    let text = read_limited(name_or_path, kind, MAX_URDF_BYTES.max(MAX_FILE_BYTES))?;
    if named_urdf || text.trim_start().starts_with('<') {
        robot_from_urdf(&text, name_or_path, choice)
    } else if *choice != ChainChoice::default() {
        Err(chain_of_json(name_or_path))
    } else {
        Robot::from_json(&text, name_or_path)
    }
}

/// The error of a chain choice given for a robot that is not a URDF.
fn chain_of_json(name_or_path: &str) -> Error {
    Error::field_words(
        Words::field("base").then("/").then_field("tip"),
        Words::text(format!("apply to URDF files only, not to '{name_or_path}'")),
    )
}
