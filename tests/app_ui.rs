//! Headless UI tests of the visualiser (egui_kittest, no GPU: the 3D view uses its flat
//! fallback). They drive the app through its accessibility tree like a user would.

use egui_kittest::Harness;
use egui_kittest::kittest::Queryable as _;
use ftarm::model::presets::preset;
use ftarm_app::FtApp;
use ftarm_app::panels::dh_editor::cell_name;
use ftarm_app::panels::joint_panel::slider_name;
use ftarm_app::panels::readouts::k_text;
use ftarm_app::panels::selfmotion_panel;
use ftarm_app::state::model::ArmModel;

fn harness(app: FtApp) -> Harness<'static, FtApp> {
    let mut h = Harness::builder()
        .with_size(egui::vec2(1500.0, 1000.0))
        .build_ui_state(|ui, app: &mut FtApp| app.show(ui), app);
    h.run_steps(2);
    h
}

fn optimized_at(theta_deg: &[f64]) -> FtApp {
    let robot = preset("optimized").expect("preset");
    let theta: Vec<f64> = theta_deg.iter().map(|d| d.to_radians()).collect();
    FtApp::with_model(ArmModel::with_theta(robot, &theta).expect("valid θ"))
}

#[test]
fn moving_a_slider_changes_theta_and_the_k_readout() {
    let mut h = harness(FtApp::default());
    let k0 = h.state().model().report().k;
    let label0 = k_text(h.state().model().report());
    assert!(!h.query_all_by_label(&label0).collect::<Vec<_>>().is_empty());

    h.get_by_label(&slider_name(2)).set_value_accesskit(100.0);
    h.run_steps(2);

    let theta = h.state().model().theta_deg();
    assert!((theta[2] - 100.0).abs() < 1e-9, "θ3 = {}", theta[2]);
    let k1 = h.state().model().report().k;
    assert!((k1 - k0).abs() > 1e-4, "K did not change: {k0} → {k1}");
    let label1 = k_text(h.state().model().report());
    assert_ne!(label0, label1);
    assert!(
        !h.query_all_by_label(&label1).collect::<Vec<_>>().is_empty(),
        "the K readout shows {label1}"
    );
}

#[test]
fn play_from_a_fixed_start_on_the_table_iii_arm_raises_k() {
    let start = [0.0, 40.0, 100.0, 300.0, 300.0, 250.0, 90.0];
    let mut h = harness(optimized_at(&start));
    let k0 = h.state().model().report().k;
    h.get_by_label(selfmotion_panel::PLAY).click();
    h.run_steps(20);
    let app = h.state();
    assert!(
        app.selfmotion().total_steps() > 0,
        "no steps taken: running {}, notice {:?}, error {:?}, finish {:?}",
        app.selfmotion().is_running(),
        app.selfmotion().notice(),
        app.selfmotion().error(),
        app.selfmotion().finish()
    );
    let k1 = app.model().report().k;
    assert!(k1 > k0 + 1e-3, "K did not rise: {k0} → {k1}");
    // The sliders follow: the model's θ is the stepper's θ.
    assert_ne!(app.model().theta_deg(), start.to_vec());
    // The end effector held still (eq. 8 moves only in the nullspace).
    let (dp, dr) = app.selfmotion().drift();
    assert!(dp < 1e-8 && dr < 1e-8, "pose drift {dp} m, {dr} rad");
}

#[test]
fn dragging_a_slider_while_running_pauses() {
    let start = [0.0, 40.0, 100.0, 300.0, 300.0, 250.0, 90.0];
    let mut app = optimized_at(&start);
    // Fast at one step per frame: still running after three frames of 0.25 s.
    app.state_mut().motion.pace = ftarm_app::state::selfmotion::Pace::Fast;
    app.state_mut().motion.steps_per_frame = 1;
    let mut h = harness(app);
    h.get_by_label(selfmotion_panel::PLAY).click();
    h.run_steps(3);
    let sm = h.state().selfmotion();
    assert!(
        sm.is_running(),
        "not running: steps {}, finish {:?}, notice {:?}",
        sm.total_steps(),
        sm.finish(),
        sm.notice()
    );
    h.get_by_label(&slider_name(0)).set_value_accesskit(10.0);
    h.run_steps(2);
    assert!(!h.state().selfmotion().is_running());
    assert!(
        h.state()
            .selfmotion()
            .notice()
            .is_some_and(|n| n.contains("joint 1"))
    );
}

#[test]
fn a_preset_switch_loads_the_robot_at_home() {
    let mut h = harness(FtApp::default());
    assert_eq!(h.state().model().robot().name(), "Optimized (Table III)");
    h.get_by_label("PA-10 (Table I)").click();
    h.run_steps(2);
    let app = h.state();
    assert_eq!(app.model().robot().name(), "PA-10");
    let home: Vec<f64> = app
        .model()
        .robot()
        .home()
        .iter()
        .map(|t| t.to_degrees())
        .collect();
    assert_eq!(app.model().theta_deg(), home);
    // PA-10 has K ≡ 0 (Table I: joint 4's column is needed everywhere), F = 4, at home and
    // after a slider moves it off the home singularity; the readout says K = 0.0000.
    let m = app.model().report();
    assert!(m.k.abs() < 1e-12, "PA-10 K at home = {}", m.k);
    assert!(h.query_all_by_label_contains("K = 0.0000").next().is_some());
    // θ3 and θ5 off zero too: with only the pitch joints moved the arm is planar and the
    // failures of joints 2 and 6 are zero as well, so the tie rule reports F = 2.
    h.state_mut().model_mut().set_joint_deg(1, 30.0);
    h.state_mut().model_mut().set_joint_deg(2, 25.0);
    h.state_mut().model_mut().set_joint_deg(3, -60.0);
    h.state_mut().model_mut().set_joint_deg(4, -35.0);
    h.state_mut().model_mut().set_joint_deg(5, 40.0);
    h.run_steps(2);
    let m = h.state().model().report().clone();
    // The app's report is the core's one report of the configuration, as the CLI and Python
    // print it.
    let model = h.state().model();
    assert_eq!(
        m,
        ftarm::report::ConfigReport::of_robot(model.robot(), model.theta())
    );
    assert!(
        m.singular_values[5] > 1e-3,
        "not singular: σ6 = {}",
        m.singular_values[5]
    );
    assert!(m.k.abs() < 1e-12, "PA-10 K = {}", m.k);
    assert_eq!(m.worst(), 3, "F = 4 on PA-10: {:?}", m.sigma_fail);
    assert!(h.query_all_by_label_contains("K = 0.0000").next().is_some());
}

#[test]
fn a_bad_dh_entry_shows_an_error_and_keeps_the_last_valid_robot() {
    let mut h = harness(FtApp::default());
    let before = h.state().model().robot().clone();
    let cell = cell_name(1, 1); // joint 2, a
    h.get_by_label(&cell).focus();
    h.run_steps(1);
    h.get_by_label(&cell).type_text("x");
    h.run_steps(2);
    assert_eq!(
        h.state().model().robot(),
        &before,
        "robot changed on a bad entry"
    );
    assert!(h.state().robot_panel().draft.has_errors());
    assert!(
        !h.query_all_by_label_contains("is not a number")
            .collect::<Vec<_>>()
            .is_empty(),
        "no inline error shown"
    );
    // Limits the wrong way round parse but do not validate.
    let mut h = harness(FtApp::default());
    h.get_by_label(&cell_name(0, 4)).focus();
    h.run_steps(1);
    h.get_by_label(&cell_name(0, 4)).type_text("90");
    h.run_steps(1);
    h.get_by_label(&cell_name(0, 5)).focus();
    h.run_steps(1);
    h.get_by_label(&cell_name(0, 5)).type_text("-90");
    h.run_steps(2);
    assert_eq!(h.state().model().robot(), &before);
    assert!(
        !h.query_all_by_label_contains("must be below")
            .collect::<Vec<_>>()
            .is_empty(),
        "no validation error shown"
    );
}

#[test]
fn a_good_dh_entry_changes_the_robot_and_keeps_theta() {
    let mut h = harness(FtApp::default());
    let theta = h.state().model().theta_deg();
    let cell = cell_name(6, 2); // joint 7, d = 1.1
    h.get_by_label(&cell).focus();
    h.run_steps(1);
    h.get_by_label(&cell).type_text("5");
    h.run_steps(2);
    let app = h.state();
    assert!((app.model().robot().joints()[6].d - 1.15).abs() < 1e-12);
    assert_eq!(app.model().theta_deg(), theta);
    assert!(!app.robot_panel().draft.has_errors());
}

#[test]
fn sliders_respect_joint_limits() {
    let mut spec = preset("pa10").expect("preset").spec().clone();
    spec.joints[0].limits_deg = Some([-90.0, 90.0]);
    let robot = ftarm::model::robot::Robot::new(spec).expect("valid");
    let mut h = harness(FtApp::with_model(ArmModel::new(robot)));
    h.get_by_label(&slider_name(0)).set_value_accesskit(120.0);
    h.run_steps(2);
    assert!((h.state().model().theta_deg()[0] - 90.0).abs() < 1e-9);
    // A joint without limits gets ±360°.
    h.get_by_label(&slider_name(1)).set_value_accesskit(500.0);
    h.run_steps(2);
    assert!((h.state().model().theta_deg()[1] - 360.0).abs() < 1e-9);
}

#[test]
fn the_convention_switch_rebuilds_the_robot() {
    let mut h = harness(FtApp::default());
    assert_eq!(h.state().model().robot().convention().name(), "standard");
    h.get_by_label("modified").click();
    h.run_steps(2);
    let app = h.state();
    assert_eq!(app.model().robot().convention().name(), "modified");
    assert!(!app.robot_panel().draft.has_errors());
    assert!(app.model().report().k.is_finite());
}

#[test]
fn locking_a_joint_of_a_7_joint_arm_leaves_no_self_motion() {
    let start = [0.0, 40.0, 100.0, 300.0, 300.0, 250.0, 90.0];
    let mut h = harness(optimized_at(&start));
    h.get_by_label(&ftarm_app::panels::joint_panel::lock_name(3))
        .click();
    h.run_steps(1);
    assert!(h.state().model().locked()[3]);
    h.get_by_label(selfmotion_panel::PLAY).click();
    h.run_steps(10);
    // Six free joints of a 7-joint arm leave no nullspace: the stepper says so and stops.
    let app = h.state();
    assert_eq!(app.selfmotion().total_steps(), 0);
    assert_eq!(
        app.selfmotion().finish(),
        Some(ftarm::stepper::Finish::NoSelfMotion)
    );
    assert!((app.model().theta_deg()[3] - 300.0).abs() < 1e-9);
    assert!(
        !h.query_all_by_label_contains("no nullspace")
            .collect::<Vec<_>>()
            .is_empty(),
        "the finish message is not shown"
    );
}

#[test]
fn a_locked_joint_stays_put_while_the_others_self_move() {
    // An 8-joint arm keeps a 1-D self-motion with one joint locked.
    let mut spec = preset("optimized").expect("preset").spec().clone();
    spec.joints.insert(
        0,
        ftarm::model::spec::JointSpec {
            alpha_deg: 0.0,
            a: 1.0,
            d: 0.5,
            theta_offset_deg: 0.0,
            limits_deg: None,
            name: None,
        },
    );
    spec.home_deg = Some(vec![30.0, 0.0, 40.0, 100.0, 300.0, 300.0, 250.0, 90.0]);
    let robot = ftarm::model::robot::Robot::new(spec).expect("valid");
    let mut h = harness(FtApp::with_model(ArmModel::new(robot)));
    h.get_by_label(&ftarm_app::panels::joint_panel::lock_name(4))
        .click();
    h.run_steps(1);
    h.get_by_label(selfmotion_panel::PLAY).click();
    h.run_steps(10);
    let app = h.state();
    let theta = app.model().theta_deg();
    assert!(
        app.selfmotion().total_steps() > 0,
        "{:?}",
        app.selfmotion().finish()
    );
    assert_eq!(app.model().locked_indices(), vec![4]);
    assert!(
        (theta[4] - 300.0).abs() < 1e-9,
        "a locked joint moved: {theta:?}"
    );
    assert!(
        (theta[2] - 40.0).abs() > 1e-6,
        "joint 3 did not move: {theta:?}"
    );
}

/// The Load JSON path (`robot_panel.rs`): a broken, an invalid and an unreadable file each show
/// an error that names the file and keep the robot and θ; a valid file is loaded at its home.
#[test]
fn a_bad_robot_file_shows_an_error_and_keeps_the_robot() {
    use ftarm_app::state::file_io::Loaded;
    let mut h = harness(FtApp::default());
    let before = h.state().stored();
    for (text, reason) in [
        (
            Ok("{\"name\": \"x\", \"joints\": [".to_owned()),
            "invalid robot JSON",
        ),
        (
            Ok("{\"name\":\"x\",\"joints\":[{\"alpha_deg\":0,\"a\":1e9,\"d\":0}]}".to_owned()),
            "joints",
        ),
        (
            Ok(
                "{\"name\":\"x\",\"joints\":[{\"alpha_deg\":0,\"a\":1,\"d\":0,\"colour\":1}]}"
                    .to_owned(),
            ),
            "unknown field `colour`",
        ),
        (Err("permission denied".to_owned()), "permission denied"),
    ] {
        h.state_mut().robot_panel_mut().files_mut().deliver(Loaded {
            name: "bad-robot.json".to_owned(),
            text,
        });
        h.run_steps(2);
        let status = h.state().robot_panel().status().cloned();
        let Some(Err(message)) = status else {
            panic!("no error for a bad file: {status:?}");
        };
        assert!(
            message.starts_with("bad-robot.json: ") && message.contains(reason),
            "{message}"
        );
        assert!(
            h.query_by_label_contains(&message).is_some(),
            "the error is shown"
        );
        assert_eq!(h.state().stored(), before, "the robot and θ stay");
    }
    let good = preset("modified").expect("preset").spec().to_json();
    h.state_mut().robot_panel_mut().files_mut().deliver(Loaded {
        name: "good.json".to_owned(),
        text: Ok(good),
    });
    h.run_steps(2);
    assert_eq!(
        h.state().robot_panel().status().cloned(),
        Some(Ok("loaded good.json".to_owned()))
    );
    let robot = preset("modified").expect("preset");
    assert_eq!(h.state().model().robot().spec(), robot.spec());
}

/// The status's `inputs`: what the browser tests wait on. A click on Play counts
/// one press, one release and one click at its position (and plays); a key press counts; a
/// file that reaches the app counts as a load.
#[test]
fn the_status_counts_the_inputs_the_app_received() {
    use ftarm_app::state::file_io::Loaded;
    let mut h = harness(FtApp::default());
    let inputs = |h: &Harness<'static, FtApp>| h.state().status().expect("status").inputs;
    let i0 = inputs(&h);
    assert_eq!((i0.presses, i0.releases, i0.clicks, i0.keys), (0, 0, 0, 0));
    let play = h.state().status().expect("status").play.expect("play");
    let pos = egui::pos2(play[0] + play[2] / 2.0, play[1] + play[3] / 2.0);
    let button = |pressed| egui::Event::PointerButton {
        pos,
        button: egui::PointerButton::Primary,
        pressed,
        modifiers: egui::Modifiers::default(),
    };
    h.event(egui::Event::PointerMoved(pos));
    h.step();
    assert_eq!(inputs(&h).pointer, Some([pos.x, pos.y]));
    h.event(button(true));
    h.event(button(false));
    h.run_steps(2);
    let i1 = inputs(&h);
    assert_eq!((i1.presses, i1.releases, i1.clicks), (1, 1, 1), "{i1:?}");
    assert_eq!(i1.last_click, Some([pos.x, pos.y]));
    assert!(h.state().selfmotion().is_running(), "the click played");
    h.event(egui::Event::Key {
        key: egui::Key::A,
        physical_key: None,
        pressed: true,
        repeat: false,
        modifiers: egui::Modifiers::default(),
    });
    h.run_steps(1);
    assert_eq!(inputs(&h).keys, 1);
    // The file counters are the process's (other tests may load files at the same time).
    let loads = inputs(&h).loads;
    h.state_mut().robot_panel_mut().files_mut().deliver(Loaded {
        name: "good.json".to_owned(),
        text: Ok(preset("modified").expect("preset").spec().to_json()),
    });
    h.run_steps(2);
    assert!(inputs(&h).loads > loads, "{:?}", inputs(&h));
}
