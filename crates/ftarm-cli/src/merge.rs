//! `ftarm merge`: the partial files of a sharded study ([`ftarm::study::merge`]) → the same
//! `--json`, `--csv`, `--plot` and text outputs as the single-process run; `--status DIR`
//! lists the done and missing shards and the estimate so far.

use crate::out::outln;
use clap::Args;

use ftarm::error::{Error, Result};
use ftarm::study::merge::{Merged, list, merge, parts_in, read_parts};
use ftarm::study::partial::Partial;

use crate::sharding::Outputs;
use crate::studies::names;
use crate::svg::check_plot_path;

/// Arguments of `ftarm merge`.
#[derive(Debug, Args)]
pub struct MergeArgs {
    /// The partial files of the shards (written by a study's --partial).
    #[arg(required_unless_present = "status")]
    pub parts: Vec<String>,
    /// Merge the shards present: say which are missing on stderr and report the estimates
    /// (with their standard errors) from the shards present.
    #[arg(long)]
    pub allow_partial: bool,
    /// List the done and missing shards of the partial files (*.json) in DIR and the
    /// combined estimate so far.
    #[arg(long, value_name = "DIR", conflicts_with = "parts")]
    pub status: Option<String>,
    /// Print the study's JSON summary on stdout.
    #[arg(long)]
    pub json: bool,
    /// Write the study's CSV to this file.
    #[arg(long)]
    pub csv: Option<String>,
    /// Write design-search's best-K-per-d7 table to this CSV file.
    #[arg(long)]
    pub csv_k: Option<String>,
    /// Write the result file of a workspace, slice or volume study (for the app's volume
    /// view) to FILE.json.
    #[arg(long, value_name = "FILE.json")]
    pub result: Option<String>,
    /// Draw the study's plot into this file (SVG, or PNG by its extension).
    #[arg(long)]
    pub plot: Option<String>,
    /// Report 0 seconds (the merge reports the sum of the shards' times otherwise).
    #[arg(long)]
    pub no_timings: bool,
}

/// The study's outputs of `m`, through its entry in [`crate::studies::STUDIES`].
fn render(m: &Merged, out: &Outputs) -> Result<()> {
    let study = crate::studies::find(&m.id.study);
    let refuse = |option: &str, what: &str| {
        Err(Error::invalid(
            option,
            format!("{what}; the parts are of '{}'", m.id.study),
        ))
    };
    if out.csv_k.is_some() && !study.is_some_and(|s| s.csv_k) {
        let csv_k = names(|s| s.csv_k);
        return refuse("--csv-k", &format!("is {csv_k}'s best-K table"));
    }
    if out.plot.is_some() && study.is_some_and(|s| !s.plot) {
        return refuse("--plot", &format!("{} draws no plot", m.id.study));
    }
    if out.result.is_some() && !study.is_some_and(|s| s.result_file) {
        return Err(Error::invalid(
            "--result",
            format!(
                "result files are for {} studies, the parts are of '{}'",
                names(|s| s.result_file),
                m.id.study
            ),
        ));
    }
    let Some(study) = study else {
        return Err(Error::invalid(
            "merge",
            format!(
                "the parts are of study '{}', which this ftarm cannot merge",
                m.id.study
            ),
        ));
    };
    (study.merged)(m, out)
}

/// The readable partial files of `--status DIR` (each unreadable one handed to `unreadable`);
/// an error naming `--status` when there are none.
pub fn status_parts(
    dir: &str,
    mut unreadable: impl FnMut(Error),
) -> Result<Vec<(String, Partial)>> {
    let mut parts = Vec::new();
    let paths = parts_in(dir).map_err(|e| Error::invalid("--status", e.to_string()))?;
    for path in paths {
        match Partial::read(&path) {
            Ok(p) => parts.push((path, p)),
            Err(e) => unreadable(e),
        }
    }
    if parts.is_empty() {
        return Err(Error::invalid(
            "--status",
            format!("no partial files (*.json) in '{dir}'"),
        ));
    }
    Ok(parts)
}

/// `--status DIR`: the readable parts, the unreadable files named.
fn status(dir: &str, out: &Outputs) -> Result<()> {
    let mut unreadable = Vec::new();
    let m = merge(status_parts(dir, |e| unreadable.push(e))?, true)?;
    for e in unreadable {
        outln!("unreadable: {}", e.spelled(&crate::args::flag));
    }
    outln!(
        "study {}: {} of {} shards done, {} missing",
        m.id.study,
        m.present.len(),
        m.count,
        m.missing.len()
    );
    outln!("done: {}", list(&m.present));
    outln!("missing: {}", list(&m.missing));
    outln!(
        "shard time: {:.2} s in all, {:.2} s the longest",
        m.seconds(),
        m.timings.iter().map(|t| t.1).fold(0.0, f64::max)
    );
    outln!("estimate so far:");
    let out = Outputs {
        csv_k: None,
        ..out.clone()
    };
    render(&m, &out)
}

/// Runs `ftarm merge`.
pub fn run(a: &MergeArgs) -> Result<()> {
    check_plot_path(a.plot.as_deref())?;
    let mut out = Outputs {
        json: a.json,
        csv: a.csv.clone(),
        plot: a.plot.clone(),
        result: a.result.clone(),
        csv_k: a.csv_k.clone(),
        seconds: 0.0,
    };
    ftarm::file::refuse_overwriting_inputs(
        &[
            ("--csv", a.csv.as_deref().unwrap_or_default()),
            ("--csv-k", a.csv_k.as_deref().unwrap_or_default()),
            ("--plot", a.plot.as_deref().unwrap_or_default()),
            ("--result", a.result.as_deref().unwrap_or_default()),
        ]
        .into_iter()
        .filter(|(_, p)| !p.is_empty())
        .collect::<Vec<_>>(),
        &a.parts.iter().map(String::as_str).collect::<Vec<_>>(),
    )?;
    if let Some(dir) = &a.status {
        return status(dir, &out);
    }
    let m = merge(read_parts(&a.parts)?, a.allow_partial)?;
    if !m.complete() {
        eprintln!(
            "warning: merged {} of {} shards; missing shards: {} (estimates from the shards present)",
            m.present.len(),
            m.count,
            list(&m.missing)
        );
    }
    if !a.no_timings {
        out.seconds = m.seconds();
    }
    render(&m, &out)
}
