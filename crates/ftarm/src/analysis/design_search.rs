//! §III's design search on the modified arm of Table II (a2 = a4 = a, d7):
//!
//! 1. the mean σave (eq. 6) over uniform random configurations for a ∈ {1, 2, 3} and d7 from 0
//!    to 100 % of a in 10 % steps, next to σave of eq. 5's Jacobian;
//! 2. for a = 2 and d7 = 0 … 2, the best K and ρK + I found by [`super::optimize`].

use std::fmt::Write as _;

use nalgebra::Matrix6xX;
use std::ops::Range;

use serde::{Deserialize, Serialize};

use super::optimize::{Candidate, OptimizeConfig, optimize};
use super::{AnalysisError, Control, in_range, par_map, rng_for};
use crate::error::{Error, Result};
use crate::job::Job;
use crate::kernel::{Chain, ChainEval, SigmaAveLanes};
use crate::linalg::lanes::LANES;
use crate::model::presets::preset;
use crate::model::robot::Robot;
use crate::reference::measures::analyze;
use crate::solvers::sampling::uniform_config;

/// The most random configurations of the σave table (eq. 6), per (a, d7) cell.
pub const MAX_DESIGN_CONFIGS: usize = 1_000_000_000;

/// Eq. 5: the nearly optimally fault-tolerant 6×7 Jacobian the design is compared with.
pub const EQ5_JACOBIAN: [[f64; 7]; 6] = [
    [1.0, 0.43, 0.75, -0.54, 0.14, 0.33, -0.38],
    [0.0, -0.60, 0.65, 0.46, -0.79, -0.19, -0.81],
    [0.0, -0.67, -0.14, -0.70, 0.60, -0.93, -0.46],
    [0.0, 0.77, 0.15, 0.84, 0.58, -0.69, -0.43],
    [1.0, -0.15, -0.36, 0.33, -0.42, -0.72, 0.59],
    [0.0, 0.62, -0.92, -0.43, -0.69, -0.10, -0.68],
];

/// σave (eq. 6) of eq. 5's Jacobian (1.52702).
pub fn eq5_sigma_ave() -> f64 {
    let j = Matrix6xX::from_fn(7, |r, c| EQ5_JACOBIAN[r][c]);
    analyze(&j).measures.sigma_ave
}

/// The arm of Table II with a2 = a4 = `a` and d7 = `d7` (metres).
pub fn modified_arm(a: f64, d7: f64) -> Result<Robot> {
    let mut spec = preset("modified")
        .map(|r| r.spec().clone())
        .ok_or_else(|| Error::invalid("modified", "the preset is missing"))?;
    spec.joints[1].a = a;
    spec.joints[3].a = a;
    spec.joints[6].d = d7;
    spec.name = format!("Table II, a = {a}, d7 = {d7}");
    spec.home_deg = None;
    Robot::new(spec)
}

/// Refuses a = a2 = a4 outside (0, 100] m.
fn check_a(what: &str, a: f64, why: &str) -> Result<()> {
    if a > 0.0 && a <= 100.0 {
        Ok(())
    } else {
        Err(Error::invalid(what, why))
    }
}

/// Parameters of step 1 ([`sigma_ave`], [`SigmaAveJob`]): the robots (a, d7 = fraction·a).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SigmaAveConfig {
    /// a2 = a4 = a, m (the paper: 1, 2, 3).
    pub a_values: Vec<f64>,
    /// d7 as fractions of a (the paper: 0 to 1 in steps of 0.1).
    pub fractions: Vec<f64>,
    /// Uniform random configurations per robot (the paper: 1 000 000).
    pub configs: usize,
    /// Seed.
    pub seed: u64,
}

impl Default for SigmaAveConfig {
    fn default() -> Self {
        Self {
            a_values: vec![1.0, 2.0, 3.0],
            fractions: (0..=10).map(|i| f64::from(i) / 10.0).collect(),
            configs: 100_000,
            seed: 1,
        }
    }
}

impl SigmaAveConfig {
    /// Checks: at least one a, every a in (0, 100] m, at least one finite d7 fraction, at
    /// least 2 configurations (for the standard error) and at most [`MAX_DESIGN_CONFIGS`].
    pub fn check(&self) -> Result<()> {
        if self.a_values.is_empty() {
            return Err(Error::invalid("a_values", "no values given"));
        }
        for &a in &self.a_values {
            check_a("a_values", a, "every a must lie in (0, 100] m")?;
        }
        if self.fractions.is_empty() {
            return Err(Error::invalid("fractions", "no values given"));
        }
        if self.fractions.iter().any(|f| !f.is_finite()) {
            return Err(Error::invalid(
                "fractions",
                "every d7 fraction must be a finite number",
            ));
        }
        in_range("configs", self.configs, 2, MAX_DESIGN_CONFIGS)
    }
}

/// Parameters of step 2 ([`best_k_search`]): d7 from 0 to `d7_max` in steps of `d7_step`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BestKConfig {
    /// a2 = a4 = a, m (the paper: 2).
    pub a: f64,
    /// Largest d7, m.
    pub d7_max: f64,
    /// Step of d7, m.
    pub d7_step: f64,
    /// The search at each d7 (its seed offset by the row index).
    pub optimize: OptimizeConfig,
}

impl Default for BestKConfig {
    fn default() -> Self {
        Self {
            a: 2.0,
            d7_max: 2.0,
            d7_step: 0.1,
            optimize: OptimizeConfig {
                starts: 32,
                refine: 64,
                ..OptimizeConfig::default()
            },
        }
    }
}

impl BestKConfig {
    /// Checks: a in (0, 100] m, d7 step > 0, largest d7 ≥ 0, at most 10 000 values of d7,
    /// and [`OptimizeConfig::check`].
    pub fn check(&self) -> Result<()> {
        check_a("a", self.a, "must lie in (0, 100] m")?;
        if self.d7_max.is_nan() || self.d7_max < 0.0 {
            return Err(Error::invalid("d7_max", "must be ≥ 0"));
        }
        if self.d7_step.is_nan() || self.d7_step <= 0.0 || self.d7_max / self.d7_step > 10_000.0 {
            return Err(Error::invalid(
                "d7_step",
                "must be > 0 and give at most 10 000 values of d7 up to d7_max",
            ));
        }
        self.optimize.check()
    }

    /// The values of d7: multiples of `d7_step` from 0 to `d7_max`, rounded to 1 µm.
    pub fn d7s(&self) -> Vec<f64> {
        let steps = (self.d7_max / self.d7_step + 1e-9).floor() as usize;
        (0..=steps)
            .map(|i| ((i as f64 * self.d7_step) * 1e6).round() / 1e6)
            .collect()
    }
}

/// One row of the σave table.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SigmaAveRow {
    /// a2 = a4 = a, m.
    pub a: f64,
    /// d7 as a fraction of a.
    pub fraction: f64,
    /// d7, m.
    pub d7: f64,
    /// Mean σave over the configurations.
    pub mean: f64,
    /// Its standard error.
    pub se: f64,
    /// |mean − σave(eq. 5)|.
    pub distance: f64,
}

/// The σave table of step 1.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SigmaAveTable {
    /// Configurations per robot (the same for every robot, as in the paper).
    pub configs: usize,
    /// σave of eq. 5.
    pub eq5: f64,
    /// Rows, a-major.
    pub rows: Vec<SigmaAveRow>,
    /// Index of the row closest to eq. 5.
    pub closest: usize,
}

impl SigmaAveTable {
    /// The rows as CSV: a, d7/a, d7, mean σave, its standard error, |mean − σave(eq. 5)|.
    pub fn to_csv(&self) -> String {
        let mut s = String::from("a,fraction,d7,mean_sigma_ave,se,abs_diff_eq5\n");
        for r in &self.rows {
            let _ = writeln!(
                s,
                "{},{},{},{:.6},{:.6},{:.6}",
                r.a, r.fraction, r.d7, r.mean, r.se, r.distance
            );
        }
        s
    }
}

/// Configurations per unit of work (fixed, so sums are reduced in the same order however the
/// table is computed).
pub const CHUNK: usize = 128;

/// Step 1 as a resumable [`Job`]: one unit is [`CHUNK`] configurations, each evaluated on every
/// robot of the table, so every row refines together and [`SigmaAveJob::table`] is a valid
/// (coarser) table at any time.
#[derive(Debug)]
pub struct SigmaAveJob {
    robots: Vec<(f64, f64, Chain)>,
    base: Robot,
    configs: usize,
    seed: u64,
    /// Per robot: Σ σave and Σ σave² over the configurations done.
    sums: Vec<(f64, f64)>,
    chunks_done: usize,
    /// Configurations in the chunks added.
    configs_added: usize,
}

impl SigmaAveJob {
    /// The table for every (a, d7 = fraction·a) over `configs` uniform configurations.
    pub fn new(
        a_values: &[f64],
        fractions: &[f64],
        configs: usize,
        seed: u64,
    ) -> std::result::Result<Self, AnalysisError> {
        Self::with_config(&SigmaAveConfig {
            a_values: a_values.to_vec(),
            fractions: fractions.to_vec(),
            configs,
            seed,
        })
    }

    /// The table of `config`, refused by [`SigmaAveConfig::check`].
    pub fn with_config(config: &SigmaAveConfig) -> std::result::Result<Self, AnalysisError> {
        config.check()?;
        let mut robots: Vec<(f64, f64, Chain)> = Vec::new();
        for &a in &config.a_values {
            for &f in &config.fractions {
                robots.push((a, f, Chain::new(&modified_arm(a, f * a)?)));
            }
        }
        Ok(Self {
            sums: vec![(0.0, 0.0); robots.len()],
            robots,
            base: modified_arm(2.0, 1.0)?,
            configs: config.configs,
            seed: config.seed,
            chunks_done: 0,
            configs_added: 0,
        })
    }

    /// Σ σave and Σ σave² of every robot over the configurations of chunk `c`.
    fn chunk_sums(&self, c: usize) -> Vec<(f64, f64)> {
        let thetas: Vec<Vec<f64>> = (c * CHUNK..((c + 1) * CHUNK).min(self.configs))
            .map(|i| uniform_config(&self.base, &mut rng_for(self.seed, 0x51A7, i as u64)))
            .collect();
        let mut sums = vec![(0.0_f64, 0.0_f64); self.robots.len()];
        // One evaluation buffer for the chunk (a fresh `ChainEval` is 3 KiB to zero); eight
        // configurations of a robot at a time share the eigenvalue solve, one per SIMD lane.
        let mut eval = ChainEval::default();
        let mut lanes = SigmaAveLanes::new();
        for (s, (_, _, chain)) in sums.iter_mut().zip(&self.robots) {
            for block in thetas.chunks(LANES) {
                for theta in block {
                    chain.evaluate_into(theta, &mut eval);
                    lanes.push(&eval.columns[..eval.n]);
                }
                for &x in &lanes.finish()[..block.len()] {
                    s.0 += x;
                    s.1 += x * x;
                }
            }
        }
        sums
    }

    /// Adds the sums of chunk `c`.
    fn add(&mut self, c: usize, sums: &[(f64, f64)]) {
        for (t, s) in self.sums.iter_mut().zip(sums) {
            t.0 += s.0;
            t.1 += s.1;
        }
        self.chunks_done += 1;
        self.configs_added += ((c + 1) * CHUNK).min(self.configs) - c * CHUNK;
    }

    /// Configurations evaluated so far.
    pub fn configs_done(&self) -> usize {
        self.configs_added
    }

    /// The table over the configurations done so far.
    pub fn table(&self) -> SigmaAveTable {
        let eq5 = eq5_sigma_ave();
        let n = self.configs_done();
        let nf = n.max(1) as f64;
        let rows: Vec<SigmaAveRow> = self
            .robots
            .iter()
            .zip(&self.sums)
            .map(|(&(a, f, _), &(s, s2))| {
                let mean = s / nf;
                let var = ((s2 / nf - mean * mean) * nf / (nf - 1.0).max(1.0)).max(0.0);
                SigmaAveRow {
                    a,
                    fraction: f,
                    d7: f * a,
                    mean,
                    se: (var / nf).sqrt(),
                    distance: (mean - eq5).abs(),
                }
            })
            .collect();
        let closest = rows
            .iter()
            .enumerate()
            .min_by(|x, y| x.1.distance.total_cmp(&y.1.distance))
            .map_or(0, |(i, _)| i);
        SigmaAveTable {
            configs: n,
            eq5,
            rows,
            closest,
        }
    }
}

impl Job for SigmaAveJob {
    fn total(&self) -> usize {
        self.configs.div_ceil(CHUNK)
    }

    fn done(&self) -> usize {
        self.chunks_done
    }

    fn step(&mut self) -> bool {
        if self.chunks_done < self.total() {
            let s = self.chunk_sums(self.chunks_done);
            self.add(self.chunks_done, &s);
        }
        !self.finished()
    }
}

/// Step 1: mean σave for every (a, d7 = fraction·a) over `configs` uniform configurations;
/// see [`sigma_ave`].
pub fn sigma_ave_table(
    a_values: &[f64],
    fractions: &[f64],
    configs: usize,
    seed: u64,
    control: Control<'_>,
) -> std::result::Result<SigmaAveTable, AnalysisError> {
    sigma_ave(
        &SigmaAveConfig {
            a_values: a_values.to_vec(),
            fractions: fractions.to_vec(),
            configs,
            seed,
        },
        control,
    )
}

/// Step 1 for `config`: the chunks of a [`SigmaAveJob`] computed in parallel and summed in
/// order.
pub fn sigma_ave(
    config: &SigmaAveConfig,
    control: Control<'_>,
) -> std::result::Result<SigmaAveTable, AnalysisError> {
    let mut job = SigmaAveJob::with_config(config)?;
    let partial = par_map(job.total(), control, |c| job.chunk_sums(c))?;
    for (c, p) in partial.iter().enumerate() {
        job.add(c, p);
    }
    Ok(job.table())
}

/// One row of step 2.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct D7Row {
    /// d7, m.
    pub d7: f64,
    /// Best K among the stepper's end points (the paper's selection).
    pub stepper_best_k: Candidate,
    /// Best ρK + I among the stepper's end points.
    pub stepper_best_objective: Candidate,
    /// Best K after the max-min refinement.
    pub refined_best_k: Candidate,
}

/// Step 2 for `config`: [`best_k_per_d7`] over [`BestKConfig::d7s`].
pub fn best_k_search(
    config: &BestKConfig,
    control: Control<'_>,
) -> std::result::Result<Vec<D7Row>, AnalysisError> {
    config.check()?;
    best_k_per_d7(config.a, &config.d7s(), &config.optimize, control)
}

/// Step 2: [`optimize`] on the arm a2 = a4 = `a` for every d7 in `d7s`.
pub fn best_k_per_d7(
    a: f64,
    d7s: &[f64],
    config: &OptimizeConfig,
    control: Control<'_>,
) -> std::result::Result<Vec<D7Row>, AnalysisError> {
    check_a("a", a, "must lie in (0, 100] m")?;
    config.check()?;
    let mut rows = Vec::with_capacity(d7s.len());
    for r in 0..d7s.len() {
        rows.push(best_k_row(a, d7s, r, config, control)?);
    }
    Ok(rows)
}

/// Row `r` of step 2: [`optimize`] on the arm a2 = a4 = `a`, d7 = `d7s[r]`, seeded by the
/// seed plus `r`.
fn best_k_row(
    a: f64,
    d7s: &[f64],
    r: usize,
    config: &OptimizeConfig,
    control: Control<'_>,
) -> std::result::Result<D7Row, AnalysisError> {
    let d7 = d7s[r];
    let robot = modified_arm(a, d7)?;
    let cfg = OptimizeConfig {
        seed: config.seed.wrapping_add(r as u64),
        ..config.clone()
    };
    let inner = |done: usize, total: usize| {
        (control.progress)(r * total + done, d7s.len() * total);
    };
    let res = optimize(
        &robot,
        &cfg,
        Control {
            progress: &inner,
            cancel: control.cancel,
        },
    )?;
    Ok(D7Row {
        d7,
        stepper_best_k: res.stepper_best_k,
        stepper_best_objective: res.stepper_best_objective,
        refined_best_k: res.refined_best_k,
    })
}

/// The parts of a design search that run: step 1, step 2 or both.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DesignSearchConfig {
    /// Step 1, if run.
    pub sigma: Option<SigmaAveConfig>,
    /// Step 2, if run.
    pub best_k: Option<BestKConfig>,
}

/// One unit of a sharded design search: a chunk of [`CHUNK`] σave configurations (Σ σave and
/// Σ σave² per robot of the table) or one d7 row of step 2.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum DesignUnit {
    /// Sums of one chunk of step 1.
    SigmaChunk(Vec<(f64, f64)>),
    /// One row of step 2.
    BestK(D7Row),
}

impl DesignSearchConfig {
    fn chunks(&self) -> usize {
        self.sigma.as_ref().map_or(0, |c| c.configs.div_ceil(CHUNK))
    }

    fn d7s(&self) -> Vec<f64> {
        self.best_k.as_ref().map_or_else(Vec::new, BestKConfig::d7s)
    }

    /// Checks both parts.
    pub fn check(&self) -> Result<()> {
        if let Some(c) = &self.sigma {
            c.check()?;
        }
        if let Some(c) = &self.best_k {
            c.check()?;
        }
        Ok(())
    }

    /// Units: the chunks of step 1, then the rows of step 2.
    pub fn units(&self) -> usize {
        self.chunks() + self.d7s().len()
    }

    /// The units `range` (those of a shard, [`crate::study::shard`]): chunks seeded by their
    /// configurations' indices and rows by the seed plus the row, as in the single run.
    pub fn run_units(
        &self,
        range: Range<usize>,
        control: Control<'_>,
    ) -> std::result::Result<Vec<DesignUnit>, AnalysisError> {
        self.check()?;
        let chunks = self.chunks();
        let mut out = Vec::with_capacity(range.len());
        if let Some(c) = &self.sigma {
            let job = SigmaAveJob::with_config(c)?;
            let (lo, hi) = (range.start.min(chunks), range.end.min(chunks));
            let sums = par_map(hi - lo, control, |k| job.chunk_sums(lo + k))?;
            out.extend(sums.into_iter().map(DesignUnit::SigmaChunk));
        }
        if let Some(c) = &self.best_k {
            let d7s = c.d7s();
            for r in range.start.max(chunks)..range.end {
                let row = best_k_row(c.a, &d7s, r - chunks, &c.optimize, control)?;
                out.push(DesignUnit::BestK(row));
            }
        }
        Ok(out)
    }

    /// The σave table and the d7 rows of `units` (one per unit, `None` where not computed:
    /// the table then counts the configurations present and the rows are those present).
    pub fn result(
        &self,
        units: &[Option<DesignUnit>],
    ) -> Result<(Option<SigmaAveTable>, Option<Vec<D7Row>>)> {
        let bad = |k: usize| Error::invalid(format!("unit {k}"), "of the wrong part");
        let chunks = self.chunks();
        if units.len() != self.units() {
            return Err(Error::invalid(
                "units",
                "count does not match the configuration",
            ));
        }
        let table = match &self.sigma {
            Some(c) => {
                let mut job = SigmaAveJob::with_config(c)
                    .map_err(|e| Error::invalid("sigma", e.to_string()))?;
                for (k, u) in units[..chunks].iter().enumerate() {
                    match u {
                        Some(DesignUnit::SigmaChunk(s)) => job.add(k, s),
                        None => {}
                        Some(_) => return Err(bad(k)),
                    }
                }
                Some(job.table())
            }
            None => None,
        };
        let rows = match &self.best_k {
            Some(_) => {
                let mut rows = Vec::new();
                for (k, u) in units.iter().enumerate().skip(chunks) {
                    match u {
                        Some(DesignUnit::BestK(r)) => rows.push(r.clone()),
                        None => {}
                        Some(_) => return Err(bad(k)),
                    }
                }
                Some(rows)
            }
            None => None,
        };
        Ok((table, rows))
    }
}
