//! The shared benchmark workloads (`ftarm::workload`): the seeded configurations are
//! reproducible and nested (the first 200 of 20,000 are the first 200 of 100,000, so the app's
//! `?kernelbench` and `ftarm bench` step from the same starts), and the stepper workload is
//! deterministic and takes between 1 and 5 steps a start.

use ftarm::model::presets::preset;
use ftarm::workload::{STARTS, STEPS_PER_START, random_configurations, run_steps, steppers};

#[test]
fn configurations_are_seeded_uniform_and_nested() {
    let a = random_configurations(7, 20_000, 1);
    assert_eq!(a.len(), 7 * 20_000);
    assert_eq!(a, random_configurations(7, 20_000, 1));
    assert_ne!(a, random_configurations(7, 20_000, 2));
    let b = random_configurations(7, 100_000, 1);
    assert_eq!(a[..], b[..a.len()]);
    let pi = std::f64::consts::PI;
    assert!(a.iter().all(|x| (-pi..pi).contains(x)));
    let mean = a.iter().sum::<f64>() / a.len() as f64;
    assert!(mean.abs() < 0.05, "mean {mean}");
}

#[test]
fn stepper_workload_is_deterministic() {
    let robot = preset("optimized").expect("preset");
    let thetas = random_configurations(robot.dof(), 1000, 1);
    let fresh = steppers(&robot, &thetas);
    assert_eq!(fresh.len(), STARTS);
    for (s, t) in fresh.iter().zip(thetas.chunks_exact(7)) {
        assert_eq!(s.theta(), t);
    }
    let mut first = fresh.clone();
    let mut second = fresh;
    let steps = run_steps(&mut first);
    assert_eq!(steps, run_steps(&mut second));
    assert!(
        (STARTS..=STARTS * STEPS_PER_START).contains(&steps),
        "{steps} steps"
    );
    for (x, y) in first.iter().zip(&second) {
        assert_eq!(x.theta(), y.theta());
        assert!(x.steps() <= STEPS_PER_START);
    }
    let moved = first
        .iter()
        .zip(thetas.chunks_exact(7))
        .filter(|(s, t)| s.theta() != *t)
        .count();
    assert!(moved > STARTS / 2, "only {moved} of {STARTS} starts moved");
}
