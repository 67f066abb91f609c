//! The velocity ellipsoids of J and ᶠJ in the 3D view, headless
//! (egui_kittest): the drawn semi-axes are the singular values of J's translational (or, with
//! the toggle, rotational) rows, with and without the worst failure's column, times L·τ; a
//! hovered bar of the fσm chart shows that failure, a click pins it; the switch hides them.
//! And the GPU side's geometry: the sphere mesh winds outward, and an instance maps it onto
//! the ellipsoid with normals along the surface's.

mod common;

use common::click_at;
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable as _;
use ftarm::model::presets::preset;
use ftarm::reference::kinematics::Kinematics;
use ftarm_app::FtApp;
use ftarm_app::diagnostics::web_status::EllipsoidStatus;
use ftarm_app::state::model::ArmModel;
use ftarm_app::view3d::arm_mesh::unit_sphere;
use ftarm_app::view3d::ellipsoids::{DRAW_SECONDS, EllipsoidShape};
use glam::{Mat3, Mat4, Vec3};
use nalgebra::DMatrix;

fn harness(app: FtApp) -> Harness<'static, FtApp> {
    let mut h = Harness::builder()
        .with_size(egui::vec2(1500.0, 1000.0))
        .build_ui_state(|ui, app: &mut FtApp| app.show(ui), app);
    h.run_steps(2);
    h
}

fn status(h: &Harness<'static, FtApp>) -> EllipsoidStatus {
    h.state().status().expect("a status").ellipsoids.clone()
}

/// The singular values (largest first) of rows `r0..r0+3` of the app's J without column
/// `failed`, times L·τ: the drawn semi-axes, derived independently of the app's eigen path.
fn expected(h: &Harness<'static, FtApp>, r0: usize, failed: Option<usize>) -> Vec<f64> {
    let model = h.state().model();
    let j = Kinematics::new(model.robot(), model.theta()).jacobian();
    let cols: Vec<usize> = (0..j.ncols()).filter(|&k| Some(k) != failed).collect();
    let b = DMatrix::from_fn(3, cols.len(), |r, c| j[(r0 + r, cols[c])]);
    let mut s: Vec<f64> = b.singular_values().iter().copied().collect();
    s.sort_by(|a, b| b.total_cmp(a));
    let scale = model.robot().length_scale() * f64::from(DRAW_SECONDS);
    s.iter().map(|x| x * scale).collect()
}

fn assert_axes(got: Option<[f32; 3]>, want: &[f64], what: &str) {
    let got = got.unwrap_or_else(|| panic!("{what}: no ellipsoid drawn"));
    for (g, w) in got.iter().zip(want) {
        assert!(
            (f64::from(*g) - w).abs() <= 1e-5 * want[0],
            "{what}: drawn {got:?}, SVD × L·τ {want:?}"
        );
    }
}

fn pointer_to(h: &mut Harness<'static, FtApp>, pos: egui::Pos2) {
    h.event(egui::Event::PointerMoved(pos));
    h.run_steps(2);
}

/// The centre of bar `f` (0-based), low in the plot where every bar is drawn.
fn bar(h: &Harness<'static, FtApp>, f: usize) -> egui::Pos2 {
    let [x, y, w, hgt] = h.state().status().expect("status").failure_bars[f];
    egui::pos2(x + w / 2.0, y + 0.8 * hgt)
}

#[test]
fn the_drawn_ellipsoids_are_the_singular_values_of_j_and_of_the_worst_failure() {
    for robot in ["optimized", "panda"] {
        let mut app = FtApp::with_model(ArmModel::new(preset(robot).expect("preset")));
        app.model_mut()
            .set_theta(&[0.3, -0.7, 0.4, -1.9, 0.6, 1.2, -0.5]);
        let mut h = harness(app);
        let s = status(&h);
        let worst = h.state().model().report().worst();
        assert_eq!(s.shown, 2, "{robot}: both ellipsoids are on by default");
        assert_eq!(s.motion, "translational");
        assert_eq!(
            s.failure,
            Some(worst + 1),
            "{robot}: the worst failure by default"
        );
        assert_axes(s.semi_axes_m, &expected(&h, 0, None), robot);
        assert_axes(s.failure_semi_axes_m, &expected(&h, 0, Some(worst)), robot);
        // With L = auto the drawn size stays in metres: J's linear rows shrink by 1/L and the
        // draw scale grows by L.
        let auto = ftarm::model::length_scale::auto_length_scale(h.state().model().robot());
        let scaled = h
            .state()
            .model()
            .robot()
            .with_length_scale(auto)
            .expect("L");
        h.state_mut().model_mut().replace_robot(scaled);
        h.run_steps(2);
        let t = status(&h);
        assert_axes(t.semi_axes_m, &expected(&h, 0, None), robot);
        for (a, b) in t
            .semi_axes_m
            .expect("J")
            .iter()
            .zip(s.semi_axes_m.expect("J"))
        {
            assert!(
                (a - b).abs() <= 1e-5 * b,
                "{robot}: L changed the translational size"
            );
        }
    }
}

#[test]
fn hovering_a_bar_shows_that_failure_and_a_click_pins_it() {
    let mut h = harness(FtApp::default());
    let worst = h.state().model().report().worst();
    let other = (worst + 3) % 7;
    let at = bar(&h, other);
    pointer_to(&mut h, at);
    let s = status(&h);
    assert_eq!(
        s.failure,
        Some(other + 1),
        "the hovered bar's failure is shown"
    );
    assert_axes(
        s.failure_semi_axes_m,
        &expected(&h, 0, Some(other)),
        "hovered",
    );
    let view = h.state().status().expect("status").view.expect("view");
    let away = egui::pos2(view[0] + 0.5 * view[2], view[1] + 0.5 * view[3]);
    pointer_to(&mut h, away);
    assert_eq!(status(&h).failure, Some(worst + 1), "back to the worst");

    let at = bar(&h, other);
    click_at(&mut h, at);
    pointer_to(&mut h, away);
    let s = status(&h);
    assert_eq!(
        (s.pinned, s.failure),
        (Some(other + 1), Some(other + 1)),
        "pinned"
    );
    let at = bar(&h, other);
    click_at(&mut h, at);
    pointer_to(&mut h, away);
    let s = status(&h);
    assert_eq!(
        (s.pinned, s.failure),
        (None, Some(worst + 1)),
        "a second click unpins"
    );
}

#[test]
fn the_rotational_toggle_and_the_switch() {
    let mut h = harness(FtApp::default());
    let worst = h.state().model().report().worst();
    h.get_by_label("rotational").click();
    h.run_steps(2);
    let s = status(&h);
    assert_eq!(s.motion, "rotational");
    assert_axes(s.semi_axes_m, &expected(&h, 3, None), "rotational");
    assert_axes(
        s.failure_semi_axes_m,
        &expected(&h, 3, Some(worst)),
        "rotational ᶠJ",
    );
    h.get_by_label("ellipsoids").click();
    h.run_steps(2);
    let s = status(&h);
    assert_eq!(s.shown, 0, "switched off");
    assert_eq!(s.semi_axes_m, None);
    assert!(
        h.query_by_label("rotational").is_none(),
        "the toggle hides with them"
    );
}

#[test]
fn the_sphere_mesh_winds_outward_on_the_unit_sphere() {
    let mesh = unit_sphere(24, 40);
    assert_eq!(mesh.len(), 24 * 40 * 6);
    let mut faces = 0;
    for t in mesh.chunks_exact(3) {
        let [a, b, c] = [0, 1, 2].map(|i| Vec3::from(t[i].pos));
        for v in t {
            assert!((Vec3::from(v.pos).length() - 1.0).abs() < 1e-6);
            assert_eq!(v.pos, v.normal);
        }
        let n = (b - a).cross(c - a);
        if n.length() > 1e-7 {
            assert!(n.dot(a + b + c) > 0.0, "a triangle winds inward");
            faces += 1;
        }
    }
    // The pole rows lose one of their two triangles each.
    assert_eq!(faces, 24 * 40 * 2 - 2 * 40);
}

#[test]
fn an_instance_maps_the_sphere_onto_the_ellipsoid_with_its_normals() {
    let directions = Mat3::from_quat(glam::Quat::from_euler(glam::EulerRot::XYZ, 0.3, -1.1, 0.7));
    let shape = EllipsoidShape {
        centre: Vec3::new(0.4, -0.2, 1.1),
        directions,
        semi_axes: [0.5, 0.2, 0.0],
        color: [1.0, 0.0, 0.0, 0.5],
        failure: Some(3),
    };
    let min = 0.01;
    let inst = shape.instance(min).expect("finite");
    let model = Mat4::from_cols_array_2d(&inst.model);
    let normal = Mat3::from_cols(
        Vec3::from_slice(&inst.normal[0][..3]),
        Vec3::from_slice(&inst.normal[1][..3]),
        Vec3::from_slice(&inst.normal[2][..3]),
    );
    let drawn = [0.5, 0.2, min];
    for v in unit_sphere(8, 12) {
        let p = model.transform_point3(Vec3::from(v.pos)) - shape.centre;
        // On the surface Σ (p·dᵢ / sᵢ)² = 1 (the flat axis drawn `min` thick) …
        let local: Vec<f32> = (0..3)
            .map(|i| p.dot(directions.col(i)) / drawn[i])
            .collect();
        let form: f32 = local.iter().map(|x| x * x).sum();
        assert!((form - 1.0).abs() < 1e-4, "off the surface: {form}");
        // … and the normal is along the form's gradient Σ 2 (p·dᵢ) dᵢ / sᵢ².
        let grad: Vec3 = (0..3)
            .map(|i| directions.col(i) * (local[i] / drawn[i]))
            .sum();
        let n = normal * Vec3::from(v.normal);
        assert!(
            n.normalize().dot(grad.normalize()) > 1.0 - 1e-4,
            "normal off"
        );
    }
    let bad = EllipsoidShape {
        semi_axes: [f32::NAN, 0.1, 0.1],
        ..shape
    };
    assert!(bad.instance(min).is_none());
}
