//! Benchmarks of task survival (`cargo bench -p ftarm --bench survival`): the survival map of
//! a 7-joint arm (the paper's Table III arm) on a 200-sample pose path with 7 × 200 failures
//! (the pseudo-inverse plan), and the optimal plan's dynamic programme with 64 self-motion
//! points per sample, both on every core. Figures in docs/benchmarks.md. Under `cargo test`
//! (no `--bench`) each runs once on a 20-sample path, as a smoke test.

use std::time::Duration;

use criterion::{Criterion, criterion_group, criterion_main};
use nalgebra::Vector3;

use ftarm::analysis::Control;
use ftarm::analysis::survival::{Plan, SurvivalConfig, survival};
use ftarm::model::presets::preset;
use ftarm::solvers::task_path::TaskPath;
use ftarm::task_space::TaskSpace;

/// 200 samples when benchmarking, 20 as a smoke test.
fn samples() -> usize {
    if std::env::args().any(|a| a == "--bench") {
        200
    } else {
        20
    }
}

fn config(plans: Vec<Plan>) -> (ftarm::Robot, SurvivalConfig) {
    let robot = preset("optimized").expect("the Table III arm");
    let home = robot.home().to_vec();
    let path = TaskPath::line(
        &robot,
        TaskSpace::Pose,
        &home,
        Vector3::new(0.0, 0.6, -0.3),
        2.0,
        samples(),
    )
    .expect("a line");
    let mut c = SurvivalConfig::new(path, home, None);
    c.plans = plans;
    (robot, c)
}

fn map(c: &mut Criterion) {
    let (robot, config) = config(vec![Plan::Pinv]);
    let mut g = c.benchmark_group("survival");
    g.sample_size(10).measurement_time(Duration::from_secs(30));
    g.bench_function(
        "Table III arm, pose line, 200 samples, 7 x 200 failures",
        |b| {
            b.iter(|| survival(robot.clone(), config.clone(), Control::silent()).expect("run"));
        },
    );
    g.finish();
}

fn optimal(c: &mut Criterion) {
    let (robot, config) = config(vec![Plan::Pinv, Plan::Optimal]);
    let mut g = c.benchmark_group("survival");
    g.sample_size(10).measurement_time(Duration::from_secs(60));
    g.bench_function(
        "Table III arm, pose line, 200 samples, optimal plan, 64 points per sample",
        |b| {
            b.iter(|| survival(robot.clone(), config.clone(), Control::silent()).expect("run"));
        },
    );
    g.finish();
}

criterion_group!(benches, map, optimal);
criterion_main!(benches);
