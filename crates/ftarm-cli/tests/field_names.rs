//! The core names fields (`base`, `tip`, `theta_deg`, `allow_outside_limits`, `shard`); the
//! CLI spells them as its options. The same bad inputs are given to the Python package in
//! `crates/ftarm-py/tests/test_field_names.py`, which must name `base`, `tip` and
//! `allow_outside_limits=True` instead.

use std::process::Command;

/// stderr of a command that must fail with exit 2.
fn refusal(args: &[&str]) -> String {
    let out = Command::new(env!("CARGO_BIN_EXE_ftarm"))
        .args(args)
        .output()
        .expect("ftarm runs");
    let err = String::from_utf8_lossy(&out.stderr).into_owned();
    assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
    assert!(!err.contains("panicked"), "{err}");
    err
}

fn panda_urdf() -> String {
    format!(
        "{}/../ftarm/tests/data/urdf/panda.urdf",
        env!("CARGO_MANIFEST_DIR")
    )
}

#[test]
fn a_bad_link_names_the_option() {
    let urdf = panda_urdf();
    let err = refusal(&["measure", "--robot", &urdf, "--base", "nonesuch"]);
    let file = format!("error: {urdf}: ");
    assert!(
        err.starts_with(&format!("{file}--base 'nonesuch': no such link; links: ")),
        "{err}"
    );
    let err = refusal(&["measure", "--robot", &urdf, "--tip", "nonesuch"]);
    assert!(
        err.starts_with(&format!("{file}--tip 'nonesuch': no such link; links: ")),
        "{err}"
    );
    // A chain of a robot that is no URDF: both options named, each spelled as an option.
    let err = refusal(&["measure", "--robot", "panda", "--base", "x"]);
    assert_eq!(
        err.trim_end(),
        "error: --base/--tip: apply to URDF files only, not to 'panda'"
    );
}

#[test]
fn an_angle_outside_the_limits_names_the_option_that_allows_it() {
    let err = refusal(&[
        "measure",
        "--robot",
        "panda",
        "--theta-deg",
        "170,0,0,-90,0,90,45",
    ]);
    assert_eq!(
        err.trim_end(),
        "error: --theta-deg: joint 1 at 170° is outside its limits [-166.0031°, 166.0031°] \
         (--allow-outside-limits to analyse such a configuration)"
    );
    let err = refusal(&["measure", "--robot", "panda", "--theta-deg", "0,0,0"]);
    assert_eq!(
        err.trim_end(),
        "error: --theta-deg: expected 7 joint angles for robot 'Franka Emika Panda (FER)', got 3"
    );
}

#[test]
fn a_study_that_cannot_be_sharded_names_the_option() {
    let dir = std::env::temp_dir().join(format!("ftarm-field-names-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let partial = dir.join("never.json");
    let partial = partial.to_str().expect("UTF-8 path");
    let err = refusal(&[
        "trajectory",
        "--mode",
        "local",
        "--shard",
        "0/2",
        "--partial",
        partial,
    ]);
    assert!(
        err.starts_with("error: --shard: a local-mode trajectory is one walk"),
        "{err}"
    );
    assert!(!std::path::Path::new(partial).exists());
}
