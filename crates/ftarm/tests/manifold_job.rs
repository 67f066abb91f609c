//! The trace of a self-motion manifold as a resumable job (issue 16, item 3): stepped to its
//! end it equals `trace_manifold` exactly; the partial curve only grows, holds the pose and
//! is what the finished curve is made of; a unit does a bounded number of predictor–corrector
//! iterations.

use ftarm::analysis::Control;
use ftarm::analysis::self_motion_manifold::{
    CurveEnd, Manifold, ManifoldConfig, ManifoldPoint, ManifoldTask, trace_manifold,
};
use ftarm::analysis::self_motion_manifold::{ManifoldJob, UNIT_ITERATIONS};
use ftarm::job::Job;
use ftarm::model::robot::Robot;
use ftarm::preset;
use ftarm::solvers::ik::end_frame;
use ftarm::spatial::pose_error::{error_norms, pose_error};

const EQ18: [f64; 7] = [0.0, 23.0, 132.0, 316.0, 307.0, 273.0, 114.0];

fn eq18() -> Vec<f64> {
    EQ18.iter().map(|x| x.to_radians()).collect()
}

/// What stepping a job to its end saw.
struct Run {
    manifold: Manifold,
    units: usize,
    /// For each finished component, the last partial curve before it was assembled.
    last_partials: Vec<Vec<ManifoldPoint>>,
}

/// Steps the job to its end, checking after every unit that `done ≤ total` (equal exactly
/// when finished), that the unit did at most [`UNIT_ITERATIONS`] iterations, that the partial
/// curve of a component never loses points and that every partial point holds the pose.
fn step_to_end(robot: &Robot, theta: &[f64], cfg: &ManifoldConfig) -> Run {
    let mut job = ManifoldJob::new(robot, theta, cfg).expect("a job");
    let pose = end_frame(robot, theta);
    let mut last_partials = Vec::new();
    let mut partial: Vec<ManifoldPoint> = Vec::new();
    let mut units = 0;
    while !job.finished() {
        let before = job.iterations();
        let more = job.step();
        units += 1;
        assert!(units < 100_000, "the job does not end");
        assert_eq!(more, !job.finished());
        assert!(
            job.done() <= job.total(),
            "{} > {}",
            job.done(),
            job.total()
        );
        assert_eq!(job.finished(), job.result().is_some());
        let did = job.iterations() - before;
        assert!(did <= UNIT_ITERATIONS, "unit {units} did {did} iterations");
        let now = job.partial();
        assert_eq!(now.len(), job.partial_len());
        if now.is_empty() && !partial.is_empty() {
            // The curve was assembled in this unit: `partial` was its last partial.
            last_partials.push(std::mem::take(&mut partial));
        } else {
            assert!(
                now.len() >= partial.len(),
                "unit {units}: the partial curve went from {} to {} points",
                partial.len(),
                now.len()
            );
        }
        for p in &now {
            let (ep, eo) = error_norms(&pose_error(&pose, &end_frame(robot, &p.theta)));
            if cfg.task == ManifoldTask::Pose {
                assert!(
                    ep < 1e-9 && eo < 1e-9,
                    "partial point off the pose: {ep:e}, {eo:e}"
                );
            } else {
                assert!(ep < 1e-9, "partial point off the position: {ep:e}");
            }
        }
        partial = now;
    }
    assert_eq!(job.done(), job.total());
    assert_eq!(units, job.done());
    assert!(!job.step(), "a finished job does nothing");
    Run {
        manifold: job.into_result().expect("a finished job has its result"),
        units,
        last_partials,
    }
}

/// The last partial curve is the finished curve: the same points in the same order, with s
/// shifted to start at 0 at its first point.
fn assert_partial_is_the_curve(run: &Run) {
    for (c, partial) in run.manifold.components.iter().zip(&run.last_partials) {
        if c.sampled {
            continue;
        }
        assert_eq!(partial.len(), c.points.len());
        let shift = partial[0].s;
        for (p, q) in partial.iter().zip(&c.points) {
            assert_eq!(p.theta, q.theta);
            assert_eq!(
                (p.k, p.isotropy, p.objective),
                (q.k, q.isotropy, q.objective)
            );
            assert_eq!(p.sigma_fail, q.sigma_fail);
            assert!(
                (p.s - shift - q.s).abs() < 1e-9,
                "s {} vs {}",
                p.s - shift,
                q.s
            );
        }
    }
}

#[test]
fn stepping_the_eq18_job_equals_trace_manifold_and_grows_the_loop() {
    let robot = preset("optimized").expect("preset");
    let theta = eq18();
    // The app's configuration: 16 IK starts for the other components.
    let cfg = ManifoldConfig {
        starts: 16,
        ..ManifoldConfig::default()
    };
    let run = step_to_end(&robot, &theta, &cfg);
    let direct = trace_manifold(&robot, &theta, &cfg, Control::silent()).expect("traces");
    assert!(
        run.manifold == direct,
        "the stepped job differs from trace_manifold"
    );
    let loop0 = &run.manifold.components[0];
    assert!(loop0.closed);
    assert_eq!(loop0.points.len(), 393);
    assert_eq!(run.last_partials.len(), run.manifold.components.len());
    // The loop's last partial, before its assembly, is the loop itself, s included (a closed
    // loop starts at the start configuration).
    assert_eq!(run.last_partials[0], loop0.points);
    assert_partial_is_the_curve(&run);
    // 393 points with 16 iterations a unit: at least 393 / 16 units for the loop.
    assert!(run.units > 393 / UNIT_ITERATIONS + 2, "{} units", run.units);
    println!(
        "eq. 18, {} starts: {} units, {} components",
        cfg.starts,
        run.units,
        run.manifold.components.len()
    );
    let alone = ManifoldConfig::default();
    let run = step_to_end(&robot, &theta, &alone);
    println!("eq. 18, the loop alone: {} units", run.units);
    assert!(
        run.manifold == trace_manifold(&robot, &theta, &alone, Control::silent()).expect("traces")
    );
}

#[test]
fn stepped_jobs_equal_trace_manifold_for_a_position_loop_samples_and_a_single_point() {
    let robot = preset("optimized").expect("preset");
    let theta = eq18();
    let configs = [
        // Position with three joints locked: 4 free joints for 3 rows, a curve.
        ManifoldConfig {
            task: ManifoldTask::Position,
            locked: vec![0, 3, 6],
            starts: 4,
            ..ManifoldConfig::default()
        },
        // Position with all seven: the manifold is 4-D, sampled.
        ManifoldConfig {
            task: ManifoldTask::Position,
            ..ManifoldConfig::default()
        },
        // A joint of seven locked for the pose: the start alone.
        ManifoldConfig {
            locked: vec![3],
            ..ManifoldConfig::default()
        },
    ];
    for cfg in &configs {
        let run = step_to_end(&robot, &theta, cfg);
        let direct = trace_manifold(&robot, &theta, cfg, Control::silent()).expect("traces");
        assert!(run.manifold == direct, "{cfg:?}: the stepped job differs");
        assert_partial_is_the_curve(&run);
    }
}

#[test]
fn an_open_arc_is_traced_both_ways_and_its_partial_runs_through_the_start() {
    // The Panda off its home: an arc ending at joint limits both ways (the half along −t
    // drawn at s < 0 while it grows).
    let robot = preset("panda").expect("preset");
    let theta: Vec<f64> = robot
        .home()
        .iter()
        .enumerate()
        .map(|(i, x)| x + 0.3 * ((i * 7) % 5) as f64 - 0.5)
        .collect();
    let cfg = ManifoldConfig {
        starts: 8,
        ..ManifoldConfig::default()
    };
    let run = step_to_end(&robot, &theta, &cfg);
    let direct = trace_manifold(&robot, &theta, &cfg, Control::silent()).expect("traces");
    assert!(
        run.manifold == direct,
        "the stepped job differs from trace_manifold"
    );
    let c = &run.manifold.components[0];
    assert!(!c.closed);
    assert!(matches!(
        c.ends,
        [CurveEnd::JointLimit(_), CurveEnd::JointLimit(_)]
    ));
    assert!(
        c.start > 0 && c.start + 1 < c.points.len(),
        "start {}",
        c.start
    );
    let partial = &run.last_partials[0];
    assert!(partial[0].s < 0.0 && partial[c.start].s == 0.0);
    assert_eq!(partial[c.start].theta, theta);
    assert_partial_is_the_curve(&run);
}

#[test]
fn the_job_refuses_bad_input_and_honours_cancel() {
    let robot = preset("optimized").expect("preset");
    let bad = ManifoldConfig {
        step: f64::NAN,
        ..ManifoldConfig::default()
    };
    assert!(ManifoldJob::new(&robot, &eq18(), &bad).is_err());
    assert!(ManifoldJob::new(&robot, &[0.0; 3], &ManifoldConfig::default()).is_err());
    let cancel = std::sync::atomic::AtomicBool::new(true);
    let progress = |_: usize, _: usize| {};
    let control = Control {
        progress: &progress,
        cancel: &cancel,
    };
    assert!(matches!(
        trace_manifold(&robot, &eq18(), &ManifoldConfig::default(), control),
        Err(ftarm::analysis::AnalysisError::Cancelled)
    ));
}
