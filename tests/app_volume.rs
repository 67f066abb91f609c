//! Headless tests of the workspace volume in the 3D view (egui_kittest): a 3-D grid
//! run from the Analyses window fills the view coarse to fine; the threshold slider and the
//! clipping plane change what is drawn, counted against the core's cells; result files load
//! for this robot and are refused, by name, for another robot or length scale; the picture's
//! crop and the box mesh.

mod deadline;

use deadline::Deadline;

use egui_kittest::Harness;
use egui_kittest::kittest::Queryable as _;
use ftarm::analysis::Control;
use ftarm::analysis::slice::SliceQuantity;
use ftarm::analysis::volume::{VolumeConfig, VolumeResult, volume};
use ftarm::model::presets::preset;
use ftarm::model::robot::Robot;
use ftarm::study::result_file::{ResultBody, ResultFile};
use ftarm_app::FtApp;
use ftarm_app::panels::analysis_panel::{Kind, OPEN, START};
use ftarm_app::runs::analysis_runner::{Outcome, RunState};
use ftarm_app::state::file_io::Loaded;
use ftarm_app::state::model::ArmModel;
use ftarm_app::view3d::volume_view::{
    CLIP, CLIP_OFFSET, DEFAULT_THRESHOLD_PCT, THRESHOLD, VolumeView, clip_axis_name,
};

fn optimized() -> Robot {
    preset("optimized").expect("preset")
}

fn harness(app: FtApp) -> Harness<'static, FtApp> {
    let mut h = Harness::builder()
        .with_size(egui::vec2(1500.0, 1000.0))
        .with_step_dt(1.0 / 60.0)
        .build_ui_state(|ui, app: &mut FtApp| app.show(ui), app);
    h.run_steps(2);
    h
}

/// A small grid of the Table III arm from its home: 4³ cells (32 inside the ball), 2
/// orientations each.
fn small_config() -> VolumeConfig {
    VolumeConfig {
        resolution: 4,
        orientations: 2,
        ik_starts: 2,
        seed: 5,
        ..VolumeConfig::default()
    }
}

/// The cells of `v` with `quantity` ≥ `pct` and, when `clip_z`, z (about the ball's centre)
/// ≤ 0: what the view should draw, counted from the core's cells.
fn expected(v: &VolumeResult, quantity: SliceQuantity, pct: f64, clip_z: bool) -> usize {
    v.cells
        .iter()
        .filter(|c| v.complete(c))
        .filter(|c| c.percent(quantity).is_some_and(|p| p >= pct))
        .filter(|c| !clip_z || c.position[2] - v.centre[2] <= 0.0)
        .count()
}

#[test]
fn a_grid_run_fills_the_view_and_the_threshold_and_clipping_plane_count_what_is_drawn() {
    let mut app = FtApp::with_model(ArmModel::new(optimized()));
    {
        let a = app.analyses_mut();
        a.set_threaded(false);
        a.set_kind(Kind::Volume);
        *a.volume_config_mut() = small_config();
        // Every cell, those with no share included (the default hides them).
        assert_eq!(a.volume.view.threshold_pct, DEFAULT_THRESHOLD_PCT);
        a.volume.view.threshold_pct = 0.0;
    }
    let mut h = harness(app);
    h.get_by_label(OPEN).click();
    h.run_steps(2);
    h.get_by_label(START).click();
    h.run_steps(1);
    // Coarse to fine: once the centre cell is done every cell is drawn, those not computed
    // yet with the shares of their nearest completed coarser cell (faded), fewer and fewer.
    let mut frames = Vec::new();
    let mut deadline = Deadline::new("the volume run to finish", 120, 4800);
    while h.state().analyses().state() == Some(RunState::Running) {
        h.run_steps(1);
        let v = &h.state().analyses().volume.view;
        frames.push((h.state().view().cells_drawn(), v.estimated()));
        deadline.frame();
    }
    h.run_steps(2);
    let Some(Outcome::Volume(v)) = h.state().analyses().outcome() else {
        panic!("no volume outcome");
    };
    assert_eq!(v.cells.len(), 32, "cells inside the ball");
    assert!(
        frames.windows(2).all(|w| w[0].1 >= w[1].1 || w[0].0 == 0),
        "{frames:?}"
    );
    assert!(
        frames.iter().any(|&(d, e)| d == 32 && 0 < e && e < 32),
        "a partial grid, filled from coarser cells, was drawn: {frames:?}"
    );
    assert_eq!(h.state().analyses().volume.view.estimated(), 0);
    let all = h.state().view().cells_drawn();
    assert_eq!(
        all,
        expected(&v, SliceQuantity::FaultTolerantGlobal, 0.0, false)
    );
    assert_eq!(all, 32);
    // Colour by the reachable share and hide the cells below 50 %.
    h.get_by_label(SliceQuantity::Reachable.label()).click();
    h.get_by_label(THRESHOLD).set_value_accesskit(50.0);
    h.run_steps(2);
    let above = expected(&v, SliceQuantity::Reachable, 50.0, false);
    assert!(0 < above && above < all, "{above} of {all} at ≥ 50 %");
    assert_eq!(h.state().view().cells_drawn(), above);
    // Clip at z = 0, keeping the half below.
    h.get_by_label(CLIP).click();
    h.get_by_label(&clip_axis_name(2)).click();
    h.get_by_label(CLIP_OFFSET).set_value_accesskit(0.0);
    h.run_steps(2);
    let clipped = expected(&v, SliceQuantity::Reachable, 50.0, true);
    assert!(0 < clipped && clipped < above, "{clipped} of {above}");
    assert_eq!(h.state().view().cells_drawn(), clipped);
    let status = h.state().status().and_then(|s| s.volume.clone());
    let status = status.expect("a volume status");
    assert_eq!((status.kind.as_str(), status.points), ("volume", 32));
    assert_eq!((status.drawn, status.cells_drawn), (clipped, clipped));
    assert_eq!(status.clip, Some(("z".to_owned(), 0.0)));
    // Hidden: nothing is drawn, the selection stays.
    h.get_by_label("show in the 3D view").click();
    h.run_steps(2);
    assert_eq!(h.state().view().cells_drawn(), 0);
}

/// The result file of a small grid of `robot`, as JSON and as CSV.
fn result_file(robot: &Robot) -> (ResultFile, VolumeResult) {
    let config = small_config();
    let v = volume(robot, robot.home(), &config, Control::silent()).expect("volume");
    let file = ResultFile::new(robot, robot.home(), &config, ResultBody::Volume(v.clone()))
        .expect("result file");
    (file, v)
}

/// An app showing `robot` with the Analyses window on its volume tab, `text` delivered as
/// the file `name`.
fn load(robot: Robot, name: &str, text: String) -> Harness<'static, FtApp> {
    let mut app = FtApp::with_model(ArmModel::new(robot));
    app.analyses_mut().set_kind(Kind::Volume);
    app.analyses_mut().open = true;
    app.analyses_mut().volume.view.threshold_pct = 0.0;
    app.analyses_mut().volume.deliver(Loaded {
        name: name.to_owned(),
        text: Ok(text),
    });
    harness(app)
}

fn message(h: &Harness<'static, FtApp>) -> Result<String, String> {
    h.state()
        .analyses()
        .volume
        .message()
        .cloned()
        .expect("a message")
}

#[test]
fn result_files_load_for_this_robot_and_are_refused_for_another_robot_or_length_scale() {
    let (file, v) = result_file(&optimized());
    let complete = v.cells.iter().filter(|c| v.complete(c)).count();
    for (name, text) in [("v.json", file.to_json()), ("v.csv", file.to_csv())] {
        let h = load(optimized(), name, text);
        assert!(message(&h).is_ok(), "{:?}", message(&h));
        let source = h.state().analyses().volume.view.source().expect("loaded");
        assert_eq!(source.cloud.points.len(), complete, "{name}");
        assert_eq!(h.state().view().cells_drawn(), complete, "{name}");
        // The design point is the tool at the file's design configuration (eq. 18).
        let tool = ftarm::solvers::ik::end_frame(&optimized(), optimized().home()).translation;
        assert_eq!(source.design_point, Some(tool.into()));
        assert!(h.query_by_label_contains("32 of 32 points drawn").is_some());
        // Export grid CSV…: every point, whatever is hidden, with the three shares.
        let csv = h.state().analyses().volume.view.to_csv().expect("csv");
        let rows: Vec<&str> = csv.lines().filter(|l| !l.starts_with('#')).collect();
        assert_eq!(rows[0], "x,y,z,reach_pct,ft_global_pct,ft_local_pct");
        assert_eq!(rows.len(), complete + 1);
        let p = source.cloud.points[0];
        let first: Vec<f64> = rows[1]
            .split(',')
            .map(|x| x.parse().expect("number"))
            .collect();
        assert!((first[0] - p.position[0]).abs() < 1e-5 && (first[3] - p.reach_pct).abs() < 1e-3);
    }
    let panda = preset("panda").expect("preset");
    let h = load(panda.clone(), "v.json", file.to_json());
    let e = message(&h).expect_err("another robot");
    assert!(
        e.contains("v.json") && e.contains(optimized().name()) && e.contains(panda.name()),
        "{e}"
    );
    assert!(h.state().analyses().volume.view.source().is_none());
    assert_eq!(h.state().view().cells_drawn(), 0);
    let scaled = optimized().with_length_scale(5.1).expect("L");
    let e = message(&load(scaled, "v.json", file.to_json())).expect_err("another L");
    assert!(e.contains("length scale") && e.contains("5.1"), "{e}");
    let mut broken = file.to_json();
    broken.truncate(broken.len() / 2);
    let e = message(&load(optimized(), "half.json", broken)).expect_err("truncated");
    assert!(e.contains("half.json"), "{e}");
}

#[test]
fn boxes_are_sorted_far_to_near_and_rebuilt_only_when_something_changes() {
    let (file, _) = result_file(&optimized());
    let mut view = VolumeView::default();
    view.set_source(ftarm_app::view3d::volume_view::VolumeSource {
        cloud: std::sync::Arc::new(file.cloud()),
        label: "test".to_owned(),
        design_point: None,
    });
    let eye = glam::Vec3::new(10.0, 8.0, 6.0);
    let a = view.batch(eye).expect("a batch");
    let depth = |c: &ftarm_app::view3d::arm_mesh::CellInstance| {
        c.centre_size[0] + c.centre_size[1] + c.centre_size[2]
    };
    assert!(
        a.cells
            .windows(2)
            .all(|w| depth(&w[0]) <= depth(&w[1]) + 1e-4)
    );
    let again = view.batch(glam::Vec3::new(9.0, 1.0, 0.5)).expect("a batch");
    assert!(
        std::sync::Arc::ptr_eq(&a, &again),
        "same octant: no rebuild"
    );
    let other = view
        .batch(glam::Vec3::new(-10.0, 8.0, 6.0))
        .expect("a batch");
    assert_ne!(other.key, a.key);
    let depth = |c: &ftarm_app::view3d::arm_mesh::CellInstance| {
        -c.centre_size[0] + c.centre_size[1] + c.centre_size[2]
    };
    assert!(
        other
            .cells
            .windows(2)
            .all(|w| depth(&w[0]) <= depth(&w[1]) + 1e-4)
    );
    view.threshold_pct = 50.0;
    let thresholded = view.batch(eye).expect("a batch");
    assert_ne!(thresholded.key, other.key);
    // A new source never reuses a key the renderer may hold (it would skip the upload).
    let mut keys = vec![a.key, other.key, thresholded.key];
    for _ in 0..2 {
        view.set_source(ftarm_app::view3d::volume_view::VolumeSource {
            cloud: std::sync::Arc::new(file.cloud()),
            label: "again".to_owned(),
            design_point: None,
        });
        keys.push(view.batch(eye).expect("a batch").key);
    }
    let mut unique = keys.clone();
    unique.sort_unstable();
    unique.dedup();
    assert_eq!(unique.len(), keys.len(), "{keys:?}");
}

#[test]
fn the_box_mesh_winds_outward_and_the_picture_is_the_views_crop() {
    let cube = ftarm_app::view3d::arm_mesh::unit_cube();
    assert_eq!(cube.len(), 36);
    for t in cube.chunks_exact(3) {
        let p: Vec<glam::Vec3> = t.iter().map(|v| glam::Vec3::from(v.pos)).collect();
        let n = (p[1] - p[0]).cross(p[2] - p[0]).normalize();
        assert!((n - glam::Vec3::from(t[0].normal)).length() < 1e-6, "{t:?}");
        assert!(p.iter().all(|q| q.abs().max_element() == 0.5));
    }
    // A 4 × 3 screenshot at 2 pixels per point; the view is the point rect (0.5, 0.5)–(1.5, 1.5).
    let pixels: Vec<egui::Color32> = (0..12)
        .map(|i| egui::Color32::from_rgb(i * 20, 255 - i * 20, 7))
        .collect();
    let image = egui::ColorImage::new([4, 3], pixels.clone());
    let rect = egui::Rect::from_min_max(egui::pos2(0.5, 0.5), egui::pos2(1.5, 1.5));
    let png = ftarm_app::view3d::view_picture::png_of(&image, rect, 2.0).expect("png");
    let mut reader = png::Decoder::new(std::io::Cursor::new(png))
        .read_info()
        .expect("png header");
    let mut buf = vec![0; reader.output_buffer_size().expect("size")];
    let info = reader.next_frame(&mut buf).expect("png data");
    assert_eq!((info.width, info.height), (2, 2));
    let want: Vec<u8> = [5, 6, 9, 10]
        .iter()
        .flat_map(|&i| pixels[i].to_srgba_unmultiplied())
        .collect();
    assert_eq!(&buf[..16], &want[..]);
    let outside = egui::Rect::from_min_max(egui::pos2(10.0, 10.0), egui::pos2(20.0, 20.0));
    assert!(ftarm_app::view3d::view_picture::png_of(&image, outside, 2.0).is_err());
}

#[test]
fn a_volume_is_cleared_when_the_robot_changes() {
    let (file, _) = result_file(&optimized());
    let mut h = load(optimized(), "v.json", file.to_json());
    assert!(h.state().view().cells_drawn() > 0);
    h.get_by_label("Panda").click();
    h.run_steps(3);
    assert!(h.state().analyses().volume.view.source().is_none());
    assert_eq!(h.state().view().cells_drawn(), 0);
    let m = message(&h).expect("a notice");
    assert!(
        m.contains("cleared") && m.contains(optimized().name()),
        "{m}"
    );
}
