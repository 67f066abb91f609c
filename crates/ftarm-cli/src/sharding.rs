//! `--shard I/N`, `--partial FILE.json` and `--no-timings` of every study: a shard runs its
//! block of the study's units ([`ftarm::analysis::shard`]) and writes them to a partial file
//! for `ftarm merge`; the outputs (`--json`, `--csv`, `--plot`) are the merge's.

use std::ops::Range;
use std::time::Instant;

use serde::Serialize;

use ftarm::analysis::partial::{Partial, StudyId};
use ftarm::analysis::shard::Shard;
use ftarm::analysis::workspace::PoseOutcome;
use ftarm::analysis::{AnalysisError, Control};
use ftarm::error::{Error, Result};

use crate::args::RunOptions;
use crate::progress::with_progress;

/// The sharding options of a study.
#[derive(Debug, Clone, clap::Args)]
pub struct ShardArgs {
    /// Do shard I of N of the work (0 ≤ I < N, for example $SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT);
    /// needs --partial. The shards of a study use the single run's per-sample seeds, so
    /// `ftarm merge` of all N gives exactly the single run.
    #[arg(long, value_parser = parse_shard, requires = "partial", allow_hyphen_values = true)]
    pub shard: Option<Shard>,
    /// Write this shard's results (configuration, seed, robot, shard, per-unit results,
    /// timing) to FILE.json for `ftarm merge` instead of printing the study's outputs.
    #[arg(long, value_name = "FILE.json")]
    pub partial: Option<String>,
    /// Report 0 seconds in the outputs, so two runs (or a run and a merge) compare byte for byte.
    #[arg(long)]
    pub no_timings: bool,
}

fn parse_shard(s: &str) -> std::result::Result<Shard, String> {
    Shard::parse(s).map_err(|e| match e {
        Error::Invalid { why, .. } => why,
        Error::Io { why, .. } => why,
    })
}

/// What the outputs of a study (its run or its merge) go to.
#[derive(Debug, Clone, Default)]
pub struct Outputs {
    /// `--json`: print JSON instead of text.
    pub json: bool,
    /// `--csv FILE`.
    pub csv: Option<String>,
    /// `--plot FILE`.
    pub plot: Option<String>,
    /// `--result FILE.json` (workspace, slice and volume): the result file for the app.
    pub result: Option<String>,
    /// Seconds to report.
    pub seconds: f64,
}

impl ShardArgs {
    /// The shard to run and its partial file, or `None` for an ordinary run. A partial run
    /// refuses the outputs (`--json`, `--csv`, `--plot`, `--result`: they are the merge's).
    pub fn plan(&self, outputs: &Outputs) -> Result<Option<(Shard, String)>> {
        let Some(path) = &self.partial else {
            return Ok(None);
        };
        if outputs.json
            || outputs.csv.is_some()
            || outputs.plot.is_some()
            || outputs.result.is_some()
        {
            return Err(Error::invalid(
                "--partial",
                "a shard writes its partial file only: give --json, --csv, --plot and --result to `ftarm merge`",
            ));
        }
        Ok(Some((self.shard.unwrap_or(Shard::WHOLE), path.clone())))
    }

    /// Seconds since `t0`, or 0 with `--no-timings`.
    pub fn seconds(&self, t0: Instant) -> f64 {
        if self.no_timings {
            0.0
        } else {
            t0.elapsed().as_secs_f64()
        }
    }
}

/// Writes the partial file of `shard` (results `data` of its units out of `units`) to `path`
/// (atomically, so a killed shard leaves no partial file)
/// and says so on stderr; `part_seconds` are the seconds of each part of a study in parts.
pub fn write_partial<T: Serialize>(
    path: &str,
    id: StudyId,
    (shard, units): (Shard, usize),
    data: &[T],
    t0: Instant,
    threads: Option<usize>,
    part_seconds: Vec<f64>,
) -> Result<()> {
    let seconds = t0.elapsed().as_secs_f64();
    let threads = threads.unwrap_or_else(rayon::current_num_threads);
    let mut part = Partial::new(id, shard, units, data, seconds, threads)?;
    part.part_seconds = part_seconds;
    crate::progress::write_file("--partial", path, &part.to_json())?;
    let r = shard.range(units);
    eprintln!(
        "shard {shard}: units {}..{} of {units} written to {path} ({seconds:.2} s)",
        r.start, r.end
    );
    Ok(())
}

/// Writes the `--csv` (the study's CSV behind its `# ftarm-result` header) and `--result`
/// (the result file's JSON) of `out`, building the result file only when one is asked for.
pub fn write_result_outputs(
    out: &Outputs,
    file: impl FnOnce() -> Result<ftarm::analysis::result_file::ResultFile>,
) -> Result<()> {
    if out.csv.is_none() && out.result.is_none() {
        return Ok(());
    }
    let file = file()?;
    if let Some(path) = &out.csv {
        crate::progress::write_file("--csv", path, &file.to_csv())?;
    }
    if let Some(path) = &out.result {
        crate::progress::write_file("--result", path, &file.to_json())?;
    }
    Ok(())
}

/// Runs a study of independent poses (`slice`, `volume`) under `run`: shard I of N of its
/// `units` into the partial file `out` names (`Ok(None)`), or the whole study (`Ok(Some(r))`,
/// with `out.seconds` set). `id` identifies the run in the partial file.
pub fn run_pose_grid<R: Send>(
    study: &str,
    run: &RunOptions,
    out: &mut Outputs,
    id: impl FnOnce() -> Result<StudyId>,
    units: impl FnOnce() -> std::result::Result<usize, AnalysisError>,
    outcomes: impl FnOnce(
        Range<usize>,
        Control<'_>,
    ) -> std::result::Result<Vec<PoseOutcome>, AnalysisError>
    + Send,
    whole: impl FnOnce(Control<'_>) -> std::result::Result<R, AnalysisError> + Send,
) -> Result<Option<R>> {
    let t0 = Instant::now();
    if let Some((shard, path)) = run.shard.plan(out)? {
        let units = units().map_err(|e| Error::invalid(study, e.to_string()))?;
        let done = with_progress(study, run.threads, |c| outcomes(shard.range(units), c))?;
        write_partial(
            &path,
            id()?,
            (shard, units),
            &done,
            t0,
            run.threads,
            Vec::new(),
        )?;
        return Ok(None);
    }
    let r = with_progress(study, run.threads, whole)?;
    out.seconds = run.shard.seconds(t0);
    Ok(Some(r))
}
