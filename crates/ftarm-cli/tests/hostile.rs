//! The hostile-input corpus (`tests/hostile/cases.txt` at the workspace root): every input a
//! hostile user tried, each with its exit status and a fragment of its message, plus the cases
//! a line cannot say: a closed or full stdout, a symlinked output, a device node made here (as
//! root only, never one of /dev), and that a refused run wrote nothing.

use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};

use ftarm::study::partial::Partial;

fn ftarm() -> Command {
    Command::new(env!("CARGO_BIN_EXE_ftarm"))
}

fn run(args: &[&str]) -> Output {
    ftarm().args(args).output().expect("ftarm runs")
}

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../tests/hostile")
}

fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("ftarm-hostile-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).expect("scratch folder");
    d
}

fn s(p: &Path) -> String {
    p.to_string_lossy().into_owned()
}

fn ok(args: &[&str]) {
    let out = run(args);
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
}

/// A copy of partial `from` with its first unit's `field` set to `value`, its hash computed
/// anew (so that the merge's range check, not the hash, must catch it) when `reseal`.
fn edited(from: &Path, to: &Path, field: &str, value: f64, reseal: bool) {
    let text = std::fs::read_to_string(from).expect("partial");
    let mut p: Partial = serde_json::from_str(&text).expect("partial JSON");
    p.data[0][field] = serde_json::json!(value);
    if reseal {
        let sealed =
            Partial::new(p.id, p.shard, p.units, &p.data, p.seconds, p.threads).expect("reseal");
        p = sealed;
    }
    std::fs::write(to, p.to_json()).expect("write");
}

/// The folder `$D` of the corpus with what its header lists.
fn fixtures(d: &Path, files: &Path) {
    let made = Command::new("mkfifo").arg(d.join("fifo")).status();
    assert!(made.is_ok_and(|s| s.success()), "mkfifo");
    std::fs::create_dir_all(d.join("folder")).expect("folder");
    std::os::unix::fs::symlink("/dev/zero", d.join("zero-link")).expect("symlink");
    std::fs::write(d.join("kept.csv"), "kept\n").expect("kept");
    let workspace = |robot: &str, shard: &str, out: &Path| {
        ok(&[
            "workspace",
            "--robot",
            robot,
            "--positions",
            "6",
            "--orientations",
            "2",
            "--position-starts",
            "2",
            "--ik-starts",
            "2",
            "--threads",
            "2",
            "--shard",
            shard,
            "--partial",
            &s(out),
        ]);
    };
    let robot = s(&files.join("robot.json"));
    workspace(&robot, "0/2", &d.join("w0.json"));
    workspace(&robot, "1/2", &d.join("w1.json"));
    workspace(
        &s(&files.join("robot-edited.json")),
        "1/2",
        &d.join("e1.json"),
    );
    let w0 = d.join("w0.json");
    edited(&w0, &d.join("w0-edited.json"), "k3_global", 0.125, false);
    edited(&w0, &d.join("w0-reach5.json"), "orient_reach", 5.0, true);
    edited(
        &w0,
        &d.join("w0-reach-neg.json"),
        "orient_reach",
        -3.0,
        true,
    );
    edited(
        &w0,
        &d.join("w0-reach-huge.json"),
        "orient_reach",
        1e300,
        true,
    );
    for i in 0..2 {
        ok(&[
            "optimize",
            "--starts",
            "2",
            "--refine",
            "1",
            "--max-steps",
            "20",
            "--shard",
            &format!("{i}/2"),
            "--partial",
            &s(&d.join(format!("o{i}.json"))),
        ]);
    }
}

#[test]
fn the_corpus_gives_each_case_its_status_and_message() {
    let d = scratch("corpus");
    let files = root().join("files");
    fixtures(&d, &files);
    let text = std::fs::read_to_string(root().join("cases.txt")).expect("cases.txt");
    let (dv, fv) = (s(&d), s(&files));
    let mut failures = Vec::new();
    let mut cases = 0;
    for (n, line) in text.lines().enumerate() {
        let line = line.trim();
        if line.is_empty() || line.starts_with('#') {
            continue;
        }
        let fields: Vec<&str> = line.splitn(3, " | ").collect();
        let [exit, fragment, args] = fields[..] else {
            panic!("cases.txt line {}: not EXIT | FRAGMENT | ARGS", n + 1);
        };
        let exit: i32 = exit.parse().expect("EXIT is a number");
        let fragment = fragment.replace("$D", &dv).replace("$F", &fv);
        let args: Vec<String> = args
            .split(' ')
            .map(|a| a.replace("$D", &dv).replace("$F", &fv))
            .collect();
        let out = ftarm()
            .args(&args)
            .stdin(Stdio::null())
            .output()
            .expect("runs");
        let (stdout, stderr) = (
            String::from_utf8_lossy(&out.stdout),
            String::from_utf8_lossy(&out.stderr),
        );
        let shown = if exit == 0 { &stdout } else { &stderr };
        if out.status.code() != Some(exit)
            || !shown.contains(&fragment)
            || stderr.contains("panicked")
        {
            failures.push(format!(
                "line {}: ftarm {}\n  expected exit {exit} with '{fragment}'\n  got {:?}: {}",
                n + 1,
                args.join(" "),
                out.status.code(),
                shown.trim()
            ));
        }
        cases += 1;
    }
    assert!(cases >= 40, "only {cases} cases");
    let written: Vec<String> = std::fs::read_dir(&d)
        .expect("ls")
        .filter_map(Result::ok)
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .filter(|n| n.starts_with("never") || n.contains(".ftarm-"))
        .collect();
    assert!(written.is_empty(), "refused runs wrote {written:?}");
    assert!(
        std::fs::symlink_metadata(d.join("fifo"))
            .is_ok_and(|m| std::os::unix::fs::FileTypeExt::is_fifo(&m.file_type())),
        "the FIFO is still a FIFO"
    );
    assert!(failures.is_empty(), "{}", failures.join("\n"));
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn a_closed_stdout_ends_quietly_with_status_141() {
    for args in [
        &["measure", "--robot", "optimized", "--json"][..],
        &["export", "--robot", "panda", "--format", "urdf"][..],
    ] {
        // The reader is gone before ftarm starts, so its first write meets a closed pipe.
        let (reader, writer) = std::io::pipe().expect("pipe");
        drop(reader);
        let out = ftarm()
            .args(args)
            .stdout(writer)
            .stderr(Stdio::piped())
            .output()
            .expect("runs");
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(141), "{args:?}: {stderr}");
        assert!(stderr.is_empty(), "{args:?}: quiet, got {stderr}");
    }
}

#[test]
fn a_full_stdout_is_an_error_naming_stdout() {
    let Ok(full) = std::fs::OpenOptions::new().write(true).open("/dev/full") else {
        return; // No /dev/full on this system.
    };
    let out = ftarm()
        .args(["measure", "--robot", "optimized", "--json"])
        .stdout(full)
        .output()
        .expect("runs");
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{stderr}");
    assert!(
        stderr.contains("error: stdout: cannot write: No space left on device"),
        "{stderr}"
    );
    assert!(!stderr.contains("panicked"), "{stderr}");
}

#[test]
fn an_output_through_a_symlink_replaces_its_target_and_keeps_the_link() {
    let d = scratch("symlink");
    let target = d.join("robot.urdf");
    std::fs::write(&target, "old").expect("target");
    let link = d.join("link.urdf");
    std::os::unix::fs::symlink(&target, &link).expect("link");
    ok(&[
        "export",
        "--robot",
        "pa10",
        "--format",
        "urdf",
        "--out",
        &s(&link),
    ]);
    assert!(
        std::fs::symlink_metadata(&link)
            .expect("link")
            .file_type()
            .is_symlink()
    );
    let text = std::fs::read_to_string(&target).expect("target");
    assert!(text.starts_with("<?xml"), "{text}");
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn a_device_node_is_refused_and_left_as_it_was() {
    let uid = Command::new("id").arg("-u").output().expect("id");
    if String::from_utf8_lossy(&uid.stdout).trim() != "0" {
        eprintln!("skipped: mknod needs root");
        return;
    }
    let d = scratch("mknod");
    let node = d.join("null");
    // A node of our own, the same device as /dev/null (1, 3); /dev itself is never touched.
    let made = Command::new("mknod")
        .arg(&node)
        .args(["c", "1", "3"])
        .output();
    match made {
        Ok(out) if out.status.success() => {}
        // Root without CAP_MKNOD (an unprivileged container): no node to test against.
        Ok(out) if String::from_utf8_lossy(&out.stderr).contains("not permitted") => {
            eprintln!("skipped: mknod is not permitted here");
            return;
        }
        other => panic!("mknod: {other:?}"),
    }
    for args in [
        vec![
            "export",
            "--robot",
            "pa10",
            "--format",
            "urdf",
            "--out",
            &s(&node),
        ],
        vec![
            "optimize",
            "--starts",
            "2",
            "--refine",
            "1",
            "--max-steps",
            "5",
            "--shard",
            "0/2",
            "--partial",
            &s(&node),
        ],
    ] {
        let out = run(&args);
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {stderr}");
        assert!(stderr.contains("it is a character device"), "{stderr}");
        let meta = std::fs::symlink_metadata(&node).expect("still there");
        assert!(
            std::os::unix::fs::FileTypeExt::is_char_device(&meta.file_type()),
            "the node is still a device"
        );
    }
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn a_huge_angle_is_its_reduction_modulo_360() {
    let k = |deg: &str| -> f64 {
        let out = run(&[
            "measure",
            "--robot",
            "optimized",
            "--theta-deg",
            deg,
            "--json",
        ]);
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        let v: serde_json::Value = serde_json::from_slice(&out.stdout).expect("json");
        v["k"].as_f64().expect("k")
    };
    assert_eq!(
        k("3600000000,40,100,300,300,250,90"),
        k("0,40,100,300,300,250,90")
    );
    assert_eq!(
        k("-719.5,40,100,300,300,250,90"),
        k("0.5,40,100,300,300,250,90")
    );
}
