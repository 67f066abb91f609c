//! Robot files: a preset by name or a robot JSON file by path (`--robot` in the CLI).

use super::text_file::read_limited;
use crate::error::{Error, Result};
use crate::model::presets::{preset, preset_names};
use crate::model::robot::Robot;

/// Loads a robot by preset name or, failing that, from a JSON file.
pub fn load_robot(name_or_path: &str) -> Result<Robot> {
    if let Some(r) = preset(name_or_path) {
        return Ok(r);
    }
    if !std::path::Path::new(name_or_path).exists() {
        return Err(Error::invalid(
            format!("--robot '{name_or_path}'"),
            format!("not a preset ({}) and no such file", preset_names()),
        ));
    }
    let text = read_limited(name_or_path, "robot")?;
    Robot::from_json(&text, name_or_path)
}
