//! Benchmarks of the failure-tolerant workspace study (`cargo bench -p ftarm --bench ftw`): the
//! planar 3R at 256² cells with 64 lock angles per joint (critical angles refined) on one
//! thread, and the cost per cell of a 7-joint position FTW (IK path) on a small grid, from
//! which docs/scale.md projects the 32³ grid. Figures in docs/benchmarks.md.

use std::time::Duration;

use criterion::{Criterion, criterion_group, criterion_main};
use ftarm::analysis::Control;
use ftarm::analysis::ftw::{FtwConfig, ftw, ftw_cells};
use ftarm::model::presets::preset;
use ftarm::task_space::TaskSpace;

fn one_thread<T: Send>(f: impl FnOnce() -> T + Send) -> T {
    rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .expect("a pool")
        .install(f)
}

fn planar(c: &mut Criterion) {
    let robot = preset("planar3r").expect("planar3r");
    let config = FtwConfig {
        resolution: 256,
        lock_samples: 64,
        ..FtwConfig::new(
            TaskSpace::Planar,
            vec![[-45.0, 45.0], [60.0, 150.0], [60.0, 150.0]],
        )
    };
    let mut g = c.benchmark_group("ftw");
    g.sample_size(10).measurement_time(Duration::from_secs(20));
    g.bench_function("planar3r 256x256, 64 lock angles, 1 thread", |b| {
        b.iter(|| one_thread(|| ftw(&robot, &config, Control::silent()).expect("run")));
    });
    g.finish();
}

fn position(c: &mut Criterion) {
    let robot = preset("iiwa7").expect("iiwa7");
    let limits = vec![
        [-30.0, 30.0],
        [-30.0, 30.0],
        [-30.0, 30.0],
        [-90.0, -30.0],
        [-30.0, 30.0],
        [30.0, 90.0],
        [-30.0, 30.0],
    ];
    let config = FtwConfig {
        resolution: 32,
        lock_samples: 32,
        ..FtwConfig::new(TaskSpace::Position, limits)
    };
    // 256 cells of the 32³ grid through its middle (the cells nearest the arm, most of
    // them inside W(A): the expensive ones).
    let n = 32 * 32;
    let mid = 16 * n + 8 * 32;
    let mut g = c.benchmark_group("ftw");
    g.sample_size(10).measurement_time(Duration::from_secs(30));
    g.bench_function(
        "iiwa7 position, 256 middle cells of 32^3, 32 lock angles, 1 thread",
        |b| {
            b.iter(|| {
                one_thread(|| {
                    ftw_cells(&robot, &config, mid..mid + 256, Control::silent()).expect("run")
                })
            });
        },
    );
    g.finish();
}

criterion_group!(benches, planar, position);
criterion_main!(benches);
