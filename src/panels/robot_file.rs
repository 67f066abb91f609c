//! Reading a loaded or dropped robot file: robot JSON, or a URDF whose chain of revolute joints
//! is imported by the core (`ftarm::model::urdf`, standard DH rows plus base and tool frames).
//! When the URDF's default chain cannot be used (its tip is not unique, say) the file opens a
//! [`ChainPicker`] instead; any other error names the file and the element and leaves the
//! current robot in place.

use ftarm::model::robot::Robot;
use ftarm::model::urdf::{self, ChainChoice, UrdfDocument};

use crate::panels::chain_picker::ChainPicker;
use crate::state::file_io::Loaded;

/// What a file turned into.
#[derive(Debug)]
pub enum Outcome {
    /// A robot, with the status line to show.
    Robot {
        /// The robot.
        robot: Box<Robot>,
        /// What was loaded ("loaded panda.urdf (…)").
        status: String,
        /// For a URDF file, the picker to choose another chain of it later.
        picker: Option<Box<ChainPicker>>,
    },
    /// A URDF whose default chain failed: the error, and a picker over its chains.
    Pick {
        /// Why the default chain failed.
        error: String,
        /// The picker.
        picker: Box<ChainPicker>,
    },
    /// The file is not a valid robot.
    Error(String),
}

/// Whether a file called `name` with `text` is a URDF: by its extension, or, for a name
/// without `.json`, by its first character.
pub fn is_urdf(name: &str, text: &str) -> bool {
    urdf::is_urdf_path(name)
        || (!name.to_ascii_lowercase().ends_with(".json") && text.trim_start().starts_with('<'))
}

/// Reads a loaded file.
pub fn read(loaded: Loaded) -> Outcome {
    let Loaded { name, text } = loaded;
    let text = match text {
        Ok(t) => t,
        Err(e) => return Outcome::Error(format!("{name}: {e}")),
    };
    if is_urdf(&name, &text) {
        read_urdf(&name, text)
    } else {
        match Robot::from_json(&text, &name) {
            Ok(robot) => Outcome::Robot {
                robot: Box::new(robot),
                status: format!("loaded {name}"),
                picker: None,
            },
            Err(e) => Outcome::Error(e.to_string()),
        }
    }
}

/// The status line of a robot loaded from URDF file `name`.
pub fn urdf_status(name: &str, robot: &Robot) -> String {
    let names: Vec<String> = (0..robot.dof()).map(|i| robot.joint_name(i)).collect();
    format!(
        "loaded {name}: {} joints ({})",
        robot.dof(),
        names.join(", ")
    )
}

fn read_urdf(name: &str, text: String) -> Outcome {
    // A document that does not parse, or a tree that is not one, has no chain to pick.
    let doc = match UrdfDocument::parse(&text, name) {
        Ok(d) => d,
        Err(e) => return Outcome::Error(e.to_string()),
    };
    if let Err(e) = urdf::tip_candidates(&doc, None) {
        return Outcome::Error(e.within(name).to_string());
    }
    let result = urdf::robot_from_urdf(&text, name, &ChainChoice::default());
    let picker = Box::new(ChainPicker::new(name.to_owned(), text, &doc));
    match result {
        Ok(robot) => Outcome::Robot {
            status: urdf_status(name, &robot),
            robot: Box::new(robot),
            picker: Some(picker),
        },
        Err(e) if picker.is_empty() => Outcome::Error(e.to_string()),
        Err(e) => Outcome::Pick {
            error: e.to_string(),
            picker,
        },
    }
}
