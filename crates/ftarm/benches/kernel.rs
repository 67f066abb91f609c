//! Criterion benchmarks of the reference path and the fast kernel on the same uniform random
//! configurations of the Table III arm, so speed-ups are ratios within one run:
//! `cargo bench -p ftarm --bench kernel`.

use std::hint::black_box;
use std::time::Duration;

use criterion::{BatchSize, Criterion, Throughput, criterion_group, criterion_main};
use ftarm::kernel::analyze_with_runner_up;
use ftarm::kernel::{ChainEval, FaultKernel, SigmaAveLanes, analyze_ascent};
use ftarm::linalg::svd::Svd6;
use ftarm::model::presets::preset;
use ftarm::reference::gradients::gradients;
use ftarm::reference::kinematics::Kinematics;
use ftarm::reference::measures::analyze;
use ftarm::solvers::GramSolver;
use ftarm::spatial::pose_error::{error_norms, pose_error};
use ftarm::stepper::{StepOutcome, Stepper, StepperConfig};
use ftarm::workload::{self, random_configurations};
use nalgebra::{Dyn, Matrix6, OMatrix, U6};

const CONFIGURATIONS: usize = 1000;

fn configurations() -> Vec<Vec<f64>> {
    random_configurations(7, CONFIGURATIONS, 1)
        .chunks_exact(7)
        .map(<[f64]>::to_vec)
        .collect()
}

/// The Table III arm, its kernel and the shared configurations.
struct Setup {
    robot: ftarm::Robot,
    kernel: FaultKernel,
    thetas: Vec<Vec<f64>>,
}

fn setup() -> Setup {
    let robot = preset("optimized").expect("the optimized preset");
    let kernel = FaultKernel::new(&robot);
    Setup {
        robot,
        kernel,
        thetas: configurations(),
    }
}

/// Reference path against the fast kernel, per configuration.
fn per_configuration(c: &mut Criterion) {
    let Setup {
        robot,
        kernel,
        thetas,
    } = setup();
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
    sigma_ave_benches(&mut g, &kernel, &thetas);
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
}

/// σave (eq. 6) per configuration next to K: the design search's former path (nalgebra's
/// `symmetric_eigenvalues` of JJᵀ after an allocating FK) and the fast path, eight
/// configurations per SIMD batch with one reused `ChainEval` (the design search's loop).
fn sigma_ave_benches(
    g: &mut criterion::BenchmarkGroup<'_, criterion::measurement::WallTime>,
    kernel: &FaultKernel,
    thetas: &[Vec<f64>],
) {
    g.bench_function("nalgebra_sigma_ave", |b| {
        b.iter(|| {
            for t in thetas {
                let eval = kernel.evaluate(black_box(t));
                let mut m = Matrix6::<f64>::zeros();
                for c in &eval.columns[..eval.n] {
                    for r in 0..6 {
                        for s in 0..6 {
                            m[(r, s)] += c[r] * c[s];
                        }
                    }
                }
                let ev = m.symmetric_eigenvalues();
                black_box(ev.iter().map(|l| l.max(0.0).sqrt()).sum::<f64>() / 6.0);
            }
        });
    });
    g.bench_function("fast_sigma_ave_batched", |b| {
        let mut eval = ChainEval::default();
        let mut lanes = SigmaAveLanes::new();
        b.iter(|| {
            for block in thetas.chunks(8) {
                for t in block {
                    kernel.chain().evaluate_into(black_box(t), &mut eval);
                    lanes.push(&eval.columns[..eval.n]);
                }
                black_box(lanes.finish());
            }
        });
    });
}

/// One stepper step, from home, from a random start, on `ftarm bench`'s workload and in the
/// steady state.
fn stepper(c: &mut Criterion) {
    let Setup { robot, thetas, .. } = setup();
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
    // What `ftarm bench` and the app's `?kernelbench` time (`ftarm::workload::stepper_steps`).
    let fresh = workload::steppers(&robot, &random_configurations(7, CONFIGURATIONS, 1));
    let steps = workload::run_steps(&mut fresh.clone());
    s.throughput(Throughput::Elements(steps as u64));
    s.bench_function("bench_steps_per_step", |b| {
        b.iter_batched(
            || fresh.clone(),
            |mut st| workload::run_steps(&mut st),
            BatchSize::LargeInput,
        );
    });
    // Steady state: up to 60 steps from each of 50 random configurations (more rejected
    // line-search candidates per step than in the first five).
    let long: Vec<Stepper> = fresh[..50].to_vec();
    let long_steps: usize = {
        let mut st = long.clone();
        st.iter_mut()
            .map(|s| {
                ((0..60)
                    .take_while(|_| matches!(s.step(), StepOutcome::Moved { .. }))
                    .count()
                    + 1)
                .min(60)
            })
            .sum()
    };
    s.throughput(Throughput::Elements(long_steps as u64));
    s.bench_function("run_60_steps_per_step", |b| {
        b.iter_batched(
            || long.clone(),
            |mut st| {
                for stepper in &mut st {
                    for _ in 0..60 {
                        if matches!(black_box(stepper.step()), StepOutcome::Finished(_)) {
                            break;
                        }
                    }
                }
            },
            BatchSize::LargeInput,
        );
    });
    s.finish();
}

/// The parts of one step (per call), for the breakdown in docs/benchmarks.md.
fn stepper_parts(c: &mut Criterion) {
    let Setup { kernel, thetas, .. } = setup();
    let mut p = c.benchmark_group("stepper_parts");
    p.throughput(Throughput::Elements(CONFIGURATIONS as u64));
    p.measurement_time(Duration::from_secs(2));
    p.sample_size(20);
    let chain = kernel.chain();
    let evals: Vec<ChainEval> = thetas.iter().map(|t| chain.evaluate(t)).collect();
    let target = evals[0].end_effector();
    p.bench_function("fk_and_jacobian", |b| {
        let mut out = ChainEval::default();
        b.iter(|| {
            for t in &thetas {
                chain.evaluate_into(black_box(t), &mut out);
                black_box(&out);
            }
        });
    });
    p.bench_function("pose_error", |b| {
        b.iter(|| {
            for e in &evals {
                black_box(error_norms(&pose_error(
                    &target,
                    &black_box(e).end_effector(),
                )));
            }
        });
    });
    let e6 = [1e-4, -2e-4, 3e-4, 1e-4, 2e-4, -1e-4];
    p.bench_function("newton_solve_gram", |b| {
        b.iter(|| {
            for e in &evals {
                let mut x = [0.0; 7];
                if let Some(s) = GramSolver::new(&black_box(e).columns[..7]) {
                    black_box(s.solve_min_norm(&e6, &mut x));
                }
                black_box(x);
            }
        });
    });
    let g = [0.3, -0.2, 0.5, 0.1, -0.4, 0.2, 0.6];
    p.bench_function("nullspace_projection_gram", |b| {
        b.iter(|| {
            for e in &evals {
                let mut x = [0.0; 7];
                if let Some(s) = GramSolver::new(&black_box(e).columns[..7]) {
                    s.project(&g, &mut x);
                }
                black_box(x);
            }
        });
    });
    p.bench_function("svd_6x7_old_projection", |b| {
        b.iter(|| {
            for e in &evals {
                let cols = &black_box(e).columns[..7];
                black_box(Svd6::new(&OMatrix::<f64, U6, Dyn>::from_fn(7, |r, c| {
                    cols[c][r]
                })));
            }
        });
    });
    p.bench_function("analysis_with_runner_up", |b| {
        b.iter(|| {
            for e in &evals {
                black_box(analyze_with_runner_up(black_box(e)));
            }
        });
    });
    p.bench_function("ascent_analysis", |b| {
        b.iter(|| {
            for e in &evals {
                black_box(analyze_ascent(black_box(e)));
            }
        });
    });
    let analysed: Vec<_> = evals.iter().map(analyze_with_runner_up).collect();
    p.bench_function("objective_upper_bound", |b| {
        b.iter(|| {
            for (i, e) in evals.iter().enumerate() {
                let probes = analysed[(i + 1) % analysed.len()].2.as_ref();
                black_box(probes.map(|p| p.objective_upper_bound(&black_box(e).columns[..7], 1.0)));
            }
        });
    });
    p.bench_function("runner_up_gradient", |b| {
        b.iter(|| {
            for (e, a) in evals.iter().zip(&analysed) {
                black_box(a.1.map(|r| r.gradient(black_box(e))));
            }
        });
    });
    p.finish();
}

criterion_group!(benches, per_configuration, stepper, stepper_parts);
criterion_main!(benches);
