//! The figure of `ftarm compare --plot`: box plots of K per arm (box: quartiles, line: median,
//! whiskers: min and max sampled K, red dot: the best K of the short optimize run) above the
//! worst-joint shares as stacked bars (one colour per joint).

use std::fmt::Write as _;

use ftarm::analysis::compare::ArmComparison;

use crate::svg::{escape, open};

const W: f64 = 720.0;
const H: f64 = 420.0;
const L: f64 = 125.0;
const R: f64 = 110.0;
const T: f64 = 40.0;
const B: f64 = 110.0;
const JOINT_COLOURS: [&str; 8] = [
    "#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2", "#7f7f7f",
];

/// The panel's frame, y ticks from 0 to `ymax` and the arms' names under their slots.
fn panel(s: &mut String, title: &str, ylabel: &str, ymax: f64, arms: &[ArmComparison]) -> f64 {
    open(s, W, H, (L + W - R) / 2.0, title);
    for i in 0..=5 {
        let f = f64::from(i) / 5.0;
        let py = H - B - f * (H - T - B);
        let _ = writeln!(
            s,
            r##"<line x1="{}" y1="{py}" x2="{L}" y2="{py}" stroke="black"/><line x1="{L}" y1="{py}" x2="{}" y2="{py}" stroke="#ddd"/><text x="{}" y="{}" text-anchor="end">{:.3}</text>"##,
            L - 5.0,
            W - R,
            L - 8.0,
            py + 4.0,
            f * ymax
        );
    }
    let slot = (W - L - R) / arms.len().max(1) as f64;
    for (i, a) in arms.iter().enumerate() {
        let x = L + slot * (i as f64 + 0.5);
        let y = H - B + 12.0;
        let _ = writeln!(
            s,
            r#"<text x="{x:.1}" y="{y}" text-anchor="end" transform="rotate(-40 {x:.1} {y})">{}</text>"#,
            escape(&a.name)
        );
    }
    let _ = writeln!(
        s,
        r#"<rect x="{L}" y="{T}" width="{}" height="{}" fill="none" stroke="black"/>"#,
        W - L - R,
        H - T - B
    );
    let _ = writeln!(
        s,
        r#"<text x="{}" y="{}" text-anchor="middle" transform="rotate(-90 {} {})">{}</text>"#,
        L - 58.0,
        (T + H - B) / 2.0,
        L - 58.0,
        (T + H - B) / 2.0,
        escape(ylabel)
    );
    slot
}

fn box_plots(arms: &[ArmComparison]) -> String {
    let ymax = arms
        .iter()
        .map(|a| a.k_max.max(a.best_k))
        .fold(0.0_f64, f64::max)
        .max(1e-9)
        * 1.05;
    let lengths: Vec<String> = arms.iter().map(|a| format!("{}", a.length_scale)).collect();
    let mut unique = lengths.clone();
    unique.dedup();
    let l_text = if unique.len() == 1 {
        format!("L = {} m", unique[0])
    } else {
        "L = auto (per arm)".to_owned()
    };
    let configs = arms.first().map_or(0, |a| a.configs);
    let title = format!("K over {configs} uniform configurations per arm ({l_text})");
    let mut s = String::new();
    let slot = panel(&mut s, &title, "K (units of L)", ymax, arms);
    let y = |k: f64| H - B - (k / ymax).clamp(0.0, 1.0) * (H - T - B);
    for (i, a) in arms.iter().enumerate() {
        let x = L + slot * (i as f64 + 0.5);
        let hw = (slot * 0.3).min(18.0);
        let _ = writeln!(
            s,
            r##"<line x1="{x:.1}" y1="{:.1}" x2="{x:.1}" y2="{:.1}" stroke="black"/><rect x="{:.1}" y="{:.1}" width="{:.1}" height="{:.1}" fill="#9ecae1" stroke="black"/><line x1="{:.1}" y1="{:.1}" x2="{:.1}" y2="{:.1}" stroke="black" stroke-width="2"/>"##,
            y(a.k_min),
            y(a.k_max),
            x - hw,
            y(a.k_p75),
            2.0 * hw,
            (y(a.k_p25) - y(a.k_p75)).max(0.5),
            x - hw,
            y(a.k_median),
            x + hw,
            y(a.k_median)
        );
        let _ = writeln!(
            s,
            r##"<circle cx="{x:.1}" cy="{:.1}" r="3.5" fill="#d62728"/>"##,
            y(a.best_k)
        );
        if a.structural_zero {
            let _ = writeln!(
                s,
                r##"<text x="{x:.1}" y="{:.1}" text-anchor="middle" fill="#d62728">K≡0</text>"##,
                y(0.0) - 8.0
            );
        }
    }
    let _ = writeln!(
        s,
        r##"<text x="{}" y="{}">box: quartiles</text><text x="{}" y="{}">whiskers: min, max</text><circle cx="{}" cy="{}" r="3.5" fill="#d62728"/><text x="{}" y="{}">best K</text>"##,
        W - R + 8.0,
        T + 14.0,
        W - R + 8.0,
        T + 30.0,
        W - R + 12.0,
        T + 42.0,
        W - R + 20.0,
        T + 46.0
    );
    s.push_str("</svg>\n");
    s
}

fn share_bars(arms: &[ArmComparison]) -> String {
    let mut s = String::new();
    let slot = panel(
        &mut s,
        "Which joint's failure sets K (fraction of the configurations)",
        "share of configurations",
        1.0,
        arms,
    );
    let y = |f: f64| H - B - f.clamp(0.0, 1.0) * (H - T - B);
    for (i, a) in arms.iter().enumerate() {
        let x = L + slot * (i as f64 + 0.5);
        let hw = (slot * 0.35).min(20.0);
        let mut base = 0.0;
        for (j, &share) in a.worst_joint_share.iter().enumerate() {
            if share > 0.0 {
                let _ = writeln!(
                    s,
                    r#"<rect x="{:.1}" y="{:.1}" width="{:.1}" height="{:.1}" fill="{}"><title>joint {}: {:.3}</title></rect>"#,
                    x - hw,
                    y(base + share),
                    2.0 * hw,
                    y(base) - y(base + share),
                    JOINT_COLOURS[j % JOINT_COLOURS.len()],
                    j + 1,
                    share
                );
            }
            base += share;
        }
    }
    let joints = arms.iter().map(|a| a.dof).max().unwrap_or(0);
    for (j, colour) in JOINT_COLOURS.iter().enumerate().take(joints) {
        let ly = T + 14.0 + 18.0 * j as f64;
        let _ = writeln!(
            s,
            r#"<rect x="{}" y="{}" width="12" height="12" fill="{}"/><text x="{}" y="{}">joint {}</text>"#,
            W - R + 8.0,
            ly - 10.0,
            colour,
            W - R + 26.0,
            ly,
            j + 1
        );
    }
    s.push_str("</svg>\n");
    s
}

/// The whole figure: the box plots above the stacked bars.
pub fn compare_figure(arms: &[ArmComparison]) -> String {
    crate::svg::stack(&[box_plots(arms), share_bars(arms)])
}
