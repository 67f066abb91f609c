//! The `ftarm` binary: JSON outputs and bad-input handling (exit code 2, one clear message).

use std::process::{Command, Output};

fn ftarm(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_ftarm"))
        .args(args)
        .output()
        .expect("ftarm runs")
}

fn json(args: &[&str]) -> serde_json::Value {
    let out = ftarm(args);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).expect("one JSON object")
}

fn temp_file(name: &str, text: &str) -> String {
    let dir = std::env::temp_dir().join(format!("ftarm-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let p = dir.join(name);
    std::fs::write(&p, text).expect("write");
    p.to_string_lossy().into_owned()
}

#[test]
fn measure_json_has_every_key_with_the_paper_values() {
    let v = json(&[
        "measure",
        "--robot",
        "optimized",
        "--theta-deg",
        "0,23,132,316,307,273,114",
        "--json",
    ]);
    for key in [
        "n",
        "theta_deg",
        "jacobian",
        "singular_values",
        "sigma_fail",
        "k",
        "worst_joint",
        "isotropy",
        "sigma_ave",
        "bound",
        "grad_k",
        "grad_i",
        "pose",
    ] {
        assert!(v.get(key).is_some(), "missing {key}");
    }
    assert_eq!(v["n"], 7);
    assert_eq!(v["worst_joint"], 2);
    assert!((v["k"].as_f64().expect("k") - 0.366752).abs() < 1e-6);
    assert_eq!(v["jacobian"].as_array().expect("rows").len(), 6);
    assert_eq!(v["jacobian"][0].as_array().expect("row").len(), 7);
    assert_eq!(v["pose"]["rotation"].as_array().expect("rot").len(), 3);
    assert_eq!(v["pose"]["position"].as_array().expect("pos").len(), 3);
    assert_eq!(v["grad_k"].as_array().expect("grad").len(), 7);
}

#[test]
fn measure_jacobian_reads_eq5() {
    let path = temp_file(
        "eq5.txt",
        "1, 0.43, 0.75, -0.54, 0.14, 0.33, -0.38\n0 -0.60 0.65 0.46 -0.79 -0.19 -0.81\n\
         0 -0.67 -0.14 -0.70 0.60 -0.93 -0.46\n0 0.77 0.15 0.84 0.58 -0.69 -0.43\n\
         1 -0.15 -0.36 0.33 -0.42 -0.72 0.59\n0 0.62 -0.92 -0.43 -0.69 -0.10 -0.68\n",
    );
    let v = json(&["measure-jacobian", "--matrix", &path, "--json"]);
    assert!((v["k"].as_f64().expect("k") - 0.51803).abs() < 1e-5);
}

#[test]
fn selfmotion_json_reports_start_final_and_drift() {
    let v = json(&[
        "selfmotion",
        "--robot",
        "optimized",
        "--theta-deg",
        "10,20,30,40,50,60,70",
        "--json",
    ]);
    let k0 = v["start"]["k"].as_f64().expect("start k");
    let k1 = v["final"]["k"].as_f64().expect("final k");
    assert!(k1 > k0, "K {k0} → {k1}");
    assert_eq!(v["converged"], true);
    assert!(v["steps"].as_u64().expect("steps") > 0);
    assert!(v["max_pose_error"]["position_m"].as_f64().expect("m") <= 1e-8);
    assert!(
        v["max_pose_error"]["orientation_rad"]
            .as_f64()
            .expect("rad")
            <= 1e-8
    );
    for key in ["k", "worst_joint", "isotropy", "theta_deg", "sigma_fail"] {
        assert!(v["final"].get(key).is_some(), "final lacks {key}");
    }
    let locked = json(&[
        "selfmotion",
        "--robot",
        "optimized",
        "--lock",
        "4",
        "--json",
    ]);
    assert_eq!(locked["steps"], 0);
    assert_eq!(locked["converged"], false);
}

fn fails_with(args: &[&str], needle: &str) {
    let out = ftarm(args);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
    assert!(
        err.contains(needle),
        "{args:?}: expected '{needle}' in: {err}"
    );
    assert!(!err.contains("panicked"), "{err}");
    assert!(out.stdout.is_empty(), "no partial output");
}

#[test]
fn bad_input_exits_2_with_a_message_naming_it() {
    let cases = [
        ("measure --robot nosuch", "--robot 'nosuch': not a preset"),
        (
            "measure --robot pa10 --theta-deg 1,2,3",
            "expected 7 joint angles",
        ),
        (
            "measure --robot pa10 --theta-deg 1,2,x,4,5,6,7",
            "value 3 ('x') is not a number",
        ),
        (
            "measure --robot pa10 --theta-deg 1,2,NaN,4,5,6,7",
            "value 3 ('NaN') is not finite",
        ),
        (
            "measure --robot pa10 --theta-deg 1,2,inf,4,5,6,7",
            "is not finite",
        ),
        ("selfmotion --robot pa10 --rho abc", "--rho"),
        ("selfmotion --robot pa10 --rho nan", "not finite"),
        (
            "selfmotion --robot pa10 --lock 9",
            "--lock: joint 9 does not exist",
        ),
        ("selfmotion --robot pa10 --max-steps many", "--max-steps"),
    ];
    for (args, needle) in cases {
        fails_with(&args.split(' ').collect::<Vec<_>>(), needle);
    }
    let bad = temp_file("bad.json", "{\"name\": \"x\", \"joints\": [");
    fails_with(
        &["measure", "--robot", &bad],
        "bad.json: joints: invalid robot JSON: EOF while parsing a list",
    );
    let unknown = temp_file(
        "unknown.json",
        r#"{"name":"x","joints":[{"alpha_deg":0,"a":1,"d":0,"colour":"red"},{"alpha_deg":0,"a":1,"d":0}]}"#,
    );
    fails_with(
        &["measure", "--robot", &unknown],
        "joints[0].colour: invalid robot JSON: unknown field `colour`",
    );
    let long = temp_file(
        "long.json",
        r#"{"name":"x","joints":[{"alpha_deg":0,"a":1,"d":0},{"alpha_deg":0,"a":5000,"d":0}]}"#,
    );
    fails_with(&["measure", "--robot", &long], "joints[1] (joint 2).a");
    let text = temp_file(
        "text.json",
        r#"{"name":"x","joints":[{"alpha_deg":"ninety","a":1,"d":0}]}"#,
    );
    fails_with(
        &["measure", "--robot", &text],
        "invalid type: string \"ninety\", expected f64",
    );
    fails_with(
        &["measure-jacobian", "--matrix", "/nonexistent/m.txt"],
        "cannot read '/nonexistent/m.txt'",
    );
    let m = temp_file("m.txt", "1 2 3\n4 5 x\n");
    fails_with(
        &["measure-jacobian", "--matrix", &m],
        "line 2, entry 3: 'x' is not a number",
    );
}

/// Decodes a PNG file and returns (width, height, RGBA pixels).
fn read_png(path: &std::path::Path) -> (u32, u32, Vec<u8>) {
    let bytes = std::fs::read(path).expect("plot written");
    assert!(
        bytes.starts_with(b"\x89PNG\r\n\x1a\n"),
        "{}: no PNG signature",
        path.display()
    );
    let mut reader = png::Decoder::new(std::io::Cursor::new(bytes))
        .read_info()
        .expect("PNG header");
    let mut buf = vec![0; reader.output_buffer_size().expect("size")];
    let info = reader.next_frame(&mut buf).expect("PNG decodes");
    assert_eq!(
        (info.color_type, info.bit_depth),
        (png::ColorType::Rgba, png::BitDepth::Eight)
    );
    buf.truncate(info.buffer_size());
    (info.width, info.height, buf)
}

/// `--plot FILE.png` for `args`: a 2× rendering of `panels` stacked 720 × 420 panels with
/// axes, curves and legible (dark) text, not a blank image.
fn plots_png(args: &[&str], name: &str, panels: u32) {
    let dir = std::env::temp_dir().join(format!("ftarm-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let path = dir.join(name);
    let _ = std::fs::remove_file(&path);
    let mut all = args.to_vec();
    let p = path.to_string_lossy().into_owned();
    all.extend(["--threads", "1", "--plot", &p]);
    let out = ftarm(&all);
    assert!(
        out.status.success(),
        "{all:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let (w, h, rgba) = read_png(&path);
    assert_eq!((w, h), (1440, 840 * panels), "{name}");
    let pixels: Vec<[u8; 4]> = rgba
        .chunks_exact(4)
        .map(|c| [c[0], c[1], c[2], c[3]])
        .collect();
    assert!(pixels.iter().all(|p| p[3] == 255), "{name}: opaque");
    let white = pixels.iter().filter(|p| p[..3] == [255, 255, 255]).count();
    assert!(white > pixels.len() / 2, "{name}: white background");
    let distinct: std::collections::HashSet<_> = pixels.iter().collect();
    assert!(
        distinct.len() > 20,
        "{name}: {} distinct colours",
        distinct.len()
    );
    // Text and axes: near-black pixels, in the title row of every panel (centred, y < 48).
    for panel in 0..panels as usize {
        let dark = (panel * 840 + 10..panel * 840 + 48)
            .flat_map(|y| (300..1100).map(move |x| y * 1440 + x))
            .filter(|&i| pixels[i][..3].iter().all(|&c| c < 90))
            .count();
        assert!(
            dark > 100,
            "{name}: panel {panel} title: {dark} dark pixels"
        );
    }
}

#[test]
fn plot_png_trajectory() {
    let args = [
        "trajectory",
        "--from",
        "-0.5",
        "--to",
        "0.5",
        "--step",
        "0.25",
        "--starts",
        "1",
    ];
    plots_png(&args, "trajectory.png", 2);
}

#[test]
fn plot_png_design_search() {
    let args = [
        "design-search",
        "--configs",
        "20",
        "--a-values",
        "1,2",
        "--d7-step",
        "0.5",
        "--d7-max",
        "1",
        "--starts",
        "1",
        "--refine",
        "1",
        "--max-steps",
        "20",
    ];
    plots_png(&args, "design.png", 2);
    let sigma_only = [
        "design-search",
        "--part",
        "sigma",
        "--configs",
        "20",
        "--a-values",
        "1",
        "--d7-step",
        "0.5",
    ];
    plots_png(&sigma_only, "sigma.PNG", 1);
}

#[test]
fn plot_png_workspace() {
    let args = [
        "workspace",
        "--positions",
        "40",
        "--orientations",
        "1",
        "--ik-starts",
        "1",
        "--position-starts",
        "1",
    ];
    plots_png(&args, "workspace.png", 3);
}

#[test]
fn plot_svg_still_writes_the_svg_document() {
    let dir = std::env::temp_dir().join(format!("ftarm-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let path = dir.join("trajectory.svg");
    let p = path.to_string_lossy().into_owned();
    let out = ftarm(&[
        "trajectory",
        "--from",
        "0",
        "--to",
        "0.5",
        "--step",
        "0.25",
        "--starts",
        "1",
        "--plot",
        &p,
    ]);
    assert!(out.status.success());
    let svg = std::fs::read_to_string(&path).expect("svg");
    assert!(svg.starts_with("<svg xmlns=\"http://www.w3.org/2000/svg\""));
    assert!(svg.contains("max K along the x axis") && svg.trim_end().ends_with("</svg>"));
}

#[test]
fn bad_plot_paths_exit_2_naming_the_path() {
    let tiny = ["--from", "0", "--to", "0", "--step", "1", "--starts", "1"];
    let with = |plot: &str| {
        let mut a = vec!["trajectory"];
        a.extend(tiny);
        a.extend(["--plot", plot]);
        a.into_iter().map(str::to_owned).collect::<Vec<_>>()
    };
    let run = |plot: &str, needle: &str| {
        let args = with(plot);
        fails_with(&args.iter().map(String::as_str).collect::<Vec<_>>(), needle);
    };
    run(
        "fig.gif",
        "--plot: 'fig.gif': unknown plot format; use a file name ending in .svg or .png",
    );
    run("fig", "unknown plot format");
    run(
        "/nonexistent/dir/fig.png",
        "--plot: cannot write '/nonexistent/dir/fig.png': '/nonexistent/dir' is not an existing folder",
    );
    // A folder where the file should go: found only when writing, after the run.
    let dir = std::env::temp_dir().join(format!("ftarm-cli-{}", std::process::id()));
    let taken = dir.join("taken.png");
    std::fs::create_dir_all(&taken).expect("dir");
    let t = taken.to_string_lossy().into_owned();
    let args = with(&t);
    let out = ftarm(&args.iter().map(String::as_str).collect::<Vec<_>>());
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(
        err.contains(&format!("--plot: cannot write '{t}'")),
        "{err}"
    );
    assert!(!err.contains("panicked"), "{err}");
}
