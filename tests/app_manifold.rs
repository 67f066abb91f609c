//! The Manifold window, headless (egui_kittest): tracing the Table III arm
//! at eq. 18 gives a closed loop whose best K is at least the paper's 0.366752; a click on
//! the plot moves θ along the loop with the pose fixed and K changes; "best K" goes to the
//! loop's best; a pose change makes the trace stale; a jump to another component keeps the
//! pose; a joint of seven locked leaves a single point.

mod common;
mod deadline;

use std::time::{Duration, Instant};

use common::click_at;
use deadline::Deadline;
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable as _;
use ftarm::kernel::Chain;
use ftarm::model::presets::preset;
use ftarm_app::FtApp;
use ftarm_app::diagnostics::web_status::ManifoldStatus;
use ftarm_app::panels::joint_panel::slider_name;
use ftarm_app::panels::manifold_panel;
use ftarm_app::state::model::ArmModel;

/// K at eq. 18 (Table III arm at its design configuration), as the paper prints it.
const K_EQ18: f64 = 0.366752;

fn harness(app: FtApp) -> Harness<'static, FtApp> {
    // Frames of a 60 Hz display (kittest's default step is 0.25 s), so that the glide along
    // the manifold is seen frame by frame.
    let mut h = Harness::builder()
        .with_size(egui::vec2(1600.0, 1100.0))
        .with_step_dt(1.0 / 60.0)
        .build_ui_state(|ui, app: &mut FtApp| app.show(ui), app);
    h.run_steps(2);
    h
}

/// The Table III preset at home, which is eq. 18.
fn at_eq18() -> FtApp {
    FtApp::with_model(ArmModel::new(preset("optimized").expect("preset")))
}

fn status(h: &Harness<'static, FtApp>) -> ManifoldStatus {
    h.state()
        .status()
        .and_then(|s| s.manifold.clone())
        .expect("a manifold status")
}

/// Opens the window, presses Trace and steps until the trace is done; returns its seconds.
fn trace(h: &mut Harness<'static, FtApp>) -> f64 {
    if !h.state().manifold().open {
        h.get_by_label(manifold_panel::OPEN).click();
        h.run_steps(2);
    }
    h.get_by_label(manifold_panel::TRACE).click();
    h.step();
    let mut deadline = Deadline::new("the manifold trace to finish", 120, 4800);
    while h.state().manifold().is_tracing() {
        deadline.frame();
        std::thread::sleep(Duration::from_millis(5));
        h.step();
    }
    h.run_steps(2);
    h.state().manifold().seconds().expect("seconds")
}

fn pose_distance(robot: &ftarm::model::robot::Robot, a: &[f64], b: &[f64]) -> f64 {
    let chain = Chain::new(robot);
    let (fa, fb) = (
        chain.evaluate(a).end_effector(),
        chain.evaluate(b).end_effector(),
    );
    (fa.translation - fb.translation)
        .amax()
        .max((fa.rotation - fb.rotation).amax())
}

/// Steps frames until the glide along the manifold ends; every frame's θ must hold the pose of
/// `start` and the arm must pass through distinct traced points. Returns the frames and the
/// distinct configurations shown.
fn glide_to_end(h: &mut Harness<'static, FtApp>, start: &[f64]) -> (usize, usize) {
    let robot = h.state().model().robot().clone();
    let mut frames = 0;
    let mut seen: Vec<Vec<f64>> = vec![h.state().model().theta().to_vec()];
    while h.state().manifold().is_gliding() {
        h.step();
        frames += 1;
        assert!(frames < 600, "the glide did not end in 600 frames");
        let theta = h.state().model().theta().to_vec();
        let drift = pose_distance(&robot, start, &theta);
        assert!(
            drift < 1e-8,
            "frame {frames} of the glide: the pose moved by {drift}"
        );
        if seen.last() != Some(&theta) {
            seen.push(theta);
        }
    }
    h.run_steps(2);
    (frames, seen.len())
}

#[test]
fn tracing_at_eq18_gives_a_closed_loop_through_the_papers_k() {
    let mut h = harness(at_eq18());
    let k0 = h.state().model().report().k;
    assert!((k0 - K_EQ18).abs() < 1e-6, "K at eq. 18 = {k0}");
    let secs = trace(&mut h);
    let s = status(&h);
    assert_eq!(s.partial_points, 0);
    // The thread stepped the core's job: the same manifold as `trace_manifold`.
    let core = ftarm::analysis::self_motion_manifold::trace_manifold(
        h.state().model().robot(),
        h.state().model().theta(),
        &ftarm::analysis::self_motion_manifold::ManifoldConfig {
            rho: h.state().state().motion.rho,
            starts: manifold_panel::STARTS,
            ..Default::default()
        },
        ftarm::analysis::Control::silent(),
    )
    .expect("traces");
    assert!(*h.state().manifold().manifold().expect("traced") == core);
    println!(
        "eq. 18 trace: {} points, closed {}, k_max {:.6}, {} components, length {:.3} rad, \
         {:.3} s (threaded, test build)",
        s.points, s.closed, s.k_max, s.components, s.length, secs
    );
    assert_eq!(s.state, "done");
    assert!(s.closed, "{s:?}");
    assert!(s.points > 100, "{s:?}");
    assert!(s.k_max >= K_EQ18 - 1e-9, "k_max {} < K at eq. 18", s.k_max);
    assert!(s.components >= 1);
    // The arm is on the loop, at its start.
    assert!(s.current_s.is_some_and(|x| x.abs() < 1e-9), "{s:?}");
    let m = h.state().manifold().manifold().expect("traced");
    let robot = h.state().model().robot().clone();
    let theta0 = h.state().model().theta().to_vec();
    for p in &m.components[0].points {
        assert!(pose_distance(&robot, &p.theta, &theta0) < 1e-9);
    }
}

#[test]
fn a_click_on_the_plot_moves_the_arm_along_the_loop_with_the_pose_held() {
    let mut h = harness(at_eq18());
    trace(&mut h);
    let m = h.state().manifold().manifold().expect("traced");
    let c = &m.components[0];
    let robot = h.state().model().robot().clone();
    let before = h.state().model().theta().to_vec();
    let k_before = h.state().model().report().k;
    // A point half way round the loop.
    let target = &c.points[c.points.len() / 2];
    let pos = h
        .state()
        .manifold()
        .screen_pos(target.s, 0.2)
        .expect("plot drawn");
    click_at(&mut h, pos);
    // The arm glides there through the traced points (animated: many frames, many points) in
    // at most a second of the harness's frame time.
    let (frames, shown) = glide_to_end(&mut h, &before);
    println!("the click's glide: {frames} frames at 60 Hz, {shown} traced configurations shown");
    assert!(
        frames >= 5 && shown >= 5,
        "{frames} frames, {shown} configurations shown"
    );
    let dt = f64::from(h.ctx.input(|i| i.stable_dt));
    assert!(
        frames as f64 * dt <= ftarm_app::panels::manifold_glide::MAX_SECONDS + 4.0 * dt,
        "{frames} frames of {dt} s"
    );
    let after = h.state().model().theta().to_vec();
    let k_after = h.state().model().report().k;
    let moved: f64 = before
        .iter()
        .zip(&after)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);
    assert!(moved > 0.05, "θ did not move: {before:?} → {after:?}");
    let drift = pose_distance(&robot, &before, &after);
    assert!(drift < 1e-8, "pose moved by {drift}");
    assert!(
        (k_after - k_before).abs() > 1e-4,
        "K did not change: {k_before} → {k_after}"
    );
    let s = status(&h);
    assert_eq!(
        s.state, "done",
        "the pose is the same, so the trace is not stale"
    );
    let here = s.current_s.expect("on the loop");
    assert!(
        (here - target.s).abs() < 0.1,
        "marked at s = {here}, clicked s = {}",
        target.s
    );

    // "Go to the best K on this manifold".
    h.get_by_label(manifold_panel::BEST).click();
    h.step();
    glide_to_end(&mut h, &before);
    let k_best = h.state().model().report().k;
    assert!(
        (k_best - c.best.k).abs() < 1e-9 && k_best >= K_EQ18 - 1e-9,
        "best K {k_best}, component's best {}",
        c.best.k
    );
    assert!(pose_distance(&robot, &before, h.state().model().theta()) < 1e-8);

    // Another component, if the IK starts found one: a jump keeps the pose.
    if m.components.len() > 1 {
        h.get_by_label(&manifold_panel::jump_name(1)).click();
        h.run_steps(2);
        assert!(pose_distance(&robot, &before, h.state().model().theta()) < 1e-8);
        let s = status(&h);
        assert_eq!(s.shown, 1, "{s:?}");
        assert!((h.state().model().report().k - m.components[1].best.k).abs() < 1e-9);
    } else {
        println!("one component for this pose: no jump to test");
    }

    // Moving a slider changes the pose: the trace is stale and says so.
    h.get_by_label(&slider_name(0)).set_value_accesskit(25.0);
    h.run_steps(2);
    assert_eq!(status(&h).state, "stale");
    assert!(h.query_by_label_contains("stale").is_some());
    // A stale trace's points hold the old pose: its buttons no longer move the arm.
    let moved_theta = h.state().model().theta().to_vec();
    h.get_by_label(manifold_panel::BEST).click();
    h.run_steps(2);
    assert_eq!(h.state().model().theta(), &moved_theta[..]);
}

#[test]
fn a_locked_joint_leaves_a_single_point() {
    let mut app = at_eq18();
    app.model_mut().set_locked(3, true);
    let mut h = harness(app);
    trace(&mut h);
    let s = status(&h);
    assert_eq!(s.state, "done");
    assert_eq!(s.points, 1, "{s:?}");
    assert!(!s.closed);
    let m = h.state().manifold().manifold().expect("traced");
    assert!(
        m.note
            .as_deref()
            .is_some_and(|n| n.contains("no self-motion"))
    );
}

/// The core's trace of the loop alone (no IK starts) on the Table III arm at eq. 18, timed in
/// this (test-profile) build; the window's trace adds its IK starts for other components.
#[test]
fn the_loop_alone_traces_in_milliseconds() {
    use ftarm::analysis::Control;
    use ftarm::analysis::self_motion_manifold::{ManifoldConfig, trace_manifold};
    let robot = preset("optimized").expect("preset");
    let theta = robot.home().to_vec();
    let mut best = f64::INFINITY;
    let mut points = 0;
    for _ in 0..3 {
        let t0 = Instant::now();
        let m = trace_manifold(
            &robot,
            &theta,
            &ManifoldConfig::default(),
            Control::silent(),
        )
        .expect("traced");
        best = best.min(t0.elapsed().as_secs_f64());
        points = m.components[0].points.len();
        assert!(m.components[0].closed);
    }
    let with_starts = {
        let t0 = Instant::now();
        let config = ManifoldConfig {
            starts: manifold_panel::STARTS,
            ..ManifoldConfig::default()
        };
        let m = trace_manifold(&robot, &theta, &config, Control::silent()).expect("traced");
        (t0.elapsed().as_secs_f64(), m.components.len())
    };
    println!(
        "the eq. 18 loop alone: {points} points in {:.1} ms (best of 3); with {} IK starts: {} components in {:.1} ms",
        best * 1e3,
        manifold_panel::STARTS,
        with_starts.1,
        with_starts.0 * 1e3
    );
    assert!(best < 2.0, "the loop took {best} s");
}

/// The marker follows the self-motion: eq. 8 holds the pose, so the trace through the start
/// configuration stays valid while the stepper runs, the marked s moves, and the stepper ends
/// on the loop at a K no larger than the loop's best (§IV: ∇K tracking finds a local best).
#[test]
fn the_marker_follows_the_self_motion_and_the_stepper_ends_below_the_loops_best() {
    let mut h = harness(FtApp::default());
    trace(&mut h);
    let s0 = status(&h);
    assert!(s0.closed, "{s0:?}");
    let at_start = s0.current_s.expect("the start is on its loop");
    h.get_by_label(ftarm_app::panels::selfmotion_panel::PLAY)
        .click();
    h.step();
    let mut frames = 0;
    while h.state().selfmotion().is_running() {
        frames += 1;
        assert!(frames < 2000, "still running");
        h.step();
    }
    h.run_steps(2);
    let s1 = status(&h);
    assert_eq!(s1.state, "done", "eq. 8 held the pose: {s1:?}");
    let at_end = s1.current_s.expect("the stepper's end is on the loop");
    assert!(
        (at_end - at_start).abs() > 0.1,
        "marker at {at_start} → {at_end}"
    );
    let k_end = h.state().model().report().k;
    println!(
        "default start: shown path {:.3} rad in {:.2} s, loop length {:.3} rad",
        h.state().selfmotion().travelled(),
        h.state().selfmotion().clock(),
        s1.length
    );
    println!(
        "default start: stepper ends at K = {k_end:.6}, s = {at_end:.3} rad (from s = \
         {at_start:.3}); the loop's best K = {:.9} (difference {:.1e})",
        s1.k_max,
        k_end - s1.k_max
    );
    // The loop's best is a sample refined by the core's max-min ascent on K (to 1e-10 rad
    // steps); the stepper's end (a maximum of ρK + I) lies on the loop, so it cannot pass it.
    assert!(
        k_end <= s1.k_max + 1e-9,
        "stepper K {k_end} > loop's best {} by {:e}",
        s1.k_max,
        k_end - s1.k_max
    );
}

/// Ghost arms: a dozen poses evenly spaced along the traced loop and the best one, each holding
/// the pose, drawn in the 3D view while the window is open; the checkbox hides them.
#[test]
fn ghost_arms_hold_the_pose_along_the_loop() {
    let mut h = harness(at_eq18());
    trace(&mut h);
    let robot = h.state().model().robot().clone();
    let here = h.state().model().theta().to_vec();
    let ghosts = h.state().manifold().ghosts(h.state().model());
    assert_eq!(
        ghosts.len(),
        manifold_panel::GHOSTS + 1,
        "{} ghosts",
        ghosts.len()
    );
    assert_eq!(ghosts.iter().filter(|g| g.best).count(), 1);
    let c = &h.state().manifold().manifold().expect("traced").components[0];
    for g in &ghosts {
        let drift = pose_distance(&robot, &here, &g.theta);
        assert!(drift < 1e-8, "a ghost off the pose by {drift}");
    }
    let best = ghosts.iter().find(|g| g.best).expect("best");
    assert_eq!(best.theta, c.best.theta);
    // Spread round the loop: the ghosts are pairwise apart.
    let min_gap = ghosts
        .iter()
        .enumerate()
        .flat_map(|(i, a)| ghosts[i + 1..].iter().map(move |b| (a, b)))
        .filter(|(a, b)| !(a.best || b.best))
        .map(|(a, b)| ftarm::solvers::sampling::config_distance(&a.theta, &b.theta))
        .fold(f64::INFINITY, f64::min);
    assert!(min_gap > 0.05, "two ghosts {min_gap} rad apart");
    assert_eq!(status(&h).ghosts, manifold_panel::GHOSTS + 1);
    assert_eq!(h.state().view().ghosts_drawn(), manifold_panel::GHOSTS + 1);

    h.get_by_label("ghost arms").click();
    h.run_steps(2);
    assert_eq!(status(&h).ghosts, 0);
    assert_eq!(h.state().view().ghosts_drawn(), 0);
}

#[test]
fn a_time_sliced_trace_grows_over_frames_and_equals_the_cores() {
    let mut app = at_eq18();
    app.manifold_mut().set_threaded(false);
    // One unit (at most 16 predictor–corrector iterations) a frame: deterministic frames.
    app.manifold_mut().set_frame_budget_ms(0.0);
    let mut h = harness(app);
    h.get_by_label(manifold_panel::OPEN).click();
    h.run_steps(2);
    h.get_by_label(manifold_panel::TRACE).click();
    h.step();
    // Every frame steps the job for a few milliseconds: the trace takes many frames, each
    // showing the points so far.
    let mut seen = Vec::new();
    let mut drawn = false;
    while h.state().manifold().is_tracing() {
        let s = status(&h);
        assert_eq!(s.state, "tracing");
        assert_eq!(s.partial_points, h.state().manifold().partial().len());
        seen.push(s.partial_points);
        drawn |= s.partial_points > 0
            && h.query_all_by_label_contains(&format!("tracing… {} points", s.partial_points))
                .next()
                .is_some();
        assert!(seen.len() < 20_000, "the trace does not end");
        h.step();
    }
    h.run_steps(2);
    println!(
        "time-sliced eq. 18 trace, one unit a frame: {} frames, partial points seen {seen:?}",
        seen.len()
    );
    assert!(seen.len() > 1, "the trace took {} frame(s)", seen.len());
    assert!(drawn, "the partial loop's label was never drawn");
    // The loop grows: the count rises frame by frame (by at most 16 points, a unit's
    // iterations) up to the loop's 393 points, shown while the loop is assembled and the IK
    // starts run; then each further component found by IK starts again from its first point.
    let top = seen
        .iter()
        .position(|&n| n == 393)
        .expect("the whole loop shown");
    let first = seen
        .iter()
        .position(|&n| n > 0)
        .expect("partial points seen");
    assert!(first < top && top - first >= 393 / 16, "{seen:?}");
    for w in seen[first..=top].windows(2) {
        assert!(w[0] < w[1] && w[1] - w[0] <= 16, "{seen:?}");
    }
    assert!(
        seen.len() > 393 / 16 + manifold_panel::STARTS,
        "{} frames",
        seen.len()
    );
    let s = status(&h);
    assert_eq!(s.state, "done");
    assert_eq!(s.partial_points, 0);
    assert_eq!(s.points, 393);
    // The same trace as the core's with the panel's configuration.
    let robot = h.state().model().robot().clone();
    let theta = h.state().model().theta().to_vec();
    let config = ftarm::analysis::self_motion_manifold::ManifoldConfig {
        rho: h.state().state().motion.rho,
        starts: manifold_panel::STARTS,
        ..Default::default()
    };
    let core = ftarm::analysis::self_motion_manifold::trace_manifold(
        &robot,
        &theta,
        &config,
        ftarm::analysis::Control::silent(),
    )
    .expect("traces");
    let m = h.state().manifold().manifold().expect("traced");
    assert!(*m == core, "the panel's trace differs from the core's");
    assert!((m.components[0].best.k - 0.366_821).abs() < 5e-7);
}
