//! Real arms in the app: URDF files loaded through the Load… path and by a drop,
//! the chain picker of an ambiguous file, bad files, Save as URDF…, the grouped presets, joint
//! names on the chart and the sliders, URDF permalinks, the DH editor on an imported arm and
//! the camera that frames a 1 m and a 5 m arm alike. egui_kittest, no GPU.

use std::path::{Path, PathBuf};
use std::sync::Arc;

use egui_kittest::Harness;
use egui_kittest::kittest::Queryable as _;
use rand::rngs::SmallRng;
use rand::{Rng, SeedableRng};

use ftarm::model::presets::{PRESETS, PresetGroup, preset};
use ftarm::model::robot::Robot;
use ftarm::model::urdf::{ChainChoice, UrdfChain, UrdfDocument};
use ftarm::reference::kinematics::Kinematics;
use ftarm::reference::measures::analyze;
use ftarm_app::FtApp;
use ftarm_app::panels::chain_picker::{self, tip_label};
use ftarm_app::panels::dh_editor::cell_name;
use ftarm_app::panels::failure_chart;
use ftarm_app::panels::joint_panel::{slider_label, slider_name};
use ftarm_app::panels::readouts::k_text;
use ftarm_app::panels::robot_panel::{self, preset_label};
use ftarm_app::state::file_io::{Loaded, TextKind};
use ftarm_app::state::permalink;
use ftarm_app::view3d::{arm_mesh, camera};

fn data(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("crates/ftarm/tests/data/urdf")
        .join(name)
}

fn read(name: &str) -> String {
    std::fs::read_to_string(data(name)).expect("test file")
}

fn loaded(name: &str) -> Loaded {
    Loaded {
        name: name.rsplit('/').next().unwrap_or(name).to_owned(),
        text: Ok(read(name)),
    }
}

fn harness(app: FtApp) -> Harness<'static, FtApp> {
    let mut h = Harness::builder()
        .with_size(egui::vec2(1500.0, 1000.0))
        .build_ui_state(|ui, app: &mut FtApp| app.show(ui), app);
    h.run_steps(2);
    h
}

/// Hands the app a file exactly as the Load… button does once the file is read.
fn offer(h: &mut Harness<'static, FtApp>, file: Loaded) {
    h.state_mut().robot_panel_mut().offer(file);
    h.run_steps(2);
}

/// `a` and `b` are the same robot up to JSON's last digit: names, source, convention and
/// limits equal, every length and angle, the base and tool frames within 1e-12, and the same
/// fσm at q_test to 1e-12. (serde_json's default float parser, without `float_roundtrip`, may
/// read a number one ulp away from what it wrote: 0.36441999999999997 → 0.36442.)
fn assert_same_robot(a: &Robot, b: &Robot) {
    let (sa, sb) = (a.spec(), b.spec());
    assert_eq!(sa.name, sb.name);
    assert_eq!(sa.description, sb.description);
    assert_eq!(sa.convention, sb.convention);
    assert_eq!(sa.joints.len(), sb.joints.len());
    let close = |x: f64, y: f64| (x - y).abs() <= 1e-12 * x.abs().max(1.0);
    for (ja, jb) in sa.joints.iter().zip(&sb.joints) {
        assert_eq!(ja.name, jb.name);
        assert!(close(ja.alpha_deg, jb.alpha_deg) && close(ja.a, jb.a) && close(ja.d, jb.d));
        assert!(close(ja.theta_offset_deg, jb.theta_offset_deg));
        assert_eq!(ja.limits_deg.is_some(), jb.limits_deg.is_some());
        if let (Some(la), Some(lb)) = (ja.limits_deg, jb.limits_deg) {
            assert!(
                close(la[0], lb[0]) && close(la[1], lb[1]),
                "{la:?} vs {lb:?}"
            );
        }
    }
    for (fa, fb) in [(a.base(), b.base()), (a.tool_frame(), b.tool_frame())] {
        assert!((fa.translation - fb.translation).abs().max() < 1e-12);
        assert!((fa.rotation - fb.rotation).abs().max() < 1e-12);
    }
    assert_eq!(sa.base.is_some(), sb.base.is_some());
    for (x, y) in fail_sigmas(a, &Q_TEST).iter().zip(fail_sigmas(b, &Q_TEST)) {
        assert!((x - y).abs() < 1e-12, "fσm {x} vs {y}");
    }
}

fn fail_sigmas(robot: &Robot, theta: &[f64]) -> Vec<f64> {
    analyze(&Kinematics::new(robot, theta).jacobian())
        .measures
        .sigma_fail
}

/// q_test and the oracle ᶠσm (f = 1…7) of §11 of the commercial-arms note, from an independent
/// numpy code over the published tables, to 6 decimals.
const Q_TEST: [f64; 7] = [0.3, -0.5, 0.7, -1.2, 0.4, 1.1, -0.6];
const PANDA_ORACLE: [f64; 7] = [
    0.086883, 0.049215, 0.023722, 0.005934, 0.086111, 0.044816, 0.068138,
];
const BAXTER_ORACLE: [f64; 7] = [
    0.113047, 0.104462, 0.189058, 0.005609, 0.128719, 0.073563, 0.177170,
];

fn assert_oracle(robot: &Robot, oracle: &[f64; 7], what: &str) {
    let s = fail_sigmas(robot, &Q_TEST);
    for (f, (a, b)) in s.iter().zip(oracle).enumerate() {
        assert!(
            (a - b).abs() < 5.1e-7,
            "{what}: fσm of joint {} = {a}, oracle {b}",
            f + 1
        );
    }
}

#[test]
fn a_urdf_file_loads_with_its_names_limits_and_the_oracle_values() {
    let mut h = harness(FtApp::default());
    offer(&mut h, loaded("panda.urdf"));
    let app = h.state();
    let robot = app.model().robot().clone();
    assert_eq!(robot.dof(), 7, "{:?}", app.robot_panel().status());
    assert_eq!(robot.joint_name(0), "panda_joint1");
    assert!(
        robot
            .spec()
            .description
            .as_deref()
            .is_some_and(|d| d.contains("panda.urdf")),
        "source {:?}",
        robot.spec().description
    );
    // The sliders span the file's limits, in degrees.
    let doc = UrdfDocument::parse(&read("panda.urdf"), "panda.urdf").expect("parses");
    let chain = UrdfChain::new(&doc, &ChainChoice::default()).expect("chain");
    for (i, axis) in chain.axes.iter().enumerate() {
        let [lo, hi] = axis.limits.expect("limited").map(f64::to_degrees);
        let range = app.model().range_deg(i);
        assert!(
            (range[0] - lo).abs() < 1e-9 && (range[1] - hi).abs() < 1e-9,
            "joint {}: slider {range:?}, file [{lo}, {hi}]",
            i + 1
        );
        assert_eq!(
            app.status().map(|s| s.ranges_deg[i]),
            Some(range),
            "status ranges"
        );
    }
    // θ = 0 is the file's zero pose (joint 4's range, [−176°, −4°], clamps it to −4°).
    let theta = app.model().theta_deg();
    assert!(
        theta[0].abs() < 1e-12
            && (theta[3] - chain.axes[3].limits.expect("l")[1].to_degrees()).abs() < 1e-9
    );
    // The sliders show the joint names, and a slider stops at the file's limit.
    assert!(
        h.query_by_label("θ1 panda_joint1").is_some(),
        "no named slider label"
    );
    assert_eq!(slider_label(&robot, 6), "θ7 panda_joint7");
    h.get_by_label(&slider_name(0)).set_value_accesskit(1000.0);
    h.run_steps(2);
    let hi = chain.axes[0].limits.expect("l")[1].to_degrees();
    let t0 = h.state().model().theta_deg()[0];
    assert!((t0 - hi).abs() < 1e-9, "θ1 = {t0}, limit {hi}");
    // The K readout follows; at q_test the imported arm gives the note's oracle values.
    h.state_mut().model_mut().set_theta(&Q_TEST);
    h.run_steps(2);
    assert_eq!(
        h.state().model().theta(),
        &Q_TEST[..],
        "q_test is inside the Panda's limits"
    );
    assert_oracle(h.state().model().robot(), &PANDA_ORACLE, "panda.urdf");
    let shown = &h.state().model().report().sigma_fail;
    assert_eq!(shown, &fail_sigmas(h.state().model().robot(), &Q_TEST));
    let label = k_text(h.state().model().report());
    assert!(
        h.query_all_by_label(&label).next().is_some(),
        "no K readout {label}"
    );
    assert_eq!(
        h.state().status().map(|s| s.joint_names.clone()),
        Some((1..=7).map(|i| format!("panda_joint{i}")).collect())
    );
}

/// A file dropped onto the window, as egui-winit hands it over (a path natively).
#[derive(Debug)]
struct Dropped(PathBuf);

impl egui::DroppedFile for Dropped {
    fn path(&self) -> &Path {
        &self.0
    }

    fn bytes(&self) -> Result<Vec<u8>, String> {
        std::fs::read(&self.0).map_err(|e| e.to_string())
    }
}

#[test]
fn a_dropped_urdf_or_json_file_loads() {
    let mut h = harness(FtApp::default());
    h.input_mut()
        .dropped_files
        .push(Arc::new(Dropped(data("xarm7.urdf"))));
    h.run_steps(2);
    let app = h.state();
    assert_eq!(app.model().robot().dof(), 7);
    assert_eq!(app.model().robot().joint_name(0), "joint1");
    assert!(
        app.robot_panel()
            .status()
            .is_some_and(|s| s.as_ref().is_ok_and(|s| s.contains("xarm7.urdf"))),
        "{:?}",
        app.robot_panel().status()
    );
    // The imported chain equals the xArm 7 preset (the test file was written from it).
    let xarm = preset("xarm7").expect("preset");
    let mut rng = SmallRng::seed_from_u64(7);
    for _ in 0..100 {
        let q: Vec<f64> = (0..7).map(|_| rng.random_range(-3.0..3.0)).collect();
        let (a, b) = (fail_sigmas(app.model().robot(), &q), fail_sigmas(&xarm, &q));
        for (x, y) in a.iter().zip(&b) {
            assert!((x - y).abs() < 1e-12, "{x} vs {y}");
        }
    }
    // A dropped JSON robot loads too.
    let json = Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/robots/pa10.json");
    h.input_mut().dropped_files.push(Arc::new(Dropped(json)));
    h.run_steps(2);
    assert_eq!(h.state().model().robot().name(), "PA-10");
}

#[test]
fn an_ambiguous_urdf_opens_the_chain_picker_and_loads_the_chosen_chain() {
    let mut h = harness(FtApp::default());
    let before = h.state().model().robot().clone();
    offer(&mut h, loaded("baxter.urdf"));
    let app = h.state();
    assert_eq!(
        app.model().robot(),
        &before,
        "an ambiguous file replaced the robot"
    );
    let status = app.robot_panel().status().cloned();
    assert!(
        status.as_ref().is_some_and(|s| s
            .as_ref()
            .is_err_and(|e| e.contains("baxter.urdf") && e.contains("not unique"))),
        "{status:?}"
    );
    let picker = app.robot_panel().picker().expect("the picker is open");
    assert_eq!(picker.base(), "torso");
    assert_eq!(picker.tip(), None, "two arms: no tip preselected");
    let tips: Vec<&str> = picker.tips().iter().map(|t| t.link.as_str()).collect();
    assert!(
        tips.contains(&"left_flange") && tips.contains(&"right_flange"),
        "{tips:?}"
    );
    assert!(
        picker.bases().iter().any(|b| b == "left_link0"),
        "{:?}",
        picker.bases()
    );
    let left = picker
        .tips()
        .iter()
        .find(|t| t.link == "left_flange")
        .expect("left")
        .clone();
    assert_eq!(left.joints, 7);
    let picker_status = app
        .status()
        .and_then(|s| s.chain_picker.clone())
        .expect("status");
    assert_eq!(picker_status.file, "baxter.urdf");

    // Choose the left arm in the list and load it.
    h.get_by_label(&tip_label(&left)).click();
    h.run_steps(1);
    h.get_by_label(chain_picker::LOAD).click();
    h.run_steps(2);
    let app = h.state();
    let robot = app.model().robot();
    assert_eq!(robot.dof(), 7);
    assert_eq!(robot.joint_name(0), "left_joint1");
    assert!(
        app.robot_panel().picker().is_none(),
        "the picker stays open"
    );
    assert!(
        robot.spec().base.is_some(),
        "the torso → arm mount is the base frame"
    );
    // q_test lies outside Baxter's joint-4 limits (the sliders would clamp it): check the robot.
    assert_oracle(robot, &BAXTER_ORACLE, "baxter.urdf, torso → left_flange");

    // Choose chain… reopens it; another base (the left arm's mount) gives the same arm.
    h.get_by_label(robot_panel::CHOOSE_CHAIN).click();
    h.run_steps(1);
    let p = h
        .state_mut()
        .robot_panel_mut()
        .picker_mut()
        .expect("reopened");
    p.set_base("left_link0");
    assert_eq!(
        p.tip(),
        Some("left_flange"),
        "one deepest tip below left_link0"
    );
    h.run_steps(1);
    h.get_by_label(chain_picker::LOAD).click();
    h.run_steps(2);
    assert_oracle(
        h.state().model().robot(),
        &BAXTER_ORACLE,
        "baxter.urdf, left_link0 → left_flange",
    );
}

#[test]
fn other_ambiguous_files_open_the_picker_too() {
    for file in ["jaco2_7dof.urdf", "iiwa14.urdf"] {
        let mut h = harness(FtApp::default());
        let before = h.state().model().robot().clone();
        offer(&mut h, loaded(file));
        let app = h.state();
        assert_eq!(app.model().robot(), &before, "{file}");
        let picker = app
            .robot_panel()
            .picker()
            .unwrap_or_else(|| panic!("{file}: no picker"));
        assert!(picker.tips().len() >= 2, "{file}: {:?}", picker.tips());
        assert!(picker.tips().iter().all(|t| t.joints >= 2));
        assert!(
            !h.query_all_by_label_contains("not unique")
                .collect::<Vec<_>>()
                .is_empty()
        );
    }
}

#[test]
fn a_bad_file_shows_its_error_and_keeps_the_robot() {
    let cases = [
        ("bad/not_xml.urdf", "not_xml.urdf"),
        ("bad/xacro.urdf", "xacro"),
        ("bad/cycle.urdf", "cycle.urdf"),
        ("bad/two_parents.urdf", "two parents"),
        ("bad/two_roots.urdf", "two_roots.urdf"),
        ("bad/missing_link.urdf", "missing link"),
        ("bad/bad_number.urdf", "bad_number.urdf"),
        ("bad/truncated.urdf", "truncated.urdf"),
        ("bad/prismatic_in_chain.urdf", "joint 'slide'"),
        ("bad/mimic_in_chain.urdf", "mimic"),
        ("bad/floating_in_chain.urdf", "floating_in_chain.urdf"),
        ("bad/no_revolute.urdf", "no_revolute.urdf"),
        ("bad/zero_axis.urdf", "zero_axis.urdf"),
        ("bad/inverted_limits.urdf", "inverted_limits.urdf"),
        ("bad/not_robot.urdf", "not_robot.urdf"),
    ];
    let mut h = harness(FtApp::default());
    let before = h.state().model().robot().clone();
    for (file, needle) in cases {
        offer(&mut h, loaded(file));
        let app = h.state();
        assert_eq!(app.model().robot(), &before, "{file} replaced the robot");
        let err = match app.robot_panel().status() {
            Some(Err(e)) => e.clone(),
            other => panic!("{file}: status {other:?}"),
        };
        let name = file.rsplit('/').next().expect("name");
        assert!(
            err.contains(name),
            "{file}: the error does not name the file: {err}"
        );
        assert!(err.contains(needle), "{file}: {err}");
        assert!(
            h.query_by_label(&format!("Error: {err}")).is_some(),
            "{file}: the error is not shown"
        );
    }
    // A robot JSON with a bad field and an unreadable file too.
    offer(
        &mut h,
        Loaded {
            name: "arm.json".to_owned(),
            text: Ok(
                r#"{"name": "x", "joints": [{"alpha_deg": "ninety", "a": 0, "d": 0}]}"#.to_owned(),
            ),
        },
    );
    let err = format!("{:?}", h.state().robot_panel().status());
    assert!(
        err.contains("arm.json") && err.contains("joints[0].alpha_deg"),
        "{err}"
    );
    offer(
        &mut h,
        Loaded {
            name: "huge.urdf".to_owned(),
            text: Err("file is 10485760 bytes; robot files are limited to 8 MiB".to_owned()),
        },
    );
    let err = format!("{:?}", h.state().robot_panel().status());
    assert!(err.contains("huge.urdf") && err.contains("8 MiB"), "{err}");
    assert_eq!(h.state().model().robot(), &before);
}

/// Save as URDF… writes `to_urdf`; loading that file back gives the same fσm at random
/// configurations to 1e-12 (the Table III arm, and an imported arm with a moved joint).
#[test]
fn save_as_urdf_round_trips_through_load() {
    let mut h = harness(FtApp::default());
    let mut robots = vec![h.state().model().robot().clone()];
    offer(&mut h, loaded("panda.urdf"));
    // Move joint 3 by editing its DH row (d).
    let cell = cell_name(2, 2);
    h.get_by_label(&cell).focus();
    h.run_steps(1);
    h.get_by_label(&cell).type_text("5");
    h.run_steps(2);
    let edited = h.state().model().robot().clone();
    assert_ne!(edited.spec().joints[2].d, robots[0].spec().joints[2].d);
    assert_eq!(
        edited.joint_name(2),
        "panda_joint3",
        "the DH editor dropped the names"
    );
    robots.push(edited);
    robots.push(preset("wam7").expect("preset"));
    let mut rng = SmallRng::seed_from_u64(13);
    for robot in robots {
        let (name, text) = robot_panel::robot_file(&robot, TextKind::Urdf);
        assert!(name.ends_with(".urdf") && text.contains("<robot"), "{name}");
        let mut h = harness(FtApp::default());
        offer(
            &mut h,
            Loaded {
                name: name.clone(),
                text: Ok(text),
            },
        );
        let back = h.state().model().robot().clone();
        assert_eq!(
            back.dof(),
            robot.dof(),
            "{name}: {:?}",
            h.state().robot_panel().status()
        );
        let mut worst = 0.0_f64;
        for _ in 0..200 {
            let q: Vec<f64> = (0..robot.dof())
                .map(|_| rng.random_range(-3.2..3.2))
                .collect();
            for (a, b) in fail_sigmas(&robot, &q).iter().zip(fail_sigmas(&back, &q)) {
                worst = worst.max((a - b).abs());
            }
        }
        assert!(worst < 1e-12, "{name}: round trip differs by {worst:e}");
    }
}

#[test]
fn presets_are_grouped_paper_and_commercial_with_their_source() {
    let h = harness(FtApp::default());
    let y = |label: &str| h.get_by_label(label).rect().center().y;
    let paper = y("Paper");
    let commercial = y("Commercial");
    assert!(paper < commercial);
    assert_eq!(
        PRESETS
            .iter()
            .filter(|p| p.group == PresetGroup::Commercial)
            .count(),
        10
    );
    for p in PRESETS {
        let at = y(preset_label(p.key));
        match p.group {
            PresetGroup::Paper => {
                assert!(paper < at && at < commercial, "{} not under Paper", p.key);
            }
            PresetGroup::Commercial => {
                assert!(commercial < at, "{} not under Commercial", p.key);
            }
        }
    }
    let mut h = h;
    h.get_by_label("Panda").click();
    h.run_steps(2);
    let robot = h.state().model().robot().clone();
    assert_eq!(robot.spec(), preset("panda").expect("preset").spec());
    let source = robot.spec().description.clone().expect("a source");
    assert!(source.contains("Franka"), "{source}");
    assert!(
        h.query_by_label(&format!("Source: {source}")).is_some(),
        "source not shown"
    );
    assert_eq!(
        h.state().status().and_then(|s| s.robot_source.clone()),
        Some(source)
    );
}

#[test]
fn chart_bars_are_labelled_with_joint_numbers_or_names() {
    let text = read("baxter.urdf");
    let choice = ChainChoice {
        base: None,
        tip: Some("left_flange".to_owned()),
    };
    let baxter =
        ftarm::model::urdf::robot_from_urdf(&text, "baxter.urdf", &choice).expect("imports");
    let names: Vec<String> = (1..=7).map(|i| format!("left_joint{i}")).collect();
    assert_eq!(failure_chart::bar_labels(&baxter, |_| true), names);
    // Too wide for the bars: the shared prefix goes.
    let short: Vec<String> = (1..=7).map(|i| format!("joint{i}")).collect();
    assert_eq!(failure_chart::bar_labels(&baxter, |s| s.len() <= 6), short);
    let numbers: Vec<String> = (1..=7).map(|i| i.to_string()).collect();
    assert_eq!(
        failure_chart::bar_labels(&baxter, |s| s.len() <= 2),
        numbers
    );
    // A robot without names: numbers.
    let table3 = preset("optimized").expect("preset");
    assert_eq!(failure_chart::bar_labels(&table3, |_| true), numbers);
    assert_eq!(slider_label(&table3, 0), "θ1");
    assert_eq!(slider_label(&baxter, 3), "θ4 left_joint4");
}

#[test]
fn a_urdf_robot_permalink_reopens_it() {
    let mut h = harness(FtApp::default());
    offer(&mut h, loaded("baxter.urdf"));
    let left = h
        .state()
        .robot_panel()
        .picker()
        .and_then(|p| p.tips().iter().find(|t| t.link == "left_flange").cloned())
        .expect("picker");
    h.get_by_label(&tip_label(&left)).click();
    h.run_steps(1);
    h.get_by_label(chain_picker::LOAD).click();
    h.run_steps(2);
    h.state_mut().model_mut().set_theta(&Q_TEST);
    h.state_mut().model_mut().set_locked(2, true);
    h.run_steps(2);
    let app = h.state();
    let hash = app.status().map(|s| s.link.clone()).expect("status");
    assert_eq!(hash, permalink::encode(app.model()));
    assert!(hash.starts_with("robot=json:"), "{hash}");
    let back = permalink::to_model(permalink::decode(&hash).expect("ok").expect("some"));
    // Names, base and tool frames and the source survive.
    assert_same_robot(back.robot(), app.model().robot());
    assert_eq!(back.locked(), app.model().locked());
    for (a, b) in back.theta_deg().iter().zip(app.model().theta_deg()) {
        assert!((a - b).abs() < 1e-4, "θ {a} vs {b}");
    }
    // The saved state (a reload) keeps it too.
    let restored = ftarm_app::state::persistence::parse(&ftarm_app::state::persistence::to_text(
        &app.stored(),
    ))
    .expect("restores");
    assert_same_robot(restored.model.robot(), app.model().robot());
    for (a, b) in restored.model.theta().iter().zip(app.model().theta()) {
        assert!((a - b).abs() < 1e-12, "θ {a} vs {b} (stored in degrees)");
    }
    let again = FtApp::with_model(back);
    let h2 = harness(again);
    assert_eq!(h2.state().model().robot().joint_name(6), "left_joint7");
    assert!((h2.state().model().report().k - app.model().report().k).abs() < 1e-6);
}

#[test]
fn the_dh_editor_keeps_working_on_an_imported_arm() {
    let mut h = harness(FtApp::default());
    offer(&mut h, loaded("sawyer.urdf"));
    let before = h.state().model().robot().clone();
    assert_eq!(before.dof(), 7);
    let theta = h.state().model().theta_deg();
    let cell = cell_name(6, 1); // joint 7, a = 0
    h.get_by_label(&cell).focus();
    h.run_steps(1);
    h.get_by_label(&cell).type_text(".25");
    h.run_steps(2);
    let app = h.state();
    let after = app.model().robot();
    assert!(
        !app.robot_panel().draft.has_errors(),
        "{:?}",
        app.robot_panel().draft.errors()
    );
    assert_eq!(before.spec().joints[6].a, 0.0);
    assert_eq!(after.spec().joints[6].a, 0.25);
    assert_eq!(after.spec().base, before.spec().base);
    assert_eq!(after.tool_frame().rotation, before.tool_frame().rotation);
    for i in 0..7 {
        assert_eq!(after.joint_name(i), before.joint_name(i));
    }
    assert_eq!(app.model().theta_deg(), theta);
}

/// The camera frames the arm on load and on a preset switch: the farthest point of the arm lies
/// at `camera::FILL` of the view for the 1.4 m-reach Panda and the 6 m-reach Table III arm
/// alike, and the grid spacing scales with the arm.
#[test]
fn the_camera_frames_a_small_and_a_large_arm_alike() {
    let mut h = harness(FtApp::default());
    let fill = |h: &Harness<'static, FtApp>| h.state().view().extent();
    let table3 = fill(&h);
    let reach3 = arm_mesh::reach(h.state().model());
    h.get_by_label(preset_label("panda")).click();
    h.run_steps(3);
    let panda = fill(&h);
    let reach_p = arm_mesh::reach(h.state().model());
    assert!(reach3 > 3.0 * reach_p, "reaches {reach3} and {reach_p}");
    for (what, e) in [("Table III", table3), ("Panda", panda)] {
        assert!(
            (e - camera::FILL).abs() < 0.01,
            "{what}: the arm fills {e} of the view, not {}",
            camera::FILL
        );
    }
    assert!(arm_mesh::spacing(reach3) > 2.0 * arm_mesh::spacing(reach_p));
    // A URDF load frames the arm too, after the user zoomed away.
    h.state_mut().state_mut().view.camera.zoom(0.3);
    h.run_steps(1);
    assert!(
        fill(&h) < 0.5,
        "zooming out did not shrink the arm: {}",
        fill(&h)
    );
    offer(&mut h, loaded("wam7.urdf"));
    h.run_steps(1);
    let e = fill(&h);
    assert!((e - camera::FILL).abs() < 0.01, "WAM: {e}");
    // Switching presets back and forth keeps framing (the camera is per arm, not kept).
    h.get_by_label(preset_label("optimized")).click();
    h.run_steps(3);
    assert!((fill(&h) - camera::FILL).abs() < 0.01);
}

/// A commercial or URDF arm stands on the floor at its mounting point (nothing of it below the
/// grid at its zero pose); the paper's arms, whose world origin is inside the shoulder, on a
/// pedestal a quarter reach below it.
#[test]
fn mounted_arms_stand_on_the_floor_and_the_papers_arms_on_a_pedestal() {
    let text = read("panda.urdf");
    let imported =
        ftarm::model::urdf::robot_from_urdf(&text, "panda.urdf", &ChainChoice::default())
            .expect("imports");
    for robot in [
        imported,
        preset("panda").expect("preset"),
        preset("iiwa7").expect("preset"),
    ] {
        let model =
            ftarm_app::state::model::ArmModel::with_theta(robot.clone(), &[0.0; 7]).expect("valid");
        let reach = arm_mesh::reach(&model);
        assert!(arm_mesh::is_mounted(&model, reach), "{}", robot.name());
        assert_eq!(arm_mesh::ground(&model, reach), 0.0);
        let scene = arm_mesh::build(&model, true);
        let low = scene
            .cylinders
            .iter()
            .flat_map(|c| [c.from.z, c.to.z])
            .fold(f32::INFINITY, f32::min);
        assert!(
            low > -1e-4,
            "{}: part of the arm at z = {low}",
            robot.name()
        );
    }
    for key in ["pa10", "optimized"] {
        let model = ftarm_app::state::model::ArmModel::new(preset(key).expect("preset"));
        let reach = arm_mesh::reach(&model);
        assert!(!arm_mesh::is_mounted(&model, reach), "{key}");
        assert_eq!(arm_mesh::ground(&model, reach), -0.25 * reach);
    }
}
