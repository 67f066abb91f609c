//! The shared solvers (`ftarm::solvers`): the one nullspace projector for both task kinds
//! against the SVD, its certified choice of path near singularities, and the one Newton
//! corrector for a pose and a position, with and without locked joints.

mod common;

use ftarm::kernel::FaultKernel;
use ftarm::linalg::svd::Svd6;
use ftarm::model::presets::preset;
use ftarm::reference::kinematics::end_frame;
use ftarm::solvers::projector::task_matrix;
use ftarm::solvers::{
    Damping, FreeJoints, GramSolver, NewtonOptions, NullspaceProjector, Task, correct,
    min_norm_hull, project_svd,
};
use nalgebra::DVector;
use rand::Rng;

/// `(I − J⁺J)g` on the task rows: the Gram path equals the SVD path wherever the projector
/// takes it, and every projection lands in the nullspace of the task rows.
#[test]
fn the_projector_equals_the_svd_for_poses_and_positions() {
    let mut rng = common::rng(61);
    let (mut gram, mut svd_path) = (0, 0);
    for name in ["modified", "optimized", "pa10"] {
        let robot = preset(name).expect("preset");
        let kernel = FaultKernel::new(&robot);
        for _ in 0..1500 {
            let theta = common::random_theta(&mut rng, 7);
            let eval = kernel.evaluate(&theta);
            let cols = &eval.columns[..7];
            let g: Vec<f64> = (0..7).map(|_| rng.random_range(-1.0..1.0)).collect();
            let scale = g.iter().map(|x| x * x).sum::<f64>().sqrt();
            for rows in [6, 3] {
                let j = task_matrix(cols, rows);
                let svd = Svd6::new(&j);
                let mut exact = [0.0; 7];
                project_svd(&svd, &g, &mut exact);
                let projector = NullspaceProjector::certified(cols, rows);
                let mut got = [0.0; 7];
                projector.project(&g, &mut got);
                match projector {
                    NullspaceProjector::Gram(_) => gram += 1,
                    NullspaceProjector::Svd(_) => svd_path += 1,
                }
                let diff = common::max_abs_diff(&got, &exact);
                assert!(
                    diff <= 1e-11 * scale,
                    "{name}, {rows} rows at {theta:?}: projection differs by {diff:e}"
                );
                let residual = (&j * DVector::from_column_slice(&got)).norm();
                assert!(residual <= 1e-11 * scale, "J·(I − J⁺J)g = {residual:e}");
            }
        }
    }
    assert!(
        gram > 5000 && svd_path > 10,
        "paths: Gram {gram}, SVD {svd_path}"
    );
}

/// At an exactly singular configuration (the PA-10 stretched out: J loses rank) the projector
/// does not trust the Gram matrix and projects through the SVD.
#[test]
fn the_projector_falls_back_to_the_svd_at_a_singularity() {
    let robot = preset("pa10").expect("preset");
    let eval = FaultKernel::new(&robot).evaluate(&[0.0; 7]);
    let cols = &eval.columns[..7];
    assert!(Svd6::new(&task_matrix(cols, 6)).sigma_min6() < 1e-12);
    let projector = NullspaceProjector::certified(cols, 6);
    assert!(matches!(projector, NullspaceProjector::Svd(_)));
    let g = [0.3, -0.2, 0.5, 0.1, -0.4, 0.25, 0.7];
    let mut out = [0.0; 7];
    projector.project(&g, &mut out);
    let residual = (&task_matrix(cols, 6) * DVector::from_column_slice(&out)).norm();
    assert!(residual < 1e-12, "J·(I − J⁺J)g = {residual:e}");
}

/// A damped Gram solve for three rows equals `J_mᵀ(J_m J_mᵀ + λ²I)⁻¹e` computed directly.
#[test]
fn the_damped_three_row_solve_is_the_levenberg_step() {
    let robot = preset("optimized").expect("preset");
    let eval = FaultKernel::new(&robot).evaluate(robot.home());
    let cols = &eval.columns[..7];
    let lambda2 = 0.05;
    let solver = GramSolver::for_rows(cols, 3, lambda2).expect("positive definite");
    let e = [0.01, -0.02, 0.015, 0.0, 0.0, 0.0];
    let mut x = [0.0; 7];
    assert!(solver.solve_min_norm(&e, &mut x));
    let j = nalgebra::Matrix3xX::from_fn(7, |r, c| cols[c][r]);
    let g = &j * j.transpose() + nalgebra::Matrix3::identity() * lambda2;
    let y = g
        .cholesky()
        .expect("SPD")
        .solve(&nalgebra::Vector3::new(e[0], e[1], e[2]));
    let reference = j.transpose() * y;
    let diff = common::max_abs_diff(&x, reference.as_slice());
    assert!(diff < 1e-15, "differs by {diff:e}");
}

/// Newton brings a perturbed configuration back to a pose and to a position, for both
/// dampings, and moves no locked joint.
#[test]
fn newton_corrects_poses_and_positions_and_holds_locked_joints() {
    let mut rng = common::rng(62);
    let robot = preset("optimized").expect("preset");
    let kernel = FaultKernel::new(&robot);
    let mut eval = ftarm::kernel::ChainEval::default();
    let mut converged = 0;
    for trial in 0..200 {
        let start = common::random_theta(&mut rng, 7);
        let pose = end_frame(&robot, &start);
        let tasks = [Task::Pose(pose), Task::Position(pose.translation)];
        let task = tasks[trial % 2];
        let locked = [trial % 7];
        let free = if trial % 3 == 0 {
            FreeJoints::all(7)
        } else {
            FreeJoints::without(7, &locked)
        };
        let damping = if trial % 4 < 2 {
            Damping::Levenberg
        } else {
            Damping::SingularityRobust {
                well_conditioned: true,
            }
        };
        let opts = NewtonOptions {
            damping,
            ..NewtonOptions::CORRECT
        };
        let mut theta = start.clone();
        for (i, t) in theta.iter_mut().enumerate() {
            if free.index().contains(&i) {
                *t += rng.random_range(-0.02..0.02);
            }
        }
        let Some((ep, eo)) = correct(kernel.chain(), &task, &free, &mut theta, &mut eval, &opts)
        else {
            panic!("Newton failed at {start:?}");
        };
        if free.len() < 7 && ep.max(eo) > opts.tolerance {
            // Six free joints can sit near a singularity of their own; the error is then
            // reported, not hidden.
            continue;
        }
        assert!(
            ep <= opts.tolerance && eo <= opts.tolerance,
            "error ({ep:e}, {eo:e})"
        );
        converged += 1;
        let check = task.residual(&kernel.evaluate(&theta));
        let m = task.dim();
        assert!(check.iter().take(m).all(|x| x.abs() <= 2e-10), "{check:?}");
        for (i, (a, b)) in theta.iter().zip(&start).enumerate() {
            if !free.index().contains(&i) {
                assert_eq!(a.to_bits(), b.to_bits(), "locked joint {} moved", i + 1);
            }
        }
    }
    assert!(
        converged >= 190,
        "only {converged} of 200 corrections converged"
    );
}

/// The hull of several gradients: the min-norm point of three vectors around the origin is
/// the origin; of three vectors on one side, a point of the hull that raises all of them.
#[test]
fn min_norm_hull_of_three_raises_every_active_failure() {
    let d = min_norm_hull(&[vec![1.0, 0.0], vec![-0.5, 0.8], vec![-0.5, -0.8]]);
    assert!(d.iter().all(|x| x.abs() < 1e-12), "{d:?}");
    let g = [vec![1.0, 0.2], vec![0.8, -0.3], vec![1.2, 0.9]];
    let d = min_norm_hull(&g);
    let dd: f64 = d.iter().map(|x| x * x).sum();
    for gi in &g {
        let dot: f64 = gi.iter().zip(&d).map(|(a, b)| a * b).sum();
        assert!(dot >= dd - 1e-12, "⟨g, d⟩ = {dot} < ‖d‖² = {dd}");
    }
}
