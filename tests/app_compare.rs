//! Headless UI tests of the Compare window (egui_kittest): opened by its
//! button, it compares the picked arms time-sliced as in the browser, and its table equals
//! `ftarm::analysis::compare::compare` exactly; a header click sorts, "Open" loads an arm,
//! Cancel keeps the finished arms, bad settings show a message.

mod deadline;

use std::time::Duration;

use deadline::Deadline;

use egui_kittest::Harness;
use egui_kittest::kittest::Queryable as _;
use ftarm::analysis::Control;
use ftarm::analysis::compare::{ArmComparison, CompareConfig, compare};
use ftarm::model::presets::preset;
use ftarm_app::FtApp;
use ftarm_app::panels::compare_panel::{
    CANCEL, Column, DEFAULT_CONFIGS, OPEN, RUN, Scale, THIS_ARM, open_name, pick_name, sort_name,
};
use ftarm_app::runs::analysis_runner::RunState;
use ftarm_app::state::model::ArmModel;

/// N = 40 (two blocks), one optimize start: a few seconds per arm in a test build.
fn small() -> CompareConfig {
    CompareConfig {
        configs: 40,
        gamma: 0.05,
        seed: 7,
        starts: 1,
    }
}

/// The app with the Table III arm in view and the Compare window time-sliced with `config`.
fn app(config: &CompareConfig) -> FtApp {
    let mut app = FtApp::with_model(ArmModel::new(preset("optimized").expect("preset")));
    app.compare_mut().set_threaded(false);
    *app.compare_mut().config_mut() = config.clone();
    app
}

fn harness(app: FtApp) -> Harness<'static, FtApp> {
    let mut h = Harness::builder()
        .with_size(egui::vec2(1600.0, 1100.0))
        .build_ui_state(|ui, app: &mut FtApp| app.show(ui), app);
    h.run_steps(2);
    h
}

/// Opens the window with its top-bar button.
fn open(h: &mut Harness<'static, FtApp>) {
    assert!(!h.state().compare().open);
    h.get_by_label(OPEN).click();
    h.run_steps(2);
    assert!(h.state().compare().open, "the Compare button opens it");
}

/// Draws frames until the run stops or `until` holds (a deadline of two minutes and 4800
/// frames: see `Deadline`).
fn run_while(h: &mut Harness<'static, FtApp>, until: impl Fn(&FtApp) -> bool) -> RunState {
    let mut deadline = Deadline::new("the comparison to stop running", 120, 4800);
    loop {
        h.run_steps(1);
        let s = h.state().compare().state().expect("a run");
        if until(h.state()) {
            return s;
        }
        if s != RunState::Running {
            h.run_steps(2);
            return s;
        }
        deadline.frame();
    }
}

fn rows(h: &Harness<'static, FtApp>) -> Vec<ArmComparison> {
    h.state().compare().outcome().expect("an outcome").rows
}

#[test]
fn two_arms_run_to_the_end_equal_the_core_and_sort_and_open() {
    let cfg = small();
    let mut h = harness(app(&cfg));
    open(&mut h);
    h.get_by_label(RUN).click();
    h.run_steps(1);
    assert_eq!(run_while(&mut h, |_| false), RunState::Finished);
    let (pa10, optimized) = (
        preset("pa10").expect("pa10"),
        preset("optimized").expect("opt"),
    );
    let core = compare(&[pa10.clone(), optimized.clone()], &cfg, Control::silent()).expect("core");
    let got = rows(&h);
    assert_eq!(got, core, "the window's rows are compare()'s");
    assert!(got[0].structural_zero && got[0].structural_joint == Some(4));
    assert!(!got[1].structural_zero && got[1].structural_joint.is_none());
    assert!(h.query_by_label("yes (joint 4)").is_some(), "PA-10's elbow");
    let (done, total) = h.state().compare().progress();
    assert_eq!((done, total), (total, 2 * (2 + 1 + 1 + 1)));
    // The status, as the browser test reads it.
    let status = h.state().status().expect("status").clone();
    assert!(status.compare.open && status.compare.state == "finished");
    assert_eq!((status.compare.done, status.compare.total), (done, total));
    let arms: Vec<_> = status
        .compare
        .arms
        .iter()
        .map(|a| (a.name.as_str(), a.structural_zero, a.structural_joint))
        .collect();
    assert_eq!(
        arms,
        [
            (pa10.name(), true, Some(4)),
            (optimized.name(), false, None)
        ]
    );
    assert_eq!(status.compare.arms[1].k_median, core[1].k_median);
    assert!(status.compare_open.is_some() && status.compare_run.is_some());

    // Sorting: K median descending puts the tolerant arm first; a second click reverses.
    let y = |h: &Harness<'static, FtApp>, name: &str| h.get_by_label(&open_name(name)).rect().min.y;
    assert!(y(&h, pa10.name()) < y(&h, optimized.name()), "as compared");
    h.get_by_label(&sort_name(Column::Median)).click();
    h.run_steps(2);
    assert_eq!(h.state().compare().sort(), Some((Column::Median, true)));
    assert!(
        y(&h, optimized.name()) < y(&h, pa10.name()),
        "median descending"
    );
    assert_eq!(h.state().compare().order(&got), [1, 0]);
    h.get_by_label(&sort_name(Column::Median)).click();
    h.run_steps(2);
    assert!(
        y(&h, pa10.name()) < y(&h, optimized.name()),
        "median ascending"
    );
    h.get_by_label(&sort_name(Column::Name)).click();
    h.run_steps(2);
    assert_eq!(h.state().compare().sort(), Some((Column::Name, false)));

    // Open loads the arm into the main view.
    assert_eq!(h.state().model().robot().name(), optimized.name());
    h.get_by_label(&open_name(pa10.name())).click();
    h.run_steps(2);
    assert_eq!(h.state().model().robot().name(), pa10.name());
    assert_eq!(h.state().status().expect("status").robot, pa10.name());
    assert_eq!(h.state().model().robot(), &pa10);
}

#[test]
fn cancel_keeps_the_finished_arms() {
    // N = 20 000: 625 blocks per arm, many frames, so the cancel lands inside the second arm.
    let cfg = CompareConfig {
        configs: 20_000,
        ..small()
    };
    let mut h = harness(app(&cfg));
    open(&mut h);
    h.get_by_label(RUN).click();
    h.run_steps(1);
    let state = run_while(&mut h, |a| {
        a.compare().outcome().is_some_and(|o| o.rows.len() == 1)
    });
    assert_eq!(state, RunState::Running);
    assert!(
        h.query_by_label(CANCEL).is_some(),
        "a Cancel button while running"
    );
    // Cancelled between frames (a click acts only after the next frame's units).
    h.state_mut().compare_mut().cancel();
    h.run_steps(3);
    assert_eq!(h.state().compare().state(), Some(RunState::Cancelled));
    let (done, total) = h.state().compare().progress();
    assert!(done < total, "{done} of {total}");
    let outcome = h.state().compare().outcome().expect("outcome");
    let p = outcome
        .provisional
        .expect("the second arm's provisional row");
    assert_eq!(p.name, preset("optimized").expect("opt").name());
    assert!(
        p.configs > 0 && p.configs < cfg.configs,
        "{} samples",
        p.configs
    );
    assert!(
        h.query_by_label("running").is_some(),
        "shown as provisional"
    );
    let pa10 = preset("pa10").expect("pa10");
    let core = compare(std::slice::from_ref(&pa10), &cfg, Control::silent()).expect("core");
    assert_eq!(rows(&h), core, "the finished arm stays, exactly");
    assert_eq!(
        h.state().status().expect("status").compare.state,
        "cancelled"
    );
    // It stays stopped.
    h.run_steps(3);
    assert_eq!(h.state().compare().progress().0, done);
}

#[test]
fn bad_settings_show_a_message_and_run_nothing() {
    let mut h = harness(app(&CompareConfig {
        configs: 1,
        ..small()
    }));
    open(&mut h);
    h.get_by_label(RUN).click();
    h.run_steps(2);
    assert_eq!(h.state().compare().state(), None, "nothing runs");
    let e = h.state().compare().error().expect("a message").to_owned();
    assert!(e.starts_with("configs: must be at least 2"), "{e}");
    assert!(h.query_by_label(&e).is_some(), "shown in the window");

    // γ's field cannot hold NaN; a NaN set through the API (as a restored state could) is
    // refused by the core's check, named.
    h.state_mut().compare_mut().config_mut().configs = 40;
    h.state_mut().compare_mut().config_mut().gamma = f64::NAN;
    let (robot, ctx) = (h.state().model().robot().clone(), h.ctx.clone());
    h.state_mut().compare_mut().start(&robot, &ctx);
    let e = h.state().compare().error().expect("a message").to_owned();
    assert!(e.starts_with("gamma: must be a finite number"), "{e}");
    assert_eq!(h.state().compare().state(), None);
    h.run_steps(2);

    h.state_mut().compare_mut().config_mut().gamma = 0.1;
    h.state_mut().compare_mut().pick("pa10", false);
    h.state_mut().compare_mut().pick("optimized", false);
    h.get_by_label(RUN).click();
    h.run_steps(2);
    let e = h.state().compare().error().expect("a message").to_owned();
    assert!(e.contains("pick at least one arm"), "{e}");
    assert!(h.query_by_label(&e).is_some());
    assert_eq!(h.state().compare().state(), None);
}

#[test]
fn the_checklist_picks_presets_and_this_arm_with_the_length_scale() {
    let mut app = app(&small());
    assert_eq!(app.compare().config().configs, 40);
    // A non-preset arm in the main view: the Table III arm with d7 changed.
    let mut spec = preset("optimized").expect("preset").spec().clone();
    spec.name = "my arm".to_owned();
    let mine = ftarm::model::robot::Robot::new(spec).expect("robot");
    *app.model_mut() = ArmModel::new(mine.clone());
    let mut h = harness(app);
    open(&mut h);
    for key in ["panda", "pa10", THIS_ARM] {
        h.get_by_label(&pick_name(key)).click();
        h.run_steps(1);
    }
    h.run_steps(1);
    let chosen = h.state().compare().chosen(&mine).expect("chosen");
    let names: Vec<&str> = chosen.iter().map(|r| r.name()).collect();
    let (opt, panda) = (preset("optimized").expect("o"), preset("panda").expect("p"));
    assert_eq!(names, [opt.name(), panda.name(), "my arm"]);
    assert!(chosen.iter().all(|r| r.length_scale() == 1.0));
    h.state_mut().compare_mut().set_scale(Scale::Auto);
    let auto = h.state().compare().chosen(&mine).expect("auto");
    let want = ftarm::model::length_scale::auto_length_scale(&panda);
    assert_eq!(auto[1].length_scale(), want);
    assert!(
        want > 0.5 && want < 2.0,
        "Panda's characteristic length {want} m"
    );
}

#[test]
fn the_window_defaults_are_quick_and_pick_two_arms() {
    let app = FtApp::default();
    assert_eq!(app.compare().config().configs, DEFAULT_CONFIGS);
    let robot = app.model().robot().clone();
    let names: Vec<String> = app
        .compare()
        .chosen(&robot)
        .expect("defaults")
        .iter()
        .map(|r| r.name().to_owned())
        .collect();
    let want = ["pa10", "optimized"].map(|k| preset(k).expect("preset").name().to_owned());
    assert_eq!(names, want);
}

#[test]
fn a_threaded_run_equals_the_core_and_exports_its_csv() {
    let cfg = small();
    let mut app = app(&cfg);
    app.compare_mut().set_threaded(true);
    let mut h = harness(app);
    open(&mut h);
    h.get_by_label(RUN).click();
    h.run_steps(1);
    let mut deadline = Deadline::new("the threaded comparison to finish", 120, 4800);
    while h.state().compare().state() == Some(RunState::Running) {
        deadline.frame();
        std::thread::sleep(Duration::from_millis(5));
        h.run_steps(1);
    }
    assert_eq!(h.state().compare().state(), Some(RunState::Finished));
    let robots = [
        preset("pa10").expect("pa10"),
        preset("optimized").expect("o"),
    ];
    let core = compare(&robots, &cfg, Control::silent()).expect("core");
    assert_eq!(rows(&h), core);
    assert_eq!(h.state().compare().robots(), robots.as_slice());
    let csv = ftarm_app::runs::analysis_runner::Outcome::Compare(
        h.state().compare().outcome().expect("outcome"),
    )
    .to_csv();
    assert_eq!(csv, ftarm::analysis::compare::to_csv(&core));
    assert_eq!(csv.lines().count(), 3, "a header and one line per arm");
}
