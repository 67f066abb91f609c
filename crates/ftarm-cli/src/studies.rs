//! The registry of the shardable studies ([`ftarm::study::Study`]): each entry is built from
//! a study type and its CLI rendering ([`Rendered`]); `ftarm merge` finds the partial files'
//! study here by its name. Adding a study is its module plus one line in [`STUDIES`].

use ftarm::analysis::survival::Survival;
use ftarm::error::Result;
use ftarm::study::Study;
use ftarm::study::design_search::DesignSearchStudy;
use ftarm::study::ftw::FtwStudy;
use ftarm::study::merge::Merged;
use ftarm::study::optimize::OptimizeStudy;
use ftarm::study::slice::SliceStudy;
use ftarm::study::trajectory::TrajectoryStudy;
use ftarm::study::volume::VolumeStudy;
use ftarm::study::workspace::WorkspaceStudy;

use crate::sharding::Outputs;

/// A study's outputs in the CLI (text, `--json`, `--csv`, `--plot`, …).
pub trait Rendered: Study {
    /// The progress bar's label.
    const LABEL: &'static str = Self::NAME;
    /// Whether it draws a `--plot`.
    const PLOT: bool = true;
    /// Whether it writes a `--result` file.
    const RESULT_FILE: bool = false;
    /// Whether it writes a `--csv-k` table.
    const CSV_K: bool = false;

    /// Writes the outputs of the merged run `self` with result `res` (of the parts `m`).
    fn render_merged(&self, res: Self::Output, m: &Merged, out: &Outputs) -> Result<()>;
}

/// One study of the registry.
pub struct Entry {
    /// [`Study::NAME`].
    pub name: &'static str,
    /// [`Rendered::PLOT`].
    pub plot: bool,
    /// [`Rendered::RESULT_FILE`].
    pub result_file: bool,
    /// [`Rendered::CSV_K`].
    pub csv_k: bool,
    /// Merges and renders its partial files.
    pub merged: fn(&Merged, &Outputs) -> Result<()>,
}

/// The entry of study `S`.
const fn entry<S: Rendered>() -> Entry {
    Entry {
        name: S::NAME,
        plot: S::PLOT,
        result_file: S::RESULT_FILE,
        csv_k: S::CSV_K,
        merged: merged_as::<S>,
    }
}

/// The outputs of the parts `m` of study `S`: the single run's.
fn merged_as<S: Rendered>(m: &Merged, out: &Outputs) -> Result<()> {
    let (study, res) = ftarm::study::merged::<S>(m)?;
    study.render_merged(res, m, out)
}

/// Every shardable study.
pub const STUDIES: &[Entry] = &[
    entry::<WorkspaceStudy>(),
    entry::<SliceStudy>(),
    entry::<VolumeStudy>(),
    entry::<DesignSearchStudy>(),
    entry::<OptimizeStudy>(),
    entry::<TrajectoryStudy>(),
    entry::<FtwStudy>(),
    entry::<Survival>(),
];

/// The study named `name`.
pub fn find(name: &str) -> Option<&'static Entry> {
    STUDIES.iter().find(|e| e.name == name)
}

/// The names of the studies `with` holds for, as "a, b and c".
pub fn names(with: impl Fn(&Entry) -> bool) -> String {
    let n: Vec<&str> = STUDIES.iter().filter(|e| with(e)).map(|e| e.name).collect();
    match n.split_last() {
        None => String::new(),
        Some((last, [])) => (*last).to_owned(),
        Some((last, rest)) => format!("{} and {last}", rest.join(", ")),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_are_unique_and_listed() {
        for (i, e) in STUDIES.iter().enumerate() {
            assert!(STUDIES[..i].iter().all(|o| o.name != e.name), "{}", e.name);
        }
        assert_eq!(names(|e| e.result_file), "workspace, slice and volume");
        assert_eq!(names(|e| e.csv_k), "design-search");
    }
}
