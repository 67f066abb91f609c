//! The shown self-motion is paced by wall-clock time: with a simulated
//! clock (egui_kittest's step dt), the default run from the start configuration to
//! convergence takes the same time at 30, 60 and 144 fps, a few seconds, moving at most
//! speed·dt per frame with the end effector held; "fast" keeps the old steps per frame.

use egui_kittest::Harness;
use egui_kittest::kittest::Queryable as _;
use ftarm::kernel::Chain;
use ftarm::solvers::sampling::config_distance;
use ftarm_app::FtApp;
use ftarm_app::panels::selfmotion_panel;
use ftarm_app::state::selfmotion::Pace;

fn harness(app: FtApp, fps: f32) -> Harness<'static, FtApp> {
    let mut h = Harness::builder()
        .with_size(egui::vec2(1500.0, 1000.0))
        .with_step_dt(1.0 / fps)
        .build_ui_state(|ui, app: &mut FtApp| app.show(ui), app);
    h.run_steps(2);
    h
}

struct Run {
    seconds: f64,
    frames: usize,
    max_frame_move: f64,
    max_pose_error: f64,
    k_end: f64,
    theta_end: Vec<f64>,
    steps: usize,
}

/// Presses play on `app` at `fps` and steps frames until the motion stops.
fn play_until_done(app: FtApp, fps: f32) -> Run {
    let mut h = harness(app, fps);
    let robot = h.state().model().robot().clone();
    let chain = Chain::new(&robot);
    let start_pose = chain.evaluate(h.state().model().theta()).end_effector();
    h.get_by_label(selfmotion_panel::PLAY).click();
    h.step();
    let mut frames = 1;
    let mut prev = h.state().model().theta().to_vec();
    let (mut max_frame_move, mut max_pose_error) = (0.0_f64, 0.0_f64);
    while h.state().selfmotion().is_running() {
        assert!(frames < 200 * fps as usize, "still running after 200 s");
        h.step();
        frames += 1;
        let theta = h.state().model().theta().to_vec();
        max_frame_move = max_frame_move.max(config_distance(&theta, &prev));
        let pose = chain.evaluate(&theta).end_effector();
        let ep = (pose.translation - start_pose.translation).norm();
        let eo = (pose.rotation - start_pose.rotation).amax();
        max_pose_error = max_pose_error.max(ep.max(eo));
        prev = theta;
    }
    let app = h.state();
    assert!(
        app.selfmotion().finish().is_some_and(|f| f.is_converged()),
        "finish {:?}, error {:?}",
        app.selfmotion().finish(),
        app.selfmotion().error()
    );
    Run {
        seconds: app.selfmotion().clock(),
        frames,
        max_frame_move,
        max_pose_error,
        k_end: app.model().report().k,
        theta_end: app.model().theta().to_vec(),
        steps: app.selfmotion().total_steps(),
    }
}

#[test]
fn the_default_run_takes_the_same_seconds_at_30_60_and_144_fps() {
    let mut runs = Vec::new();
    for fps in [30.0_f32, 60.0, 144.0] {
        let run = play_until_done(FtApp::default(), fps);
        let dt = 1.0 / f64::from(fps);
        println!(
            "{fps} fps: {:.3} s ({} frames, {} stepper steps), largest move per frame {:.5} rad \
             (budget {:.5}), pose error ≤ {:.1e}, K = {:.6}",
            run.seconds,
            run.frames,
            run.steps,
            run.max_frame_move,
            0.5 * dt,
            run.max_pose_error,
            run.k_end
        );
        // Continuous: no frame moves farther than speed·dt (0.5 rad/s by default).
        assert!(
            run.max_frame_move <= 0.5 * dt * 1.02 + 1e-9,
            "{fps} fps: a frame moved {} rad, budget {}",
            run.max_frame_move,
            0.5 * dt
        );
        assert!(
            run.max_pose_error < 1e-8,
            "pose error {}",
            run.max_pose_error
        );
        runs.push((fps, run));
    }
    let base = &runs[0].1;
    // On the order of seconds: the climb of K can be watched.
    assert!(
        (1.0..30.0).contains(&base.seconds),
        "the default run took {} s",
        base.seconds
    );
    // K climbs as docs/app.md says (0.056 → 0.300) and ends where the stepper does, at every rate.
    assert!(base.k_end > 0.29, "K = {}", base.k_end);
    for (fps, run) in &runs[1..] {
        assert!(
            (run.seconds - base.seconds).abs() <= 2.0 / 30.0,
            "{fps} fps took {} s, 30 fps {} s",
            run.seconds,
            base.seconds
        );
        assert_eq!(run.steps, base.steps, "{fps} fps: the same stepper path");
        assert!((run.k_end - base.k_end).abs() < 1e-12);
        assert!(config_distance(&run.theta_end, &base.theta_end) < 1e-12);
    }
}

#[test]
fn a_faster_joint_speed_takes_proportionally_less_time_and_fast_is_flat_out() {
    let slow = play_until_done(FtApp::default(), 60.0);
    let mut app = FtApp::default();
    app.state_mut().motion.pace = Pace::JointSpeed(2.0);
    let quick = play_until_done(app, 60.0);
    let ratio = slow.seconds / quick.seconds;
    assert!(
        (3.5..4.5).contains(&ratio),
        "0.5 rad/s took {} s, 2 rad/s {} s",
        slow.seconds,
        quick.seconds
    );
    let mut app = FtApp::default();
    app.state_mut().motion.pace = Pace::Fast;
    app.state_mut().motion.steps_per_frame = 2;
    let fast = play_until_done(app, 60.0);
    // Two steps per frame: the whole run in about steps/2 frames.
    assert!(
        fast.frames <= fast.steps / 2 + 3,
        "fast: {} frames for {} steps",
        fast.frames,
        fast.steps
    );
    assert!((fast.k_end - slow.k_end).abs() < 1e-12);
}

/// The speed controls: the joint-speed slider is there by default, "fast" swaps it for the
/// steps-per-frame slider and back.
#[test]
fn the_fast_checkbox_switches_the_speed_control() {
    let mut h = harness(FtApp::default(), 60.0);
    assert!(h.query_by_label(selfmotion_panel::JOINT_SPEED).is_some());
    h.get_by_label(selfmotion_panel::FAST).click();
    h.run_steps(2);
    assert_eq!(h.state().state().motion.pace, Pace::Fast);
    assert!(
        h.query_by_label(selfmotion_panel::STEPS_PER_FRAME)
            .is_some()
    );
    assert!(h.query_by_label(selfmotion_panel::JOINT_SPEED).is_none());
    h.get_by_label(selfmotion_panel::FAST).click();
    h.run_steps(2);
    assert_eq!(h.state().state().motion.pace, Pace::JointSpeed(0.5));
}
