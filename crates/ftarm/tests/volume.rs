//! The 3-D grid of the workspace (§IV.A, Figs. 5/6/8 in 3-D) and result files: the job
//! stepped to the end is the parallel run, the cells are the grid centres inside the ball,
//! shards are the single run's poses, PA-10 (K = 0 everywhere) is never fault tolerant, and
//! result files round-trip (JSON and CSV), refuse another robot or length scale by name and
//! refuse truncated or broken files naming the file.

use ftarm::analysis::Control;
use ftarm::analysis::slice::{Plane, SliceConfig, SliceQuantity, slice};
use ftarm::analysis::volume::{
    VolumeConfig, VolumeJob, volume, volume_outcomes, volume_result, volume_units,
};
use ftarm::analysis::workspace::{WorkspaceConfig, workspace};
use ftarm::analysis::workspace_cloud::{CloudSource, WorkspaceCloud};
use ftarm::job::{Job, run_to_end};
use ftarm::model::presets::preset;
use ftarm::model::robot::Robot;
use ftarm::solvers::sampling::reach_bound;
use ftarm::study::result_file::{ResultBody, ResultFile};

fn robot(name: &str) -> Robot {
    preset(name).expect("preset")
}

fn small(resolution: usize, orientations: usize) -> VolumeConfig {
    VolumeConfig {
        resolution,
        orientations,
        ik_starts: 2,
        seed: 5,
        ..VolumeConfig::default()
    }
}

/// Grid centres (−R + (i + ½)h, …) with |p| ≤ R, counted independently of the core.
fn centres_inside(n: usize, r: f64) -> usize {
    let h = 2.0 * r / n as f64;
    let c = |i: usize| -r + (i as f64 + 0.5) * h;
    let mut count = 0;
    for i in 0..n {
        for j in 0..n {
            for k in 0..n {
                if (c(i).powi(2) + c(j).powi(2) + c(k).powi(2)).sqrt() <= r {
                    count += 1;
                }
            }
        }
    }
    count
}

#[test]
fn volume_job_equals_the_parallel_volume_and_shards_are_its_poses() {
    let r = robot("optimized");
    let cfg = small(4, 2);
    let whole = volume(&r, r.home(), &cfg, Control::silent()).expect("volume");
    // N = 4: the 8 cells at (±R/4)³ and the 24 with one coordinate ±3R/4 are inside.
    assert_eq!(whole.cells.len(), 32);
    assert_eq!(whole.cells.len(), centres_inside(4, reach_bound(&r)));
    assert_eq!(whole.radius, reach_bound(&r));
    let mut job = VolumeJob::new(&r, r.home(), &cfg).expect("job");
    assert_eq!(job.total(), 64);
    job.step();
    job.step();
    // After one cell, every cell shows its estimate, one of them exact.
    let filled = job.filled(SliceQuantity::Reachable);
    assert_eq!(filled.iter().flatten().count(), 32);
    assert_eq!(filled.iter().flatten().filter(|v| v.1).count(), 1);
    run_to_end(&mut job, Control::silent()).expect("run");
    assert_eq!(job.result(), &whole);
    for c in &whole.cells {
        assert_eq!(c.evaluated, 2);
        assert!(
            c.reachable >= c.ft_global && c.ft_global >= c.ft_local,
            "{c:?}"
        );
    }
    // Three shards of the poses, put back in order, are the single run.
    let units = volume_units(&r, r.home(), &cfg).expect("units");
    let mut outcomes = Vec::new();
    for range in [0..20, 20..41, 41..units] {
        outcomes.extend(
            volume_outcomes(&r, r.home(), &cfg, range, Control::silent())
                .expect("outcomes")
                .into_iter()
                .map(Some),
        );
    }
    assert_eq!(
        volume_result(&r, r.home(), &cfg, &outcomes).expect("result"),
        whole
    );
    let (reach, n) = whole.mean(SliceQuantity::Reachable);
    assert_eq!(n, 32);
    assert!(reach > 10.0, "reachable share {reach}");
    let csv = whole.to_csv();
    assert!(csv.starts_with("i,j,k,x,y,z,orientations,reach_pct,"));
    assert_eq!(csv.lines().count(), 33);
}

#[test]
fn cells_inside_the_ball_match_an_independent_count() {
    let r = robot("panda");
    for n in [2, 5, 9, 16] {
        let cfg = VolumeConfig {
            resolution: n,
            ..VolumeConfig::default()
        };
        let job = VolumeJob::new(&r, r.home(), &cfg).expect("job");
        let res = job.result();
        assert_eq!(res.cells.len(), centres_inside(n, res.radius), "N = {n}");
        assert_eq!(res.centre, <[f64; 3]>::from(r.base().translation));
        let h = res.cell_size();
        for c in &res.cells {
            let [i, j, k] = c.index;
            let want = [i, j, k].map(|x| -res.radius + (x as f64 + 0.5) * h);
            for (a, w) in want.iter().enumerate() {
                assert!((c.position[a] - res.centre[a] - w).abs() < 1e-12);
            }
        }
    }
}

#[test]
fn pa10_volume_is_reachable_but_never_fault_tolerant() {
    let r = robot("pa10");
    let res = volume(&r, r.home(), &small(4, 1), Control::silent()).expect("volume");
    assert!(res.mean(SliceQuantity::Reachable).0 > 0.0);
    assert_eq!(res.mean(SliceQuantity::FaultTolerantGlobal).0, 0.0);
    assert_eq!(res.mean(SliceQuantity::FaultTolerantLocal).0, 0.0);
    let cloud = WorkspaceCloud::from_volume(&res);
    assert_eq!(cloud.source, CloudSource::Volume);
    assert_eq!(cloud.points.len(), res.cells.len());
    assert!(cloud.points.iter().all(|p| p.ft_global_pct == Some(0.0)));
}

#[test]
fn volume_config_refuses_bad_sizes_by_name() {
    let bad = |c: VolumeConfig, field: &str| {
        let e = c.check().expect_err(field).to_string();
        assert!(e.starts_with(field), "{field}: {e}");
    };
    bad(small(1, 1), "resolution");
    bad(small(65, 1), "resolution");
    bad(small(4, 0), "orientations");
    bad(small(4, 1025), "orientations");
    bad(
        VolumeConfig {
            ik_starts: 0,
            ..small(4, 1)
        },
        "ik_starts",
    );
    bad(
        VolumeConfig {
            radius: Some(-1.0),
            ..small(4, 1)
        },
        "radius",
    );
    bad(
        VolumeConfig {
            threshold: f64::NAN,
            ..small(4, 1)
        },
        "threshold",
    );
    assert!(VolumeConfig::default().check().is_ok());
    assert_eq!(VolumeConfig::default().resolution, 12);
}

/// JSON and CSV of `file` parse back to the same cloud (and, for grids, the same file).
fn round_trips(file: &ResultFile, exact_csv: bool) {
    let json = ResultFile::parse("r.json", &file.to_json()).expect("json");
    assert_eq!(&json, file);
    assert_eq!(json.cloud(), file.cloud());
    let csv = ResultFile::parse("r.csv", &file.to_csv()).expect("csv");
    assert_eq!(csv.cloud(), file.cloud());
    assert_eq!(csv.id, file.id);
    if exact_csv {
        assert_eq!(&csv, file);
    }
}

#[test]
fn result_files_round_trip_and_refuse_other_robots_and_broken_files() {
    let r = robot("optimized");
    let vcfg = small(3, 1);
    let v = volume(&r, r.home(), &vcfg, Control::silent()).expect("volume");
    let vf = ResultFile::new(&r, r.home(), &vcfg, ResultBody::Volume(v)).expect("file");
    round_trips(&vf, true);
    assert_eq!(vf.cloud().source, CloudSource::Volume);
    let scfg = SliceConfig {
        plane: Plane::Xy,
        resolution: 4,
        orientations: 1,
        ik_starts: 2,
        local: false,
        ..SliceConfig::default()
    };
    let s = slice(&r, r.home(), &scfg, Control::silent()).expect("slice");
    let sf = ResultFile::new(&r, r.home(), &scfg, ResultBody::Slice(s)).expect("file");
    round_trips(&sf, true);
    assert!(sf.cloud().points.iter().all(|p| p.ft_local_pct.is_none()));
    let wcfg = WorkspaceConfig {
        positions: 3,
        orientations: 2,
        position_starts: 2,
        ik_starts: 2,
        ..WorkspaceConfig::default()
    };
    let w = workspace(&r, r.home(), &wcfg, Control::silent()).expect("workspace");
    let wf = ResultFile::new(&r, r.home(), &wcfg, ResultBody::Workspace(w)).expect("file");
    round_trips(&wf, false);
    assert_eq!(wf.cloud().points.len(), 3);

    // The robot check.
    vf.check_robot(&r).expect("same robot");
    let e = vf
        .check_robot(&robot("panda"))
        .expect_err("panda")
        .to_string();
    assert!(
        e.contains("this result is for 'Optimized (Table III)'")
            && e.contains(&format!("the current robot is '{}'", robot("panda").name())),
        "{e}"
    );
    let scaled = r.with_length_scale(5.1).expect("L");
    let e = vf.check_robot(&scaled).expect_err("L").to_string();
    assert!(
        e.contains("length scale 1 m") && e.contains("is 5.1 m"),
        "{e}"
    );
    let mut spec = r.spec().clone();
    spec.joints[2].a += 0.01;
    let e = vf
        .check_robot(&Robot::new(spec).expect("robot"))
        .expect_err("DH")
        .to_string();
    assert!(e.contains("joint 3 a"), "{e}");

    // Broken files are refused naming the file and what is wrong.
    let json = vf.to_json();
    let e = ResultFile::parse("cut.json", &json[..json.len() / 2])
        .expect_err("truncated")
        .to_string();
    assert!(e.starts_with("cut.json") && e.contains("truncated"), "{e}");
    let csv = vf.to_csv();
    let mut lines: Vec<String> = csv.lines().map(str::to_owned).collect();
    let last = lines.len() - 1;
    lines[last] = lines[last].rsplit_once(',').expect("row").0.to_owned();
    let e = ResultFile::parse("broken.csv", &lines.join("\n"))
        .expect_err("broken row")
        .to_string();
    assert!(
        e.starts_with("broken.csv") && e.contains(&format!("line {}", last + 1)),
        "{e}"
    );
    // A share that is not k of the M = 1 orientations, and a cell outside the run's grid.
    let mut bad = csv.lines().map(str::to_owned).collect::<Vec<_>>();
    let mut f: Vec<String> = bad[last].split(',').map(str::to_owned).collect();
    f[7] = "33.000".into();
    bad[last] = f.join(",");
    let e = ResultFile::parse("share.csv", &bad.join("\n"))
        .expect_err("share")
        .to_string();
    assert!(
        e.contains("share.csv") && e.contains("not a share of 1"),
        "{e}"
    );
    f[7] = "0.000".into();
    f[0] = "9".into();
    bad[last] = f.join(",");
    let e = ResultFile::parse("index.csv", &bad.join("\n"))
        .expect_err("index")
        .to_string();
    assert!(e.contains("index.csv") && e.contains("cell [9,"), "{e}");
    let e = ResultFile::parse("cut.csv", &csv[..csv.len() / 3])
        .expect_err("truncated csv")
        .to_string();
    assert!(e.starts_with("cut.csv"), "{e}");
    let e = ResultFile::parse("x.txt", "hello")
        .expect_err("unknown")
        .to_string();
    assert!(
        e.starts_with("x.txt") && e.contains("not an ftarm result"),
        "{e}"
    );
}

/// A grid in progress as a cloud: every cell with a completed coarser cell is there, the ones
/// not computed yet marked estimated with `filled`'s shares; finished, it is `from_volume`.
#[test]
fn a_partial_volume_is_a_coarser_picture_of_the_whole() {
    let robot = robot("optimized");
    let config = small(4, 2);
    let mut job = VolumeJob::new(&robot, robot.home(), &config).expect("job");
    let m = config.orientations;
    // The centre cell, then a few more.
    for _ in 0..3 * m {
        job.step();
    }
    let partial = job.result();
    let cloud = WorkspaceCloud::from_volume_filled(partial);
    let complete = partial.cells.iter().filter(|c| partial.complete(c)).count();
    assert_eq!(complete, 3);
    assert_eq!(
        cloud.points.len(),
        partial.cells.len(),
        "every cell has an estimate"
    );
    assert_eq!(
        cloud.points.iter().filter(|p| !p.estimated).count(),
        complete
    );
    let filled = partial.filled(SliceQuantity::FaultTolerantGlobal);
    for (p, f) in cloud.points.iter().zip(&filled) {
        let (share, done) = f.expect("filled");
        assert_eq!((p.ft_global_pct, p.estimated), (Some(share), !done));
    }
    while job.step() {}
    let done = job.result();
    let whole = WorkspaceCloud::from_volume_filled(done);
    assert_eq!(whole, WorkspaceCloud::from_volume(done));
}
