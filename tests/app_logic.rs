//! Tests of the app's non-UI logic: permalinks, persisted state, the arm model.

use ftarm::model::presets::preset;
use ftarm_app::FtApp;
use ftarm_app::state::model::{ArmModel, fmt_measure};
use ftarm_app::state::{permalink, persistence};

#[test]
fn permalink_round_trips_a_preset_and_a_custom_robot() {
    let mut model = ArmModel::new(preset("pa10").expect("preset"));
    model.set_joint_deg(1, 33.5);
    model.set_locked(2, true);
    let hash = permalink::encode(&model);
    assert!(hash.starts_with("robot=pa10&theta=0,33.5,"), "{hash}");
    assert!(hash.ends_with("&lock=3"), "{hash}");
    let back = permalink::to_model(
        permalink::decode(&format!("#{hash}"))
            .expect("ok")
            .expect("some"),
    );
    assert_eq!(back.robot(), model.robot());
    assert_eq!(back.locked(), model.locked());
    for (a, b) in back.theta_deg().iter().zip(model.theta_deg()) {
        assert!((a - b).abs() < 1e-9);
    }

    let mut spec = preset("modified").expect("preset").spec().clone();
    spec.joints[6].d = 1.3;
    spec.name = "My arm & co".to_owned();
    let robot = ftarm::model::robot::Robot::new(spec).expect("valid");
    let model = ArmModel::new(robot);
    let hash = permalink::encode(&model);
    assert!(hash.starts_with("robot=json:"), "{hash}");
    let back = permalink::to_model(permalink::decode(&hash).expect("ok").expect("some"));
    assert_eq!(back.robot(), model.robot());
}

#[test]
fn bad_permalinks_are_errors_not_panics() {
    for bad in [
        "robot=nosuch",
        "robot=pa10&theta=1,2",
        "robot=pa10&theta=a,b,c,d,e,f,g",
        "robot=pa10&lock=9",
        "robot=json:%7B",
        "robot=json:%ZZ",
    ] {
        assert!(permalink::decode(bad).is_err(), "{bad} was accepted");
    }
    assert!(permalink::decode("").expect("ok").is_none());
}

/// Everything saved comes back: robot, θ, locks, ρ, speed, what a drag does, camera and frame
/// triads (each set away from its default, so a field that is not restored fails).
#[test]
fn stored_state_round_trips_and_broken_state_is_rejected() {
    use ftarm_app::state::selfmotion::{Pace, TakeOver};
    let app = FtApp::default();
    let mut stored = app.stored();
    let defaults = stored.clone();
    stored.robot = preset("modified").expect("preset").spec().clone();
    stored.theta_deg = vec![10.0, -20.0, 30.5, -40.0, 50.0, -60.0, 70.0];
    stored.locked = vec![false, true, false, false, true, false, false];
    stored.rho = 0.375;
    stored.steps_per_frame = 7;
    stored.pace = Pace::JointSpeed(1.25);
    stored.takeover = TakeOver::Continue;
    stored.camera.yaw = 1.25;
    stored.camera.pitch = 0.5;
    stored.camera.distance = 3.5;
    stored.camera.target = [0.1, -0.2, 0.3];
    stored.show_frames = !defaults.show_frames;
    for (name, changed) in [
        ("robot", stored.robot != defaults.robot),
        ("theta", stored.theta_deg != defaults.theta_deg),
        ("locks", stored.locked != defaults.locked),
        ("rho", stored.rho != defaults.rho),
        ("speed", stored.steps_per_frame != defaults.steps_per_frame),
        ("pace", stored.pace != defaults.pace),
        ("takeover", stored.takeover != defaults.takeover),
        ("camera", stored.camera != defaults.camera),
    ] {
        assert!(changed, "{name} is set away from its default");
    }
    let text = persistence::to_text(&stored);
    let mut restored = FtApp::default();
    restored.load_saved(&text);
    assert_eq!(restored.notice(), None);
    let back = restored.stored();
    assert_eq!(back.robot, stored.robot);
    for (a, b) in back.theta_deg.iter().zip(&stored.theta_deg) {
        assert!((a - b).abs() < 1e-9, "θ {a} vs {b}");
    }
    assert_eq!(back.locked, stored.locked);
    assert_eq!(back.rho, stored.rho);
    assert_eq!(back.steps_per_frame, stored.steps_per_frame);
    assert_eq!(back.pace, stored.pace);
    assert_eq!(back.takeover, stored.takeover);
    assert_eq!(back.camera, stored.camera);
    assert_eq!(back.show_frames, stored.show_frames);
    assert_eq!(restored.model().robot().spec(), &stored.robot);
    for bad in [
        "",
        "not json",
        "{\"version\": 99}",
        &text.replace("\"version\":1", "\"version\":0"),
        &text.replace("\"rho\":0.375", "\"rho\":-1.0"),
        &text.replace("\"locked\":[false,", "\"locked\":["),
        &text.replace("{\"JointSpeed\":1.25}", "\"Slow\""),
    ] {
        assert!(persistence::parse(bad).is_err(), "accepted {bad}");
        // The app keeps its defaults and says why.
        let mut app = FtApp::default();
        app.load_saved(bad);
        let notice = app.notice().expect("a notice");
        assert!(notice.starts_with("Saved state discarded"), "{notice}");
        assert_eq!(app.stored(), defaults);
    }
}

/// A malformed permalink is ignored with a notice that says why, and the app keeps its robot
/// and θ; a good one wins over the saved state.
#[test]
fn a_malformed_permalink_shows_a_notice_and_keeps_the_state() {
    for bad in ["#robot=nosuch", "#robot=pa10&theta=1,2", "#robot=json:%7B"] {
        let mut app = FtApp::default();
        let before = app.stored();
        app.open_link(bad);
        let notice = app.notice().expect("a notice");
        assert!(notice.starts_with("Link ignored: "), "{bad}: {notice}");
        assert_eq!(app.stored(), before, "{bad} changed the state");
    }
    let mut app = FtApp::default();
    app.open_link("#");
    assert_eq!(app.notice(), None);
    let mut saved = app.stored();
    saved.theta_deg = vec![1.0; 7];
    app.load_saved(&persistence::to_text(&saved));
    app.open_link("#robot=pa10&theta=0,30,0,-90,0,0,0&lock=2");
    assert_eq!(app.notice(), None);
    assert_eq!(app.model().robot().name(), "PA-10");
    assert!((app.model().theta_deg()[1] - 30.0).abs() < 1e-9);
    assert!(app.model().locked()[1]);
}

#[test]
fn the_model_never_shows_nan_and_wraps_free_joints() {
    let mut model = ArmModel::new(preset("optimized").expect("preset"));
    let before = model.theta().to_vec();
    let mut theta = before.clone();
    theta[0] = f64::NAN;
    model.set_theta(&theta);
    assert_eq!(model.theta(), &before[..], "NaN accepted");
    theta[0] = 400_f64.to_radians();
    model.set_theta(&theta);
    assert!((model.theta_deg()[0] - 40.0).abs() < 1e-9);
    assert_eq!(fmt_measure(f64::NAN), "—");
}

#[test]
fn robot_file_names_are_tidy() {
    use ftarm_app::state::file_io::file_name;
    assert_eq!(
        file_name("Optimized (Table III)"),
        "optimized_table_iii.json"
    );
    assert_eq!(file_name("PA-10"), "pa_10.json");
    assert_eq!(file_name("  "), "robot.json");
}

/// `pace=` sets the shown self-motion's joint speed or `fast`; `speed=` alone (the benchmark
/// links) means fast at that many steps per frame; a saved state without a pace (older
/// builds) gets the default 0.5 rad/s; bad paces are refused by name.
#[test]
fn pace_links_and_old_saved_states() {
    use ftarm_app::state::selfmotion::Pace;
    let mut app = FtApp::default();
    assert_eq!(app.state().motion.pace, Pace::JointSpeed(0.5));
    app.open_link("#robot=optimized&pace=0.8");
    assert_eq!(app.state().motion.pace, Pace::JointSpeed(0.8));
    app.open_link("#robot=optimized&pace=fast");
    assert_eq!(app.state().motion.pace, Pace::Fast);
    let mut app = FtApp::default();
    app.open_link("#robot=optimized&speed=5&play=1&repeat=1");
    assert_eq!(app.state().motion.pace, Pace::Fast);
    assert_eq!(app.state().motion.steps_per_frame, 5);
    app.open_link("#robot=optimized&pace=1000");
    assert_eq!(app.state().motion.pace, Pace::JointSpeed(20.0), "clamped");
    for bad in [
        "robot=pa10&pace=-1",
        "robot=pa10&pace=slow",
        "robot=pa10&pace=NaN",
    ] {
        let e = permalink::decode(bad).expect_err(bad);
        assert!(e.contains("pace"), "{e}");
    }
    let text = persistence::to_text(&FtApp::default().stored());
    let old = text.replace(",\"pace\":{\"JointSpeed\":0.5}", "");
    assert_ne!(old, text, "the pace was in the saved text: {text}");
    let mut restored = FtApp::default();
    restored.load_saved(&old);
    assert_eq!(restored.notice(), None);
    assert_eq!(restored.state().motion.pace, Pace::JointSpeed(0.5));
}

/// A state saved by an older build (version 1, the document written field by field before
/// the app kept a `State`) loads into the `State` through its serde form, and the `State`
/// serialises back to the same document; through serde a bad field is refused with the
/// reason, and the app restores the old text without a notice.
#[test]
fn a_version_1_saved_state_loads_into_the_state_and_serialises_back_the_same() {
    use ftarm_app::state::State;
    use ftarm_app::state::selfmotion::{MotionSettings, Pace, TakeOver};
    let spec = serde_json::to_string(preset("pa10").expect("preset").spec()).expect("json");
    let old = format!(
        "{{\"version\":1,\"robot\":{spec},\"theta_deg\":[0.0,30.0,0.0,-90.0,0.0,45.0,0.0],\
         \"locked\":[false,true,false,false,false,false,false],\"rho\":0.25,\
         \"steps_per_frame\":9,\"pace\":{{\"JointSpeed\":1.5}},\"takeover\":\"Continue\",\
         \"camera\":{{\"yaw\":1.0,\"pitch\":0.25,\"distance\":4.0,\"target\":[0.0,0.0,0.5]}},\
         \"show_frames\":true}}"
    );
    let state: State = serde_json::from_str(&old).expect("a version-1 state loads");
    assert_eq!(state.model.robot().name(), "PA-10");
    let theta = state.model.theta_deg();
    for (a, b) in theta.iter().zip([0.0, 30.0, 0.0, -90.0, 0.0, 45.0, 0.0]) {
        // Stored in degrees, held in radians: one rounding each way.
        assert!((a - b).abs() < 1e-12, "θ {a} vs {b}");
    }
    assert!(state.model.locked()[1]);
    assert_eq!(
        state.motion,
        MotionSettings {
            rho: 0.25,
            pace: Pace::JointSpeed(1.5),
            steps_per_frame: 9,
            takeover: TakeOver::Continue,
        }
    );
    assert_eq!(state.view.camera.yaw, 1.0);
    assert_eq!(state.view.camera.target, [0.0, 0.0, 0.5]);
    assert!(state.view.show_frames);
    let mut back = serde_json::to_value(&state).expect("serialises");
    let mut want: serde_json::Value = serde_json::from_str(&old).expect("json");
    let (bt, wt) = (back["theta_deg"].take(), want["theta_deg"].take());
    assert_eq!(back, want, "the same document, θ aside");
    for (a, b) in bt
        .as_array()
        .expect("θ")
        .iter()
        .zip(wt.as_array().expect("θ"))
    {
        let (a, b) = (a.as_f64().expect("a number"), b.as_f64().expect("a number"));
        assert!((a - b).abs() < 1e-12, "θ {a} vs {b}");
    }
    let bad = old.replace("\"rho\":0.25", "\"rho\":-1.0");
    let e = serde_json::from_str::<State>(&bad).expect_err("ρ < 0");
    assert!(e.to_string().contains("saved ρ is invalid"), "{e}");
    let mut app = FtApp::default();
    app.load_saved(&old);
    assert_eq!(app.notice(), None);
    assert_eq!(app.state().motion, state.motion);
    assert_eq!(app.state().view, state.view);
    assert_eq!(app.model().robot().name(), "PA-10");
}
