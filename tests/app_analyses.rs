//! Headless UI tests of the Analyses window (egui_kittest): it runs the core's analyses on
//! the current robot and configuration, natively on a background thread or time-sliced per
//! frame as in the browser, shows progress, cancels, and reports bad parameters by name.

mod deadline;

use std::time::Duration;

use deadline::Deadline;

use egui_kittest::Harness;
use egui_kittest::kittest::Queryable as _;
use ftarm::analysis::design_search::{SigmaAveConfig, sigma_ave_table};
use ftarm::analysis::slice::{SliceConfig, SliceQuantity};
use ftarm::analysis::trajectory::{TrajectoryConfig, trajectory};
use ftarm::analysis::{AnalysisError, Control};
use ftarm::model::presets::preset;
use ftarm_app::FtApp;
use ftarm_app::panels::analysis_panel::{CANCEL, Kind, OPEN, START};
use ftarm_app::runs::analysis_runner::{AnyJob, Outcome, RunState, Spec};
use ftarm_app::state::model::ArmModel;

/// The Table III arm at eq. 18 (its home).
fn at_design() -> FtApp {
    let robot = preset("optimized").expect("preset");
    FtApp::with_model(ArmModel::new(robot))
}

fn harness(app: FtApp) -> Harness<'static, FtApp> {
    let mut h = Harness::builder()
        .with_size(egui::vec2(1500.0, 1000.0))
        .build_ui_state(|ui, app: &mut FtApp| app.show(ui), app);
    h.run_steps(2);
    h
}

/// Opens the window and presses Run.
fn open_and_run(h: &mut Harness<'static, FtApp>) {
    if !h.state().analyses().open {
        h.get_by_label(OPEN).click();
        h.run_steps(2);
    }
    h.get_by_label(START).click();
    h.run_steps(1);
}

/// Draws frames until the run is no longer running (a deadline of `limit` and 40 frames a
/// second of it: see `Deadline`).
fn run_until_done(h: &mut Harness<'static, FtApp>, limit: Duration) -> RunState {
    let mut deadline = Deadline::new(
        "the analysis to stop running",
        limit.as_secs(),
        40 * limit.as_secs(),
    );
    loop {
        h.run_steps(1);
        let s = h.state().analyses().state().expect("a run");
        if s != RunState::Running {
            h.run_steps(2);
            return s;
        }
        deadline.frame();
        std::thread::sleep(Duration::from_millis(5));
    }
}

#[test]
fn quick_trajectory_on_a_thread_equals_the_core_and_starts_at_eq18_k() {
    let mut h = harness(at_design());
    assert_eq!(h.state().analyses().kind(), Kind::Trajectory);
    open_and_run(&mut h);
    assert_eq!(
        run_until_done(&mut h, Duration::from_secs(120)),
        RunState::Finished
    );
    let Some(Outcome::Trajectory(t)) = h.state().analyses().outcome() else {
        panic!("no trajectory outcome");
    };
    // Quick mode: −6 … 3 m in 0.25 m steps, 6 IK starts.
    assert_eq!(t.points.len(), 37);
    assert!(
        (t.design_k - 0.366_752).abs() < 5e-6,
        "design K {}",
        t.design_k
    );
    let robot = preset("optimized").expect("preset");
    let cfg = TrajectoryConfig {
        step: 0.25,
        starts: 6,
        ..TrajectoryConfig::default()
    };
    let core = trajectory(&robot, robot.home(), &cfg, Control::silent()).expect("core");
    assert_eq!(t, core);
    let (done, total) = h.state().analyses().progress();
    assert_eq!((done, total), (37, 37));
    let status = h.state().status().expect("status");
    let a = status.analysis.as_ref().expect("analysis status");
    assert_eq!(
        (a.kind.as_str(), a.state.as_str()),
        ("trajectory", "finished")
    );
    assert!(status.analysis_start.is_some() && status.analysis_cancel.is_none());
}

#[test]
fn time_sliced_sigma_ave_table_matches_the_core() {
    let mut app = at_design();
    app.analyses_mut().set_threaded(false);
    app.analyses_mut().set_kind(Kind::SigmaAve);
    let mut h = harness(app);
    open_and_run(&mut h);
    assert_eq!(
        run_until_done(&mut h, Duration::from_secs(120)),
        RunState::Finished
    );
    let Some(Outcome::SigmaAve(t)) = h.state().analyses().outcome() else {
        panic!("no σave outcome");
    };
    let fractions: Vec<f64> = (0..=10).map(|i| f64::from(i) / 10.0).collect();
    let core =
        sigma_ave_table(&[1.0, 2.0, 3.0], &fractions, 2048, 1, Control::silent()).expect("core");
    assert_eq!(t, core);
    assert_eq!(t.rows.len(), 33);
    assert!((t.eq5 - 1.527_02).abs() < 5e-6);
    assert!(t.to_csv().lines().count() == 34);
}

#[test]
fn a_slice_can_be_cancelled_and_keeps_its_partial_result() {
    let mut app = at_design();
    app.analyses_mut().set_kind(Kind::Slice);
    let mut h = harness(app);
    open_and_run(&mut h);
    h.run_steps(3);
    assert_eq!(h.state().analyses().state(), Some(RunState::Running));
    let status = h.state().status().expect("status");
    assert!(
        status.analysis_cancel.is_some(),
        "no cancel button published"
    );
    h.get_by_label(CANCEL).click();
    let state = run_until_done(&mut h, Duration::from_secs(30));
    assert_eq!(state, RunState::Cancelled);
    let (done, total) = h.state().analyses().progress();
    assert!(done < total, "{done} of {total}");
    let Some(Outcome::Slice(s)) = h.state().analyses().outcome() else {
        panic!("no slice outcome");
    };
    let evaluated: usize = s.cells.iter().map(|c| c.evaluated).sum();
    assert_eq!(evaluated, done);
    // The partial slice still draws, and the UI keeps running.
    let frames = h.state().status().expect("status").frames;
    h.run_steps(3);
    assert!(h.state().status().expect("status").frames > frames);
    // A cell is drawn once all its orientations are evaluated (or from a complete coarser
    // ancestor), so the partial slice shows something exactly when some cell is complete;
    // how many are depends on when the cancel lands.
    let complete = s
        .cells
        .iter()
        .any(|c| c.inside && c.evaluated >= s.orientations.max(1));
    let drawn = s
        .filled(SliceQuantity::Reachable)
        .iter()
        .any(Option::is_some);
    assert_eq!(drawn, complete, "{done} units done");
}

#[test]
fn a_finished_time_sliced_slice_draws_and_exports() {
    let mut app = at_design();
    {
        let a = app.analyses_mut();
        a.set_threaded(false);
        a.set_kind(Kind::Slice);
        let c = a.slice_config_mut();
        c.resolution = 4;
        c.orientations = 1;
        c.ik_starts = 2;
    }
    let mut h = harness(app);
    open_and_run(&mut h);
    assert_eq!(
        run_until_done(&mut h, Duration::from_secs(120)),
        RunState::Finished
    );
    let Some(o @ Outcome::Slice(_)) = h.state().analyses().outcome() else {
        panic!("no slice outcome");
    };
    let csv = o.to_csv();
    assert!(csv.starts_with("u_x,v_z,"), "{csv}");
    assert_eq!(csv.lines().count(), 17);
    assert!(o.file_name().ends_with(".csv"));
    assert!(
        h.query_by_label_contains("mean over").is_some(),
        "the slice summary is shown"
    );
}

#[test]
fn bad_parameters_are_refused_by_name() {
    // The window's fields are range-limited; the job itself names what is wrong.
    let robot = preset("optimized").expect("preset");
    let bad = SliceConfig {
        orientations: 0,
        ..SliceConfig::default()
    };
    let e = AnyJob::new(&Spec::Slice(bad.clone()), &robot, robot.home()).expect_err("refused");
    assert!(e.to_string().contains("orientations"), "{e}");
    // The same refusal, with the same message, as the CLI's (the configs' `check`).
    assert_eq!(e, AnalysisError::Invalid(bad.check().expect_err("check")));
    let few = SigmaAveConfig {
        configs: 1,
        ..SigmaAveConfig::default()
    };
    let e = AnyJob::new(&Spec::SigmaAve(few.clone()), &robot, robot.home()).expect_err("few");
    assert_eq!(e, AnalysisError::Invalid(few.check().expect_err("check")));
    assert!(
        e.to_string()
            .starts_with("configs: must be between 2 and 1000000000, got 1"),
        "{e}"
    );
    let backwards = TrajectoryConfig {
        from: 1.0,
        to: -1.0,
        ..TrajectoryConfig::default()
    };
    let e = AnyJob::new(&Spec::Trajectory(backwards.clone()), &robot, robot.home())
        .expect_err("backwards");
    assert_eq!(
        e,
        AnalysisError::Invalid(backwards.check().expect_err("check"))
    );
    let e = AnyJob::new(
        &Spec::Trajectory(TrajectoryConfig::default()),
        &robot,
        &[0.0; 3],
    )
    .expect_err("refused");
    assert!(e.to_string().contains("design configuration"), "{e}");
}

/// Draws frames (sleeping a little between them) until `done` units are done.
fn run_until_units(h: &mut Harness<'static, FtApp>, done: usize) {
    let mut deadline = Deadline::new("the analysis to reach its units", 120, 4800);
    while h.state().analyses().progress().0 < done {
        assert_eq!(h.state().analyses().state(), Some(RunState::Running));
        deadline.frame();
        h.run_steps(1);
        std::thread::sleep(Duration::from_millis(2));
    }
}

/// Cancel after several units (threaded and time-sliced): the run stops at a unit boundary
/// (time-sliced: exactly where it was), stays stopped, and keeps those units.
#[test]
fn cancelling_after_some_units_stops_at_a_unit_boundary() {
    for threaded in [true, false] {
        let mut app = at_design();
        app.analyses_mut().set_threaded(threaded);
        app.analyses_mut().set_kind(Kind::Slice);
        let mut h = harness(app);
        open_and_run(&mut h);
        run_until_units(&mut h, 5);
        let at_cancel = h.state().analyses().progress().0;
        h.state_mut().analyses_mut().cancel();
        assert_eq!(
            run_until_done(&mut h, Duration::from_secs(30)),
            RunState::Cancelled
        );
        let (done, total) = h.state().analyses().progress();
        if threaded {
            // The thread publishes every 30 ms, so it may be a few units past the last
            // snapshot; it stops at the next unit boundary.
            assert!(done >= at_cancel, "{at_cancel} at the cancel, {done} after");
        } else {
            assert_eq!(
                done, at_cancel,
                "time-sliced: nothing runs after the cancel"
            );
        }
        assert!(done < total, "threaded {threaded}: {done} of {total}");
        std::thread::sleep(Duration::from_millis(100));
        h.run_steps(3);
        assert_eq!(h.state().analyses().progress().0, done, "it stays stopped");
    }
}

/// A panic in a unit, on the thread and time-sliced, ends the run as Failed with the message
/// shown in the window; the partial result stays and the UI keeps drawing.
#[test]
fn a_panic_in_the_analysis_is_caught_and_shown() {
    for threaded in [true, false] {
        let mut app = at_design();
        app.analyses_mut().set_threaded(threaded);
        let mut h = harness(app);
        h.get_by_label(OPEN).click();
        h.run_steps(2);
        let robot = preset("optimized").expect("preset");
        let spec = Spec::Trajectory(TrajectoryConfig {
            step: 0.25,
            starts: 2,
            ..TrajectoryConfig::default()
        });
        let job = AnyJob::new(&spec, &robot, robot.home())
            .expect("job")
            .panicking_after(3);
        let ctx = h.ctx.clone();
        h.state_mut().analyses_mut().start_job(job, &ctx);
        let state = run_until_done(&mut h, Duration::from_secs(60));
        assert_eq!(state, RunState::Failed, "threaded {threaded}");
        let failure = h.state().analyses().failure().expect("a failure message");
        assert!(
            failure.contains("injected failure in an analysis unit"),
            "{failure}"
        );
        assert_eq!(h.state().analyses().progress().0, 3);
        assert!(
            h.query_by_label_contains("the analysis failed").is_some(),
            "the failure is shown"
        );
        let status = h.state().status().expect("status");
        assert_eq!(status.analysis.as_ref().expect("status").state, "failed");
        let frames = status.frames;
        h.run_steps(2);
        assert!(h.state().status().expect("status").frames > frames);
    }
}

/// A new run replaces (and stops) the old one, and closing the window lets a run go on:
/// reopening shows it further along.
#[test]
fn a_new_run_replaces_the_old_and_a_closed_window_keeps_running() {
    let mut app = at_design();
    app.analyses_mut().set_threaded(false);
    app.analyses_mut().set_kind(Kind::Slice);
    let mut h = harness(app);
    open_and_run(&mut h);
    run_until_units(&mut h, 3);
    // Close the window: the time-sliced run still advances frame by frame.
    h.state_mut().analyses_mut().open = false;
    h.run_steps(1);
    let closed_at = h.state().analyses().progress().0;
    for _ in 0..10 {
        h.run_steps(1);
    }
    let later = h.state().analyses().progress().0;
    assert!(
        later > closed_at,
        "{closed_at} → {later} units with the window closed"
    );
    assert_eq!(h.state().analyses().state(), Some(RunState::Running));
    h.get_by_label(OPEN).click();
    h.run_steps(2);
    assert!(h.query_by_label_contains("units in").is_some());
    // A second run (σave) replaces the slice.
    h.state_mut().analyses_mut().set_kind(Kind::SigmaAve);
    let model = h.state().model().clone();
    let ctx = h.ctx.clone();
    h.state_mut().analyses_mut().start(&model, &ctx);
    assert_eq!(h.state().analyses().run_kind(), Some(Kind::SigmaAve));
    assert_eq!(h.state().analyses().progress().0, 0);
    assert_eq!(
        run_until_done(&mut h, Duration::from_secs(120)),
        RunState::Finished
    );
    assert!(matches!(
        h.state().analyses().outcome(),
        Some(Outcome::SigmaAve(_))
    ));
}
