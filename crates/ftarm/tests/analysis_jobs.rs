//! The resumable analysis jobs (what the app runs, time-sliced in the browser): stepping a job
//! to the end gives exactly the result of the parallel function, partial results are coarser
//! versions of the whole, and the slices reproduce the paper's qualitative facts.

use ftarm::analysis::design_search::{
    BestKConfig, CHUNK, SigmaAveConfig, SigmaAveJob, best_k_per_d7, best_k_search, sigma_ave,
    sigma_ave_table,
};
use ftarm::analysis::optimize::{OptimizeConfig, optimize};
use ftarm::analysis::slice::{Plane, SliceConfig, SliceJob, SliceQuantity, slice};
use ftarm::analysis::trajectory::{Mode, TrajectoryConfig, TrajectoryJob, trajectory};
use ftarm::analysis::workspace::{WorkspaceConfig, workspace};
use ftarm::analysis::{AnalysisError, Control};
use ftarm::job::{Job, run_to_end};
use ftarm::model::presets::preset;
use ftarm::model::robot::Robot;

fn robot(name: &str) -> Robot {
    preset(name).expect("preset")
}

fn small_trajectory(mode: Mode) -> TrajectoryConfig {
    TrajectoryConfig {
        axis: 0,
        from: -1.0,
        to: 0.6,
        step: 0.2,
        mode,
        starts: 4,
        seed: 3,
        ..TrajectoryConfig::default()
    }
}

#[test]
fn trajectory_job_equals_the_parallel_run_in_both_modes() {
    let r = robot("optimized");
    for mode in [Mode::Global, Mode::Local] {
        let cfg = small_trajectory(mode);
        let whole = trajectory(&r, r.home(), &cfg, Control::silent()).expect("trajectory");
        let mut job = TrajectoryJob::new(&r, r.home(), &cfg).expect("job");
        assert_eq!(job.total(), 9);
        let mut seen = Vec::new();
        while job.step() {
            seen.push(job.result().points.len());
        }
        // Partial results grow by one point per unit, in increasing offset.
        assert_eq!(seen, (1..9).collect::<Vec<_>>());
        assert!(job.finished());
        assert_eq!(job.result(), whole, "{mode:?}");
        // The point at the design point starts at eq. 18's K (local: ascends from it).
        let at0 = whole
            .points
            .iter()
            .find(|p| p.offset.abs() < 1e-12)
            .expect("offset 0");
        assert!((whole.design_k - 0.366_752).abs() < 5e-6);
        assert!(at0.k >= whole.design_k - 1e-9);
    }
}

#[test]
fn global_trajectory_job_visits_points_coarse_to_fine() {
    let r = robot("optimized");
    let mut job = TrajectoryJob::new(&r, r.home(), &small_trajectory(Mode::Global)).expect("job");
    job.step();
    job.step();
    let offs: Vec<f64> = job.result().points.iter().map(|p| p.offset).collect();
    // First the ends of the range (index 0 and 8 of 9): the whole span at once.
    assert_eq!(offs.len(), 2);
    assert!((offs[0] + 1.0).abs() < 1e-12 && (offs[1] - 0.6).abs() < 1e-12);
}

#[test]
fn sigma_ave_job_equals_the_table_and_refines() {
    let (a, f) = ([1.0, 2.0], [0.0, 0.5, 1.0]);
    let configs = 3 * CHUNK + 17;
    let whole = sigma_ave_table(&a, &f, configs, 5, Control::silent()).expect("table");
    let mut job = SigmaAveJob::new(&a, &f, configs, 5).expect("job");
    assert_eq!(job.total(), 4);
    job.step();
    let partial = job.table();
    assert_eq!(partial.configs, CHUNK);
    assert_eq!(partial.rows.len(), 6);
    run_to_end(&mut job, Control::silent()).expect("run");
    let done = job.table();
    assert_eq!(done, whole);
    assert_eq!(done.configs, configs);
    for (p, w) in partial.rows.iter().zip(&done.rows) {
        // A quarter of the samples: within a few of its standard errors of the whole.
        assert!(
            (p.mean - w.mean).abs() < 5.0 * p.se + 1e-12,
            "{p:?} vs {w:?}"
        );
        assert!(w.se < p.se);
    }
}

fn small_slice(plane: Plane) -> SliceConfig {
    SliceConfig {
        plane,
        offset: 0.0,
        resolution: 6,
        orientations: 2,
        ik_starts: 2,
        seed: 11,
        ..SliceConfig::default()
    }
}

#[test]
fn slice_job_equals_the_parallel_slice_and_fills_coarse_to_fine() {
    let r = robot("optimized");
    let cfg = small_slice(Plane::Xz);
    let whole = slice(&r, r.home(), &cfg, Control::silent()).expect("slice");
    let mut job = SliceJob::new(&r, r.home(), &cfg).expect("job");
    let inside = whole.cells.iter().filter(|c| c.inside).count();
    // A 6×6 grid over [−R, R]²: the 4 corner cells lie outside the ball.
    assert_eq!(inside, 32);
    assert_eq!(job.total(), inside * 2);
    // After the first cell's orientations, every inside cell shows its (estimated) value.
    job.step();
    job.step();
    let filled = job.result().filled(SliceQuantity::Reachable);
    assert_eq!(filled.iter().filter(|v| v.is_some()).count(), inside);
    assert_eq!(filled.iter().filter(|v| v.is_some_and(|x| x.1)).count(), 1);
    run_to_end(&mut job, Control::silent()).expect("run");
    assert_eq!(job.result(), &whole);
    let filled = whole.filled(SliceQuantity::Reachable);
    assert!(filled.iter().flatten().all(|v| v.1));
    // Global ≥ local cell by cell; reachable ≥ both.
    for c in whole.cells.iter().filter(|c| c.inside) {
        assert_eq!(c.evaluated, 2);
        assert!(
            c.ft_global >= c.ft_local && c.reachable >= c.ft_global,
            "{c:?}"
        );
    }
    let (reach, n) = whole.mean(SliceQuantity::Reachable);
    assert_eq!(n, inside);
    assert!(reach > 10.0, "reachable share {reach}");
    let csv = whole.to_csv();
    assert!(csv.starts_with("u_x,v_z,x,y,z,inside,orientations,"));
    assert_eq!(csv.lines().count(), 37);
}

#[test]
fn pa10_slice_is_never_fault_tolerant() {
    let r = robot("pa10");
    let res = slice(&r, r.home(), &small_slice(Plane::Xy), Control::silent()).expect("slice");
    assert!(res.cells.iter().any(|c| c.reachable > 0));
    assert!(
        res.cells
            .iter()
            .all(|c| c.ft_global == 0 && c.ft_local == 0)
    );
    assert_eq!(res.mean(SliceQuantity::FaultTolerantGlobal).0, 0.0);
}

#[test]
fn slice_rejects_bad_sizes_by_name() {
    let r = robot("optimized");
    for (cfg, name) in [
        (
            SliceConfig {
                resolution: 1,
                ..SliceConfig::default()
            },
            "resolution",
        ),
        (
            SliceConfig {
                orientations: 0,
                ..SliceConfig::default()
            },
            "orientations",
        ),
        (
            SliceConfig {
                offset: f64::NAN,
                ..SliceConfig::default()
            },
            "offset",
        ),
    ] {
        match SliceJob::new(&r, r.home(), &cfg) {
            Err(AnalysisError::Invalid(e)) => assert!(e.to_string().contains(name), "{e}"),
            other => panic!("{name}: {other:?}"),
        }
    }
}

#[test]
fn cancelling_stops_a_job_between_units() {
    let r = robot("optimized");
    let cancel = std::sync::atomic::AtomicBool::new(true);
    let control = Control {
        progress: &|_, _| {},
        cancel: &cancel,
    };
    let mut job = SliceJob::new(&r, r.home(), &small_slice(Plane::Yz)).expect("job");
    assert_eq!(run_to_end(&mut job, control), Err(AnalysisError::Cancelled));
    assert_eq!(job.done(), 0);
}

/// The error of a config's `check`, as the analyses report it.
fn refused(check: Result<(), ftarm::error::Error>) -> AnalysisError {
    AnalysisError::Invalid(check.expect_err("check refuses it"))
}

#[test]
fn jobs_refuse_what_check_refuses_with_its_error() {
    let r = robot("optimized");
    for cfg in [
        TrajectoryConfig {
            step: 0.0,
            ..TrajectoryConfig::default()
        },
        TrajectoryConfig {
            from: 1.0,
            to: 0.0,
            ..TrajectoryConfig::default()
        },
        TrajectoryConfig {
            from: f64::NAN,
            ..TrajectoryConfig::default()
        },
        TrajectoryConfig {
            starts: 0,
            ..TrajectoryConfig::default()
        },
        TrajectoryConfig {
            axis: 3,
            ..TrajectoryConfig::default()
        },
    ] {
        let e = refused(cfg.check());
        // Before the design configuration is looked at.
        let job = TrajectoryJob::new(&r, &[0.0], &cfg);
        assert_eq!(job.expect_err("refused"), e);
        let whole = trajectory(&r, r.home(), &cfg, Control::silent());
        assert_eq!(whole.expect_err("refused"), e);
    }
    for cfg in [
        SliceConfig {
            ik_starts: 0,
            ..SliceConfig::default()
        },
        SliceConfig {
            resolution: 257,
            ..SliceConfig::default()
        },
    ] {
        let e = refused(cfg.check());
        let job = SliceJob::new(&r, r.home(), &cfg);
        assert_eq!(job.expect_err("refused"), e);
        let whole = slice(&r, r.home(), &cfg, Control::silent());
        assert_eq!(whole.expect_err("refused"), e);
    }
    for cfg in [
        SigmaAveConfig {
            configs: 1,
            ..SigmaAveConfig::default()
        },
        SigmaAveConfig {
            a_values: vec![2.0, 0.0],
            ..SigmaAveConfig::default()
        },
        SigmaAveConfig {
            a_values: Vec::new(),
            ..SigmaAveConfig::default()
        },
        SigmaAveConfig {
            fractions: vec![0.5, f64::NAN],
            ..SigmaAveConfig::default()
        },
    ] {
        let e = refused(cfg.check());
        let (a, f, n) = (&cfg.a_values, &cfg.fractions, cfg.configs);
        let job = SigmaAveJob::with_config(&cfg);
        assert_eq!(job.expect_err("refused"), e);
        let job = SigmaAveJob::new(a, f, n, cfg.seed);
        assert_eq!(job.expect_err("refused"), e);
        let whole = sigma_ave(&cfg, Control::silent());
        assert_eq!(whole.expect_err("refused"), e);
        let whole = sigma_ave_table(a, f, n, cfg.seed, Control::silent());
        assert_eq!(whole.expect_err("refused"), e);
    }
}

#[test]
fn studies_refuse_what_check_refuses_with_its_error() {
    let r = robot("optimized");
    for cfg in [
        WorkspaceConfig {
            positions: 0,
            ..WorkspaceConfig::default()
        },
        WorkspaceConfig {
            threshold: -0.1,
            ..WorkspaceConfig::default()
        },
        WorkspaceConfig {
            radius: Some(1001.0),
            ..WorkspaceConfig::default()
        },
    ] {
        let e = refused(cfg.check());
        let whole = workspace(&r, r.home(), &cfg, Control::silent());
        assert_eq!(whole.expect_err("refused"), e);
    }
    for cfg in [
        OptimizeConfig {
            starts: 0,
            ..OptimizeConfig::default()
        },
        OptimizeConfig {
            rho: -1.0,
            ..OptimizeConfig::default()
        },
    ] {
        let e = refused(cfg.check());
        let whole = optimize(&r, &cfg, Control::silent());
        assert_eq!(whole.expect_err("refused"), e);
        let rows = best_k_per_d7(2.0, &[0.0], &cfg, Control::silent());
        assert_eq!(rows.expect_err("refused"), e);
    }
    for cfg in [
        BestKConfig {
            a: 0.0,
            ..BestKConfig::default()
        },
        BestKConfig {
            d7_max: 1.0,
            d7_step: 1e-5,
            ..BestKConfig::default()
        },
        BestKConfig {
            optimize: OptimizeConfig {
                max_steps: 0,
                ..OptimizeConfig::default()
            },
            ..BestKConfig::default()
        },
    ] {
        let e = refused(cfg.check());
        let rows = best_k_search(&cfg, Control::silent());
        assert_eq!(rows.expect_err("refused"), e);
    }
    // The defaults pass.
    assert!(TrajectoryConfig::default().check().is_ok());
    assert!(SliceConfig::default().check().is_ok());
    assert!(SigmaAveConfig::default().check().is_ok());
    assert!(WorkspaceConfig::default().check().is_ok());
    assert!(OptimizeConfig::default().check().is_ok());
    assert!(BestKConfig::default().check().is_ok());
    assert_eq!(BestKConfig::default().d7s().len(), 21);
}
