//! The velocity ellipsoids of J and ᶠJ (eqs. 1–2) against an independent derivation: the SVD
//! of the 3×n (or 3×(n−1)) block of J, and the image of unit joint speeds.

mod common;

use ftarm::model::dh::Convention;
use ftarm::model::presets::preset;
use ftarm::reference::kinematics::{Jacobian, Kinematics};
use ftarm::reference::velocity_ellipsoid::{Ellipsoid, Motion, velocity_ellipsoid};
use nalgebra::{DMatrix, DVector, Vector3};
use rand::Rng;

/// The `motion` rows of `j` without column `failed`, as a dense matrix.
fn block(j: &Jacobian, failed: Option<usize>, motion: Motion) -> DMatrix<f64> {
    let r0 = match motion {
        Motion::Translational => 0,
        Motion::Rotational => 3,
    };
    let cols: Vec<usize> = (0..j.ncols()).filter(|&k| Some(k) != failed).collect();
    DMatrix::from_fn(3, cols.len(), |r, c| j[(r0 + r, cols[c])])
}

/// The ellipsoid's quadratic form at x: Σ (x·aᵢ / sᵢ)², 1 on its surface.
fn form(e: &Ellipsoid, x: &Vector3<f64>) -> f64 {
    (0..3)
        .map(|i| (x.dot(&e.axes.column(i)) / e.semi_axes[i]).powi(2))
        .sum()
}

fn cases() -> Vec<(Jacobian, String)> {
    let mut rng = common::rng(41);
    let mut out = Vec::new();
    for name in ["optimized", "pa10", "panda", "iiwa7", "jaco2_7dof"] {
        let robot = preset(name).expect("preset");
        for _ in 0..4 {
            let theta = common::random_theta(&mut rng, robot.dof());
            out.push((Kinematics::new(&robot, &theta).jacobian(), name.to_owned()));
        }
    }
    for conv in [Convention::Standard, Convention::Modified] {
        for n in [6, 7] {
            let robot = common::random_robot(&mut rng, n, conv);
            let theta = common::random_theta(&mut rng, n);
            out.push((
                Kinematics::new(&robot, &theta).jacobian(),
                format!("random {n}"),
            ));
        }
    }
    out
}

#[test]
fn semi_axes_and_directions_are_the_singular_values_and_vectors_of_the_block() {
    let mut checked = 0;
    for (j, what) in cases() {
        let failures = std::iter::once(None).chain((0..j.ncols()).map(Some));
        for failed in failures {
            for motion in [Motion::Translational, Motion::Rotational] {
                let e = velocity_ellipsoid(&j, failed, motion).expect("a finite Jacobian");
                let svd = block(&j, failed, motion).svd(true, false);
                let mut sv: Vec<(f64, usize)> =
                    svd.singular_values.iter().copied().zip(0..).collect();
                sv.sort_by(|a, b| b.0.total_cmp(&a.0));
                let s1 = sv[0].0;
                let u = svd.u.as_ref().expect("u");
                for (i, &(s, col)) in sv.iter().enumerate() {
                    let tag = format!("{what}, failed {failed:?}, {}, axis {i}", motion.name());
                    assert!(
                        (e.semi_axes[i] - s).abs() <= 1e-10 * s1.max(1.0),
                        "{tag}: semi-axis {} vs σ = {s}",
                        e.semi_axes[i]
                    );
                    // A direction is defined (up to sign) where its singular value is simple.
                    let gap = sv
                        .iter()
                        .filter(|&&(_, c)| c != col)
                        .map(|&(t, _)| (t - s).abs())
                        .fold(f64::INFINITY, f64::min);
                    if gap > 1e-4 * s1 {
                        let dot = e.axes.column(i).dot(&u.column(col).fixed_rows::<3>(0));
                        assert!(
                            (dot.abs() - 1.0).abs() < 1e-8,
                            "{tag}: |aᵢ·uᵢ| = {}",
                            dot.abs()
                        );
                    }
                }
                let frame = e.axes.transpose() * e.axes;
                assert!((frame - nalgebra::Matrix3::identity()).norm() < 1e-12);
                assert!((e.axes.determinant() - 1.0).abs() < 1e-12, "right-handed");
                checked += 1;
            }
        }
    }
    assert!(checked >= 24 * 2 * 7, "{checked} ellipsoids checked");
}

#[test]
fn unit_joint_speeds_map_inside_and_the_right_singular_vectors_onto_the_surface() {
    let mut rng = common::rng(7);
    for (j, what) in cases() {
        for failed in [None, Some(2), Some(j.ncols() - 1)] {
            for motion in [Motion::Translational, Motion::Rotational] {
                let e = velocity_ellipsoid(&j, failed, motion).expect("finite");
                let b = block(&j, failed, motion);
                for _ in 0..50 {
                    let mut v = DVector::from_fn(b.ncols(), |_, _| rng.random_range(-1.0..1.0));
                    v /= v.norm();
                    let x: Vector3<f64> = (&b * &v).fixed_rows::<3>(0).into_owned();
                    assert!(
                        form(&e, &x) <= 1.0 + 1e-9,
                        "{what}: a unit speed maps outside"
                    );
                }
                let svd = b.clone().svd(false, true);
                let vt = svd.v_t.expect("vᵀ");
                for (r, s) in svd.singular_values.iter().enumerate() {
                    if *s > 1e-6 * e.semi_axes[0] {
                        let v = vt.row(r).transpose();
                        let x: Vector3<f64> = (&b * v).fixed_rows::<3>(0).into_owned();
                        assert!(
                            (form(&e, &x) - 1.0).abs() < 1e-8,
                            "{what}: vᵢ not on the surface"
                        );
                    }
                }
            }
        }
    }
}

#[test]
fn a_locked_joint_leaves_an_ellipsoid_inside_the_whole_arms() {
    // ᶠJ ᶠJᵀ = J Jᵀ − j_f j_fᵀ ≼ J Jᵀ: in every direction u, ᶠh(u) ≤ h(u), with equality only
    // along directions orthogonal to column f.
    for (j, what) in cases() {
        for motion in [Motion::Translational, Motion::Rotational] {
            let whole = velocity_ellipsoid(&j, None, motion).expect("finite");
            let support = |e: &Ellipsoid, u: &Vector3<f64>| {
                (0..3)
                    .map(|i| (e.semi_axes[i] * u.dot(&e.axes.column(i))).powi(2))
                    .sum::<f64>()
                    .sqrt()
            };
            for f in 0..j.ncols() {
                let part = velocity_ellipsoid(&j, Some(f), motion).expect("finite");
                for i in 0..3 {
                    for u in [
                        part.axes.column(i).into_owned(),
                        whole.axes.column(i).into_owned(),
                    ] {
                        assert!(
                            support(&part, &u) <= support(&whole, &u) * (1.0 + 1e-12) + 1e-15,
                            "{what}: joint {f} locked gains speed"
                        );
                    }
                }
                assert!(part.volume_ratio() <= whole.volume_ratio() * (1.0 + 1e-12));
            }
        }
    }
}

#[test]
fn the_length_scale_divides_the_translational_axes_only() {
    let robot = preset("panda").expect("panda");
    let theta = [0.3, -0.4, 0.2, -2.0, 0.5, 1.6, 0.4];
    let j1 = Kinematics::new(&robot, &theta).jacobian();
    let scaled = robot.with_length_scale(0.8).expect("L");
    let j2 = Kinematics::new(&scaled, &theta).jacobian();
    for failed in [None, Some(3)] {
        let (t1, t2) = (
            velocity_ellipsoid(&j1, failed, Motion::Translational).expect("finite"),
            velocity_ellipsoid(&j2, failed, Motion::Translational).expect("finite"),
        );
        let (r1, r2) = (
            velocity_ellipsoid(&j1, failed, Motion::Rotational).expect("finite"),
            velocity_ellipsoid(&j2, failed, Motion::Rotational).expect("finite"),
        );
        for i in 0..3 {
            assert!((t2.semi_axes[i] * 0.8 - t1.semi_axes[i]).abs() < 1e-12);
            assert_eq!(r2.semi_axes[i], r1.semi_axes[i]);
        }
    }
}

#[test]
fn a_joint_that_is_not_there_or_a_non_finite_jacobian_gives_none() {
    let robot = preset("optimized").expect("optimized");
    let mut j = Kinematics::new(&robot, &[0.1; 7]).jacobian();
    assert!(velocity_ellipsoid(&j, Some(7), Motion::Translational).is_none());
    assert!(velocity_ellipsoid(&j, Some(6), Motion::Translational).is_some());
    j[(2, 4)] = f64::NAN;
    assert!(velocity_ellipsoid(&j, None, Motion::Rotational).is_none());
}
