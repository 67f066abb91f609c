//! Criterion benchmarks of the reference path and the fast kernel on the same uniform random
//! configurations of the Table III arm, so speed-ups are ratios within one run:
//! `cargo bench --bench kernel`.

use std::hint::black_box;
use std::time::Duration;

use criterion::{BatchSize, Criterion, Throughput, criterion_group, criterion_main};
use ftarm::gradients::gradients;
use ftarm::kernel::FaultKernel;
use ftarm::kinematics::Kinematics;
use ftarm::measures::analyze;
use ftarm::presets::preset;
use ftarm::stepper::{Stepper, StepperConfig};
use rand::rngs::SmallRng;
use rand::{Rng, SeedableRng};

const CONFIGURATIONS: usize = 1000;

fn configurations() -> Vec<Vec<f64>> {
    let mut rng = SmallRng::seed_from_u64(1);
    (0..CONFIGURATIONS)
        .map(|_| {
            (0..7)
                .map(|_| rng.random_range(-std::f64::consts::PI..std::f64::consts::PI))
                .collect()
        })
        .collect()
}

fn kernel_benches(c: &mut Criterion) {
    let robot = preset("optimized").expect("the optimized preset");
    let kernel = FaultKernel::new(&robot);
    let thetas = configurations();
    let mut g = c.benchmark_group("per_configuration");
    g.throughput(Throughput::Elements(CONFIGURATIONS as u64));
    g.measurement_time(Duration::from_secs(3));
    g.sample_size(20);
    g.bench_function("reference_k", |b| {
        b.iter(|| {
            for t in &thetas {
                black_box(
                    analyze(&Kinematics::new(&robot, black_box(t)).jacobian())
                        .measures
                        .k,
                );
            }
        });
    });
    g.bench_function("reference_measures_and_gradients", |b| {
        b.iter(|| {
            for t in &thetas {
                let kin = Kinematics::new(&robot, black_box(t));
                let analysis = analyze(&kin.jacobian());
                black_box(gradients(&kin, &analysis));
            }
        });
    });
    g.bench_function("fast_k", |b| {
        b.iter(|| {
            for t in &thetas {
                black_box(kernel.k(black_box(t)));
            }
        });
    });
    g.bench_function("fast_threshold_k_above_0.2", |b| {
        b.iter(|| {
            for t in &thetas {
                black_box(kernel.k_exceeds(black_box(t), 0.2));
            }
        });
    });
    g.bench_function("fast_measures_and_gradients", |b| {
        b.iter(|| {
            for t in &thetas {
                black_box(kernel.analyze(black_box(t)));
            }
        });
    });
    g.finish();

    let mut s = c.benchmark_group("stepper");
    s.measurement_time(Duration::from_secs(3));
    s.sample_size(20);
    let stepper = Stepper::new(
        robot.clone(),
        robot.home().to_vec(),
        &[],
        StepperConfig::default(),
    )
    .expect("stepper at home");
    let start = Stepper::new(
        robot.clone(),
        thetas[0].clone(),
        &[],
        StepperConfig::default(),
    )
    .expect("stepper at a random configuration");
    s.bench_function("step_from_home", |b| {
        b.iter_batched(
            || stepper.clone(),
            |mut st| black_box(st.step()),
            BatchSize::SmallInput,
        );
    });
    s.bench_function("step_from_random", |b| {
        b.iter_batched(
            || start.clone(),
            |mut st| black_box(st.step()),
            BatchSize::SmallInput,
        );
    });
    s.finish();
}

criterion_group!(benches, kernel_benches);
criterion_main!(benches);
