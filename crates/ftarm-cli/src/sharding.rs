//! `--shard I/N`, `--partial FILE.json` and `--no-timings` of every study: a shard runs its
//! block of the study's units ([`ftarm::study::shard`]) and writes them to a partial file
//! for `ftarm merge`; the outputs (`--json`, `--csv`, `--plot`) are the merge's.

use std::time::Instant;

use ftarm::analysis::{AnalysisError, Control};
use ftarm::error::{Error, Result};
use ftarm::study::shard::Shard;

use crate::args::RunOptions;
use crate::progress::with_progress;
use crate::studies::Rendered;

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
        Error::Invalid { why, .. } | Error::Io { why, .. } => why,
        Error::Field { why, .. } => why.spelled(&crate::args::flag),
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
    /// `--csv-k FILE` (design-search): the best-K-per-d7 table.
    pub csv_k: Option<String>,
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

/// Runs shard I of N of `study` into the partial file the options name (`Ok(true)`,
/// written atomically, so a killed shard leaves none, and said so on stderr), or nothing for
/// an ordinary run (`Ok(false)`).
pub fn run_shard<S: Rendered>(study: &S, run: &RunOptions, out: &Outputs) -> Result<bool> {
    let t0 = Instant::now();
    let Some((shard, path)) = run.shard.plan(out)? else {
        return Ok(false);
    };
    let units = study.units()?;
    let done = with_progress(S::LABEL, run.threads, |c| {
        study.run_units(shard.range(units), c)
    })?;
    let seconds = t0.elapsed().as_secs_f64();
    let threads = run.threads.unwrap_or_else(rayon::current_num_threads);
    let part = ftarm::study::partial_of(study, (shard, units), &done, seconds, threads)?;
    crate::progress::write_file("--partial", &path, &part.to_json())?;
    let r = shard.range(units);
    eprintln!(
        "shard {shard}: units {}..{} of {units} written to {path} ({seconds:.2} s)",
        r.start, r.end
    );
    Ok(true)
}

/// Runs `study` under `run`: shard I of N into its partial file (`Ok(None)`, [`run_shard`]),
/// or the whole study by `whole` (`Ok(Some(result))`, with `out.seconds` set).
pub fn run_study<S: Rendered>(
    study: &S,
    run: &RunOptions,
    out: &mut Outputs,
    whole: impl FnOnce(&S, Control<'_>) -> std::result::Result<S::Output, AnalysisError> + Send,
) -> Result<Option<S::Output>>
where
    S::Output: Send,
{
    let t0 = Instant::now();
    if run_shard(study, run, out)? {
        return Ok(None);
    }
    let res = with_progress(S::LABEL, run.threads, |c| whole(study, c))?;
    out.seconds = run.shard.seconds(t0);
    Ok(Some(res))
}

/// Writes the `--csv` (the study's CSV behind its `# ftarm-result` header) and `--result`
/// (the result file's JSON) of `out`, building the result file only when one is asked for.
pub fn write_result_outputs(
    out: &Outputs,
    file: impl FnOnce() -> Result<ftarm::study::result_file::ResultFile>,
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
