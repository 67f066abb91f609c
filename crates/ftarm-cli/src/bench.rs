//! `ftarm bench`: throughput of the fast kernel (K, K > γ, measures + ∇K + ∇I), of the
//! reference path and of one eq. 8 stepper step, in operations per second.

use crate::out::outln;
use ftarm::analysis::Control;
use ftarm::analysis::self_motion_manifold::{ManifoldConfig, trace_manifold};
use std::hint::black_box;
use std::time::{Duration, Instant};

use clap::Args;
use serde::Serialize;

use ftarm::error::{Error, Result};
use ftarm::kernel::FaultKernel;
use ftarm::kernel::batch::{k_batch, k_batch_parallel};
use ftarm::model::robot::Robot;
use ftarm::reference::kinematics::Kinematics;
use ftarm::reference::measures::analyze;
use ftarm::workload;

use crate::args::{finite_f64, print_json};

/// Arguments of `ftarm bench`.
#[derive(Debug, Args)]
pub struct BenchArgs {
    /// A preset (pa10, modified, optimized, panda, iiwa7, …), a robot JSON file or a URDF file.
    #[arg(long, default_value = "optimized")]
    pub robot: String,
    /// The chain of a URDF robot.
    #[command(flatten)]
    pub chain: crate::args::ChainArgs,
    /// Number of uniform random configurations in [−π, π)ⁿ.
    #[arg(long, default_value_t = 100_000)]
    pub configurations: usize,
    /// Seed of the random configurations.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Threads for `k_eval_all_threads` (default: every core).
    #[arg(long)]
    pub threads: Option<usize>,
    /// Read the configurations instead (text: one per line, n angles in radians separated by
    /// spaces or commas; `#` starts a comment).
    #[arg(long)]
    pub input: Option<String>,
    /// Write K of every configuration to this file, one per line (for cross-checks).
    #[arg(long)]
    pub k_out: Option<String>,
    /// γ of the threshold test K > γ.
    #[arg(long, default_value = "0.2", value_parser = finite_f64)]
    pub gamma: f64,
    /// Least time spent timing each operation, seconds.
    #[arg(long, default_value = "0.5", value_parser = finite_f64)]
    pub min_time: f64,
    /// Clock for the single-thread figures: `wall`, or `cpu` (this thread's CPU time from
    /// /proc/thread-self/stat, 10 ms ticks; steadier on a loaded machine). The all-threads
    /// figure always uses wall time.
    #[arg(long, default_value = "wall", value_parser = ["wall", "cpu"])]
    pub clock: String,
    /// Print one JSON object instead of text.
    #[arg(long)]
    pub json: bool,
}

#[derive(Debug, Serialize)]
struct BenchReport {
    robot: String,
    /// The robot's length scale L, m (K and `mean_k` are in its units).
    length_scale: f64,
    configurations: usize,
    threads: usize,
    /// `wall` or `cpu` (single-thread figures).
    clock: String,
    seed: Option<u64>,
    gamma: f64,
    /// Operations per second.
    k_eval_single: f64,
    k_eval_all_threads: f64,
    threshold_single: f64,
    grad_single: f64,
    stepper_step_single: f64,
    /// The reference `measures::analyze` (FK + J + n + 1 SVDs), single thread.
    reference_k_single: f64,
    /// One trace of the whole self-motion manifold through the robot's home configuration
    /// (`ftarm manifold`, default resolution), milliseconds, single thread.
    manifold_trace_ms: f64,
    /// Points on that trace.
    manifold_points: usize,
    /// Fraction of configurations with K > γ.
    fraction_above_gamma: f64,
    /// fσm that took the exact-SVD fallback, per configuration.
    fallbacks_per_configuration: f64,
    mean_k: f64,
}

/// This thread's CPU time (user + system) in seconds, from /proc/thread-self/stat.
fn thread_cpu_seconds() -> Option<f64> {
    let stat = std::fs::read_to_string("/proc/thread-self/stat").ok()?;
    let after = stat.rsplit_once(')')?.1;
    let fields: Vec<&str> = after.split_whitespace().collect();
    let ticks: f64 = fields.get(11)?.parse::<f64>().ok()? + fields.get(12)?.parse::<f64>().ok()?;
    // USER_HZ is 100 on Linux.
    Some(ticks / 100.0)
}

/// Which clock [`rate`] reads.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Clock {
    Wall,
    Cpu,
}

impl Clock {
    fn now(self, start: Instant) -> f64 {
        match self {
            Self::Wall => start.elapsed().as_secs_f64(),
            Self::Cpu => thread_cpu_seconds().unwrap_or_else(|| start.elapsed().as_secs_f64()),
        }
    }
}

/// Calls `pass` (which processes `per_pass` operations) until `min_time` has elapsed on
/// `clock`; returns operations per second.
fn rate(per_pass: usize, min_time: Duration, clock: Clock, mut pass: impl FnMut()) -> f64 {
    pass(); // warm-up
    let origin = Instant::now();
    let t0 = clock.now(origin);
    let mut passes = 0usize;
    let mut spent = 0.0;
    while passes == 0 || spent < min_time.as_secs_f64() {
        pass();
        passes += 1;
        spent = clock.now(origin) - t0;
    }
    (passes * per_pass) as f64 / spent.max(1e-9)
}

fn read_configurations(path: &str, n: usize) -> Result<Vec<f64>> {
    // 64 MiB: 10⁶ configurations of 7 angles with full digits.
    let text = ftarm::file::read_limited(path, "configurations", 64 << 20)
        .map_err(|e| Error::invalid("--input", e.to_string()))?;
    let mut out = Vec::new();
    for (i, line) in text.lines().enumerate() {
        let line = line.split('#').next().unwrap_or("").trim();
        if line.is_empty() {
            continue;
        }
        let at = || format!("{path}:{}", i + 1);
        let mut count = 0;
        for tok in line
            .split(|c: char| c == ',' || c.is_whitespace())
            .filter(|t| !t.is_empty())
        {
            let x: f64 = tok
                .parse()
                .map_err(|_| Error::invalid(at(), format!("'{tok}' is not a number")))?;
            if !x.is_finite() {
                return Err(Error::invalid(at(), format!("'{tok}' is not finite")));
            }
            out.push(x);
            count += 1;
        }
        if count != n {
            return Err(Error::invalid(
                at(),
                format!("expected {n} angles, got {count}"),
            ));
        }
    }
    if out.is_empty() {
        return Err(Error::invalid(path, "no configurations"));
    }
    Ok(out)
}

/// Steps per second of [`Stepper::step`](ftarm::stepper::Stepper::step) on the shared
/// stepper workload ([`workload::stepper_steps`]); the steppers are built outside the timed
/// region.
fn stepper_rate(robot: &Robot, thetas: &[f64], min_time: Duration, clock: Clock) -> f64 {
    let origin = Instant::now();
    let mut steps = 0usize;
    let mut spent = 0.0;
    while spent < min_time.as_secs_f64() || steps == 0 {
        let mut steppers = workload::steppers(robot, thetas);
        let t0 = clock.now(origin);
        let taken = workload::run_steps(&mut steppers);
        spent += clock.now(origin) - t0;
        if taken == 0 {
            return 0.0;
        }
        steps += taken;
    }
    steps as f64 / spent.max(1e-9)
}

/// The checked inputs of a run.
pub struct Setup {
    robot: Robot,
    /// The configurations, n angles each.
    thetas: Vec<f64>,
    threads: usize,
    pool: rayon::ThreadPool,
    min_time: Duration,
    clock: Clock,
}

/// Loads the robot and the configurations, starts the `--threads` pool and picks the clock.
pub fn setup(a: &BenchArgs) -> Result<Setup> {
    let robot = a.chain.load(&a.robot)?;
    let n = robot.dof();
    if !(a.min_time > 0.0 && a.min_time <= 600.0) {
        return Err(Error::invalid("--min-time", "must be in (0, 600] seconds"));
    }
    let thetas = match &a.input {
        Some(path) => read_configurations(path, n)?,
        None => {
            if a.configurations == 0 || a.configurations > 10_000_000 {
                return Err(Error::invalid(
                    "--configurations",
                    "must be in 1..=10000000",
                ));
            }
            workload::random_configurations(n, a.configurations, a.seed)
        }
    };
    let threads = a
        .threads
        .unwrap_or_else(|| std::thread::available_parallelism().map_or(1, usize::from));
    if threads == 0 || threads > 1024 {
        return Err(Error::invalid("--threads", "must be in 1..=1024"));
    }
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .map_err(|e| Error::invalid("--threads", e.to_string()))?;
    let clock = if a.clock == "cpu" && thread_cpu_seconds().is_some() {
        Clock::Cpu
    } else {
        Clock::Wall
    };
    Ok(Setup {
        robot,
        thetas,
        threads,
        pool,
        min_time: Duration::from_secs_f64(a.min_time),
        clock,
    })
}

/// Times every operation; returns the report and K of every configuration.
fn measure(a: &BenchArgs, s: &Setup) -> (BenchReport, Vec<f64>) {
    let (robot, thetas, min_time, clock) = (&s.robot, &s.thetas, s.min_time, s.clock);
    let n = robot.dof();
    let count = thetas.len() / n;
    let kernel = FaultKernel::new(robot);
    let mut ks = vec![0.0; count];

    let k_eval_single = rate(count, min_time, clock, || {
        k_batch(&kernel, black_box(thetas), &mut ks);
    });
    let mut ks_par = vec![0.0; count];
    let k_eval_all_threads = rate(count, min_time, Clock::Wall, || {
        s.pool
            .install(|| k_batch_parallel(&kernel, black_box(thetas), &mut ks_par));
    });
    let mut above = 0usize;
    let threshold_single = rate(count, min_time, clock, || {
        above = thetas
            .chunks_exact(n)
            .filter(|t| kernel.k_exceeds(black_box(t), a.gamma))
            .count();
    });
    let grad_single = rate(count, min_time, clock, || {
        for t in thetas.chunks_exact(n) {
            black_box(kernel.analyze(black_box(t)));
        }
    });
    let reference_subset = &thetas[..n * count.min(20_000)];
    let reference_k_single = rate(reference_subset.len() / n, min_time, clock, || {
        for t in reference_subset.chunks_exact(n) {
            black_box(
                analyze(&Kinematics::new(robot, black_box(t)).jacobian())
                    .measures
                    .k,
            );
        }
    });
    let stepper_step_single = stepper_rate(robot, thetas, min_time, clock);
    let manifold_config = ManifoldConfig::default();
    let trace = || trace_manifold(robot, robot.home(), &manifold_config, Control::silent());
    let manifold_points = trace().map_or(0, |m| m.components[0].points.len());
    let manifold_trace_ms = 1e3
        / rate(1, min_time, clock, || {
            black_box(trace().is_ok());
        });
    let fallbacks: u64 = thetas
        .chunks_exact(n)
        .map(|t| u64::from(kernel.failure_values(t).fallbacks))
        .sum();
    let report = BenchReport {
        robot: robot.name().to_owned(),
        length_scale: robot.length_scale(),
        configurations: count,
        threads: s.threads,
        clock: if clock == Clock::Cpu { "cpu" } else { "wall" }.to_owned(),
        seed: a.input.is_none().then_some(a.seed),
        gamma: a.gamma,
        k_eval_single,
        k_eval_all_threads,
        threshold_single,
        grad_single,
        stepper_step_single,
        reference_k_single,
        manifold_trace_ms,
        manifold_points,
        fraction_above_gamma: above as f64 / count as f64,
        fallbacks_per_configuration: fallbacks as f64 / count as f64,
        mean_k: ks.iter().sum::<f64>() / count as f64,
    };
    (report, ks)
}

/// The text report: operations per second and µs per operation.
fn print_text(report: &BenchReport) -> Result<()> {
    let us = |ops: f64| 1e6 / ops;
    outln!(
        "ftarm bench: {} ({} configurations, {} threads; length scale L = {} m)",
        report.robot,
        report.configurations,
        report.threads,
        report.length_scale
    );
    let rows = [
        ("K (fast, 1 thread)", report.k_eval_single),
        ("K (fast, all threads)", report.k_eval_all_threads),
        ("K > γ (fast, 1 thread)", report.threshold_single),
        ("measures + ∇K + ∇I (fast, 1 thread)", report.grad_single),
        ("stepper step (1 thread)", report.stepper_step_single),
        ("K (reference SVD, 1 thread)", report.reference_k_single),
    ];
    for (name, ops) in rows {
        outln!("{name:<38} {ops:>14.0} /s {:>10.3} µs", us(ops));
    }
    outln!(
        "{:<38} {:>14} pt {:>10.3} ms",
        "self-motion manifold trace (1 thread)",
        report.manifold_points,
        report.manifold_trace_ms
    );
    outln!(
        "speed-up of the fast K over the reference: {:.1}×; fallbacks per configuration: {:.4}",
        report.k_eval_single / report.reference_k_single,
        report.fallbacks_per_configuration
    );
    Ok(())
}

/// Runs `ftarm bench`.
pub fn run(a: &BenchArgs) -> Result<()> {
    let setup = setup(a)?;
    let (report, ks) = measure(a, &setup);
    if let Some(path) = &a.k_out {
        let text: String = ks.iter().map(|k| format!("{k:.17e}\n")).collect();
        crate::progress::write_file("--k-out", path, &text)?;
    }
    if a.json {
        return print_json(&report);
    }
    print_text(&report)?;
    Ok(())
}
