//! Reading inputs: robots by preset or path ([`robot_file`], native only, read through
//! `crate::file`'s bounded reads); raw Jacobian matrices ([`matrix_file`], for eq. 5 and other
//! printed matrices); recorded joint trajectories θ(t) ([`joint_trajectory`]) from CSV or JSON
//! ([`joint_trajectory_text`]) or ROS 2 bags ([`ros2_bag`]); Cartesian task paths from CSV or
//! JSON ([`task_path_text`]).

pub mod joint_trajectory;
pub mod joint_trajectory_text;
pub mod matrix_file;
#[cfg(not(target_arch = "wasm32"))]
pub mod robot_file;
pub mod ros2_bag;
pub mod task_path_text;

/// The lines of a CSV text that hold data or a header: 1-based line numbers with the trimmed
/// lines, blank lines and `#` comments skipped.
pub(crate) fn csv_lines(text: &str) -> impl Iterator<Item = (usize, &str)> {
    text.lines()
        .enumerate()
        .map(|(i, l)| (i + 1, l.trim()))
        .filter(|(_, l)| !l.is_empty() && !l.starts_with('#'))
}

/// `text` decoded as JSON into `T`; an error names `source` and the path inside the document
/// where decoding failed (`source: t[3]`).
pub(crate) fn json_document<T: serde::de::DeserializeOwned>(
    text: &str,
    source: &str,
) -> crate::error::Result<T> {
    let de = &mut serde_json::Deserializer::from_str(text);
    serde_path_to_error::deserialize(de).map_err(|e| {
        let path = e.path().to_string();
        let what = if path == "." {
            source.to_owned()
        } else {
            format!("{source}: {path}")
        };
        crate::error::Error::invalid(what, e.into_inner().to_string())
    })
}
