//! Tests of the app's non-UI logic: permalinks, persisted state, the arm model.

use ftarm::model::presets::preset;
use ftarm_app::model::{ArmModel, fmt_measure};
use ftarm_app::{FtApp, permalink, persistence};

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

#[test]
fn stored_state_round_trips_and_broken_state_is_rejected() {
    let app = FtApp::default();
    let text = persistence::to_text(&app.stored());
    let restored = persistence::parse(&text).expect("round trip");
    assert_eq!(restored.model.robot(), app.model().robot());
    for bad in [
        "",
        "not json",
        "{\"version\": 99}",
        &text.replace("\"version\":1", "\"version\":0"),
        &text.replace("\"rho\":1.0", "\"rho\":-1.0"),
        &text.replace("\"locked\":[false,", "\"locked\":["),
    ] {
        assert!(persistence::parse(bad).is_err(), "accepted {bad}");
    }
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
    use ftarm_app::file_io::file_name;
    assert_eq!(
        file_name("Optimized (Table III)"),
        "optimized_table_iii.json"
    );
    assert_eq!(file_name("PA-10"), "pa_10.json");
    assert_eq!(file_name("  "), "robot.json");
}

/// The app's `?kernelbench` times the same workload as `ftarm bench` (`ftarm::workload`).
#[test]
fn app_kernel_bench_reports_every_figure() {
    let robot = preset("optimized").expect("preset");
    let b = ftarm_app::kernel_bench::run(&robot);
    for (name, x) in [
        ("k_per_s", b.k_per_s),
        ("threshold_per_s", b.threshold_per_s),
        ("stepper_step_per_s", b.stepper_step_per_s),
    ] {
        assert!(x > 0.0 && x.is_finite(), "{name} = {x}");
    }
    assert_eq!(b.configurations, 20_000);
}
