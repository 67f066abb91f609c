//! `analysis::compare`: deterministic across thread counts, exact structural zeros of the S-R-S
//! arms (their elbow, joint 4), none for the paper's Table III arm, consistent statistics.
//! `CompareJob` stepped to the end gives exactly `compare`'s rows.

use ftarm::analysis::Control;
use ftarm::analysis::compare::{ArmComparison, CompareConfig, compare, quantile};
use ftarm::analysis::compare::{BLOCK, CompareJob};
use ftarm::job::Job as _;
use ftarm::model::length_scale::LengthScale;
use ftarm::model::presets::preset;
use ftarm::model::robot::Robot;

fn robot(name: &str) -> Robot {
    preset(name).expect("preset")
}

fn config(configs: usize) -> CompareConfig {
    CompareConfig {
        configs,
        gamma: 0.05,
        seed: 3,
        starts: 1,
    }
}

fn run(robots: &[Robot], cfg: &CompareConfig, threads: usize) -> Vec<ArmComparison> {
    rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .expect("pool")
        .install(|| compare(robots, cfg, Control::silent()))
        .expect("compare")
}

#[test]
fn identical_for_one_two_and_three_threads() {
    let robots = [robot("optimized"), robot("pa10"), robot("panda")];
    let cfg = config(300);
    let one = run(&robots, &cfg, 1);
    assert_eq!(one.len(), 3);
    assert_eq!(one[0].name, robots[0].name(), "in the order given");
    for threads in [2, 3] {
        assert_eq!(run(&robots, &cfg, threads), one, "{threads} threads");
    }
}

#[test]
fn the_srs_arms_are_structurally_zero_at_the_elbow() {
    for name in ["pa10", "iiwa7", "iiwa14", "wam7"] {
        let r = &run(&[robot(name)], &config(200), 2)[0];
        assert!(r.structural_zero, "{name}: {r:?}");
        assert_eq!(r.structural_joint, Some(4), "{name}: the elbow");
        let reason = r.reason.as_deref().expect("a reason");
        assert!(reason.contains("S-R-S"), "{name}: {reason}");
        assert!(
            r.k_max <= 1e-10 * r.sigma_ave * 6.0,
            "{name}: K max {}",
            r.k_max
        );
        assert!(
            r.worst_joint_share[3] > 0.5,
            "{name}: the elbow is the worst failure most of the time: {:?}",
            r.worst_joint_share
        );
    }
}

#[test]
fn the_table_iii_arm_is_not_structurally_zero() {
    let r = &run(&[robot("optimized")], &config(300), 2)[0];
    assert!(!r.structural_zero, "{r:?}");
    assert_eq!(r.structural_joint, None);
    assert_eq!(r.reason, None);
    assert!(r.k_median > 1e-3, "median K {}", r.k_median);
    // The paper's eq. 18 optimum is K = 0.3743: a one-start search and the ascent from the
    // best sample find a local maximum well above the median, and nothing exceeds the optimum.
    assert!(r.best_k > 0.2 && r.best_k < 0.3744, "best K {}", r.best_k);
    assert!(r.best_k > r.k_median);
    assert!(r.k_max <= 0.3744, "K max {}", r.k_max);
    // Reach: at most the R_max = 5.1 m bound of §IV.A, and most of it.
    assert!(r.reach > 4.0 && r.reach <= 5.1 + 1e-9, "reach {}", r.reach);
}

#[test]
fn statistics_are_consistent() {
    let robots = [
        robot("optimized"),
        robot("panda"),
        robot("gen3"),
        robot("pa10"),
    ];
    for r in run(&robots, &config(400), 2) {
        let sum: f64 = r.worst_joint_share.iter().sum();
        assert!((sum - 1.0).abs() < 1e-12, "{}: shares sum to {sum}", r.name);
        assert_eq!(r.worst_joint_share.len(), r.dof);
        let q = [
            r.k_min, r.k_p25, r.k_median, r.k_p75, r.k_p90, r.k_p99, r.k_max,
        ];
        assert!(q.windows(2).all(|w| w[0] <= w[1]), "{}: {q:?}", r.name);
        assert!((0.0..=1.0).contains(&r.fraction_above));
        assert!(r.sigma_ave > 0.0 && r.reach > 0.0);
        assert_eq!(r.configs, 400);
        assert_eq!(r.length_scale, 1.0);
        assert!(
            r.best_k >= r.k_max,
            "{}: best K {} < K max {}",
            r.name,
            r.best_k,
            r.k_max
        );
    }
}

#[test]
fn quantiles_interpolate_between_order_statistics() {
    let xs = [1.0, 2.0, 3.0, 4.0, 5.0];
    assert_eq!(quantile(&xs, 0.5), 3.0);
    assert_eq!(quantile(&xs, 0.0), 1.0);
    assert_eq!(quantile(&xs, 1.0), 5.0);
    assert!((quantile(&xs, 0.9) - 4.6).abs() < 1e-15);
    assert_eq!(quantile(&[2.0, 4.0], 0.5), 3.0);
}

#[test]
fn the_length_scale_divides_k_and_sigma_ave_and_leaves_the_reach() {
    let base = robot("optimized");
    let scaled = LengthScale::Metres(2.0)
        .apply(&base, "--length-scale")
        .expect("L = 2");
    let [a, b] = [base, scaled].map(|r| run(&[r], &config(100), 1).remove(0));
    assert_eq!(b.length_scale, 2.0);
    assert_eq!(a.reach, b.reach, "positions stay in metres");
    assert!(b.k_median < a.k_median, "linear rows shrink: K drops");
    assert_eq!(a.worst_joint_share.len(), b.worst_joint_share.len());
}

#[test]
fn bad_configs_and_gamma_are_named() {
    let r = [robot("optimized")];
    for (cfg, name) in [
        (
            CompareConfig {
                configs: 1,
                ..config(2)
            },
            "configs",
        ),
        (
            CompareConfig {
                gamma: f64::NAN,
                ..config(2)
            },
            "gamma",
        ),
        (
            CompareConfig {
                gamma: -1.0,
                ..config(2)
            },
            "gamma",
        ),
        (
            CompareConfig {
                starts: 0,
                ..config(2)
            },
            "starts",
        ),
    ] {
        let e = compare(&r, &cfg, Control::silent()).expect_err("refused");
        assert!(e.to_string().starts_with(name), "{name}: {e}");
    }
    assert!(compare(&[], &config(2), Control::silent()).is_err());
}

/// Steps `job` to the end, checking its progress: `done` rises by one per step and never
/// passes `total`, which stays fixed.
fn step_to_end(job: &mut CompareJob) -> usize {
    let total = job.total();
    let mut steps = 0;
    while !job.finished() {
        let before = job.done();
        let more = job.step();
        steps += 1;
        assert_eq!(job.done(), before + 1, "one unit per step");
        assert!(job.done() <= total);
        assert_eq!(job.total(), total);
        assert_eq!(more, job.done() < total);
        assert!(steps <= total, "more steps than units");
    }
    assert!(!job.step(), "a finished job has no work");
    assert_eq!(job.done(), total);
    steps
}

#[test]
fn the_job_stepped_to_the_end_equals_compare() {
    let robots = vec![robot("pa10"), robot("optimized"), robot("panda")];
    // 101 samples: three full blocks and a partial one; 3 starts: 3 refinements.
    let cfg = CompareConfig {
        starts: 3,
        ..config(101)
    };
    let mut job = CompareJob::new(robots.clone(), &cfg).expect("job");
    assert_eq!(job.units_per_arm(), 101_usize.div_ceil(BLOCK) + 3 + 3 + 1);
    assert_eq!(job.total(), 3 * job.units_per_arm());
    assert_eq!(job.done(), 0);
    assert!(job.results().is_empty() && job.provisional().is_none());
    // After one block: a provisional row over the block's samples, no finished row.
    job.step();
    let p = job.provisional().expect("provisional");
    assert_eq!((p.name.as_str(), p.configs), (robots[0].name(), BLOCK));
    assert!(job.results().is_empty());
    let steps = 1 + step_to_end(&mut job);
    assert_eq!(steps, job.total());
    assert!(job.provisional().is_none());
    let core = compare(&robots, &cfg, Control::silent()).expect("compare");
    assert_eq!(job.results(), core.as_slice());
    assert!(job.results()[0].structural_zero && !job.results()[1].structural_zero);
}

#[test]
fn the_job_finishes_one_arm_per_units_per_arm() {
    let robots = vec![robot("optimized"), robot("pa10")];
    let cfg = config(40);
    let mut job = CompareJob::new(robots, &cfg).expect("job");
    let per = job.units_per_arm();
    assert_eq!(
        per,
        2 + 1 + 1 + 1,
        "2 blocks, 1 start, 1 refinement, 1 summary"
    );
    for _ in 0..per - 1 {
        job.step();
    }
    assert!(job.results().is_empty(), "not before its last unit");
    job.step();
    assert_eq!(job.results().len(), 1);
    assert_eq!(job.done(), per);
    let p = job.provisional();
    assert!(p.is_none(), "the second arm has no samples yet: {p:?}");
    job.step();
    assert_eq!(job.provisional().map(|p| p.configs), Some(BLOCK));
}

#[test]
fn the_job_refuses_what_compare_refuses() {
    let bad = config(1);
    let e = CompareJob::new(vec![robot("optimized")], &bad).expect_err("N = 1");
    assert_eq!(
        e,
        compare(&[robot("optimized")], &bad, Control::silent()).expect_err("compare")
    );
    assert!(e.to_string().starts_with("configs"), "{e}");
    let e = CompareJob::new(Vec::new(), &config(10)).expect_err("no robots");
    assert!(e.to_string().contains("at least one robot"), "{e}");
    let nan = CompareConfig {
        gamma: f64::NAN,
        ..config(10)
    };
    let e = CompareJob::new(vec![robot("pa10")], &nan).expect_err("γ");
    assert!(e.to_string().starts_with("gamma"), "{e}");
}

/// The longest unit of each kind on the Panda and the Table III arm at the app's defaults
/// (N = 500, 16 starts); run with `--release --ignored --nocapture` to see the times.
#[test]
#[ignore = "timing report, not a check"]
fn unit_times() {
    for name in ["panda", "optimized"] {
        let cfg = CompareConfig {
            configs: 500,
            ..CompareConfig::default()
        };
        let mut job = CompareJob::new(vec![robot(name)], &cfg).expect("job");
        let blocks = cfg.configs.div_ceil(BLOCK);
        let mut times = Vec::new();
        while !job.finished() {
            let t = std::time::Instant::now();
            job.step();
            times.push(t.elapsed().as_secs_f64() * 1e3);
        }
        let max = |xs: &[f64]| xs.iter().copied().fold(0.0, f64::max);
        let starts = &times[blocks..blocks + cfg.starts];
        let refine = &times[blocks + cfg.starts..times.len() - 1];
        let mean = |xs: &[f64]| xs.iter().sum::<f64>() / xs.len() as f64;
        println!(
            "{name}: sample block mean {:.2} ms max {:.2} ms, start max {:.2} ms (sum {:.1}), \
             refinement max {:.2} ms, summary {:.2} ms",
            mean(&times[..blocks]),
            max(&times[..blocks]),
            max(starts),
            starts.iter().sum::<f64>(),
            max(refine),
            times[times.len() - 1]
        );
    }
}
