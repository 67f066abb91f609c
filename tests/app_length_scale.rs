//! The length-scale control, headless (egui_kittest): *auto*, a typed L and
//! *1 m* change the robot's L; K and the readouts are then those of the core at that L (and
//! back to the paper's bits at 1 m); the status, the permalink and a later DH edit keep L.

use egui_kittest::Harness;
use egui_kittest::kittest::Queryable as _;
use ftarm::model::length_scale::auto_length_scale;
use ftarm::reference::kinematics::Kinematics;
use ftarm::reference::measures::analyze;
use ftarm_app::FtApp;
use ftarm_app::panels::dh_editor::cell_name;
use ftarm_app::panels::length_scale_control::{self, AUTO, FIELD, ONE};
use ftarm_app::state::permalink;

fn harness(app: FtApp) -> Harness<'static, FtApp> {
    let mut h = Harness::builder()
        .with_size(egui::vec2(1500.0, 1000.0))
        .build_ui_state(|ui, app: &mut FtApp| app.show(ui), app);
    h.run_steps(2);
    h
}

/// K of the app's robot and θ from the reference path.
fn reference_k(h: &Harness<'static, FtApp>) -> f64 {
    let m = h.state().model();
    analyze(&Kinematics::new(m.robot(), m.theta()).jacobian())
        .measures
        .k
}

#[test]
fn auto_a_typed_value_and_one_metre_set_l_and_k_follows() {
    let mut h = harness(FtApp::default());
    let k1 = h.state().model().report().k;
    assert_eq!(h.state().model().robot().length_scale(), 1.0);
    assert!(h.query_by_label("L = 1 m").is_some());
    let auto = auto_length_scale(h.state().model().robot());
    assert!(
        (auto - 5.1).abs() < 1e-12,
        "Table III: 2 + 2 + 1.1 m, got {auto}"
    );

    h.get_by_label(AUTO).click();
    h.run_steps(2);
    let robot = h.state().model().robot().clone();
    assert_eq!(robot.length_scale(), auto);
    let k_auto = h.state().model().report().k;
    assert_eq!(k_auto, reference_k(&h), "K at L = auto is the core's");
    assert!(
        (k_auto - k1).abs() > 1e-3,
        "L changed nothing: K {k1} → {k_auto}"
    );
    let text = length_scale_control::text(&robot);
    assert_eq!(text, "L = 5.1 m");
    assert!(h.query_by_label(&text).is_some());
    let status = h.state().status().expect("status");
    assert_eq!(status.length_scale, auto);
    // The permalink carries L (the spec differs from the preset's, so it is written out).
    let link = permalink::decode(&status.link)
        .expect("decodes")
        .expect("a link");
    assert_eq!(permalink::to_model(link).robot().length_scale(), auto);

    // A DH edit afterwards keeps L.
    let cell = cell_name(6, 2); // joint 7, d
    h.get_by_label(&cell).focus();
    h.run_steps(1);
    h.get_by_label(&cell).type_text("5");
    h.run_steps(3);
    let edited = h.state().model().robot();
    assert_ne!(
        edited.joints()[6].d,
        robot.joints()[6].d,
        "the edit took effect"
    );
    assert_eq!(edited.length_scale(), auto, "the edit kept L");

    h.get_by_label(FIELD).set_value_accesskit(0.5);
    h.run_steps(2);
    assert_eq!(h.state().model().robot().length_scale(), 0.5);
    assert_eq!(h.state().model().report().k, reference_k(&h));

    h.get_by_label(ONE).click();
    h.run_steps(2);
    assert_eq!(h.state().model().robot().length_scale(), 1.0);
    assert_eq!(h.state().model().report().k, reference_k(&h));
}

#[test]
fn the_default_is_one_metre_and_gives_the_papers_bits() {
    let h = harness(FtApp::default());
    let robot = h.state().model().robot();
    assert_eq!(robot.length_scale(), 1.0);
    assert_eq!(
        robot.spec().length_scale,
        None,
        "the preset itself, untouched"
    );
    assert_eq!(h.state().model().report().k, reference_k(&h));
}
