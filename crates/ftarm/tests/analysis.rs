//! Tests of the paper's analyses (§III–IV): small seeded runs, so they stay fast in debug builds.

use ftarm::analysis::design_search::{eq5_sigma_ave, modified_arm, sigma_ave_table};
use ftarm::analysis::optimize::{OptimizeConfig, optimize};
use ftarm::analysis::trajectory::{Mode, TrajectoryConfig, trajectory};
use ftarm::analysis::workspace::{WorkspaceConfig, WorkspaceResult, workspace};
use ftarm::analysis::{Arm, Control};
use ftarm::job::rng_for;
use ftarm::model::presets::preset;
use ftarm::model::robot::Robot;
use ftarm::solvers::ik::{NewtonOptions, Task, end_frame, newton};
use ftarm::solvers::manifold::{AscentOptions, TraceOptions, ascend_k, min_norm_hull, trace_loop};
use ftarm::solvers::sampling::{config_distance, haar_rotation};

fn robot(name: &str) -> Robot {
    preset(name).expect("preset")
}

fn small_workspace(positions: usize) -> WorkspaceConfig {
    WorkspaceConfig {
        positions,
        orientations: 2,
        position_starts: 4,
        ik_starts: 3,
        seed: 7,
        ..WorkspaceConfig::default()
    }
}

fn run_workspace(r: &Robot, config: &WorkspaceConfig, threads: usize) -> WorkspaceResult {
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .expect("pool");
    pool.install(|| workspace(r, r.home(), config, Control::silent()))
        .expect("workspace")
}

#[test]
fn workspace_is_deterministic_for_any_thread_count() {
    let r = robot("optimized");
    let cfg = small_workspace(4);
    let a = run_workspace(&r, &cfg, 1);
    // More threads than cores, and counts that do not divide the work evenly.
    for threads in [2, 3, 5, 8] {
        let b = run_workspace(&r, &cfg, threads);
        assert_eq!(a.samples, b.samples, "{threads} threads");
        assert_eq!(a.summary, b.summary, "{threads} threads");
    }
}

/// The slice and the trajectory (parallel over cells and points) are bit-identical on 1, 3
/// and 7 threads.
#[test]
fn slice_and_trajectory_are_identical_on_any_thread_count() {
    use ftarm::analysis::slice::{SliceConfig, slice};
    let r = robot("optimized");
    let on = |threads: usize| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .expect("pool")
    };
    let slice_cfg = SliceConfig {
        resolution: 4,
        orientations: 2,
        ik_starts: 2,
        seed: 3,
        ..SliceConfig::default()
    };
    let traj_cfg = TrajectoryConfig {
        from: -1.0,
        to: 1.0,
        step: 0.5,
        starts: 3,
        ..TrajectoryConfig::default()
    };
    let run = |threads: usize| {
        on(threads).install(|| {
            (
                slice(&r, r.home(), &slice_cfg, Control::silent()).expect("slice"),
                trajectory(&r, r.home(), &traj_cfg, Control::silent()).expect("trajectory"),
            )
        })
    };
    let one = run(1);
    for threads in [3, 7] {
        assert_eq!(run(threads), one, "{threads} threads");
    }
}

#[test]
fn pa10_has_no_fault_tolerant_volume() {
    let r = robot("pa10");
    let res = run_workspace(&r, &small_workspace(6), 2);
    let s = &res.summary;
    for e in [s.ft3_global, s.ft6_global, s.ft3_local, s.ft6_local] {
        assert_eq!(e.expect("estimate").percent, 0.0);
    }
    assert!(
        res.samples
            .iter()
            .all(|p| p.k3_global < 1e-9 && p.k3_local < 1e-9)
    );
    assert!(
        s.reach3.percent > 99.0,
        "the PA-10 reaches its ball: {:?}",
        s.reach3
    );
}

#[test]
fn table_iii_arm_reaches_the_whole_sphere_and_global_dominates_local() {
    let r = robot("optimized");
    let res = run_workspace(&r, &small_workspace(12), 2);
    assert!((res.radius - 5.1).abs() < 1e-12);
    assert_eq!(res.summary.reach3.percent, 100.0);
    for p in &res.samples {
        assert!(p.orient_ft_global >= p.orient_ft_local, "{p:?}");
        assert!(p.orient_reach >= p.orient_ft_global, "{p:?}");
        assert!(
            p.k3_global >= p.k3_local || p.k3_global > res.threshold,
            "{p:?}"
        );
    }
}

#[test]
fn standard_errors_shrink_with_n() {
    let r = robot("optimized");
    let mut cfg = small_workspace(32);
    cfg.global = false;
    cfg.local = false;
    let res = run_workspace(&r, &cfg, 2);
    let first = &res.convergence[0];
    let last = &res.convergence[res.convergence.len() - 1];
    assert_eq!(first.positions, 4);
    assert_eq!(last.positions, 32);
    assert!(last.reach6.se > 0.0);
    assert!(
        last.reach6.se < first.reach6.se,
        "{:?} vs {:?}",
        last.reach6,
        first.reach6
    );
}

#[test]
fn trajectory_starts_at_the_design_k() {
    let r = robot("optimized");
    let cfg = TrajectoryConfig {
        from: -0.2,
        to: 0.2,
        step: 0.1,
        mode: Mode::Local,
        starts: 4,
        ..TrajectoryConfig::default()
    };
    let local = trajectory(&r, r.home(), &cfg, Control::silent()).expect("local");
    // Eq. 18 with Table III: K = 0.366752 at the design configuration itself.
    assert!(
        (local.design_k - 0.36675).abs() < 1e-4,
        "{}",
        local.design_k
    );
    let zero = local
        .points
        .iter()
        .find(|p| p.offset == 0.0)
        .expect("offset 0");
    // The ∇K ascent on the design manifold may raise K a little (eq. 18 maximised ρK + I, not
    // K); we assert that it starts at the design K and stays within 1e-3 of it.
    assert!(
        zero.k >= local.design_k - 1e-12 && zero.k < local.design_k + 1e-3,
        "{}",
        zero.k
    );
    assert!(local.points.iter().all(|p| p.reachable && p.k > 0.3));
    let global = trajectory(
        &r,
        r.home(),
        &TrajectoryConfig {
            mode: Mode::Global,
            ..cfg
        },
        Control::silent(),
    )
    .expect("global");
    // Global mode picks among loop maxima within TIE = 1e-6 of the best, and both ascents stop
    // at their maxima to ~1e-8, so "global ≥ local" holds to 2e-6 here.
    for (g, l) in global.points.iter().zip(&local.points) {
        assert!(
            g.k >= l.k - 2e-6,
            "global {} < local {} at {}",
            g.k,
            l.k,
            g.offset
        );
    }
}

#[test]
fn optimize_refinement_never_loses_to_the_stepper() {
    let r = robot("optimized");
    let cfg = OptimizeConfig {
        starts: 6,
        refine: 2,
        max_steps: 200,
        ..OptimizeConfig::default()
    };
    let a = optimize(&r, &cfg, Control::silent()).expect("optimize");
    let b = optimize(&r, &cfg, Control::silent()).expect("optimize");
    assert_eq!(a, b);
    assert!(a.refined_best_k.k >= a.stepper_best_k.k);
    assert!(a.stepper_best_objective.objective >= a.stepper_best_k.objective);
    // Eq. 4's bound σ1·√(1/7) is far above; K of this arm never exceeds 0.3718 in our searches.
    assert!(a.refined_best_k.k < 0.372);
    // From below, independently: K recomputed by the reference analysis at the returned θ is
    // the reported K, and no lower than the reference K at any start's end point (each end
    // recomputed too).
    let reference_k = |deg: &[f64]| {
        let t: Vec<f64> = deg.iter().map(|d| d.to_radians()).collect();
        ftarm::reference::measures::analyze(
            &ftarm::reference::kinematics::Kinematics::new(&r, &t).jacobian(),
        )
        .measures
        .k
    };
    let best = reference_k(&a.refined_best_k.theta_deg);
    assert!(
        (best - a.refined_best_k.k).abs() < 1e-9,
        "{best} vs {}",
        a.refined_best_k.k
    );
    for s in &a.starts {
        let end = reference_k(&s.end.theta_deg);
        assert!(
            (end - s.end.k).abs() < 1e-9,
            "start {}: {end} vs {}",
            s.index,
            s.end.k
        );
        assert!(
            best >= end - 1e-12,
            "start {} ends at K = {end} > {best}",
            s.index
        );
    }
    eprintln!(
        "optimizer: refined K = {best}, stepper best {}",
        a.stepper_best_k.k
    );
    let pa = optimize(&robot("pa10"), &cfg, Control::silent()).expect("pa10");
    assert!(pa.refined_best_k.k < 1e-9);
}

#[test]
fn min_norm_hull_handles_kinks() {
    let d = min_norm_hull(&[vec![1.0, 0.0], vec![-1.0, 0.0]]);
    assert!(d.iter().all(|x| x.abs() < 1e-12));
    let d = min_norm_hull(&[vec![1.0, 0.0], vec![0.0, 1.0]]);
    assert!((d[0] - 0.5).abs() < 1e-12 && (d[1] - 0.5).abs() < 1e-12);
    let d = min_norm_hull(&[vec![1.0, 1.0], vec![3.0, 1.0]]);
    assert!((d[0] - 1.0).abs() < 1e-12 && (d[1] - 1.0).abs() < 1e-12);
}

#[test]
fn ascent_and_trace_keep_the_pose() {
    let r = robot("optimized");
    let arm = Arm::new(r.clone());
    let mut rng = rng_for(3, 0, 0);
    let theta: Vec<f64> = vec![0.3, -0.7, 1.1, 2.0, -0.4, 0.9, 0.2];
    let task = Task::Pose(end_frame(&r, &theta));
    let k0 = arm.k(&theta);
    let asc = ascend_k(
        &arm,
        Some(&task),
        theta.clone(),
        AscentOptions::default(),
        None,
    );
    assert!(asc.k >= k0);
    let f = end_frame(&r, &asc.theta);
    let Task::Pose(t) = task else { unreachable!() };
    assert!((f.translation - t.translation).norm() < 1e-9);
    assert!((f.rotation - t.rotation).norm() < 1e-9);
    let tr = trace_loop(&arm, &task, &theta, TraceOptions::default(), None);
    assert!(tr.points.len() > 10);
    for p in tr.points.iter().step_by(17) {
        let f = end_frame(&r, p);
        assert!((f.translation - t.translation).norm() < 1e-9);
    }
    // IK back to the pose from a perturbed start.
    let start: Vec<f64> = theta.iter().map(|x| x + 0.05).collect();
    let sol = newton(&arm, &task, start, NewtonOptions::SOLVE).expect("ik");
    assert!(config_distance(&sol, &theta) < 1.0);
    let q = haar_rotation(&mut rng);
    assert!((q * q.transpose() - nalgebra::Matrix3::identity()).norm() < 1e-12);
    assert!((q.determinant() - 1.0).abs() < 1e-12);
}

#[test]
fn design_search_basics() {
    assert!(
        (eq5_sigma_ave() - 1.52702).abs() < 5e-5,
        "{}",
        eq5_sigma_ave()
    );
    let arm = modified_arm(2.0, 1.1).expect("arm");
    let opt = robot("optimized");
    assert_eq!(arm.joints(), opt.joints());
    let t1 = sigma_ave_table(&[1.0, 2.0], &[0.0, 0.5], 300, 5, Control::silent()).expect("t");
    let t2 = sigma_ave_table(&[1.0, 2.0], &[0.0, 0.5], 300, 5, Control::silent()).expect("t");
    assert_eq!(t1, t2);
    assert_eq!(t1.rows.len(), 4);
    assert!(t1.rows.iter().all(|r| r.se > 0.0 && r.mean > 0.5));
}

/// The stopping rule of the position search (`confirmations`) only ever ends a search early
/// at a position where no K > γ has been found: per position, k3_global is the exhaustive
/// search's, or lower and not above γ; every other quantity is the same (the pose IK is
/// seeded by the first two solutions either way). It fires: some searches end early.
#[test]
fn confirmations_end_only_unsuccessful_searches_early() {
    let r = robot("optimized");
    let config = |confirmations| WorkspaceConfig {
        positions: 24,
        orientations: 1,
        position_starts: 96,
        ik_starts: 2,
        local: false,
        seed: 11,
        confirmations,
        ..WorkspaceConfig::default()
    };
    let full = run_workspace(&r, &config(0), 2);
    let ruled = run_workspace(&r, &config(2), 2);
    let g = full.threshold;
    let mut earlier = 0;
    for (a, b) in full.samples.iter().zip(&ruled.samples) {
        assert_eq!(
            (a.position, a.reach3, a.orient_reach, a.orient_ft_global),
            (b.position, b.reach3, b.orient_reach, b.orient_ft_global)
        );
        if a.k3_global != b.k3_global {
            assert!(
                b.k3_global <= g && b.k3_global < a.k3_global,
                "{a:?} vs {b:?}"
            );
            earlier += 1;
        }
    }
    let unsuccessful = full.samples.iter().filter(|s| s.k3_global <= g).count();
    assert!(
        unsuccessful >= 3,
        "only {unsuccessful} positions without K > γ"
    );
    assert!(earlier >= 1, "the rule never ended a search early");
}
