//! Any robot written as a URDF file: one revolute (or continuous) joint per DH row about its
//! joint frame's z axis, the fixed parts of the DH transforms carried in the joint origins, the
//! base frame in the first joint's origin and the tool frame as a fixed joint to a `tool` link;
//! simple cylinder visuals along each link and about each joint axis.
//!
//! A standard row `Rz(θ + off)·Tz(d)·Tx(a)·Rx(α)` splits into `Rz(off)` before the joint's
//! rotation and `Tz(d)·Tx(a)·Rx(α)` after it; a modified row `Rx(α)·Tx(a)·Rz(θ + off)·Tz(d)` into
//! `Rx(α)·Tx(a)·Rz(off)` and `Tz(d)`. Joint i's `<origin>` is what comes after joint i − 1's
//! rotation and before its own, so the URDF reproduces the model exactly (to the digits printed,
//! which round-trip every f64).

use std::fmt::Write as _;

use nalgebra::Vector3;

use crate::model::dh::{Convention, DhJoint};
use crate::model::robot::Robot;
use crate::spatial::frame::{Frame, matrix_rpy};

fn rz(angle: f64) -> Frame {
    Frame::rotation_about(&Vector3::z(), angle)
}

fn rx(angle: f64) -> Frame {
    Frame::rotation_about(&Vector3::x(), angle)
}

fn translate(x: f64, y: f64, z: f64) -> Frame {
    Frame {
        translation: Vector3::new(x, y, z),
        ..Frame::identity()
    }
}

/// The parts of a DH row before and after the joint's rotation.
fn split(convention: Convention, j: &DhJoint) -> (Frame, Frame) {
    match convention {
        Convention::Standard => (
            rz(j.theta_offset),
            translate(0.0, 0.0, j.d)
                .compose(&translate(j.a, 0.0, 0.0))
                .compose(&rx(j.alpha)),
        ),
        Convention::Modified => (
            rx(j.alpha)
                .compose(&translate(j.a, 0.0, 0.0))
                .compose(&rz(j.theta_offset)),
            translate(0.0, 0.0, j.d),
        ),
    }
}

/// Escapes text for an XML attribute or comment.
fn xml(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
        .replace("--", "- -")
}

fn origin(f: &Frame) -> String {
    let t = f.translation;
    let [r, p, y] = matrix_rpy(&f.rotation);
    format!(
        "<origin xyz=\"{} {} {}\" rpy=\"{} {} {}\"/>",
        t.x + 0.0,
        t.y + 0.0,
        t.z + 0.0,
        r + 0.0,
        p + 0.0,
        y + 0.0
    )
}

/// A cylinder visual from the link frame's origin to `to` (link coordinates).
fn segment_visual(out: &mut String, to: &Vector3<f64>, radius: f64) {
    let length = to.norm();
    if length < 1e-9 {
        return;
    }
    let dir = to / length;
    // Rotate the cylinder's z axis onto dir: pitch about y, then yaw about z.
    let pitch = dir.x.hypot(dir.y).atan2(dir.z);
    let yaw = dir.y.atan2(dir.x);
    let mid = to * 0.5;
    let _ = writeln!(
        out,
        "    <visual><origin xyz=\"{} {} {}\" rpy=\"0 {} {}\"/><geometry><cylinder radius=\"{radius}\" length=\"{length}\"/></geometry></visual>",
        mid.x, mid.y, mid.z, pitch, yaw
    );
}

/// The robot as URDF text (links `link0` … `linkN` and `tool`, joints named as in the robot).
pub fn to_urdf(robot: &Robot) -> String {
    let conv = robot.convention();
    let joints = robot.joints();
    let n = joints.len();
    let reach: f64 = joints.iter().map(|j| j.a.hypot(j.d)).sum::<f64>() + robot.tool().norm();
    let radius = (reach * 0.02).clamp(0.005, 0.2);
    let mut out = String::new();
    let _ = writeln!(out, "<?xml version=\"1.0\"?>");
    let _ = writeln!(
        out,
        "<!-- Written by ftarm {}: {} ({} DH, {n} revolute joints). -->",
        env!("CARGO_PKG_VERSION"),
        xml(robot.name()),
        conv.name()
    );
    if let Some(d) = &robot.spec().description {
        let _ = writeln!(out, "<!-- {} -->", xml(d));
    }
    let _ = writeln!(out, "<robot name=\"{}\">", xml(robot.name()));
    // Joint i's origin (in link i−1's frame): after joint i−1's rotation, before joint i's.
    let mut before = *robot.base();
    let mut origins = Vec::with_capacity(n + 1);
    for j in joints {
        let (pre, post) = split(conv, j);
        origins.push(before.compose(&pre));
        before = post;
    }
    origins.push(before.compose(robot.tool_frame()));
    for (i, next) in origins.iter().enumerate() {
        let _ = writeln!(out, "  <link name=\"link{i}\">");
        // From this link's frame to the next joint's origin, and a short cylinder on its axis.
        segment_visual(&mut out, &next.translation, radius);
        if i > 0 {
            let _ = writeln!(
                out,
                "    <visual><origin xyz=\"0 0 0\" rpy=\"0 0 0\"/><geometry><cylinder radius=\"{}\" length=\"{}\"/></geometry></visual>",
                radius * 1.5,
                radius * 4.0
            );
        }
        let _ = writeln!(out, "  </link>");
    }
    let _ = writeln!(out, "  <link name=\"tool\"/>");
    let names: Vec<String> = (0..n)
        .map(|i| robot.spec().joints[i].name.clone().unwrap_or_default())
        .collect();
    for (i, j) in joints.iter().enumerate() {
        // The spec's name when it is unique, else joint1 … jointN.
        let name = match names[i].as_str() {
            "" | "tool_joint" => format!("joint{}", i + 1),
            own if names.iter().filter(|m| *m == own).count() > 1 => format!("joint{}", i + 1),
            own => own.to_owned(),
        };
        let (kind, limit) = match j.limits {
            Some([lo, hi]) => (
                "revolute",
                format!("<limit lower=\"{lo}\" upper=\"{hi}\" effort=\"0\" velocity=\"0\"/>"),
            ),
            None => ("continuous", String::new()),
        };
        let _ = writeln!(
            out,
            "  <joint name=\"{}\" type=\"{kind}\"><parent link=\"link{i}\"/><child link=\"link{}\"/>{}<axis xyz=\"0 0 1\"/>{limit}</joint>",
            xml(&name),
            i + 1,
            origin(&origins[i])
        );
    }
    let _ = writeln!(
        out,
        "  <joint name=\"tool_joint\" type=\"fixed\"><parent link=\"link{n}\"/><child link=\"tool\"/>{}</joint>",
        origin(&origins[n])
    );
    let _ = writeln!(out, "</robot>");
    out
}
