//! The failure-tolerant workspace ([`ftarm::analysis::ftw`]) against reach sets derived by
//! hand for the planar 3R with equal unit links and continuous joints.
//!
//! With unit links, locking joint 1 at φ leaves joints 2, 3 free: the tool point is
//! u(φ) + (any vector of length 0…2), so W₁(φ) is the disk of radius 2 about u(φ) = (cos φ,
//! sin φ). Locking joint 2 (or 3) at φ leaves the base rotation free and a 2R whose links are
//! 1 and |(1, 0) + R(φ)(1, 0)| = 2|cos(φ/2)| = 2c: W₂(φ) = W₃(φ) is the annulus
//! |2c − 1| ≤ r ≤ 2c + 1 about the base. Hence
//! - ⋂_{φ ∈ [a, b]} W₁(φ) at polar (r, ψ): r ≤ 1, or r ≤ 3 and |ψ − mid| + w/2 ≤ δ(r) with
//!   δ(r) = acos((r² − 3)/(2r)) (the law of cosines), w = b − a;
//! - ⋃_{φ ∈ [a, b]} W₁(φ) (W(A) when joints 2, 3 are unlimited): r ≤ 1, or r ≤ 3 and
//!   |ψ − mid| − w/2 ≤ δ(r);
//! - ⋂_{φ ∈ A} W₂(φ): max_φ |2c − 1| ≤ r ≤ min_φ 2c + 1, c = cos(φ/2) over A ⊆ [−π, π]
//!   (|2c − 1| is convex in c: its maximum is at an end of c's range).

use std::f64::consts::{PI, TAU};

use ftarm::analysis::Control;
use ftarm::analysis::ftw::{FtwConfig, FtwResult, ftw};
use ftarm::kernel::{Chain, ChainEval, FaultKernel};
use ftarm::model::presets::preset;
use ftarm::model::robot::Robot;
use ftarm::reference::kinematics::end_frame;
use ftarm::solvers::reach_after_lock::{Reduced2R, physical_limits, reach_ik};
use ftarm::solvers::{FreeJoints, Task};
use ftarm::study::Study;
use ftarm::study::ftw::FtwStudy;
use ftarm::study::merge::merge;
use ftarm::study::partial::Partial;
use ftarm::study::shard::Shard;
use ftarm::task_space::{TaskSpace, fast_measures, task_measures};
use rand::{Rng, SeedableRng};

fn planar3r() -> Robot {
    preset("planar3r").expect("the planar3r preset")
}

fn wrap(x: f64) -> f64 {
    let y = x.rem_euclid(TAU);
    if y > PI { y - TAU } else { y }
}

/// δ(r): the half-angle of directions from which a point at radius r is within 2 of a unit
/// circle point (law of cosines); π for r ≤ 1, none (−1) beyond 3.
fn delta(r: f64) -> f64 {
    if r <= 1.0 {
        PI
    } else if r > 3.0 {
        -1.0
    } else {
        ((r * r - 3.0) / (2.0 * r)).clamp(-1.0, 1.0).acos()
    }
}

/// The hand-derived annulus ⋂_{φ ∈ [a, b]} W₂(φ) (rad): (inner, outer).
fn lock2_annulus([a, b]: [f64; 2]) -> (f64, f64) {
    let c_max = if a <= 0.0 && 0.0 <= b {
        1.0
    } else {
        (a.abs().min(b.abs()) / 2.0).cos()
    };
    let c_min = (a.abs().max(b.abs()) / 2.0).cos();
    let inner = (2.0 * c_min - 1.0).abs().max((2.0 * c_max - 1.0).abs());
    (inner, 2.0 * c_min + 1.0)
}

/// The area of {(r, ψ): r ∈ [r0, r1], angular measure `ang(r)`} by Simpson's rule on 20 000
/// panels (error far below the grid's).
fn area(r0: f64, r1: f64, ang: impl Fn(f64) -> f64) -> f64 {
    if r1 <= r0 {
        return 0.0;
    }
    let n = 20_000;
    let h = (r1 - r0) / n as f64;
    let f = |r: f64| r * ang(r);
    let mut s = f(r0) + f(r1);
    for i in 1..n {
        s += f(r0 + i as f64 * h) * if i % 2 == 1 { 4.0 } else { 2.0 };
    }
    s * h / 3.0
}

fn deg(l: &[[f64; 2]]) -> Vec<[f64; 2]> {
    l.to_vec()
}

fn run(robot: &Robot, config: &FtwConfig) -> FtwResult {
    ftw(robot, config, Control::silent()).expect("an FTW run")
}

fn config(limits: &[[f64; 2]], resolution: usize, samples: usize) -> FtwConfig {
    FtwConfig {
        resolution,
        lock_samples: samples,
        ..FtwConfig::new(TaskSpace::Planar, deg(limits))
    }
}

/// The cells (flat index, centre x, y) of `res`.
fn centres(res: &FtwResult) -> Vec<(usize, f64, f64)> {
    (0..res.cells.len())
        .map(|i| {
            let c = res.grid.cell_centre(i);
            (i, c[0], c[1])
        })
        .collect()
}

/// Cells where `code` and `reference` disagree, outside a band of half-width `band` (in the
/// predicate's own margin) about the reference's boundary.
fn disagreements(
    res: &FtwResult,
    code: impl Fn(usize) -> bool,
    reference: impl Fn(f64, f64) -> (bool, f64),
    band: f64,
) -> usize {
    centres(res)
        .into_iter()
        .filter(|&(i, x, y)| {
            let (inside, margin) = reference(x, y);
            margin.abs() > band && inside != code(i)
        })
        .count()
}

/// |area − reference| is below the cells the boundary (of length `perimeter`) crosses: about
/// perimeter·√2/h of them, each of area h² → √2·perimeter·h.
fn area_tolerance(res: &FtwResult, perimeter: f64) -> f64 {
    2f64.sqrt() * perimeter * res.grid.cell_size()
}

#[test]
fn the_closed_form_2r_matches_the_hand_derived_annuli_and_its_fk() {
    let robot = planar3r();
    let chain = Chain::new(&robot);
    let mut eval = ChainEval::default();
    let free = [[-PI, PI]; 2];
    let mut rng = rand::rngs::SmallRng::seed_from_u64(3);
    let mut checked = [0usize; 2];
    for _ in 0..3000 {
        let f = rng.random_range(0..3);
        let phi: f64 = rng.random_range(-PI..PI);
        let x = [rng.random_range(-3.2..3.2), rng.random_range(-3.2..3.2)];
        let mut theta = [0.0; 3];
        theta[f] = phi;
        let others = match f {
            0 => [1, 2],
            1 => [0, 2],
            _ => [0, 1],
        };
        let r2 = Reduced2R::new(&chain, &theta, others, free, &mut eval);
        let (inside, margin) = if f == 0 {
            let d = (x[0] - phi.cos()).hypot(x[1] - phi.sin());
            (d <= 2.0, 2.0 - d)
        } else {
            let c = (phi / 2.0).cos().abs();
            let r = x[0].hypot(x[1]);
            let (lo, hi) = ((2.0 * c - 1.0).abs(), 2.0 * c + 1.0);
            (lo <= r && r <= hi, (r - lo).min(hi - r))
        };
        if margin.abs() < 1e-9 {
            continue;
        }
        let sol = r2.solve(x);
        assert_eq!(sol.is_some(), inside, "lock {f} at {phi}, x = {x:?}");
        assert!((r2.margin(x) - margin).abs() < 1e-9 || f != 0 || r2.margin(x) > 0.0);
        if let Some([tj, tk]) = sol {
            theta[others[0]] = tj;
            theta[others[1]] = tk;
            let p = end_frame(&robot, &theta).translation;
            assert!((p.x - x[0]).hypot(p.y - x[1]) < 1e-9, "FK misses x");
            checked[0] += 1;
        } else {
            checked[1] += 1;
        }
    }
    assert!(checked[0] > 500 && checked[1] > 500, "{checked:?}");
}

#[test]
fn limits_of_the_remaining_joints_are_respected_by_the_closed_form() {
    let robot = planar3r();
    let chain = Chain::new(&robot);
    let mut eval = ChainEval::default();
    let limits = [[0.2, 1.4], [-2.0, -0.5]];
    let r2 = Reduced2R::new(&chain, &[0.7, 0.0, 0.0], [1, 2], limits, &mut eval);
    let mut rng = rand::rngs::SmallRng::seed_from_u64(4);
    let (mut yes, mut no) = (0, 0);
    for _ in 0..2000 {
        // Points reached inside the limits are found; points of configurations outside them
        // only when the other branch lies inside.
        let t = [rng.random_range(-PI..PI), rng.random_range(-PI..PI)];
        let p = end_frame(&robot, &[0.7, t[0], t[1]]).translation;
        let inside = |t: [f64; 2]| {
            (limits[0][0]..=limits[0][1]).contains(&t[0])
                && (limits[1][0]..=limits[1][1]).contains(&t[1])
        };
        match r2.solve([p.x, p.y]) {
            Some(s) => {
                assert!(inside(s), "{s:?} outside the limits");
                let q = end_frame(&robot, &[0.7, s[0], s[1]]).translation;
                assert!((q - p).norm() < 1e-9);
                yes += 1;
            }
            None => {
                assert!(!inside(t), "{t:?} is inside the limits but not found");
                no += 1;
            }
        }
    }
    assert!(yes > 100 && no > 100, "{yes} {no}");
}

#[test]
fn certified_ik_after_a_lock_agrees_with_the_closed_form() {
    let robot = planar3r();
    let chain = Chain::new(&robot);
    let mut eval = ChainEval::default();
    let physical = physical_limits(&robot);
    let mut rng = rand::rngs::SmallRng::seed_from_u64(5);
    let (mut agree, mut total) = (0, 0);
    for _ in 0..400 {
        let phi: f64 = rng.random_range(-PI..PI);
        let x = [rng.random_range(-3.0..3.0), rng.random_range(-3.0..3.0)];
        let r2 = Reduced2R::new(&chain, &[0.0, phi, 0.0], [0, 2], [[-PI, PI]; 2], &mut eval);
        let task = Task::Position(nalgebra::Vector3::new(x[0], x[1], 0.0));
        let free = FreeJoints::without(3, &[1]);
        let ik = (0..16).find_map(|_| {
            let start = [rng.random_range(-PI..PI), phi, rng.random_range(-PI..PI)];
            reach_ik(&robot, &chain, &task, &free, &physical, &start, &mut eval)
        });
        // Sound: a certified solution keeps the lock, and the closed form agrees x is reached.
        if let Some(t) = &ik {
            assert_eq!(t[1], phi);
            let p = end_frame(&robot, t).translation;
            assert!((p.x - x[0]).hypot(p.y - x[1]) <= 1e-9);
            assert!(
                r2.margin(x) > -1e-9,
                "IK reached what the closed form cannot"
            );
        }
        if r2.margin(x).abs() > 1e-3 {
            total += 1;
            agree += usize::from(ik.is_some() == r2.solve(x).is_some());
        }
    }
    // Complete up to the confidence rule: 16 starts find nearly every reachable point.
    assert!(agree as f64 >= 0.97 * total as f64, "{agree} of {total}");
}

#[test]
fn a_limited_first_joint_gives_the_hand_derived_w_and_loss_and_an_empty_ftw() {
    let robot = planar3r();
    // A₁ = [−30°, 30°]; joints 2 and 3 unlimited, so every lock angle of theirs, the folded
    // one φ = 180° included, is possible: W₂ and W₃ shrink to the circle r = 1 and FTW is
    // empty (of measure zero).
    let a1 = [-30.0, 30.0];
    let res = run(
        &robot,
        &config(&[a1, [-180.0, 180.0], [-180.0, 180.0]], 192, 16),
    );
    let w = (a1[1] - a1[0]).to_radians();
    let in_w = |x: f64, y: f64| {
        let (r, psi) = (x.hypot(y), y.atan2(x));
        let m = if r <= 1.0 {
            1.0 - r
        } else {
            (delta(r) - (wrap(psi).abs() - w / 2.0)).min(3.0 - r)
        };
        (m >= 0.0, m)
    };
    let in_s1 = |x: f64, y: f64| {
        let (r, psi) = (x.hypot(y), y.atan2(x));
        let m = if r <= 1.0 {
            1.0 - r
        } else {
            (delta(r) - (wrap(psi).abs() + w / 2.0)).min(3.0 - r)
        };
        (m >= 0.0, m)
    };
    let cell = |i: usize| res.cells[i].as_ref().expect("computed");
    let band = 1e-7;
    assert_eq!(disagreements(&res, |i| cell(i).reach == 1, in_w, band), 0);
    assert_eq!(
        disagreements(
            &res,
            |i| cell(i).reach == 1 && cell(i).lost[0] == 0,
            |x, y| {
                let (a, ma) = in_w(x, y);
                let (b, mb) = in_s1(x, y);
                (
                    a && b,
                    if a && b {
                        ma.min(mb)
                    } else if a {
                        mb
                    } else {
                        ma
                    },
                )
            },
            band
        ),
        0
    );
    let w_area = area(0.0, 3.0, |r| {
        if r <= 1.0 {
            TAU
        } else {
            (2.0 * delta(r) + w).min(TAU)
        }
    });
    let s1_area = area(0.0, 3.0, |r| {
        if r <= 1.0 {
            TAU
        } else {
            (2.0 * delta(r) - w).max(0.0)
        }
    });
    // Boundaries: W's outer arcs (< 2π·3) and two circle arcs of radius 2; S₁'s likewise.
    let tol = area_tolerance(&res, TAU * 3.0 + 2.0 * TAU * 2.0);
    assert!(
        (res.prefailure_measure - w_area).abs() < tol,
        "W(A) = {} vs {w_area} (±{tol})",
        res.prefailure_measure
    );
    let kept1 = res.prefailure_measure - res.per_joint_lost[0];
    assert!(
        (kept1 - s1_area).abs() < tol,
        "W ∩ S₁ = {kept1} vs {s1_area}"
    );
    assert!(res.is_empty(), "FTW = {} m²", res.ftw_measure);
    assert_eq!(res.per_joint_lost[1], res.prefailure_measure);
    assert_eq!(res.per_joint_lost[2], res.prefailure_measure);
}

/// W(A)'s largest radius for A₂ = A₃ = [a, b] by a dense scan of the box (|p| is continuous,
/// so its range over the box is an interval; 0 when the folded triangle θ₂ = θ₃ = 120° lies in
/// it).
fn box_max_radius([a, b]: [f64; 2]) -> f64 {
    let n = 2000;
    let mut best: f64 = 0.0;
    for i in 0..=n {
        for j in 0..=n {
            let t2 = a + (b - a) * i as f64 / n as f64;
            let t3 = a + (b - a) * j as f64 / n as f64;
            let r2 = 3.0 + 2.0 * t2.cos() + 2.0 * t3.cos() + 2.0 * (t2 + t3).cos();
            best = best.max(r2.max(0.0).sqrt());
        }
    }
    best
}

#[test]
fn limited_outer_joints_give_the_hand_derived_ftw_annulus() {
    let robot = planar3r();
    for (a, samples) in [([90.0, 150.0], 9), ([100.0, 140.0], 17), ([95.0, 145.0], 8)] {
        let ar = [f64::to_radians(a[0]), f64::to_radians(a[1])];
        let res = run(&robot, &config(&[[-180.0, 180.0], a, a], 160, samples));
        // Joint 1 unlimited: ⋂ W₁ is the unit disk. Joints 2, 3: the annulus.
        let (inner, outer) = lock2_annulus(ar);
        let rmax = box_max_radius(ar);
        let hi = outer.min(1.0).min(rmax);
        let expected = PI * (hi * hi - inner * inner).max(0.0);
        assert!(expected > 1.0, "a case with a real FTW: {expected}");
        let tol = area_tolerance(&res, TAU * (inner + hi));
        assert!(
            (res.ftw_measure - expected).abs() < tol,
            "A = {a:?}: FTW {} vs {expected} (±{tol})",
            res.ftw_measure
        );
        let in_ftw = |x: f64, y: f64| {
            let r = x.hypot(y);
            let m = (r - inner).min(hi - r);
            (m >= 0.0, m)
        };
        let cell = |i: usize| res.cells[i].as_ref().expect("computed").ftw == 1;
        assert_eq!(disagreements(&res, cell, in_ftw, 1e-6), 0, "A = {a:?}");
        assert!((res.ftw_share - res.ftw_measure / res.prefailure_measure).abs() < 1e-12);
    }
}

#[test]
fn the_critical_lock_angle_inside_a_is_found_not_just_sampled() {
    let robot = planar3r();
    // A₂ = [−30°, 30°]: the worst lock is φ = 0 (the straight elbow, inner radius 1), between
    // the two samples ±30°. Sampling alone keeps the band 2cos15° − 1 ≤ r < 1; the search
    // finds φ = 0 and FTW is empty, as ⋂ W₁ (the unit disk) ∩ {r ≥ 1} says.
    let limits = [[-180.0, 180.0], [-30.0, 30.0], [90.0, 150.0]];
    let mut c = config(&limits, 128, 2);
    c.refine = false;
    let sampled = run(&robot, &c);
    c.refine = true;
    let refined = run(&robot, &c);
    assert!(refined.is_empty(), "refined FTW = {}", refined.ftw_measure);
    let inner = 2.0 * (15f64.to_radians()).cos() - 1.0;
    assert!(sampled.ftw_measure > 0.5 * PI * (1.0 - inner * inner));
}

#[test]
fn ftw_is_inside_w_and_more_samples_or_refinement_never_grow_it() {
    let robot = planar3r();
    let limits = [[-40.0, 25.0], [60.0, 150.0], [-150.0, -70.0]];
    let mut last: Option<FtwResult> = None;
    for samples in [3, 5, 9, 17, 33] {
        let mut c = config(&limits, 96, samples);
        c.refine = false;
        let res = run(&robot, &c);
        for cell in res.cells.iter().flatten() {
            assert!(cell.ftw <= cell.reach);
        }
        assert!(res.ftw_measure <= res.prefailure_measure);
        if let Some(prev) = &last {
            // The samples nest (3 ⊂ 5 ⊂ 9 …), so every cell kept now was kept before.
            for (a, b) in res.cells.iter().zip(&prev.cells) {
                assert!(a.as_ref().expect("cell").ftw <= b.as_ref().expect("cell").ftw);
            }
            assert_eq!(
                res.prefailure_measure,
                prev.prefailure_measure.max(res.prefailure_measure)
            );
        }
        c.refine = true;
        let refined = run(&robot, &c);
        for (a, b) in refined.cells.iter().zip(&res.cells) {
            assert!(a.as_ref().expect("cell").ftw <= b.as_ref().expect("cell").ftw);
        }
        last = Some(res);
    }
    let last = last.expect("runs");
    assert!(last.ftw_measure > 0.0 && last.ftw_measure < last.prefailure_measure);
}

#[test]
fn ftw_is_the_same_on_any_thread_count_and_from_shards() {
    let robot = planar3r();
    let c = config(&[[-40.0, 25.0], [60.0, 150.0], [-150.0, -70.0]], 48, 9);
    let on = |threads: usize| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .expect("pool")
            .install(|| run(&robot, &c))
    };
    let one = on(1);
    for t in [2, 3, 5] {
        assert_eq!(on(t), one, "{t} threads");
    }
    let study = FtwStudy::new(robot.clone(), c.clone()).expect("study");
    let units = study.units().expect("units");
    for count in [1, 4, 7] {
        let parts: Vec<(String, Partial)> = (0..count)
            .map(|i| {
                let shard = Shard::new(i, count).expect("shard");
                let done = study
                    .run_units(shard.range(units), Control::silent())
                    .expect("shard run");
                let p = ftarm::study::partial_of(&study, (shard, units), &done, 0.0, 1)
                    .expect("partial");
                let name = format!("p{i}.json");
                (
                    name.clone(),
                    Partial::from_json(&p.to_json(), &name).expect("read"),
                )
            })
            .collect();
        let m = merge(parts, false).expect("merge");
        let (_, res) = ftarm::study::merged::<FtwStudy>(&m).expect("merged");
        assert_eq!(res, one, "{count} shards");
    }
}

#[test]
fn bad_inputs_are_refused_naming_the_field() {
    let planar = planar3r();
    let named = |robot: &Robot, c: &FtwConfig| c.check(robot).expect_err("refused").to_string();
    let ok = FtwConfig::new(TaskSpace::Planar, vec![[-10.0, 10.0]; 3]);
    assert!(ok.check(&planar).is_ok());
    let mut c = ok.clone();
    c.limits_deg[1] = [20.0, 10.0];
    assert!(
        named(&planar, &c).starts_with("limits_deg[2]"),
        "{}",
        named(&planar, &c)
    );
    c.limits_deg[1] = [-200.0, 200.0];
    assert!(named(&planar, &c).starts_with("limits_deg[2]"));
    c.limits_deg[1] = [f64::NAN, 1.0];
    assert!(named(&planar, &c).starts_with("limits_deg[2]"));
    c.limits_deg.pop();
    assert!(named(&planar, &c).starts_with("limits_deg"));
    let panda = preset("panda").expect("panda");
    // The Panda's joint 4 spans [−176°, −4°], its joint 6 [−1°, 215°].
    let mut inside = vec![[-10.0, 10.0]; 7];
    inside[3] = [-90.0, -10.0];
    inside[5] = [10.0, 90.0];
    let mut p = FtwConfig::new(TaskSpace::Position, inside);
    assert!(p.check(&panda).is_ok());
    p.limits_deg[3] = [-10.0, 10.0];
    let e = named(&panda, &p);
    assert!(
        e.starts_with("limits_deg[4]") && e.contains("physical"),
        "{e}"
    );
    p.limits_deg[3] = [-90.0, -10.0];
    p.task = TaskSpace::Planar;
    let e = named(&panda, &p);
    assert!(e.starts_with("task") && e.contains("parallel"), "{e}");
    let e = TaskSpace::parse("orbit").expect_err("unknown").to_string();
    assert!(e.starts_with("task") && e.contains("orbit"), "{e}");
    let mut r = ok.clone();
    r.resolution = 1;
    assert!(named(&planar, &r).starts_with("resolution"));
    r.resolution = 100_000;
    assert!(named(&planar, &r).starts_with("resolution"));
    let mut s = ok;
    s.lock_samples = 0;
    assert!(named(&planar, &s).starts_with("lock_samples"));
}

#[test]
fn task_measures_fast_equal_the_reference() {
    let mut rng = rand::rngs::SmallRng::seed_from_u64(9);
    let cases = [
        ("planar3r", TaskSpace::Planar),
        ("panda", TaskSpace::Position),
        ("iiwa7", TaskSpace::Position),
        ("optimized", TaskSpace::Pose),
    ];
    let mut eval = ChainEval::default();
    for (name, task) in cases {
        let robot = preset(name).expect("preset");
        task.check(&robot).expect("fits");
        let kernel = FaultKernel::new(&robot);
        for _ in 0..300 {
            let theta: Vec<f64> = (0..robot.dof())
                .map(|_| rng.random_range(-PI..PI))
                .collect();
            let r = task_measures(&robot, &theta, task);
            let f = fast_measures(&kernel, &theta, task, &mut eval);
            let scale = r.sigma_fail.iter().copied().fold(1.0, f64::max);
            for (a, b) in r.sigma_fail.iter().zip(&f.sigma_fail) {
                // √λ of a Gram eigenvalue: an absolute error of about √ε·σ₁.
                assert!((a - b).abs() <= 1e-7 * scale, "{name}: {a} vs {b}");
            }
            assert!((r.k - f.k).abs() <= 1e-7 * scale);
            assert!((r.isotropy - f.isotropy).abs() <= 1e-7, "{name}");
        }
    }
    // The planar 3R at θ = (0, 90°, 0): joints at (0, 0), (1, 0), (1, 1), tool at (1, 2);
    // column k = ẑ × lever = (−ly, lx): J's (x, y) rows are [[−2, −2, −1], [1, 0, 0]].
    // Dropping column 3 leaves |det| = 2 and ‖·‖²_F = 9, so σ₁σ₂ = 2, σ₁² + σ₂² = 9 and
    // ³σm = √((9 − √65)/2).
    let robot = planar3r();
    let m = task_measures(&robot, &[0.0, PI / 2.0, 0.0], TaskSpace::Planar);
    let expected = ((9.0 - 65f64.sqrt()) / 2.0).sqrt();
    assert!(
        (m.sigma_fail[2] - expected).abs() < 1e-12,
        "{:?}",
        m.sigma_fail
    );
}

#[test]
fn a_spatial_position_ftw_is_certified_and_inside_w() {
    let robot = preset("iiwa7").expect("iiwa7");
    let mut limits: Vec<[f64; 2]> = vec![[-60.0, 60.0]; 7];
    limits[3] = [-110.0, -30.0];
    let c = FtwConfig {
        resolution: 6,
        lock_samples: 3,
        ik_starts: 4,
        ..FtwConfig::new(TaskSpace::Position, limits)
    };
    let res = run(&robot, &c);
    assert!(res.prefailure_measure > 0.0);
    assert!(res.ftw_measure <= res.prefailure_measure);
    for cell in res.cells.iter().flatten() {
        assert!(cell.ftw <= cell.reach && cell.reach <= 1);
    }
    let again = run(&robot, &c);
    assert_eq!(again, res);
}
